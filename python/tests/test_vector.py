"""cac.CartPoleVectorEnv against n single environments, with Gymnasium's next-step auto-reset:
bit for bit on both engines and both of its paths (the analytic engine's arrays, one task per
environment otherwise), at any thread count; its limits (counts, seeds, memory)."""

import gc
import os
import signal
import subprocess
import sys
import textwrap

import numpy as np
import pytest

import cac

N = 5


def compare_with_singles(n, steps, seed=20, **kwargs):
    """Steps a vector env and n single envs under the same random actions; every observation,
    reward and flag must be equal. Returns the number of auto-resets seen."""
    threads = kwargs.pop("threads", 1)
    vec = cac.CartPoleVectorEnv(n, threads=threads, **kwargs)
    singles = [cac.CartPoleEnv(**kwargs) for _ in range(n)]
    obs, info = vec.reset(seed=seed)
    assert obs.shape == (n, singles[0].observation_space.shape[0]) and isinstance(info, dict)
    np.testing.assert_array_equal(obs, [e.reset(seed=seed + i)[0] for i, e in enumerate(singles)])
    rng = np.random.default_rng(seed)
    ended = np.zeros(n, dtype=bool)
    resets = 0
    for _ in range(steps):
        actions = rng.uniform(-1.5, 1.5, size=(n, 1))  # beyond +-1 too: clamped alike
        obs, rewards, terminated, truncated, _ = vec.step(actions)
        assert rewards.shape == (n,) and terminated.dtype == np.bool_ and truncated.shape == (n,)
        for i, env in enumerate(singles):
            if ended[i]:  # next-step auto-reset: the action is ignored, the episode restarts
                o, r, te, tr = env.reset()[0], 0.0, False, False
                resets += 1
            else:
                o, r, te, tr, _ = env.step(actions[i])
            np.testing.assert_array_equal(obs[i], o)
            assert (rewards[i], terminated[i], truncated[i]) == (r, te, tr)
        ended = terminated | truncated
    np.testing.assert_array_equal(vec.episodes, [e.episode for e in singles])
    return resets


def test_vector_env_equals_n_single_envs_through_resets():
    assert compare_with_singles(N, 400) > 0  # random pushes fail: the auto-reset was exercised


# The analytic engine with the scaled observation steps as arrays; every rule of the task must
# come out as the single env's, bit for bit: integrators, actuations, substeps, friction, noise,
# both tracks, the cos-theta reward, the free joint, time-outs.
BATCHED = [
    {},
    {"integrator": "euler", "actuation": "force", "fail_theta_deg": 12.0, "track": "absolute",
     "obs_noise_std": 0.0, "observe_cart": True},
    {"integrator": "rk4", "observe_cart": True, "obs_noise_std": 0.05, "substeps": 3},
    {"actuation": "force", "physics.cart_friction": 0.3, "physics.pole_friction": 0.01,
     "success_s": 0.3, "reward_step": 0.5, "reward_fail": -3.0},
    {"task": "swingup", "observation": "scaled", "observe_cart": True},
    {"task": "long", "success_s": 0.5, "dt": 0.02},
]


@pytest.mark.parametrize("kwargs", BATCHED)
def test_analytic_arrays_equal_single_envs(kwargs):
    kwargs = dict(kwargs, engine="analytic")
    assert cac.CartPoleVectorEnv(2, **kwargs)._core.batched
    compare_with_singles(7, 250, **kwargs)


# Every other configuration steps one task per environment (Bullet's, bar RK4, on one
# multibody per thread).
PER_ENV = [
    {"engine": "bullet", "integrator": "rk4", "actuation": "force", "observe_cart": True},
    {"engine": "bullet", "observation": "trig", "substeps": 2},
    {"engine": "bullet", "actuation": "force", "substeps": 3, "physics.cart_friction": 0.3,
     "physics.pole_friction": 0.01, "observe_cart": True, "obs_noise_std": 0.05},
    {"engine": "analytic", "observation": "boxes", "actuation": "force"},
    {"engine": "analytic", "task": "swingup", "observation": "rbf"},
]


