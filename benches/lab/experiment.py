#! /usr/bin/env python3
"""A Lab experiment: `armplan plan` (native) and Fast Downward on a suite.

Run it with the Python of the venv that benches/lab/install-lab.sh makes:

    benches/lab/.venv/bin/python benches/lab/experiment.py --all

Steps (Lab's): build, start (the runs), parse, fetch, then the absolute
report (HTML, with coverage per domain and the other attributes) and
scatter plots of total time and expansions, per configuration, of armplan
against Fast Downward (or, without Fast Downward, of the two armplan
configurations against each other).

Settings come from the environment:

- ARMPLAN: the armplan binary (default: target/release/armplan of the
  repository, or of CARGO_TARGET_DIR);
- FAST_DOWNWARD: Fast Downward's fast-downward.py (default: the project's
  planners/.venv); without one, only armplan runs;
- LAB_SUITE: tasks as `DOMAIN.pddl:PROBLEM.pddl` separated by spaces
  (default: a small suite of the IPC tasks in ARMPLAN_IPC_DIR, else the
  repository's own tasks);
- LAB_TIME_LIMIT (seconds, default 60), LAB_MEMORY_LIMIT (MiB, default
  2048), LAB_EXP_DIR (default benches/lab/data/armplan);
- LAB_ENVIRONMENT: `local` (default; LAB_PROCESSES runs at a time, default
  1 so that timings are comparable) or `slurm` (Lab's
  BaselSlurmEnvironment; LAB_PARTITION names the partition). The
  experiment is the same on both; see the README.
"""

import os
import shlex
import sys
from pathlib import Path

from downward.parsers.exitcode_parser import ExitcodeParser
from downward.reports.absolute import AbsoluteReport
from downward.reports.scatter import ScatterPlotReport
from lab.environments import BaselSlurmEnvironment, LocalEnvironment
from lab.experiment import Experiment
from lab.reports import Attribute, geometric_mean

sys.path.insert(0, str(Path(__file__).resolve().parent))
from armplan_parser import ArmplanParser  # noqa: E402

HERE = Path(__file__).resolve().parent
REPO = HERE.parent.parent
CONFIGS = {
    "lmcut": "astar(lmcut())",
    "ff": "lazy_greedy([ff()], preferred=[ff()])",
}
ATTRIBUTES = [
    "coverage",
    "error",
    "cost",
    "plan_length",
    "expansions",
    "search_time",
    "total_time",
    "memory",
    Attribute("planner_wall_clock_time", function=geometric_mean),
    "unsolvable",
]


def armplan_binary():
    if os.environ.get("ARMPLAN"):
        return Path(os.environ["ARMPLAN"]).resolve()
    target = Path(os.environ.get("CARGO_TARGET_DIR", REPO / "target"))
    return (target / "release" / "armplan").resolve()


def fast_downward():
    """Fast Downward's driver and the Python to run it with, or None."""
    # A FAST_DOWNWARD that is set is the only place looked at, so setting
    # it to a missing file leaves Fast Downward out of the experiment.
    given = os.environ.get("FAST_DOWNWARD")
    if given:
        candidates = [Path(given)]
    else:
        candidates = sorted(
            (REPO / "planners" / ".venv").glob(
                "lib/python*/site-packages/up_fast_downward/downward/fast-downward.py"
            )
        )
    for driver in candidates:
        if driver.is_file():
            # The driver runs the translator with its own interpreter: use
            # the Python of the venv that holds it, as armplan does.
            for parent in driver.resolve().parents:
                if (parent / "pyvenv.cfg").is_file():
                    return driver.resolve(), parent / "bin" / "python"
            return driver.resolve(), Path(sys.executable)
    return None


