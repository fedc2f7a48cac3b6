#!/usr/bin/env python3
# Summarizes measure.py's files (issue 31): per learner, trials solved within the run's epochs;
# the actor signal at the failing step (median over failed epochs 1-10 / 11-50 / 51-200); V's
# spread along an epoch; the actor's weights along d, the direction every solved trial of issue
# 24's mechanism run shares, after 5-100 epochs; and from the state grid at checkpoint epochs,
# V's spread over the states, its asymmetry (the true V is even: V(-s) = V(s)), and V falling
# minus V recovering at theta 0.15 rad (theta_dot +1 against -1 rad/s; < 0: the critic ranks
# the falling state worse, as the true V does).
# Usage: /usr/bin/python3 analyze.py PREFIX...   (each PREFIX-epochs.csv.gz, PREFIX-vgrid.csv.gz)
import csv
import gzip
import math
import statistics
import sys
from collections import defaultdict

# issue 24's d on the scaled (x, x_dot, theta, theta_dot) (docs/data/credit/mechanism/progress.csv)
D = [0.14, 0.14, 0.76, 0.62]
D = [v / math.sqrt(sum(x * x for x in D)) for v in D]


def med(xs):
    xs = [x for x in xs if not math.isnan(x)]
    return statistics.median(xs) if xs else math.nan


def main():
    trials = defaultdict(list)
    grid = defaultdict(dict)
    for prefix in sys.argv[1:]:
        with gzip.open(prefix + "-epochs.csv.gz", "rt") as f:
            for r in csv.DictReader(f):
                trials[(r["learner"], r["seed"])].append(r)
        with gzip.open(prefix + "-vgrid.csv.gz", "rt") as f:
            for r in csv.DictReader(f):
                grid[(r["learner"], r["seed"], int(r["epoch"]))][
                    (float(r["theta"]), float(r["theta_dot"]))] = float(r["v"])
    labels = list(dict.fromkeys(k[0] for k in trials))
    print("| learner | solved within 200 | delta at the failing step, epochs 1-10 / 11-50 / 51-200 "
          "| V's std along an epoch, 1-10 / 11-50 | weight along d after 5, 10, 25, 50, 100 epochs |")
    print("|---|---|---|---|---|")
    for label in labels:
        tr = [v for k, v in trials.items() if k[0] == label]
        solved = sum(t[-1]["outcome"] == "success" for t in tr)
        diverged = sum(t[-1]["outcome"] == "diverged" for t in tr)
        n = len(tr)
        # a diverged run's last row holds the error, not weights: its epochs before it count
        tr = [t for t in ([r for r in t if r["outcome"] != "diverged"] for t in tr) if t]

        def window(lo, hi, key, fail_only=False):
            return med([float(r[key]) for t in tr for r in t if lo <= int(r["epoch"]) <= hi
                        and r[key] != "" and (not fail_only or r["outcome"] == "fail")])

        deltas = [window(lo, hi, "sig_terminal", True) for lo, hi in ((1, 10), (11, 50), (51, 200))]
        spread = [window(lo, hi, "v_std") for lo, hi in ((1, 10), (11, 50))]
        along = []
        for c in (5, 10, 25, 50, 100):
            along.append(med([sum(a * b for a, b in zip(D, map(float, t[min(c, len(t)) - 1]["w"]
                                                              .split(";")))) for t in tr]))
        runs = f"{solved}/{n}" + (f" ({diverged} diverged)" if diverged else "")
        print(f"| {label} | {runs} | " + " / ".join(f"{v:+.2f}" for v in deltas) +
              " | " + " / ".join(f"{v:.3f}" for v in spread) + " | " +
              ", ".join(f"{v:+.2f}" for v in along) + " |")
    print()
    print("| learner | epoch | V's std over the 21 states | asymmetry, mean abs V(s) - V(-s) "
          "| V(0.15, +1) - V(0.15, -1) |")
    print("|---|---|---|---|---|")
    for label in labels:
        for c in (5, 10, 25, 50):
            stds, asym, fall = [], [], []
            for (lab, _, e), m in grid.items():
                if lab != label or e != c:
                    continue
                vals = list(m.values())
                mean = sum(vals) / len(vals)
                stds.append(math.sqrt(sum((v - mean) ** 2 for v in vals) / len(vals)))
                asym.append(sum(abs(m[s] - m[(-s[0] + 0.0, -s[1] + 0.0)]) for s in m) / len(m))
                fall.append(m[(0.15, 1.0)] - m[(0.15, -1.0)])
            if stds and max(stds) > 0:
                print(f"| {label} | {c} | {med(stds):.3f} | {med(asym):.3f} | {med(fall):+.3f} |")


if __name__ == "__main__":
    main()
