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
//! Problems of the assignment's sample domain `blocks-world`
//! ([`crate::pddl::assignment`]) are imported too ([`Dialect::Assignment`]):
//! that domain has no reach, zones restrictions, sizes or costs, so every
//! arm reaches every zone, every block fits anywhere and costs 1, and only
//! the bottom block of a tower needs `(at b z)`. [`Imported::notice`] says
//! so to the user.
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

/// The atom `text` has `n` arguments.
fn want(text: &str, xs: &[&str], n: usize) -> Result<(), ImportError> {
    if xs.len() == n {
        Ok(())
    } else {
        invalid(format!("{text} has {} arguments, not {n}", xs.len()))
    }
}

/// Which domain a problem is written for.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Dialect {
    /// `domain.pddl` (robot-arm-workshop): every fact of the model is given.
    Workshop,
    /// The assignment's sample domain `blocks-world`
    /// ([`crate::pddl::assignment`]): no reach, no forbidden zones, no sizes,
    /// no costs, `at` only on the bottom block of a tower, and a `clear` that
    /// pick-up does not delete.
    Assignment,
}

/// An imported problem: the scenario and, for the assignment's domain, what
/// the robot-arm model adds to it.
#[derive(Clone, Debug)]
pub struct Imported {
    /// The problem's world and goal, named after the problem.
    pub scenario: Scenario,
    /// The domain the problem is written for.
    pub dialect: Dialect,
    /// What the model assumes that the problem does not say; `None` for a
    /// problem of `domain.pddl`, which says everything.
    pub notice: Option<&'static str>,
}

/// Parses `text` as a problem of `domain.pddl`, checks it against the
/// domain and imports it.
pub fn import_text(text: &str, file: &str) -> Result<Scenario, ImportError> {
    import(text, file).map(|i| i.scenario)
}

/// Parses `text` as a problem of `domain.pddl` or of the assignment's
/// `blocks-world` domain (chosen by its `(:domain ...)`), checks it against
/// that domain and imports it.
pub fn import(text: &str, file: &str) -> Result<Imported, ImportError> {
    let problem = planners::pddl::parse_problem(text, file)?;
    let (domain, dialect) = if problem.domain_name.as_str() == crate::pddl::assignment::DOMAIN_NAME
    {
        (crate::pddl::assignment::domain(), Dialect::Assignment)
    } else {
        let named = crate::pddl::export::domain_named(problem.domain_name.as_str());
        (
            named.unwrap_or_else(crate::pddl::export::domain),
            Dialect::Workshop,
        )
    };
    planners::pddl::check_problem(domain, &problem, text, file)?;
    let scenario = import_problem_as(&problem, dialect)?;
    Ok(Imported {
        scenario,
        dialect,
        notice: (dialect == Dialect::Assignment).then_some(crate::pddl::assignment::NOTICE),
    })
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
    if crate::pddl::export::domain_named(domain.name.as_str()).is_none() {
        return invalid(format!(
            "the domain is `{}`, not the robot-arm domain `{}`",
            domain.name,
            crate::pddl::export::DOMAIN_NAME
        ));
    }
    import_problem_as(problem, Dialect::Workshop)
}

fn import_problem_as(problem: &Problem, dialect: Dialect) -> Result<Scenario, ImportError> {
    let objects = Objects::of(problem)?;
    let init = InitFacts::read(&objects, problem, dialect)?;
    init.check_grippers(&objects)?;
    init.check_places(&objects, dialect)?;
    let stacks = init.towers(&objects, dialect)?;
    init.check_clear(&objects, dialect)?;
    let ws = Arc::new(workspace(&objects, &init, &stacks)?);
    let right = init.right_grippers();
    let world = World::with_right_grippers(ws, stacks, init.left_grippers(), right)
        .map_err(|e| ImportError::Invalid(format!("the initial state is not possible: {e}")))?;
    init.check_vacant(&objects, &world)?;
    let goal = read_goal(&objects, &problem.goal)?;
    Ok(Scenario {
        name: problem.name.text.clone(),
        description: match dialect {
            Dialect::Workshop => format!("imported from the PDDL problem {}", problem.name),
            Dialect::Assignment => format!(
                "imported from the PDDL problem {} of the assignment's blocks-world domain",
                problem.name
            ),
        },
        world,
        goal,
    })
}

/// The problem's objects by type, in declaration order.
struct Objects {
    zones: Vec<Zone>,
    arm_names: Vec<String>,
    block_names: Vec<String>,
    zone_ix: HashMap<String, ZoneId>,
    arm_ix: HashMap<String, ArmId>,
    block_ix: HashMap<String, BlockId>,
    /// The count objects of `domains/slots.pddl` (`count0`, `count1`...),
    /// by name, with the number each one names.
    counts: HashMap<String, u32>,
    /// The rail objects of `domains/travel.pddl`, in declaration order.
    rails: Vec<String>,
}

