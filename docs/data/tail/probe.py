#!/usr/bin/env python3
# Probes trials of the default learner cac-rbf-ct on paper2014 (issue 31, item 4, the slow tail)
# through cac.Agent with `cac train`'s loop: per epoch its length and outcome, the start state,
# the critic's V (first, min, mean, max, and at the failing step), the TD error at the failure,
# the actor's 40 weights and |dw|, the exploration noise's mean and std (the emitted action minus
# the actor's mean action tanh(w.f(x))), and the critic's readout and hidden-weight norms.
#
# Usage: PYTHONPATH=<build>/python /usr/bin/python3 probe.py OUT.csv[.gz] SEEDS [EPOCHS] [ALGO]
#   SEEDS: a comma list of trial seeds (trials.csv's `seed` column) or @FILE with one per line.
# A trial that succeeds within EPOCHS has the epochs of `cac train --algo ALGO --seed S`.
import csv
import gzip
import json
import math
import sys

import numpy as np

import cac

DT = 0.01
STREAK = 3


def actor_w(j):
    return np.array(j["state"]["actor"]["output_weights"]["data"], dtype=float)


def critic_parts(j):
    c = j["state"]["critic"]
    hid = np.array(c["hidden_weights"]["data"], dtype=float) if "hidden_weights" in c else None
    ro = np.array(c["readout_weights"] if isinstance(c.get("readout_weights"), list)
                  else c.get("readout_weights", {}).get("data", []), dtype=float)
    return hid, ro


def run(algo, seed, max_epochs, writer, params):
    env = cac.CartPoleEnv(dt=DT)
    agent = cac.Agent(algo, 2, dt=DT, seed=seed, **params)
    cfg = json.loads(agent.to_json())["config"]["actor_code"]
    n = cfg["centres"]
    grid = cac.RbfCode([n, n], [(-cfg["range"], cfg["range"])] * 2)
    half = n * n // 2
    j = json.loads(agent.to_json())
    w = actor_w(j)
    streak = 0
    for epoch in range(1, max_epochs + 1):
        obs, _ = env.reset(seed=seed if epoch == 1 else None)
        start = env.state.copy()
        reward = 0.0
        vals, noise, sat = [], [], []
        wb = w.copy()  # the actor's weights during the epoch change every step; this is its start
        while True:
            f = (grid.encode(obs) - grid.encode(-obs))[:half]
            action = agent.act(obs, reward)
            vals.append(agent.value())
            # the exploration noise of this act, exactly (the actor's state holds it)
            sig = json.loads(agent.to_json())["state"]["actor"]["ar1_noise"]["output_noise"][0]
            obs, reward, terminated, truncated, _ = env.step(action)
            if terminated or truncated:
                agent.end_episode(obs, reward, terminated)
                last_delta = agent.intrinsic_reward()
                break
            noise.append((action[0], f, sig))
        j = json.loads(agent.to_json())
        w_new = actor_w(j)
        # |mean action| with the epoch's start weights (a measure of saturation)
        fs = np.array([f for _, f, _ in noise]) if noise else np.zeros((0, half))
        mean_a = np.tanh(fs @ wb) if len(noise) else np.zeros(0)
        eps = np.array([s for _, _, s in noise])
        hid, ro = critic_parts(j)
        row = {
            "seed": seed, "epoch": epoch, "steps": len(vals),
            "outcome": "fail" if terminated else "success",
            "x0": start[0], "xd0": start[1], "th0": start[2], "thd0": start[3],
            "x_end": env.state[0], "th_end": env.state[2],
            "v_first": vals[0], "v_min": min(vals), "v_mean": float(np.mean(vals)),
            "v_max": max(vals), "v_last": vals[-1],
            "delta_end": last_delta,
            "noise_mean": float(eps.mean()) if len(eps) else math.nan,
            "noise_std": float(eps.std()) if len(eps) else math.nan,
            "mean_abs_action": float(np.abs(mean_a).mean()) if len(mean_a) else math.nan,
            "dw": float(np.linalg.norm(w_new - w)), "w_norm": float(np.linalg.norm(w_new)),
            "w_max": float(np.abs(w_new).max()),
            "readout_norm": float(np.linalg.norm(ro)) if ro.size else math.nan,
            "hidden_norm": float(np.linalg.norm(hid)) if hid is not None else math.nan,
            "w": ";".join(f"{a:.4g}" for a in w_new),
            "readout": ";".join(f"{a:.4g}" for a in ro),
        }
        writer.writerow({k: (f"{v:.5g}" if isinstance(v, float) else v) for k, v in row.items()})
        w = w_new
        streak = streak + 1 if truncated else 0
        if streak == STREAK:
            return epoch
    return None


FIELDS = ["seed", "epoch", "steps", "outcome", "x0", "xd0", "th0", "thd0", "x_end", "th_end",
          "v_first", "v_min", "v_mean", "v_max", "v_last", "delta_end", "noise_mean",
          "noise_std", "mean_abs_action", "dw", "w_norm", "w_max", "readout_norm",
          "hidden_norm", "w", "readout"]


def main():
    out, seeds_arg = sys.argv[1], sys.argv[2]
    max_epochs = int(sys.argv[3]) if len(sys.argv) > 3 else 200
    algo = sys.argv[4] if len(sys.argv) > 4 else "cac-rbf-ct"
    params = json.loads(sys.argv[5]) if len(sys.argv) > 5 else {}
    if seeds_arg.startswith("@"):
        with open(seeds_arg[1:]) as f:
            seeds = [int(s) for s in f.read().split()]
    else:
        seeds = [int(s) for s in seeds_arg.split(",")]
    opener = gzip.open if out.endswith(".gz") else open
    with opener(out, "wt", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=FIELDS)
        writer.writeheader()
        for s in seeds:
            done = run(algo, s, max_epochs, writer, params)
            print(s, done if done else f">{max_epochs}", flush=True)


if __name__ == "__main__":
    main()
