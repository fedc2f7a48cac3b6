"""cac against the real Gymnasium (extracted from ../shared/third_party at test time by the
python.gymnasium CTest): the registry, check_env through gymnasium.make, the wrappers, the
vector envs (sync, async with the spawn context, make_vec's native vector env) and Gymnasium's
own CartPole-v1 trajectories against cac/CartPole-v0's physics with matching settings."""

import copy
import pickle
import warnings

import numpy as np
import pytest

gymnasium = pytest.importorskip("gymnasium")
import cac  # noqa: E402  (after gymnasium: import cac registers the ids)
from gymnasium.utils.env_checker import check_env  # noqa: E402

IDS = list(cac.registration.ENVS)
# check_env's one remaining warning, explained in docs/python.md: the velocities have no bound
# the task could declare (Gymnasium's CartPole-v1 draws the same warning for the same reason).
EXPLAINED = ("A Box observation space minimum value is -infinity",
             "A Box observation space maximum value is infinity")
# The settings under which cac's cart-pole is Gymnasium's CartPole-v1: the exact equations with
# Gymnasium's explicit Euler step, a +-10 N force, 12 degrees and a fixed +-2.4 m track, no noise.
GYM_MATCH = dict(engine="analytic", integrator="euler", actuation="force", f_max=10.0,
                 fail_theta_deg=12.0, track="absolute", fail_x=2.4, obs_noise_std=0.0)


def test_every_task_has_an_id_with_its_episode_length():
    for env_id, kwargs in cac.registration.ENVS.items():
        spec = gymnasium.spec(env_id)
        assert spec.kwargs == kwargs
        core = cac.CartPoleEnv(**kwargs)
        assert spec.max_episode_steps == core.success_steps
    # more than 10 s at dt 0.01: a success on step 1001
    assert gymnasium.spec("cac/CartPole-v0").max_episode_steps == 1001


def test_registering_twice_changes_nothing():
    before = {i: gymnasium.spec(i) for i in IDS}
    cac.registration.register_envs()
    assert {i: gymnasium.spec(i) for i in IDS} == before


CHECKED = [(i, {}) for i in IDS] + [("cac/CartPoleBSA1983-v0", {"observation": "boxes"})]


@pytest.mark.parametrize("env_id,kwargs", CHECKED)
def test_check_env_through_make_warns_only_of_the_unbounded_velocities(env_id, kwargs):
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        env = gymnasium.make(env_id, **kwargs)  # PassiveEnvChecker watches the first calls
        env.reset(seed=1)
        env.step(env.action_space.sample())
        check_env(env.unwrapped)
    messages = [str(w.message) for w in caught]
    unexplained = [m for m in messages if not any(e in m for e in EXPLAINED)]
    assert unexplained == []
    if kwargs or env_id == "cac/CartPoleSwingUp-v0":  # box and grid codes: bounded everywhere
        assert messages == []
    else:
        assert messages


def test_module_prefixed_id_imports_cac():
    env = gymnasium.make("cac:cac/CartPole-v0")
    assert isinstance(env.unwrapped, cac.CartPoleEnv)


def test_wrappers_time_limit_statistics_normalization():
    env = gymnasium.make("cac/CartPole-v0", dt=0.02, max_episode_steps=50)
    env = gymnasium.wrappers.RecordEpisodeStatistics(env)
    env = gymnasium.wrappers.NormalizeObservation(env)
    obs, _ = env.reset(seed=1)
    lengths = []
    for _ in range(400):
        obs, _, terminated, truncated, info = env.step(np.array([0.0]))
        assert np.all(np.isfinite(obs))
        if terminated or truncated:
            lengths.append(int(info["episode"]["l"]))
            assert info["episode"]["l"] <= 50
            env.reset()
    assert lengths and max(lengths) <= 50


def test_make_under_timelimit_truncates_with_the_task():
    # The task's own success and TimeLimit fall on the same step (max_episode_steps).
    env = gymnasium.make("cac/CartPole-v0")
    env.reset(seed=2, options={"state": (0.0, 0.0, 0.0, 0.0)})  # upright at rest: never falls
    steps, truncated = 0, False
    while not truncated:
        _, _, terminated, truncated, _ = env.step(np.array([0.0]))
        steps += 1
        assert not terminated
    assert steps == env.spec.max_episode_steps == env.unwrapped.success_steps


