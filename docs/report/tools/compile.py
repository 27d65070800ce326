"""Compiles the report with the typst module (docs/report/install-typst.sh).

Only Typst's embedded fonts are used, and the measurement's time (the
`epoch` of meta.csv) is the document's date, so that the same source and
data give the same PDF on any machine. Errors are printed with their
file, line and column.

Usage: python compile.py REPORT.typ OUT.pdf REPO_ROOT META.csv
"""

import csv
import sys

import typst


def main():
    src, out, root, meta = sys.argv[1:5]
    with open(meta, newline="", encoding="utf-8") as f:
        epoch = int(dict(csv.reader(f))["epoch"])
    try:
        _, warnings = typst.compile_with_warnings(
            src, output=out, root=root, ignore_system_fonts=True, timestamp=epoch
        )
    except typst.TypstError as e:
        print(getattr(e, "diagnostic", None) or e, file=sys.stderr)
        sys.exit(1)
    for w in warnings:
        print(getattr(w, "diagnostic", None) or w, file=sys.stderr)


if __name__ == "__main__":
    main()
