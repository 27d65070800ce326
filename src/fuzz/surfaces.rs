//! The file surfaces: PDDL, plan files, scenario TOML and search
//! configuration strings, each seeded from the bundled files.

use std::path::{Path, PathBuf};
use std::time::Duration;

use planners::config::SearchConfig;
use planners::pddl::ast::{Domain, Problem};
use planners::{Limits, Outcome, Planner, PlanningInput};
use rand::rngs::StdRng;
use rand::Rng;

use super::{mutate, Target};

const ROOT: &str = env!("CARGO_MANIFEST_DIR");

/// The PDDL tasks of the repository (domain, problem), and the first few
/// instances of each IPC domain when `ARMPLAN_IPC_DIR` is set.
fn pddl_tasks() -> Vec<(PathBuf, PathBuf)> {
    let root = Path::new(ROOT);
    let mut tasks = vec![
        (
            root.join("tests/data/assignment_domain.pddl"),
            root.join("tests/data/assignment_problem_two_arms.pddl"),
        ),
        (
            root.join("domain.pddl"),
            root.join("tests/data/hand_written_problem.pddl"),
        ),
        (
            root.join("tests/data/bytes/latin1-domain.pddl"),
            root.join("tests/data/bytes/latin1-problem.pddl"),
        ),
    ];
    for dir in ["ground/arms", "ground/costs", "ground/lights"]
        .iter()
        .map(|d| root.join("planners/tests/data").join(d))
        .chain(
            ["adl", "costs", "strips", "typed"]
                .iter()
                .map(|d| root.join("planners/tests/data/pddl/good").join(d)),
        )
    {
        tasks.push((dir.join("domain.pddl"), dir.join("problem.pddl")));
    }
    if let Some(ipc) = std::env::var_os("ARMPLAN_IPC_DIR").filter(|v| !v.is_empty()) {
        let ipc = PathBuf::from(ipc);
        let mut domains: Vec<PathBuf> = std::fs::read_dir(&ipc)
            .map(|d| d.filter_map(|e| e.ok().map(|e| e.path())).collect())
            .unwrap_or_default();
        domains.sort();
        for d in domains {
            for i in 1..=2 {
                let problem = d.join(format!("instances/instance-{i}.pddl"));
                if d.join("domain.pddl").is_file() && problem.is_file() {
                    tasks.push((d.join("domain.pddl"), problem));
                }
            }
        }
    }
    tasks
}

fn read(path: &Path) -> anyhow::Result<Vec<u8>> {
    std::fs::read(path).map_err(|e| anyhow::anyhow!("cannot read {}: {e}", path.display()))
}

/// Splits a two-part input (domain and problem) at [`SEPARATOR`].
const SEPARATOR: &[u8] = b"\n\x00--problem--\x00\n";

fn split(input: &[u8]) -> (&[u8], &[u8]) {
    match input.windows(SEPARATOR.len()).position(|w| w == SEPARATOR) {
        Some(i) => (&input[..i], &input[i + SEPARATOR.len()..]),
        None => (input, &[]),
    }
}

const PDDL_TOKENS: &[&str] = &[
    "(",
    ")",
    "?x",
    " - ",
    "object",
    " (not ",
    "(and ",
    "(or ",
    "(imply ",
    "(forall (?v) ",
    "(exists (?v - object) ",
    "(when ",
    "(increase (total-cost) 1)",
    "(= ",
    "-1",
    "1.5",
    "99999999999999999999999",
    ":parameters",
    ":precondition",
    ":effect",
    ":types",
    ":constants",
    ":predicates",
    ":functions",
    ":objects",
    ":init",
    ":goal",
    ":metric minimize (total-cost)",
    ":requirements",
    ":strips",
    ":typing",
    ":adl",
    ":action-costs",
    ":negative-preconditions",
    ":conditional-effects",
    ":derived",
    ":durative-action",
    "(either ",
    "; é\n",
    "\n",
    "\u{e9}",
    "(:action a :parameters () :effect ())",
];

/// PDDL domain and problem.
pub struct Pddl {
    seeds: Vec<Vec<u8>>,
    limits: Limits,
    config: SearchConfig,
}

impl Pddl {
    pub fn new() -> anyhow::Result<Pddl> {
        let mut seeds = Vec::new();
        for (d, p) in pddl_tasks() {
            let mut s = read(&d)?;
            s.extend_from_slice(SEPARATOR);
            s.extend(read(&p)?);
            seeds.push(s);
        }
        Ok(Pddl {
            seeds,
            limits: Limits {
                time: Some(Duration::from_millis(5)),
                ..Limits::default()
            },
            // Greedy with FF: cheap per state, and the one that reaches
            // plans (to validate) on most seeds within the limit.
            config: SearchConfig::parse("lazy_greedy([ff()], preferred=[ff()])")
                .map_err(|e| anyhow::anyhow!("{}", e.message))?,
        })
    }
}

