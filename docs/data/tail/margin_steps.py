#!/usr/bin/env python3
# Which epochs push cac-rbf-ct's policy at a still, leaning pole the wrong way (issue 31, item 4):
# per epoch, the change of the push margin a_max pi(0.1 rad, 0) - g tan 0.1 that the epoch's
# actor updates made (from probe.py's weights before and after it), summed per trial over
# epochs 21-200 and split by how the epoch ended (the track, the angle, or a 10 s success).
# Usage: PYTHONPATH=<build>/python /usr/bin/python3 margin_steps.py PROBE.csv.gz [LABEL]
import csv
import gzip
import sys
from collections import defaultdict
from statistics import mean, median

import numpy as np

from analyze import push_margin, wvec


def main():
    path = sys.argv[1]
    label = sys.argv[2] if len(sys.argv) > 2 else path
    trials = defaultdict(list)
    with gzip.open(path, "rt") as f:
        for r in csv.DictReader(f):
            trials[r["seed"]].append(r)
    per_kind = defaultdict(list)  # kind -> per-trial sums
    counts = defaultdict(list)
    for rows in trials.values():
        sums, n = defaultdict(float), defaultdict(int)
        prev = push_margin(wvec(rows[0]), 0.1)
        for r in rows[1:]:
            m = push_margin(wvec(r), 0.1)
            e = int(r["epoch"])
            if 21 <= e <= 200:
                if r["outcome"] == "success":
                    kind = "success"
                elif abs(float(r["x_end"]) - float(r["x0"])) >= 2.39:
                    kind = "track"
                else:
                    kind = "angle"
                sums[kind] += m - prev
                n[kind] += 1
            prev = m
        for kind in ("track", "angle", "success"):
            per_kind[kind].append(sums[kind])
            counts[kind].append(n[kind])
    print(f"{label}: {len(trials)} trials; epochs 21-200 (or to success): the push margin's change "
          "[m/s^2] summed per trial, by the epoch's end")
    for kind in ("track", "angle", "success"):
        s, c = per_kind[kind], counts[kind]
        per_epoch = [a / b for a, b in zip(s, c) if b]
        print(f"  {kind:8s} epochs per trial {median(c):6.1f}; summed change median {median(s):+.2f}, "
              f"mean {mean(s):+.2f}; per epoch median {median(per_epoch) if per_epoch else 0:+.4f}")


if __name__ == "__main__":
    np.seterr(all="raise")
    main()
