#!/usr/bin/env python3
# Issue 31, item 1: what each screened critic does on `--task long` at dt 0.01, measured as
# issue 24's mechanism was (docs/data/credit/mechanism): through cac.Agent with `cac train`'s
# loop, per epoch the actor signal at the failing step, V at the epoch's start and its spread
# along the epoch, the actor's weights and |dw|; and at checkpoint epochs V over a fixed grid of
# states (x = x_dot = 0; theta, theta_dot below), read from a copy of the agent so the run is
# not disturbed: V's spread over states.
#
# Usage: PYTHONPATH=<build>/python /usr/bin/python3 measure.py OUT_PREFIX SEEDS EPOCHS LABEL...
#   writes OUT_PREFIX-epochs.csv.gz and OUT_PREFIX-vgrid.csv.gz; SEEDS like 601-620.
import csv
import gzip
import json
import math
import os
import sys
import tempfile

import cac

TASK = "long"
DT = 0.01
STREAK = 3
FAIL_X = 2.4  # m, task long's track
CHECKPOINTS = (1, 3, 5, 10, 25, 50, 100, 200)
THETAS = (-0.3, -0.15, -0.05, 0.0, 0.05, 0.15, 0.3)  # rad
THETA_DOTS = (-1.0, 0.0, 1.0)  # rad/s
# the observation of `long`: (x/2.4 m, x_dot/1 m/s, theta/0.3 rad, theta_dot/1.5 rad/s)
GRID = [(th, thd, [0.0, 0.0, th / 0.3, thd / 1.5]) for th in THETAS for thd in THETA_DOTS]

CODED = {"critic_kind": "coded", "critic.bias_input": 0.0}
# label -> (preset, agent params): the screen's settings (settings.txt) by the same labels
LEARNERS = {
    "ref-boot2s": ("cac-boot-ct-2s", {}),
    "ref-pg": ("pg-ct-long", {}),
    "ref-off": ("cac-boot-ct-2s", {"critic_kind": "none"}),
    "i-lin-g10": ("cac-boot-ct-2s", {**CODED, "critic_code.step_gain": 10.0}),
    "i-lin-g30-tc0.5": ("cac-boot-ct-2s", {**CODED, "critic_code.step_gain": 30.0, "tau_c": 0.5,
                                           "critic.bootstrap_lambda": 0.5}),
    "iv-m0.25": ("cac-boot-ct-2s", {"signal_mix.baseline_weight": 0.25}),
    "iv-m0.75": ("cac-boot-ct-2s", {"signal_mix.baseline_weight": 0.75}),
    "iii-w0.5": ("cac-boot-ct-2s", {"tau_c": 0.5, "critic.bootstrap_lambda": 0.5,
                                    "signal_mix.slow_weight": 0.5, "signal_mix.slow_tau_c": 2.0,
                                    "signal_mix.slow_lambda": 0.9}),
    "ii-nlms1": ("cac-boot-ct-2s", {"critic.readout_gain_max": 1.0}),
    "i+iv-g30-m0.5": ("cac-boot-ct-2s", {**CODED, "critic_code.step_gain": 30.0,
                                         "signal_mix.baseline_weight": 0.5}),
    # its critic-off twin: r - 0.5 b (the critic's keys are refused without a critic)
    "i+iv-g30-m0.5-off": ("cac-boot-ct-2s", {"signal_mix.baseline_weight": 0.5,
                                             "critic_kind": "none"}),
    # phase 2 (settings-phase2.txt): per-synapse NLMS (ii) and a lambda per unit (v)
    "ii-syn0.2-c0.1": ("cac-boot-ct-2s", {"critic.synapse_gain_max": 0.2,
                                          "critic_step_coef": 0.1}),
    "ii-syn1-c0.03": ("cac-boot-ct-2s", {"critic.synapse_gain_max": 1.0,
                                         "critic_step_coef": 0.03}),
    "ii+pick-syn0.2": ("cac-boot-ct-2s", {**CODED, "critic_code.step_gain": 30.0,
                                          "signal_mix.baseline_weight": 0.5,
                                          "critic.synapse_gain_max": 0.2}),
    "v-r10": ("cac-boot-ct-2s", {"critic.bootstrap_unit_ratio": 10.0}),
}