impl Objects {
    fn of(problem: &Problem) -> Result<Objects, ImportError> {
        let mut zones = Vec::new();
        let mut arm_names = Vec::new();
        let mut block_names = Vec::new();
        let mut counts = HashMap::new();
        let mut rails = Vec::new();
        for o in &problem.objects {
            let ty = o.ty.names().first().map_or("object", |n| n.as_str());
            match ty {
                "arm" => arm_names.push(o.name.text.clone()),
                "block" => block_names.push(o.name.text.clone()),
                "location" => {
                    zones.push(Zone::new(ZoneId(zones.len() as u32), o.name.text.clone()))
                }
                "count" => {
                    let n = o
                        .name
                        .text
                        .strip_prefix("count")
                        .and_then(|d| d.parse::<u32>().ok())
                        .filter(|_| crate::world::is_count_name(&o.name.text));
                    let Some(n) = n else {
                        return invalid(format!(
                            "count object `{}` must be called count0, count1, ...: the name gives its number",
                            o.name
                        ));
                    };
                    counts.insert(o.name.text.clone(), n);
                }
                "rail" => rails.push(o.name.text.clone()),
                other => {
                    return invalid(format!(
                        "object `{}` has type `{other}`; objects must be arms, blocks or locations",
                        o.name
                    ))
                }
            }
        }
        Ok(Objects {
            zone_ix: zones.iter().map(|z| (z.name.clone(), z.id)).collect(),
            arm_ix: (0..arm_names.len())
                .map(|i| (arm_names[i].clone(), ArmId(i as u32)))
                .collect(),
            block_ix: (0..block_names.len())
                .map(|i| (block_names[i].clone(), BlockId(i as u32)))
                .collect(),
            zones,
            arm_names,
            block_names,
            counts,
            rails,
        })
    }

    fn count(&self, n: &str) -> Result<u32, ImportError> {
        self.counts
            .get(n)
            .copied()
            .ok_or_else(|| ImportError::Invalid(format!("`{n}` is not a count")))
    }

    // check_problem has verified types and arities, so these lookups only
    // fail on problems built in code without checking.
    fn zone(&self, n: &str) -> Result<ZoneId, ImportError> {
        self.zone_ix
            .get(n)
            .copied()
            .ok_or_else(|| ImportError::Invalid(format!("`{n}` is not a location")))
    }

    fn rail(&self, n: &str) -> Result<usize, ImportError> {
        self.rails
            .iter()
            .position(|r| r == n)
            .ok_or_else(|| ImportError::Invalid(format!("`{n}` is not a rail")))
    }

    fn arm(&self, n: &str) -> Result<ArmId, ImportError> {
        self.arm_ix
            .get(n)
            .copied()
            .ok_or_else(|| ImportError::Invalid(format!("`{n}` is not an arm")))
    }

    fn block(&self, n: &str) -> Result<BlockId, ImportError> {
        self.block_ix
            .get(n)
            .copied()
            .ok_or_else(|| ImportError::Invalid(format!("`{n}` is not a block")))
    }

    fn block_name(&self, b: BlockId) -> &str {
        &self.block_names[b.index()]
    }
}

/// The `:init` section, fact by fact.
struct InitFacts {
    arm_empty: Vec<bool>,
    holding: Vec<Option<BlockId>>,
    held_by: Vec<Option<ArmId>>,
    /// Bottom blocks, in `:init` order.
    on_table: Vec<BlockId>,
    below: Vec<Option<BlockId>>,
    above: Vec<Option<BlockId>>,
    clear: Vec<bool>,
    at: Vec<Option<ZoneId>>,
    reach: Vec<Vec<ZoneId>>,
    can_place: Vec<Vec<bool>>,
    fits: BTreeSet<(BlockId, BlockId)>,
    fragile: Vec<bool>,
    cost: Vec<Option<u64>>,
    /// `(free-slots z n)`, per zone.
    free_slots: Vec<Option<u32>>,
    /// `(unlimited z)`, per zone.
    unlimited: Vec<bool>,
    /// `(next m n)` pairs.
    next: BTreeSet<(u32, u32)>,
    /// Per arm, `(free-left a)` and `(free-right a)` of
    /// `domains/grippers.pddl`.
    free: Vec<[bool; 2]>,
    /// Per arm, the blocks of `(in-left a b)` and `(in-right a b)`.
    in_gripper: Vec<[Option<BlockId>; 2]>,
    /// Per arm, `(busy-left a)`.
    busy_left: Vec<bool>,
    /// Per block, `(small b)`.
    small: Vec<bool>,
    /// Per arm, the zones of `(over a z)` (`domains/travel.pddl`).
    over: Vec<Vec<ZoneId>>,
    /// `(vacant r z)` pairs, by rail index.
    vacant: BTreeSet<(usize, ZoneId)>,
    /// `(adjacent z1 z2)` pairs.
    adjacent: BTreeSet<(ZoneId, ZoneId)>,
    /// Per arm, `(own-track a)`.
    own_track: Vec<bool>,
    /// Per arm, the rail of `(on-rail a r)`.
    on_rail: Vec<Option<usize>>,
    /// Per arm, `(= (hop-cost a) n)`.
    hop_cost: Vec<Option<u64>>,
}

