#!/usr/bin/python3
"""Speed of the Python module, side by side in one run: cac.CartPoleEnv.step (Bullet and
analytic engines), the vector env on 64 environments, Gymnasium's own CartPole-v1 step when
gymnasium is importable (raw, and both envs through gymnasium.make's wrappers), and a
pure-Python cart-pole step written from the classic equations (Barto, Sutton & Anderson 1983;
explicit Euler, dt 0.02 s) with a step API like Gymnasium's, the anchor where Gymnasium is
absent. The measurements alternate round by round, so every ratio sees the same load.

    PYTHONPATH=build/python[:GYMNASIUM_SRC] /usr/bin/python3 bench/python_bench.py \
        [--rounds 5] [--steps 20000]

Prints a Markdown table (median per step over the rounds, min - max) and the ratios.
"""

import argparse
import math
import statistics
import sys
import time

import numpy as np

import cac

try:
    import gymnasium
except ImportError:
    gymnasium = None

# Episodes that never end, so the loops time steps only: the cart-pole starts at rest upright
# (an equilibrium it stays in under action 0) and success is 10^4 s (10^6 steps at dt 0.01)
# away, far beyond a round's steps and within the task's limit of 10^7 steps per episode. The
# physics costs the same in any state.
ENDLESS = {"init_theta_deg": 0, "init_theta_dot": 0, "init_x_dot": 0, "success_s": 1e4}
VECTOR_ENVS = 64
GYMNASIUM_QUOTED_US = 9.5  # the figure for Gymnasium's CartPole-v1 raw step here
ANCHOR = "pure-Python CartPole-v1-like step, numpy state (anchor)"
FAST_PYTHON = "pure-Python cart-pole step, float state"
GYM_RAW = "Gymnasium CartPole-v1 step (unwrapped)"
GYM_MADE = "Gymnasium CartPole-v1 step through gymnasium.make"
CAC_MADE = "cac/CartPole-v0 step through gymnasium.make, Bullet"


class ClassicCartPole:
    """The cart-pole of 1983 in plain Python: force +-10 N, explicit Euler at 0.02 s, failure
    at 12 degrees or 2.4 m, a float32 numpy observation and the 5-tuple. Written for this
    benchmark. numpy_state=True keeps the state as Gymnasium's CartPole-v1 does (drawn as a
    numpy array at reset, so every step computes on numpy scalars) and checks the action
    against the two discrete actions first, as its step does; False computes on Python floats,
    the quickest a pure-Python step gets."""

    gravity, cart_mass, pole_mass, half_length, force_mag, tau = 9.8, 1.0, 0.1, 0.5, 10.0, 0.02
    theta_limit = 12 * 2 * math.pi / 360
    x_limit = 2.4
    actions = (0, 1)

    def __init__(self, numpy_state):
        self.total_mass = self.cart_mass + self.pole_mass
        self.pole_moment = self.pole_mass * self.half_length
        start = np.random.default_rng(1).uniform(-0.05, 0.05, size=4)
        self.state = start if numpy_state else tuple(float(v) for v in start)
        self.check = numpy_state

    def step(self, action):
        if self.check and action not in self.actions:
            raise ValueError(f"action {action!r} is not 0 or 1")
        x, x_dot, theta, theta_dot = self.state
        force = self.force_mag if action == 1 else -self.force_mag
        c, s = math.cos(theta), math.sin(theta)
        common = (force + self.pole_moment * theta_dot * theta_dot * s) / self.total_mass
        theta_acc = (self.gravity * s - c * common) / (
            self.half_length * (4.0 / 3.0 - self.pole_mass * c * c / self.total_mass)
        )
        x_acc = common - self.pole_moment * theta_acc * c / self.total_mass
        x, x_dot = x + self.tau * x_dot, x_dot + self.tau * x_acc
        theta, theta_dot = theta + self.tau * theta_dot, theta_dot + self.tau * theta_acc
        self.state = (x, x_dot, theta, theta_dot)
        terminated = bool(
            x < -self.x_limit
            or x > self.x_limit
            or theta < -self.theta_limit
            or theta > self.theta_limit
        )
        return np.array(self.state, dtype=np.float32), 1.0, terminated, False, {}


# The machine is shared (load 4-10 on 2 cores): the process's own CPU time is what a step
# costs; wall time is printed beside it.
CLOCK = time.process_time


def per_step_us(step, action, steps):
    t0 = CLOCK()
    for _ in range(steps):
        step(action)
    return (CLOCK() - t0) / steps * 1e6


