"""Writes the module structure of the workspace as JSON, for the report's
architecture diagram.

Input: `cargo metadata` (the workspace's crates and the dependencies between
them) and each crate's root file (`mod` declarations). For every top-level
module it records its lines of Rust, the first line of its `//!` doc, and
which other modules (of its crate, `crate::x`, or of a workspace crate it
depends on, `workshop::x`) its files name. Nothing is typed by hand: the
diagram changes when the code does.

Usage: python3 modules.py REPO_ROOT > modules.json
"""

import json
import os
import re
import subprocess
import sys

MOD_RE = re.compile(r"^\s*(?:pub(?:\([a-z]+\))?\s+)?mod\s+([a-z_][a-z0-9_]*)\s*;", re.M)


def rust_files(path):
    """The .rs files of a module: its file, or every file under its folder."""
    if os.path.isfile(path + ".rs"):
        files = [path + ".rs"]
        if os.path.isdir(path):
            files += walk(path)
        return files
    if os.path.isdir(path):
        return walk(path)
    return []


def walk(folder):
    out = []
    for base, _, names in os.walk(folder):
        out += [os.path.join(base, n) for n in sorted(names) if n.endswith(".rs")]
    return sorted(out)


def doc_line(files, path):
    """The first sentence of the module's `//!` doc."""
    main = path + ".rs" if os.path.isfile(path + ".rs") else os.path.join(path, "mod.rs")
    if main not in files:
        return ""
    lines = []
    with open(main, encoding="utf-8") as f:
        for line in f:
            if not line.startswith("//!"):
                if lines:
                    break
                continue
            text = line[3:].strip()
            if not text:
                break
            lines.append(text)
    doc = " ".join(lines)
    end = doc.find(". ")
    return doc if end < 0 else doc[: end + 1]


def main():
    root = os.path.abspath(sys.argv[1])
    meta = json.loads(
        subprocess.run(
            ["cargo", "metadata", "--format-version", "1", "--no-deps"],
            cwd=root, check=True, capture_output=True, text=True,
        ).stdout
    )
    names = {p["name"] for p in meta["packages"]}
    crates = []
    for pkg in meta["packages"]:
        src = os.path.dirname(pkg["manifest_path"])
        kinds = [t for t in pkg["targets"] if "lib" in t["kind"] or "bin" in t["kind"]]
        target = next((t for t in kinds if "lib" in t["kind"]), None) or next(
            t for t in kinds if t["name"] == pkg["name"]
        )
        root_file = target["src_path"]
        folder = os.path.dirname(root_file)
        with open(root_file, encoding="utf-8") as f:
            mods = MOD_RE.findall(f.read())
        deps = sorted(d["name"] for d in pkg["dependencies"] if d["name"] in names and d["kind"] is None)
        modules = []
        for m in mods:
            path = os.path.join(folder, m)
            files = rust_files(path)
            text = ""
            for fn in files:
                with open(fn, encoding="utf-8") as f:
                    text += f.read()
            uses = sorted(
                {x for x in re.findall(r"\bcrate::([a-z_]+)", text) if x in mods and x != m}
                | {f"{d}::{x}" for d in deps for x in re.findall(rf"\b{d}::([a-z_]+)", text)}
            )
            modules.append({
                "name": m,
                "files": len(files),
                "lines": text.count("\n"),
                "doc": doc_line(files, path),
                "uses": uses,
            })
        crates.append({
            "name": pkg["name"],
            "kind": "lib" if "lib" in target["kind"] else "bin",
            "path": os.path.relpath(folder, root),
            "depends_on": deps,
            "modules": modules,
        })
    # A name after `workshop::` counts when it is one of that crate's
    # modules (not a re-exported item of its root).
    by_name = {c["name"]: {m["name"] for m in c["modules"]} for c in crates}
    for c in crates:
        for m in c["modules"]:
            m["uses"] = [
                u for u in m["uses"]
                if "::" not in u or u.split("::")[1] in by_name[u.split("::")[0]]
            ]
    # Top of the diagram first: the crate that depends on the most.
    crates.sort(key=lambda c: -len(c["depends_on"]))
    json.dump({"crates": crates}, sys.stdout, indent=1)
    sys.stdout.write("\n")


if __name__ == "__main__":
    main()
