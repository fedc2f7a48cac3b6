#!/usr/bin/env python3
# What the slow trials of cac-rbf-ct have in common (issue 31, item 4): reads probe.py's files
# for the tail trials and the controls and prints, per group, medians of the epoch-level
# measures over epoch windows, how the failed epochs end (the track or the angle; for a track
# failure the pole's lean toward the motion), the policy's push at rest leaning 0.1 rad
# (a_max pi(0.1 rad, 0) - g tan 0.1: > 0 pushes the cart under the pole), and each tail trial's
# course.
# Usage: PYTHONPATH=<build>/python /usr/bin/python3 analyze.py TAIL.csv.gz CTRL.csv.gz
import csv
import gzip
import sys
from statistics import median

import numpy as np

import cac

A_MAX = 10.0  # m/s^2, paper2014's actuation
G = 9.81
THETA_SCALE, THETA_DOT_SCALE = 0.3, 1.5  # the observation's scales (rad, rad/s)
# cac-rbf-ct's actor code: 9 x 9 centres over +-2, made odd (40 units)
GRID = cac.RbfCode([9, 9], [(-2.0, 2.0), (-2.0, 2.0)])


def push_margin(w, theta, theta_dot=0.0):
    """a_max pi(theta, theta_dot) - g tan(theta) [m/s^2]: the mean policy's push beyond what
    holds a pole leaning by theta still (> 0: it brings the pole back)."""
    o = np.array([theta / THETA_SCALE, theta_dot / THETA_DOT_SCALE])
    f = (GRID.encode(o) - GRID.encode(-o))[: w.size]
    return A_MAX * np.tanh(f @ w) - G * np.tan(theta)


def load(path):
    trials = {}
    with gzip.open(path, "rt") as f:
        for r in csv.DictReader(f):
            trials.setdefault(r["seed"], []).append(r)
    return trials


def num(r, k):
    return float(r[k])


def wvec(r):
    return np.array([float(v) for v in r["w"].split(";")])


def solved_direction(groups):
    # the mean unit vector of the final weights of every solved trial
    ws = []
    for trials in groups:
        for rows in trials.values():
            if rows[-1]["outcome"] == "success":
                w = wvec(rows[-1])
                ws.append(w / np.linalg.norm(w))
    d = np.mean(ws, axis=0)
    return d / np.linalg.norm(d)


WINDOWS = [(1, 1), (2, 5), (6, 20), (21, 50), (51, 200), (201, 1000)]
KEYS = ["steps", "v_first", "v_min", "v_max", "v_mean", "delta_end", "noise_mean", "dw",
        "w_norm", "w_max", "readout_norm", "hidden_norm", "mean_abs_action"]


def summarize(name, trials, d):
    print(f"== {name}: {len(trials)} trials; epochs {sorted(len(r) for r in trials.values())}")
    for lo, hi in WINDOWS:
        rows = [r for rs in trials.values() for r in rs if lo <= int(r["epoch"]) <= hi]
        if not rows:
            continue
        line = [f"epochs {lo}-{hi} (n={len(rows)})"]
        for k in KEYS:
            line.append(f"{k} {median(num(r, k) for r in rows):.3g}")
        along = [float(wvec(r) @ d) for r in rows]
        line.append(f"w.d {median(along):.3g}")
        # the share of the solved direction's large entries (|d| > 0.1) whose sign the
        # weights have wrong
        big = np.abs(d) > 0.1
        wrong = [float(np.mean(np.sign(wvec(r)[big]) != np.sign(d[big]))) for r in rows]
        line.append(f"wrong-sign {median(wrong):.2f}")
        line.append(f"push margin at 0.1 rad {median(push_margin(wvec(r), 0.1) for r in rows):+.2f}")
        fails = [r for r in rows if r["outcome"] == "fail"]
        track = [r for r in fails if abs(num(r, "x_end") - num(r, "x0")) >= 2.39]
        if fails:
            line.append(f"track share {len(track) / len(fails):.2f}")
        if track:
            lean = [abs(num(r, "th_end")) for r in track]
            toward = [np.sign(num(r, "th_end")) == np.sign(num(r, "x_end") - num(r, "x0"))
                      for r in track]
            line.append(f"track: |theta_end| {median(lean):.3f} rad, toward motion "
                        f"{np.mean(toward):.2f}, steps {median(int(r['steps']) for r in track)}")
        print("  " + "; ".join(line))


def main():
    tail, ctrl = load(sys.argv[1]), load(sys.argv[2])
    d = solved_direction([tail, ctrl])
    print("solved direction d (40 weights):", " ".join(f"{v:.2f}" for v in d))
    summarize("tail (> 300 epochs)", tail, d)
    summarize("controls", ctrl, d)
    print("== each tail trial: epochs, first-epoch start (theta0, thetadot0), first 5 epochs' "
          "steps, w.d at epochs 1/5/20/50/100/200, readout norm at 1/20/200")
    for seed, rows in tail.items():
        def at(e, k):
            return num(rows[min(e, len(rows)) - 1], k)
        wd = [float(wvec(rows[min(e, len(rows)) - 1]) @ d) for e in (1, 5, 20, 50, 100, 200)]
        print(f"  {seed}: {len(rows)}; th0 {at(1, 'th0'):.4f} thd0 {at(1, 'thd0'):.4f}; steps "
              f"{[int(r['steps']) for r in rows[:5]]}; w.d {[round(v, 2) for v in wd]}; "
              f"readout {[round(at(e, 'readout_norm'), 2) for e in (1, 20, 200)]}")


if __name__ == "__main__":
    main()
