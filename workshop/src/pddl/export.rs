//! problem.pddl generation: the world and a goal as a PDDL problem of
//! `domain.pddl`.
//!
//! The problem is built as an AST ([`planners::pddl::ast::Problem`]) and
//! printed by the front end's printer, so the text always parses, and the
//! native backend can plan on the AST without printing at all. Name mapping
//! (every object keeps its scenario name):
//!
//! | simulation                          | PDDL                                   |
//! |-------------------------------------|----------------------------------------|
//! | arm, block, zone                    | objects of type `arm`, `block`, `location` |
//! | empty gripper / held block          | `(arm-empty a)` / `(holding a b)`      |
//! | tower bottom to top in zone `z`     | `(on-table b0) (at b0 z) (on b1 b0) (at b1 z) ... (clear top)` |
//! | arm reach                           | `(can-reach a z)` per reached zone     |
//! | forbidden zones                     | `(can-place b z)` for every *other* zone |
//! | sizes                               | `(fits-on x y)` for every pair x ≠ y with size(x) ≤ size(y) |
//! | fragile                             | `(fragile b)`                          |
//! | move cost                           | `(= (move-cost b) n)`, `(= (total-cost) 0)`, metric minimize |
//! | goal relations                      | a conjunction of atoms ([`Goal::facts`]) |
//! | travelling arm over zone `z`        | `(over a z)`, `(own-track a)` or `(on-rail a r)`, `(= (hop-cost a) n)` |
//! | arm that does not travel (with travel) | `(over a z)` for every zone of its reach |
//! | zones' order (with travel)          | `(adjacent z1 z2)` both ways for neighbours |
//! | travelling rail `r`                 | an object of type `rail`; `(vacant r z)` for every zone none of its arms is over |
//!
//! The `:init` lists facts arm by arm, then zone by zone and tower by tower
//! in display order, so the importer ([`crate::pddl::import`]) recovers
//! the towers in the same order. Shapes and colours are not expressed.
//!
//! Files are written atomically ([`write_atomically`]): a reader (Fast
//! Downward, an editor) never sees half a problem.

use std::io::Write;
use std::path::Path;
use std::sync::OnceLock;

use planners::pddl::ast::Domain;
use planners::pddl::ast::{
    Atom, Condition, FunctionTerm, InitEntry, Metric, Name, Problem, Span, Term, TypedName,
};

use crate::goal::Goal;
use crate::world::{Fact, Gripper, Workspace, World};

/// The text of `domain.pddl`, compiled in.
pub const DOMAIN_PDDL: &str = include_str!("../../../domain.pddl");

/// The name in `(define (domain ...))` of `domain.pddl`.
pub const DOMAIN_NAME: &str = "robot-arm-workshop";

/// The text of `domains/slots.pddl`, the domain of workshops with slotted
/// zones, compiled in.
pub const SLOTS_DOMAIN_PDDL: &str = include_str!("../../../domains/slots.pddl");

/// The name in `(define (domain ...))` of `domains/slots.pddl`.
pub const SLOTS_DOMAIN_NAME: &str = "robot-arm-workshop-slots";

/// The text of `domains/grippers.pddl`, the domain of workshops with a
/// two-gripper arm, compiled in.
pub const GRIPPERS_DOMAIN_PDDL: &str = include_str!("../../../domains/grippers.pddl");

/// The name in `(define (domain ...))` of `domains/grippers.pddl`.
pub const GRIPPERS_DOMAIN_NAME: &str = "robot-arm-workshop-grippers";

/// The text of `domains/travel.pddl`, the domain of workshops with a
/// travelling arm (with one or two grippers), compiled in.
pub const TRAVEL_DOMAIN_PDDL: &str = include_str!("../../../domains/travel.pddl");

/// The name in `(define (domain ...))` of `domains/travel.pddl`.
pub const TRAVEL_DOMAIN_NAME: &str = "robot-arm-workshop-travel";

/// The text of `domains/grippers-slots.pddl`, the domain of workshops with
/// a two-gripper arm and a slotted zone (and no travel), compiled in.
pub const GRIPPERS_SLOTS_DOMAIN_PDDL: &str = include_str!("../../../domains/grippers-slots.pddl");

/// The name in `(define (domain ...))` of `domains/grippers-slots.pddl`.
pub const GRIPPERS_SLOTS_DOMAIN_NAME: &str = "robot-arm-workshop-grippers-slots";