@pytest.mark.parametrize("kwargs", PER_ENV)
def test_per_environment_path_equals_single_envs(kwargs):
    assert not cac.CartPoleVectorEnv(2, **kwargs)._core.batched
    compare_with_singles(4, 150, **kwargs)


def run_vector(n, steps, threads, seed=3, **kwargs):
    """All outputs of `steps` steps of a vector env, concatenated."""
    vec = cac.CartPoleVectorEnv(n, threads=threads, **kwargs)
    out = [vec.reset(seed=seed)[0].copy()]
    rng = np.random.default_rng(seed)
    for _ in range(steps):
        obs, rewards, terminated, truncated, _ = vec.step(rng.uniform(-1, 1, size=n))
        out += [obs.copy(), rewards.copy(), terminated.copy(), truncated.copy()]
    return out, vec


@pytest.mark.parametrize("engine,n", [("bullet", 300), ("analytic", 9000)])
def test_results_do_not_depend_on_the_thread_count(engine, n):
    one, _ = run_vector(n, 60, threads=1, engine=engine)
    many, vec = run_vector(n, 60, threads=3, engine=engine)
    assert vec._core.threads == 3
    for a, b in zip(one, many):
        np.testing.assert_array_equal(a, b)


def test_vector_env_takes_n_seeds_and_rejects_bad_shapes():
    vec = cac.CartPoleVectorEnv(3)
    with pytest.raises(RuntimeError, match="before reset"):
        vec.step(np.zeros(3))
    a, _ = vec.reset(seed=[1, 2, 3])
    b, _ = vec.reset(seed=1)
    np.testing.assert_array_equal(a, b)  # int S seeds env i with S + i
    with pytest.raises(ValueError, match="actions: expected 3"):
        vec.step(np.zeros(2))
    with pytest.raises(ValueError, match="seed: expected 3 seeds"):
        vec.reset(seed=[1, 2])
    assert vec.observation_space.shape == (3, 2) and vec.action_space.shape == (3, 1)
    assert vec.single_observation_space.shape == (2,)


@pytest.mark.parametrize("engine", ["bullet", "analytic"])
def test_seeds_never_wrap(engine):
    """Env i is reset with S + i; an S whose last env would pass 2^64 - 1 is refused, naming S,
    instead of wrapping onto env 0's seed."""
    n = 4
    vec = cac.CartPoleVectorEnv(n, engine=engine)
    top = 2**64 - 1
    obs, _ = vec.reset(seed=top - (n - 1))  # the last env gets 2^64 - 1 itself
    single = cac.CartPoleEnv(engine=engine)
    np.testing.assert_array_equal(obs[n - 1], single.reset(seed=top)[0])
    for bad in (top - (n - 2), top):
        with pytest.raises(ValueError, match=f"seed: .*S = {bad}: give S <= {top - (n - 1)}"):
            vec.reset(seed=bad)
    for bad in (-1, 2**64, 1.5, True):
        with pytest.raises(ValueError, match="seed"):
            vec.reset(seed=bad)
    np.testing.assert_array_equal(vec.reset(seed=[top] * n)[0][0], obs[n - 1])  # a list: as given


@pytest.mark.parametrize("n", [0, -1, cac.MAX_VECTOR_ENVS + 1, 10**30, -(10**30), True, 2.0, "3"])
def test_counts_beyond_the_range_are_refused_up_front(n):
    expected = r"^n: the number of environments must be an integer in \[1, 1048576\], got"
    with pytest.raises(ValueError, match=expected):
        cac.CartPoleVectorEnv(n)


@pytest.mark.parametrize("threads", [0, 257, True, 1.0])
def test_thread_counts_beyond_the_range_are_refused(threads):
    expected = r"^threads: the thread count must be an integer in \[1, 256\]"
    with pytest.raises(ValueError, match=expected):
        cac.CartPoleVectorEnv(2, threads=threads)


