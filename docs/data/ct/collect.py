#!/usr/bin/python3
"""Tabulates the -ct tuning screen (tuning-trials.csv, made from the screen.sh / screen2.sh
sweeps): one row per (stage, setting, algo) with the trials solved within the cap, the median
and p90 epochs over all trials (a capped trial counts as inf) and the p90 over the solved.
Ranked per algo by solved, then p90, then median (E1), or with --rank median by solved, then
median, then p90 (E2). Usage: collect.py [--rank p90|median] tuning-trials.csv [TOP]"""
import argparse
import csv

import numpy as np

ap = argparse.ArgumentParser()
ap.add_argument("--rank", choices=("p90", "median"), default="p90")
ap.add_argument("csv")
ap.add_argument("top", nargs="?", type=int, default=1000)
args = ap.parse_args()
top = args.top
cells = {}
for r in csv.DictReader(open(args.csv)):
    cells.setdefault((r["algo"], r["stage"], r["setting"]), []).append(r)
rows = {}
for (algo, stage, setting), rs in cells.items():
    e = np.array([float(r["epochs_to_success"]) if r["success"] == "1" else np.inf for r in rs])
    ok = e[np.isfinite(e)]
    rows.setdefault(algo, []).append((
        stage, setting, len(ok), len(e), np.median(e), np.percentile(e, 90, method="higher"),
        np.percentile(ok, 90, method="higher") if len(ok) else np.inf))
for algo, rs in rows.items():
    rs.sort(key=(lambda r: (-r[2], r[5], r[4])) if args.rank == "p90" else
            (lambda r: (-r[2], r[4], r[5])))
    print(f"\n{algo}: {len(rs)} settings\n")
    print("| stage | setting | solved | median (all) | p90 (all) | p90 (solved) |")
    print("|---|---|---:|---:|---:|---:|")
    for r in rs[:top]:
        print(f"| {r[0]} | {r[1]} | {r[2]}/{r[3]} | {r[4]:g} | {r[5]:g} | {r[6]:g} |")