/// The text of `domains/travel-slots.pddl`, the domain of workshops with a
/// travelling arm (with one or two grippers) and a slotted zone, compiled
/// in.
pub const TRAVEL_SLOTS_DOMAIN_PDDL: &str = include_str!("../../../domains/travel-slots.pddl");

/// The name in `(define (domain ...))` of `domains/travel-slots.pddl`.
pub const TRAVEL_SLOTS_DOMAIN_NAME: &str = "robot-arm-workshop-travel-slots";

/// The domain, parsed once.
pub fn domain() -> &'static Domain {
    static DOMAIN: OnceLock<Domain> = OnceLock::new();
    DOMAIN.get_or_init(|| {
        // The embedded file is fixed at compile time and parsed by the tests
        // of this module, so failing here is a build defect, not bad input.
        planners::pddl::parse_domain(DOMAIN_PDDL, "domain.pddl")
            .unwrap_or_else(|d| panic!("domain.pddl does not parse: {d}"))
    })
}

/// `domains/slots.pddl`, parsed once.
pub fn slots_domain() -> &'static Domain {
    static DOMAIN: OnceLock<Domain> = OnceLock::new();
    DOMAIN.get_or_init(|| {
        // As for domain(): a compile-time file the tests parse.
        planners::pddl::parse_domain(SLOTS_DOMAIN_PDDL, "domains/slots.pddl")
            .unwrap_or_else(|d| panic!("domains/slots.pddl does not parse: {d}"))
    })
}

/// `domains/grippers.pddl`, parsed once.
pub fn grippers_domain() -> &'static Domain {
    static DOMAIN: OnceLock<Domain> = OnceLock::new();
    DOMAIN.get_or_init(|| {
        // As for domain(): a compile-time file the tests parse.
        planners::pddl::parse_domain(GRIPPERS_DOMAIN_PDDL, "domains/grippers.pddl")
            .unwrap_or_else(|d| panic!("domains/grippers.pddl does not parse: {d}"))
    })
}

/// `domains/travel.pddl`, parsed once.
pub fn travel_domain() -> &'static Domain {
    static DOMAIN: OnceLock<Domain> = OnceLock::new();
    DOMAIN.get_or_init(|| {
        // As for domain(): a compile-time file the tests parse.
        planners::pddl::parse_domain(TRAVEL_DOMAIN_PDDL, "domains/travel.pddl")
            .unwrap_or_else(|d| panic!("domains/travel.pddl does not parse: {d}"))
    })
}

/// `domains/grippers-slots.pddl`, parsed once.
pub fn grippers_slots_domain() -> &'static Domain {
    static DOMAIN: OnceLock<Domain> = OnceLock::new();
    DOMAIN.get_or_init(|| {
        // As for domain(): a compile-time file the tests parse.
        planners::pddl::parse_domain(GRIPPERS_SLOTS_DOMAIN_PDDL, "domains/grippers-slots.pddl")
            .unwrap_or_else(|d| panic!("domains/grippers-slots.pddl does not parse: {d}"))
    })
}

/// `domains/travel-slots.pddl`, parsed once.
pub fn travel_slots_domain() -> &'static Domain {
    static DOMAIN: OnceLock<Domain> = OnceLock::new();
    DOMAIN.get_or_init(|| {
        // As for domain(): a compile-time file the tests parse.
        planners::pddl::parse_domain(TRAVEL_SLOTS_DOMAIN_PDDL, "domains/travel-slots.pddl")
            .unwrap_or_else(|d| panic!("domains/travel-slots.pddl does not parse: {d}"))
    })
}

/// A row of [`domain_table`]: the file's repository path, its domain name
/// and the function that parses it once.
type DomainRow = (&'static str, &'static str, fn() -> &'static Domain);

/// The repository's domain files: path, domain name and the parsed domain,
/// one per combination of the features travel (which includes two-gripper
/// arms), two grippers and slots, indexed as [`domain_index`] says.
fn domain_table() -> [DomainRow; 6] {
    [
        ("domain.pddl", DOMAIN_NAME, domain),
        ("domains/slots.pddl", SLOTS_DOMAIN_NAME, slots_domain),
        (
            "domains/grippers.pddl",
            GRIPPERS_DOMAIN_NAME,
            grippers_domain,
        ),
        (
            "domains/grippers-slots.pddl",
            GRIPPERS_SLOTS_DOMAIN_NAME,
            grippers_slots_domain,
        ),
        ("domains/travel.pddl", TRAVEL_DOMAIN_NAME, travel_domain),
        (
            "domains/travel-slots.pddl",
            TRAVEL_SLOTS_DOMAIN_NAME,
            travel_slots_domain,
        ),
    ]
}

/// The row of [`domain_table`] for `ws`'s features: travel (with one or two
/// grippers) picks a travel domain, else two grippers a gripper domain,
/// else the plain one; slots pick the `-slots` or `slots` variant of it.
fn domain_index(ws: &Workspace) -> usize {
    let family = if ws.has_travel() {
        4
    } else if ws.has_two_grippers() {
        2
    } else {
        0
    };
    family + usize::from(ws.has_slots())
}

/// The domain the problems of `ws` are written for, one per combination of
/// features: `domain.pddl` without any, `domains/slots.pddl`,
/// `domains/grippers.pddl` and `domains/grippers-slots.pddl` without travel,
/// `domains/travel.pddl` and `domains/travel-slots.pddl` when some arm
/// travels (with one or two grippers).
pub fn domain_for(ws: &Workspace) -> &'static Domain {
    (domain_table()[domain_index(ws)].2)()
}