impl InitFacts {
    fn read(
        objects: &Objects,
        problem: &Problem,
        dialect: Dialect,
    ) -> Result<InitFacts, ImportError> {
        let (na, nb, nz) = (
            objects.arm_names.len(),
            objects.block_names.len(),
            objects.zones.len(),
        );
        let mut init = InitFacts {
            arm_empty: vec![false; na],
            holding: vec![None; na],
            held_by: vec![None; nb],
            on_table: Vec::new(),
            below: vec![None; nb],
            above: vec![None; nb],
            clear: vec![false; nb],
            at: vec![None; nb],
            reach: vec![Vec::new(); na],
            can_place: vec![vec![false; nz]; nb],
            fits: BTreeSet::new(),
            fragile: vec![false; nb],
            cost: vec![None; nb],
            free_slots: vec![None; nz],
            unlimited: vec![false; nz],
            next: BTreeSet::new(),
            free: vec![[false; 2]; na],
            in_gripper: vec![[None; 2]; na],
            busy_left: vec![false; na],
            small: vec![false; nb],
            over: vec![Vec::new(); na],
            vacant: BTreeSet::new(),
            adjacent: BTreeSet::new(),
            own_track: vec![false; na],
            on_rail: vec![None; na],
            hop_cost: vec![None; na],
        };
        if dialect == Dialect::Assignment {
            init.assume_assignment_statics(nz);
        }
        for entry in &problem.init {
            match entry {
                InitEntry::Atom(a) => {
                    let xs = args(&a.args);
                    init.atom(objects, a.predicate.as_str(), &xs)?;
                }
                InitEntry::FunctionValue { term, value, .. } => {
                    init.function_value(objects, term.function.as_str(), &args(&term.args), *value)?
                }
            }
        }
        Ok(init)
    }

    /// What `domain.pddl` states and `blocks-world` does not: every arm
    /// reaches every zone, every block may go anywhere and on any other
    /// (equal sizes), nothing is fragile, every move costs 1.
    fn assume_assignment_statics(&mut self, zones: usize) {
        let nb = self.at.len();
        for r in &mut self.reach {
            *r = (0..zones).map(|z| ZoneId(z as u32)).collect();
        }
        for c in &mut self.can_place {
            c.iter_mut().for_each(|p| *p = true);
        }
        for x in 0..nb {
            for y in (0..nb).filter(|&y| y != x) {
                self.fits.insert((BlockId(x as u32), BlockId(y as u32)));
            }
        }
        self.cost.iter_mut().for_each(|c| *c = Some(1));
    }

    /// One `:init` atom: the fluents of blocks and one-gripper arms here,
    /// the other predicates by group ([`InitFacts::static_atom`] and on).
    fn atom(&mut self, o: &Objects, predicate: &str, xs: &[&str]) -> Result<(), ImportError> {
        let text = atom_text(predicate, xs);
        match predicate {
            "arm-empty" => {
                want(&text, xs, 1)?;
                self.arm_empty[o.arm(xs[0])?.index()] = true;
            }
            "holding" => {
                want(&text, xs, 2)?;
                let (r, b) = (o.arm(xs[0])?, o.block(xs[1])?);
                if let Some(prev) = self.holding[r.index()].filter(|&p| p != b) {
                    return invalid(format!(
                        "{text}: {} already holds {}",
                        xs[0],
                        o.block_name(prev)
                    ));
                }
                if let Some(other) = self.held_by[b.index()].filter(|&p| p != r) {
                    return invalid(format!(
                        "{text}: {} is already held by {}",
                        xs[1],
                        o.arm_names[other.index()]
                    ));
                }
                self.holding[r.index()] = Some(b);
                self.held_by[b.index()] = Some(r);
            }
            "on-table" => {
                want(&text, xs, 1)?;
                let b = o.block(xs[0])?;
                if !self.on_table.contains(&b) {
                    self.on_table.push(b);
                }
            }
            "on" => {
                want(&text, xs, 2)?;
                let (x, y) = (o.block(xs[0])?, o.block(xs[1])?);
                if x == y {
                    return invalid(format!("{text}: a block cannot be on itself"));
                }
                if let Some(prev) = self.below[x.index()].filter(|&p| p != y) {
                    return invalid(format!(
                        "{text}: {} is already on {}",
                        xs[0],
                        o.block_name(prev)
                    ));
                }
                if let Some(prev) = self.above[y.index()].filter(|&p| p != x) {
                    return invalid(format!(
                        "{text}: {} is already on {}",
                        o.block_name(prev),
                        xs[1]
                    ));
                }
                self.below[x.index()] = Some(y);
                self.above[y.index()] = Some(x);
            }
            "clear" => {
                want(&text, xs, 1)?;
                self.clear[o.block(xs[0])?.index()] = true;
            }
            "at" => {
                want(&text, xs, 2)?;
                let (b, z) = (o.block(xs[0])?, o.zone(xs[1])?);
                if let Some(prev) = self.at[b.index()].filter(|&p| p != z) {
                    return invalid(format!(
                        "{text}: {} is already at {}",
                        xs[0],
                        o.zones[prev.index()].name
                    ));
                }
                self.at[b.index()] = Some(z);
            }
            _ => return self.static_atom(o, predicate, xs, &text),
        }
        Ok(())
    }

