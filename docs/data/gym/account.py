#!/usr/bin/env python3
"""The measured account behind docs/gymnasium.md's table (issue 32): per final run, did
exploration reach the goal (the training episodes that ended at the goal), what the learner's
own policy scored while learning (its last 100 training episodes, exploration on), and what the
greedy policy does where it fails (the last 100 steps of its evaluation episodes: how often its
action changes, how fast the system still moves), and for CAC the critic's value at the start
and one step before the goal.

    PYTHONPATH=build/python:GYMNASIUM_DIR /usr/bin/python3 docs/data/gym/account.py \\
        [--work build/gym-table] [--tune-env ENV]

Writes docs/data/gym/account.csv (one row per final run) and account.md (per environment and
learner: means over the seeds); with --tune-env ENV instead account-tune-ENV.csv, from the
tuning runs of an environment that has no final runs.
"""

import argparse
import csv
import json
import os
import sys

import numpy as np

import cac
from cac.gym import commands, preset, runner

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(os.path.dirname(HERE)))
PROBE_EPISODES = 5  # greedy episodes probed per run, from the run's evaluation seed
TAIL = 100  # the last steps of a probed episode that show a fixed point or a cycle
# Environments whose termination is the goal (the others: a failure, or none).
GOAL_TERMINATES = {"Acrobot-v1", "MountainCar-v0", "MountainCarContinuous-v0"}
# The observation's speeds (what still moves in a fixed point or a cycle).
SPEEDS = {"CartPole-v1": [1, 3], "Acrobot-v1": [4, 5], "MountainCar-v0": [1],
          "MountainCarContinuous-v0": [1], "Pendulum-v1": [2]}
FIELDS = ["env", "learner", "seed", "final_mean", "train_reach_share", "first_reach_episode",
          "last100_train_return", "greedy_reach_share", "greedy_tail_switch_rate",
          "greedy_tail_speed", "v_start", "v_before_goal"]


def probe(folder, env_id, eval_seed):
    """Greedy episodes of the run's policy: the share that reach the goal, the rate of action
    changes and the mean speed over the last TAIL steps of those that do not, and (CAC) V at the
    first step and one step before the goal."""
    import gymnasium

    c = commands.read_config(os.path.join(folder, "config.json"), "DIR")
    env = gymnasium.make(env_id)
    code, mapping = preset.build(c["preset"], env, "config")
    setup = runner.Setup(c["preset"], code, mapping)
    reached, switches, speeds, v0, vg = 0, [], [], [], []
    for k in range(PROBE_EPISODES):
        # a fresh copy per episode: the values are the trained critic's, untouched by the probe
        agent = cac.load_agent(os.path.join(folder, "policy.json"))
        agent.set_exploration(False)
        obs, _ = env.reset(seed=eval_seed if k == 0 else None)
        acts, speed, values, r = [], [], [], 0.0
        while True:
            a = agent.act(setup.encode(obs, "probe"), r)
            values.append(agent.value())
            u = mapping.action(a)
            acts.append(np.asarray(u, dtype=float).ravel())
            obs, R, terminated, truncated, _ = env.step(u)
            r = setup.reward(R, terminated)
            speed.append(float(np.abs(np.asarray(obs, dtype=float)[SPEEDS[env_id]]).sum()))
            if terminated or truncated:
                agent.end_episode(setup.encode(obs, "probe"), r, bool(terminated))
                break
        v0.append(values[0])
        if terminated and env_id in GOAL_TERMINATES:
            reached += 1
            vg.append(values[-1])
        else:
            tail = np.array(acts[-TAIL:])
            switches.append(float(np.mean(np.any(np.abs(np.diff(tail, axis=0)) > 0.05, axis=1))))
            speeds.append(float(np.mean(speed[-TAIL:])))
    mean = lambda v: float(np.mean(v)) if v else None  # noqa: E731
    has_critic = c["algo"].startswith("cac") and "nocritic" not in c["algo"]
    return (reached / PROBE_EPISODES, mean(switches), mean(speeds),
            mean(v0) if has_critic else None, mean(vg) if has_critic else None)