/// The repository path of [`domain_for`]'s file, such as `domain.pddl` or
/// `domains/travel-slots.pddl`.
pub fn domain_file_for(ws: &Workspace) -> &'static str {
    domain_table()[domain_index(ws)].0
}

/// The robot-arm domain called `name` (`robot-arm-workshop`,
/// `robot-arm-workshop-slots`, `robot-arm-workshop-grippers`,
/// `robot-arm-workshop-grippers-slots`, `robot-arm-workshop-travel` or
/// `robot-arm-workshop-travel-slots`).
pub fn domain_named(name: &str) -> Option<&'static Domain> {
    domain_table()
        .into_iter()
        .find(|(_, n, _)| *n == name)
        .map(|(_, _, d)| d())
}

/// The name of the count object for `n` free slots: `count0`, `count1`...
pub fn count_name(n: u32) -> String {
    format!("count{n}")
}

/// `name` turned into a valid PDDL name: lower case, other characters
/// replaced by `-`, prefixed with `p-` unless it starts with a letter.
pub fn pddl_name(name: &str) -> String {
    let mut s: String = name
        .to_lowercase()
        .chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() || c == '-' || c == '_' {
                c
            } else {
                '-'
            }
        })
        .collect();
    if !s.starts_with(|c: char| c.is_ascii_lowercase()) {
        s.insert_str(0, "p-");
    }
    s
}

fn atom(predicate: &str, args: &[&str]) -> Atom {
    Atom::ground(predicate, args)
}

fn fact_atom(world: &World, f: &Fact) -> Atom {
    let ws = world.workspace();
    let (b, a, z) = (
        |id| ws.block_name(id),
        |id| ws.arm_name(id),
        |id| ws.zone_name(id),
    );
    match *f {
        Fact::ArmEmpty(arm) => atom("arm-empty", &[&a(arm)]),
        Fact::Holding(arm, blk) => atom("holding", &[&a(arm), &b(blk)]),
        Fact::OnTable(blk) => atom("on-table", &[&b(blk)]),
        Fact::On(x, y) => atom("on", &[&b(x), &b(y)]),
        Fact::Clear(blk) => atom("clear", &[&b(blk)]),
        Fact::At(blk, zone) => atom("at", &[&b(blk), &z(zone)]),
        Fact::FreeSlots(zone) => atom(
            "free-slots",
            &[&z(zone), &count_name(world.free_slots(zone).unwrap_or(0))],
        ),
        Fact::GripperFree(arm, g) => atom(&format!("free-{}", g.name()), &[&a(arm)]),
        Fact::InGripper(arm, g, blk) => atom(&format!("in-{}", g.name()), &[&a(arm), &b(blk)]),
        Fact::LeftBusy(arm) => atom("busy-left", &[&a(arm)]),
        Fact::Over(arm, zone) => atom("over", &[&a(arm), &z(zone)]),
        Fact::Vacant(r, zone) => atom(
            "vacant",
            &[&crate::world::state::rail_name(ws, r), &z(zone)],
        ),
    }
}

