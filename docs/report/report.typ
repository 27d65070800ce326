// The technical report of armplan. Built by docs/report/build.sh; every
// number comes from docs/report/data/ (see lib.typ), never from this text.
#import "lib.typ": *

#set document(title: "armplan: a planning system for robot arms")
#set page(paper: "a4", margin: (x: 1.7cm, y: 1.6cm), numbering: "1 / 1")
#set text(font: "Libertinus Serif", size: 9.5pt, lang: "en")
#set par(justify: true, leading: 0.5em, spacing: 0.7em)
#set heading(numbering: "1.1")
#show heading.where(level: 1): set text(size: 12pt)
#show heading.where(level: 2): set text(size: 10pt)
#show heading: set block(above: 0.9em, below: 0.5em)
#show raw: set text(font: "DejaVu Sans Mono", size: 0.92em)
#show figure.caption: set text(size: 8pt)
#set figure(gap: 0.4em)
#show figure: set block(above: 0.6em, below: 0.6em)

#let domain = read("/domain.pddl")
// The ground task's size, from `armplan plan`'s log of the appendix problem.
#let ground = read(data + "raw/plan-log.txt").match(regex("Ground task: ([0-9]+) facts, ([0-9]+) operators")).captures
#let shot(name) = image("figures/shot-" + name + ".png")
#let row(table-name, key) = csv(data + "tables/" + table-name + ".csv").find(r => r.first() == key)
// Scenarios whose two plans (A* LM-cut, GBFS) were both found, and those
// of them where GBFS's plan costs more. Columns of scenarios.csv: 5-7 the
// A* plan's cost, length, makespan; 8-10 the GBFS plan's.
#let scen-rows = csv(data + "tables/scenarios.csv").slice(1).filter(r => r.at(5).match(regex("^[0-9]+$")) != none and r.at(8).match(regex("^[0-9]+$")) != none)
#let both-solved = scen-rows.len()
// The configurations of the heuristic table that solved a scenario.
#let solvers(key) = {
  let header = csv(data + "tables/heuristics.csv").first()
  let r = row("heuristics", key)
  range(1, 5).filter(i => r.at(i).match(regex("^[0-9]+$")) != none).map(i => header.at(i)).join(", ")
}
#let gbfs-longer = scen-rows.filter(r => int(r.at(8)) > int(r.at(5))).len()
// Scenarios with more than one arm whose optimal plan's makespan (proved
// the plan's shortest) is below its length: the arms worked in parallel.
#let parallel = scen-rows.filter(r => int(r.at(3)) > 1 and r.at(7).match(regex("^[0-9]+$")) != none and int(r.at(7)) < int(r.at(6)))
#let multi-arm = scen-rows.filter(r => int(r.at(3)) > 1).len()

#align(center)[
  #text(size: 16pt, weight: "bold")[armplan: a planning system for robot arms] \
  #v(2pt)
  #text(size: 9pt)[Technical report of the Automated Block Manipulation project (AI Planning, project 1).
  Measured on #meta.date_utc at commit #raw(meta.commit) (#meta.tree tree), on a
  #meta.cores\-core #meta.cpu with #meta.memory_gb GB (#meta.os), Rust #meta.rustc, #meta.fast_downward.
  Rebuilt with #raw("docs/report/build.sh").]
]

= Introduction

The assignment asks for a simulated workshop in which robot arms grasp,
move and stack blocks on several tables, a PDDL model of it, a generator of
`problem.pddl` from the simulation's state, a call to Fast Downward, and the
animated execution of the plan it returns. This is the Blocks World, one of
the oldest planning domains: its states are towers of blocks, its actions
pick up, put down, stack and unstack, and optimal planning in it is
NP-hard. The workshop adds arms with limited reach, several tables,
blocks of different sizes, fragile blocks, forbidden zones, action
costs and tables with a limited number of slots.

