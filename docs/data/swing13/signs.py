#!/usr/bin/env python3
# Issue 31, item 3, phase 7 (session 13): what the right signs buy. From a per-episode file of
# docs/data/swing11/mechanism.py (e.g. docs/data/swing12/episodes-cac-m0.5-b8-3411.csv.gz),
# counts, per trial, the episodes that start with all four upright weights positive (the hand
# catch's signs, by the weights at the previous episode's end) and how they end (held, track,
# timeout), with the time within 12 degrees of upright in those that end at the track.
# Usage: /usr/bin/python3 signs.py EPISODES.csv.gz
import collections
import csv
import gzip
import statistics
import sys


def main():
    by = collections.defaultdict(list)
    with gzip.open(sys.argv[1], "rt", newline="") as f:
        for r in csv.DictReader(f):
            by[r["seed"]].append(r)
    print("| trial seed | outcome | episodes | with the catch's signs | held | track | timeout |"
          " median s within 12° before a track end |")
    print("|---|---|---:|---:|---:|---:|---:|---:|")
    total = collections.Counter()
    for seed, rs in by.items():
        n = collections.Counter()
        up = []
        for prev, r in zip(rs, rs[1:]):
            if all(float(v) > 0 for v in prev["w_upright"].split(";")):
                n[r["end"]] += 1
                if r["end"] == "track":
                    up.append(int(r["steps_up12"]) * 0.01)
        won = rs[-1]["end"] == "held" and len(rs) < 2000
        k = sum(n.values())
        total.update({("won" if won else "lost", e): c for e, c in n.items()})
        print(f"| {seed} | {'won at ' + str(len(rs)) if won else 'lost'} | {len(rs)} | {k} |"
              f" {n['held']} | {n['track']} | {n['timeout']} |"
              f" {statistics.median(up) if up else 0:.2f} |")
    for o in ("won", "lost"):
        k = sum(c for (oo, _), c in total.items() if oo == o)
        h = total[(o, "held")]
        print(f"\n{o} trials: {k} episodes with the catch's signs, {h} held ({h / k:.0%}),"
              f" {total[(o, 'track')]} at the track, {total[(o, 'timeout')]} timed out")


if __name__ == "__main__":
    main()
