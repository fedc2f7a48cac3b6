#!/usr/bin/env python3
# Measures the actor's reinforcement signal on `--task long` (issue 24, why CAC catches slower
# than PG): per epoch, the signal's mean and std, its value in the last second before a failure,
# and the actor's weight step |dw|, for CAC, PG and the critic-off actors, through `cac.Agent`.
#
# Usage: PYTHONPATH=<build>/python /usr/bin/python3 measure.py OUT.csv[.gz] [SEEDS] [EPOCHS] [LABELS]
# (SEEDS like 601-610; EPOCHS: how many epochs of each trial to record, fewer if it succeeds).
# The loop is `cac train --task long --algo A --seed S`'s (docs/python.md), so the epochs of a
# trial that succeeds within EPOCHS are that CLI run's (checked by check_cli.sh).
import csv
import gzip
import json
import math
import sys

import cac

TASK = "long"
DT = 0.01  # s: the E2 point where PG is ~3x faster (docs/results.md §5)
TAIL_S = 1.0  # s: "just before a failure": the last second of a failed epoch
FAIL_X = 2.4  # m: task long's fail_x (cac train's config.json)
STREAK = 3  # the paper's success criterion: three successes in a row

# label -> (preset, agent params): CAC's bootstrapped cascade, PG, the same actor with its
# critic off (twin-off of E2), and the no-critic actor as retuned in E2 (nocritic-tuned).
LEARNERS = {
    "cac": ("cac-boot-ct-2s", {}),
    "pg": ("pg-ct-long", {}),
    "twin-off": ("cac-boot-ct-2s", {"critic_kind": "none"}),
    "nocritic-tuned": ("cac-nocritic-ct-long", {"tau_n": 0.03, "actor.noise_std": 0.4}),
    # the probe's larger actor steps (probe.sh), to see what a bigger step changes
    "cac-lr2": ("cac-boot-ct-2s", {"actor.learning_rate": 2.0}),
    "cac-lr8": ("cac-boot-ct-2s", {"actor.learning_rate": 8.0}),
    # PG's actor (eps 0.5, s 0.2, tau_n 0.3 s, tau_a 3 s) driven by CAC's TD error: the same
    # actor as pg-ct-long's, so only the signal differs
    "cac-pgactor": (
        "cac-boot-ct-2s",
        {"tau_a": 3.0, "actor.learning_rate": 0.5, "actor.noise_std": 0.2, "tau_n": 0.3},
    ),
}


# the committed run's learners (the larger steps are in probe.sh's sweeps)
DEFAULT_LABELS = ["cac", "pg", "twin-off", "nocritic-tuned", "cac-pgactor"]


def actor_weights(agent):
    actor = json.loads(agent.to_json())["state"]["actor"]
    out = []
    for key in ("hidden_weights", "output_weights"):
        out.extend(flatten(actor.get(key, [])))
    return out


def flatten(x):
    if isinstance(x, list):
        return [v for item in x for v in flatten(item)]
    if isinstance(x, dict):  # matrix_to_json may write {"rows", "cols", "data"}
        return flatten(x.get("data", []))
    return [float(x)]


def stats(xs):
    n = len(xs)
    if n == 0:
        return math.nan, math.nan
    m = sum(xs) / n
    var = sum((x - m) ** 2 for x in xs) / n
    return m, math.sqrt(var)


def run(label, seed, max_epochs, writer):
    preset, params = LEARNERS[label]
    env = cac.CartPoleEnv(task=TASK, dt=DT)
    agent = cac.Agent(preset, env.observation_space.shape[0], dt=DT, seed=seed, task=TASK, **params)
    tail_n = round(TAIL_S / DT)
    streak = 0
    w = actor_weights(agent)
    for epoch in range(1, max_epochs + 1):
        obs, _ = env.reset(seed=seed if epoch == 1 else None)
        reward = 0.0
        sig, val = [], []
        while True:
            # r_int(t) and V(t) of each act (the first act's r_int is 0: no trace yet), then
            # the terminal or time-out step's from end_episode
            action = agent.act(obs, reward)
            sig.append(agent.intrinsic_reward())
            val.append(agent.value())
            obs, reward, terminated, truncated, _ = env.step(action)
            if terminated or truncated:
                agent.end_episode(obs, reward, terminated)
                sig.append(agent.intrinsic_reward())
                val.append(agent.value())
                break
        w_new = actor_weights(agent)
        dw = math.sqrt(sum((a - b) ** 2 for a, b in zip(w_new, w)))
        wn = math.sqrt(sum(a * a for a in w_new))
        w = w_new
        body = sig[1:]  # drop the episode's first step (r_int 0: nothing learned)
        if terminated:
            tail, rest, last = body[-tail_n - 1 : -1], body[: -tail_n - 1], body[-1]
        else:
            tail, rest, last = [], body, math.nan
        m, s = stats(body[:-1] if terminated else body)
        tm, ts = stats(tail)
        rm, rs = stats(rest)
        failure = ""
        if terminated:
            # the task's track limit is fail_x 2.4 m; an end inside it is the angle's
            failure = "track" if abs(env.state[0]) >= FAIL_X else "angle"
        writer.writerow(
            {k: (f"{v:.4g}" if isinstance(v, float) else v) for k, v in {
                "learner": label,
                "seed": seed,
                "epoch": epoch,
                "steps": len(sig) - 1,
                "outcome": "fail" if terminated else "success",
                "failure": failure,
                "sig_mean": m,
                "sig_std": s,
                "sig_sum": sum(body),
                "sig_terminal": last,
                "tail_mean": tm,
                "tail_std": ts,
                "rest_mean": rm,
                "rest_std": rs,
                "v_first": val[0],
                "v_mean": stats(val)[0],
                "v_tail_mean": stats(val[-tail_n - 1 : -1])[0] if terminated else math.nan,
                "dw": dw,
                "w_norm": wn,
                "w": ";".join(f"{a:.4g}" for a in w_new),
            }.items()}
        )
        streak = streak + 1 if truncated else 0
        if streak == STREAK:
            return epoch
    return None


def main():
    out = sys.argv[1]
    lo, hi = (int(v) for v in (sys.argv[2] if len(sys.argv) > 2 else "601-610").split("-"))
    max_epochs = int(sys.argv[3]) if len(sys.argv) > 3 else 200
    labels = sys.argv[4].split(",") if len(sys.argv) > 4 else DEFAULT_LABELS
    fields = [
        "learner", "seed", "epoch", "steps", "outcome", "failure", "sig_mean", "sig_std",
        "sig_sum", "sig_terminal", "tail_mean", "tail_std", "rest_mean", "rest_std", "v_first",
        "v_mean", "v_tail_mean", "dw", "w_norm", "w",
    ]
    # OUT.csv.gz is written gzipped (the committed data: docs/data keeps files small)
    opener = gzip.open if out.endswith(".gz") else open
    with opener(out, "wt", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=fields)
        writer.writeheader()
        for label in labels:
            for seed in range(lo, hi + 1):
                done = run(label, seed, max_epochs, writer)
                print(label, seed, done if done else f">{max_epochs}", flush=True)


if __name__ == "__main__":
    main()