impl Target for Pddl {
    fn input(&mut self, rng: &mut StdRng) -> Vec<u8> {
        let seed = &self.seeds[rng.gen_range(0..self.seeds.len())];
        mutate(rng, seed, PDDL_TOKENS, &self.seeds)
    }

    fn run(&mut self, input: &[u8]) -> Result<(), String> {
        let (d, p) = split(input);
        let text = |b, f| planners::pddl::text::decode(b, f, Some(b';'));
        let (Ok(d), Ok(p)) = (text(d, "domain.pddl"), text(p, "problem.pddl")) else {
            return Ok(());
        };
        let Ok((domain, problem)) = planners::pddl::parse_task(planners::PddlText {
            domain: &d,
            domain_file: "domain.pddl",
            problem: &p,
            problem_file: "problem.pddl",
        }) else {
            return Ok(());
        };
        let input = PlanningInput {
            domain: &domain,
            problem: &problem,
        };
        match planners::NativePlanner.solve(input, &self.config, &self.limits) {
            Ok(Outcome::Solved { plan, .. }) => check_plan(&domain, &problem, &plan),
            _ => Ok(()),
        }
    }
}

/// A plan the planner returned must validate, at the cost it claims.
fn check_plan(domain: &Domain, problem: &Problem, plan: &planners::Plan) -> Result<(), String> {
    match planners::validate(domain, problem, plan) {
        planners::Validation::Valid { cost, .. } if cost == plan.cost => Ok(()),
        v => Err(format!("the planner's plan does not validate: {v}")),
    }
}

/// Plan files against the bundled tasks: one byte picks the task.
pub struct PlanFile {
    tasks: Vec<(Domain, Problem)>,
    seeds: Vec<Vec<u8>>,
}

impl PlanFile {
    pub fn new() -> anyhow::Result<PlanFile> {
        let root = Path::new(ROOT);
        let mut tasks = Vec::new();
        let mut seeds = Vec::new();
        let mut add = |domain: &Path, problem: &Path, plan: Option<&Path>| -> anyhow::Result<()> {
            let d = String::from_utf8_lossy(&read(domain)?).into_owned();
            let p = String::from_utf8_lossy(&read(problem)?).into_owned();
            let (d, p) = planners::pddl::parse_task(planners::PddlText {
                domain: &d,
                domain_file: "d",
                problem: &p,
                problem_file: "p",
            })
            .map_err(|e| anyhow::anyhow!("{}: {e}", problem.display()))?;
            let text = match plan {
                Some(plan) => read(plan)?,
                // The plan the native planner finds.
                None => {
                    let input = PlanningInput {
                        domain: &d,
                        problem: &p,
                    };
                    let config = SearchConfig::parse("lazy_greedy([ff()], preferred=[ff()])")
                        .map_err(|e| anyhow::anyhow!("{}", e.message))?;
                    match planners::NativePlanner.solve(input, &config, &Limits::default()) {
                        Ok(Outcome::Solved { plan, .. }) => plan.to_sas_plan().into_bytes(),
                        _ => anyhow::bail!("{} has no plan to seed with", problem.display()),
                    }
                }
            };
            let mut seed = vec![tasks.len() as u8];
            seed.extend(text);
            seeds.push(seed);
            tasks.push((d, p));
            Ok(())
        };
        add(
            &root.join("tests/data/assignment_domain.pddl"),
            &root.join("tests/data/assignment_problem_two_arms.pddl"),
            Some(&root.join("tests/data/assignment_two_arms.plan")),
        )?;
        for name in ["arms", "costs", "lights"] {
            let dir = root.join("planners/tests/data/ground").join(name);
            let plan = root.join(format!("planners/tests/data/plans/{name}.plan"));
            add(
                &dir.join("domain.pddl"),
                &dir.join("problem.pddl"),
                Some(&plan),
            )?;
        }
        add(
            &root.join("tests/data/bytes/latin1-domain.pddl"),
            &root.join("tests/data/bytes/latin1-problem.pddl"),
            Some(&root.join("tests/data/bytes/latin1-comment.plan")),
        )?;
        add(
            &root.join("domain.pddl"),
            &root.join("tests/data/hand_written_problem.pddl"),
            None,
        )?;
        Ok(PlanFile { tasks, seeds })
    }
}

const PLAN_TOKENS: &[&str] = &[
    "(",
    ")",
    "; cost = ",
    " (unit cost)",
    " (general cost)",
    "\n",
    "; é\n",
    "-1",
    "99999999999999999999",
    " ",
    "\t",
    "\r\n",
];

