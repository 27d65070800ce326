//! Import: a PDDL problem of `domain.pddl` (generated or hand-written)
//! loaded as a scenario.
//!
//! This is the inverse of [`crate::pddl::export`]. Objects become arms,
//! blocks and zones in declaration order; towers are rebuilt from `on-table`
//! (in `:init` order) upwards along `on`; reach, forbidden zones, fragility
//! and move costs come from the static facts; the goal's atoms become
//! [`Relation`]s (`(on-table b)` together with `(at b z)` is "b on z").
//!
//! The initial state must be a state of the simulation, and every
//! inconsistency is refused with the atom at fault rather than guessed
//! around: each arm empty or holding exactly one block, each block in
//! exactly one place, `clear` exactly on the tops of towers, `at` on every
//! block of a tower and equal to the zone of its bottom.
//!
//! What PDDL does not say is defaulted:
//! - sizes: the domain only has the `fits-on` relation, so sizes are
//!   recovered as the ranks 1, 2, 3... of the order it describes (a
//!   scenario with sizes 1, 3, 3, 7 comes back as 1, 2, 2, 3: the same
//!   rules). A `fits-on` relation that no sizes can produce is refused;
//! - shape: cube; colour: the palette by block index ([`Colour::for_index`]);
//! - the scenario description.
//!
//! So scenario → PDDL → scenario is lossless for everything the domain
//! expresses, and PDDL → scenario → PDDL gives the same problem.

use std::collections::{BTreeMap, BTreeSet, HashMap};
use std::sync::Arc;

use planners::pddl::ast::{Condition, Domain, InitEntry, Problem, Term};
use planners::pddl::diagnostic::Diagnostic;

use crate::goal::{Goal, Relation};
use crate::scenario::Scenario;
use crate::world::World;
use crate::world::{ArmId, RobotArm};
use crate::world::{Block, BlockId, Colour};
use crate::world::{Workspace, WorkspaceError};
use crate::world::{Zone, ZoneId};