def actor_weights(agent):
    a = json.loads(agent.to_json())["state"]["actor"]
    return [float(v) for v in a["output_weights"]["data"]]


def v_grid(agent, tmp):
    """V of every GRID state by the agent's current weights: each from a fresh copy, whose first
    act begins an episode (traces empty), so the critic's update there changes nothing."""
    agent.save(tmp)
    out = []
    for _, _, obs in GRID:
        clone = cac.load_agent(tmp)
        clone.act(obs, 0.0)
        out.append(clone.value())
    return out


def run(label, seed, max_epochs, ep_writer, grid_writer, tmp):
    preset, params = LEARNERS[label]
    env = cac.CartPoleEnv(task=TASK, dt=DT)
    agent = cac.Agent(preset, env.observation_space.shape[0], dt=DT, seed=seed, task=TASK,
                      **params)
    w = actor_weights(agent)
    streak = 0
    for epoch in range(1, max_epochs + 1):
        if epoch in CHECKPOINTS:
            for (th, thd, _), v in zip(GRID, v_grid(agent, tmp)):
                grid_writer.writerow([label, seed, epoch, th, thd, f"{v:.5g}"])
        obs, _ = env.reset(seed=seed if epoch == 1 else None)
        reward = 0.0
        vals = []
        try:
            while True:
                action = agent.act(obs, reward)
                vals.append(agent.value())
                obs, reward, terminated, truncated, _ = env.step(action)
                if terminated or truncated:
                    agent.end_episode(obs, reward, terminated)
                    last = agent.intrinsic_reward()
                    break
        except RuntimeError as e:  # the learner's own divergence check: recorded, the run ends
            ep_writer.writerow([label, seed, epoch, len(vals), "diverged", "", "",
                                f"{vals[0]:.5g}" if vals else "", "", "", "", str(e)])
            return -epoch
        w_new = actor_weights(agent)
        mean_v = sum(vals) / len(vals)
        std_v = math.sqrt(sum((v - mean_v) ** 2 for v in vals) / len(vals))
        failure = ""
        if terminated:
            failure = "track" if abs(env.state[0]) >= FAIL_X else "angle"
        ep_writer.writerow([label, seed, epoch, len(vals), "fail" if terminated else "success",
                            failure, f"{last:.5g}" if terminated else "", f"{vals[0]:.5g}",
                            f"{mean_v:.5g}", f"{std_v:.5g}",
                            f"{math.dist(w_new, w):.5g}", ";".join(f"{a:.5g}" for a in w_new)])
        w = w_new
        streak = streak + 1 if truncated else 0
        if streak == STREAK:
            return epoch
    return None


def main():
    prefix, seeds, max_epochs = sys.argv[1], sys.argv[2], int(sys.argv[3])
    labels = sys.argv[4:] or list(LEARNERS)
    lo, hi = (int(v) for v in seeds.split("-"))
    with gzip.open(prefix + "-epochs.csv.gz", "wt", newline="") as fe, \
            gzip.open(prefix + "-vgrid.csv.gz", "wt", newline="") as fg, \
            tempfile.TemporaryDirectory() as tmpdir:
        ep, gr = csv.writer(fe), csv.writer(fg)
        ep.writerow(["learner", "seed", "epoch", "steps", "outcome", "failure", "sig_terminal",
                     "v_first", "v_mean", "v_std", "dw", "w"])
        gr.writerow(["learner", "seed", "epoch", "theta", "theta_dot", "v"])
        tmp = os.path.join(tmpdir, "agent.json")
        for label in labels:
            for seed in range(lo, hi + 1):
                done = run(label, seed, max_epochs, ep, gr, tmp)
                print(label, seed, f"diverged at {-done}" if done and done < 0 else
                      done if done else f">{max_epochs}", flush=True)


if __name__ == "__main__":
    main()