impl Target for PlanFile {
    fn input(&mut self, rng: &mut StdRng) -> Vec<u8> {
        let seed = &self.seeds[rng.gen_range(0..self.seeds.len())];
        let mut m = mutate(rng, &seed[1..], PLAN_TOKENS, &self.seeds);
        m.insert(0, seed[0]);
        m
    }

    fn run(&mut self, input: &[u8]) -> Result<(), String> {
        let Some((&which, bytes)) = input.split_first() else {
            return Ok(());
        };
        let (domain, problem) = &self.tasks[which as usize % self.tasks.len()];
        let Ok(text) = planners::pddl::text::decode(bytes, "fuzz.plan", Some(b';')) else {
            return Ok(());
        };
        if let Ok(plan) = planners::parse_plan(&text, "fuzz.plan", domain, problem) {
            // Whatever the verdict, it must be reached and printable.
            let _ = planners::validate(domain, problem, &plan).to_string();
            let printed = plan.to_sas_plan();
            if planners::parse_plan(&printed, "printed", domain, problem).is_err() {
                return Err(format!(
                    "a parsed plan does not parse once printed:\n{printed}"
                ));
            }
        }
        Ok(())
    }
}

/// Scenario TOML files.
pub struct ScenarioToml {
    seeds: Vec<Vec<u8>>,
}

impl ScenarioToml {
    pub fn new() -> anyhow::Result<ScenarioToml> {
        let root = Path::new(ROOT);
        let mut paths: Vec<PathBuf> = Vec::new();
        for dir in [
            root.join("scenarios"),
            root.join("tests/data/bad_scenarios"),
        ] {
            let entries = std::fs::read_dir(&dir)
                .map_err(|e| anyhow::anyhow!("cannot read {}: {e}", dir.display()))?;
            paths.extend(
                entries
                    .filter_map(|e| e.ok().map(|e| e.path()))
                    .filter(|p| p.extension().is_some_and(|e| e == "toml")),
            );
        }
        paths.sort();
        let seeds = paths
            .iter()
            .map(|p| read(p))
            .collect::<anyhow::Result<_>>()?;
        Ok(ScenarioToml { seeds })
    }
}

const TOML_TOKENS: &[&str] = &[
    "[[zones]]\n",
    "[[arms]]\n",
    "[[blocks]]\n",
    "[goal]\n",
    "name = ",
    "\"",
    "'",
    "= ",
    "[",
    "]",
    "{",
    "}",
    ",",
    "true",
    "false",
    "1e999",
    "-1",
    "0",
    "4294967296",
    "nan",
    "inf",
    "\n",
    "# é\n",
    "\"\"\"",
    "reach = ",
    "stacks = ",
    "on = ",
    "size = ",
    "fragile = ",
    "forbidden = ",
];

impl Target for ScenarioToml {
    fn input(&mut self, rng: &mut StdRng) -> Vec<u8> {
        let seed = &self.seeds[rng.gen_range(0..self.seeds.len())];
        mutate(rng, seed, TOML_TOKENS, &self.seeds)
    }

    fn run(&mut self, input: &[u8]) -> Result<(), String> {
        let Ok(text) = planners::pddl::text::decode(input, "fuzz.toml", None) else {
            return Ok(());
        };
        let Ok(s) = workshop::scenario::Scenario::from_toml(&text) else {
            return Ok(());
        };
        s.world
            .check_invariants()
            .map_err(|e| format!("an accepted scenario breaks an invariant: {e}"))?;
        let problem = workshop::pddl::export::problem_text(&s.world, &s.goal, &s.name);
        let domain = workshop::pddl::export::domain_for(s.workspace());
        let p = planners::pddl::parse_problem(&problem, "exported")
            .and_then(|p| planners::pddl::check_problem(domain, &p, &problem, "exported"))
            .map_err(|e| format!("an accepted scenario exports PDDL that does not parse: {e}"));
        p?;
        let again = s.to_toml();
        workshop::scenario::Scenario::from_toml(&again)
            .map(|_| ())
            .map_err(|e| format!("a scenario's own TOML does not load: {e}\n{again}"))
    }
}

/// Search configuration strings.
pub struct Config {
    seeds: Vec<Vec<u8>>,
}

impl Config {
    pub fn new() -> Config {
        let mut seeds: Vec<Vec<u8>> = crate::gui::planning::CONFIGS
            .iter()
            .map(|c| c.as_bytes().to_vec())
            .collect();
        for alias in planners::config::ALIASES
            .iter()
            .chain(workshop::planning::ALIASES.iter())
        {
            seeds.push(alias.name.as_bytes().to_vec());
            seeds.push(alias.expansion.as_bytes().to_vec());
        }
        for c in [
            "let(h, ff(), lazy_greedy([h], preferred=[h]))",
            "let(a, add(), let(b, goalcount(), eager_greedy([a, b])))",
            "lazy_wastar([hmax()], w=3, preferred=[add()])",
            "lazy_greedy([ff()], 1000, false, [ff()])",
            "astar(lmcut(), pruning=null(), bound=infinity, description=\"x\")",
            "lazy_greedy([ff()], preferred=[ff()], boost=1000, reopen_closed=false, cost_type=normal, verbosity=silent)",
            "lazy(alt([single(ff()), single(ff(), pref_only=true), type_based([ff(), g()])]), preferred=[ff()])",
            "eager(tiebreaking([sum([g(), weight(add(), 3)]), add()], unsafe_pruning=false), reopen_closed=true)",
        ] {
            seeds.push(c.as_bytes().to_vec());
        }
        Config { seeds }
    }
}

