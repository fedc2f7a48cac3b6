#!/usr/bin/env python3
# Issue 31, item 3, phase 9 (session 14): does a critic-only value code near upright let V tell a
# catchable arrival from one that is not? docs/data/swing13/arrival.py's roll-outs (greedy, the
# same hanging starts, V read when the pole first comes within 12 degrees), on agents whose
# observation has the extra critic-only features given as KEY=VALUE task options. Per agent: V's
# median over the held and the other arrivals, the spread of V over all arrivals (its
# interquartile range), and the AUC: the chance that a held arrival's V is above a not-held one's
# (ties count half; 0.5 is no ranking).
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


def auc(held, lost):
    if not held or not lost:
        return "–"
    wins = sum((h > n) + 0.5 * (h == n) for h in held for n in lost)
    return f"{wins / (len(held) * len(lost)):.2f}"


def main():
    k_eps = int(sys.argv[1])
    task = dict(phase7.TASK)
    task.update({k: value(v) for k, v in (a.split("=", 1) for a in sys.argv[2:] if "=" in a)})
    paths = [a for a in sys.argv[2:] if "=" not in a]
    print("| agent | held | not held | V's IQR over arrivals | AUC held > not |")
    print("|---|---|---|---:|---:|")

    def med(x):
        return f"{statistics.median(x):+.2f} (n {len(x)})" if x else "–"
    for path in paths:
        runs = [r for r in (phase7.arrival(path, k, task) for k in range(k_eps)) if r[0] is not None]
        held = [v for v, _, h in runs if h]
        lost = [v for v, _, h in runs if not h]
        vs = [v for v, _, _ in runs]
        q = statistics.quantiles(vs, n=4) if len(vs) >= 2 else [0.0, 0.0, 0.0]
        print(f"| {os.path.basename(os.path.dirname(path))} | {med(held)} | {med(lost)} | "
              f"{q[2] - q[0]:.2f} | {auc(held, lost)} |", flush=True)


if __name__ == "__main__":
    main()
