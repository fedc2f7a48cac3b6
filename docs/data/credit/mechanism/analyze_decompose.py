#!/usr/bin/env python3
# Projects the actor's updates onto the direction every learner's solution shares (issue 24's
# mechanism): d = the mean unit weight vector of the trials of epochs.csv solved within its
# epochs; then per learner and window of epochs, how far the weights have moved along d, and
# what the terminal step, the path's drift (mean r_int times the summed trace) and the path's
# fluctuation (the rest) contributed to it (decompose.csv).
#
# Usage: /usr/bin/python3 analyze_decompose.py epochs.csv decompose.csv progress.csv split.csv
import csv
import gzip
import math
import statistics
import sys
from collections import defaultdict

CHECKPOINTS = [5, 10, 25, 50, 100, 200]  # epochs at which the progress along d is read
WINDOWS = [(1, 10), (11, 50)]  # the catch's first epochs, and the rest of decompose.csv's


def vec(s):
    return [float(x) for x in s.split(";")]


def dot(a, b):
    return sum(x * y for x, y in zip(a, b))


def norm(a):
    return math.sqrt(dot(a, a))


def solution_direction(rows):
    last = {}
    for r in rows:
        last[(r["learner"], r["seed"])] = r
    units = []
    for r in last.values():
        if r["outcome"] == "success":  # the trial's last epoch is its third success
            w = vec(r["w"])
            units.append([x / norm(w) for x in w])
    mean = [sum(u[i] for u in units) / len(units) for i in range(len(units[0]))]
    d = [x / norm(mean) for x in mean]
    cos = [dot(u, d) for u in units]
    return d, len(units), min(cos)


def read(path):  # measure.py's and decompose.py's outputs, gzipped when named .gz
    return (gzip.open if path.endswith(".gz") else open)(path, "rt", newline="")


def main():
    rows = list(csv.DictReader(read(sys.argv[1])))
    d, n_solved, min_cos = solution_direction(rows)
    print(f"d = {[round(x, 3) for x in d]} from {n_solved} solved trials, min cos {min_cos:.3f}")
    # progress along d at each checkpoint: a solved trial keeps its final weights
    trials = defaultdict(list)
    for r in rows:
        trials[(r["learner"], r["seed"])].append(r)
    progress = []
    for label in dict.fromkeys(r["learner"] for r in rows):
        keys = [k for k in trials if k[0] == label]
        for c in CHECKPOINTS:
            along, solved = [], 0
            for k in keys:
                ep = trials[k]
                r = ep[min(c, len(ep)) - 1]
                if len(ep) <= c and ep[-1]["outcome"] == "success":
                    solved += 1
                along.append(dot(vec(r["w"]), d))
            progress.append({"learner": label, "epoch": c, "trials": len(keys),
                             "solved_by_then": solved,
                             "w_along_d_median": f"{statistics.median(along):.4g}",
                             "w_along_d_mean": f"{statistics.fmean(along):.4g}"})
    with open(sys.argv[3], "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(progress[0].keys()))
        w.writeheader()
        w.writerows(progress)
    # the split of the update along d, summed per trial over the window, median over trials
    dec = list(csv.DictReader(read(sys.argv[2])))
    split = []
    for label in dict.fromkeys(r["learner"] for r in dec):
        for lo, hi in WINDOWS:
            per = defaultdict(lambda: defaultdict(float))
            for r in dec:
                e = int(r["epoch"])
                if r["learner"] != label or not lo <= e <= hi:
                    continue
                t = per[r["seed"]]
                for part in ("term", "path", "drift", "fluct"):
                    v = vec(r[part])
                    t[part + "_along"] += dot(v, d)
                    t[part + "_norm"] += norm(v)
                t["epochs"] += 1
            row = {"learner": label, "epochs": f"{lo}-{hi}", "trials": len(per)}
            for key in ("term_along", "path_along", "drift_along", "fluct_along", "term_norm",
                        "path_norm", "drift_norm", "fluct_norm"):
                vals = [t[key] for t in per.values()]
                row[key + "_median"] = f"{statistics.median(vals):.4g}"
            fl = [t["fluct_along"] / t["fluct_norm"] for t in per.values() if t["fluct_norm"] > 0]
            # how much of the fluctuation's movement is along d (0: no progress, as noise)
            row["fluct_efficiency_median"] = f"{statistics.median(fl):.3g}" if fl else "nan"
            split.append(row)
    with open(sys.argv[4], "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(split[0].keys()))
        w.writeheader()
        w.writerows(split)


if __name__ == "__main__":
    main()
