"""Short learning runs of `python3 -m cac train` with the shipped presets: on CartPole-v1 and
Pendulum-v1 the trained greedy policy beats the random policy (Gymnasium's own action sampler,
measured here on the same starts) by a margin stated with its reason; on Acrobot-v1,
MountainCar-v0 and MountainCarContinuous-v0 a train/evaluate round trip whose returns lie in
the environment's range. The table's numbers come from docs/data/gym, not from a test.
About 10 s of CPU in all."""

import json
import os
import subprocess
import sys

import numpy as np
import pytest

gymnasium = pytest.importorskip("gymnasium")

EVAL_EPISODES = 20
EVAL_SEED = 1  # evaluate's default: the random policy is measured on the same starts
SEED = 1
# CartPole-v1: within 30,000 steps (about 300 episodes, 1 s of CPU). Without feedback the pole
# falls in about 22 steps whatever the pushes (the random policy's mean); a policy whose
# episodes last 5 times as long must push against the fall, i.e. has learned the balance's sign.
CARTPOLE_STEPS = 30_000
CARTPOLE_FACTOR = 5.0
# Pendulum-v1: within 20,000 steps (100 episodes). The random policy scores about -1200 on
# these starts (the pole swings and falls); resting hanging costs pi^2 a step (-1974 an
# episode), and the swing-up policies of docs/pendulum.md score -139 to -200. 500 above the
# random mean is more than half way there: the learner swings up and holds on part of the starts.
PENDULUM_STEPS = 20_000
PENDULUM_MARGIN = 500.0
# The three others: (env, steps, the range of an episode's return: its time limit's worst and the
# best a start allows).
SMOKE = [("Acrobot-v1", 1500, -500.0, 0.0), ("MountainCar-v0", 1000, -200.0, 0.0),
         ("MountainCarContinuous-v0", 2000, -0.1 * 999, 100.0)]


def cac_py(*args, cwd):
    p = subprocess.run([sys.executable, "-m", "cac", *map(str, args)], capture_output=True,
                       text=True, cwd=cwd, env=dict(os.environ))
    assert p.returncode == 0, p.stdout + p.stderr
    return p


def random_mean(env_id, episodes=EVAL_EPISODES, seed=EVAL_SEED):
    env = gymnasium.make(env_id)
    env.action_space.seed(seed)
    returns = []
    for k in range(episodes):
        env.reset(seed=seed if k == 0 else None)
        total, done = 0.0, False
        while not done:
            _, r, terminated, truncated, _ = env.step(env.action_space.sample())
            total += float(r)
            done = terminated or truncated
        returns.append(total)
    return float(np.mean(returns))


def train_and_evaluate(env_id, steps, tmp_path, episodes=EVAL_EPISODES):
    cac_py("train", "--env", env_id, "--steps", steps, "--seed", SEED, "--out", "run", "--quiet",
           cwd=tmp_path)
    p = cac_py("evaluate", "run", "--episodes", episodes, "--seed", EVAL_SEED, cwd=tmp_path)
    return json.loads(p.stdout)


def test_cartpole_v1_learns_to_balance(tmp_path):
    base = random_mean("CartPole-v1")
    line = train_and_evaluate("CartPole-v1", CARTPOLE_STEPS, tmp_path)
    assert line["mean_return"] >= CARTPOLE_FACTOR * base, (line, base)


def test_pendulum_v1_learns_to_swing_up(tmp_path):
    base = random_mean("Pendulum-v1")
    line = train_and_evaluate("Pendulum-v1", PENDULUM_STEPS, tmp_path)
    assert line["mean_return"] >= base + PENDULUM_MARGIN, (line, base)


@pytest.mark.parametrize("env_id,steps,worst,best", SMOKE)
def test_train_evaluate_round_trip(env_id, steps, worst, best, tmp_path):
    line = train_and_evaluate(env_id, steps, tmp_path, episodes=2)
    assert line["env"] == env_id and line["episodes"] == 2
    low, high = line["ci95_return"]
    assert worst <= low <= line["mean_return"] <= high <= best
    limit = gymnasium.spec(env_id).max_episode_steps
    assert 1 <= line["mean_length"] <= limit
