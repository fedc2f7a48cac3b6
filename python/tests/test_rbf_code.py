"""cac.RbfCode (python/src/rbf_binding.cpp over core/rbf_code): the layout it builds, the closed
forms of the normalized Gaussian network (sums to 1, periodic, equal to g_u / Σ g unit by unit),
and the same code as the swing-up task's own observation (observation = rbf), bit for bit."""

import math

import numpy as np
import pytest

import cac

TWO_PI = 2.0 * math.pi
# The swing-up's grid (presets/tasks/swingup.json and the task.rbf defaults): x 3 over ±2.4 m,
# x_dot 3 over ±3 m/s, theta 12 on the circle from upright, theta_dot 7 over ±8 rad/s.
SWINGUP = ([3, 3, 12, 7], [(-2.4, 2.4), (-3.0, 3.0), (0.0, TWO_PI), (-8.0, 8.0)], [2])


def pendulum_code():
    return cac.RbfCode([12, 7], [(0.0, TWO_PI), (-8.0, 8.0)], periodic=[0])


def normalized_network(code, x):
    """g_u / Σ_v g_v over the product units, first axis fastest, straight from the definition."""
    per_axis = []
    for c, w, p, v in zip(code.centres, code.widths, code.periods, x):
        d = v - c
        if p > 0:
            d = np.remainder(d + p / 2, p) - p / 2
        per_axis.append(np.exp(-(d**2) / (2 * w**2)))
    g = per_axis[0]
    for a in per_axis[1:]:
        g = np.outer(a, g).ravel()  # the new axis varies slower
    return g / g.sum()


def test_layout_lines_and_circles():
    code = pendulum_code()
    assert (code.dims, code.units) == (2, 84)
    np.testing.assert_array_equal(code.centres[0], np.arange(12) * (TWO_PI / 12))
    np.testing.assert_array_equal(code.centres[1], -8.0 + np.arange(7) * (16.0 / 6))
    np.testing.assert_array_equal(code.widths, [TWO_PI / 12, 16.0 / 6])
    np.testing.assert_array_equal(code.periods, [TWO_PI, 0.0])
    assert code.centres[1][-1] == pytest.approx(8.0, abs=1e-15)


def test_sums_to_one_and_is_non_negative():
    code = cac.RbfCode(*SWINGUP)
    rng = np.random.default_rng(1)
    for _ in range(200):
        x = rng.uniform([-4, -5, -10, -12], [4, 5, 10, 12])
        b = code.encode(x)
        assert b.shape == (756,)
        assert b.min() >= 0
        assert b.sum() == pytest.approx(1.0, abs=1e-12)


def test_equals_the_normalized_network_unit_by_unit():
    code = cac.RbfCode([5, 4, 6], [(-1.0, 2.0), (0.0, TWO_PI), (-3.0, 3.0)], periodic=[1])
    rng = np.random.default_rng(2)
    for _ in range(100):
        x = rng.uniform([-2, -7, -4], [3, 7, 4])
        np.testing.assert_allclose(code.encode(x), normalized_network(code, x), rtol=0, atol=1e-13)


def test_periodic_on_the_circle_and_not_on_the_line():
    code = pendulum_code()
    for theta in (-3.0, -0.4, 0.0, 1.0, 3.1):
        for k in (-2, -1, 1, 3):
            shifted = code.encode((theta + k * TWO_PI, 2.0))
            np.testing.assert_allclose(shifted, code.encode((theta, 2.0)), rtol=0, atol=1e-12)
    # theta_dot is a line: 16 rad/s further is another code
    assert not np.allclose(code.encode((0.0, -8.0)), code.encode((0.0, 8.0)))


def test_a_centre_is_its_unit_peak_and_far_outside_goes_to_the_nearest_unit():
    code = pendulum_code()
    at_top = code.encode((0.0, 0.0)).reshape(7, 12)  # rows: theta_dot, columns: theta
    assert np.unravel_index(at_top.argmax(), at_top.shape) == (3, 0)  # upright at rest is a centre
    far = code.encode((0.0, 1e3)).reshape(7, 12)
    assert far[6].sum() == pytest.approx(1.0, abs=1e-12)  # all of it on the last theta_dot row


def test_a_batch_is_its_rows():
    code = pendulum_code()
    xs = np.random.default_rng(3).uniform([-4, -9], [4, 9], size=(17, 2))
    batch = code.encode(xs)
    assert batch.shape == (17, 84)
    for x, row in zip(xs, batch):
        np.testing.assert_array_equal(row, code.encode(x))


def test_equals_the_swingup_tasks_observation_bit_for_bit():
    """The swing-up environment's rbf observation of a state is the code of (x, x_dot, theta
    wrapped into [-pi, pi], theta_dot): the layout above is the task's."""
    code = cac.RbfCode(*SWINGUP)
    env = cac.CartPoleEnv(task="swingup", engine="analytic")
    rng = np.random.default_rng(4)
    for _ in range(50):
        state = rng.uniform([-2.0, -2.5, -math.pi, -7.0], [2.0, 2.5, math.pi, 7.0])
        obs, _ = env.reset(seed=5, options={"state": tuple(state)})
        np.testing.assert_array_equal(obs, code.encode(state))


LINE, CIRCLE = (-8.0, 8.0), (0.0, TWO_PI)


@pytest.mark.parametrize(
    "args, message",
    [
        (([1, 7], [CIRCLE, LINE], [0]),
         "centres[0]: must be an integer >= 3 on a periodic axis, got 1"),
        (([12, 1], [CIRCLE, LINE], [0]),
         "centres[1]: must be an integer >= 2 on a line axis, got 1"),
        (([12, 7], [CIRCLE], [0]), "ranges: expected 2 (low, high) pairs, one per axis, got 1"),
        (([12, 7], [CIRCLE, (8.0, -8.0)], [0]),
         "ranges[1]: (8, -8) must be finite with low < high"),
        (([12, 7], [(0.0, math.inf), LINE], [0]),
         "ranges[0]: (0, inf) must be finite with low < high"),
        (([12, 7], [CIRCLE, LINE], [2]), "periodic: axis 2 is not in [0, 2)"),
        (([], [], []), "centres: needs at least one axis"),
        (([1000, 1000, 2], [(0, 1)] * 3, []), "centres: the grid has more than 1000000 units"),
    ],
)
def test_bad_layouts_name_the_argument(args, message):
    with pytest.raises(ValueError) as e:
        cac.RbfCode(*args)
    assert str(e.value) == message


def test_bad_inputs_name_the_input():
    code = pendulum_code()
    with pytest.raises(ValueError, match=r"^x: expected 2 number\(s\), got 3$"):
        code.encode((0.0, 1.0, 2.0))
    with pytest.raises(ValueError, match=r"^x: nan is not a finite number$"):
        code.encode((math.nan, 1.0))
    with pytest.raises(ValueError, match=r"^x: inf is not a finite number$"):
        code.encode(np.array([[0.0, 1.0], [math.inf, 0.0]]))