/// The fluent `:init` facts in display order (see the module docs).
fn ordered_facts(world: &World) -> Vec<Fact> {
    let ws = world.workspace();
    let mut facts = Vec::new();
    for arm in ws.arms() {
        if let Some([left, right]) = world.grippers(arm.id) {
            facts.push(match left {
                Some(b) => Fact::InGripper(arm.id, Gripper::Left, b),
                None => Fact::GripperFree(arm.id, Gripper::Left),
            });
            if left.is_some() {
                facts.push(Fact::LeftBusy(arm.id));
            }
            facts.push(match right {
                Some(b) => Fact::InGripper(arm.id, Gripper::Right, b),
                None => Fact::GripperFree(arm.id, Gripper::Right),
            });
            continue;
        }
        facts.push(match world.held(arm.id) {
            Some(b) => Fact::Holding(arm.id, b),
            None => Fact::ArmEmpty(arm.id),
        });
    }
    facts.extend(world.travel_facts());
    for zone in ws.zones() {
        for tower in world.stacks(zone.id) {
            for (level, &b) in tower.iter().enumerate() {
                facts.push(if level == 0 {
                    Fact::OnTable(b)
                } else {
                    Fact::On(b, tower[level - 1])
                });
                facts.push(Fact::At(b, zone.id));
            }
            if let Some(&top) = tower.last() {
                facts.push(Fact::Clear(top));
            }
        }
        if zone.slots.is_some() {
            facts.push(Fact::FreeSlots(zone.id));
        }
    }
    facts
}

fn value(function: &str, args: &[&str], value: i64) -> InitEntry {
    InitEntry::FunctionValue {
        term: FunctionTerm {
            function: Name::new(function),
            args: args.iter().map(|a| Term::Constant(Name::new(*a))).collect(),
            span: Span::default(),
        },
        value,
        span: Span::default(),
    }
}

/// The static facts of `domains/travel.pddl`: each arm's track, the arms
/// that do not travel over every zone of their reach, and the zones'
/// adjacency both ways.
fn travel_statics(ws: &Workspace) -> Vec<InitEntry> {
    let mut init = Vec::new();
    for arm in ws.arms() {
        if !arm.travels() {
            for &z in &arm.reach {
                init.push(InitEntry::Atom(atom(
                    "over",
                    &[&arm.name, &ws.zone_name(z)],
                )));
            }
        } else if let Some(r) = ws.travel_rail_of(arm.id) {
            init.push(InitEntry::Atom(atom(
                "on-rail",
                &[&arm.name, &ws.rails()[r].name],
            )));
        } else {
            init.push(InitEntry::Atom(atom("own-track", &[&arm.name])));
        }
    }
    for pair in ws.zones().windows(2) {
        let (l, r) = (&pair[0].name, &pair[1].name);
        init.push(InitEntry::Atom(atom("adjacent", &[l, r])));
        init.push(InitEntry::Atom(atom("adjacent", &[r, l])));
    }
    init
}

/// The static `:init` entries of `ws`'s problem: reach, placement,
/// sizes, fragility, small blocks, the slot counts, travel, and the costs
/// (ending with `(= (total-cost) 0)`).
fn static_facts(ws: &Workspace) -> Vec<InitEntry> {
    let slotted = ws.has_slots();
    let mut init = Vec::new();
    for arm in ws.arms() {
        for &z in &arm.reach {
            init.push(InitEntry::Atom(atom(
                "can-reach",
                &[&arm.name, &ws.zone_name(z)],
            )));
        }
    }
    for b in ws.blocks() {
        for z in ws.zones() {
            if b.may_be_in(z.id) {
                init.push(InitEntry::Atom(atom("can-place", &[&b.name, &z.name])));
            }
        }
    }
    for top in ws.blocks() {
        for bottom in ws.blocks() {
            if ws.fits_on(top.id, bottom.id) {
                init.push(InitEntry::Atom(atom("fits-on", &[&top.name, &bottom.name])));
            }
        }
    }
    for b in ws.blocks().iter().filter(|b| b.fragile) {
        init.push(InitEntry::Atom(atom("fragile", &[&b.name])));
    }
    if ws.has_two_grippers() {
        for b in ws.blocks().iter().filter(|b| b.small) {
            init.push(InitEntry::Atom(atom("small", &[&b.name])));
        }
    }
    if ws.has_travel() {
        init.extend(travel_statics(ws));
    }
    if slotted {
        for z in ws.zones().iter().filter(|z| z.slots.is_none()) {
            init.push(InitEntry::Atom(atom("unlimited", &[&z.name])));
        }
        for n in 0..ws.max_slots() {
            init.push(InitEntry::Atom(atom(
                "next",
                &[&count_name(n), &count_name(n + 1)],
            )));
        }
    }
    for b in ws.blocks() {
        // Move costs are u64 in the model; the AST stores i64. Costs beyond
        // i64::MAX are clamped (no real scenario comes near).
        let cost = i64::try_from(b.move_cost).unwrap_or(i64::MAX);
        init.push(value("move-cost", &[&b.name], cost));
    }
    for arm in ws.arms() {
        if let Some(t) = arm.travel {
            let cost = i64::try_from(t.hop_cost).unwrap_or(i64::MAX);
            init.push(value("hop-cost", &[&arm.name], cost));
        }
    }
    init.push(value("total-cost", &[], 0));
    init
}