const CONFIG_TOKENS: &[&str] = &[
    "(",
    ")",
    "[",
    "]",
    ",",
    "=",
    " ",
    "astar",
    "lazy_greedy",
    "eager_wastar",
    "let(h, ",
    "lmcut()",
    "ff()",
    "hmax()",
    "add()",
    "blind()",
    "goalcount()",
    "w=",
    "preferred=",
    "boost=",
    "bound=",
    "-1",
    "0",
    "99999999999999999999",
    "\"",
    "infinity",
    "eval=",
    "h",
    "lazy(",
    "eager(",
    "single(",
    "alt([",
    "type_based([",
    "tiebreaking([",
    "sum([",
    "g()",
    "weight(",
    "pref_only=true",
    "random_seed=",
];

/// `c`, parsed from `text`, prints as a configuration that parses back
/// and prints the same. Compared as printed: an alias remembers its name,
/// which its expansion does not have.
fn round_trip(text: &str, c: &planners::SearchConfig) -> Result<(), String> {
    let printed = c.to_string();
    match workshop::planning::parse_config(&printed) {
        Ok(again) if again.to_string() == printed => Ok(()),
        Ok(again) => Err(format!(
            "`{text}` prints as `{printed}`, which parses to another configuration ({again})"
        )),
        Err(e) => Err(format!(
            "`{text}` prints as `{printed}`, which does not parse: {}",
            e.message
        )),
    }
}

impl Target for Config {
    fn input(&mut self, rng: &mut StdRng) -> Vec<u8> {
        let seed = &self.seeds[rng.gen_range(0..self.seeds.len())];
        mutate(rng, seed, CONFIG_TOKENS, &self.seeds)
    }

    fn run(&mut self, input: &[u8]) -> Result<(), String> {
        let text = String::from_utf8_lossy(input);
        match workshop::planning::parse_config(&text) {
            // A configuration with cost branches (`lama`,
            // `seq-sat-lama-2011`) prints as Fast Downward's command-line
            // arguments; each branch is a search string of its own.
            Ok(c) if c.non_unit.is_some() => {
                round_trip(&text, &c.for_task_costs(true))?;
                round_trip(&text, &c.for_task_costs(false))
            }
            Ok(c) => round_trip(&text, &c),
            // The error must say where: a column within the input (or
            // just after it).
            Err(e) if e.column >= 1 && e.column <= text.chars().count() + 1 => Ok(()),
            Err(e) => Err(format!(
                "the error for `{text}` points at column {}, outside the input",
                e.column
            )),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every bundled file passes its own surface unmutated: the harness
    /// reads them, and their properties hold.
    #[test]
    fn every_seed_passes_its_surface() {
        let mut pddl = Pddl::new().unwrap();
        for seed in pddl.seeds.clone() {
            assert_eq!(pddl.run(&seed), Ok(()));
        }
        let mut plans = PlanFile::new().unwrap();
        for seed in plans.seeds.clone() {
            assert_eq!(plans.run(&seed), Ok(()));
        }
        let mut scenarios = ScenarioToml::new().unwrap();
        for seed in scenarios.seeds.clone() {
            assert_eq!(scenarios.run(&seed), Ok(()));
        }
        let mut configs = Config::new();
        // Aliases with cost branches print as two search strings.
        for alias in ["lama", "seq-sat-lama-2011"] {
            assert_eq!(configs.run(alias.as_bytes()), Ok(()), "{alias}");
        }
        for seed in configs.seeds.clone() {
            assert_eq!(configs.run(&seed), Ok(()));
        }
    }

    /// The campaign's first finding, a false alarm of the harness: an
    /// alias (names are case-insensitive) prints as its expansion, which
    /// does not remember the alias's name; printing must still round-trip.
    #[test]
    fn an_alias_in_any_case_round_trips_as_printed() {
        let mut configs = Config::new();
        for input in ["seq-opt-lmcuT", " armplan-sat", "aRmplan-sAt"] {
            assert_eq!(configs.run(input.as_bytes()), Ok(()), "{input}");
        }
        assert!(
            configs.run(b"astar(lmcut()").is_ok(),
            "an error inside the input is fine"
        );
    }
}
