#!/usr/bin/env python3
# Issue 31, item 3, phase 7 (session 13): does the critic tell a catchable arrival from one that
# is not? Rolls out trained swing-up agents greedily (exploration off; as swap.py, the same 100
# hanging starts) with their own weights and reads the critic's V when the pole first comes
# within 12 degrees of upright. Prints per agent V's median (and the count) over the held and
# the other episodes, and over the arrivals from each side (theta < 0 and theta > 0).
# Usage: PYTHONPATH=<build>/python /usr/bin/python3 arrival.py K POLICY.json...
import math
import os
import statistics
import sys

import cac

UP12 = math.radians(12.0)
HOLD_STEPS = 1000
TASK = {"rbf.upright_linear": True, "rbf.gate_power": 16.0}  # cac-swingup-gated's code


def arrival(path, k, task=None):
    """(V at the first step within 12 deg or None, the side theta > 0 there, held); task: the
    env's keyword options, TASK by default."""
    env = cac.CartPoleEnv(task="swingup", dt=0.01, **(TASK if task is None else task))
    agent = cac.load_agent(path)
    agent.set_exploration(False)
    obs, _ = env.reset(seed=1000 + k)
    reward = 0.0
    v = side = None
    while True:
        action = agent.act(obs, reward)
        theta = (float(env.state[2]) + math.pi) % (2.0 * math.pi) - math.pi
        if v is None and abs(theta) < UP12:
            v, side = agent.value(), theta > 0
        obs, reward, terminated, truncated, _ = env.step(action)
        if terminated or truncated:
            break
    st = env.get_state()
    return v, side, truncated and st["steps"] - st["last_unheld_step"] >= HOLD_STEPS


def main():
    k_eps, paths = int(sys.argv[1]), sys.argv[2:]
    print("| agent | held | not held | arriving at theta < 0 | arriving at theta > 0 |")
    print("|---|---|---|---|---|")

    def med(x):
        return f"{statistics.median(x):+.2f} (n {len(x)})" if x else "–"
    for path in paths:
        runs = [r for r in (arrival(path, k) for k in range(k_eps)) if r[0] is not None]
        cols = [[v for v, _, h in runs if h], [v for v, _, h in runs if not h],
                [v for v, s, _ in runs if not s], [v for v, s, _ in runs if s]]
        print(f"| {os.path.basename(os.path.dirname(path))} | "
              + " | ".join(med(c) for c in cols) + " |", flush=True)

if __name__ == "__main__":
    main()