    /// The static facts of `domain.pddl` (and `small`).
    fn static_atom(
        &mut self,
        o: &Objects,
        predicate: &str,
        xs: &[&str],
        text: &str,
    ) -> Result<(), ImportError> {
        match predicate {
            "can-reach" => {
                want(text, xs, 2)?;
                self.reach[o.arm(xs[0])?.index()].push(o.zone(xs[1])?);
            }
            "can-place" => {
                want(text, xs, 2)?;
                self.can_place[o.block(xs[0])?.index()][o.zone(xs[1])?.index()] = true;
            }
            "fits-on" => {
                want(text, xs, 2)?;
                let (x, y) = (o.block(xs[0])?, o.block(xs[1])?);
                if x != y {
                    self.fits.insert((x, y));
                }
            }
            "fragile" => {
                want(text, xs, 1)?;
                self.fragile[o.block(xs[0])?.index()] = true;
            }
            "small" => {
                want(text, xs, 1)?;
                self.small[o.block(xs[0])?.index()] = true;
            }
            _ => return self.gripper_atom(o, predicate, xs, text),
        }
        Ok(())
    }

    /// The gripper facts of `domains/grippers.pddl`.
    fn gripper_atom(
        &mut self,
        o: &Objects,
        predicate: &str,
        xs: &[&str],
        text: &str,
    ) -> Result<(), ImportError> {
        match predicate {
            "free-left" | "free-right" => {
                want(text, xs, 1)?;
                let side = usize::from(predicate == "free-right");
                self.free[o.arm(xs[0])?.index()][side] = true;
            }
            "busy-left" => {
                want(text, xs, 1)?;
                self.busy_left[o.arm(xs[0])?.index()] = true;
            }
            "in-left" | "in-right" => {
                want(text, xs, 2)?;
                let side = usize::from(predicate == "in-right");
                let (r, b) = (o.arm(xs[0])?, o.block(xs[1])?);
                if let Some(prev) = self.in_gripper[r.index()][side].filter(|&p| p != b) {
                    return invalid(format!(
                        "{text}: that gripper of {} already holds {}",
                        xs[0],
                        o.block_name(prev)
                    ));
                }
                if let Some(other) = self.held_by[b.index()].filter(|&p| p != r) {
                    return invalid(format!(
                        "{text}: {} is already held by {}",
                        xs[1],
                        o.arm_names[other.index()]
                    ));
                }
                self.in_gripper[r.index()][side] = Some(b);
                self.held_by[b.index()] = Some(r);
            }
            _ => return self.slot_atom(o, predicate, xs, text),
        }
        Ok(())
    }

    /// The slot facts of `domains/slots.pddl`.
    fn slot_atom(
        &mut self,
        o: &Objects,
        predicate: &str,
        xs: &[&str],
        text: &str,
    ) -> Result<(), ImportError> {
        match predicate {
            "free-slots" => {
                want(text, xs, 2)?;
                let (z, n) = (o.zone(xs[0])?, o.count(xs[1])?);
                if let Some(prev) = self.free_slots[z.index()].filter(|&p| p != n) {
                    return invalid(format!("{text}: {} already has {prev} free slots", xs[0]));
                }
                self.free_slots[z.index()] = Some(n);
            }
            "unlimited" => {
                want(text, xs, 1)?;
                self.unlimited[o.zone(xs[0])?.index()] = true;
            }
            "next" => {
                want(text, xs, 2)?;
                let (m, n) = (o.count(xs[0])?, o.count(xs[1])?);
                if n != m + 1 {
                    return invalid(format!(
                        "{text}: `next` must link each count to the one after it (count{m} to count{})",
                        m + 1
                    ));
                }
                self.next.insert((m, n));
            }
            _ => return self.travel_atom(o, predicate, xs, text),
        }
        Ok(())
    }

    /// The travel facts of `domains/travel.pddl`.
    fn travel_atom(
        &mut self,
        o: &Objects,
        predicate: &str,
        xs: &[&str],
        text: &str,
    ) -> Result<(), ImportError> {
        match predicate {
            "over" => {
                want(text, xs, 2)?;
                self.over[o.arm(xs[0])?.index()].push(o.zone(xs[1])?);
            }
            "vacant" => {
                want(text, xs, 2)?;
                let r = o.rail(xs[0])?;
                self.vacant.insert((r, o.zone(xs[1])?));
            }
            "adjacent" => {
                want(text, xs, 2)?;
                self.adjacent.insert((o.zone(xs[0])?, o.zone(xs[1])?));
            }
            "own-track" => {
                want(text, xs, 1)?;
                self.own_track[o.arm(xs[0])?.index()] = true;
            }
            "on-rail" => {
                want(text, xs, 2)?;
                let (a, r) = (o.arm(xs[0])?, o.rail(xs[1])?);
                if let Some(prev) = self.on_rail[a.index()].filter(|&p| p != r) {
                    return invalid(format!(
                        "{text}: {} already hangs on rail {}",
                        xs[0], o.rails[prev]
                    ));
                }
                self.on_rail[a.index()] = Some(r);
            }
            other => return invalid(format!("unknown predicate `{other}` in {text}")),
        }
        Ok(())
    }