/// The problem of reaching `goal` from `world`, named `name` (made a valid
/// PDDL name by [`pddl_name`]).
pub fn problem(world: &World, goal: &Goal, name: &str) -> Problem {
    let ws = world.workspace();
    let mut objects = Vec::new();
    objects.extend(ws.arms().iter().map(|a| TypedName::new(&a.name, "arm")));
    objects.extend(ws.blocks().iter().map(|b| TypedName::new(&b.name, "block")));
    objects.extend(
        ws.zones()
            .iter()
            .map(|z| TypedName::new(&z.name, "location")),
    );
    let slotted = ws.has_slots();
    if slotted {
        objects.extend((0..=ws.max_slots()).map(|n| TypedName::new(count_name(n), "count")));
    }
    for (r, rail) in ws.rails().iter().enumerate() {
        if ws.rail_travels(r) {
            objects.push(TypedName::new(&rail.name, "rail"));
        }
    }

    let mut init: Vec<InitEntry> = ordered_facts(world)
        .iter()
        .map(|f| InitEntry::Atom(fact_atom(world, f)))
        .collect();
    init.extend(static_facts(ws));

    // Goal atoms in the order the relations were written, without repeats.
    let mut seen = std::collections::HashSet::new();
    let goal_atoms: Vec<Condition> = goal
        .relations
        .iter()
        .flat_map(|r| r.facts())
        .filter(|f| seen.insert(*f))
        .map(|f| Condition::Atom(fact_atom(world, &f)))
        .collect();

    Problem {
        name: Name::new(pddl_name(name)),
        domain_name: Name::new(domain_for(ws).name.as_str()),
        requirements: Vec::new(),
        objects,
        init,
        goal: Condition::And(goal_atoms, Span::default()),
        metric: Some(Metric {
            span: Span::default(),
        }),
        span: Span::default(),
    }
}

/// The problem as PDDL text, with a header comment.
pub fn problem_text(world: &World, goal: &Goal, name: &str) -> String {
    let ws = world.workspace();
    format!(
        "; Generated by armplan from the simulation state; domain: {} ({}).\n{}",
        domain_file_for(ws),
        domain_for(ws).name,
        planners::pddl::print_problem(&problem(world, goal, name))
    )
}

