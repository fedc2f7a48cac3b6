#!/usr/bin/env python3
# Splits the actor's weight update on `--task long` into what the terminal step sends and what
# the steps before it send (issue 24's mechanism): the actor learns w += eps r_int(t) e(t-1)
# (core/actor.cpp, core/actor_critic_agent.cpp), so with the eligibility trace e read from
# to_json() after every step the update of each step is exact.
#
# Usage: PYTHONPATH=<build>/python /usr/bin/python3 decompose.py OUT.csv [SEEDS] [EPOCHS]
# One row per epoch: the terminal update, the path update, its drift part (the mean r_int times
# the summed trace) and fluctuation part, as vectors (';'-joined), and the weights after it.
import csv
import gzip
import json
import sys

import cac

from measure import DT, LEARNERS, STREAK, TASK

LABELS = ["cac", "pg", "twin-off", "cac-pgactor"]


def trace_and_weights(agent):
    actor = json.loads(agent.to_json())["state"]["actor"]
    return actor["traces"]["output"]["data"], actor["output_weights"]["data"]


def learning_rate(agent):
    return json.loads(agent.to_json())["config"]["actor"]["learning_rate"]


def vec(xs):
    return ";".join(f"{x:.4g}" for x in xs)


def run(label, seed, max_epochs, writer):
    preset, params = LEARNERS[label]
    env = cac.CartPoleEnv(task=TASK, dt=DT)
    agent = cac.Agent(preset, env.observation_space.shape[0], dt=DT, seed=seed, task=TASK, **params)
    eps = learning_rate(agent)
    streak = 0
    for epoch in range(1, max_epochs + 1):
        obs, _ = env.reset(seed=seed if epoch == 1 else None)
        reward = 0.0
        trace, _ = trace_and_weights(agent)  # zero: the traces restart with the episode
        sigs, traces = [], []
        while True:
            action = agent.act(obs, reward)
            sigs.append(agent.intrinsic_reward())
            traces.append(trace)  # the trace up to t-1 is the one r_int(t) multiplies
            trace, _ = trace_and_weights(agent)
            obs, reward, terminated, truncated, _ = env.step(action)
            if terminated or truncated:
                agent.end_episode(obs, reward, terminated)
                sigs.append(agent.intrinsic_reward())
                traces.append(trace)
                break
        _, w = trace_and_weights(agent)
        n = len(trace)
        term = [eps * sigs[-1] * traces[-1][i] for i in range(n)]
        path_sigs, path_traces = sigs[:-1], traces[:-1]
        mean_sig = sum(path_sigs) / len(path_sigs) if path_sigs else 0.0
        path = [eps * sum(s * e[i] for s, e in zip(path_sigs, path_traces)) for i in range(n)]
        drift = [eps * mean_sig * sum(e[i] for e in path_traces) for i in range(n)]
        fluct = [p - d for p, d in zip(path, drift)]
        writer.writerow(
            {
                "learner": label,
                "seed": seed,
                "epoch": epoch,
                "steps": len(sigs) - 1,
                "outcome": "fail" if terminated else "success",
                "sig_terminal": sigs[-1],
                "term": vec(term),
                "path": vec(path),
                "drift": vec(drift),
                "fluct": vec(fluct),
                "w": vec(w),
            }
        )
        streak = streak + 1 if truncated else 0
        if streak == STREAK:
            return epoch
    return None


def main():
    out = sys.argv[1]
    lo, hi = (int(v) for v in (sys.argv[2] if len(sys.argv) > 2 else "601-610").split("-"))
    max_epochs = int(sys.argv[3]) if len(sys.argv) > 3 else 50
    fields = ["learner", "seed", "epoch", "steps", "outcome", "sig_terminal", "term", "path",
              "drift", "fluct", "w"]
    # OUT.csv.gz is written gzipped (the committed data: docs/data keeps files small)
    opener = gzip.open if out.endswith(".gz") else open
    with opener(out, "wt", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=fields)
        writer.writeheader()
        for label in LABELS:
            for seed in range(lo, hi + 1):
                done = run(label, seed, max_epochs, writer)
                print(label, seed, done if done else f">{max_epochs}", flush=True)


if __name__ == "__main__":
    main()