def suite():
    """(domain name, problem name, domain file, problem file) per task."""
    if os.environ.get("LAB_SUITE"):
        pairs = [p.split(":", 1) for p in shlex.split(os.environ["LAB_SUITE"])]
    elif os.environ.get("ARMPLAN_IPC_DIR"):
        ipc = Path(os.environ["ARMPLAN_IPC_DIR"])
        pairs = [
            (ipc / d / "domain.pddl", ipc / d / "instances" / f"instance-{i}.pddl")
            for d in ["blocksworld", "gripper", "logistics", "depots"]
            for i in [1, 2, 3]
        ]
    else:
        data = REPO / "tests" / "data"
        pairs = [
            (data / "assignment_domain.pddl", data / "assignment_problem_two_arms.pddl"),
            (REPO / "domain.pddl", data / "hand_written_problem.pddl"),
        ]
    tasks = []
    for domain, problem in pairs:
        domain, problem = Path(domain).resolve(), Path(problem).resolve()
        tasks.append((domain_name(domain), problem.name, domain, problem))
    return tasks


def domain_name(domain_file):
    """The name after `(domain` in the file: IPC folders and the
    repository's files name their domains differently."""
    text = domain_file.read_text(encoding="latin-1").lower()
    words = text.replace("(", " ( ").replace(")", " ) ").split()
    for i, word in enumerate(words[:-1]):
        if word == "domain" and i > 0 and words[i - 1] == "(":
            return words[i + 1]
    return domain_file.parent.name


def environment():
    if os.environ.get("LAB_ENVIRONMENT", "local") == "slurm":
        return BaselSlurmEnvironment(
            partition=os.environ.get("LAB_PARTITION"),
            email=os.environ.get("LAB_EMAIL"),
        )
    return LocalEnvironment(processes=int(os.environ.get("LAB_PROCESSES", "1")))


def main():
    time_limit = int(os.environ.get("LAB_TIME_LIMIT", "60"))
    memory_limit = int(os.environ.get("LAB_MEMORY_LIMIT", "2048"))
    path = os.environ.get("LAB_EXP_DIR", str(HERE / "data" / "armplan"))
    exp = Experiment(path=path, environment=environment())
    exp.add_parser(ExitcodeParser())
    exp.add_parser(ArmplanParser())

    armplan = armplan_binary()
    fd = fast_downward()
    algorithms = {}
    for nick, config in CONFIGS.items():
        algorithms[f"armplan-{nick}"] = [
            str(armplan), "plan", "{domain}", "{problem}",
            "--search", config, "--plan-file", "sas_plan",
        ]
        if fd:
            driver, python = fd
            algorithms[f"fd-{nick}"] = [
                str(python), str(driver), "--plan-file", "sas_plan",
                "{domain}", "{problem}", "--search", config,
            ]
    for domain_name, problem_name, domain, problem in suite():
        for algorithm, command in algorithms.items():
            run = exp.add_run()
            run.add_resource("domain", domain, symlink=True)
            run.add_resource("problem", problem, symlink=True)
            # Lab's driver logs "planner exit code: N" for a command
            # named "planner", which ExitcodeParser reads.
            run.add_command(
                "planner", command, time_limit=time_limit, memory_limit=memory_limit
            )
            run.set_property("domain", domain_name)
            run.set_property("problem", problem_name)
            run.set_property("algorithm", algorithm)
            run.set_property("id", [algorithm, domain_name, problem_name])

    exp.add_step("build", exp.build)
    exp.add_step("start", exp.start_runs)
    exp.add_step("parse", exp.parse)
    exp.add_fetcher(name="fetch")
    exp.add_report(AbsoluteReport(attributes=ATTRIBUTES), outfile="report.html")
    pairs = (
        [(f"armplan-{n}", f"fd-{n}") for n in CONFIGS]
        if fd
        else [("armplan-lmcut", "armplan-ff")]
    )
    for x, y in pairs:
        for attribute in ["total_time", "expansions"]:
            exp.add_report(
                ScatterPlotReport(
                    attributes=[attribute],
                    filter_algorithm=[x, y],
                    get_category=lambda run1, run2: run1["domain"],
                    format="png",
                ),
                name=f"scatter-{attribute}-{x}-vs-{y}",
            )
    exp.run_steps()


if __name__ == "__main__":
    main()