armplan is written in Rust rather than the suggested Python. It has its own
planner (PDDL parser, grounder, search and heuristics), with Fast Downward
as a second backend behind the same interface, so that every result can be
cross-checked. The objectives were: one PDDL domain that both the simulation
and the planners obey; plans that are checked before they run; parallel
execution with several arms; and numbers that can be reproduced. Every
number in this report was written by the build script into a data file and
read from there.

= System architecture

#figure(
  kind: image,
  architecture(),
  caption: [The workspace, drawn from `cargo metadata` and the `mod`
  declarations of each crate's root: the crates (top depends on below),
  their top-level modules and lines of Rust.],
) <arch>

The code is three crates (@arch). `planners` is a classical planner that
knows nothing of robots. `workshop` is the robot-arm model: the world and
its rules, goals, scenario files, PDDL export and import, the planning call,
the schedule and the executor; it never prints and never depends on a
window or command-line crate. `armplan` is the binary: one file per
subcommand under `cli/`, the macroquad window under `gui/`, and the
comparison harness. The compiler enforces these boundaries, since a crate
cannot name a crate it does not depend on. A `tidy` test checks the rest
(module docs everywhere, only the binary prints).

*Data flow.* A scenario file (TOML) or the window's state gives a `World`
(zones, towers, grippers) and a `Goal`. The goal is validated first. The
world and goal become a problem AST of the compiled-in `domain.pddl`, printed
as `problem.pddl`. A backend (the native engine, or Fast Downward as a
subprocess) solves it behind the `Planner` trait. The plan is checked by an
independent validator, replayed in the simulation, lifted to a partial
order and scheduled in parallel time steps. The executor applies it step by
step; the world emits `Event`s, which the window animates.

*Planning lifecycle.* (1) Validate the goal and explain a refusal in words.
(2) Export the problem. (3) Parse, check and ground it; a goal fact that
relaxed reachability cannot reach is reported by name before any search.
(4) Search under time and memory limits, with progress and cancellation;
"no plan", "limit reached" and "cancelled" are outcomes, not errors.
(5) Validate the plan and its cost. (6) Schedule, then execute; a step that
fails leaves the world unchanged.

= PDDL modelling

The domain keeps the assignment's three types: `arm`, `block` and
`location` (a zone or table). Block shape and colour are not types: no
action depends on them, so they stay in the simulation. Sizes, fragility,
reach and forbidden zones are static facts, so the grounder removes them
and they cost nothing during search. The predicates, quoted from
`domain.pddl`:

#{
  // The fluents and the static facts side by side, split where the
  // domain's own comment separates them.
  let preds = pddl-block(domain, "(:predicates")
  let at = preds.position("; --- static")
  if at == none {
    listing-text(preds, size: 6.5pt)
  } else {
    grid(columns: 2, gutter: 6pt,
      listing-text(preds.slice(0, at), size: 6.5pt),
      listing-text(preds.slice(at), size: 6.5pt))
  }
}

The first six predicates are the fluents of the assignment's sample
domain. Two changes make the model correct with several arms: a held block
is not `clear`, and `at` holds for every block of a tower, not only its
bottom. The four actions all take the arm first and the zone last:

#grid(columns: 2, gutter: 6pt,
  listing-text(pddl-block(domain, "(:action pick-up"), size: 6.5pt, breakable: false),
  listing-text(pddl-block(domain, "(:action stack"), size: 6.5pt, breakable: false),
  listing-text(pddl-block(domain, "(:action put-down"), size: 6.5pt, breakable: false),
  listing-text(pddl-block(domain, "(:action unstack"), size: 6.5pt, breakable: false),
)

*Constraints.* An arm holds at most one block (`arm-empty` and `holding`
are exclusive). A block is picked up only when clear, so towers are taken
apart from the top. Reach (`can-reach`), forbidden zones (`can-place`,
checked for the whole tower's zone), sizes (`fits-on`, a block goes only
on a block at least as large) and fragility (`not (fragile ?bottom)`) are
preconditions. Costs are per block (`move-cost`): with unit costs, plan
cost equals plan length. Collisions are not in PDDL: two arms in one zone
at the same time is a scheduling question, so the state space does not
grow with time. Zones have room for any number of towers, which keeps
every arrangement reachable; zones with a number of slots, as the Tower of
Hanoi's pegs, use a second domain (@ext).