    fn function_value(
        &mut self,
        o: &Objects,
        function: &str,
        xs: &[&str],
        value: i64,
    ) -> Result<(), ImportError> {
        match function {
            "total-cost" if value != 0 => invalid(format!(
                "(= (total-cost) {value}): the total cost must start at 0"
            )),
            "total-cost" => Ok(()),
            "move-cost" => {
                let name = xs.first().copied().unwrap_or("");
                let b = o.block(name)?;
                let v = u64::try_from(value).map_err(|_| {
                    ImportError::Invalid(format!(
                        "(= (move-cost {name}) {value}): costs cannot be negative"
                    ))
                })?;
                self.cost[b.index()] = Some(v);
                Ok(())
            }
            "hop-cost" => {
                let name = xs.first().copied().unwrap_or("");
                let a = o.arm(name)?;
                let v = u64::try_from(value).map_err(|_| {
                    ImportError::Invalid(format!(
                        "(= (hop-cost {name}) {value}): costs cannot be negative"
                    ))
                })?;
                self.hop_cost[a.index()] = Some(v);
                Ok(())
            }
            other => invalid(format!("unknown function `{other}`")),
        }
    }

    /// Whether arm `i` is a two-gripper arm: some fact of
    /// `domains/grippers.pddl` about its grippers holds.
    fn two_grippers(&self, i: usize) -> bool {
        self.free[i].iter().any(|&f| f)
            || self.in_gripper[i].iter().any(Option::is_some)
            || self.busy_left[i]
    }

    /// The block in each arm's one gripper, or in a two-gripper arm's left
    /// gripper (or whole hand).
    fn left_grippers(&self) -> Vec<Option<BlockId>> {
        (0..self.holding.len())
            .map(|i| self.holding[i].or(self.in_gripper[i][0]))
            .collect()
    }

    /// The small blocks in the right grippers of two-gripper arms.
    fn right_grippers(&self) -> Vec<Option<BlockId>> {
        self.in_gripper
            .iter()
            .map(|[l, r]| r.filter(|r| Some(*r) != *l))
            .collect()
    }

    /// A two-gripper arm: each gripper free or holding one block, the left
    /// one busy exactly when it holds one, a block that is not small in
    /// both grippers and a small one in one.
    fn check_two_grippers(&self, o: &Objects, i: usize) -> Result<(), ImportError> {
        let name = &o.arm_names[i];
        if self.arm_empty[i] || self.holding[i].is_some() {
            return invalid(format!(
                "{name} has both the one-gripper facts (arm-empty, holding) and the two-gripper facts (free-left, in-left...); give one kind"
            ));
        }
        for (side, g) in ["left", "right"].iter().enumerate() {
            match (self.free[i][side], self.in_gripper[i][side]) {
                (true, Some(b)) => {
                    return invalid(format!(
                        "the {g} gripper of {name} is both free and holding {}",
                        o.block_name(b)
                    ))
                }
                (false, None) => {
                    return invalid(format!(
                        "the {g} gripper of {name} is neither free ((free-{g} {name}) is missing) nor holding a block"
                    ))
                }
                _ => {}
            }
        }
        let [left, right] = self.in_gripper[i];
        if self.busy_left[i] != left.is_some() {
            return invalid(format!(
                "(busy-left {name}) must hold exactly when the left gripper of {name} holds a block"
            ));
        }
        for b in [left, right].into_iter().flatten() {
            let whole = left == Some(b) && right == Some(b);
            if whole == self.small[b.index()] {
                let bn = o.block_name(b);
                return invalid(if whole {
                    format!("{bn} is small but in both grippers of {name}; a small block is in one")
                } else {
                    format!("{bn} is not small but in one gripper of {name}; it needs both (in-left and in-right)")
                });
            }
        }
        Ok(())
    }

