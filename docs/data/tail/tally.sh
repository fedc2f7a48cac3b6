#!/usr/bin/env bash
# One line per screened setting: trials, solved within the cap, median epochs over all trials,
# and how many needed more than 200, 300, 500 and 1000 epochs (a failure counts as beyond).
# Usage: docs/data/tail/tally.sh DIR...   (each a sweep folder with trials.csv)
for d in "$@"; do
  /usr/bin/python3 - "$d" <<'PY'
import csv, os, statistics, sys
d = sys.argv[1]
with open(os.path.join(d, "trials.csv")) as f:
    rows = list(csv.DictReader(f))
e = [int(r["epochs_to_success"]) if r["success"] == "1" else float("inf") for r in rows]
med = statistics.median(e)
over = [sum(v > k for v in e) for k in (200, 300, 500, 1000)]
print(f"{os.path.basename(d):16s} n {len(e):5d}  solved {sum(r['success'] == '1' for r in rows):5d}"
      f"  median {med:7.1f}  >200 {over[0]:4d}  >300 {over[1]:4d}  >500 {over[2]:4d}"
      f"  >1000 {over[3]:4d}")
PY
done