*States and transitions.* The generated problem of the appendix
(@appendix) starts with `block_a` on `block_b` on `table1` and `block_d` on
`block_e` on `table2`. Its first plan step is
#raw(read(data + "raw/plan.txt").split("\n").first()). `unstack` needs
the arm empty, the zone in reach, and the block clear and on the one
below; afterwards the arm holds the block, the block below is clear, and
the moved block is in no zone and not clear, so no other arm can stack onto
it. Grounded, this problem has #ground.at(0) facts and #ground.at(1)
operators: the static facts are gone, and operators whose preconditions
cannot be reached even with deletes ignored are never built. The simulation checks the same preconditions in the same order; a
property test checks that simulation and validator accept exactly the same
operations after random walks.

= Implementation

*Design choices.* Typed ids (`BlockId`, `FactId`, `OpId`) are indices
into vectors. The world is a list of towers per zone plus what each
arm holds (one or two grippers); an operation is checked, then applied, and returns events. The planner
is a pipeline with one module per stage: text, S-expressions, AST, checked
AST, ground STRIPS task, search. Problems are built as ASTs and printed,
never concatenated as strings, and `parse(print(ast)) = ast` is tested.

*State and constraint management.* The grounder instantiates actions by
relaxed reachability (a Datalog fixpoint), removes static facts, and
derives mutex groups by invariant synthesis. Search states are bit sets,
stored once in a hash-deduplicated arena; per-state data are flat vectors.
A goal is validated before planning: `block_c on block_b` with `block_b`
fragile is refused with that reason (@edge).

*Fast Downward integration.* The adapter writes the domain and problem
into a temporary folder, runs `fast-downward.py` with the same search
string, reads `sas_plan` and its statistics, and validates the plan like
any other. Both backends accept Fast Downward's syntax, e.g.
`astar(lmcut())`, so a user switches backends without learning a new
language.

*Plan parsing and execution.* Plan files are ours, Fast Downward's
`sas_plan`, or the assignment's form with three-argument `stack`. Each step
is checked by the simulation before anything runs. The plan is lifted to
its interference partial order; an exact scheduler then finds the
shortest parallel schedule, with at most one action per arm and per zone
in a time step, and may hand a move to another arm that reaches the same
zones.

*Difficulties and solutions.* (1) The assignment's sample domain does not
delete `clear` when a block is picked up; with two arms, Fast Downward's
optimal plan then stacks a block onto one another arm is carrying. Our
domain deletes it, and the simulation refuses such a plan at the faulty
step (@edge). (2) Comparing with Fast Downward needs equal tie-breaking:
the grounder numbers facts and operators in Fast Downward's variable order,
so both backends expand the same states (@backends). (3) Optimal search
does not scale to the large warehouse; `armplan run` and the window
switch to greedy search above ten blocks. (4) Bad input must never crash:
the S-expression reader is iterative with a depth cap, every error names
file, line and column, and a fuzzing campaign runs in CI.

= The graphical interface

The window uses macroquad, a small immediate-mode Rust library on OpenGL.
It draws zones as tables, blocks as squares or capped cylinders (width by
size, a mark on fragile ones), and each arm on a ceiling rail with a
gripper that closes around the block it holds. Planning runs on its own
thread, so a frame never blocks. The animation plays events of the
simulation one parallel time step at a time; the world only changes by
whole steps, so Pause, Step and Reset never leave a block in mid-air.
Static parts are drawn once off-screen and copied each frame.

// Numbered marks over a screenshot, at fractions of its width and height.
#let marked(name, marks, width: 100%) = box(width: width, {
  shot(name)
  for (i, (x, y)) in marks.enumerate() {
    place(top + left, dx: x * 100%, dy: y * 100%,
      circle(radius: 6pt, fill: rgb("#d62728"), stroke: white + 0.8pt,
        align(center + horizon, text(fill: white, size: 7pt, weight: "bold", str(i + 1)))))
  }
})