    /// Each arm is empty or holds exactly one block.
    fn check_grippers(&self, o: &Objects) -> Result<(), ImportError> {
        for (i, name) in o.arm_names.iter().enumerate() {
            if self.two_grippers(i) {
                self.check_two_grippers(o, i)?;
                continue;
            }
            match (self.arm_empty[i], self.holding[i]) {
                (true, Some(b)) => {
                    return invalid(format!(
                        "{name} is both empty and holding {}",
                        o.block_name(b)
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
        Ok(())
    }

    /// Each block is in exactly one place. The assignment's pick-up leaves
    /// `(clear b)` on the block it takes, so there a held block may be clear.
    fn check_places(&self, o: &Objects, dialect: Dialect) -> Result<(), ImportError> {
        for (i, name) in o.block_names.iter().enumerate() {
            let b = BlockId(i as u32);
            let places = usize::from(self.on_table.contains(&b))
                + usize::from(self.below[i].is_some())
                + usize::from(self.held_by[i].is_some());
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
            if self.held_by[i].is_some() && self.at[i].is_some() {
                return invalid(format!(
                    "{name} is held, so (at {name} ...) must not be given"
                ));
            }
            if self.held_by[i].is_some() && self.clear[i] && dialect == Dialect::Workshop {
                return invalid(format!(
                    "{name} is held, so (clear {name}) must not be given"
                ));
            }
        }
        Ok(())
    }

    /// The towers of each zone, bottom up, in `on-table` order. In the
    /// assignment's domain only the bottom block carries `(at b z)`.
    fn towers(&self, o: &Objects, dialect: Dialect) -> Result<Vec<Vec<Vec<BlockId>>>, ImportError> {
        let nb = o.block_names.len();
        let zone_name = |z: ZoneId| o.zones[z.index()].name.as_str();
        let mut stacks: Vec<Vec<Vec<BlockId>>> = vec![Vec::new(); o.zones.len()];
        let mut placed = vec![false; nb];
        for &bottom in &self.on_table {
            let name = o.block_name(bottom);
            let Some(z) = self.at[bottom.index()] else {
                return invalid(format!(
                    "{name} is on the table but (at {name} ...) is missing"
                ));
            };
            let mut tower = vec![bottom];
            placed[bottom.index()] = true;
            let mut cur = bottom;
            while let Some(t) = self.above[cur.index()] {
                let tn = o.block_name(t);
                match self.at[t.index()] {
                    Some(tz) if tz == z => {}
                    None if dialect == Dialect::Assignment => {}
                    Some(tz) => {
                        return invalid(format!(
                            "(at {tn} {}): {tn} is in the tower of {name}, which is at {}",
                            zone_name(tz),
                            zone_name(z)
                        ))
                    }
                    None => {
                        return invalid(format!(
                            "{tn} is in a tower at {} but (at {tn} {}) is missing; every block of a tower carries its zone",
                            zone_name(z),
                            zone_name(z)
                        ))
                    }
                }
                placed[t.index()] = true;
                tower.push(t);
                cur = t;
            }
            stacks[z.index()].push(tower);
        }
        if let Some(i) = (0..nb).find(|&i| !placed[i] && self.held_by[i].is_none()) {
            return invalid(format!(
                "{} is on a tower that never reaches the table (the `on` facts form a cycle)",
                o.block_names[i]
            ));
        }
        Ok(stacks)
    }

    /// `clear` exactly on the tops of towers (and, in the assignment's
    /// domain, possibly on held blocks: see [`InitFacts::check_places`]).
    fn check_clear(&self, o: &Objects, dialect: Dialect) -> Result<(), ImportError> {
        for (i, name) in o.block_names.iter().enumerate() {
            let held = self.held_by[i].is_some();
            let should = !held && self.above[i].is_none();
            if should && !self.clear[i] {
                return invalid(format!(
                    "(clear {name}) is missing although nothing is on {name}"
                ));
            }
            let tolerated = held && dialect == Dialect::Assignment;
            if !should && self.clear[i] && !tolerated {
                let on = self.above[i].map_or("it is held".to_string(), |t| {
                    format!("{} is on it", o.block_name(t))
                });
                return invalid(format!("(clear {name}) is given but {on}"));
            }
        }
        Ok(())
    }
}

/// The workspace: zones, arms with their reach, blocks with the properties
/// the static facts give.
fn workspace(
    o: &Objects,
    init: &InitFacts,
    stacks: &[Vec<Vec<BlockId>>],
) -> Result<Workspace, ImportError> {
    let sizes = sizes_from_fits(&o.block_names, &init.fits)?;
    let nz = o.zones.len();
    let zones = zones_with_slots(o, init, stacks)?;
    let mut blocks = Vec::new();
    for (i, name) in o.block_names.iter().enumerate() {
        let mut b = Block::new(BlockId(i as u32), name.clone());
        b.size = sizes[i];
        b.colour = Colour::for_index(i);
        b.fragile = init.fragile[i];
        b.small = init.small[i];
        b.move_cost = init.cost[i].ok_or_else(|| {
            ImportError::Invalid(format!(
                "(= (move-cost {name}) N) is missing; every block needs a move cost"
            ))
        })?;
        b.forbidden = (0..nz)
            .filter(|&z| !init.can_place[i][z])
            .map(|z| ZoneId(z as u32))
            .collect();
        blocks.push(b);
    }
    let mut arms = Vec::new();
    for (i, n) in o.arm_names.iter().enumerate() {
        arms.push(RobotArm {
            id: ArmId(i as u32),
            name: n.clone(),
            reach: init.reach[i].clone(),
            grippers: if init.two_grippers(i) { 2 } else { 1 },
            travel: init.travel_of(o, i)?,
            // Durations are not part of the PDDL problem (they do not change
            // cost): an imported arm takes the default.
            duration: 1,
        });
    }
    init.check_adjacent(o, arms.iter().any(|a| a.travel.is_some()))?;
    let ws = Workspace::new(zones, arms, blocks)?;
    let rails: Vec<crate::world::rail::RailSpec> = (0..o.rails.len())
        .map(|r| {
            let on: Vec<(ArmId, Option<ZoneId>)> = (0..o.arm_names.len())
                .filter(|&i| init.on_rail[i] == Some(r))
                .map(|i| (ArmId(i as u32), init.over[i].first().copied()))
                .collect();
            (o.rails[r].clone(), on)
        })
        .collect();
    if let Some((name, _)) = rails.iter().find(|(_, arms)| arms.is_empty()) {
        return invalid(format!(
            "rail {name} carries no arm; give (on-rail ARM {name}) for its arms"
        ));
    }
    Ok(ws.with_rails(rails)?)
}

impl InitFacts {
    /// The travel of arm `i`: it travels when it is `(own-track a)` or
    /// `(on-rail a r)`, and is then over exactly one zone and has a hop
    /// cost; an arm that does not travel is, in a problem of
    /// `domains/travel.pddl`, over every zone of its reach.
    fn travel_of(
        &self,
        o: &Objects,
        i: usize,
    ) -> Result<Option<crate::world::Travel>, ImportError> {
        let name = &o.arm_names[i];
        let travels = self.own_track[i] || self.on_rail[i].is_some();
        if self.own_track[i] && self.on_rail[i].is_some() {
            return invalid(format!(
                "{name} is both (own-track {name}) and on a rail; give one"
            ));
        }
        if !travels {
            let travel_domain =
                !self.adjacent.is_empty() || self.over.iter().any(|v| !v.is_empty());
            let mut over = self.over[i].clone();
            over.sort();
            over.dedup();
            let mut reach = self.reach[i].clone();
            reach.sort();
            reach.dedup();
            if travel_domain && over != reach {
                return invalid(format!(
                    "{name} does not travel (neither (own-track {name}) nor (on-rail {name} R)), so it must be over every zone of its reach and no other: give (over {name} Z) for exactly its can-reach zones"
                ));
            }
            if self.hop_cost[i].is_some() {
                return invalid(format!(
                    "(= (hop-cost {name}) N) is given but {name} does not travel"
                ));
            }
            return Ok(None);
        }
        let [start] = self.over[i][..] else {
            return invalid(format!(
                "{name} travels, so it is over exactly one zone, but {} (over {name} Z) facts are given",
                self.over[i].len()
            ));
        };
        let hop_cost = self.hop_cost[i].ok_or_else(|| {
            ImportError::Invalid(format!(
                "(= (hop-cost {name}) N) is missing; every travelling arm needs a hop cost"
            ))
        })?;
        Ok(Some(crate::world::Travel {
            start,
            hop_cost,
            hop_time: 1,
        }))
    }

    /// With travel, `adjacent` links exactly the neighbouring zones in
    /// declaration order, both ways (distance is the zones' order).
    fn check_adjacent(&self, o: &Objects, travel: bool) -> Result<(), ImportError> {
        if !travel && self.adjacent.is_empty() {
            return Ok(());
        }
        let expected: BTreeSet<(ZoneId, ZoneId)> = (1..o.zones.len())
            .flat_map(|z| {
                let (a, b) = (ZoneId(z as u32 - 1), ZoneId(z as u32));
                [(a, b), (b, a)]
            })
            .collect();
        let zone = |z: ZoneId| o.zones[z.index()].name.as_str();
        if let Some(&(a, b)) = expected.difference(&self.adjacent).next() {
            return invalid(format!(
                "(adjacent {} {}) is missing; with travel the zones lie in their declaration order, each next to the one before and after it, both ways",
                zone(a),
                zone(b)
            ));
        }
        if let Some(&(a, b)) = self.adjacent.difference(&expected).next() {
            return invalid(format!(
                "(adjacent {} {}): with travel the zones lie in their declaration order, and only neighbours are adjacent",
                zone(a),
                zone(b)
            ));
        }
        Ok(())
    }

    /// The `vacant` facts are those of the world's rails: every zone that
    /// no arm of the rail is over.
    fn check_vacant(&self, o: &Objects, world: &World) -> Result<(), ImportError> {
        let ws = world.workspace();
        let expected: BTreeSet<(usize, ZoneId)> = world
            .travel_facts()
            .into_iter()
            .filter_map(|f| match f {
                crate::world::Fact::Vacant(r, z) => {
                    let name = &ws.rails()[r as usize].name;
                    o.rails.iter().position(|n| n == name).map(|r| (r, z))
                }
                _ => None,
            })
            .collect();
        let zone = |z: ZoneId| o.zones[z.index()].name.as_str();
        if let Some(&(r, z)) = expected.symmetric_difference(&self.vacant).next() {
            let given = self.vacant.contains(&(r, z));
            return invalid(format!(
                "(vacant {} {}) {}: a rail's zone is vacant exactly when none of its arms is over it",
                o.rails[r],
                zone(z),
                if given { "is given but an arm of the rail is over it" } else { "is missing" }
            ));
        }
        Ok(())
    }
}

/// The zones with their slots: in a problem of `domains/slots.pddl` a zone
/// is `(unlimited z)` or has `(free-slots z n)`, and then its slots are the
/// free ones plus its towers. The counts must be linked by `next` from
/// `count0` up to the largest one a zone can reach.
fn zones_with_slots(
    o: &Objects,
    init: &InitFacts,
    stacks: &[Vec<Vec<BlockId>>],
) -> Result<Vec<Zone>, ImportError> {
    let slotted_domain = !o.counts.is_empty() || init.free_slots.iter().any(Option::is_some);
    let mut zones = o.zones.clone();
    if !slotted_domain && !init.unlimited.iter().any(|&u| u) {
        return Ok(zones);
    }
    for (i, z) in zones.iter_mut().enumerate() {
        match (init.unlimited[i], init.free_slots[i]) {
            (true, Some(_)) => {
                return invalid(format!(
                    "{} is both (unlimited {}) and has free slots; give one",
                    z.name, z.name
                ))
            }
            (false, None) => {
                return invalid(format!(
                    "{} has neither (unlimited {}) nor (free-slots {} N)",
                    z.name, z.name, z.name
                ))
            }
            (true, None) => z.slots = None,
            (false, Some(free)) => z.slots = Some(free + stacks[i].len() as u32),
        }
    }
    let top = zones.iter().filter_map(|z| z.slots).max().unwrap_or(0);
    if let Some(m) = (0..top).find(|m| !init.next.contains(&(*m, m + 1))) {
        return invalid(format!(
            "(next count{m} count{}) is missing; the counts must be linked up to count{top}",
            m + 1
        ));
    }
    Ok(zones)
}

/// The goal: a conjunction of fluent atoms, as relations
/// (`(on-table b)` with `(at b z)` is "b on z").
fn read_goal(o: &Objects, goal: &Condition) -> Result<Goal, ImportError> {
    let mut atoms = Vec::new();
    collect_goal(goal, &mut atoms)?;
    let at_goal: BTreeMap<BlockId, ZoneId> = atoms
        .iter()
        .filter(|(p, xs)| p == "at" && xs.len() == 2)
        .map(|(_, xs)| Ok((o.block(&xs[0])?, o.zone(&xs[1])?)))
        .collect::<Result<_, ImportError>>()?;
    let table_goal: BTreeSet<BlockId> = atoms
        .iter()
        .filter(|(p, xs)| p == "on-table" && xs.len() == 1)
        .map(|(_, xs)| o.block(&xs[0]))
        .collect::<Result<_, _>>()?;
    let mut relations = Vec::new();
    for (p, xs) in &atoms {
        if p == "at" && xs.len() == 2 && table_goal.contains(&o.block(&xs[0])?) {
            continue; // part of "b on zone"
        }
        relations.push(goal_relation(o, p, xs, &at_goal)?);
    }
    Ok(Goal::new(relations))
}

fn goal_relation(
    o: &Objects,
    p: &str,
    xs: &[String],
    at_goal: &BTreeMap<BlockId, ZoneId>,
) -> Result<Relation, ImportError> {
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
    Ok(match p {
        "on" => {
            want(2)?;
            Relation::On {
                top: o.block(&xs[0])?,
                bottom: o.block(&xs[1])?,
            }
        }
        "on-table" => {
            want(1)?;
            let b = o.block(&xs[0])?;
            Relation::OnTable {
                block: b,
                zone: at_goal.get(&b).copied(),
            }
        }
        "at" => {
            want(2)?;
            Relation::At {
                block: o.block(&xs[0])?,
                zone: o.zone(&xs[1])?,
            }
        }
        "clear" => {
            want(1)?;
            Relation::Clear(o.block(&xs[0])?)
        }
        "arm-empty" => {
            want(1)?;
            Relation::ArmEmpty(o.arm(&xs[0])?)
        }
        "holding" => {
            want(2)?;
            Relation::Holding {
                arm: o.arm(&xs[0])?,
                block: o.block(&xs[1])?,
            }
        }
        "can-reach" | "can-place" | "fits-on" | "fragile" => {
            return invalid(format!(
                "goal atom {text} is about a static predicate; the simulation's goals are about where blocks are"
            ))
        }
        other => return invalid(format!("unknown predicate `{other}` in goal atom {text}")),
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

    const ASSIGNMENT: &str = "(define (problem q) (:domain blocks-world)
  (:objects arm1 arm2 - arm a b c - block t1 t2 - location)
  (:init (arm-empty arm1) (holding arm2 c) (clear c)
    (on-table a) (at a t1) (on b a) (clear b))
  (:goal (and (on a b) (on-table b) (at b t2))))";

    #[test]
    fn assignment_problems_get_the_models_defaults() {
        let i = super::import(ASSIGNMENT, "q.pddl").unwrap();
        assert_eq!(i.dialect, Dialect::Assignment);
        assert!(i
            .notice
            .is_some_and(|n| n.contains("every arm reaches every zone")));
        let s = i.scenario;
        let ws = s.workspace();
        // `at` on the bottom block only; the held block's stale `clear`
        // (the sample pick-up does not delete it) is accepted.
        assert_eq!(
            s.world.to_string(),
            "t1: [a b]\nt2: -\narm1: empty\narm2: holding c\n"
        );
        assert!(ws.arms().iter().all(|a| a.reach.len() == 2));
        assert!(ws
            .blocks()
            .iter()
            .all(|b| b.size == 1 && b.move_cost == 1 && !b.fragile && b.forbidden.is_empty()));
        let goal: Vec<String> = s.goal.relations.iter().map(|r| r.describe(ws)).collect();
        assert_eq!(goal, ["a on b", "b on t2"]);
        // Our domain's problems keep their strict rules and no notice.
        let ours =
            super::import(&format!("{HEAD}\n    {GOOD})\n  (:goal (and)))"), "h.pddl").unwrap();
        assert_eq!((ours.dialect, ours.notice), (Dialect::Workshop, None));
        // The sample domain's own checks apply: it has no can-reach.
        let err = super::import(
            &ASSIGNMENT.replace("(clear b))", "(clear b) (can-reach arm1 t1))"),
            "q.pddl",
        )
        .unwrap_err();
        assert!(err.to_string().starts_with("q.pddl:4:"), "{err}");
    }
}
