"""cac.CartPoleVectorEnv(precision="fast"): the analytic engine's Euler integrators in one SIMD
loop. Against the exact vector env (each environment bit for bit a CartPoleEnv): within the
rounding bound of one step, far below the integrator's own error over whole trajectories; the
same episode starts bit for bit; every kernel (generic, AVX2, AVX-512) bit for bit alike;
independent of the thread count; the same seed, the same results; refused where it has no
loop."""

import math

import numpy as np
import pytest

import cac
from cac import _cac

# Gymnasium CartPole-v1's task (explicit Euler at 0.02 s, a force, 12 degrees, a fixed track).
GYM = dict(task="paper2014", dt=0.02, integrator="euler", actuation="force", f_max=10.0,
           fail_theta_deg=12.0, track="absolute", fail_x=2.4, obs_noise_std=0.0,
           observe_cart=True, init_theta_deg=math.degrees(0.05), init_x=0.05, init_x_dot=0.05,
           init_theta_dot=0.05, success_steps=500)


def core(n, simd="auto", precision="fast", threads=1, copy=True, **params):
    params = dict(dict(engine="analytic"), **params)
    task, dt = params.pop("task", "paper2014"), params.pop("dt", None)
    return _cac.CartPoleVectorCore(n, task, dt, params.pop("engine"), threads, copy, precision,
                                   simd, **params)


def runs(simd):
    try:
        core(1, simd=simd)
        return True
    except ValueError:
        return False


KERNELS = [k for k in ("generic", "avx2", "avx512") if runs(k)]


def run(env, steps, seed=3, n=None):
    """Observations, rewards and flags of `steps` steps under seeded random actions in [-1.2,
    1.2] (beyond +-1: clamped)."""
    n = n or env.num_envs
    rng = np.random.default_rng(seed)
    out = [env.reset(seed=seed)]
    for _ in range(steps):
        out.append(env.step(rng.uniform(-1.2, 1.2, size=n))[:4])
    return out


def test_the_fast_env_reports_its_kernel_and_the_exact_one_none():
    assert cac.CartPoleVectorEnv(2, engine="analytic").simd is None
    fast = cac.CartPoleVectorEnv(2, engine="analytic", precision="fast")
    assert fast.precision == "fast" and fast.simd == KERNELS[-1]
    assert cac.CartPoleVectorEnv(2, engine="analytic").precision == "exact"
    assert cac.vector.make_vector_env(2, engine="analytic", precision="fast").precision == "fast"


# One step from the same states (a reset gives both the same start, bit for bit; wide start
# ranges make the starts varied): the exact step's value within 64 unit roundoffs of the
# magnitudes involved (tests/sim/fast_cartpole_test.cpp proves that state by state), one more
# for the observation's reciprocal scales: 128 eps (1 + |obs|) bounds it in scaled units.
WIDE = dict(init_theta_deg=10.0, init_x=2.0, init_x_dot=2.0, init_theta_dot=2.0)


@pytest.mark.parametrize("simd", KERNELS)
@pytest.mark.parametrize("params", [
    dict(GYM, **WIDE),
    dict(WIDE, obs_noise_std=0.0),  # paper2014: semi-implicit, acceleration, relative track
    dict(GYM, integrator="semi-implicit", **WIDE, **{"physics.cart_friction": 0.3,
                                                      "physics.pole_friction": 0.02}),
    dict(task="swingup", observation="scaled", observe_cart=True, integrator="euler"),
    # The cos-theta reward of an angle within rounding of the exact one; paper2014's noise.
    dict(task="swingup", observation="scaled", observe_cart=True, integrator="semi-implicit"),
    dict(WIDE),
    dict(GYM, substeps=4, **WIDE),
])
def test_one_step_is_the_exact_step_within_rounding(simd, params):
    n = 2000
    exact, fast = core(n, precision="exact", **params), core(n, simd=simd, **params)
    rng = np.random.default_rng(11)
    for seed in range(5):
        np.testing.assert_array_equal(exact.reset(seed * n), fast.reset(seed * n))
        a = rng.uniform(-1.2, 1.2, size=n)
        e, f = exact.step(a), fast.step(a)
        bound = 128 * 2.0**-53 * (1.0 + np.abs(e[0]))
        assert np.all(np.abs(f[0] - e[0]) <= bound), np.max(np.abs(f[0] - e[0]) / bound)
        assert np.all(np.abs(f[1] - e[1]) <= 128 * 2.0**-53 * (1.0 + np.abs(e[1])))
        np.testing.assert_array_equal(e[2], f[2])
        np.testing.assert_array_equal(e[3], f[3])