#figure(
  marked("step", ((0.664, 0.045), (0.36, 0.15), (0.005, 0.52), (0.005, 0.73), (0.957, 0.045), (0.955, 0.24), (0.955, 0.38), (0.955, 0.71)), width: 86%),
  caption: [The default scenario during the first time step, made with
  `armplan gui --after plan,step`. (1) The toolbar: the assignment's
  buttons, each with its key. (2) The arms on their rail, with state
  badges; arm1's gripper is closed on the block it carries. (3) The
  workspace: tables with their towers, and under each table a chip for
  every arm that reaches it. (4) The goal view: the target tower, with the
  number of goal relations still to reach. (5) The planner selector:
  backend and configuration. (6) Messages. (7) Every arm's and block's
  state. (8) The plan, with the executing step highlighted, and its length,
  cost, makespan and planner statistics.],
  kind: image,
) <gui>

The toolbar holds the assignment's buttons (Extract Initial State, Define
Goal, Plan, Execute Plan, Reset) and Load Scenario, Load Plan, Step and
Pause, each with a key. The panel on the right shows the planner selector,
progress with a Cancel button, messages (errors in red), every arm's and
block's state and the last action. Define Goal lets the user drag blocks
in the goal view; a drop the goal cannot allow (onto a fragile or smaller
block, into a forbidden zone) is refused with its reason.

#figure(
  grid(columns: 2, gutter: 6pt, shot("schedule"), shot("compare")),
  caption: [Left: the Schedule tab, the large warehouse after executing
  GBFS's plan (`--after plan,execute --view schedule`): one lane per arm,
  one bar per action (↑ pick, ↓ place) coloured by its block, the time
  cursor at the end and the timeline slider under the lanes; the blocks
  moved away and back show the detours of a greedy plan. Right: the
  Compare tab on the default scenario before planning (`--after compare
  --view compare`): extension 8's configurations and `lama-first`, each
  row with time, expanded states, cost and makespan as bars.],
  kind: image,
) <tabs>

*Schedule and Compare.* Under the workspace, tabs switch the goal view
for two others (@tabs). The Schedule tab draws the plan's parallel
schedule as a Gantt chart; the slider replays the plan to any time step,
forwards or back, with the simulation's rules, so the world is always at a
time-step boundary. The Compare tab runs extension 8 where the user is:
the five configurations, one after the other, on the current state and
goal with the selected backend, on a background thread that Cancel stops;
a click on a row loads its plan. An objective toggle beside the
configuration chooses what Plan minimises, cost or makespan. The plan list
scrolls and follows the executing step, and after an execution the status
says whether the goal was reached.

*Scripts and video.* `armplan gui --script FILE` plays a script of UI
events (clicks, drags, keys, waits, captions), and `--record OUT` encodes
the frames as a GIF, or as a video through `ffmpeg`. The README's GIF and
the demo video are made this way by `docs/video/build.sh`.

= Tests and results

The test suite runs unit tests on hand-checked tasks, golden files,
property tests (the simulation and both domains, with and without slots,
accept the same operations), the binary's subcommands, and the real window
under Xvfb. A cross-validation test pins the expansion counts of both
backends on the scenarios. Every console example of the README and of
`scenarios/README.md` is run by a test and compared line by line, timing
and memory figures wildcarded, so a change of behaviour fails a test
rather than leaving the README stale. A monkey test drives the window with
seeded random clicks, drags and keys, during planning and execution too,
and between bursts checks the world's invariants over `--control-stdin`
and that the window still answers. A tidy test keeps module docs on every
file, printing to the binary and `unwrap` to tests. CI runs all of it, with
Fast Downward and Xvfb required, and a fuzzing campaign.
Here we report the measurements of the build. @scen lists the
#numbers.scenarios bundled scenarios and the plans found by the native
planner: A\* with LM-cut (optimal) and lazy greedy best-first search with
FF and preferred operators (GBFS, satisficing).

