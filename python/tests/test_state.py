"""CartPoleEnv snapshots (get_state/set_state, pickle, deepcopy) restore the future bit for bit;
observation bounds hold on every task; cac.train's log has epochs.csv's columns; a diverging
learner raises at the step, naming what diverged."""

import copy
import json
import pickle

import numpy as np
import pytest

import cac

STEPS = 1000


def rollout(env, n, seed_base=1000):
    """n steps of a fixed action sequence (a slow sine), resetting (with a seed derived from the
    step) when an episode ends; every observation, reward and flag in one float array."""
    rows = []
    for i in range(n):
        obs, reward, terminated, truncated, _ = env.step([np.sin(0.05 * i)])
        rows.append(np.concatenate([obs, [reward, terminated, truncated]]))
        if terminated or truncated:
            env.reset(seed=None if i % 2 else seed_base + i)
    return np.array(rows)


@pytest.mark.parametrize("engine", ["bullet", "analytic"])
def test_set_state_replays_the_next_thousand_steps_bit_for_bit(engine):
    env = cac.CartPoleEnv(engine=engine)
    env.reset(seed=3)
    rollout(env, 50)  # mid-episode, with the noise generator well into its stream
    snap = env.get_state()
    first = rollout(env, STEPS)
    env.set_state(snap)
    second = rollout(env, STEPS)
    np.testing.assert_array_equal(first, second)  # exact: same bits, not close
    other = cac.CartPoleEnv(engine=engine)
    other.set_state(snap)
    np.testing.assert_array_equal(rollout(other, STEPS), first)


def test_pickle_and_deepcopy_continue_as_the_original():
    env = cac.CartPoleEnv(task="long", dt=0.02)
    env.reset(seed=5)
    rollout(env, 30)
    clones = [pickle.loads(pickle.dumps(env)), copy.deepcopy(env)]
    episode, steps = env.episode, env.steps
    expected = rollout(env, STEPS)
    for clone in clones:
        assert (clone.task, clone.dt, clone.episode, clone.steps) == ("long", 0.02, episode, steps)
        np.testing.assert_array_equal(rollout(clone, STEPS), expected)


def test_set_state_of_another_shape_is_a_value_error():
    snap = cac.CartPoleEnv(task="long").get_state()
    with pytest.raises(ValueError, match="state: observation"):
        cac.CartPoleEnv().set_state(snap)
    bad = dict(snap)
    del bad["rng"]
    with pytest.raises(ValueError, match="missing key 'rng'"):
        cac.CartPoleEnv(task="long").set_state(bad)


@pytest.mark.parametrize("task,params", [
    ("paper2014", {}), ("bsa1983", {}), ("bsa1983", {"observation": "boxes"}), ("swingup", {}),
    ("long", {}), ("long", {"observation": "trig"})])
def test_observations_stay_within_the_declared_bounds(task, params):
    env = cac.CartPoleEnv(task=task, dt=0.02, **params)
    space = env.observation_space
    assert space.shape == (env._core.observation_dim,)
    rng = np.random.default_rng(7)
    obs, _ = env.reset(seed=11)
    for i in range(3000):
        assert np.all(obs >= space.low) and np.all(obs <= space.high), (task, i, obs)
        obs, _, terminated, truncated, _ = env.step([rng.uniform(-1, 1)])
        if terminated or truncated:
            assert np.all(obs >= space.low) and np.all(obs <= space.high), (task, i, obs)
            obs, _ = env.reset()


def test_only_velocities_are_unbounded_on_the_paper_task():
    env = cac.CartPoleEnv(task="long")  # (x, x_dot, theta, theta_dot)
    finite = np.isfinite(env.observation_space.high)
    np.testing.assert_array_equal(finite, [True, False, True, False])
    boxes = cac.CartPoleEnv(task="bsa1983", observation="boxes")
    assert np.all(boxes.observation_space.low == 0.0) and np.all(boxes.observation_space.high == 1.0)


def test_train_log_has_the_columns_of_epochs_csv(tmp_path, run_cac):
    out = tmp_path / "t"
    run_cac("train", "--algo", "cac-rbf-ct", "--seed", 2, "--max-epochs", 20, "--quiet",
            "--out", out)
    lines = (out / "epochs.csv").read_text().strip().splitlines()
    header = lines[0].split(",")
    log = cac.train(algo="cac-rbf-ct", seed=2, max_epochs=20)["log"]
    assert set(header) <= set(log)
    rows = [line.split(",") for line in lines[1:]]
    for k, name in enumerate(header):
        col = [r[k] for r in rows]
        if name in ("outcome", "failure"):
            assert list(log[name]) == col
        else:
            np.testing.assert_allclose(log[name], np.array(col, dtype=float), rtol=1e-9)


def test_a_diverging_learner_raises_at_the_step_naming_the_value(tmp_path):
    agent = cac.Agent("cac", obs_dim=2, dt=0.01, seed=1)
    path = tmp_path / "agent.json"
    agent.save(str(path))
    doc = json.loads(path.read_text())

    def blow_up(node):  # every weight of the learner 1e300: V(x) overflows any return
        if isinstance(node, dict):
            return {k: blow_up(v) for k, v in node.items()}
        if isinstance(node, list):
            return [blow_up(v) for v in node]
        return 1e300 if isinstance(node, float) and node != 0.0 else node

    doc["state"] = blow_up(doc["state"])
    path.write_text(json.dumps(doc))
    broken = cac.load_agent(str(path))
    with pytest.raises(RuntimeError, match=r"learner diverged at episode 1, step 1: (value|non-finite)"):
        broken.act([0.1, 0.1], 0.0)