def measure(steps):
    """One round: microseconds per step of each contender."""
    out = {}
    bullet = cac.CartPoleEnv(engine="bullet", **ENDLESS)
    bullet.reset(seed=1)
    action = np.array([0.0])
    out["CartPoleEnv.step, Bullet"] = per_step_us(bullet.step, action, steps)
    # The same compiled step through its pybind11 binding (CartPoleEnv.step is a CPython
    # fast-call function: python/src/fast_call.h).
    out["CartPoleCore.step (pybind11's dispatch), Bullet"] = per_step_us(
        bullet._core.step, action, steps
    )
    analytic = cac.CartPoleEnv(engine="analytic", **ENDLESS)
    analytic.reset(seed=1)
    out["CartPoleEnv.step, analytic"] = per_step_us(analytic.step, action, steps)
    # Its `terminated` is ignored: its step costs the same in any state.
    for numpy_state, name in ((True, ANCHOR), (False, FAST_PYTHON)):
        classic = ClassicCartPole(numpy_state)
        out[name] = per_step_us(classic.step, 1, steps)
    if gymnasium is not None:
        # Constant push: the pole falls and the episode is over after some steps, but
        # Gymnasium's step computes the same equations in any state (it warns once, silenced).
        gymnasium.logger.min_level = 50
        raw = gymnasium.make("CartPole-v1").unwrapped
        raw.reset(seed=1)
        out[GYM_RAW] = per_step_us(raw.step, 1, steps)
        made = gymnasium.make("CartPole-v1", max_episode_steps=10**9)
        made.reset(seed=1)
        out[GYM_MADE] = per_step_us(made.step, 1, steps)
        ours = gymnasium.make("cac/CartPole-v0", max_episode_steps=10**9, **ENDLESS)
        ours.reset(seed=1)
        out[CAC_MADE] = per_step_us(ours.step, action, steps)
    vec = cac.CartPoleVectorEnv(VECTOR_ENVS, engine="bullet", **ENDLESS)
    vec.reset(seed=1)
    actions = np.zeros((VECTOR_ENVS, 1))
    calls = max(1, steps // VECTOR_ENVS)
    out[f"CartPoleVectorEnv({VECTOR_ENVS}).step per env-step, Bullet"] = (
        per_step_us(vec.step, actions, calls) / VECTOR_ENVS
    )
    return out


START, START_CPU = time.perf_counter(), CLOCK()


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--rounds", type=int, default=5)
    ap.add_argument("--steps", type=int, default=20000)
    a = ap.parse_args()
    rounds = [measure(a.steps) for _ in range(a.rounds)]
    names = list(rounds[0])
    med = {n: statistics.median(r[n] for r in rounds) for n in names}
    print(f"Python module, {a.rounds} alternating rounds of {a.steps} steps, CPU time per step "
          f"(load {open('/proc/loadavg').read().split()[0]}):\n")
    print("| what | per step, median (min - max) |")
    print("|---|---|")
    for n in names:
        lo, hi = min(r[n] for r in rounds), max(r[n] for r in rounds)
        print(f"| {n} | {med[n]:.3f} µs ({lo:.3f} - {hi:.3f}) |")
    ours = med["CartPoleEnv.step, Bullet"]
    vec_us = med[f"CartPoleVectorEnv({VECTOR_ENVS}).step per env-step, Bullet"]
    # Ratios per round (the same load), then their median.
    def ratio(num, den):
        return statistics.median(r[num] / r[den] for r in rounds)

    print("\n| ratio | value | target |")
    print("|---|---|---|")
    print(f"| pure-Python CartPole-v1-like step (anchor) / CartPoleEnv.step (Bullet) | "
          f"{ratio(ANCHOR, 'CartPoleEnv.step, Bullet'):.2f}x | >= 4x (against Gymnasium) |")
    print(f"| pure-Python step on floats / CartPoleEnv.step (Bullet) | "
          f"{ratio(FAST_PYTHON, 'CartPoleEnv.step, Bullet'):.2f}x | — |")
    if gymnasium is not None:
        print(f"| Gymnasium {gymnasium.__version__} CartPole-v1 step / CartPoleEnv.step (Bullet) | "
              f"{ratio(GYM_RAW, 'CartPoleEnv.step, Bullet'):.2f}x | >= 4x |")
        print(f"| the same, analytic engine | "
              f"{ratio(GYM_RAW, 'CartPoleEnv.step, analytic'):.2f}x | — |")
        print(f"| both through gymnasium.make: CartPole-v1 / cac/CartPole-v0 | "
              f"{ratio(GYM_MADE, CAC_MADE):.2f}x | — |")
    print(f"| Gymnasium's quoted {GYMNASIUM_QUOTED_US} µs (not re-measured) / CartPoleEnv.step "
          f"(Bullet) | {GYMNASIUM_QUOTED_US / ours:.2f}x | >= 4x |")
    print(f"| CartPoleEnv.step (Bullet) | {ours:.3f} µs | <= 2 µs |")
    print(f"| CartPoleVectorEnv({VECTOR_ENVS}), Bullet | {1.0 / vec_us:.3f} M env-steps/s | "
          f">= 1 M env-steps/s |")
    wrapped = ratio("CartPoleEnv.step, Bullet", "CartPoleCore.step (pybind11's dispatch), Bullet")
    print(f"| CartPoleEnv.step (fast call) / CartPoleCore.step (pybind11), Bullet | "
          f"{wrapped:.2f}x | — |")
    print(f"\nWall clock over the whole run: {time.perf_counter() - START:.1f} s for "
          f"{CLOCK() - START_CPU:.1f} s of this process's CPU time.")
    return 0


if __name__ == "__main__":
    sys.exit(main())
