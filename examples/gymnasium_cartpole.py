#!/usr/bin/env python3
"""Trains cac's learner on Gymnasium's own CartPole-v1 through gymnasium.make: the agent's
continuous action's sign picks one of the two discrete pushes. Prints the mean episode length
per 50 episodes, a random policy's beside it, and when (episodes, steps) the learner reaches
Gymnasium's threshold: a mean length >= 475 over 100 consecutive episodes.

    PYTHONPATH=build/python:DIR_WITH_GYMNASIUM /usr/bin/python3 examples/gymnasium_cartpole.py \\
        [--seed 1] [--episodes 1000] [--algo cac-rbf-ct]

Exit 0 when the run beats the random policy clearly (its last 50 episodes' mean length at least
--beat times the random policy's), 1 otherwise, 2 without gymnasium.
"""

import argparse
import sys

import numpy as np

import cac

# Gymnasium's observation (x, x_dot, theta, theta_dot) in the scales cac's task uses
# (x_scale 2.4 m, x_dot_scale 1 m/s, theta_scale 0.3 rad, theta_dot_scale 1.5 rad/s).
SCALE = np.array([2.4, 1.0, 0.3, 1.5])
CARTPOLE_V1_DT = 0.02  # [s] Gymnasium's CartPole tau
SOLVED_MEAN = 475.0  # Gymnasium's reward threshold of CartPole-v1 (its spec says so)
SOLVED_WINDOW = 100  # consecutive episodes of that mean
REPORT_EVERY = 50
DEFAULT_LEARNER = "cac-rbf-ct"  # CartPole-v1's default learner (presets/gym/CartPole-v1.json)


def run_learner(env, agent, episodes, seed):
    """Episode lengths of `agent` learning on `env`, with the paper's reward (-1 at a failure,
    else 0) instead of Gymnasium's +1 per step; the first episode is seeded."""
    lengths = []
    for episode in range(episodes):
        obs, _ = env.reset(seed=seed if episode == 0 else None)
        reward, n = 0.0, 0
        while True:
            action = agent.act(obs / SCALE, reward)
            obs, _, terminated, truncated, _ = env.step(1 if action[0] > 0 else 0)
            n += 1
            reward = -1.0 if terminated else 0.0
            if terminated or truncated:
                agent.end_episode(obs / SCALE, reward, terminated)
                break
        lengths.append(n)
    return lengths


def run_random(env, episodes, seed):
    """Episode lengths of the uniform random policy (the action space's own sampler)."""
    env.action_space.seed(seed)
    lengths = []
    for episode in range(episodes):
        env.reset(seed=seed + 10_000 if episode == 0 else None)
        n = 0
        while True:
            _, _, terminated, truncated, _ = env.step(env.action_space.sample())
            n += 1
            if terminated or truncated:
                break
        lengths.append(n)
    return lengths


def solved_at(lengths):
    """(episode, steps so far) at which the mean of the last SOLVED_WINDOW lengths first
    reaches SOLVED_MEAN, or None."""
    c = np.cumsum(lengths)
    for end in range(SOLVED_WINDOW, len(lengths) + 1):
        if np.mean(lengths[end - SOLVED_WINDOW:end]) >= SOLVED_MEAN:
            return end, int(c[end - 1])
    return None


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--episodes", type=int, default=1000)
    ap.add_argument("--algo", default=DEFAULT_LEARNER)
    ap.add_argument("--beat", type=float, default=3.0,
                    help="required ratio of the last 50 episodes' mean to the random policy's")
    a = ap.parse_args()
    try:
        import gymnasium
    except ImportError:
        print("gymnasium is not importable: `pip install gymnasium` where the Python package "
              "index is reachable (docs/gymnasium.md)", file=sys.stderr)
        return 2
    env = gymnasium.make("CartPole-v1")
    agent = cac.Agent(a.algo, obs_dim=4, dt=CARTPOLE_V1_DT, seed=a.seed)
    lengths = run_learner(env, agent, a.episodes, a.seed)
    rand = run_random(env, a.episodes, a.seed)
    print(f"{a.algo} on Gymnasium {gymnasium.__version__} CartPole-v1, seed {a.seed}")
    print("episodes    mean length   random policy")
    for s in range(0, a.episodes, REPORT_EVERY):
        e = min(s + REPORT_EVERY, a.episodes)
        print(f"{s + 1:>4}-{e:<4}  {np.mean(lengths[s:e]):>11.1f}   {np.mean(rand[s:e]):>13.1f}")
    hit = solved_at(lengths)
    if hit:
        print(f"solved (mean >= {SOLVED_MEAN:g} over {SOLVED_WINDOW} episodes) at episode "
              f"{hit[0]}, after {hit[1]} steps")
    else:
        print(f"not solved in {a.episodes} episodes")
    last = np.mean(lengths[-REPORT_EVERY:])
    base = np.mean(rand)
    print(f"last {REPORT_EVERY} episodes: mean length {last:.1f} vs random {base:.1f} "
          f"({last / base:.1f}x)")
    return 0 if last >= a.beat * base else 1


if __name__ == "__main__":
    sys.exit(main())
