#!/usr/bin/python3
"""Learning curves of the -gated presets' tuning runs (out/tune2 from tune2.sh): the return of
each episode (20-episode running mean) and the cumulative count of held episodes (upright,
|theta| < 12 deg, over the last 10 s of the 20 s episode: the task's success), per run.
Usage: docs/data/swingup/holds.py [OUT.png]   (from the worktree root)"""
import csv
import pathlib
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

ROOT = pathlib.Path("out/tune2")
RUNS = {  # each algorithm's preset setting (docs/swingup.md)
    "cac-swingup-gated": "a3",
    "pg-swingup-gated": "a3k4",
    "cac-nocritic-swingup-gated": "a3k4",
    "cac-linear-swingup-gated": "a10",
}
WINDOW = 20  # episodes of the running mean


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else "docs/img/swingup_gated_holds.png"
    fig, (ret_ax, hold_ax) = plt.subplots(1, 2, figsize=(12, 4.5))
    for algo, label in RUNS.items():
        for seed in (1, 2):
            rows = list(csv.DictReader(open(ROOT / algo / label / f"seed_{seed}" / "epochs.csv")))
            ret = [float(r["return"]) for r in rows]
            mean = [sum(ret[max(0, i - WINDOW + 1): i + 1]) / len(ret[max(0, i - WINDOW + 1): i + 1])
                    for i in range(len(ret))]
            held, count = [], 0
            for r in rows:
                count += r["outcome"] == "success"
                held.append(count)
            name = f"{algo} ({label}), seed {seed}"
            line = ret_ax.plot(range(1, len(ret) + 1), mean, lw=1, label=name)[0]
            hold_ax.plot(range(1, len(held) + 1), held, lw=1.5, color=line.get_color(),
                         ls="-" if seed == 1 else "--", label=name)
    ret_ax.set(xlabel="episode", ylabel=f"return ({WINDOW}-episode running mean)",
               title="return per episode (+20 = upright throughout, -20 hanging)")
    hold_ax.set(xlabel="episode", ylabel="held episodes so far",
                title="episodes held upright over their last 10 s")
    hold_ax.legend(fontsize=7, loc="upper left")
    fig.tight_layout()
    fig.savefig(out, dpi=90)


if __name__ == "__main__":
    main()