@pytest.mark.parametrize("engine", ["bullet", "analytic"])
def test_copy_false_returns_the_envs_own_buffers(engine):
    own = cac.CartPoleVectorEnv(3, engine=engine, copy=False)
    fresh = cac.CartPoleVectorEnv(3, engine=engine)
    first, _ = own.reset(seed=5)
    kept = first.copy()
    np.testing.assert_array_equal(kept, fresh.reset(seed=5)[0])
    a = own.step(np.full(3, 0.5))
    b = fresh.step(np.full(3, 0.5))
    assert a[0] is first  # the same array, overwritten
    for x, y in zip(a[:4], b[:4]):
        np.testing.assert_array_equal(x, y)
    c = own.step(np.full(3, -0.5))
    assert all(x is y for x, y in zip(a[:4], c[:4]))
    d = fresh.step(np.full(3, -0.5))
    assert all(x is not y for x, y in zip(b[:4], d[:4]))


@pytest.mark.parametrize("engine", ["bullet", "analytic"])
def test_a_bad_action_moves_nothing(engine):
    vec = cac.CartPoleVectorEnv(3, engine=engine)
    twin = cac.CartPoleVectorEnv(3, engine=engine)
    vec.reset(seed=2)
    twin.reset(seed=2)
    with pytest.raises(ValueError, match="actions: nan is not a finite number"):
        vec.step(np.array([0.1, np.nan, 0.2]))
    for x, y in zip(vec.step(np.full(3, 0.3))[:4], twin.step(np.full(3, 0.3))[:4]):
        np.testing.assert_array_equal(x, y)


@pytest.mark.parametrize("engine", ["bullet", "analytic"])
def test_a_state_that_stops_being_finite_raises(engine):
    # 1e308 m/s^2 prescribed on a 2 cm pole: its angular acceleration, 75 times that, overflows
    short = {"physics.pole_half_length": 0.01}
    vec = cac.CartPoleVectorEnv(2, engine=engine, a_max=1e308, **short)
    vec.reset(seed=1)
    with pytest.raises(RuntimeError, match="non-finite cart-pole state at step"):
        for _ in range(3):
            vec.step(np.ones(2))


def run_limited(code, limit=2**31):
    """Runs `code` in a fresh interpreter under an address-space limit (prlimit --as)."""
    env = dict(os.environ, PYTHONDONTWRITEBYTECODE="1")
    prefix = ["prlimit", f"--as={limit}"] if os.path.exists("/usr/bin/prlimit") else []
    script = textwrap.dedent(code)
    if not prefix:
        limits = f"import resource\nresource.setrlimit(resource.RLIMIT_AS, ({limit}, {limit}))\n"
        script = limits + script
    return subprocess.run(prefix + [sys.executable, "-c", script], env=env, capture_output=True,
                          text=True, timeout=300)


def test_4096_bullet_envs_step_within_2_gib_and_too_many_raise_memory_error():
    """4,096 Bullet cart-poles fit in 2 GiB of address space with room to spare; 2^20 of them
    (the largest count accepted) do not with the RBF observation (the compact Bullet path, a
    few KiB per environment) or RK4 (a world per environment), nor analytic ones with the RBF
    observation, and say so with MemoryError, never a signal. (2^20 default Bullet
    environments, about 1.2 KiB each, fit.)"""
    r = run_limited("""
        import numpy as np, cac
        vec = cac.CartPoleVectorEnv(4096)
        vec.reset(seed=1)
        for _ in range(20):
            vec.step(np.zeros(4096))
        print("stepped")
        rbf = {"task": "swingup", "observation": "rbf"}
        rk4 = {"integrator": "rk4", "actuation": "force"}
        for name, engine, extra in (("bullet-rbf", "bullet", rbf), ("bullet-rk4", "bullet", rk4),
                                    ("analytic-rbf", "analytic", rbf)):
            try:
                cac.CartPoleVectorEnv(cac.MAX_VECTOR_ENVS, engine=engine, **extra)
            except MemoryError:
                print("MemoryError", name)
    """)
    assert r.returncode == 0, r.stderr
    assert r.stdout.split() == ["stepped", "MemoryError", "bullet-rbf", "MemoryError",
                                "bullet-rk4", "MemoryError", "analytic-rbf"]