def test_sync_vector_env_matches_the_single_envs():
    fns = [lambda: gymnasium.make("cac/CartPole-v0") for _ in range(3)]
    vec = gymnasium.vector.SyncVectorEnv(fns)
    obs, _ = vec.reset(seed=10)
    singles = [gymnasium.make("cac/CartPole-v0") for _ in range(3)]
    ref = np.array([s.reset(seed=10 + i)[0] for i, s in enumerate(singles)])
    np.testing.assert_array_equal(obs, ref)
    for _ in range(20):
        obs, *_ = vec.step(np.zeros((3, 1)))
    vec.close()


def make_cartpole():
    return gymnasium.make("cac/CartPole-v0", dt=0.02)


def test_async_vector_env_with_the_spawn_context():
    vec = gymnasium.vector.AsyncVectorEnv([make_cartpole] * 2, context="spawn")
    try:
        obs, _ = vec.reset(seed=4)
        ref = np.array([make_cartpole().reset(seed=4 + i)[0] for i in range(2)])
        np.testing.assert_array_equal(obs, ref)
        for _ in range(10):
            obs, rewards, terminated, truncated, _ = vec.step(np.zeros((2, 1)))
        assert obs.shape == (2, 2)
    finally:
        vec.close()


def test_make_vec_gives_the_native_vector_env():
    vec = gymnasium.make_vec("cac/CartPole-v0", num_envs=64, vectorization_mode="vector_entry_point")
    assert isinstance(vec.unwrapped, cac.CartPoleVectorEnv)
    assert vec.num_envs == 64
    assert vec.unwrapped.dt == 0.01
    obs, _ = vec.reset(seed=3)
    single = cac.CartPoleEnv()
    np.testing.assert_array_equal(obs[5], single.reset(seed=8)[0])
    obs, *_ = vec.step(np.zeros((64, 1)))
    assert obs.shape == (64, 2)
    vec.close()
    # make_vec's keyword arguments reach the native env: its threads and buffer switch
    vec = gymnasium.make_vec("cac/CartPole-v0", num_envs=128, vectorization_mode="vector_entry_point",
                             threads=2, copy=False)
    first, _ = vec.reset(seed=3)
    assert vec.unwrapped._core.threads == 2 and vec.step(np.zeros(128))[0] is first


def test_pickled_made_env_continues_bit_for_bit():
    env = gymnasium.make("cac/CartPole-v0")
    env.reset(seed=6)
    for _ in range(10):
        env.step(np.array([0.2]))
    clone = pickle.loads(pickle.dumps(env))
    twin = copy.deepcopy(env)
    for _ in range(100):
        a = env.step(np.array([-0.1]))[0]
        np.testing.assert_array_equal(clone.step(np.array([-0.1]))[0], a)
        np.testing.assert_array_equal(twin.step(np.array([-0.1]))[0], a)


def test_gymnasium_cartpole_v1_trajectories_match():
    """Gymnasium's CartPole-v1 and cac's cart-pole under GYM_MATCH, from Gymnasium's start
    states and under the same random bang-bang actions: the same states to 1e-12 and the same
    failing step."""
    ours = gymnasium.make("cac/CartPole-v0", dt=0.02, max_episode_steps=500, **GYM_MATCH)
    theirs = gymnasium.make("CartPole-v1")
    rng = np.random.default_rng(2024)
    compared = 0
    for seed in range(10):
        theirs.reset(seed=seed)
        start = tuple(theirs.unwrapped.state)
        ours.reset(seed=seed, options={"state": start})
        while True:
            a = int(rng.integers(2))
            _, _, t_gym, tr_gym, _ = theirs.step(a)
            _, _, t_cac, tr_cac, _ = ours.step(np.array([2.0 * a - 1.0]))
            np.testing.assert_allclose(ours.unwrapped.state, theirs.unwrapped.state, rtol=1e-12,
                                       atol=1e-12)
            assert (t_cac, tr_cac) == (t_gym, tr_gym)
            compared += 1
            if t_gym or tr_gym:
                break
    assert compared > 100


def test_gymnasium_example_beats_a_random_policy(tmp_path):
    """examples/gymnasium_cartpole.py, short: 200 episodes of the default learner on
    Gymnasium's CartPole-v1 must end at least 3x longer than the random policy's episodes
    (its exit code says so)."""
    import os
    import pathlib
    import subprocess
    import sys

    example = pathlib.Path(__file__).resolve().parents[3] / "examples" / "gymnasium_cartpole.py"
    p = subprocess.run([sys.executable, str(example), "--episodes", "200", "--seed", "1",
                        "--beat", "3"], capture_output=True, text=True, env=dict(os.environ),
                       cwd=tmp_path)
    assert p.returncode == 0, p.stdout + p.stderr
    assert "random" in p.stdout
