#!/usr/bin/python3
"""The time-to-first-hold curve of the untuned swing-up sweeps (docs/swingup.md): per learner,
the fraction of its trials with a first held episode (the pole within 12 deg over the last 10 s
of a 20 s episode: the task's success) by episode n, from the reruns of first_hold.sh; dashed,
the fraction won (three held episodes in a row) by episode n, from the sweep's trials.csv.
Writes docs/data/swingup/first_hold.csv (one row per trial) and the plot (with gnuplot, as the
suite's own plots).
Usage: docs/data/swingup/first_hold.py OUT.png SWEEP_DIR...   (from the worktree root)"""
import csv
import pathlib
import subprocess
import sys
import tempfile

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
    by_algo = {}
    for sweep in sweeps:
        for t in csv.DictReader(open(pathlib.Path(sweep) / "trials.csv")):
            by_algo.setdefault(t["algo"], []).append(t)
    colors = ["#d62728", "#1f77b4", "#2ca02c", "#ff7f0e", "#7f7f7f"]
    tmp = pathlib.Path(tempfile.mkdtemp(prefix="first_hold_"))
    plots = []
    for k, ((algo, trials), color) in enumerate(zip(by_algo.items(), colors)):
        firsts, wins = [], []
        for t in trials:
            f = first_hold(algo, t)
            w = int(t["epochs_to_success"]) if t["success"] == "1" else None
            table.append((algo, t["trial"], f, w))
            firsts.append(f)
            wins.append(w)
        n = len(trials)
        for values, dash, what in ((firsts, 1, "first hold"), (wins, 2, "won")):
            done = sorted(v for v in values if v is not None)
            data = tmp / f"{k}_{dash}.dat"
            with open(data, "w") as f:  # the fraction done by episode n, as steps
                f.write("0 0\n")
                for i, v in enumerate(done):
                    f.write(f"{v} {i / n}\n{v} {(i + 1) / n}\n")
                f.write(f"{CAP} {len(done) / n}\n")
            plots.append(f"'{data}' with lines lw 2 dt {dash} lc rgb '{color}' "
                         f"title '{algo}: {what} ({len(done)}/{n})'")
    script = "\n".join([
        f"set terminal pngcairo size 900,600 font ',10'",
        f"set output '{out}'",
        "set title 'swing-up, root seed 2401 (never tuned on): first held episode and win by episode n'",
        "set xlabel 'episode n'",
        "set ylabel 'fraction of the 20 trials'",
        f"set xrange [0:{CAP}]",
        "set yrange [0:0.5]",
        "set grid",
        "set key below maxrows 4",
        "plot " + ", ".join(plots),
    ])
    subprocess.run(["gnuplot"], input=script, text=True, check=True)
    with open("docs/data/swingup/first_hold.csv", "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["algo", "trial", "first_hold_episode", "won_episode"])
        for row in table:
            w.writerow(["" if v is None else v for v in row])


if __name__ == "__main__":
    main()
