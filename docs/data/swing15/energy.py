#!/usr/bin/env python3
# Issue 31, item 3, phase 10 (session 15): does the energy code make the swing arrive with
# upright's energy? docs/data/swing13/arrival.py's roll-outs (greedy, the same hanging starts
# 1000 + k), on agents whose observation has the extra task options given as KEY=VALUE. At the
# first step within 12 degrees of upright it reads the pole's scaled energy e (-1 hanging at
# rest, 0 upright at rest; tasks/cartpole/cartpole_rbf.h) and the cart's speed. Per agent: the
# held count, the arrivals, the median |e| at arrival and the share with |e| < 0.1, the median
# |e| over the held and the other arrivals, the median cart speed at arrival, and, for an agent
# with the energy code (rbf.energy = n given, and rbf.energy_cart = m for phase 11's code over
# (e, x_dot)), the actor's weights on its n m inputs (the last ones; with m > 1 their mean per
# energy centre) beside the pump's sign pattern: Astrom and Furuta's pump has weights rising
# with the energy centre (negative below upright's energy), so their correlation with it is +1.
# Usage: PYTHONPATH=<build>/python /usr/bin/python3 energy.py K [KEY=VALUE ...] POLICY.json...
import importlib.util
import json
import math
import os
import sys
import statistics

here = os.path.dirname(os.path.abspath(__file__))
# Phase 9's arrival.py (swing14) under a name of its own, as it imports phase 7's as "arrival":
# phase 7's roll-out constants and the cac module, and phase 9's KEY=VALUE parser.
_spec = importlib.util.spec_from_file_location(
    "arrival9", os.path.join(here, "..", "swing14", "arrival.py"))
phase9 = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(phase9)
phase7, value = phase9.phase7, phase9.value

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


def energy_weights(path, n, m=1):
    """The actor's output weights on the energy code (the last n m inputs, energy fastest): per
    energy centre their mean over the m cart-speed centres, and the correlation of all n m with
    their energy centre."""
    if n == 0:
        return "–"
    with open(path, encoding="utf-8") as f:
        w = json.load(f)["state"]["actor"]["output_weights"]["data"][-n * m:]
    c = [k - (n - 1) / 2 for _ in range(m) for k in range(n)]  # evenly spaced, centred
    mean = sum(w) / len(w)
    spread = math.sqrt(sum((x - mean) ** 2 for x in w) * sum(x * x for x in c))
    r = sum((x - mean) * ck for x, ck in zip(w, c)) / spread if spread > 0 else 0.0
    per_centre = [sum(w[k + n * j] for j in range(m)) / m for k in range(n)]
    return " ".join(f"{x:+.2f}" for x in per_centre) + f" (r {r:+.2f})"


def main():
    k_eps = int(sys.argv[1])
    task = dict(phase7.TASK)
    task.update({k: value(v) for k, v in (a.split("=", 1) for a in sys.argv[2:] if "=" in a)})
    paths = [a for a in sys.argv[2:] if "=" not in a]
    print("| agent | held | arrivals | median abs(e) | abs(e) < 0.1 | median abs(e), held |"
          " median abs(e), not held | median cart speed [m/s] | energy weights |")
    print("|---|---:|---:|---:|---:|---:|---:|---:|---|")
    n_energy = int(task.get("rbf.energy", 0))
    m_cart = max(1, int(task.get("rbf.energy_cart", 0)))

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
              f"{med([v for _, v, _ in arrived])} | {energy_weights(path, n_energy, m_cart)} |", flush=True)


if __name__ == "__main__":
    main()