def same(a, b):
    for x, y in zip(a, b):
        for u, v in zip(x if isinstance(x, tuple) else (x,), y if isinstance(y, tuple) else (y,)):
            np.testing.assert_array_equal(u, v)


# Far angles too (a free pole started beyond fast::kSinCosMaxArg: libm's sines in the block).
FREE_FAR = dict(task="swingup", observation="scaled", observe_cart=True, integrator="euler",
                init_theta_mean_deg=1e9)


@pytest.mark.parametrize("simd", KERNELS[1:])
@pytest.mark.parametrize("params", [GYM, dict(WIDE, substeps=3), FREE_FAR])
def test_every_kernel_gives_the_generic_kernels_bits(simd, params):
    # All fuse the same multiply-adds (the generic kernel through libm's fma, rounded once as the
    # instruction is), so the vector code does the scalar code's IEEE operations. 1,500
    # environments: two of the step's blocks of 1,024, the second partial, ending 4 lanes into
    # a vector of 8.
    same(run(core(1500, simd="generic", **params), 200), run(core(1500, simd=simd, **params), 200))


def test_the_same_seed_gives_the_same_results():
    same(run(core(700, **GYM), 120, seed=4), run(core(700, **GYM), 120, seed=4))


def test_results_do_not_depend_on_the_thread_count():
    # 9,000 environments: three chunks of more than the 4,096 a thread takes at least.
    same(run(core(9000, **GYM), 40), run(core(9000, threads=3, **GYM), 40))


def test_over_whole_episodes_the_deviation_is_far_below_the_integrators_own_error():
    """Along the same pushes, the fast env's states stay within a millionth of the distance
    between the exact explicit Euler and the true motion (RK4 at a 100th of the step), and
    every episode ends on the same step as the exact env's."""
    n, steps = 64, 30
    exact = cac.CartPoleVectorEnv(n, engine="analytic", **GYM)
    fast = cac.CartPoleVectorEnv(n, engine="analytic", precision="fast", **GYM)
    truth = cac.CartPoleVectorEnv(n, engine="analytic", **dict(GYM, integrator="rk4",
                                                                substeps=100))
    rng = np.random.default_rng(5)
    obs = [env.reset(seed=9)[0] for env in (exact, fast, truth)]
    alive = np.ones(n, dtype=bool)  # no episode of the three has ended yet
    dev, err = 0.0, 0.0
    for _ in range(steps):
        a = rng.choice([-1.0, 1.0], size=n)
        (e, _, te, tr, _), (f, _, fe, fr, _), (t, _, ue, ur, _) = (
            env.step(a) for env in (exact, fast, truth))
        np.testing.assert_array_equal(te | tr, fe | fr)  # the same step ends each episode
        alive &= ~(te | tr | ue | ur)
        if alive.any():
            dev = max(dev, float(np.max(np.abs(f[alive] - e[alive]))))
            err = max(err, float(np.max(np.abs(t[alive] - e[alive]))))
    assert err > 1e-4  # the explicit Euler at 0.02 s is that far from the motion
    assert dev <= 1e-6 * err, (dev, err)


@pytest.mark.parametrize("start", [
    dict(init_theta_mean_deg=1e8), dict(init_theta_mean_deg=1e20),
    dict(init_theta_mean_deg=1e300),
    dict(init_theta_deg=3e8),  # within +-5.2e6 rad: a fifth of each block near, the rest far
    # Near starts that spin beyond the range (to some 1e20 rad) at the first step: the angles a
    # step leaves are what the next step checks for (the starts' range alone skips the check).
    dict(init_theta_dot=1e22),
])
def test_angles_beyond_the_polynomials_range_take_libms_sine(start):
    """A free pole started beyond fast::kSinCosMaxArg (1e6 rad; from 2^52 rad on the polynomial's
    reduction would give no sine at all): the fast env takes libm's sine and cosine there, so it
    ends its episodes as the exact env does and stays within rounding of it, near angles of the
    same block still through the polynomial."""
    params = dict(task="swingup", observation="scaled", observe_cart=True,
                  integrator="semi-implicit", **start)
    n = 300
    exact, fast = core(n, precision="exact", **params), core(n, **params)
    np.testing.assert_array_equal(exact.reset(4), fast.reset(4))
    rng = np.random.default_rng(2)
    for _ in range(40):
        a = rng.uniform(-1, 1, size=n)
        e, f = exact.step(a), fast.step(a)
        np.testing.assert_array_equal(e[2], f[2])
        assert np.max(np.abs(e[0] - f[0]) / (1.0 + np.abs(e[0]))) < 1e-12