#figure(
  data-table("scenarios", text-cols: (0, 4), groups: (("", 5), ([A\* LM-cut], 3), ([GBFS FF], 3))),
  caption: [The scenarios and the plans found: cost, length (actions) and
  makespan (parallel time steps of the exact scheduler's schedule of that
  plan; "$m$ ($gt.eq b$)": the scheduler's time ran out with lower bound $b$).
  A status in place of a number: no plan within the time limit.],
) <scen>

*Optimality.* LM-cut is admissible, so the A\* plans are optimal. GBFS
plans are valid but often longer: #gbfs-longer of the #both-solved
scenarios both solved have a costlier GBFS plan. In `action-costs` the
cheapest plan (cost #row("scenarios", "action-costs").at(5), #row("scenarios", "action-costs").at(6) actions)
is not the shortest one; A\* finds the cheaper.

*Makespan.* Cost counts actions; the makespan counts parallel time steps.
In #parallel.len() of the #multi-arm scenarios with several arms whose
plans were both found, the optimal plan's schedule is shorter than the
plan: the arms work at the same time. A cost-optimal plan need not have
the shortest schedule; `armplan run --objective makespan` and the window's
objective toggle search for one that does.

*Tower of Hanoi.* Each table of `tower-of-hanoi` is a peg with one slot,
so the scenario is the real puzzle: $n$ disks take $2^n - 1$ moves, each a
pick and a place, so $2(2^n - 1)$ actions.
#for name in ("tower-of-hanoi", "tower-of-hanoi-5") {
  let r = row("scenarios", name)
  if r != none {
    let n = int(r.at(1))
    [With #n disks that is #(2 * (calc.pow(2, n) - 1)); A\* with LM-cut
    found #r.at(6) (#raw(name)). ]
  }
}

#figure(
  data-table("optimal", groups: (("", 1), ("cost", 2), ("expanded", 2), ("search time (s)", 2), ("total time (s)", 2), ("peak memory (MB)", 2))),
  caption: [A\* with LM-cut, native (N) against Fast Downward (FD), per scenario.],
) <optimal>

#figure(
  data-table("backends", groups: (("", 1), ("scenarios", 5), ("search (s)", 2), ("total (s)", 2), ("memory (MB)", 2))),
  caption: [Native against Fast Downward for each configuration, over the
  scenarios both solved: how many with equal costs and equal expansion
  counts, the sum of search times, and geometric means of total time and
  peak memory.],
) <backends>

#figure(
  image("figures/compare-time.png", width: 50%),
  caption: [Total time per scenario and configuration, native (x) against
  Fast Downward (y), as `armplan compare --plot` draws it. Points above the
  diagonal: the native planner was faster.],
) <scatter>

*Planner time and memory.* @optimal, @backends and @scatter compare the backends.
Fast Downward's total time is dominated by starting Python and its
translator (its search times are a small part of it), so total times
favour the native planner; search times are of the same order. With LM-cut, both
backends found plans of equal cost on #row("backends", "LM-cut").at(4) of
the #row("backends", "LM-cut").at(3) scenarios both solved, and expanded
the same number of states on #row("backends", "LM-cut").at(5): equal
expansion counts are the strongest evidence that the native search is a
faithful implementation of the same algorithm. Times were measured once
per cell on a shared machine (load #meta.load when measuring started), so
they are indicative only; expansion counts do not depend on load.

#figure(
  data-table("heuristics", groups: (("", 1), ("expanded states", 4), ("total time (s)", 4))),
  caption: [Extension 8: the assignment's configurations on the native
  planner. Blind, h-max and LM-cut are A\*; the last is GBFS.],
) <heur>

