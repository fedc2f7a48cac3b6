#!/usr/bin/env python3
# Issue 31, item 3, phase 5 (session 12): phase 4's per-episode mechanism (docs/data/swing11/
# mechanism.py, unchanged, imported) for the learners of this phase's settings file, plus, per
# trial, the actor's largest grid weight at the end (does the bound also cap the swing's grid
# weights, or only the upright ones?). Writes phase 4's rows; prints per trial the won episode,
# the steps (to check against the sweep) and the largest |grid weight| and |upright weight|.
#
# Usage: PYTHONPATH=<build>/python /usr/bin/python3 mechanism.py OUT.csv.gz LABEL SEED...
#   LABEL: a label of docs/data/swing12/settings.txt or of phase 4's mechanism.py.
import csv
import gzip
import os
import sys

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(here, "..", "swing11"))
import mechanism as m  # noqa: E402  (phase 4's script)

last = {}


def output_weights(agent):
    w = original(agent)
    last["w"] = w
    return w


original = m.output_weights
m.output_weights = output_weights


def settings(path):
    """The settings file's learners as phase 4's LEARNERS entries: (preset, agent, task)."""
    out = {}
    with open(path, encoding="utf-8") as f:
        for line in f:
            parts = line.split()
            if not parts or parts[0].startswith("#"):
                continue
            preset, agent, task = None, {}, {}
            for kv in parts[1:]:
                key, value = kv.split("=", 1)
                if key == "algo":
                    preset = value
                elif key.startswith("agent."):
                    agent[key[len("agent."):]] = value if key.endswith("kind") else float(value)
                elif key.startswith("task."):
                    task[key[len("task."):]] = (value == "true" if value in ("true", "false")
                                                else float(value))
            out[parts[0]] = (preset, agent, task)
    return out


def main(extra=()):
    """extra: further settings files whose labels can be run."""
    for path in (os.path.join(here, "settings.txt"), *extra):
        m.LEARNERS.update(settings(path))
    out, label, seeds = sys.argv[1], sys.argv[2], [int(s) for s in sys.argv[3:]]
    with gzip.open(out, "wt", newline="") as f:
        wr = csv.writer(f)
        wr.writerow(m.HEADER)
        for seed in seeds:
            won, steps = m.run(label, seed, wr)
            w = last["w"]
            grid = abs(w[:m.GRID_UNITS]).max()
            up = abs(w[m.GRID_UNITS:m.GRID_UNITS + 4]).max()
            print(label, seed, won if won else f">{m.CAP}", steps, f"grid_max {grid:.3g}",
                  f"upright_max {up:.3g}", flush=True)


if __name__ == "__main__":
    main()
