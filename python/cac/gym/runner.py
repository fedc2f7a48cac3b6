"""Training and evaluation episodes of a cac.Agent on a Gymnasium environment through a preset's
parts: the code of each observation, the action mapping of each output, and the agent's reward
dt · (offset + gain · R) per step (a rate per second times dt, R Gymnasium's reward of the step)
plus on_terminated at a termination. Returns and lengths are always Gymnasium's own.
"""

import math
import os
import tempfile

import numpy as np

from cac import _cac
from cac.gym.files import RuntimeFailure

# The periodic evaluations of a training run draw their starts from this offset of the run's
# seed, the same starts at every checkpoint (so the checkpoints compare like for like) and
# none of the training episodes'.
EVAL_SEED_OFFSET = 1_000_003
BOOTSTRAP_RESAMPLES = 10_000


class Setup:
    """The environment's side of a run: its code, action mapping, reward map and dt."""

    def __init__(self, preset, code, mapping):
        self.code, self.mapping = code, mapping
        self.dt = float(preset["dt"])
        r = preset["reward"]
        self.offset = float(r.get("offset_per_s", 0.0))
        self.gain = float(r.get("gain_per_s", 0.0))
        self.on_terminated = float(r.get("on_terminated", 0.0))

    def reward(self, R, terminated):
        return self.dt * (self.offset + self.gain * float(R)) + (
            self.on_terminated if terminated else 0.0)

    def encode(self, obs, where):
        try:
            return self.code.encode(obs)
        except ValueError as e:  # a non-finite observation: the environment's failure
            raise RuntimeFailure(f"{where}: the environment's observation: {e}") from None


def episode(env, agent, setup, seed=None):
    """One episode of `agent` on `env` (learning, unless its exploration is off and only the
    critic, which never reaches an action, learns): (return, length, terminated)."""
    obs, _ = env.reset(seed=seed)
    r, total, n = 0.0, 0.0, 0  # the agent's reward: 0 before the first step
    while True:
        x = setup.encode(obs, f"step {n + 1}")
        a = agent.act(x, r)
        obs, R, terminated, truncated, _ = env.step(setup.mapping.action(a))
        R = float(R)
        if not math.isfinite(R):
            raise RuntimeFailure(f"step {n + 1}: the environment's reward {R} is not finite")
        total += R
        n += 1
        r = setup.reward(R, terminated)
        if terminated or truncated:
            agent.end_episode(setup.encode(obs, f"step {n}"), r, bool(terminated))
            return total, n, bool(terminated)


def greedy_copy(agent):
    """A copy of the learner with exploration off, through its save format."""
    with tempfile.TemporaryDirectory() as d:
        path = os.path.join(d, "policy.json")
        agent.save(path)
        copy = _cac.load_agent(path)
    copy.set_exploration(False)
    return copy


def evaluate(env, agent, setup, episodes, seed):
    """`episodes` episodes of the greedy learner (the actor's mean output, no noise), the first
    reset seeded with `seed` and the rest continuing its stream (Gymnasium's convention, as
    rl-baselines3-zoo's evaluation): (returns, lengths)."""
    returns, lengths = [], []
    for k in range(episodes):
        ret, n, _ = episode(env, agent, setup, seed=seed if k == 0 else None)
        returns.append(ret)
        lengths.append(n)
    return returns, lengths


def summary(env_id, returns, lengths, seed):
    """The evaluation line: env, episodes, seed, mean_return, std_return (population),
    ci95_return (percentile bootstrap over the episodes, its resampling seeded from `seed` and
    the count, so the same returns give the same interval), mean_length."""
    r = np.asarray(returns, dtype=np.float64)
    rng = np.random.default_rng([int(seed) % 2**63, len(r)])
    means = r[rng.integers(0, len(r), size=(BOOTSTRAP_RESAMPLES, len(r)))].mean(axis=1)
    low, high = np.percentile(means, [2.5, 97.5])
    return {"env": env_id, "episodes": len(r), "seed": int(seed),
            "mean_return": float(r.mean()), "std_return": float(r.std()),
            "ci95_return": [float(low), float(high)], "mean_length": float(np.mean(lengths))}


def train(env, eval_env, agent, setup, seed, steps, evaluation, on_progress=None):
    """Learns until the end of the episode in which the total reaches `steps`, with a
    deterministic evaluation of a greedy copy at the start, every `evaluation["every_steps"]`
    steps (at the first episode end past each multiple) and at the end. Returns (episodes:
    [(episode, length, total_steps, return)], evaluations: [(total_steps, episode, mean_return,
    std_return, mean_length)])."""
    every, n_eval = int(evaluation["every_steps"]), int(evaluation["episodes"])
    eval_seed = seed + EVAL_SEED_OFFSET
    episodes, evaluations = [], []

    def checkpoint(total, k):
        rets, lens = evaluate(eval_env, greedy_copy(agent), setup, n_eval, eval_seed)
        evaluations.append((total, k, float(np.mean(rets)), float(np.std(rets)),
                            float(np.mean(lens))))

    checkpoint(0, 0)
    total, k, next_eval = 0, 0, every
    while total < steps:
        k += 1
        try:
            ret, n, _ = episode(env, agent, setup, seed=seed if k == 1 else None)
        except RuntimeError as e:  # the learner's divergence, or the environment's failure
            raise RuntimeFailure(f"episode {k}: {e}") from None
        total += n
        episodes.append((k, n, total, ret))
        if total >= next_eval or total >= steps:
            checkpoint(total, k)
            while next_eval <= total:
                next_eval += every
        if on_progress is not None:
            on_progress(total, k)
    return episodes, evaluations


def steps_to_threshold(evaluations, threshold):
    """The total steps of the first evaluation whose mean reached `threshold`, or None."""
    if threshold is None:
        return None
    for total, _, mean, _, _ in evaluations:
        if mean >= threshold:
            return total
    return None
