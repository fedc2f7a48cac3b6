#!/usr/bin/env python3
"""The suite's swing-up learners (local rules only) on Gymnasium's own Pendulum-v1, through
gymnasium.make: the observation (cos θ, sin θ, θ̇) becomes the swing-up's normalized Gaussian
grid over (θ, θ̇) (cac.RbfCode), the action a in [-1, 1] is the torque 2a N·m, and the agent's
time constants are in seconds at Pendulum's dt of 0.05 s. Returns are Gymnasium's own.

    PYTHONPATH=build/python /usr/bin/python3 examples/pendulum_v1.py \\
        [--learner cac|pg|nocritic] [--setting tuned|preset] [--seeds 11-15] [--episodes 500] \\
        [--set KEY=VALUE ...] [--grid 12,7] [--out DIR]

The default setting of each learner is the study's pick (docs/pendulum.md, "Budget"), so
`--learner cac --seeds 11-15` gives the docs' headline row; `--setting preset` runs the preset as
it is. Gymnasium must be importable (`pip install gymnasium` where the package index is
reachable; docs/gymnasium.md). Prints, per seed, the best mean return over 20 consecutive
episodes, the episode at which that mean first reached -300 (the goal of issue 24), the mean over
the last 100 episodes (exploration on) and the greedy policy's mean return; with --out, writes
returns.csv (one row per episode), summary.csv (one row per seed) and probe.csv (V and the mean
action of each seed's final learner over a (θ, θ̇) grid). Exit 2 on a bad argument or without
Gymnasium. docs/pendulum.md reports the study made with it (docs/data/pendulum/run.sh).
"""

import argparse
import csv
import math
import os
import sys
import tempfile
import time

import numpy as np

import cac

PENDULUM_DT = 0.05  # [s] Pendulum-v1's step (its dt)
MAX_TORQUE = 2.0  # [N m] Pendulum-v1's torque bound: the agent's a in [-1, 1] is scaled to it
MAX_SPEED = 8.0  # [rad/s] Pendulum-v1 clips θ̇ to this: the grid's θ̇ axis spans it
# The agent's reward is a rate per second times dt, as the swing-up's cos θ · dt, mapped so that
# resting upright is +1 per second and resting hanging -1 (π² is the angle cost of hanging):
# a centred reward matters to the critic-off actor, which is driven by r itself.
HANGING_COST = math.pi**2
GOAL_RETURN = -300.0  # issue 24: a mean return >= -300 over 20 consecutive episodes
GOAL_WINDOW = 20
LAST_MEAN = 100  # the docs' "last 100 episodes" mean (with exploration on)
GREEDY_EPISODES = 10  # the mean policy's evaluation after learning, on a copy of the learner
PROBE_THETA = 24  # the probe grid over (θ, θ̇) of probe.csv
PROBE_THETA_DOT = 17

# The learners: a learner preset with its swing-up section (OU exploration, no constant
# inputs, the critic's slow readout: docs/swingup.md), plus these keys. CAC's critic is the
# bootstrapped long-horizon one of docs/learner.md §1.1 (τ_c 2 s, λ 0.9 per 0.02 s).
LEARNERS = {
    "cac": ("cac", {"tau_c": 2.0, "critic.bootstrap_lambda": 0.9}),
    "pg": ("pg", {}),
    "nocritic": ("cac-nocritic", {}),
}
# The study's picks (docs/pendulum.md, "Budget"): the default setting of each learner here, so
# that `--learner cac --seeds 11-15` gives the docs' headline row; `--setting preset` runs the
# presets' swing-up sections as they are (the study's "untuned preset" rows).
PICKS = {
    "cac": {"actor.learning_rate": 30.0, "actor.noise_std": 0.15},
    "pg": {"actor.learning_rate": 10.0, "actor.noise_std": 0.3},
    "nocritic": {"actor.learning_rate": 3.0, "actor.noise_std": 0.3},
}


def import_gymnasium():
    """gymnasium, or None when it is not importable."""
    try:
        import gymnasium
    except ImportError:
        return None
    return gymnasium