*Heuristic comparison.* @heur shows the expected order among the optimal
configurations: blind search expands the most states; h-max, admissible
but weak, fewer; LM-cut far fewer, at a higher cost per state, so on tiny
tasks it is not faster. GBFS with FF usually expands fewer states still,
but not always, and its plans are not optimal. On the large warehouse
(#row("scenarios", "large-warehouse").at(1) blocks), within
#meta.compare_limit_s s, a plan was found by: #solvers("large-warehouse").

#figure(
  grid(columns: 2, gutter: 6pt,
    scaling-plot("time_s", [time (s)]),
    scaling-plot("expanded", [expanded])),
  caption: [Scaling on scenarios from `armplan generate`
  (#meta.scaling_zones zones, median over #numbers.scaling.seeds seeds):
  total time and expanded states against the number of blocks. A missing
  point: the median seed reached the time limit. #scaling-legend()],
) <scaling>

*Scaling.* @scaling and @scal-table: the cost of optimal search depends
on the instance as much as on its size. A generated goal is a random
subset of the relations of a random legal arrangement, so a large instance
can be easy, and
seeds of one size differ by orders of magnitude. The trend is still clear:
LM-cut's expansions grow quickly with blocks and with arms (each arm
multiplies the states, since it may hold any block), and from some size on
seeds reach the #meta.scaling_limit_s s limit. GBFS stays fast over the
whole series.

#figure(
  data-table("scaling", groups: (("", 1), ([A\* LM-cut: solved seeds], 3), ([median time (s)], 3), ([median expanded], 3), ([GBFS FF: solved], 3), ([median time (s)], 3))),
  caption: [The scaling series, per number of blocks and of arms. Medians
  count an unsolved seed as the slowest; "limit": the median seed reached
  the #meta.scaling_limit_s s limit.],
) <scal-table>

== Edge cases and failures <edge>

Each output below is the binary's, captured by the build.

#columns(2, gutter: 8pt)[
  *A refused goal* names the relation at fault, before any search:
  #listing(data + "raw/edge-refused-goal.txt", size: 6.5pt)
  #listing(data + "raw/edge-unreachable-goal.txt", size: 6.5pt)
  *A bad input* gets its file, line and column:
  #listing(data + "raw/edge-bad-bytes.txt", size: 6.5pt)
  #listing(data + "raw/edge-bad-scenario.txt", size: 6.5pt)
  #colbreak()
  *A time limit* is an outcome (exit code
  #read(data + "raw/edge-time-limit.txt").match(regex("exit code ([0-9]+)")).captures.first(),
  not an error):
  #listing(data + "raw/edge-time-limit.txt", size: 6.5pt)
  *The sample domain's two-arm plan* is refused at the step that stacks
  onto a carried block:
  #listing(data + "raw/edge-refused-plan.txt", size: 6.5pt)
]

= Extensions <ext>

All the assignment's extensions but one are implemented. *Several arms*
(1): arms with their own reach, parallel time steps, one arm per zone per
step. In @scen, the assignment's five-block example costs
#row("scenarios", "five-blocks-two-arms").at(5) with two arms and
#row("scenarios", "five-blocks-three-tables").at(5) with one: the second
arm saves put-downs. LM-cut expanded
#row("heuristics", "five-blocks-two-arms").at(3) states with two arms and
#row("heuristics", "five-blocks-three-tables").at(3) with one. *Block sizes* (2),
*action costs* (3), *forbidden zones* (4) and *fragile blocks* (6) are
static facts: the grounder removes them, so they prune operators rather
than slow the search. *Interactive mode* (7): goals by drag and drop. *The
heuristic comparison* (8) is @heur, and the window's Compare tab runs it
on the current state (@tabs). *Multiple grippers* (5): an arm with
`grippers = 2` holds two blocks marked `small`, one per gripper, and a
block that is not small takes the whole hand; such workshops are planned
in `domains/grippers.pddl`, whose steps name the gripper, and
`two-grippers.toml` shows the saving against one gripper.

