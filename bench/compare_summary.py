#!/usr/bin/env python3
"""The summary of bench/compare.sh: per figure, each side's median, the ratio of the medians
NEW/OLD, and the median of the per-pair ratios with their range (a pair is one A run and one B run
back to back, so a slow spell of the machine moves both).

Input: a tab-separated file with the header `side pair figure value`, side A (OLD) or B (NEW).
"""
import argparse
import csv
import statistics
import sys


def read(path):
    """{figure: {side: {pair: value}}}, figures in the order first met."""
    figures = {}
    with open(path, newline="") as f:
        rows = csv.DictReader(f, delimiter="\t")
        missing = {"side", "pair", "figure", "value"} - set(rows.fieldnames or [])
        if missing:
            sys.exit(f"{path}: line 1: missing column(s) {', '.join(sorted(missing))} "
                     "(expected the header: side pair figure value)")
        for line, row in enumerate(rows, start=2):
            if row["side"] not in ("A", "B"):
                sys.exit(f"{path}: line {line}: side '{row['side']}', expected A (OLD) or B (NEW)")
            try:
                value = float(row["value"])
            except ValueError:
                sys.exit(f"{path}: line {line}: value '{row['value']}' is not a number")
            figures.setdefault(row["figure"], {"A": {}, "B": {}})[row["side"]][row["pair"]] = value
    return figures


def fmt(x):
    return f"{x:.4g}"


def summary(figures):
    out = ["| figure | OLD median | NEW median | NEW/OLD of the medians | "
           "NEW/OLD per pair: median [min, max] | pairs |",
           "|---|---:|---:|---:|---|---:|"]
    for name, sides in figures.items():
        a, b = sides["A"], sides["B"]
        if not a or not b:
            out.append(f"| {name} | {fmt(statistics.median(a.values())) if a else '—'} | "
                       f"{fmt(statistics.median(b.values())) if b else '—'} | — | "
                       f"only one side measured | 0 |")
            continue
        ma, mb = statistics.median(a.values()), statistics.median(b.values())
        both = [p for p in a if p in b and a[p] > 0]
        ratios = [b[p] / a[p] for p in both]
        per_pair = (f"{fmt(statistics.median(ratios))} [{fmt(min(ratios))}, {fmt(max(ratios))}]"
                    if ratios else "—")
        of_medians = fmt(mb / ma) if ma > 0 else "—"
        out.append(f"| {name} | {fmt(ma)} | {fmt(mb)} | {of_medians} | {per_pair} | {len(both)} |")
    return "\n".join(out)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("measurements", help="the measurements, as bench/compare.sh writes them")
    ap.add_argument("--old", default="OLD", help="name of side A")
    ap.add_argument("--new", default="NEW", help="name of side B")
    ap.add_argument("--machine", default="", help="the machine's state, printed with the table")
    args = ap.parse_args()
    figures = read(args.measurements)
    if not figures:
        sys.exit(f"{args.measurements}: no measurements")
    print(f"OLD = {args.old}, NEW = {args.new}" + (f"; {args.machine}" if args.machine else ""))
    print()
    print(summary(figures))


if __name__ == "__main__":
    main()
