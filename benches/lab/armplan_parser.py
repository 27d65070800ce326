"""A Lab parser for the output of `armplan plan` and of Fast Downward.

`armplan plan` prints the lines Fast Downward prints for the same run
("Plan cost: N", "Expanded N state(s).", "Search time: Xs", "Total time:
Xs", "Peak memory: N KB"), so one set of patterns reads both; Fast
Downward's search component puts a "[t=..., ... KB] " prefix in front,
which the patterns allow. It fills the attributes Lab's reports know:

- coverage: 1 when a plan was found (a "Plan cost" line), else 0;
- cost, plan_length, expansions, evaluations, generated;
- search_time: the search alone (seconds);
- total_time: the whole planner run (seconds): Fast Downward driver's
  "Planner time" (translator and search) when present, else armplan's
  "Total time" (reading, grounding and search), so the two backends are
  charged for the same work;
- memory: the peak resident memory (KiB);
- planner_wall_clock_time: Lab's own measure of the process (from its
  driver.log), the same for every planner, startup included.

The outcome (solved, unsolvable, time or memory limit, ...) comes from the
exit code, which both planners take from Fast Downward's table; Lab's
`ExitcodeParser` turns it into the `error` and `unsolvable` attributes.
"""

from lab.parser import Parser

# Fast Downward's search component prefixes its log lines.
PREFIX = r"^(?:\[t=[^\]]*\] )?"


def _finish(content, props):
    props["coverage"] = int("cost" in props)
    if "planner_time" in props:
        props["total_time"] = props["planner_time"]
    elif "armplan_total_time" in props:
        props["total_time"] = props["armplan_total_time"]


class ArmplanParser(Parser):
    def __init__(self):
        super().__init__()
        patterns = [
            ("cost", r"Plan cost: (\d+)$", int),
            ("plan_length", r"Plan length: (\d+) step\(s\)\.$", int),
            ("expansions", r"Expanded (\d+) state\(s\)\.$", int),
            ("evaluations", r"Evaluated (\d+) state\(s\)\.$", int),
            ("generated", r"Generated (\d+) state\(s\)\.$", int),
            ("search_time", r"Search time: ([\d.]+)s$", float),
            ("armplan_total_time", r"Total time: ([\d.]+)s$", float),
            ("memory", r"Peak memory: (\d+) KB$", int),
        ]
        for attribute, regex, type_ in patterns:
            self.add_pattern(attribute, PREFIX + regex, type=type_, flags="M")
        # Fast Downward driver's own line, with its log level in front.
        self.add_pattern(
            "planner_time", r"^(?:INFO\s+)?Planner time: ([\d.]+)s$", type=float, flags="M"
        )
        # Lab's measure of the whole process, the same for every planner.
        self.add_pattern(
            "planner_wall_clock_time",
            r"^.*planner wall-clock time: ([\d.]+)s$",
            type=float,
            file="driver.log",
            flags="M",
        )
        self.add_function(_finish)
