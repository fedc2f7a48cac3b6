#!/usr/bin/env python3
# Issue 31, item 3, phase 10 (session 15): does the energy code make the swing arrive with
# upright's energy? docs/data/swing13/arrival.py's roll-outs (greedy, the same hanging starts
# 1000 + k), on agents whose observation has the extra task options given as KEY=VALUE. At the
# first step within 12 degrees of upright it reads the pole's scaled energy e (-1 hanging at
# rest, 0 upright at rest; tasks/cartpole/cartpole_rbf.h) and the cart's speed. Per agent: the
# held count, the arrivals, the median |e| at arrival and the share with |e| < 0.1, the median
# |e| over the held and the other arrivals, and the median cart speed at arrival.
# Usage: PYTHONPATH=<build>/python /usr/bin/python3 energy.py K [KEY=VALUE ...] POLICY.json...
import math
import os
import statistics
import sys

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(here, "..", "swing13"))
sys.path.insert(0, os.path.join(here, "..", "swing14"))
import arrival as phase7  # noqa: E402
from arrival import value  # noqa: E402  (phase 9's, swing14: true/false, int, float)

HALF_LENGTH = 0.5  # [m] the swing-up pole's (sim/cartpole_types.h)
GRAVITY = 9.8      # [m/s^2]


def scaled_energy(theta, theta_dot):
    return HALF_LENGTH * theta_dot * theta_dot / (3.0 * GRAVITY) + 0.5 * (math.cos(theta) - 1.0)


def roll_out(path, k, task):
    """(e at the first step within 12 deg or None, the cart's |x_dot| there, held)."""
    env = phase7.cac.CartPoleEnv(task="swingup", dt=0.01, **task)
    agent = phase7.cac.load_agent(path)
    agent.set_exploration(False)
    obs, _ = env.reset(seed=1000 + k)
    reward = 0.0
    e = speed = None
    while True:
        action = agent.act(obs, reward)
        s = env.state
        theta = (float(s[2]) + math.pi) % (2.0 * math.pi) - math.pi
        if e is None and abs(theta) < phase7.UP12:
            e, speed = scaled_energy(theta, float(s[3])), abs(float(s[1]))
        obs, reward, terminated, truncated, _ = env.step(action)
        if terminated or truncated:
            break
    st = env.get_state()
    return e, speed, truncated and st["steps"] - st["last_unheld_step"] >= phase7.HOLD_STEPS


def main():
    k_eps = int(sys.argv[1])
    task = dict(phase7.TASK)
    task.update({k: value(v) for k, v in (a.split("=", 1) for a in sys.argv[2:] if "=" in a)})
    paths = [a for a in sys.argv[2:] if "=" not in a]
    print("| agent | held | arrivals | median abs(e) | abs(e) < 0.1 | median abs(e), held |"
          " median abs(e), not held | median cart speed [m/s] |")
    print("|---|---:|---:|---:|---:|---:|---:|---:|")

    def med(x, fmt="{:.2f}"):
        return fmt.format(statistics.median(x)) if x else "–"
    for path in paths:
        runs = [roll_out(path, k, task) for k in range(k_eps)]
        arrived = [r for r in runs if r[0] is not None]
        size = [abs(e) for e, _, _ in arrived]
        near = sum(x < 0.1 for x in size)
        print(f"| {os.path.basename(os.path.dirname(path))} | {sum(h for _, _, h in runs)} | "
              f"{len(arrived)} | {med(size)} | {near} | "
              f"{med([abs(e) for e, _, h in arrived if h])} | "
              f"{med([abs(e) for e, _, h in arrived if not h])} | "
              f"{med([v for _, v, _ in arrived])} |", flush=True)


if __name__ == "__main__":
    main()
