#!/usr/bin/env python3
"""The README's per-flight envelope table from `fdibench report DB --by flight --format csv`.

Usage: fdibench report out/envelope.db --by flight --format csv | scripts/envelope-table.py

One row per estimator and flight: the fault-free runs with a false alarm and with a model failure
(the estimator's own verdict that its model, not the sensors, is wrong; "—" for a database that
does not record them), the timely detection and
the isolation (%) of Van Eykeren & Chu's cases 1-6, their median DTP ((t_detect - t_onset) / t_max), and the
detection of Alcalay et al.'s seven isolated faults. Standard library only.
"""
import csv
import sys

CASES = [f"van-eykeren-chu-case-{i}" for i in range(1, 7)]
ALCALAY = ["alcalay-alpha-bias", "alcalay-alpha-drift", "alcalay-ps-bias", "alcalay-ps-drift",
           "alcalay-pt-bias", "alcalay-pt-drift", "alcalay-tt-bias"]


def pct(row, key):
    v = row.get(key, "") if row else ""
    return "—" if v == "" else f"{float(v):.0f}"


def seconds(row):
    v = row.get("dtp_median", "") if row else ""
    return "—" if v == "" else f"{float(v):.2g}"


def main():
    rows = list(csv.DictReader(sys.stdin))
    if not rows:
        sys.exit("envelope-table.py: no rows on standard input (expected the CSV of fdibench report --by flight --format csv)")
    table = {(r["estimator"], r["flight"], r["fault_case"]): r for r in rows}
    estimators = list(dict.fromkeys(r["estimator"] for r in rows))
    flights = list(dict.fromkeys(r["flight"] for r in rows))
    print("| estimator | flight | fault-free runs with a false alarm | with a model failure | detection % cases 1-6 "
          "| isolation % cases 1-6 | DTP median cases 1-6 "
          "| detection % α bias, α drift, Ps bias, Ps drift, Pt bias, Pt drift, Tt bias |")
    print("|---|---|---:|---:|---|---|---|---|")
    for e in estimators:
        for f in flights:
            free = table.get((e, f, "fault-free"))
            fa = f"{free['false_alarms']} of {free['runs']}" if free else "—"
            mf = f"{free['model_failures']} of {free['runs']}" if free and free.get("model_failures", "") != "" else "—"
            get = lambda c: table.get((e, f, c))
            print(f"| {e} | {f} | {fa} | {mf} | {' / '.join(pct(get(c), 'detection_pct') for c in CASES)} | "
                  f"{' / '.join(pct(get(c), 'isolation_pct') for c in CASES)} | "
                  f"{' / '.join(seconds(get(c)) for c in CASES)} | "
                  f"{' / '.join(pct(get(c), 'detection_pct') for c in ALCALAY)} |")


if __name__ == "__main__":
    main()
