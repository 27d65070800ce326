"""Turns the raw measurements of docs/report/data/raw/ into the tables and
numbers the report shows, already formatted, so that every figure printed
in the PDF is a string of a data file (tests/report.rs checks it).

Writes data/tables/*.csv (one file per table, header first) and
data/numbers.json (numbers quoted in the prose).

Usage: python3 summarise.py DATA_DIR
"""

import csv
import json
import math
import os
import re
import sys
import tomllib

OPT = "astar(lmcut())"
SAT = "lazy_greedy([ff()], preferred=[ff()])"
HEURISTICS = ["astar(blind())", "astar(hmax())", "astar(lmcut())", SAT]
SHORT = {
    "astar(blind())": "blind",
    "astar(hmax())": "h-max",
    "astar(lmcut())": "LM-cut",
    SAT: "GBFS FF",
}


def read_csv(path):
    with open(path, newline="", encoding="utf-8") as f:
        return list(csv.DictReader(f))


def write_csv(path, header, rows):
    with open(path, "w", newline="", encoding="utf-8") as f:
        w = csv.writer(f)
        w.writerow(header)
        w.writerows(rows)


def secs(s):
    """A time in seconds, with three decimals (millisecond resolution)."""
    return f"{float(s):.3f}"


def mb(kb):
    return f"{int(kb) / 1024:.1f}"


def solved(r):
    return r is not None and r["status"] == "yes"


def cell(r, field, fmt=str):
    """A measured value, or the run's status when it found no plan."""
    if r is None:
        return "-"
    if r["status"] != "yes":
        return r["status"]
    return fmt(r[field])


def makespan(r):
    """The makespan of a plan's schedule: the number alone when the
    scheduler proved it the plan's shortest, else with its lower bound."""
    m, lb = r.get("makespan", ""), r.get("makespan_lower_bound", "")
    if m == "":
        return "-"
    return m if lb in ("", m) else f"{m} (\u2265{lb})"