def make_code(grid):
    """The grid over (θ, θ̇): θ on the circle from 0 (upright is a centre, as the swing-up's
    θ axis), θ̇ over Pendulum's ±8 rad/s."""
    n_theta, n_theta_dot = grid
    ranges = [(0.0, 2.0 * math.pi), (-MAX_SPEED, MAX_SPEED)]
    return cac.RbfCode([n_theta, n_theta_dot], ranges, periodic=[0])


def encode(code, obs):
    """The code of Pendulum's observation (cos θ, sin θ, θ̇)."""
    return code.encode((math.atan2(obs[1], obs[0]), obs[2]))


def agent_reward(reward):
    """Gymnasium's reward (minus the cost of one step) as the agent's: a rate times dt."""
    return PENDULUM_DT * (1.0 - 2.0 * (-reward) / HANGING_COST)


def make_agent(learner, seed, code, sets):
    algo, keys = LEARNERS[learner]
    return cac.Agent(algo, obs_dim=code.units, dt=PENDULUM_DT, seed=seed, task="swingup",
                     **{**keys, **sets})


def run_episode(env, agent, code, seed=None):
    """One episode of learning (or of the mean policy, with exploration off): Gymnasium's
    return."""
    obs, _ = env.reset(seed=seed)
    r, total = 0.0, 0.0  # the agent's reward: 0 before the first step, nothing done yet
    while True:
        action = agent.act(encode(code, obs), r)
        obs, reward, terminated, truncated, _ = env.step(np.array([MAX_TORQUE * action[0]]))
        total += reward
        r = agent_reward(reward)
        if terminated or truncated:
            agent.end_episode(encode(code, obs), r, terminated)
            return total


def window_stats(returns):
    """Best mean over GOAL_WINDOW consecutive episodes, the first episode (1-based, the window's
    last) at which that mean reached GOAL_RETURN (None: never), and the last window's mean."""
    r = np.asarray(returns, dtype=float)
    if len(r) < GOAL_WINDOW:
        return float("nan"), None, float("nan")
    means = np.convolve(r, np.ones(GOAL_WINDOW) / GOAL_WINDOW, mode="valid")
    hit = np.nonzero(means >= GOAL_RETURN)[0]
    first = int(hit[0]) + GOAL_WINDOW if len(hit) else None
    return float(means.max()), first, float(means[-1])


def copy_agent(agent, folder):
    path = os.path.join(folder, "agent.json")
    agent.save(path)
    return cac.load_agent(path)


def probe(agent, code, folder):
    """V and the mean action of the learner at rest over a (θ, θ̇) grid, each from a fresh copy
    (a probe's step must not teach the learner): rows (theta, theta_dot, value, action)."""
    path = os.path.join(folder, "probe.json")
    agent.save(path)
    rows = []
    for theta in np.linspace(-math.pi, math.pi, PROBE_THETA + 1)[:-1]:
        for theta_dot in np.linspace(-MAX_SPEED, MAX_SPEED, PROBE_THETA_DOT):
            copy = cac.load_agent(path)
            copy.set_exploration(False)
            action = copy.act(code.encode((theta, theta_dot)), 0.0)
            rows.append((float(theta), float(theta_dot), copy.value(), float(action[0])))
    return rows


def train(gym, learner, seed, episodes, code, sets):
    """One run: the returns of its episodes, the greedy mean return, the probe, its CPU time."""
    start = time.process_time()
    env = gym.make("Pendulum-v1")
    agent = make_agent(learner, seed, code, sets)
    returns = [run_episode(env, agent, code, seed=seed if k == 0 else None)
               for k in range(episodes)]
    with tempfile.TemporaryDirectory() as folder:
        greedy = copy_agent(agent, folder)
        greedy.set_exploration(False)
        greedy_returns = [run_episode(env, greedy, code) for _ in range(GREEDY_EPISODES)]
        rows = probe(agent, code, folder)
    env.close()
    return returns, float(np.mean(greedy_returns)), rows, time.process_time() - start


def parse_seeds(text):
    seeds = []
    for part in text.split(","):
        lo, _, hi = part.partition("-")
        seeds.extend(range(int(lo), int(hi or lo) + 1))
    return seeds


