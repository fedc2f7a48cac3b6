#!/usr/bin/env python3
# Issue 31, item 3 (session 11): per trial, what mechanism.py's episodes say about the four
# upright weights' signs: when the top is first reached and how often, when the signs first
# become the hand catch's (all four positive) and whether they stay, how the episodes end, the
# actor signal near upright, how much of the weights' change the episode's last step makes
# (the track end's penalty), the tanh unit's slope near upright early and late (does learning
# freeze?), and the effective steps (summed squared input) of the upright features and the grid.
# Usage: /usr/bin/python3 analyze.py EPISODES.csv.gz... > mechanism.md
import csv
import gzip
import math
import statistics as st
import sys

NAMES = ("θ", "θ̇", "x", "ẋ")
PHASES = ((0, 300), (300, 1000), (1000, 2000))


def vec(s):
    return [float(v) for v in s.split(";")]


def norm(v):
    return math.sqrt(sum(a * a for a in v))


def trials(paths):
    out = {}
    for p in paths:
        for r in csv.DictReader(gzip.open(p, "rt")):
            out.setdefault((r["learner"], r["seed"]), []).append(r)
    return out


def med(values, fmt):
    values = list(values)
    return fmt.format(st.median(values)) if values else "–"


def main():
    data = trials(sys.argv[1:])
    print("| learner | trial seed | won at | episodes reaching 30° (of all) | steps within 30° "
          "(12°) | track ends | first all four + | lost them again | final upright weights "
          "(θ, θ̇, x, ẋ) | signal per step within 30° | last step's share of the weights' "
          "change | slope φ′ within 30°, episodes 1–300 / 301–1000 / 1001–2000 "
          "| weight change per 1000 steps within 30°, same phases |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    ratios, gaps = {}, {}
    for (label, seed), rows in data.items():
        won = len(rows) >= 3 and all(r["end"] == "held" for r in rows[-3:])
        up = [r for r in rows if int(r["steps_up30"]) > 0]
        s30 = sum(int(r["steps_up30"]) for r in rows)
        s12 = sum(int(r["steps_up12"]) for r in rows)
        track = sum(r["end"] == "track" for r in rows)
        pos = [all(v > 0 for v in vec(r["w_upright"])) for r in rows]
        first = next((i for i, p in enumerate(pos) if p), None)
        lost = sum(1 for a, b in zip(pos[first:], pos[first + 1:]) if a and not b) \
            if first is not None else 0
        sig = sum(float(r["signal_sum_up30"]) for r in rows)
        prev = [0.0] * 4
        total = last = 0.0
        moves = []
        for r in rows:
            w = vec(r["w_upright"])
            d = norm([b - a for a, b in zip(prev, w)])
            total += d
            last += norm(vec(r["dw_upright_last_step"]))
            moves.append(d)
            prev = w
        slopes, rates = [], []
        for lo, hi in PHASES:
            sel = [(r, m) for r, m in zip(rows[lo:hi], moves[lo:hi]) if r["slope_up30"]]
            slopes.append(med((float(r["slope_up30"]) for r, _ in sel), "{:.2f}"))
            n = sum(int(r["steps_up30"]) for r, _ in sel)
            rates.append(f"{1000 * sum(m for _, m in sel) / n:.1f}" if n else "–")
        w = vec(rows[-1]["w_upright"])
        print(f"| {label} | {seed} | {rows[-1]['episode'] if won else '–'} | {len(up)} "
              f"({len(rows)}) | {s30} ({s12}) | {track} | "
              f"{rows[first]['episode'] if first is not None else '–'} | {lost} | "
              f"{', '.join(f'{v:+.1f}' for v in w)} | {sig / s30 if s30 else 0:+.4f} | "
              f"{last / total:.0%} | {' / '.join(slopes)} | {' / '.join(rates)} |")
        for r in up:
            ratios.setdefault(label, []).append((vec(r["sumsq_upright"]),
                                                 float(r["sumsq_grid_mean"]),
                                                 float(r["sumsq_grid_max"])))
            if r["end"] == "track":
                gaps.setdefault(label, []).append(int(r["steps_after_up30"]))
    for label in ratios:
        summary(label, ratios[label], gaps.get(label, []))


def summary(label, ratios, gaps):
    print()
    print(f"{label}: over the {len(ratios)} episodes that reach within 30°, the summed squared "
          "input per "
          "episode (median): upright features "
          + ", ".join(f"{n} {st.median(u[i] for u, _, _ in ratios):.3g}"
                      for i, n in enumerate(NAMES))
          + f"; the grid's mean unit {st.median(m for _, m, _ in ratios):.3g}, its largest "
          f"{st.median(x for _, _, x in ratios):.3g}. Per episode, feature / the grid's mean "
          "unit (median): "
          + ", ".join(f"{n} {st.median(u[i] / m for u, m, _ in ratios):.3g}"
                      for i, n in enumerate(NAMES))
          + "; feature / the grid's largest unit: "
          + ", ".join(f"{n} {st.median(u[i] / x for u, _, x in ratios):.3g}"
                      for i, n in enumerate(NAMES))
          + ". With one actor step for every input, these are the ratios of the weights' "
          "effective steps.")
    if gaps:
        q = st.quantiles(gaps, n=4)
        print()
        print(f"Of these, {len(gaps)} end at the track: the last step within 30° came "
              f"{q[0] * 0.01:.2f} / {st.median(gaps) * 0.01:.2f} / {q[2] * 0.01:.2f} s "
              "(quartiles) before the track end.")


if __name__ == "__main__":
    main()