*Table slots.* A zone with `slots = N` holds at most $N$ towers. Problems
of such workshops are written for a second domain, `domains/slots.pddl`:
a zone's free slots are a count, `(free-slots ?l ?n)` over count objects
linked by a static `next`, and table actions on a slotted zone become
`pick-up-slotted` and `put-down-slotted`, which name the counts before
and after. A count rather than slot objects: slots of one zone are
interchangeable, and slot objects would make the state say which slot
each tower stands in, multiplying the states. Zones without slots keep
`domain.pddl`'s actions, so the other scenarios are planned exactly as
before. The simulation refuses a put-down on a full zone, goal validation
refuses more goal towers than slots, and the scheduler keeps a slotted
zone's table actions in plan order. The Tower of Hanoi, with one slot per
peg, is the real puzzle (@scen, where its plans are checked against
the puzzle's optimum). Its search effort:
#for name in ("tower-of-hanoi", "tower-of-hanoi-5") {
  let r = row("heuristics", name)
  if r != none [with #row("scenarios", name).at(1) disks, blind A\* expanded #r.at(1) states and LM-cut #r.at(3); ]
}
the slot counts add no states to the puzzle's own, since each peg's
count follows from its towers.

#{
  let slots = read("/domains/slots.pddl")
  listing-text(pddl-block(slots, "(:action put-down-slotted"), size: 6.5pt, breakable: false)
}

*Shared rails.* Arms declared with `rail = "NAME"` keep their left-to-right
order: they never pass each other or stand over one zone. The PDDL is
unchanged, since the arms' positions are not in the planning state; the
greedy and the exact scheduler, the makespan search and the animation
respect the rail, an idle arm moves aside, and `rail-shuttle.toml` shows
the price in schedule length.

*Not built.* Travel time between zones is not modelled: an arm reaches
its zones without moving, and every action takes one time step. Two
grippers and table slots cannot be combined yet.

Beyond the assignment: the native planner with LM-cut, FF, h-max, h-add
and landmarks (LAMA's `lama-first` and the anytime `seq-sat-lama-2011`,
which writes each better plan to `sas_plan.N` as Fast Downward does, and
the admissible landmark cost partitioning); an exact parallel scheduler; plan files in three formats;
`armplan compare` with plots; a random generator of solvable scenarios;
and a fuzzing campaign.

= Conclusion

armplan meets the assignment's requirements: a simulation with a window,
one PDDL domain, problem generation, Fast Downward and a native planner
behind one interface, and checked, animated, parallel execution. The
measurements show that both backends agree on costs and expansions.
Building it taught us the details that make PDDL models correct with
several agents, the tie-breaking that makes two planners comparable, and
that numbers in a report must come from a script.

*Limitations.* Optimal search does not finish on the largest scenario.
Collisions, shared rails included, are handled only by the scheduler, and the cost objective may
miss a plan with a shorter schedule (`armplan run --objective makespan`
searches for one where its search finishes). A zone without `slots` has
unlimited room. Travel between zones takes no time. Block shapes and colours are not in PDDL, so an imported problem
gets default ones. Some Fast Downward components (`lm_zg()`, `lm_hm()`,
`seq-opt-bjolp`) are not built natively.

*Possible improvements.* Temporal planning, so that collisions and
durations enter the model; travel times, with the rail's order in the
planner and not only in the scheduler;
and makespan-optimal search for larger tasks.

= Appendices <appendix>

*A generated `problem.pddl`*, by `armplan extract` from the default scenario:

#columns(2, gutter: 8pt, listing(data + "raw/problem.pddl", size: 6.3pt))

*The plan obtained* by `armplan plan domain.pddl problem.pddl --search
'astar(lmcut())'`, and its parallel schedule by `armplan run`:

#grid(columns: (1fr, 1.6fr), gutter: 8pt,
  listing(data + "raw/plan.txt", size: 6.3pt),
  listing(data + "raw/run.txt", size: 5.6pt))

#figure(
  grid(columns: 2, gutter: 4pt, shot("start"), shot("done"), shot("hanoi"), shot("forbidden"), shot("warehouse")),
  caption: [More screenshots. Top: the default scenario before planning
  and after execution (every goal relation checked). Middle: Tower of Hanoi
  after planning (sizes drawn as widths; the square beside each table's
  name is its one slot, filled when taken; the plan's slotted steps name
  the counts); forbidden zones before planning
  (each arm's chips under the tables show its reach). Bottom: the large
  warehouse after execution with three arms.],
)
