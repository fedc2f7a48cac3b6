"""The wrapper between a cac learner and a Gymnasium environment (cac.gym.runner with every
shipped preset's parts), checked step for step against a second copy of the real environment
driven directly: the learner sees the code of Gymnasium's observation, its reward is the
preset's rate times dt (plus the termination value exactly at a termination), an episode ends
where Gymnasium's does, a time-limit truncation is not a terminal state, and the action mapping
sends the learner's output where the preset says. Also: every shipped preset file validates and
builds against its environment and its learner presets. No learning: a scripted stand-in agent;
about 1 s in all."""

import math

import numpy as np
import pytest

gymnasium = pytest.importorskip("gymnasium")

from cac.gym import commands, parts, preset, runner  # noqa: E402

SHIPPED = preset.shipped()
CLASSIC = ["CartPole-v1", "Acrobot-v1", "MountainCar-v0", "MountainCarContinuous-v0",
           "Pendulum-v1"]
SEED = 7


class ScriptedAgent:
    """Stands in for cac.Agent: outputs a fixed pseudo-random sequence in [-1, 1] and records
    what the runner hands it (the code vectors, the rewards, the end of the episode)."""

    def __init__(self, action_dim, seed):
        self.rng = np.random.default_rng(seed)
        self.action_dim = action_dim
        self.inputs, self.rewards, self.actions, self.ends = [], [], [], []

    def act(self, x, r):
        self.inputs.append(np.array(x, dtype=float))
        self.rewards.append(float(r))
        a = self.rng.uniform(-1.0, 1.0, size=self.action_dim)
        self.actions.append(a)
        return a

    def end_episode(self, x, r, terminal):
        self.ends.append((np.array(x, dtype=float), float(r), terminal))


def test_the_classic_control_table_has_a_preset_each():
    assert set(CLASSIC) <= set(SHIPPED)


@pytest.mark.parametrize("env_id", sorted(SHIPPED))
def test_a_shipped_preset_builds_against_its_environment(env_id):
    path, p = SHIPPED[env_id]
    env = gymnasium.make(env_id)
    code, mapping = preset.build(p, env, path)
    obs, _ = env.reset(seed=SEED)
    x = np.asarray(code.encode(obs))
    assert x.shape == (code.units,) and np.isfinite(x).all()
    # provenance: a tuned preset says on which seeds and with what budget
    if p["provenance"].get("tuned"):
        assert p["provenance"]["seeds"] and p["provenance"]["budget"]
    # every learner section builds a learner of the code's and the action's size
    for algo in [p["learner"]["default"], *p["learner"].get("presets", {})]:
        name, task, sets, _ = preset.learner(p, algo)
        agent = commands.make_agent(name, task, sets, code.units, mapping.action_dim,
                                    float(p["dt"]), SEED)
        a = agent.act(x, 0.0)
        assert len(np.atleast_1d(a)) == mapping.action_dim
    env.close()


@pytest.mark.parametrize("env_id", CLASSIC)
def test_the_runner_follows_gymnasium_step_for_step(env_id):
    path, p = SHIPPED[env_id]
    env, twin = gymnasium.make(env_id), gymnasium.make(env_id)
    code, mapping = preset.build(p, env, path)
    setup = runner.Setup(p, code, mapping)
    agent = ScriptedAgent(mapping.action_dim, SEED)
    ret, length, terminated = runner.episode(env, agent, setup, seed=SEED)

    obs, _ = twin.reset(seed=SEED)
    r = p["reward"]
    total, n = 0.0, 0
    for a in agent.actions:
        # the learner saw the code of the twin's observation
        np.testing.assert_array_equal(agent.inputs[n], np.asarray(code.encode(obs)))
        obs, R, term, trunc, _ = twin.step(mapping.action(a))
        total += float(R)
        n += 1
        expected = float(p["dt"]) * (r.get("offset_per_s", 0.0) + r.get("gain_per_s", 0.0) *
                                     float(R)) + (r.get("on_terminated", 0.0) if term else 0.0)
        got = agent.rewards[n] if n < len(agent.rewards) else agent.ends[0][1]
        assert got == pytest.approx(expected, rel=1e-12, abs=1e-15)
        if term or trunc:
            break
    # the episode ends exactly where Gymnasium's does, with its own return and length
    assert n == length == len(agent.actions) and (term or trunc)
    assert ret == pytest.approx(total, rel=1e-12, abs=1e-12)
    assert terminated == term
    # one end: the final observation's code, terminal only for a termination (a truncation at
    # the time limit bootstraps: the state has a value)
    assert len(agent.ends) == 1
    np.testing.assert_array_equal(agent.ends[0][0], np.asarray(code.encode(obs)))
    assert agent.ends[0][2] is bool(term)
    if not term:
        assert length == gymnasium.spec(env_id).max_episode_steps


def test_a_time_limit_is_a_truncation_not_a_termination():
    # Pendulum-v1 never terminates: every episode is cut at 200 steps, never a terminal state
    path, p = SHIPPED["Pendulum-v1"]
    env = gymnasium.make("Pendulum-v1")
    code, mapping = preset.build(p, env, path)
    agent = ScriptedAgent(1, SEED)
    _, length, terminated = runner.episode(env, agent, runner.Setup(p, code, mapping), seed=SEED)
    assert (length, terminated, agent.ends[0][2]) == (200, False, False)


def test_the_discrete_mapping_splits_the_output_into_equal_bins():
    space = gymnasium.spaces.Discrete(3)
    two = parts.build(parts.ACTIONS, "action", {"kind": "discrete", "actions": [0, 2]}, space, "t")
    # the sign of a: push one way or the other (the bang-bang presets)
    assert [two.action([a]) for a in (-1.0, -1e-9, 0.0, 1e-9, 1.0)] == [0, 0, 2, 2, 2]
    three = parts.build(parts.ACTIONS, "action", {"kind": "discrete"}, space, "t")
    edges = [-1.0, -1 / 3 - 1e-9, -1 / 3 + 1e-9, 1 / 3 - 1e-9, 1 / 3 + 1e-9, 1.0]
    assert [three.action([a]) for a in edges] == [0, 0, 1, 1, 2, 2]


def test_the_continuous_mapping_is_affine_onto_the_box():
    env = gymnasium.make("Pendulum-v1")  # torque in [-2, 2] N m
    m = parts.build(parts.ACTIONS, "action", {"kind": "continuous"}, env.action_space, "t")
    low, high = float(env.action_space.low[0]), float(env.action_space.high[0])
    for a in (-1.0, -0.25, 0.0, 0.5, 1.0):
        u = m.action(np.array([a]))
        assert u.dtype == env.action_space.dtype and env.action_space.contains(u)
        assert float(u[0]) == pytest.approx(low + (a + 1) / 2 * (high - low), rel=1e-6)
    # beyond [-1, 1] the output is clipped onto the box, never outside it
    assert float(m.action(np.array([5.0]))[0]) == high


def test_angles_enter_the_code_as_angles():
    # Pendulum's (cos, sin) pair on a circle: theta and theta + 2 pi give the same code, so a
    # grid over the angle has no seam at +-pi
    path, p = SHIPPED["Pendulum-v1"]
    env = gymnasium.make("Pendulum-v1")
    code, _ = preset.build(p, env, path)
    th, w = math.pi - 1e-6, 0.3
    a = np.asarray(code.encode(np.array([math.cos(th), math.sin(th), w], dtype=np.float32)))
    b = np.asarray(code.encode(np.array([math.cos(-th), math.sin(-th), w], dtype=np.float32)))
    np.testing.assert_allclose(a, b, atol=1e-5)
