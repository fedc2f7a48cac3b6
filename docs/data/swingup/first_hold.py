#!/usr/bin/python3
"""The time-to-first-hold curve of the untuned swing-up sweeps (docs/swingup.md): per learner,
the fraction of its trials with a first held episode (the pole within 12 deg over the last 10 s
of a 20 s episode: the task's success) by episode n, from the reruns of first_hold.sh; dashed,
the fraction won (three held episodes in a row) by episode n, from the sweep's trials.csv.
Writes docs/data/swingup/first_hold.csv (one row per trial) and the plot.
Usage: docs/data/swingup/first_hold.py OUT.png SWEEP_DIR...   (from the worktree root)"""
import csv
import pathlib
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

RERUNS = pathlib.Path("out/first_hold")
CAP = 2000  # episodes per trial (the sweep's --max-epochs)


def first_hold(algo, trial):
    """The first held episode of a rerun, after checking that it is the sweep's trial: the
    same epochs and the same summed steps."""
    rows = list(csv.DictReader(open(RERUNS / algo / trial["trial"] / "epochs.csv")))
    steps = sum(int(r["steps"]) for r in rows)
    if (len(rows), steps) != (int(trial["epochs"]), int(trial["steps"])):
        sys.exit(f"first_hold.py: the rerun of {algo} trial {trial['trial']} is not the sweep's")
    return next((int(r["epoch"]) for r in rows if r["outcome"] == "success"), None)


def main():
    out, sweeps = sys.argv[1], sys.argv[2:]
    table = []
    fig, ax = plt.subplots(figsize=(7, 4.5))
    by_algo = {}
    for sweep in sweeps:
        for t in csv.DictReader(open(pathlib.Path(sweep) / "trials.csv")):
            by_algo.setdefault(t["algo"], []).append(t)
    colors = ["tab:red", "tab:blue", "tab:green", "tab:orange", "tab:gray"]
    for (algo, trials), color in zip(by_algo.items(), colors):
        firsts, wins = [], []
        for t in trials:
            f = first_hold(algo, t)
            w = int(t["epochs_to_success"]) if t["success"] == "1" else None
            table.append((algo, t["trial"], f, w))
            firsts.append(f)
            wins.append(w)
        n = len(trials)
        for values, style, what in ((firsts, "-", "first hold"), (wins, "--", "won")):
            done = sorted(v for v in values if v is not None)
            xs = [0] + [v for v in done for _ in (0, 1)] + [CAP]
            ys = [0] + [y for i in range(len(done)) for y in (i / n, (i + 1) / n)] + [len(done) / n]
            ax.plot(xs, ys, style, color=color, label=f"{algo}: {what} ({len(done)}/{n})")
    ax.set_xlim(0, CAP)
    ax.set_ylim(0, 1)
    ax.set_xlabel("episode n")
    ax.set_ylabel("fraction of trials")
    ax.set_title("swing-up, seeds never tuned on: first held episode and win by episode n")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8, loc="upper left")
    fig.tight_layout()
    fig.savefig(out, dpi=100)
    with open("docs/data/swingup/first_hold.csv", "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["algo", "trial", "first_hold_episode", "won_episode"])
        for row in table:
            w.writerow(["" if v is None else v for v in row])


if __name__ == "__main__":
    main()
