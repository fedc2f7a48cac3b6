#!/usr/bin/env python3
# Issue 31, item 3, phase 14 (session 17): the episode returns a learner could read as "the
# catch holds". Reads the epochs.csv of `cac train` runs (outcome "success" = a held episode:
# 20 s, upright over the last 10 s; return = the summed cos(theta) dt reward) and prints per
# trial the held episodes' returns (min, median, max), the other episodes' largest return and
# how many reach each threshold G*, and the first episode held against the first with G >= G*.
# Usage: /usr/bin/python3 returns.py RUN_DIR...
import csv
import os
import statistics
import sys

THRESHOLDS = (5, 6, 8, 9, 10, 12)


def main():
    heads = " | ".join(f"G >= {g}: first, others" for g in THRESHOLDS)
    print(f"| trial | episodes | held | held G: min, median, max | others: max | first held | {heads} |")
    print("|---|---:|---:|---|---:|---:|" + "---|" * len(THRESHOLDS))
    pooled = {g: 0 for g in THRESHOLDS}
    others_total = 0
    for d in sys.argv[1:]:
        with open(os.path.join(d, "epochs.csv")) as f:
            ep = list(csv.DictReader(f))
        g = [float(r["return"]) for r in ep]
        held = [r["outcome"] == "success" for r in ep]
        hg = [x for x, h in zip(g, held) if h]
        og = [x for x, h in zip(g, held) if not h]
        others_total += len(og)
        first = held.index(True) + 1 if any(held) else None
        cells = []
        for t in THRESHOLDS:
            hit = next((i + 1 for i, x in enumerate(g) if x >= t), None)
            n = sum(x >= t for x in og)
            pooled[t] += n
            cells.append(f"{hit or '–'}, {n}")
        span = (f"{min(hg):.2f}, {statistics.median(hg):.2f}, {max(hg):.2f}" if hg else "–")
        print(f"| {os.path.basename(d.rstrip('/'))} | {len(ep)} | {len(hg)} | {span} |"
              f" {max(og):.2f} | {first or '–'} | " + " | ".join(cells) + " |")
    print()
    print(f"Pooled, the episodes not held ({others_total}) with G >= G*: " +
          ", ".join(f"{t}: {pooled[t]}" for t in THRESHOLDS) + ".")


if __name__ == "__main__":
    main()