def tune_account(work, env):
    """account-tune-ENV.csv: per tuning run of `env` (an environment without final runs), the
    share of training episodes that ended at the goal, the last 100 training episodes' mean
    return (exploration on) and the greedy score: what exploration found against what the
    deterministic policy keeps. Reads the runs' files only."""
    import gymnasium

    limit = gymnasium.spec(env).max_episode_steps
    rows = []
    base = os.path.join(work, "tune", env)
    for learner in sorted(os.listdir(base)) if os.path.isdir(base) else []:
        for setting in sorted(os.listdir(os.path.join(base, learner))):
            for seed_dir in sorted(os.listdir(os.path.join(base, learner, setting))):
                folder = os.path.join(base, learner, setting, seed_dir)
                if not os.path.isfile(os.path.join(folder, "evaluation.json")):
                    continue
                with open(os.path.join(folder, "returns.csv")) as f:
                    eps = list(csv.DictReader(f))
                with open(os.path.join(folder, "evaluation.json")) as f:
                    score = json.load(f)["mean_return"]
                share = float(np.mean([int(e["steps"]) < limit for e in eps]))
                last100 = float(np.mean([float(e["return"]) for e in eps[-100:]]))
                rows.append([env, learner, setting, seed_dir.split("-")[1], len(eps),
                             f"{share:.4g}", f"{last100:.6g}", f"{score:.6g}"])
    with open(os.path.join(HERE, f"account-tune-{env}.csv"), "w", newline="") as f:
        w = csv.writer(f, lineterminator="\n")
        w.writerow(["env", "learner", "setting", "seed", "episodes", "train_reach_share",
                    "last100_train_return", "greedy_score"])
        w.writerows(rows)
    print(f"account-tune-{env}.csv: {len(rows)} tuning runs")


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--work", default=os.path.join(ROOT, "build", "gym-table"))
    ap.add_argument("--tune-env", help="instead: account-tune-ENV.csv from ENV's tuning runs")
    a = ap.parse_args()
    if a.tune_env:
        tune_account(a.work, a.tune_env)
        return 0
    with open(os.path.join(HERE, "plan.json")) as f:
        plan = json.load(f)
    rows = []
    for env, spec in plan["envs"].items():
        limit = None
        for learner in list(spec["learners"]) + list(spec.get("variants", {})):
            for seed in plan["final_seeds"]:
                folder = os.path.join(a.work, "final", env, learner, f"seed-{seed}")
                if not os.path.isfile(os.path.join(folder, "evaluation.json")):
                    continue
                with open(os.path.join(folder, "evaluation.json")) as f:
                    final = json.load(f)["mean_return"]
                with open(os.path.join(folder, "returns.csv")) as f:
                    eps = list(csv.DictReader(f))
                if limit is None:
                    import gymnasium

                    limit = gymnasium.spec(env).max_episode_steps
                ends = [int(e["steps"]) < limit for e in eps]
                goal = env in GOAL_TERMINATES
                first = next((k + 1 for k, e in enumerate(ends) if e), None) if goal else None
                share = float(np.mean(ends)) if goal else None
                last100 = float(np.mean([float(e["return"]) for e in eps[-100:]]))
                p = probe(folder, env, plan["eval_seed_offset"] + seed)
                rows.append([env, learner, seed, final, share, first, last100, *p])
                print(env, learner, seed, *(f"{v:.3g}" if isinstance(v, float) else v
                                            for v in rows[-1][3:]), flush=True)
    with open(os.path.join(HERE, "account.csv"), "w", newline="") as f:
        w = csv.writer(f, lineterminator="\n")
        w.writerow(FIELDS)
        for r in rows:
            w.writerow(["" if v is None else f"{v:.6g}" if isinstance(v, float) else v for v in r])
    out = ["# The account (account.py): means over the final seeds\n",
           "| env | learner | final score | training episodes at the goal | first at episode "
           "(median) | last 100 training episodes' return (exploration on) | greedy probes at the "
           "goal | where not: action changes per step, last 100 | speed there | V start / "
           "before the goal |", "|---|---|---|---|---|---|---|---|---|---|"]
    keys = list(dict.fromkeys((r[0], r[1]) for r in rows))
    for env, learner in keys:
        rs = [r for r in rows if r[0] == env and r[1] == learner]

        def m(i, digits=2):
            v = [r[i] for r in rs if r[i] is not None]
            return f"{np.mean(v):.{digits}f}" if v else "–"

        firsts = [r[5] for r in rs if r[5] is not None]
        out.append(f"| {env} | {learner} | {m(3, 1)} | {m(4)} | "
                   f"{int(np.median(firsts)) if firsts else '–'} | {m(6, 1)} | {m(7)} | {m(8)} | "
                   f"{m(9)} | {m(10)} / {m(11)} |")
    with open(os.path.join(HERE, "account.md"), "w") as f:
        f.write("\n".join(out) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
