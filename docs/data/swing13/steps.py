#!/usr/bin/env python3
# Issue 31, item 3, phase 7 (session 13): why the upright grid alone learns no catch, in one
# number. Over the states of a rendered roll-out (cac render's episode.csv), the summed squares
# of each input of the swing-up's observation, the 312 units of the upright grid of 5 centres
# over four axes against the four linear upright features (each computed by the suite's own
# observation code through cac.CartPoleEnv): with one actor step for every input, a unit's
# summed square is its share of the updates.
# Usage: PYTHONPATH=<build>/python /usr/bin/python3 steps.py EPISODE.csv
import csv
import sys

import numpy as np

import cac

GRID_UNITS = 756  # the grid code ahead of the upright features (presets/tasks/swingup.json)


def observations(states, **params):
    env = cac.CartPoleEnv(task="swingup", dt=0.01, **params)
    return np.array([env.reset(options={"state": s})[0] for s in states])


def main():
    with open(sys.argv[1], newline="") as f:
        states = [tuple(float(r[k]) for k in ("x", "x_dot", "theta", "theta_dot"))
                  for r in csv.DictReader(f)]
    lin = observations(states, **{"rbf.upright_linear": True, "rbf.gate_power": 16.0})
    grid = observations(states, **{"rbf.upright_grid": 5, "rbf.upright_grid_cart": True,
                                   "rbf.gate_power": 16.0})
    sl = (lin[:, GRID_UNITS:] ** 2).sum(0)
    sg = (grid[:, GRID_UNITS:] ** 2).sum(0)
    print(f"{len(states)} states")
    print("linear features (theta, theta_dot, x, x_dot): summed squares",
          " ".join(f"{v:.4g}" for v in sl))
    print(f"upright grid ({sg.size} units): largest {sg.max():.4g}, median {np.median(sg):.4g}")
    print(f"the linear features' mean over the grid's largest unit: {sl.mean() / sg.max():.0f}")


if __name__ == "__main__":
    main()
