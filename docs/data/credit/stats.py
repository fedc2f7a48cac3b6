#!/usr/bin/python3
"""Statistics of the E2-again sweeps (docs/results.md §5, "The bootstrapped critic"), after docs/data/ct/stats.py.

Each argument is LABEL=trials.csv (the label names the learner: the critic-on and critic-off runs
of cac-ct-long share the preset name, and so their trial seeds). Per (label, dt): successes with
a Wilson 95% interval; median and p90 epochs to success over ALL trials, a failed or capped trial
counting as beyond the cap (inf); bootstrap 95% intervals of both (4,000 resamples). With
--base LABEL: the ratio median(other) / median(base) per dt with a bootstrap 95% interval,
paired (trials resampled together) when the two cells have the same trial seeds, else both cells
resampled independently. A ratio > 1 means the base is faster. Each cell and each ratio
draws from its own generator, seeded from its labels, so adding a file changes no other number.
Usage: stats.py [--base cac] LABEL=trials.csv ...   (Debian's python3 + numpy)"""
import argparse
import csv
import math
import zlib

import numpy as np

Z = 1.959964  # two-sided 95 %
BOOT = 4000
INF = float("inf")


def wilson(k, n):
    p = k / n
    d = 1 + Z * Z / n
    c = (p + Z * Z / (2 * n)) / d
    h = Z * math.sqrt(p * (1 - p) / n + Z * Z / (4 * n * n)) / d
    return max(0.0, c - h), min(1.0, c + h)


def p90(x, axis=None):
    return np.percentile(x, 90, axis=axis, method="higher")


def interval(m):
    m = m[~np.isnan(m)]
    return np.percentile(m, 2.5, method="lower"), np.percentile(m, 97.5, method="higher")


def cell_rng(label, dt):
    return np.random.default_rng(zlib.crc32(f"{label},{dt}".encode()))


def fmt(v):
    return "inf" if v == INF else f"{v:.4g}"


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--base", default="")
    ap.add_argument("cells", nargs="+")
    a = ap.parse_args()
    cells = {}
    for spec in a.cells:
        label, path = spec.split("=", 1)
        for r in csv.DictReader(open(path)):
            cells.setdefault((label, r["dt"]), []).append(r)
    print("| learner | dt [s] | successes | rate [95% CI] | median epochs [95% CI] |"
          " p90 epochs [95% CI] |")
    print("|---|---:|---:|---|---|---|")
    eps = {}
    for (label, dt), rs in cells.items():
        rs.sort(key=lambda r: int(r["trial"]))
        n = len(rs)
        k = sum(r["success"] == "1" for r in rs)
        lo, hi = wilson(k, n)
        e = np.array([float(r["epochs_to_success"]) if r["success"] == "1" else INF for r in rs])
        eps[(label, dt)] = (e, [r["seed"] for r in rs])
        rng = cell_rng(label, dt)
        s = rng.choice(e, size=(BOOT, n), replace=True)
        mlo, mhi = interval(np.median(s, axis=1))
        plo, phi = interval(p90(s, axis=1))
        print(f"| {label} | {dt} | {k}/{n} | {k/n:.2f} [{lo:.2f}, {hi:.2f}] | "
              f"{fmt(np.median(e))} [{fmt(mlo)}, {fmt(mhi)}] | {fmt(p90(e))} [{fmt(plo)}, {fmt(phi)}] |")
    if not a.base:
        return
    print()
    print("| dt [s] | other | median other / median " + a.base + " [95% CI] | resampling |")
    print("|---:|---|---|---|")
    for (label, dt), (e, seeds) in eps.items():
        if label == a.base or (a.base, dt) not in eps:
            continue
        eb, sb = eps[(a.base, dt)]
        rng = cell_rng(label + "/" + a.base, dt)
        with np.errstate(invalid="ignore", divide="ignore"):
            if seeds == sb:
                idx = rng.integers(0, len(e), size=(BOOT, len(e)))
                r = np.median(e[idx], axis=1) / np.median(eb[idx], axis=1)
                how = "paired"
            else:
                so = np.median(rng.choice(e, size=(BOOT, len(e))), axis=1)
                sbb = np.median(rng.choice(eb, size=(BOOT, len(eb))), axis=1)
                r = so / sbb
                how = "independent"
            point = np.median(e) / np.median(eb)
        lo, hi = interval(r)
        print(f"| {dt} | {label} | {fmt(point)} [{fmt(lo)}, {fmt(hi)}] | {how} |")


if __name__ == "__main__":
    main()
