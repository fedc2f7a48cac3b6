#!/usr/bin/python3
"""Tabulates the slow-mode screen (screen/screen-trials.csv, appended by screen.sh): one row per
setting with its algo, the trials solved within the cap, the median and p90 epochs over all
trials (a capped trial counts as inf), the p90 over the solved, the trials above 200 epochs
(or capped) and the sweep's wall time. In the order run. Usage: collect.py screen-trials.csv"""
import csv
import sys

import numpy as np

cells = {}
for r in csv.DictReader(open(sys.argv[1])):
    cells.setdefault(r["setting"], []).append(r)
print("| setting | algo | solved | median (all) | p90 (all) | p90 (solved) | > 200 | wall [s] |")
print("|---|---|---:|---:|---:|---:|---:|---:|")
for setting, rs in cells.items():
    e = np.array([float(r["epochs_to_success"]) if r["success"] == "1" else np.inf for r in rs])
    ok = e[np.isfinite(e)]
    p90s = np.percentile(ok, 90, method="higher") if len(ok) else np.inf
    print(f"| {setting} | {rs[0]['algo']} | {len(ok)}/{len(e)} | {np.median(e):g} | "
          f"{np.percentile(e, 90, method='higher'):g} | {p90s:g} | {int(np.sum(e > 200))} | "
          f"{rs[0]['wall_total_s']} |")
