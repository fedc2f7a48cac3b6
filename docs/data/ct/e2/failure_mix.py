#!/usr/bin/python3
"""How E2's epochs fail: tabulates the `failure` column (angle | track | none) of the
epochs.csv files under each folder made by failure_mix.sh (one folder per (algo, dt) cell, one
subfolder per trial). Early = each trial's first EARLY epochs, late = its last LATE epochs (the
run-up to its win, or to the cap); "≥ 10 s" = the epochs that lasted at least 10 s, i.e. once
the pole was balanced (the paper's success time). Shares are of the phase's epochs, pooled over
trials.
Usage: failure_mix.py [--early 50] [--late 50] DIR ...   (Debian's python3)"""
import argparse
import csv
import glob
import os

LONG_S = 10.0  # [s] an epoch this long had the pole balanced (the paper's success time)


def mix(epochs):
    n = len(epochs)
    counts = {k: sum(e == k for e in epochs) for k in ("angle", "track", "none")}
    return n, counts


def share(n, counts):
    return " | ".join(f"{100 * counts[k] / n:.0f}%" if n else "-" for k in ("angle", "track", "none"))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--early", type=int, default=50)
    ap.add_argument("--late", type=int, default=50)
    ap.add_argument("dirs", nargs="+")
    a = ap.parse_args()
    print("| cell | trials | phase | epochs | angle | track | none (timed out) |")
    print("|---|---:|---|---:|---:|---:|---:|")
    for d in a.dirs:
        runs = []
        for f in sorted(glob.glob(os.path.join(d, "*", "epochs.csv"))):
            runs.append([(r["failure"], float(r["balanced_s"])) for r in csv.DictReader(open(f))])
        phases = {
            f"first {a.early}": [e for r in runs for e, _ in r[:a.early]],
            f"last {a.late}": [e for r in runs for e, _ in r[-a.late:]],
            "all": [e for r in runs for e, _ in r],
            f"≥ {LONG_S:g} s": [e for r in runs for e, s in r if s >= LONG_S],
        }
        for phase, eps in phases.items():
            n, counts = mix(eps)
            print(f"| {os.path.basename(d.rstrip('/'))} | {len(runs)} | {phase} | {n} | "
                  f"{share(n, counts)} |")


if __name__ == "__main__":
    main()