/// Writes `contents` to `path` atomically: into a temporary file in the
/// same directory, flushed to disk, then renamed over `path`, so that a
/// crash leaves the old file or the new one, never half of one.
///
/// A new file gets the mode `open(2)` gives under the process's umask
/// (0644 under the usual 022), as any file a Unix tool creates; a file
/// that is replaced keeps its mode. Every file the project writes goes
/// through here.
pub fn write_atomically(path: &Path, contents: impl AsRef<[u8]>) -> std::io::Result<()> {
    use std::sync::atomic::{AtomicU64, Ordering};
    // Unique per write within the process, so that threads writing the
    // same file do not share a temporary file.
    static WRITES: AtomicU64 = AtomicU64::new(0);
    let dir = match path.parent() {
        Some(d) if !d.as_os_str().is_empty() => d.to_path_buf(),
        _ => std::path::PathBuf::from("."),
    };
    let file_name = path.file_name().ok_or_else(|| {
        std::io::Error::new(std::io::ErrorKind::InvalidInput, "the path names no file")
    })?;
    let tmp = dir.join(format!(
        ".{}.{}.{}.tmp",
        file_name.to_string_lossy(),
        std::process::id(),
        WRITES.fetch_add(1, Ordering::Relaxed)
    ));
    let result = (|| {
        let mut f = std::fs::File::create(&tmp)?;
        f.write_all(contents.as_ref())?;
        if let Ok(old) = std::fs::metadata(path) {
            f.set_permissions(old.permissions())?;
        }
        f.sync_all()?;
        std::fs::rename(&tmp, path)
    })();
    if result.is_err() {
        // Best effort: do not leave the temporary file behind.
        let _ = std::fs::remove_file(&tmp);
    }
    result
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scenario::Scenario;

    #[test]
    fn the_domain_parses_with_the_four_actions() {
        let d = domain();
        assert_eq!(d.name.text, DOMAIN_NAME);
        let names: Vec<&str> = d.actions.iter().map(|a| a.name.as_str()).collect();
        assert_eq!(names, ["pick-up", "put-down", "stack", "unstack"]);
        for a in &d.actions {
            let kind = crate::world::ActionKind::from_pddl_name(a.name.as_str()).unwrap();
            assert_eq!(a.parameters.len(), kind.arity(), "{}", a.name);
        }
    }

    #[test]
    fn the_travel_domain_adds_the_moves_to_the_gripper_domain() {
        let d = travel_domain();
        assert_eq!(d.name.text, TRAVEL_DOMAIN_NAME);
        let names: Vec<&str> = d.actions.iter().map(|a| a.name.as_str()).collect();
        let grippers: Vec<&str> = grippers_domain()
            .actions
            .iter()
            .map(|a| a.name.as_str())
            .collect();
        assert_eq!(names[..grippers.len()], grippers[..]);
        assert_eq!(names[grippers.len()..], ["move", "move-on-rail"]);
        assert_eq!(domain_named(TRAVEL_DOMAIN_NAME), Some(d));
        let s = Scenario::from_toml(
            "name = \"t\"\ntravel = true\n[[zones]]\nname = \"t1\"\n[[arms]]\nname = \"arm1\"\n",
        )
        .unwrap();
        assert_eq!(domain_for(s.workspace()), d);
        assert_eq!(domain_file_for(s.workspace()), "domains/travel.pddl");
    }

    #[test]
    fn names_become_pddl_names() {
        assert_eq!(pddl_name("Five blocks, two arms"), "five-blocks--two-arms");
        assert_eq!(pddl_name("3-stack"), "p-3-stack");
        assert_eq!(pddl_name("ok_name"), "ok_name");
    }

    #[test]
    fn the_default_problem_is_the_assignment_example_with_statics() {
        let s = Scenario::default_scenario();
        let text = problem_text(&s.world, &s.goal, &s.name);
        let p = planners::pddl::parse_problem(&text, "gen").unwrap();
        planners::pddl::check_problem(domain(), &p, &text, "gen").unwrap();
        assert_eq!(p, problem(&s.world, &s.goal, &s.name));
        let init: Vec<String> = p
            .init
            .iter()
            .filter_map(|e| match e {
                InitEntry::Atom(a) => Some(
                    std::iter::once(a.predicate.text.clone())
                        .chain(a.args.iter().map(|t| t.name().text.clone()))
                        .collect::<Vec<_>>()
                        .join(" "),
                ),
                _ => None,
            })
            .take(13)
            .collect();
        assert_eq!(
            init,
            [
                "arm-empty arm1",
                "arm-empty arm2",
                "on-table block_b",
                "at block_b table1",
                "on block_a block_b",
                "at block_a table1",
                "clear block_a",
                "on-table block_c",
                "at block_c table1",
                "clear block_c",
                "on-table block_e",
                "at block_e table2",
                "on block_d block_e",
            ]
        );
        // 2 arms x 3 zones reach, 5 x 3 can-place, 5 x 4 fits-on (all size
        // 1), 5 move costs, total-cost.
        let count = |pred: &str| {
            p.init
                .iter()
                .filter(|e| matches!(e, InitEntry::Atom(a) if a.predicate.text == pred))
                .count()
        };
        assert_eq!(count("can-reach"), 6);
        assert_eq!(count("can-place"), 15);
        assert_eq!(count("fits-on"), 20);
        assert_eq!(count("fragile"), 0);
        assert_eq!(p.init.len(), 15 + 6 + 15 + 20 + 5 + 1);
        assert!(text.contains("(:goal (and\n"), "{text}");
        assert!(text.contains("(on-table block_e)"));
        assert!(text.contains("(at block_e table3)"));
        assert!(text.contains("(:metric minimize (total-cost))"));
    }

    #[test]
    fn files_are_replaced_atomically() {
        let dir = std::env::temp_dir().join(format!("armplan-gen-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("problem.pddl");
        write_atomically(&path, "old").unwrap();
        write_atomically(&path, "new").unwrap();
        assert_eq!(std::fs::read_to_string(&path).unwrap(), "new");
        let leftovers: Vec<_> = std::fs::read_dir(&dir)
            .unwrap()
            .map(|e| e.unwrap().file_name())
            .collect();
        assert_eq!(leftovers.len(), 1, "{leftovers:?}");
        assert!(write_atomically(&dir.join("missing/problem.pddl"), "x").is_err());
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
