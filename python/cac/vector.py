"""cac.CartPoleVectorEnv: n cart-poles stepped in one compiled call on numpy arrays, with
Gymnasium's vector API and its default (next-step) auto-reset."""

import numpy as np

from cac import _cac
from cac.env import reset_state, spaces_of
from cac.spaces import HAVE_GYMNASIUM, Box

VectorBase = object
NEXT_STEP = "NextStep"
if HAVE_GYMNASIUM:
    import gymnasium.vector

    VectorBase = getattr(gymnasium.vector, "VectorEnv", object)
    NEXT_STEP = getattr(getattr(gymnasium.vector, "AutoresetMode", None), "NEXT_STEP", NEXT_STEP)


class CartPoleVectorEnv(VectorBase):
    """n independent CartPoleEnv's. reset(seed=S) seeds environment i with S + i (Gymnasium's
    rule), so environment i follows CartPoleEnv(...).reset(seed=S + i) exactly; a seed with
    S + n - 1 beyond 2**64 - 1 is refused. The step after an environment's episode ended
    resets it: its action is ignored, it returns the first observation of the next episode
    with reward 0, terminated and truncated False.

    n: 1 to cac.MAX_VECTOR_ENVS (2**20). threads: threads that step the environments (1 to
    256; the results are the same for any count). copy: False returns the env's own arrays
    from reset() and step(), overwritten by the next call (no allocation per call).
    precision: "exact" (each environment bit for bit a CartPoleEnv) or "fast" (engine
    "analytic", observation "scaled", the Euler integrators: one SIMD loop with a polynomial
    sine, within 128 unit roundoffs of the exact step from the same state, the same episode
    starts; docs/python.md); self.simd names the fast loop's kernel (None when exact), every
    kernel giving the same bits."""

    def __init__(self, n, task="paper2014", dt=None, engine="bullet", threads=1, copy=True,
                 precision="exact", **params):
        self._core = _cac.CartPoleVectorCore(n, task, dt, engine, threads, copy, precision,
                                             **params)
        self.precision = self._core.precision
        self.simd = self._core.simd
        single = _cac.CartPoleCore(task, dt, engine, **params)
        self.num_envs = int(n)
        self.task = task
        self.dt = single.dt
        self.single_observation_space, self.single_action_space = spaces_of(single)
        so, sa = self.single_observation_space, self.single_action_space
        self.observation_space = Box(
            low=np.broadcast_to(so.low, (n,) + so.shape),
            high=np.broadcast_to(so.high, (n,) + so.shape),
            dtype=np.float64,
        )
        self.action_space = Box(
            low=np.broadcast_to(sa.low, (n,) + sa.shape),
            high=np.broadcast_to(sa.high, (n,) + sa.shape),
            dtype=np.float64,
        )
        self.metadata = {"autoreset_mode": NEXT_STEP, "render_modes": []}
        self.render_mode = None
        self.spec = None
        self.closed = False
        # The compiled step() called directly: no Python frame of this method's (about 0.1 us
        # a call) nor pybind11's dispatch (fast_call.h). A subclass's own step() stays its own.
        if type(self).step is CartPoleVectorEnv.step:
            self.step = self._core.step_function()

    def reset(self, *, seed=None, options=None):
        """(observations (n, d), info). seed: None, an int S (env i gets S + i) or n seeds."""
        if reset_state(options) is not None:
            raise ValueError("options: 'state' is for CartPoleEnv, not the vector env")
        return self._core.reset(seed), {}

    def step(self, actions):
        """(obs (n, d), rewards (n,), terminated (n,), truncated (n,), info)."""
        return self._core.step(actions)

    def close(self, **kwargs):
        self.closed = True

    @property
    def unwrapped(self):
        return self

    def __repr__(self):
        return f"CartPoleVectorEnv({self.num_envs}, task={self.task!r}, dt={self.dt})"

    @property
    def episodes(self):
        """Per environment: episodes started since its last seed."""
        return np.array(self._core.episodes)


def make_vector_env(num_envs, task="paper2014", dt=None, engine="bullet", max_episode_steps=None,
                    render_mode=None, threads=1, copy=True, precision="exact", **params):
    """The vector_entry_point of the registry (gymnasium.make_vec(id, num_envs=n,
    vectorization_mode="vector_entry_point")): the native CartPoleVectorEnv. make_vec passes the
    id's max_episode_steps, the task's episode length at its default dt: that one leaves the
    task as it is (at another dt too: the task truncates at its own success length); any other
    value becomes task.success_steps."""
    if render_mode is not None:
        raise ValueError(f"render_mode: the vector env does not render (got '{render_mode}')")
    if max_episode_steps is not None:
        registered = _cac.CartPoleCore(task, None, engine, **params).success_steps
        if int(max_episode_steps) != registered:
            params["success_steps"] = int(max_episode_steps)
    return CartPoleVectorEnv(num_envs, task=task, dt=dt, engine=engine, threads=threads, copy=copy,
                             precision=precision, **params)
