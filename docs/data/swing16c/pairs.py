#!/usr/bin/env python3
# The probe's pairs: each trial seed's outcome within 2,000 episodes with the actor's step
# lowered after the first held episode (switch-*.csv) and unchanged (the sweep's row in
# budget3591-trials.csv / diag3591-trials.csv), with Wilson intervals and an exact McNemar test.
# Usage: /usr/bin/python3 pairs.py  (run in docs/data/swing16c)
import csv
import math
import os
import statistics

here = os.path.dirname(os.path.abspath(__file__))
RUNS = [("switch-preset.csv", "budget3591-trials.csv", "cac-bounded-swingup-gated",
         "bounded CAC, the preset name's"),
        ("switch-set.csv", "diag3591-trials.csv", "cac-m0.5-b8", "bounded CAC, the --set name's")]
OTHERS = [("switch-twin.csv", "budget3591-trials.csv", "twin-m0.5-b8", "bounded critic-off twin"),
          ("switch-pg.csv", "budget3591-trials.csv", "pg-s0.2-b8", "bounded PG")]


def wilson(k, n, z=1.959963984540054):
    p = k / n
    d = 1 + z * z / n
    c = p + z * z / (2 * n)
    h = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n))
    return f"[{(c - h) / d:.2f}, {(c + h) / d:.2f}]"


def mcnemar(b, c):  # exact two-sided: the discordant pairs as Binomial(b + c, 1/2)
    n = b + c
    k = min(b, c)
    return min(1.0, 2 * sum(math.comb(n, i) for i in range(k + 1)) / 2 ** n) if n else 1.0


def pairs_of(probe, sweep, label):
    base = {}
    with open(os.path.join(here, sweep)) as f:
        for r in csv.DictReader(f):
            if r["setting"] == label:
                e = r["epochs_to_success"]
                base[r["seed"]] = (r["success"] == "1" and int(e) <= 2000,
                                   int(e) if r["success"] == "1" else None)
    with open(os.path.join(here, probe)) as f:
        return [(base[r["seed"]], (r["success"] == "1", int(r["episodes"])))
                for r in csv.DictReader(f)]


def row(what, pairs):
    n = len(pairs)
    u = sum(b[0] for b, _ in pairs)
    p = sum(s[0] for _, s in pairs)
    only_p = sum(s[0] and not b[0] for b, s in pairs)
    only_u = sum(b[0] and not s[0] for b, s in pairs)
    print(f"| {what} | {n} | {u}/{n} {wilson(u, n)} | {p}/{n} {wilson(p, n)} | {only_p} |"
          f" {only_u} | {mcnemar(only_p, only_u):.3g} |")


def main():
    print("| trial seeds | n | unchanged: won within 2,000 | step 3 → 1 after the first held |"
          " won by the probe only | by the unchanged only | McNemar p |")
    print("|---|---:|---|---|---:|---:|---:|")
    allp = []
    for probe, sweep, label, what in RUNS:
        pairs = pairs_of(probe, sweep, label)
        allp += pairs
        row(what, pairs)
    row("bounded CAC, all 40", allp)
    for probe, sweep, label, what in OTHERS:
        if os.path.exists(os.path.join(here, probe)):
            row(what, pairs_of(probe, sweep, label))
    won_p = [s[1] for _, s in allp if s[0]]
    won_u = [b[1] for b, _ in allp if b[0]]
    print()
    print(f"Episodes of the bounded CAC's won trials within 2,000: the probe's median {statistics.median(won_p):g}"
          f" ({min(won_p)}–{max(won_p)}), the unchanged trials' {statistics.median(won_u):g}"
          f" ({min(won_u)}–{max(won_u)}).")


if __name__ == "__main__":
    main()
