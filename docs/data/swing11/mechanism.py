#!/usr/bin/env python3
# Issue 31, item 3 (session 11): the swing-up's sign mechanism measured per episode. Reruns
# trials of a swing-up learner through cac.Agent and cac.CartPoleEnv with `cac train`'s loop
# (the first episode seeded with the trial seed; each trial's episodes and steps are printed, to
# check against the sweep's trials.csv) and writes one row per episode: its length and ending,
# the time near upright, the actor signal there, the tanh unit's slope there, the actor's four
# upright weights (theta, theta_dot, x, x_dot) at its end and the last step's change of them,
# and the summed squares of the inputs (the four upright features, and the grid units' mean and
# largest), which with the actor step set each weight's effective step.
#
# Usage: PYTHONPATH=<build>/python /usr/bin/python3 mechanism.py OUT.csv.gz LEARNER SEED...
#   LEARNER: a key of LEARNERS; SEED: trial seeds (a sweep's trials.csv `seed` column).
import csv
import gzip
import json
import math
import sys

import numpy as np

import cac

DT = 0.01
STREAK = 3
CAP = 2000
GRID_UNITS = 756
HOLD_STEPS = 1000  # hold_s 10 s at dt 0.01
UP12 = math.radians(12.0)
UP30 = math.radians(30.0)
# label -> (preset, agent params, task params beyond the preset's)
LEARNERS = {
    "cac-m0.5": ("cac-swingup-gated", {"signal_mix.baseline_weight": 0.5}, {}),
    "twin16-m0.5": ("cac-swingup-gated",
                    {"signal_mix.baseline_weight": 0.5, "critic_kind": "none"}, {}),
    "pg-ref": ("pg-swingup-gated", {}, {}),
    "pg-s0.2": ("pg-swingup-gated", {"actor.noise_std": 0.2}, {}),
}
# the columns of run()'s rows
HEADER = ["learner", "seed", "episode", "steps", "end", "x_end", "steps_up12", "steps_up30",
          "first_up30", "signal_sum_up30", "signal_abs_sum_up30", "v_mean_up30", "slope_up30",
          "w_upright", "dw_upright_last_step", "steps_after_up30", "sumsq_upright",
          "sumsq_grid_mean", "sumsq_grid_max"]
# the task keys the -gated presets set (presets/*-swingup-gated.json)
GATED = {"cac-swingup-gated": 16.0, "pg-swingup-gated": 4.0}


def output_weights(agent):
    a = json.loads(agent.to_json())["state"]["actor"]
    return np.array([float(v) for v in a["output_weights"]["data"]])


def wrap(theta):
    return (theta + math.pi) % (2.0 * math.pi) - math.pi


def run(label, seed, writer):
    preset, params, task = LEARNERS[label]
    env = cac.CartPoleEnv(task="swingup", dt=DT, **{"rbf.upright_linear": True,
                                                   "rbf.gate_power": GATED[preset], **task})
    agent = cac.Agent(preset, env.observation_space.shape[0], dt=DT, seed=seed, task="swingup",
                      **params)
    streak = 0
    total_steps = 0
    for epoch in range(1, CAP + 1):
        obs, info = env.reset(seed=seed if epoch == 1 else None)
        reward = 0.0
        sq = np.zeros(obs.shape[0])  # the grid, the upright features and any after them
        steps = up12 = up30 = 0
        first_up30 = ""
        last_up30 = ""
        sig_up30 = 0.0
        sig_abs_up30 = 0.0
        v_up30 = 0.0
        top_obs = []  # the observations within 30 degrees, for the unit's slope there
        while True:
            sq += obs * obs
            action = agent.act(obs, reward)
            th = wrap(float(env.state[2]))
            if steps > 0 and abs(th) < UP30:  # r_int of step 0 is unused (the placeholder)
                up30 += 1
                s = agent.intrinsic_reward()
                sig_up30 += s
                sig_abs_up30 += abs(s)
                v_up30 += agent.value()
                top_obs.append(np.array(obs))
                if first_up30 == "":
                    first_up30 = steps
                last_up30 = steps
                if abs(th) < UP12:
                    up12 += 1
            steps += 1
            obs, reward, terminated, truncated, _ = env.step(action)
            if terminated or truncated:
                w_pre = output_weights(agent)[GRID_UNITS:GRID_UNITS + 4]
                agent.end_episode(obs, reward, terminated)
                break
        total_steps += steps
        st = env.get_state()
        # the task's own success test (cartpole_task.cpp): truncated, upright over the last 10 s
        held = truncated and st["steps"] - st["last_unheld_step"] >= HOLD_STEPS
        w_all = output_weights(agent)
        w_new = w_all[GRID_UNITS:GRID_UNITS + 4]
        # the tanh unit's slope phi'(a) = 1 - tanh(a)^2 at the episode's near-upright inputs, by
        # its weights at the episode's end: the factor in every eligibility increment there
        # (an actor on a prefix of the observation reads its first len(w_all) inputs)
        slope = (float(np.mean(1.0 - np.tanh(np.array(top_obs)[:, :len(w_all)] @ w_all) ** 2))
                 if top_obs else None)
        x_end = float(env.state[0])
        grid = sq[:GRID_UNITS]
        end = "track" if terminated else ("held" if held else "timeout")
        writer.writerow([label, seed, epoch, steps, end,
                         f"{x_end:.3f}", up12, up30, first_up30,
                         f"{sig_up30:.5g}", f"{sig_abs_up30:.5g}",
                         f"{v_up30 / up30:.4g}" if up30 else "",
                         f"{slope:.4g}" if slope is not None else "",
                         ";".join(f"{v:.4g}" for v in w_new),
                         ";".join(f"{b - a:.4g}" for a, b in zip(w_pre, w_new)),
                         steps - last_up30 if up30 else "",
                         ";".join(f"{v:.4g}" for v in sq[GRID_UNITS:GRID_UNITS + 4]),
                         f"{grid.mean():.4g}", f"{grid.max():.4g}"])
        streak = streak + 1 if held else 0
        if streak == STREAK:
            return epoch, total_steps
    return None, total_steps


def main():
    out, label, seeds = sys.argv[1], sys.argv[2], [int(s) for s in sys.argv[3:]]
    with gzip.open(out, "wt", newline="") as f:
        wr = csv.writer(f)
        wr.writerow(HEADER)
        for seed in seeds:
            won, steps = run(label, seed, wr)
            print(label, seed, won if won else f">{CAP}", steps, flush=True)


if __name__ == "__main__":
    main()
