#!/usr/bin/env python3
# Phase 14's confirmation read by pairs: every caught setting of a confirmation CSV (label first,
# as docs/data/tail/gather.sh writes it) against its family's base on the same trial seeds
# (both run under the same preset name and root seed), won within 2,000 episodes, with Wilson
# intervals and an exact McNemar test on the pairs won by one only.
# Usage: /usr/bin/python3 pairs.py CSV
import csv
import sys

from stats import wilson, mcnemar

BASES = ("cac-m0.5-b8", "twin-m0.5-b8", "pg-s0.2-b8")
CAP = 2000


def main():
    won = {}
    with open(sys.argv[1]) as f:
        for r in csv.DictReader(f):
            ok = r["success"] == "1" and int(r["epochs_to_success"]) <= CAP
            won.setdefault(r["setting"], {})[r["seed"]] = ok
    print("| setting | its base | n | base: won within 2,000 | setting: won | by the setting only |"
          " by the base only | McNemar p |")
    print("|---|---|---:|---|---|---:|---:|---:|")
    total = [0, 0, 0, 0, 0]  # n, base won, setting won, by the setting only, by the base only
    for label in won:
        base = next((b for b in BASES if label.startswith(b + "-")), None)
        if base is None or base not in won:
            continue
        seeds = [s for s in won[label] if s in won[base]]
        if len(seeds) != len(won[label]):
            sys.exit(f"pairs.py: {label} and {base} were not run on the same trial seeds")
        n = len(seeds)
        b = sum(won[base][s] for s in seeds)
        k = sum(won[label][s] for s in seeds)
        only_s = sum(won[label][s] and not won[base][s] for s in seeds)
        only_b = sum(won[base][s] and not won[label][s] for s in seeds)
        print(f"| `{label}` | `{base}` | {n} | {b}/{n} {wilson(b, n)} | {k}/{n} {wilson(k, n)} |"
              f" {only_s} | {only_b} | {mcnemar(only_s, only_b):.3g} |")
        total = [t + x for t, x in zip(total, (n, b, k, only_s, only_b))]
    n, b, k, only_s, only_b = total
    if n:
        print(f"| all of them | their bases | {n} | {b}/{n} {wilson(b, n)} | {k}/{n} {wilson(k, n)} |"
              f" {only_s} | {only_b} | {mcnemar(only_s, only_b):.3g} |")


if __name__ == "__main__":
    main()