/// Why a problem cannot be loaded into the simulation.
#[derive(Debug, thiserror::Error)]
pub enum ImportError {
    /// The text is not a valid problem of the domain.
    #[error(transparent)]
    Pddl(#[from] Box<Diagnostic>),
    /// The objects do not form a workspace (duplicate names and the like).
    #[error(transparent)]
    Workspace(#[from] WorkspaceError),
    /// Valid PDDL that is not a state of the simulation; the message names
    /// the atom at fault.
    #[error("{0}")]
    Invalid(String),
}

fn invalid<T>(message: String) -> Result<T, ImportError> {
    Err(ImportError::Invalid(message))
}

/// Parses `text` as a problem of `domain.pddl`, checks it against the
/// domain and imports it.
pub fn import_text(text: &str, file: &str) -> Result<Scenario, ImportError> {
    let domain = crate::pddl::export::domain();
    let problem = planners::pddl::parse_problem(text, file)?;
    planners::pddl::check_problem(domain, &problem, text, file)?;
    import_problem(domain, &problem)
}

fn args(terms: &[Term]) -> Vec<&str> {
    terms.iter().map(|t| t.name().as_str()).collect()
}

fn atom_text(predicate: &str, args: &[&str]) -> String {
    let mut s = format!("({predicate}");
    for a in args {
        s.push(' ');
        s.push_str(a);
    }
    s.push(')');
    s
}

/// Imports a problem already checked against `domain` (the robot-arm
/// domain; any other domain's problems are refused by name).
pub fn import_problem(domain: &Domain, problem: &Problem) -> Result<Scenario, ImportError> {
    if domain.name.as_str() != crate::pddl::export::DOMAIN_NAME {
        return invalid(format!(
            "the domain is `{}`, not the robot-arm domain `{}`",
            domain.name,
            crate::pddl::export::DOMAIN_NAME
        ));
    }
    // Objects by type, in declaration order.
    let mut zones = Vec::new();
    let mut arm_names = Vec::new();
    let mut block_names = Vec::new();
    for o in &problem.objects {
        let ty = o.ty.names().first().map_or("object", |n| n.as_str());
        match ty {
            "arm" => arm_names.push(o.name.text.clone()),
            "block" => block_names.push(o.name.text.clone()),
            "location" => zones.push(Zone {
                id: ZoneId(zones.len() as u32),
                name: o.name.text.clone(),
            }),
            other => {
                return invalid(format!(
                    "object `{}` has type `{other}`; objects must be arms, blocks or locations",
                    o.name
                ))
            }
        }
    }
    let zone_ix: HashMap<&str, ZoneId> = zones.iter().map(|z| (z.name.as_str(), z.id)).collect();
    let arm_ix: HashMap<&str, ArmId> = arm_names
        .iter()
        .enumerate()
        .map(|(i, n)| (n.as_str(), ArmId(i as u32)))
        .collect();
    let block_ix: HashMap<&str, BlockId> = block_names
        .iter()
        .enumerate()
        .map(|(i, n)| (n.as_str(), BlockId(i as u32)))
        .collect();
    // check_problem has verified types and arities, so these lookups only
    // fail on problems built in code without checking.
    let zone = |n: &str| {
        zone_ix
            .get(n)
            .copied()
            .ok_or_else(|| ImportError::Invalid(format!("`{n}` is not a location")))
    };
    let arm = |n: &str| {
        arm_ix
            .get(n)
            .copied()
            .ok_or_else(|| ImportError::Invalid(format!("`{n}` is not an arm")))
    };
    let block = |n: &str| {
        block_ix
            .get(n)
            .copied()
            .ok_or_else(|| ImportError::Invalid(format!("`{n}` is not a block")))
    };
    let nb = block_names.len();

    let mut arm_empty = vec![false; arm_names.len()];
    let mut holding: Vec<Option<BlockId>> = vec![None; arm_names.len()];
    let mut held_by: Vec<Option<ArmId>> = vec![None; nb];
    let mut on_table = Vec::new();
    let mut below: Vec<Option<BlockId>> = vec![None; nb];
    let mut above: Vec<Option<BlockId>> = vec![None; nb];
    let mut clear = vec![false; nb];
    let mut at: Vec<Option<ZoneId>> = vec![None; nb];
    let mut reach: Vec<Vec<ZoneId>> = vec![Vec::new(); arm_names.len()];
    let mut can_place = vec![vec![false; zones.len()]; nb];
    let mut fits = BTreeSet::new();
    let mut fragile = vec![false; nb];
    let mut cost: Vec<Option<u64>> = vec![None; nb];

    for entry in &problem.init {
        match entry {
            InitEntry::Atom(a) => {
                let xs = args(&a.args);
                let text = atom_text(a.predicate.as_str(), &xs);
                let want = |n: usize| -> Result<(), ImportError> {
                    if xs.len() == n {
                        Ok(())
                    } else {
                        invalid(format!("{text} has {} arguments, not {n}", xs.len()))
                    }
                };
                match a.predicate.as_str() {
                    "arm-empty" => {
                        want(1)?;
                        arm_empty[arm(xs[0])?.index()] = true;
                    }
                    "holding" => {
                        want(2)?;
                        let (r, b) = (arm(xs[0])?, block(xs[1])?);
                        if let Some(prev) = holding[r.index()] {
                            if prev != b {
                                return invalid(format!(
                                    "{text}: {} already holds {}",
                                    xs[0],
                                    block_names[prev.index()]
                                ));
                            }
                        }
                        if let Some(other) = held_by[b.index()] {
                            if other != r {
                                return invalid(format!(
                                    "{text}: {} is already held by {}",
                                    xs[1],
                                    arm_names[other.index()]
                                ));
                            }
                        }
                        holding[r.index()] = Some(b);
                        held_by[b.index()] = Some(r);
                    }
                    "on-table" => {
                        want(1)?;
                        let b = block(xs[0])?;
                        if !on_table.contains(&b) {
                            on_table.push(b);
                        }
                    }
                    "on" => {
                        want(2)?;
                        let (x, y) = (block(xs[0])?, block(xs[1])?);
                        if x == y {
                            return invalid(format!("{text}: a block cannot be on itself"));
                        }
                        if let Some(prev) = below[x.index()].filter(|&p| p != y) {
                            return invalid(format!(
                                "{text}: {} is already on {}",
                                xs[0],
                                block_names[prev.index()]
                            ));
                        }
                        if let Some(prev) = above[y.index()].filter(|&p| p != x) {
                            return invalid(format!(
                                "{text}: {} is already on {}",
                                block_names[prev.index()],
                                xs[1]
                            ));
                        }
                        below[x.index()] = Some(y);
                        above[y.index()] = Some(x);
                    }
                    "clear" => {
                        want(1)?;
                        clear[block(xs[0])?.index()] = true;
                    }
                    "at" => {
                        want(2)?;
                        let (b, z) = (block(xs[0])?, zone(xs[1])?);
                        if let Some(prev) = at[b.index()].filter(|&p| p != z) {
                            return invalid(format!(
                                "{text}: {} is already at {}",
                                xs[0],
                                zones[prev.index()].name
                            ));
                        }
                        at[b.index()] = Some(z);
                    }
                    "can-reach" => {
                        want(2)?;
                        reach[arm(xs[0])?.index()].push(zone(xs[1])?);
                    }
                    "can-place" => {
                        want(2)?;
                        can_place[block(xs[0])?.index()][zone(xs[1])?.index()] = true;
                    }
                    "fits-on" => {
                        want(2)?;
                        let (x, y) = (block(xs[0])?, block(xs[1])?);
                        if x != y {
                            fits.insert((x, y));
                        }
                    }
                    "fragile" => {
                        want(1)?;
                        fragile[block(xs[0])?.index()] = true;
                    }
                    other => return invalid(format!("unknown predicate `{other}` in {text}")),
                }
            }
            InitEntry::FunctionValue { term, value, .. } => match term.function.as_str() {
                "total-cost" => {
                    if *value != 0 {
                        return invalid(format!(
                            "(= (total-cost) {value}): the total cost must start at 0"
                        ));
                    }
                }
                "move-cost" => {
                    let xs = args(&term.args);
                    let name = xs.first().copied().unwrap_or("");
                    let b = block(name)?;
                    let v = u64::try_from(*value).map_err(|_| {
                        ImportError::Invalid(format!(
                            "(= (move-cost {name}) {value}): costs cannot be negative"
                        ))
                    })?;
                    cost[b.index()] = Some(v);
                }
                other => return invalid(format!("unknown function `{other}`")),
            },
        }
    }

    // Grippers.
    for (i, name) in arm_names.iter().enumerate() {
        match (arm_empty[i], holding[i]) {
            (true, Some(b)) => {
                return invalid(format!(
                    "{name} is both empty and holding {}",
                    block_names[b.index()]
                ))
            }
            (false, None) => {
                return invalid(format!(
                    "{name} is neither empty ((arm-empty {name}) is missing) nor holding a block"
                ))
            }
            _ => {}
        }
    }
    // Each block in exactly one place.
    for (i, name) in block_names.iter().enumerate() {
        let b = BlockId(i as u32);
        let places = usize::from(on_table.contains(&b))
            + usize::from(below[i].is_some())
            + usize::from(held_by[i].is_some());
        if places != 1 {
            return invalid(format!(
                "{name} must be exactly one of on the table, on a block or held, but is {}",
                if places == 0 {
                    "none of them".to_string()
                } else {
                    format!("{places} of them")
                }
            ));
        }
        if held_by[i].is_some() && at[i].is_some() {
            return invalid(format!(
                "{name} is held, so (at {name} ...) must not be given"
            ));
        }
        if held_by[i].is_some() && clear[i] {
            return invalid(format!(
                "{name} is held, so (clear {name}) must not be given"
            ));
        }
    }
    // Towers, bottom up, in `on-table` order.
    let mut stacks: Vec<Vec<Vec<BlockId>>> = vec![Vec::new(); zones.len()];
    let mut placed = vec![false; nb];
    for &bottom in &on_table {
        let name = &block_names[bottom.index()];
        let Some(z) = at[bottom.index()] else {
            return invalid(format!(
                "{name} is on the table but (at {name} ...) is missing"
            ));
        };
        let mut tower = vec![bottom];
        placed[bottom.index()] = true;
        let mut cur = bottom;
        while let Some(t) = above[cur.index()] {
            let tn = &block_names[t.index()];
            match at[t.index()] {
                Some(tz) if tz == z => {}
                Some(tz) => {
                    return invalid(format!(
                        "(at {tn} {}): {tn} is in the tower of {name}, which is at {}",
                        zones[tz.index()].name,
                        zones[z.index()].name
                    ))
                }
                None => {
                    return invalid(format!(
                        "{tn} is in a tower at {} but (at {tn} {}) is missing; every block of a tower carries its zone",
                        zones[z.index()].name,
                        zones[z.index()].name
                    ))
                }
            }
            placed[t.index()] = true;
            tower.push(t);
            cur = t;
        }
        stacks[z.index()].push(tower);
    }
    if let Some(i) = (0..nb).find(|&i| !placed[i] && held_by[i].is_none()) {
        return invalid(format!(
            "{} is on a tower that never reaches the table (the `on` facts form a cycle)",
            block_names[i]
        ));
    }
    // `clear` exactly on the tops.
    for (i, name) in block_names.iter().enumerate() {
        let should = held_by[i].is_none() && above[i].is_none();
        if should && !clear[i] {
            return invalid(format!(
                "(clear {name}) is missing although nothing is on {name}"
            ));
        }
        if !should && clear[i] {
            let on = above[i].map_or("it is held".to_string(), |t| {
                format!("{} is on it", block_names[t.index()])
            });
            return invalid(format!("(clear {name}) is given but {on}"));
        }
    }

    let sizes = sizes_from_fits(&block_names, &fits)?;
    let mut blocks = Vec::new();
    for (i, name) in block_names.iter().enumerate() {
        let mut b = Block::new(BlockId(i as u32), name.clone());
        b.size = sizes[i];
        b.colour = Colour::for_index(i);
        b.fragile = fragile[i];
        b.move_cost = cost[i].ok_or_else(|| {
            ImportError::Invalid(format!(
                "(= (move-cost {name}) N) is missing; every block needs a move cost"
            ))
        })?;
        b.forbidden = (0..zones.len())
            .filter(|&z| !can_place[i][z])
            .map(|z| ZoneId(z as u32))
            .collect();
        blocks.push(b);
    }
    let arms = arm_names
        .iter()
        .enumerate()
        .map(|(i, n)| RobotArm {
            id: ArmId(i as u32),
            name: n.clone(),
            reach: reach[i].clone(),
        })
        .collect();
    let ws = Arc::new(Workspace::new(zones.clone(), arms, blocks)?);
    let world = World::new(ws, stacks, holding)
        .map_err(|e| ImportError::Invalid(format!("the initial state is not possible: {e}")))?;

    // The goal: a conjunction of fluent atoms.
    let mut atoms = Vec::new();
    collect_goal(&problem.goal, &mut atoms)?;
    let at_goal: BTreeMap<BlockId, ZoneId> = atoms
        .iter()
        .filter(|(p, _)| p == "at")
        .map(|(_, xs)| Ok((block(&xs[0])?, zone(&xs[1])?)))
        .collect::<Result<_, ImportError>>()?;
    let table_goal: BTreeSet<BlockId> = atoms
        .iter()
        .filter(|(p, _)| p == "on-table")
        .map(|(_, xs)| block(&xs[0]))
        .collect::<Result<_, _>>()?;
    let mut relations = Vec::new();
    for (p, xs) in &atoms {
        let text = atom_text(p, &xs.iter().map(String::as_str).collect::<Vec<_>>());
        let want = |n: usize| -> Result<(), ImportError> {
            if xs.len() == n {
                Ok(())
            } else {
                invalid(format!(
                    "goal atom {text} has {} arguments, not {n}",
                    xs.len()
                ))
            }
        };
        relations.push(match p.as_str() {
            "on" => {
                want(2)?;
                Relation::On {
                    top: block(&xs[0])?,
                    bottom: block(&xs[1])?,
                }
            }
            "on-table" => {
                want(1)?;
                let b = block(&xs[0])?;
                Relation::OnTable {
                    block: b,
                    zone: at_goal.get(&b).copied(),
                }
            }
            "at" => {
                want(2)?;
                let b = block(&xs[0])?;
                if table_goal.contains(&b) {
                    continue; // part of "b on zone"
                }
                Relation::At {
                    block: b,
                    zone: zone(&xs[1])?,
                }
            }
            "clear" => {
                want(1)?;
                Relation::Clear(block(&xs[0])?)
            }
            "arm-empty" => {
                want(1)?;
                Relation::ArmEmpty(arm(&xs[0])?)
            }
            "holding" => {
                want(2)?;
                Relation::Holding {
                    arm: arm(&xs[0])?,
                    block: block(&xs[1])?,
                }
            }
            "can-reach" | "can-place" | "fits-on" | "fragile" => {
                return invalid(format!(
                    "goal atom {text} is about a static predicate; the simulation's goals are about where blocks are"
                ))
            }
            other => return invalid(format!("unknown predicate `{other}` in goal atom {text}")),
        });
    }
    Ok(Scenario {
        name: problem.name.text.clone(),
        description: format!("imported from the PDDL problem {}", problem.name),
        world,
        goal: Goal::new(relations),
    })
}

/// Flattens a goal into its atoms; anything but a conjunction of positive
/// atoms is refused.
fn collect_goal(c: &Condition, out: &mut Vec<(String, Vec<String>)>) -> Result<(), ImportError> {
    match c {
        Condition::Atom(a) => {
            out.push((
                a.predicate.text.clone(),
                a.args.iter().map(|t| t.name().text.clone()).collect(),
            ));
            Ok(())
        }
        Condition::And(cs, _) => cs.iter().try_for_each(|c| collect_goal(c, out)),
        _ => invalid(
            "the goal must be a conjunction of atoms (no not, or, imply, quantifiers or equality): the simulation's goals are lists of relations".to_string(),
        ),
    }
}

/// Sizes 1, 2, ... such that `(x, y) ∈ fits` exactly when size(x) <=
/// size(y), for all x ≠ y; refused when the relation is not such an order.
fn sizes_from_fits(
    names: &[String],
    fits: &BTreeSet<(BlockId, BlockId)>,
) -> Result<Vec<u32>, ImportError> {
    let n = names.len();
    // How many blocks fit on each block: larger blocks carry more.
    let carried: Vec<usize> = (0..n)
        .map(|y| {
            (0..n)
                .filter(|&x| x != y && fits.contains(&(BlockId(x as u32), BlockId(y as u32))))
                .count()
        })
        .collect();
    let distinct: BTreeSet<usize> = carried.iter().copied().collect();
    let rank: BTreeMap<usize, u32> = distinct
        .into_iter()
        .enumerate()
        .map(|(i, c)| (c, i as u32 + 1))
        .collect();
    let sizes: Vec<u32> = carried.iter().map(|c| rank[c]).collect();
    for x in 0..n {
        for y in 0..n {
            if x == y {
                continue;
            }
            let given = fits.contains(&(BlockId(x as u32), BlockId(y as u32)));
            if given != (sizes[x] <= sizes[y]) {
                let fact = format!("(fits-on {} {})", names[x], names[y]);
                return invalid(if given {
                    format!(
                        "the fits-on facts cannot come from block sizes: {fact} is given, but it does not follow the order of the others"
                    )
                } else {
                    format!(
                        "the fits-on facts cannot come from block sizes: {fact} is missing (blocks of equal size fit on each other; of two blocks, at least one fits on the other)"
                    )
                });
            }
        }
    }
    Ok(sizes)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::pddl::export::{problem, problem_text};

    fn round_trip(s: &Scenario) -> Scenario {
        let text = problem_text(&s.world, &s.goal, &s.name);
        import_text(&text, "gen.pddl").unwrap()
    }

    #[test]
    fn the_default_scenario_comes_back() {
        let s = Scenario::default_scenario();
        let back = round_trip(&s);
        assert_eq!(back.world.all_stacks(), s.world.all_stacks());
        assert_eq!(back.goal.normalized(), s.goal.normalized());
        assert_eq!(
            problem(&back.world, &back.goal, &back.name),
            problem(&s.world, &s.goal, &s.name)
        );
    }

    const HEAD: &str = "(define (problem p) (:domain robot-arm-workshop)
  (:objects arm1 - arm a b - block t1 t2 - location)
  (:init (can-reach arm1 t1) (can-reach arm1 t2)
    (can-place a t1) (can-place a t2) (can-place b t1)
    (= (move-cost a) 1) (= (move-cost b) 4) (= (total-cost) 0)";

    fn import(init: &str, goal: &str) -> Result<Scenario, ImportError> {
        let text = format!("{HEAD}\n    {init})\n  (:goal (and {goal})))");
        import_text(&text, "hand.pddl")
    }

    fn refused(init: &str, goal: &str) -> String {
        import(init, goal).unwrap_err().to_string()
    }

    const GOOD: &str = "(arm-empty arm1) (on-table a) (at a t1) (on b a) (at b t1) (clear b) (fits-on a b) (fragile b)";

    #[test]
    fn a_hand_written_problem_loads() {
        let s = import(GOOD, "(on a b) (on-table b) (at b t1) (at a t1)").unwrap();
        let ws = s.workspace();
        assert_eq!(s.world.to_string(), "t1: [a b]\nt2: -\narm1: empty\n");
        assert_eq!(ws.blocks()[1].forbidden, vec![ZoneId(1)]);
        assert!(ws.blocks()[1].fragile);
        assert_eq!(ws.blocks()[1].move_cost, 4);
        // a fits on b but not b on a: a is smaller.
        assert_eq!((ws.blocks()[0].size, ws.blocks()[1].size), (1, 2));
        let goal: Vec<String> = s.goal.relations.iter().map(|r| r.describe(ws)).collect();
        assert_eq!(goal, ["a on b", "b on t1", "a at t1"]);
    }

    #[test]
    fn inconsistent_states_name_the_atom() {
        assert_eq!(
            refused(&GOOD.replace("(arm-empty arm1)", ""), ""),
            "arm1 is neither empty ((arm-empty arm1) is missing) nor holding a block"
        );
        assert_eq!(
            refused(&GOOD.replace("(at b t1)", ""), ""),
            "b is in a tower at t1 but (at b t1) is missing; every block of a tower carries its zone"
        );
        assert_eq!(
            refused(&GOOD.replace("(at b t1)", "(at b t2)"), ""),
            "(at b t2): b is in the tower of a, which is at t1"
        );
        assert_eq!(
            refused(&GOOD.replace("(clear b)", ""), ""),
            "(clear b) is missing although nothing is on b"
        );
        assert_eq!(
            refused(&format!("{GOOD} (clear a)"), ""),
            "(clear a) is given but b is on it"
        );
        assert_eq!(
            refused(&format!("{GOOD} (on-table b)"), ""),
            "b must be exactly one of on the table, on a block or held, but is 2 of them"
        );
        assert_eq!(
            refused(
                &GOOD.replace(
                    "(on-table a) (at a t1) (on b a) (at b t1) (clear b)",
                    "(on a b) (on b a) (clear a)"
                ),
                ""
            ),
            "a is on a tower that never reaches the table (the `on` facts form a cycle)"
        );
        assert_eq!(
            refused(
                &GOOD.replace("(arm-empty arm1)", "(arm-empty arm1) (holding arm1 a)"),
                ""
            ),
            "arm1 is both empty and holding a"
        );
    }

    #[test]
    fn goals_must_be_conjunctions_of_fluent_atoms() {
        assert_eq!(
            refused(GOOD, "(not (on b a))"),
            "the goal must be a conjunction of atoms (no not, or, imply, quantifiers or equality): the simulation's goals are lists of relations"
        );
        assert_eq!(
            refused(GOOD, "(fragile a)"),
            "goal atom (fragile a) is about a static predicate; the simulation's goals are about where blocks are"
        );
    }

    #[test]
    fn sizes_are_recovered_as_ranks() {
        let names: Vec<String> = ["p", "q", "r", "s"].map(String::from).to_vec();
        // Sizes 1, 3, 3, 7.
        let size = [1, 3, 3, 7];
        let fits: BTreeSet<(BlockId, BlockId)> = (0..4)
            .flat_map(|x| (0..4).map(move |y| (x, y)))
            .filter(|&(x, y)| x != y && size[x] <= size[y])
            .map(|(x, y)| (BlockId(x as u32), BlockId(y as u32)))
            .collect();
        assert_eq!(sizes_from_fits(&names, &fits).unwrap(), vec![1, 2, 2, 3]);
        let mut broken = fits.clone();
        // q and r (equal sizes) no longer fit either way: no sizes do that.
        broken.remove(&(BlockId(1), BlockId(2)));
        broken.remove(&(BlockId(2), BlockId(1)));
        assert_eq!(
            sizes_from_fits(&names, &broken).unwrap_err().to_string(),
            "the fits-on facts cannot come from block sizes: (fits-on q r) is missing (blocks of equal size fit on each other; of two blocks, at least one fits on the other)"
        );
        let mut cyclic = BTreeSet::new();
        cyclic.insert((BlockId(0), BlockId(1)));
        cyclic.insert((BlockId(1), BlockId(2)));
        cyclic.insert((BlockId(2), BlockId(0)));
        assert!(sizes_from_fits(&names[..3], &cyclic).is_err());
    }
}
