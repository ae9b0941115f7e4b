#!/usr/bin/env python3
"""DTP distributions per fault case: one panel per estimator, one box per fault case (the
detected runs' DTP, late ones included) with every run as a dot, the late region DTP > 1 shaded,
and the missed runs counted above each box. Fault-free sets have no DTP and are left out.

Input: a CSV with the columns fault_case, estimator, detected, missed, dtp (one line per run and
estimator), as `fdibench plot dtp DB` exports it from a results database (docs/analysis.md).
"""
import argparse
import math
import os
import sys

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
import plot_common as pc  # noqa: E402


def parse_args():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("csv", help="per-run outcomes (fdibench plot dtp DB --csv FILE keeps the export)")
    p.add_argument("--estimator", action="append", help="only this estimator (repeatable; default: all)")
    p.add_argument("--title", help="figure title")
    p.add_argument("--out", help="output image (default: the CSV's name with .png)")
    return p.parse_args()


def main():
    a = parse_args()
    cols = pc.read_columns(a.csv, ["fault_case", "estimator", "detected", "missed", "dtp"], text=("fault_case", "estimator"))
    # estimator -> fault case -> (DTPs, missed, runs), in the order of the file
    data = {}
    for case, est, det, missed, dtp in zip(cols["fault_case"], cols["estimator"], cols["detected"], cols["missed"], cols["dtp"]):
        if case.startswith("fault-free") or (a.estimator and est not in a.estimator):
            continue
        entry = data.setdefault(est, {}).setdefault(case, [[], 0, 0])
        entry[2] += 1
        if missed:
            entry[1] += 1
        if det and not math.isnan(dtp):
            entry[0].append(dtp)
    if not data:
        raise pc.InputError(f"{a.csv} has no fault run" + (f" of {', '.join(a.estimator)}" if a.estimator else ""))

    plt = pc.pyplot()
    fig, axes = plt.subplots(len(data), 1, figsize=(9, 3.2 * len(data)), squeeze=False, layout="constrained")
    for ax, (est, cases) in zip(axes[:, 0], data.items()):
        names = list(cases)
        values = [cases[c][0] for c in names]
        positions = list(range(1, len(names) + 1))
        shown = [(p, v) for p, v in zip(positions, values) if v]
        if shown:
            ax.boxplot([v for _, v in shown], positions=[p for p, _ in shown], widths=0.5, showfliers=False)
            for p, v in shown:
                # A deterministic spread of the dots across the box's width.
                ax.scatter([p + 0.3 * ((k * 0.618034) % 1.0 - 0.5) for k in range(len(v))], v, s=6, alpha=0.4, color="tab:blue")
        every = [x for v in values for x in v]
        if every and max(every) / max(min(x for x in every if x > 0) if any(x > 0 for x in every) else 1, 1e-12) > 50:
            ax.set_yscale("symlog", linthresh=1e-3)
        ax.axhspan(1.0, max([1.5] + [1.05 * x for x in every]), color="tab:red", alpha=0.08, lw=0)
        ax.axhline(1.0, color="tab:red", lw=0.8, ls="--")
        for p, c in zip(positions, names):
            missed, runs = cases[c][1], cases[c][2]
            ax.annotate(f"missed {missed}/{runs}", (p, 1.0), xycoords=("data", "axes fraction"), ha="center", va="bottom", fontsize=8)
        ax.set_xticks(positions)
        ax.set_xticklabels(names)
        ax.set_xlim(0.4, len(names) + 0.6)
        ax.set_ylabel(f"DTP ({est})")
        ax.grid(True, axis="y", alpha=0.3)
    axes[-1, 0].set_xlabel("fault case (DTP > 1: late)")
    fig.suptitle(a.title or "DTP per fault case")
    pc.save(fig, a.out or os.path.splitext(a.csv)[0] + ".png")


if __name__ == "__main__":
    pc.run(main)