def parse_set(text):
    key, sep, value = text.partition("=")
    if not sep:
        raise ValueError(f"--set: expected KEY=VALUE, got '{text}'")
    for kind in (int, float):
        try:
            return key, kind(value)
        except ValueError:
            pass
    return key, {"true": True, "false": False}.get(value, value)


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--learner", default="cac", choices=sorted(LEARNERS))
    p.add_argument("--seeds", default="11-15", help="e.g. 11-15 or 1,2")
    p.add_argument("--episodes", type=int, default=500)
    p.add_argument("--setting", default="tuned", choices=["tuned", "preset"],
                   help="tuned: the study's pick for the learner (default); preset: the "
                   "preset's swing-up section as it is")
    p.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                   help="an agent key (cac.Agent's keywords), over the setting's")
    p.add_argument("--grid", default="12,7", help="centres on θ (circle) and θ̇ (±8 rad/s)")
    p.add_argument("--label", default="", help="the setting's name in the CSVs")
    p.add_argument("--out", help="folder for returns.csv, summary.csv and probe.csv (appended)")
    a = p.parse_args(argv)
    try:
        seeds = parse_seeds(a.seeds)
        sets = {**(PICKS[a.learner] if a.setting == "tuned" else {}),
                **dict(parse_set(s) for s in a.set)}
        parts = a.grid.split(",")
        if len(parts) != 2 or not all(n.strip().isdigit() for n in parts):
            raise ValueError(f"--grid: expected two counts N_THETA,N_THETA_DOT, got '{a.grid}'")
        grid = tuple(int(n) for n in parts)
        if a.episodes < 1:
            raise ValueError(f"--episodes: {a.episodes} must be >= 1")
        code = make_code(grid)
        make_agent(a.learner, seeds[0], code, sets)  # a bad key fails here, before any run
    except ValueError as e:
        print(f"pendulum_v1.py: {e}", file=sys.stderr)
        return 2
    gym = import_gymnasium()
    if gym is None:
        print("pendulum_v1.py: needs gymnasium: `pip install gymnasium` where the Python package "
              "index is reachable (docs/gymnasium.md)", file=sys.stderr)
        return 2
    label = a.label or (a.learner if a.setting == "tuned" else f"{a.learner} untuned")
    if a.out:
        os.makedirs(a.out, exist_ok=True)
    print(f"{'setting':<24} {'seed':>4} {'best20':>8} {'first>=-300':>11} {'last100':>8} "
          f"{'greedy':>8} {'cpu_s':>6}")
    for seed in seeds:
        returns, greedy, rows, cpu = train(gym, a.learner, seed, a.episodes, code, sets)
        best, first, last = window_stats(returns)
        last100 = float(np.mean(returns[-LAST_MEAN:]))
        print(f"{label:<24} {seed:>4} {best:8.1f} {str(first or '-'):>11} {last100:8.1f} "
              f"{greedy:8.1f} {cpu:6.1f}", flush=True)
        if a.out:
            write_rows(a.out, "returns.csv", ["setting", "learner", "seed", "episode", "return"],
                       [(label, a.learner, seed, k + 1, f"{r:.6g}") for k, r in enumerate(returns)])
            write_rows(a.out, "summary.csv",
                       ["setting", "learner", "seed", "episodes", "grid", "sets", "best20",
                        "first_goal_episode", "last20", "greedy_mean", "cpu_s", "last100"],
                       [(label, a.learner, seed, a.episodes, "x".join(map(str, grid)),
                         " ".join(f"{k}={v}" for k, v in sets.items()), f"{best:.1f}", first or "",
                         f"{last:.1f}", f"{greedy:.1f}", f"{cpu:.1f}", f"{last100:.1f}")])
            write_rows(a.out, "probe.csv",
                       ["setting", "learner", "seed", "theta", "theta_dot", "value", "action"],
                       [(label, a.learner, seed, f"{t:.6g}", f"{td:.6g}", f"{v:.6g}", f"{u:.6g}")
                        for t, td, v, u in rows])
    return 0


def write_rows(folder, name, header, rows):
    path = os.path.join(folder, name)
    new = not os.path.exists(path)
    with open(path, "a", newline="") as f:
        w = csv.writer(f)
        if new:
            w.writerow(header)
        w.writerows(rows)


if __name__ == "__main__":
    sys.exit(main())
