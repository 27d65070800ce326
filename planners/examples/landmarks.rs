//! Prints the landmark graph of a task, to compare with Fast Downward's
//! log ("Landmark graph contains N landmarks ... O orderings").
//!
//! `cargo run --release -p planners --example landmarks -- DOMAIN PROBLEM [rhw|hps|zg|hm1|bjolp] [list]`
//!
//! `rhw` is `lm_rhw()`, `hps` (the default) `lm_reasonable_orders_hps(lm_rhw())`,
//! `zg` `lm_zg()`, `hm1` `lm_hm(m=1)`, `bjolp` seq-opt-bjolp's
//! `lm_reasonable_orders_hps(lm_merged([lm_rhw(), lm_hm(m=1)]))`.
//! With `list`, every landmark (its props, `!` marking a goal) and every
//! ordering (`gn`, `nat`, `r`) is printed, one a line, sorted, so that two
//! runs can be compared with `diff`.

use planners::landmarks::{self, BaseFactory, LandmarkFactoryKind, Ordering};

fn main() -> Result<(), String> {
    let args: Vec<String> = std::env::args().collect();
    if args.len() < 3 {
        return Err("usage: landmarks DOMAIN PROBLEM [rhw|hps|zg|hm1|bjolp] [list]".into());
    }
    let read = |p: &str| std::fs::read_to_string(p).map_err(|e| format!("cannot read {p}: {e}"));
    let (dt, pt) = (read(&args[1])?, read(&args[2])?);
    let (domain, problem) = planners::pddl::parse_task(planners::PddlText {
        domain: &dt,
        domain_file: &args[1],
        problem: &pt,
        problem_file: &args[2],
    })
    .map_err(|d| d.to_string())?;
    let task = planners::ground::ground(&domain, &problem).map_err(|e| e.to_string())?;
    let kind = match args.get(3).map(String::as_str) {
        Some("rhw") => LandmarkFactoryKind::RHW,
        Some("zg") => LandmarkFactoryKind::single(BaseFactory::Zg, false),
        Some("hm1") => LandmarkFactoryKind::single(BaseFactory::Hm1, false),
        Some("bjolp") => LandmarkFactoryKind::BJOLP,
        _ => LandmarkFactoryKind::RHW_REASONABLE,
    };
    let t0 = std::time::Instant::now();
    let lms = landmarks::build(kind, &task);
    let g = &lms.graph;
    println!(
        "{kind}: {} landmarks, {} disjunctive, {} orderings ({} greedy-necessary, {} natural, {} reasonable) in {:?}",
        g.len(),
        g.num_disjunctive(),
        g.num_orderings(),
        g.num_orderings_of(Ordering::GreedyNecessary),
        g.num_orderings_of(Ordering::Natural),
        g.num_orderings_of(Ordering::Reasonable),
        t0.elapsed()
    );
    if args.iter().any(|a| a == "list") {
        let name = |id: usize| -> String {
            let lm = g.landmark(id);
            let props: Vec<String> = lm
                .props
                .iter()
                .map(|&p| match lms.fdr.prop_fact[p as usize] {
                    Some(f) => task.fact(f).to_string(),
                    None => format!("(none-of var{})", lms.fdr.var(p)),
                })
                .collect();
            format!("{}{}", if lm.in_goal { "!" } else { "" }, props.join(" | "))
        };
        let mut lines: Vec<String> = g
            .ids()
            .into_iter()
            .map(|id| format!("lm {}", name(id)))
            .collect();
        for id in g.ids() {
            for (&c, &t) in g.children(id) {
                let t = match t {
                    Ordering::GreedyNecessary => "gn",
                    Ordering::Natural => "nat",
                    Ordering::Reasonable => "r",
                };
                lines.push(format!("{} -{t}-> {}", name(id), name(c)));
            }
        }
        lines.sort();
        for l in lines {
            println!("{l}");
        }
    }
    Ok(())
}
