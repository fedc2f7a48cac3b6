#!/usr/bin/env python3
# Issue 31, item 3, phase 12 (session 16): how much does the training noise cost the catch?
# Takes trained swing-up agents (cac train's policy.json, the gated code) and counts the episodes
# they hold (the task's test: 20 s, upright over the last 10 s) from K of the task's hanging
# starts (the same starts as phase 7's swap.py, env seed 1000 + k): greedy (exploration off), and
# with the exploration noise on as in a training episode (the agent reloaded before each episode,
# so it learns within the episode only, on a fresh noise stream per episode: seed 777000 + k),
# at the agent's own noise std and tau_n and at the others given.
# Usage: PYTHONPATH=<build>/python /usr/bin/python3 noisy.py K POLICY.json...
import json
import math
import os
import sys
import tempfile

import cac

DT = 0.01
HOLD_STEPS = 1000  # hold_s 10 s at dt 0.01
TASK = {"rbf.upright_linear": True, "rbf.gate_power": 16.0}  # cac-swingup-gated's task keys
# (label, noise_std or None = the agent's, tau_n or None = the agent's); None row = greedy
VARIANTS = [("greedy", None, None, False), ("own noise", None, None, True),
            ("s 0.2", 0.2, None, True), ("s 0.1", 0.1, None, True),
            ("white (tau_n 0)", None, 0.0, True)]


def held(pol, k, explore, tmp):
    env = cac.CartPoleEnv(task="swingup", dt=DT, **TASK)
    pol = json.loads(json.dumps(pol))
    pol["seed"] = 777000 + k
    pol["state"]["actor"].pop("noise_rng", None)  # the noise stream from the seed above
    path = os.path.join(tmp, "p.json")
    with open(path, "w") as f:
        json.dump(pol, f)
    agent = cac.load_agent(path)
    agent.set_exploration(explore)
    obs, _ = env.reset(seed=1000 + k)
    reward = 0.0
    while True:
        obs, reward, terminated, truncated, _ = env.step(agent.act(obs, reward))
        if terminated or truncated:
            break
    st = env.get_state()
    return truncated and st["steps"] - st["last_unheld_step"] >= HOLD_STEPS


def main():
    k_eps = int(sys.argv[1])
    print("| agent | " + " | ".join(v[0] for v in VARIANTS) + " |")
    print("|---|" + "---:|" * len(VARIANTS))
    sums = [0] * len(VARIANTS)
    with tempfile.TemporaryDirectory() as tmp:
        for path in sys.argv[2:]:
            with open(path) as f:
                pol = json.load(f)
            row = []
            for i, (_, s, tn, explore) in enumerate(VARIANTS):
                mod = json.loads(json.dumps(pol))
                if s is not None:
                    mod["config"]["actor"]["noise_std"] = s
                if tn is not None:
                    mod["config"]["actor"]["tau_n"] = tn
                n = sum(held(mod, k, explore, tmp) for k in range(k_eps))
                sums[i] += n
                row.append(str(n))
            print(f"| {os.path.basename(os.path.dirname(path))} | " + " | ".join(row) + " |",
                  flush=True)
    print(f"| all | " + " | ".join(str(n) for n in sums) + " |")


if __name__ == "__main__":
    main()
