#!/usr/bin/env python3
# Issue 31, item 3, phase 7 (session 13): is it the catch or the swing? Takes trained swing-up
# agents (cac train's policy.json, the gated code) and rolls out their greedy policy (exploration
# off, so the actor does not learn) from the task's own hanging starts, K episodes each, with the
# actor's four upright weights (theta, theta_dot, x, x_dot) as learned ("own"), replaced by the
# hand catch's (the gains of the test Swingup.FixedWeightsOnTheGatedCodeCatchAndHold, scaled to
# the features: "hand"), and the hand catch's clipped to +-8, the weight bound of the bounded
# presets ("hand-8"); the grid's weights, which swing the pole up, stay the agent's. Prints per
# agent and variant the episodes held (the task's test: 20 s, upright over the last 10 s) and
# those ended at the track. The same K start states for every agent and variant.
# Usage: PYTHONPATH=<build>/python /usr/bin/python3 swap.py K [rbf.KEY=VALUE ...] POLICY.json...
#   rbf.KEY=VALUE: the agents' task keys beyond cac-swingup-gated's (e.g. rbf.x_dot=5)
import json
import math
import os
import statistics
import sys
import tempfile

import cac

DT = 0.01
HOLD_STEPS = 1000  # hold_s 10 s at dt 0.01
UP12 = math.radians(12.0)
A_MAX = 5.0        # presets/tasks/swingup.json
# the hand catch's gains on (x, x_dot, theta, theta_dot) [m/s^2 per unit], the test's kCatchGain
GAIN = {"x": -14.2857, "x_dot": -17.2789, "theta": -89.6571, "theta_dot": -23.1859}
# the upright features' scales (cac-swingup-gated: theta_s, theta_dot_s, fail_x, x_dot_max)
SCALE = {"theta": 0.2, "theta_dot": 2.0, "x": 2.4, "x_dot": 3.0}
HAND = [-GAIN[k] / A_MAX * SCALE[k] for k in ("theta", "theta_dot", "x", "x_dot")]
GATE_POWER = 16.0  # cac-swingup-gated's task.rbf.gate_power (policy.json keeps the agent only)
VARIANTS = {"own": None, "hand": HAND, "hand-8": [max(-8.0, min(8.0, w)) for w in HAND]}


def rollout(path, task, k):
    """One greedy episode from start k: (its end, |x_dot| when first within 12 deg or None)."""
    env = cac.CartPoleEnv(task="swingup", dt=DT, **task)
    agent = cac.load_agent(path)
    agent.set_exploration(False)
    obs, _ = env.reset(seed=1000 + k)
    reward = 0.0
    arrival = None
    while True:
        action = agent.act(obs, reward)
        obs, reward, terminated, truncated, _ = env.step(action)
        theta = (float(env.state[2]) + math.pi) % (2.0 * math.pi) - math.pi
        if arrival is None and abs(theta) < UP12:
            arrival = abs(float(env.state[1]))
        if terminated or truncated:
            break
    st = env.get_state()
    if truncated and st["steps"] - st["last_unheld_step"] >= HOLD_STEPS:
        return "held", arrival
    return ("track" if terminated else "timeout"), arrival


def number(text):
    try:
        return int(text)
    except ValueError:
        return float(text)


def median(values):
    return f"{statistics.median(values):.2f}" if values else "–"


def main():
    k_eps = int(sys.argv[1])
    task = {"rbf.upright_linear": True, "rbf.gate_power": GATE_POWER}
    task.update(dict(a.split("=", 1) for a in sys.argv[2:] if "=" in a))
    task = {k: (v if isinstance(v, (bool, float)) else number(v)) for k, v in task.items()}
    paths = [a for a in sys.argv[2:] if "=" not in a]
    print("| agent | variant | upright weights | held | track, never within 12° | track, after"
          " | timeout | median arrival speed, held / not [m/s] |")
    print("|---|---|---|---:|---:|---:|---:|---|")
    with tempfile.TemporaryDirectory() as tmp:
        for path in paths:
            with open(path) as f:
                pol = json.load(f)
            w = pol["state"]["actor"]["output_weights"]["data"]
            for name, up in VARIANTS.items():
                mod = json.loads(json.dumps(pol))
                if up is not None:
                    mod["state"]["actor"]["output_weights"]["data"][-4:] = up
                ups = mod["state"]["actor"]["output_weights"]["data"][-4:]
                p = os.path.join(tmp, "p.json")
                with open(p, "w") as f:
                    json.dump(mod, f)
                runs = [rollout(p, task, k) for k in range(k_eps)]
                ends = [e for e, _ in runs]
                never = sum(e == "track" and a is None for e, a in runs)
                held = [a for e, a in runs if e == "held" and a is not None]
                rest = [a for e, a in runs if e != "held" and a is not None]
                print(f"| {os.path.basename(os.path.dirname(path))} | {name} |"
                      f" {' '.join(f'{v:+.2f}' for v in ups)} | {ends.count('held')} | {never} |"
                      f" {ends.count('track') - never} | {ends.count('timeout')} |"
                      f" {median(held)} / {median(rest)} |", flush=True)


if __name__ == "__main__":
    main()
