#!/usr/bin/env python3
# Issue 31, item 3, after phase 13 (session 16): does the learner keep a catch it has found?
# From a trained swing-up agent (cac train's policy.json, the gated code), runs R chains of K
# consecutive training episodes from the task's hanging starts (env seed 5000 + 1000 r + k), the
# agent carried from one episode to the next with exploration and learning on, exactly as in
# training (a fresh noise stream per chain: agent seed 1000 r), and counts the held episodes (the
# task's test: 20 s, upright over the last 10 s), the held episodes that follow a held one, and
# the four upright weights at the end of the last chain. Variants: "frozen" (the actor's step 0:
# the noise on, no learning), "epsX" (the actor's step set to X; the agents' own is 3), "own" (the
# agent as trained), and the actor signal's share m of r - b set to each value given.
# Usage: PYTHONPATH=<build>/python /usr/bin/python3 chain.py K R VARIANT[,VARIANT...] POLICY.json...
import json
import os
import sys
import tempfile

import cac

DT = 0.01
HOLD_STEPS = 1000  # hold_s 10 s at dt 0.01
TASK = {"rbf.upright_linear": True, "rbf.gate_power": 16.0}  # cac-swingup-gated's task keys


def chain(pol, k_eps, variant, tmp, r):
    pol = json.loads(json.dumps(pol))
    if variant == "frozen":
        pol["config"]["actor"]["learning_rate"] = 0.0
    elif variant.startswith("eps"):
        pol["config"]["actor"]["learning_rate"] = float(variant[3:])
    elif variant != "own":
        pol["config"]["signal_mix"]["baseline_weight"] = float(variant)
    pol["state"]["actor"].pop("noise_rng", None)  # the noise stream from the seed below
    pol["seed"] = 1000 * r
    path = os.path.join(tmp, "p.json")
    with open(path, "w") as f:
        json.dump(pol, f)
    agent = cac.load_agent(path)
    agent.set_exploration(True)
    held = []
    for k in range(k_eps):
        env = cac.CartPoleEnv(task="swingup", dt=DT, **TASK)
        obs, _ = env.reset(seed=5000 + 1000 * r + k)
        reward = 0.0
        agent.begin_episode()
        while True:
            obs, reward, terminated, truncated, _ = env.step(agent.act(obs, reward))
            if terminated or truncated:
                break
        agent.end_episode(obs, reward, terminated)
        st = env.get_state()
        held.append(bool(truncated and st["steps"] - st["last_unheld_step"] >= HOLD_STEPS))
    w = json.loads(agent.to_json())["state"]["actor"]["output_weights"]["data"][-4:]
    return held, w


def main():
    k_eps, reps = int(sys.argv[1]), int(sys.argv[2])
    variants = sys.argv[3].split(",")
    print("| agent | variant | held | held after a held one | upright weights at the start |"
          " at the end of the last chain |")
    print("|---|---|---:|---:|---|---|")
    total = {v: [0, 0, 0] for v in variants}
    with tempfile.TemporaryDirectory() as tmp:
        for path in sys.argv[4:]:
            with open(path) as f:
                pol = json.load(f)
            w0 = pol["state"]["actor"]["output_weights"]["data"][-4:]
            for v in variants:
                n = after = both = 0
                for r in range(reps):
                    held, w = chain(pol, k_eps, v, tmp, r)
                    n += sum(held)
                    for a, b in zip(held, held[1:]):
                        after += a
                        both += a and b
                t = total[v]
                t[0] += n
                t[1] += both
                t[2] += after
                name = os.path.basename(os.path.dirname(path))
                print(f"| {name} | {v} | {n}/{k_eps * reps} | {both}/{after} |"
                      f" {' '.join(f'{x:+.2f}' for x in w0)} | {' '.join(f'{x:+.2f}' for x in w)} |",
                      flush=True)
    n_agents = len(sys.argv) - 4
    for v in variants:
        t = total[v]
        print(f"| all | {v} | {t[0]}/{k_eps * reps * n_agents} | {t[1]}/{t[2]} | | |")


if __name__ == "__main__":
    main()