def test_a_forked_child_steps_on_its_own_thread():
    """A child forked after the worker threads started has none of them: it steps alone, with
    the parent's results, and does not hang."""
    n = 300
    vec = cac.CartPoleVectorEnv(n, threads=2)
    vec.reset(seed=4)
    actions = np.linspace(-1, 1, n)
    read, write = os.pipe()
    pid = os.fork()
    if pid == 0:  # the child: its results through the pipe, then out without cleanup
        signal.alarm(60)  # a hang kills it (SIGALRM): the test then fails instead of hanging
        try:
            out = b"".join(vec.step(actions)[0].tobytes() for _ in range(5))
            os.write(write, out)
        finally:
            os._exit(0)
    os.close(write)
    expected = b"".join(vec.step(actions)[0].tobytes() for _ in range(5))
    got = b""
    while chunk := os.read(read, 1 << 16):
        got += chunk
    os.close(read)
    assert os.waitpid(pid, 0)[1] == 0
    assert got == expected


@pytest.mark.parametrize("n", [2, 64])
def test_python_threads_sharing_one_env_take_turns(n):
    """A step() of 64 Bullet environments releases the GIL (one of 2 keeps it: releasing it
    would cost more than the step); a reset() or step() from another Python thread waits for it
    rather than racing (and without deadlocking on the GIL)."""
    import threading

    vec = cac.CartPoleVectorEnv(n, threads=2)
    vec.reset(seed=1)
    errors = []

    def work(k):
        try:
            for i in range(200):
                if i % 50 == k:
                    vec.reset(seed=k)
                vec.step(np.zeros(n))
        except Exception as e:  # noqa: BLE001 (reported below)
            errors.append(e)

    threads = [threading.Thread(target=work, args=(k,)) for k in range(3)]
    for t in threads:
        t.start()
    for t in threads:
        t.join(timeout=60)
    assert not any(t.is_alive() for t in threads) and errors == []


def test_step_is_the_compiled_function_with_the_bindings_behaviour():
    """CartPoleVectorEnv.step is the compiled step() called directly (no Python frame): it
    takes the actions by position or by name, refuses other arguments as a Python function
    does, maps errors as the binding does, and keeps its environment alive."""
    vec = cac.CartPoleVectorEnv(3, engine="analytic")
    with pytest.raises(RuntimeError, match=r"^step\(\) before reset\(\)"):
        vec.step(np.zeros(3))
    vec.reset(seed=5)
    ref = cac.CartPoleVectorEnv(3, engine="analytic")
    ref.reset(seed=5)
    for k in range(30):
        a = np.full(3, (-1.0) ** k)
        got = vec.step(a) if k % 2 else vec.step(actions=a)
        want = ref._core.step(a)
        for g, w in zip(got[:4], want[:4]):
            np.testing.assert_array_equal(g, w)
        assert got[4] == {}
    for args, kwargs in [((), {}), ((np.zeros(3), 1), {}), ((), {"act": np.zeros(3)}),
                         ((np.zeros(3),), {"actions": np.zeros(3)})]:
        with pytest.raises(TypeError, match=r"^step\(\) takes exactly one argument \(actions\)"):
            vec.step(*args, **kwargs)
    with pytest.raises(ValueError, match="^actions: nan is not a finite number"):
        vec.step(np.array([0.0, np.nan, 0.0]))
    step = vec.step
    del vec, ref
    gc.collect()
    assert step(np.zeros(3))[1].shape == (3,)


def test_a_subclass_keeps_its_own_step():
    class Logged(cac.CartPoleVectorEnv):
        def step(self, actions):
            self.calls = getattr(self, "calls", 0) + 1
            return super().step(actions)

    vec = Logged(2, engine="analytic")
    vec.reset(seed=1)
    vec.step(np.zeros(2))
    vec.step(np.zeros(2))
    assert vec.calls == 2
