#!/usr/bin/env python3
# Issue 31, item 3, after phase 13 (session 16): a probe of chain.md's mechanism, not a preset.
# Runs `cac train --task swingup --algo cac-bounded-swingup-gated --seed S --max-epochs 2000`
# step for step through the Python API (an agent and an environment both seeded with S reproduce
# the trial, docs/python.md), with one change when asked: after the first held episode (the
# task's test: 20 s, upright over the last 10 s) the actor's step is set from 3 to EPS for the rest
# of the trial (the agent saved, its config's actor.learning_rate changed, reloaded: its weights,
# traces, noise stream and critic carry over). Prints one CSV row per trial seed: seed, the
# first held episode, success, episodes, steps. --algo and --set KEY=VALUE (agent keys without
# the "agent." prefix) run another learner's trial the same way, as `cac train --algo NAME --set
# agent.KEY=VALUE`; --task KEY=VALUE sets the environment's task keys the learner's preset sets
# (without the "task." prefix; pg-swingup-gated's gate power is 4, the CAC presets' 16).
# Usage: PYTHONPATH=<build>/python /usr/bin/python3 switch.py EPS|none [--algo NAME]
#        [--set KEY=VALUE ...] [--task KEY=VALUE ...] SEED...
import json
import os
import sys
import tempfile

import cac

ALGO = "cac-bounded-swingup-gated"
TASK = {"rbf.upright_linear": True, "rbf.gate_power": 16.0}  # the preset's task keys
CAP = 2000
HOLD_STEPS = 1000  # hold_s 10 s at dt 0.01
WINS = 3           # successes_to_win


def number(text):
    try:
        return float(text)
    except ValueError:
        return text


def trial(seed, eps, tmp, algo, sets, task):
    env = cac.CartPoleEnv(task="swingup", dt=0.01, **task)
    agent = cac.Agent(algo, obs_dim=env.observation_space.shape[0], dt=0.01, seed=seed,
                      task="swingup", **sets)
    streak = steps = 0
    first = None
    for epoch in range(1, CAP + 1):
        obs, _ = env.reset(seed=seed if epoch == 1 else None)
        reward = 0.0
        while True:
            obs, reward, terminated, truncated, _ = env.step(agent.act(obs, reward))
            steps += 1
            if terminated or truncated:
                agent.end_episode(obs, reward, terminated)
                break
        st = env.get_state()
        held = truncated and st["steps"] - st["last_unheld_step"] >= HOLD_STEPS
        streak = streak + 1 if held else 0
        if streak == WINS:
            return first, 1, epoch, steps
        if held and first is None:
            first = epoch
            if eps is not None:
                path = os.path.join(tmp, "a.json")
                agent.save(path)
                with open(path) as f:
                    pol = json.load(f)
                pol["config"]["actor"]["learning_rate"] = eps
                with open(path, "w") as f:
                    json.dump(pol, f)
                agent = cac.load_agent(path)
    return first, 0, CAP, steps


def main():
    eps = None if sys.argv[1] == "none" else float(sys.argv[1])
    algo, sets, task, seeds = ALGO, {}, dict(TASK), []
    args = iter(sys.argv[2:])
    for a in args:
        if a == "--algo":
            algo = next(args)
        elif a in ("--set", "--task"):
            key, value = next(args).split("=", 1)
            (sets if a == "--set" else task)[key] = number(value)
        else:
            seeds.append(int(a))
    print("seed,first_held,success,episodes,steps", flush=True)
    with tempfile.TemporaryDirectory() as tmp:
        for s in seeds:
            first, ok, ep, steps = trial(s, eps, tmp, algo, sets, task)
            print(f"{s},{first if first else ''},{ok},{ep},{steps}", flush=True)


if __name__ == "__main__":
    main()
