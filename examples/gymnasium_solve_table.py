#!/usr/bin/env python3
"""The solve table of docs/python.md: learners on Gymnasium's CartPole-v1 through
gymnasium.make, on seeds never tuned on, each run stopped when solved (Gymnasium's threshold:
mean length >= 475 over 100 consecutive episodes) or after --episodes. Prints a Markdown table:
per learner, the runs solved, and the episodes and steps to the threshold (median, min - max).
Every preset runs untuned (the same zero tuning budget for all).

    PYTHONPATH=build/python:DIR_WITH_GYMNASIUM /usr/bin/python3 examples/gymnasium_solve_table.py \\
        [--algos cac-rbf-ct,pg,asace] [--seeds 201-210] [--episodes 1000]
"""

import argparse
import pathlib
import sys
import time

import numpy as np

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import gymnasium_cartpole as ex  # noqa: E402  (the example's loop, scales and threshold)

import cac  # noqa: E402


def run(algo, seed, episodes):
    """(solved episode or None, steps to it or in all, episodes run) of one learner and seed,
    stopping at the threshold."""
    import gymnasium

    env = gymnasium.make("CartPole-v1")
    agent = cac.Agent(algo, obs_dim=4, dt=ex.CARTPOLE_V1_DT, seed=seed)
    lengths = []
    for episode in range(episodes):
        lengths += ex.run_learner(env, agent, 1, seed if episode == 0 else None)
        if len(lengths) >= ex.SOLVED_WINDOW and (
                np.mean(lengths[-ex.SOLVED_WINDOW:]) >= ex.SOLVED_MEAN):
            return len(lengths), int(np.sum(lengths)), len(lengths)
    return None, int(np.sum(lengths)), len(lengths)


def seeds_of(text):
    lo, _, hi = text.partition("-")
    return list(range(int(lo), int(hi or lo) + 1))


def summary(values):
    if not values:
        return "—"
    return f"{int(np.median(values))} ({min(values)} – {max(values)})"


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--algos", default="cac-rbf-ct,pg,asace")
    ap.add_argument("--seeds", default="201-210")
    ap.add_argument("--episodes", type=int, default=1000)
    a = ap.parse_args()
    seeds = seeds_of(a.seeds)
    rows = []
    for algo in a.algos.split(","):
        solved_ep, solved_steps, per_seed = [], [], []
        t0 = time.process_time()
        for seed in seeds:
            ep, steps, ran = run(algo, seed, a.episodes)
            per_seed.append(f"{seed}:{ep if ep else 'no'}")
            if ep:
                solved_ep.append(ep)
                solved_steps.append(steps)
            print(f"# {algo} seed {seed}: " + (f"solved at episode {ep}, {steps} steps" if ep
                  else f"not solved in {ran} episodes ({steps} steps)"), flush=True)
        rows.append((algo, len(solved_ep), len(seeds), summary(solved_ep), summary(solved_steps),
                     time.process_time() - t0, " ".join(per_seed)))
    print(f"\n| learner (untuned preset) | solved within {a.episodes} episodes | episodes to "
          "threshold, median (min – max) | steps to threshold | CPU [s] |")
    print("|---|---|---|---|---|")
    for algo, n, total, eps, steps, cpu, _ in rows:
        print(f"| `{algo}` | {n}/{total} | {eps} | {steps} | {cpu:.0f} |")
    print()
    for algo, *_, per in rows:
        print(f"{algo}: {per}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