def median(xs):
    """The median; of an even count, the upper of the two middle values
    (so that one unsolved run of two counts)."""
    xs = sorted(xs)
    return xs[len(xs) // 2] if xs else math.inf


def geomean(xs):
    xs = [x for x in xs if x > 0]
    return math.exp(sum(math.log(x) for x in xs) / len(xs)) if xs else float("nan")


def scenario_facts(repo, name):
    with open(os.path.join(repo, "scenarios", name + ".toml"), "rb") as f:
        s = tomllib.load(f)
    blocks = s.get("blocks", [])
    arms = s.get("arms", [])
    zones = s.get("zones", [])
    # Blocks placed in towers but without a [[blocks]] entry are plain.
    placed = sum(len(t) for z in zones for t in z.get("stacks", []))
    features = []
    if len({b.get("size", 1) for b in blocks}) > 1:
        features.append("sizes")
    if any(b.get("fragile") for b in blocks):
        features.append("fragile")
    if any(b.get("forbidden") for b in blocks):
        features.append("forbidden zones")
    if any(b.get("move_cost", 1) != 1 for b in blocks):
        features.append("costs")
    if any("reach" in a for a in arms):
        features.append("reach")
    if any("slots" in z for z in zones):
        features.append("slots")
    return placed, len(zones), len(arms), ", ".join(features) or "-"


def main():
    data = os.path.abspath(sys.argv[1])
    repo = os.path.dirname(os.path.dirname(os.path.dirname(data)))
    raw = os.path.join(data, "raw")
    tables = os.path.join(data, "tables")
    os.makedirs(tables, exist_ok=True)
    numbers = {}

    meta = {}
    with open(os.path.join(raw, "meta.csv"), newline="", encoding="utf-8") as f:
        for row in csv.reader(f):
            meta[row[0]] = row[1]
    numbers["meta"] = meta

    rows = read_csv(os.path.join(raw, "compare.csv"))
    by = {(r["task"], r["backend"], r["configuration"]): r for r in rows}
    tasks = list(dict.fromkeys(r["task"] for r in rows))
    configs = list(dict.fromkeys(r["configuration"] for r in rows))
    numbers["scenarios"] = len(tasks)
    numbers["configurations"] = len(configs)
    numbers["cells"] = len(rows)

    # Scenarios: size, constraints, the plans found.
    out = []
    for t in tasks:
        blocks, zones, arms, feats = scenario_facts(repo, t)
        o = by.get((t, "native", OPT))
        s = by.get((t, "native", SAT))
        out.append([t, blocks, zones, arms, feats,
                    cell(o, "cost"), cell(o, "length"), cell(o, "status", lambda _: makespan(o)),
                    cell(s, "cost"), cell(s, "length"), cell(s, "status", lambda _: makespan(s))])
    write_csv(os.path.join(tables, "scenarios.csv"),
              ["scenario", "blocks", "zones", "arms", "constraints",
               "cost", "length", "makespan", "cost", "length", "makespan"], out)

    # Extension 8: expansions and time of each configuration (native).
    out = []
    for t in tasks:
        line = [t]
        line += [cell(by.get((t, "native", c)), "expanded") for c in HEURISTICS]
        line += [cell(by.get((t, "native", c)), "total_time_s", secs) for c in HEURISTICS]
        out.append(line)
    write_csv(os.path.join(tables, "heuristics.csv"),
              ["scenario"] + [f"{SHORT[c]}" for c in HEURISTICS] + [f"{SHORT[c]}" for c in HEURISTICS],
              out)

    # Native vs Fast Downward, per configuration.
    out = []
    for c in configs:
        n = [by.get((t, "native", c)) for t in tasks]
        f = [by.get((t, "fast-downward", c)) for t in tasks]
        both = [(a, b) for a, b in zip(n, f) if solved(a) and solved(b)]
        same_cost = sum(a["cost"] == b["cost"] for a, b in both)
        same_exp = sum(a["expanded"] == b["expanded"] for a, b in both)
        tn = geomean([float(a["total_time_s"]) for a, _ in both])
        tf = geomean([float(b["total_time_s"]) for _, b in both])
        sn = sum(float(a["search_time_s"]) for a, _ in both)
        sf = sum(float(b["search_time_s"]) for _, b in both)
        mn = geomean([float(a["peak_memory_kb"]) for a, _ in both])
        mf = geomean([float(b["peak_memory_kb"]) for _, b in both])
        out.append([SHORT.get(c, c), sum(map(solved, n)), sum(map(solved, f)), len(both),
                    same_cost, same_exp, secs(sn), secs(sf), secs(tn), secs(tf), mb(mn), mb(mf)])
    write_csv(os.path.join(tables, "backends.csv"),
              ["configuration", "solved N", "solved FD", "both", "same cost",
               "same expanded", "N", "FD", "N", "FD", "N", "FD"], out)

    # The optimal configuration per scenario, both backends.
    out = []
    for t in tasks:
        a, b = by.get((t, "native", OPT)), by.get((t, "fast-downward", OPT))
        out.append([t, cell(a, "cost"), cell(b, "cost"), cell(a, "expanded"), cell(b, "expanded"),
                    cell(a, "search_time_s", secs), cell(b, "search_time_s", secs),
                    cell(a, "total_time_s", secs), cell(b, "total_time_s", secs),
                    cell(a, "peak_memory_kb", mb), cell(b, "peak_memory_kb", mb)])
    write_csv(os.path.join(tables, "optimal.csv"),
              ["scenario", "cost N", "cost FD", "expanded N", "expanded FD",
               "search N", "search FD", "total N", "total FD", "memory N", "memory FD"], out)

    # Scaling: per blocks x arms, mean over the seeds that solved.
    srows = read_csv(os.path.join(raw, "scaling.csv"))
    series = {}
    for r in srows:
        m = re.match(r"gen-b(\d+)-a(\d+)-s(\d+)$", r["task"])
        if not m:
            continue
        key = (int(m.group(1)), int(m.group(2)), r["configuration"])
        series.setdefault(key, []).append(r)
    blocks = sorted({k[0] for k in series})
    arms = sorted({k[1] for k in series})
    scfg = list(dict.fromkeys(r["configuration"] for r in srows))
    # One row per number of blocks; per configuration, the solved seeds,
    # then median time and expansions, one column per number of arms.
    # Medians are over every seed, an unsolved one counting as infinitely
    # slow: "limit" when the median seed hit the time limit.
    out = []
    plot = []
    for b in blocks:
        line = [b]
        solved_cols, time_cols, exp_cols = {}, {}, {}
        for c in scfg:
            solved_cols[c], time_cols[c], exp_cols[c] = [], [], []
            for a in arms:
                rs = series.get((b, a, c), [])
                ok = [r for r in rs if r["status"] == "yes"]
                t = median([float(r["total_time_s"]) if r["status"] == "yes" else math.inf for r in rs])
                e = median([int(r["expanded"]) if r["status"] == "yes" else math.inf for r in rs])
                solved_cols[c].append(f"{len(ok)}/{len(rs)}")
                time_cols[c].append("limit" if math.isinf(t) else secs(t))
                exp_cols[c].append("limit" if math.isinf(e) else f"{e:.0f}")
                if not math.isinf(t):
                    plot.append([SHORT.get(c, c), b, a, f"{t:.6f}", f"{e:.1f}"])
        opt, sat = scfg[0], scfg[-1]
        line += solved_cols[opt] + time_cols[opt] + exp_cols[opt] + solved_cols[sat] + time_cols[sat]
        out.append(line)
    header = ["blocks"] + [f"{a} arm" + ("s" if a > 1 else "") for a in arms] * 5
    write_csv(os.path.join(tables, "scaling.csv"), header, out)
    # The plot's points (not a table: drawn, not printed).
    write_csv(os.path.join(data, "scaling-points.csv"),
              ["configuration", "blocks", "arms", "time_s", "expanded"], plot)
    numbers["scaling"] = {
        "tasks": len({r["task"] for r in srows}),
        "seeds": len({re.sub(r".*-s", "", r["task"]) for r in srows}),
    }

    with open(os.path.join(data, "numbers.json"), "w", encoding="utf-8") as f:
        json.dump(numbers, f, indent=1)
        f.write("\n")


if __name__ == "__main__":
    main()
