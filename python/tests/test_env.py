"""The Env contract of cac.CartPoleEnv: reset/step shapes and dtypes, terminated against
truncated, reset after an episode ends, the spaces, and Gymnasium's own checker if present."""

import numpy as np
import pytest

import cac


def run_episode(env, policy):
    """Steps until the episode ends; returns (steps, terminated, truncated, last reward)."""
    obs, _ = env.reset(seed=3)
    n = 0
    while True:
        obs, reward, terminated, truncated, info = env.step(policy(obs))
        n += 1
        if terminated or truncated:
            return n, terminated, truncated, reward


def test_reset_and_step_shapes_and_dtypes():
    env = cac.CartPoleEnv()
    obs, info = env.reset(seed=1)
    assert isinstance(obs, np.ndarray) and obs.dtype == np.float64
    assert obs.shape == env.observation_space.shape == (2,)
    assert isinstance(info, dict) and info["episode"] == 1
    assert env.observation_space.contains(obs)
    out = env.step(np.array([0.5]))
    assert len(out) == 5
    obs2, reward, terminated, truncated, info = out
    assert obs2.shape == (2,) and obs2.dtype == np.float64
    assert isinstance(reward, float)
    assert isinstance(terminated, bool) and isinstance(truncated, bool)
    assert isinstance(info, dict)
    assert env.action_space.shape == (1,)
    assert env.action_space.contains(env.action_space.sample())
    # The same step accepts a float, a list and float32 arrays.
    for a in (0.1, [0.1], np.array([0.1], dtype=np.float32)):
        env.step(a)


def test_observe_cart_and_boxes_change_the_observation_space():
    assert cac.CartPoleEnv(observe_cart=True).observation_space.shape == (4,)
    boxes = cac.CartPoleEnv(observation="boxes")
    obs, _ = boxes.reset(seed=1)
    assert obs.shape == boxes.observation_space.shape and obs.sum() == 1.0
    assert np.all(boxes.observation_space.low == 0) and np.all(boxes.observation_space.high == 1)


def test_a_fall_terminates_with_the_failure_reward():
    env = cac.CartPoleEnv()
    n, terminated, truncated, reward = run_episode(env, lambda obs: [1.0])
    assert terminated and not truncated
    assert reward == -1.0  # reward_fail of the paper's protocol
    assert n < env.success_steps


def test_balancing_long_enough_truncates_as_a_success():
    # A proportional-derivative controller on the angle (the action pushes the cart's
    # acceleration) holds the pole; the task then truncates after success_s = 10 s.
    env = cac.CartPoleEnv(success_s=1.0)
    n, terminated, truncated, reward = run_episode(env, lambda o: [np.clip(3 * o[0] + o[1], -1, 1)])
    assert truncated and not terminated
    assert n == env.success_steps == 101  # the first step count beyond 1 s at dt = 0.01
    assert reward == 0.0


def test_reset_after_the_end_starts_a_new_episode_and_step_after_the_end_raises():
    env = cac.CartPoleEnv()
    run_episode(env, lambda obs: [1.0])
    with pytest.raises(RuntimeError, match="after the episode ended"):
        env.step([0.0])
    obs, info = env.reset()
    assert info["episode"] == 2 and env.steps == 0
    env.step([0.0])
    assert env.steps == 1


def test_reset_from_a_given_state():
    env = cac.CartPoleEnv(obs_noise_std=0.0)
    obs, info = env.reset(seed=1, options={"state": [0.1, 0.0, 0.15, -0.3]})
    np.testing.assert_array_equal(info["state"], [0.1, 0.0, 0.15, -0.3])
    np.testing.assert_allclose(obs, [0.15 / 0.3, -0.3 / 1.5])  # theta/theta_scale, ...


def test_metadata_and_render_without_a_mode():
    env = cac.CartPoleEnv(dt=0.02)
    assert "rgb_array" in env.metadata["render_modes"]
    assert env.metadata["render_fps"] == pytest.approx(50.0)
    assert env.render() is None
    env.close()


def test_every_task_preset_builds():
    names = cac.task_names()
    assert "paper2014" in names
    for name in names:
        env = cac.CartPoleEnv(task=name)
        obs, _ = env.reset(seed=1)
        env.step([0.0])


def test_gymnasium_env_checker():
    gymnasium = pytest.importorskip("gymnasium")
    from gymnasium.utils.env_checker import check_env

    env = cac.CartPoleEnv()
    assert isinstance(env, gymnasium.Env)
    check_env(env, skip_render_check=True)


def test_swingup_upright_quadratic_features_have_their_bounds():
    """With the gated linear and quadratic upright features on (771 inputs: 756 grid units, 4
    linear, 11 quadratic) the space builds; the gate is in [0, 1], a square g q_i^2 is >= 0 and
    bounded by q_max_i^2 (|g q_i| <= q_max_i, the linear feature's bound), a product g q_i q_j by
    q_max_i q_max_j; every observation along a random run is inside the space."""
    env = cac.CartPoleEnv(task="swingup", engine="analytic", **{"rbf.upright_linear": True,
                                                                "rbf.upright_quadratic": True})
    space = env.observation_space
    assert space.shape == (771,)
    low, high = space.low, space.high
    linear_high = high[756:760]
    quad_low, quad_high = low[760:], high[760:]
    assert (quad_low[0], quad_high[0]) == (0.0, 1.0)
    k = 1
    for i in range(4):
        for j in range(i, 4):
            assert quad_high[k] == linear_high[i] * linear_high[j]
            assert quad_low[k] == (0.0 if i == j else -quad_high[k])
            k += 1
    assert k == 11
    rng = np.random.default_rng(5)
    obs, _ = env.reset(seed=2, options={"state": (0.3, -0.5, 0.2, 1.5)})  # near upright
    for _ in range(300):
        assert space.contains(obs)
        obs, _, terminated, truncated, _ = env.step([rng.uniform(-1.0, 1.0)])
        if terminated or truncated:
            obs, _ = env.reset()


def test_step_is_the_compiled_function_with_the_bindings_behaviour():
    """CartPoleEnv.step is the compiled step() called directly: by position or by name, the
    binding's results and errors, other arguments refused as a Python function refuses them; a
    pickled or copied env gets its own; a subclass's step() stays its own."""
    import copy
    import pickle

    env, ref = cac.CartPoleEnv(engine="analytic"), cac.CartPoleEnv(engine="analytic")
    env.reset(seed=4)
    ref.reset(seed=4)
    for k in range(20):
        a = 0.3 * (-1) ** k
        got = env.step(a) if k % 2 else env.step(action=a)
        want = ref._core.step(a)
        np.testing.assert_array_equal(got[0], want[0])
        assert got[1:] == want[1:]
    for args, kwargs in [((), {}), ((0.0, 1), {}), ((), {"a": 0.0})]:
        with pytest.raises(TypeError, match=r"^step\(\) takes exactly one argument \(action\)"):
            env.step(*args, **kwargs)
    with pytest.raises(ValueError, match="^action: nan is not a finite number"):
        env.step(float("nan"))
    for twin in (pickle.loads(pickle.dumps(env)), copy.deepcopy(env)):
        np.testing.assert_array_equal(twin.step(0.1)[0], copy.deepcopy(env).step(0.1)[0])
        twin.step(0.2)
        assert twin.steps == env.steps + 2

    class Counted(cac.CartPoleEnv):
        def step(self, action):
            self.calls = getattr(self, "calls", 0) + 1
            return super().step(action)

    mine = Counted()
    mine.reset(seed=1)
    mine.step(0.0)
    assert mine.calls == 1