def test_a_state_that_stops_being_finite_raises():
    short = {"physics.pole_half_length": 0.01}
    vec = cac.CartPoleVectorEnv(2, engine="analytic", precision="fast", a_max=1e308, **short)
    vec.reset(seed=1)
    with pytest.raises(RuntimeError, match="non-finite cart-pole state at step"):
        for _ in range(3):
            vec.step(np.ones(2))


def test_a_bad_action_moves_nothing():
    vec = cac.CartPoleVectorEnv(3, engine="analytic", precision="fast")
    twin = cac.CartPoleVectorEnv(3, engine="analytic", precision="fast")
    vec.reset(seed=2), twin.reset(seed=2)
    for bad in (np.array([0.1, np.nan, 0.2]), np.array([np.inf, 0.0, 0.0])):
        with pytest.raises(ValueError, match="actions: .* is not a finite number"):
            vec.step(bad)
    for x, y in zip(vec.step(np.full(3, 0.3))[:4], twin.step(np.full(3, 0.3))[:4]):
        np.testing.assert_array_equal(x, y)


@pytest.mark.parametrize("kwargs,message", [
    (dict(engine="analytic", precision="Fast"), "precision: expected 'exact' or 'fast', got 'Fast'"),
    (dict(engine="analytic", precision="fast\n'; system(\"x\")" + "9" * 300),
     r"got 'fast\\x0a'; system\(\"x\"\)9+\.\.\.'$"),
    (dict(engine="analytic", precision="fast", integrator="rk4"), "rk4 has no fast loop"),
    (dict(engine="bullet", precision="fast"), "'fast' is for engine='analytic'"),
    (dict(engine="analytic", precision="fast", observation="boxes"),
     "'fast' is for engine='analytic'"),
])
def test_configurations_without_a_fast_loop_are_refused(kwargs, message):
    with pytest.raises(ValueError, match=message):
        cac.CartPoleVectorEnv(2, **kwargs)


def test_a_kernel_the_cpu_lacks_or_an_unknown_one_is_refused():
    with pytest.raises(ValueError, match="simd: expected 'auto', 'generic', 'avx2' or 'avx512'"):
        core(2, simd="sse9")
    if "avx512" not in KERNELS:
        with pytest.raises(ValueError, match="simd: this CPU does not run 'avx512'"):
            core(2, simd="avx512")


@pytest.mark.parametrize("simd", KERNELS)
def test_the_exact_env_is_bit_for_bit_single_envs_on_every_kernel(simd):
    """The kernels also draw the exact env's restarts and copy its actions: each gives the single
    environments' bits."""
    n, steps = 6, 300
    vec = core(n, precision="exact", simd=simd, **GYM)
    singles = [cac.CartPoleEnv(engine="analytic", **GYM) for _ in range(n)]
    obs = vec.reset(7)
    np.testing.assert_array_equal(obs, [e.reset(seed=7 + i)[0] for i, e in enumerate(singles)])
    rng = np.random.default_rng(7)
    ended = np.zeros(n, dtype=bool)
    restarts = 0
    for _ in range(steps):
        a = rng.uniform(-1.5, 1.5, size=n)
        obs, rewards, te, tr, _ = vec.step(a)
        for i, env in enumerate(singles):
            if ended[i]:
                o, r, t, u = env.reset()[0], 0.0, False, False
                restarts += 1
            else:
                o, r, t, u, _ = env.step(a[i])
            np.testing.assert_array_equal(obs[i], o)
            assert (rewards[i], te[i], tr[i]) == (r, t, u)
        ended = te | tr
    assert restarts > 10
