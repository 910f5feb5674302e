#!/usr/bin/env python3
"""Two strain-rate studies side by side (docs/reproduction.md, "Two settings"), as markdown.

    python3 scripts/compare_studies.py PAPER_REPORT DEFAULT_REPORT [--labels paper,default]

Each REPORT is the folder `rockfrac report` wrote (its strengths.csv and checks.md), or the
common prefix of copies of the two files (docs/images/reproduction_1mm/paper_ reads
paper_strengths.csv and paper_checks.md). Prints Table 4's quantities (strength, DIF by the
reference, first crack and first gap as P/P_max, fragments, platen imbalance to the peak,
cracked and crushed shares within 5 mm of the platens) with the first study's value before the second's, then the
report's findings (checks.md) of both, finding by finding. A value a study did not measure (an
older report without the column, a run it did not make) reads "-". Reads only; the numbers are
the reports' own (docs/usage.md "Strengths table" defines every column).
"""
import argparse
import csv
import pathlib
import sys


def report_file(report, name):
    """REPORT/name for a report folder, REPORTname for a prefix of copies."""
    path = pathlib.Path(report)
    return path / name if path.is_dir() else pathlib.Path(report + name)


def read_rows(report):
    """{(test, rate): row} from the report's strengths.csv; rates as floats."""
    path = report_file(report, "strengths.csv")
    if not path.exists():
        sys.exit(f"compare_studies.py: {path} is missing (run `rockfrac report` first)")
    with open(path, newline="") as f:
        return {(r["test"], float(r["strain_rate_per_s"])): r for r in csv.DictReader(f)}


def read_checks(report):
    """{id: (finding, measured, verdict)} from the report's checks.md table."""
    path = report_file(report, "checks.md")
    checks = {}
    if not path.exists():
        return checks
    for line in path.read_text().splitlines():
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if len(cells) == 4 and cells[0] not in ("#", "---"):
            checks[cells[0]] = (cells[1], cells[2], cells[3].strip("*"))
    return checks


def number(row, key, scale=1.0, digits=2):
    value = row.get(key, "") if row else ""
    return f"{float(value) * scale:.{digits}f}" if value not in ("", None) else "-"


def strength(row):
    """MPa from either column of the strengths table (strength_Pa since issue 11)."""
    if row and row.get("strength_Pa"):
        return number(row, "strength_Pa", 1e-6)
    return number(row, "strength_MPa")


def before_peak(row):
    value = row.get("first_crack_before_peak", "") if row else ""
    return {"true": "yes", "false": "no"}.get(value, "-")


COLUMNS = [  # header, cell of one row
    ("strength [MPa]", strength),
    ("DIF (ref.)", lambda r: number(r, "dif_by_reference")),
    ("first crack [P/P_max]", lambda r: number(r, "first_crack_fraction_of_peak", digits=3)),
    ("crack before the peak", before_peak),
    ("first gap [P/P_max]", lambda r: number(r, "first_gap_fraction_of_peak", digits=3)),
    ("fragments", lambda r: r.get("fragments", "-") if r else "-"),
    ("platens to the peak [% P_max]", lambda r: number(r, "platen_force_mismatch", 100, 1)),
    ("cracked at the platens [%]", lambda r: number(r, "platen_zone_cracked", 100, 1)),
    ("crushed at the platens [%]", lambda r: number(r, "platen_zone_crushed", 100, 1)),
]


def strengths_table(a, b, labels):
    head = "| test | rate [1/s] | " + " | ".join(f"{h}, {labels[0]} / **{labels[1]}**" for h, _ in COLUMNS)
    lines = [head + " |", "|" + "---|" * (len(COLUMNS) + 2)]
    for key in sorted(set(a) | set(b), key=lambda k: (k[0], k[1])):
        cells = [f"{cell(a.get(key))} / **{cell(b.get(key))}**" for _, cell in COLUMNS]
        lines.append(f"| {key[0]} | {key[1]:g} | " + " | ".join(cells) + " |")
    return "\n".join(lines)


def checks_table(a, b, labels):
    lines = [f"| # | finding | {labels[0]} | {labels[1]} |", "|---|---|---|---|"]
    for check in list(a) + [k for k in b if k not in a]:
        finding = (a.get(check) or b.get(check))[0]
        cell = lambda c: f"{c[2]}: {c[1]}" if c else "-"
        lines.append(f"| {check} | {finding} | {cell(a.get(check))} | {cell(b.get(check))} |")
    return "\n".join(lines)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("first")
    parser.add_argument("second")
    parser.add_argument("--labels", default="paper,default", help="two labels, comma-separated")
    args = parser.parse_args()
    labels = args.labels.split(",")
    if len(labels) != 2:
        sys.exit("compare_studies.py: --labels takes two labels, e.g. paper,default")
    print(strengths_table(read_rows(args.first), read_rows(args.second), labels))
    print()
    print(checks_table(read_checks(args.first), read_checks(args.second), labels))


if __name__ == "__main__":
    main()
