#!/usr/bin/env python3
# Issue 31, item 3 (session 11): per trial, what mechanism.py's episodes say about the four
# upright weights' signs: when the top is first reached, how often it is reached, when the
# signs first become the hand catch's (all four positive) and whether they stay, how the
# episodes end, the actor signal near upright, and the effective steps (summed squared input).
# Usage: /usr/bin/python3 analyze.py EPISODES.csv.gz... > mechanism.md
import csv
import gzip
import statistics as st
import sys

SIGNS = ("theta", "theta_dot", "x", "x_dot")


def trials(paths):
    out = {}
    for p in paths:
        for r in csv.DictReader(gzip.open(p, "rt")):
            out.setdefault((r["learner"], r["seed"]), []).append(r)
    return out


def vec(s):
    return [float(v) for v in s.split(";")]


def main():
    data = trials(sys.argv[1:])
    print("| learner | trial seed | won at | episodes | first episode within 30° | episodes "
          "within 30° | steps within 30° (12°) | track ends | first all four + | "
          "sign flips after it | final upright weights (θ, θ̇, x, ẋ) | signal per step "
          "within 30° |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|")
    ratios = []
    for (label, seed), rows in data.items():
        won = rows[-1]["end"] == "held" and len(rows) < 2000 or (
            len(rows) == 2000 and all(r["end"] == "held" for r in rows[-3:]))
        up = [r for r in rows if int(r["steps_up30"]) > 0]
        first_up = up[0]["episode"] if up else "–"
        s30 = sum(int(r["steps_up30"]) for r in rows)
        s12 = sum(int(r["steps_up12"]) for r in rows)
        track = sum(r["end"] == "track" for r in rows)
        pos = [all(v > 0 for v in vec(r["w_upright"])) for r in rows]
        first_pos = next((i for i, p in enumerate(pos) if p), None)
        flips = sum(1 for a, b in zip(pos[first_pos:], pos[first_pos + 1:]) if a and not b) \
            if first_pos is not None else 0
        sig = sum(float(r["signal_sum_up30"]) for r in rows)
        w = vec(rows[-1]["w_upright"])
        print(f"| {label} | {seed} | {rows[-1]['episode'] if won else '–'} | {len(rows)} | "
              f"{first_up} | {len(up)} | {s30} ({s12}) | {track} | "
              f"{rows[first_pos]['episode'] if first_pos is not None else '–'} | {flips} | "
              f"{', '.join(f'{v:+.1f}' for v in w)} | {sig / s30 if s30 else 0:+.4f} |")
        # the effective step: summed squared input per episode, upright features against the
        # grid's mean unit and its largest, over the episodes that reach within 30 degrees
        for r in up:
            u = vec(r["sumsq_upright"])
            ratios.append((u, float(r["sumsq_grid_mean"]), float(r["sumsq_grid_max"])))
    if ratios:
        print()
        print("Summed squared input per episode over the episodes that reach within 30° "
              f"({len(ratios)} episodes), median: upright features "
              + ", ".join(f"{n} {st.median(u[i] for u, _, _ in ratios):.3g}"
                          for i, n in enumerate(SIGNS))
              + f"; grid mean unit {st.median(m for _, m, _ in ratios):.3g}, largest grid unit "
              f"{st.median(x for _, _, x in ratios):.3g}. Ratio feature / grid mean unit "
              "(median): "
              + ", ".join(f"{n} {st.median(u[i] / m for u, m, _ in ratios):.3g}"
                          for i, n in enumerate(SIGNS))
              + "; / largest grid unit: "
              + ", ".join(f"{n} {st.median(u[i] / x for u, _, x in ratios):.3g}"
                          for i, n in enumerate(SIGNS)) + ".")


if __name__ == "__main__":
    main()
