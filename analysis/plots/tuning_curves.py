#!/usr/bin/env python3
"""Tuning curves: detection %, false alarms % and DTP mean against the threshold T, one curve per
window N (per variant of the estimator), one row of panels per estimator; the recommended (N, T)
marked, and each variant's largest healthy score (no false alarm at or above it) drawn as a
dotted line.

Input: the JSON of `fdibench tune DB --format json` (fdibench plot tuning DB computes it).
"""
import argparse
import json
import os
import sys

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
import plot_common as pc  # noqa: E402


def parse_args():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("json", help="fdibench tune DB --format json output")
    p.add_argument("--estimator", action="append", help="only this estimator (repeatable; default: all)")
    p.add_argument("--title", help="figure title")
    p.add_argument("--out", help="output image (default: the JSON's name with .png)")
    return p.parse_args()


def key(obj, name, where, path):
    if not isinstance(obj, dict) or name not in obj:
        raise pc.InputError(f"{path}: {where} has no key '{name}' (expected the output of fdibench tune --format json)")
    return obj[name]


def label(variant):
    return f"N = {variant['window']:g}" if variant.get("window") is not None else variant["variant"]


def main():
    a = parse_args()
    try:
        with open(a.json) as f:
            doc = json.load(f)
    except OSError as e:
        raise pc.InputError(f"cannot read {a.json}: {e.strerror}")
    except json.JSONDecodeError as e:
        raise pc.InputError(f"{a.json} is not JSON: {e}")
    if not isinstance(doc, list):
        raise pc.InputError(f"{a.json}: expected a list of estimators (the output of fdibench tune --format json)")
    estimators = []
    for i, e in enumerate(doc):
        name = key(e, "estimator", f"entry {i}", a.json)
        if a.estimator and name not in a.estimator:
            continue
        variants = key(e, "variants", f"estimator '{name}'", a.json)
        for v in variants:
            for k in ("variant", "points"):
                key(v, k, f"a variant of '{name}'", a.json)
            for pt in v["points"]:
                for k in ("threshold", "detection_pct", "false_alarm_pct", "dtp_mean"):
                    key(pt, k, f"a point of '{v['variant']}'", a.json)
        estimators.append((name, variants, e.get("recommended")))
    if not estimators:
        raise pc.InputError(f"{a.json} has no estimator" + (f" named {', '.join(a.estimator)}" if a.estimator else ""))

    plt = pc.pyplot()
    fig, axes = plt.subplots(len(estimators), 3, figsize=(13, 3.4 * len(estimators)), squeeze=False, layout="constrained")
    for row, (name, variants, rec) in zip(axes, estimators):
        logx = all(pt["threshold"] > 0 for v in variants for pt in v["points"])
        for v in variants:
            t = [pt["threshold"] for pt in v["points"]]
            nan = lambda x: float("nan") if x is None else x
            line = None
            for ax, field in zip(row, ("detection_pct", "false_alarm_pct", "dtp_mean")):
                line = ax.plot(t, [nan(pt[field]) for pt in v["points"]], marker="o", ms=3, label=label(v),
                               color=line[0].get_color() if line else None)
            peak = v.get("largest_healthy_score")
            if peak is not None:
                row[1].axvline(peak, color=line[0].get_color(), lw=0.8, ls=":")
        if rec:
            for ax in row:
                ax.axvline(rec["threshold"], color="black", lw=0.8, ls="--")
            row[0].annotate(f"recommended: {rec['variant']}, T = {rec['threshold']:g}", (rec["threshold"], 0.02),
                            xycoords=("data", "axes fraction"), rotation=90, va="bottom", ha="right", fontsize=8)
        for ax, ylabel in zip(row, ("detection (%)", "false alarms (% of runs)", "DTP mean")):
            if logx:
                ax.set_xscale("log")
            ax.set_xlabel(f"threshold T ({name})")
            ax.set_ylabel(ylabel)
            ax.grid(True, alpha=0.3)
        row[0].set_ylim(-3, 103)
        row[1].set_ylim(-3, 103)
        row[0].legend(fontsize=8)
    fig.suptitle(a.title or "Tuning curves")
    pc.save(fig, a.out or os.path.splitext(a.json)[0] + ".png")


if __name__ == "__main__":
    pc.run(main)
