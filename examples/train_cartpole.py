#!/usr/bin/env python3
"""Trains cac's learner on cac.CartPoleEnv with a plain Gymnasium-style loop (the paper's
protocol: epochs until three consecutive 10 s balances), prints the learning curve as text,
and saves it (curve.csv, and learning_curve.png where matplotlib is installed) with the trained
policy (policy.json, for `cac render --policy`), saying where.

    PYTHONPATH=build/python /usr/bin/python3 examples/train_cartpole.py [--seed 1] [--out DIR]
"""

import argparse
import os
import sys

import cac


BAR_WIDTH = 40  # characters of the text curve's longest bar
ROWS = 20  # lines of the text curve at most


def train(algo, seed, max_epochs, dt):
    env = cac.CartPoleEnv(dt=dt)
    agent = cac.Agent(algo, obs_dim=env.observation_space.shape[0], dt=env.dt, seed=seed)
    balanced, streak = [], 0
    for epoch in range(1, max_epochs + 1):
        # One episode: reset, then obs, reward = env.step(agent.act(obs, reward)) until it ends.
        steps, _, truncated = cac.run_episode(env, agent, seed=seed if epoch == 1 else None)
        balanced.append(steps * env.dt)
        streak = streak + 1 if truncated else 0
        if streak == 3:
            break
    return balanced, streak == 3, agent


def plot(balanced, path, title):
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("matplotlib is not installed: no learning_curve.png (the curve is printed above "
              "and saved in curve.csv)")
        return
    fig, ax = plt.subplots(figsize=(6, 3.5))
    ax.plot(range(1, len(balanced) + 1), balanced, marker=".", linewidth=1)
    ax.set_xlabel("epoch")
    ax.set_ylabel("time balanced [s]")
    ax.set_title(title)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    print(f"saved {os.path.abspath(path)}")


def print_curve(balanced, success_s):
    """The time balanced per epoch as text bars, in at most ROWS groups of epochs (each
    group's best epoch)."""
    per = max(1, -(-len(balanced) // ROWS))
    print(f"epochs      best time balanced [s] (a success is {success_s:g} s)")
    for s in range(0, len(balanced), per):
        group = balanced[s:s + per]
        best = max(group)
        bar = "#" * max(1, round(BAR_WIDTH * best / success_s)) if best > 0 else ""
        print(f"{s + 1:>5}-{s + len(group):<5} {best:7.2f} {bar}")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--algo", help="a learner preset; default `cac train`'s (the task's learner)")
    ap.add_argument("--dt", type=float, default=0.01)
    ap.add_argument("--max-epochs", type=int, default=2000)
    ap.add_argument("--out", default="out/python")
    a = ap.parse_args()
    balanced, solved, agent = train(a.algo, a.seed, a.max_epochs, a.dt)
    word = f"solved after {len(balanced)} epochs" if solved else f"not solved in {len(balanced)}"
    label = a.algo or "the default learner"
    print(f"{label} dt={a.dt} seed={a.seed}: {word}; best {max(balanced):.2f} s")
    print_curve(balanced, cac.CartPoleEnv(dt=a.dt).success_steps * a.dt)
    os.makedirs(a.out, exist_ok=True)
    policy = os.path.join(a.out, "policy.json")
    agent.save(policy)  # readable by `cac render --policy`
    curve = os.path.join(a.out, "curve.csv")
    with open(curve, "w") as f:
        f.write("epoch,balanced_s\n")
        f.writelines(f"{i},{b:.10g}\n" for i, b in enumerate(balanced, start=1))
    print(f"saved {os.path.abspath(curve)} and {os.path.abspath(policy)}")
    plot(balanced, os.path.join(a.out, "learning_curve.png"), f"{label}, dt = {a.dt} s: {word}")
    return 0 if solved else 1


if __name__ == "__main__":
    sys.exit(main())
