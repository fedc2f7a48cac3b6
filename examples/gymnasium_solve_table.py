#!/usr/bin/env python3
"""The solve table of docs/python.md: learners on Gymnasium's CartPole-v1 through
gymnasium.make, on seeds never tuned on, each run stopped when solved (Gymnasium's threshold:
mean length >= 475 over 100 consecutive episodes) or after --episodes. Prints a Markdown table:
per learner, the runs solved (with a Wilson 95% interval), and the episodes and steps to the
threshold: the median over all runs, a run not solved counting as beyond the budget (printed
">EPISODES"; the suite's convention, docs/results.md), and the min - max of the solved runs.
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


def number(v):
    """v without a trailing .0 (448.5 stays 448.5, 110.0 is 110)."""
    return f"{v:.1f}".rstrip("0").rstrip(".")


def summary(values, beyond):
    """Median over all runs (None = not solved: beyond the budget; an infinite median prints
    `beyond`), then min - max of the solved."""
    solved = [v for v in values if v is not None]
    med = float(np.median([v if v is not None else np.inf for v in values]))
    text = number(med) if np.isfinite(med) else beyond
    return f"{text} ({min(solved)} – {max(solved)})" if solved else text


def wilson(k, n, z=1.959963984540054):
    """Wilson 95% interval of k successes in n runs."""
    p = k / n
    centre = (p + z * z / (2 * n)) / (1 + z * z / n)
    half = z / (1 + z * z / n) * np.sqrt(p * (1 - p) / n + z * z / (4 * n * n))
    return f"[{max(0.0, centre - half):.2f}, {min(1.0, centre + half):.2f}]"


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--algos", default="cac-rbf-ct,pg,asace")
    ap.add_argument("--seeds", default="201-210")
    ap.add_argument("--episodes", type=int, default=1000)
    a = ap.parse_args()
    seeds = seeds_of(a.seeds)
    rows = []
    for algo in a.algos.split(","):
        run_ep, run_steps, per_seed = [], [], []
        t0 = time.process_time()
        for seed in seeds:
            ep, steps, ran = run(algo, seed, a.episodes)
            per_seed.append(f"{seed}:{ep if ep else 'no'}")
            run_ep.append(ep)
            run_steps.append(steps if ep else None)
            print(f"# {algo} seed {seed}: " + (f"solved at episode {ep}, {steps} steps" if ep
                  else f"not solved in {ran} episodes ({steps} steps)"), flush=True)
        n_solved = sum(ep is not None for ep in run_ep)
        rows.append((algo, n_solved, len(seeds), summary(run_ep, f">{a.episodes}"),
                     summary(run_steps, "not reached"), time.process_time() - t0, " ".join(per_seed)))
    print(f"\n| learner (untuned preset) | solved within {a.episodes} episodes [Wilson 95%] | "
          "episodes to threshold: median over all runs (min – max of the solved) | steps to "
          "threshold | CPU [s] |")
    print("|---|---|---|---|---|")
    for algo, n, total, eps, steps, cpu, _ in rows:
        print(f"| `{algo}` | {n}/{total} {wilson(n, total)} | {eps} | {steps} | {cpu:.0f} |")
    print()
    for algo, *_, per in rows:
        print(f"{algo}: {per}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
