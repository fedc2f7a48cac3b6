#!/usr/bin/env python3
# Issue 31, item 3, phase 9 (session 14): does a critic-only value code near upright let V tell a
# catchable arrival from one that is not? docs/data/swing13/arrival.py's roll-outs (greedy, the
# same hanging starts, V read when the pole first comes within 12 degrees), on agents whose
# observation has the extra critic-only features given as KEY=VALUE task options. Per agent: V's
# median over the held and the other arrivals, the spread of V over all arrivals (its
# interquartile range), the gap between the medians of the arrivals from theta > 0 and from
# theta < 0 (the odd tilt), and the AUC: the chance that a held arrival's V is above a not-held
# one's (ties count half; 0.5 is no ranking), over all pairs and over the pairs that arrive from
# the same side (so that the tilt cannot rank them).
# Usage: PYTHONPATH=<build>/python /usr/bin/python3 arrival.py K [KEY=VALUE ...] POLICY.json...
import os
import statistics
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "swing13"))
import arrival as phase7  # noqa: E402


def value(text):
    if text in ("true", "false"):
        return text == "true"
    try:
        return int(text)
    except ValueError:
        return float(text)


def auc(pairs):
    """pairs: (held V's, not-held V's) groups; the AUC over the pairs within each group."""
    wins = sum((h > n) + 0.5 * (h == n) for held, lost in pairs for h in held for n in lost)
    count = sum(len(held) * len(lost) for held, lost in pairs)
    return f"{wins / count:.2f}" if count else "–"


def main():
    k_eps = int(sys.argv[1])
    task = dict(phase7.TASK)
    task.update({k: value(v) for k, v in (a.split("=", 1) for a in sys.argv[2:] if "=" in a)})
    paths = [a for a in sys.argv[2:] if "=" not in a]
    print("| agent | held | not held | V's IQR over arrivals | side gap | AUC held > not |"
          " AUC within a side |")
    print("|---|---|---|---:|---:|---:|---:|")

    def med(x):
        return f"{statistics.median(x):+.2f} (n {len(x)})" if x else "–"
    for path in paths:
        runs = [r for r in (phase7.arrival(path, k, task) for k in range(k_eps)) if r[0] is not None]
        held = [v for v, _, h in runs if h]
        lost = [v for v, _, h in runs if not h]
        vs = [v for v, _, _ in runs]
        q = statistics.quantiles(vs, n=4) if len(vs) >= 2 else [0.0, 0.0, 0.0]
        sides = [[r for r in runs if r[1] == side] for side in (True, False)]
        gap = (f"{statistics.median(v for v, _, _ in sides[0]) - statistics.median(v for v, _, _ in sides[1]):+.2f}"
               if all(sides) else "–")
        within = [([v for v, _, h in g if h], [v for v, _, h in g if not h]) for g in sides]
        print(f"| {os.path.basename(os.path.dirname(path))} | {med(held)} | {med(lost)} | "
              f"{q[2] - q[0]:.2f} | {gap} | {auc([(held, lost)])} | {auc(within)} |", flush=True)


if __name__ == "__main__":
    main()
