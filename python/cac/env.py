"""cac.CartPoleEnv: the validated Bullet cart-pole with the paper's protocol as a Gymnasium Env.

The physics, the reward, termination and truncation, the observation and the seeds are those of
`cac train` (tasks/cartpole/cartpole_task.h, tasks/cartpole/cartpole_trial.h); this file adds the spaces, the
Gymnasium base class and rgb_array frames.
"""

import json

import numpy as np

from cac import _cac
from cac.spaces import HAVE_GYMNASIUM, Box

if HAVE_GYMNASIUM:
    import gymnasium

    EnvBase = gymnasium.Env
else:

    class EnvBase:
        """The part of gymnasium.Env that code using an env relies on."""

        metadata = {"render_modes": []}
        render_mode = None
        spec = None

        @property
        def unwrapped(self):
            return self

        def close(self):
            pass

        def __enter__(self):
            return self

        def __exit__(self, *exc):
            self.close()
            return False


# The Gaussian input noise is drawn by the polar method from 53-bit uniforms, so one draw is
# never beyond this many standard deviations (sqrt(-2 ln 2^-106) = 12.1).
NOISE_MAX_SIGMAS = 12.2
# Angle and track components are bounded at this multiple of their failure limits, as
# Gymnasium's CartPole bounds x and theta: the failing step ends beyond the limit by at most one
# step's motion, which stays far below the limit itself at any dt the tasks allow.
FAILURE_LIMIT_MARGIN = 2.0
# The scaled state q of the upright features (theta, theta_dot, x, x_dot), and the quadratic
# features over it: the gate g and g q_i q_j for i <= j (tasks/cartpole/cartpole_rbf.h).
UPRIGHT_STATE = 4
UPRIGHT_QUADRATIC = 1 + UPRIGHT_STATE * (UPRIGHT_STATE + 1) // 2


def observation_bounds(core):
    """(low, high) of one CartPoleCore's observation: finite for positions, angles, sin/cos, the
    box and grid codes; infinite for the velocities, which nothing in the task bounds (a cart
    under acceleration control and a pole on a free joint can go arbitrarily fast within an
    episode). Noise of the scaled variables is included (NOISE_MAX_SIGMAS)."""
    p = json.loads(core.params_json)
    d = core.observation_dim
    inf = np.inf
    noise = NOISE_MAX_SIGMAS * p["obs_noise_std"]
    kind = p["observation"]
    if kind == "boxes":
        return np.zeros(d), np.ones(d)
    x_max = FAILURE_LIMIT_MARGIN * p["fail_x"] / p["x_scale"] + noise
    if p["free_joint"]:
        theta_max = np.pi / p["theta_scale"] + noise
    else:
        theta_max = FAILURE_LIMIT_MARGIN * np.radians(p["fail_theta_deg"]) / p["theta_scale"] + noise
    if kind == "scaled":
        high = ([x_max, inf] if p["observe_cart"] else []) + [theta_max, inf]
    elif kind == "trig":  # noise is added to the angle before sin and cos
        high = [x_max, inf, 1.0, 1.0, inf]
    elif kind == "rbf":  # normalized grid activations, then the gated upright features
        grid = p["rbf"]
        n_linear = UPRIGHT_STATE if grid["upright_linear"] else 0
        n_quadratic = UPRIGHT_QUADRATIC if grid["upright_quadratic"] else 0
        n_grid = d - n_linear - n_quadratic
        # q = (theta / theta_s, theta_dot / theta_dot_s, x / fail_x, x_dot / x_dot_max), theta
        # wrapped into [-pi, pi] plus noise, and the gate g in [0, 1]: |g q_i| <= q_max_i
        up_theta = (np.pi + noise * p["theta_scale"]) / grid["upright_theta_scale"]
        up_x = (FAILURE_LIMIT_MARGIN * p["fail_x"] + noise * p["x_scale"]) / p["fail_x"]
        q_max = [up_theta, inf, up_x, inf]
        high = [1.0] * n_grid + (q_max if n_linear else [])
        low = [0.0] * n_grid + ([-q for q in q_max] if n_linear else [])
        if n_quadratic:
            # g in [0, 1]; |g q_i q_j| <= q_max_i q_max_j, and a square is >= 0
            high.append(1.0)
            low.append(0.0)
            for i in range(UPRIGHT_STATE):
                for j in range(i, UPRIGHT_STATE):
                    high.append(q_max[i] * q_max[j])
                    low.append(0.0 if i == j else -q_max[i] * q_max[j])
    else:
        high = [inf] * d
    high = np.array(high, dtype=np.float64)
    low = np.array(low, dtype=np.float64) if kind == "rbf" else -high
    if high.shape != (d,):
        raise AssertionError(f"observation bounds of {high.shape[0]} values for {d} inputs")
    return low, high


def spaces_of(core):
    """(observation_space, action_space) of one CartPoleCore; the action is in [-1, 1]."""
    low, high = observation_bounds(core)
    obs = Box(low=low, high=high, shape=low.shape, dtype=np.float64)
    action = Box(low=-1.0, high=1.0, shape=(1,), dtype=np.float64)
    return obs, action


def reset_state(options):
    """The start state of reset(options={"state": (x, x_dot, theta, theta_dot)}), or None."""
    if not options:
        return None
    unknown = set(options) - {"state"}
    if unknown:
        raise ValueError(f"options: unknown key(s) {sorted(unknown)} (only 'state')")
    return options.get("state")


class CartPoleEnv(EnvBase):
    """The cart-pole balancing task of the paper's §IV-A (or another task preset).

    task: a task preset (cac.task_names()); dt: the control step [s], default the task's;
    engine: "bullet" (Featherstone multibody) or "analytic"; params: the keys of
    ``--set task.*`` (e.g. ``a_max=5.0``; nested keys as ``physics__pole_mass`` or
    ``**{"physics.pole_mass": 0.2}``). Bad values raise ValueError with the CLI's message.

    Episode k after ``reset(seed=S)`` starts as epoch k of ``cac train --seed S``.
    """

    metadata = {"render_modes": ["rgb_array"], "render_fps": 100}

    def __init__(
        self,
        task="paper2014",
        dt=None,
        engine="bullet",
        render_mode=None,
        render_width=640,
        render_height=480,
        render_overlay=False,
        render_camera="follow",
        **params,
    ):
        if render_mode not in (None, "rgb_array"):
            raise ValueError(f"render_mode: '{render_mode}' is not None or 'rgb_array'")
        self._core = _cac.CartPoleCore(task, dt, engine, **params)
        self._init = dict(task=task, dt=dt, engine=engine, render_mode=render_mode,
                          render_width=render_width, render_height=render_height,
                          render_overlay=render_overlay, render_camera=render_camera, **params)
        self.task = task
        self.dt = self._core.dt
        self.metadata = {"render_modes": ["rgb_array"], "render_fps": 1.0 / self.dt}
        self.render_mode = render_mode
        self.observation_space, self.action_space = spaces_of(self._core)
        self._render_args = (render_width, render_height, 4, bool(render_overlay), render_camera)
        if render_mode == "rgb_array" or _cac.has_render:
            # Bad render options fail here, whatever the mode, not at the first render().
            _cac.Frames(*self._render_args)
        self._frames = None
        self._bind_step()

    def _bind_step(self):
        # The compiled step() called directly: no Python frame of this method's nor pybind11's
        # dispatch (about 0.25 us of a 1 us step). A subclass's own step() stays its own.
        if type(self).step is CartPoleEnv.step:
            self.step = self._core.step_function()

    def reset(self, *, seed=None, options=None):
        """Starts an episode: (observation, info). seed restarts the episode count;
        options={"state": (x, x_dot, theta, theta_dot)} starts from that state."""
        if HAVE_GYMNASIUM:
            super().reset(seed=seed)
        obs = self._core.reset(seed, reset_state(options))
        return obs, {"episode": self._core.episode, "state": self.state}

    def step(self, action):
        """(observation, reward, terminated, truncated, info): terminated is a failure (the
        pole fell or the cart left its track), truncated a success (balanced long enough)."""
        return self._core.step(action)

    def render(self):
        """An H x W x 3 uint8 frame of the current state (render_mode="rgb_array"), else None."""
        if self.render_mode != "rgb_array":
            return None
        if self._frames is None:  # the process's one OSMesa context is made on the first frame
            self._frames = _cac.Frames(*self._render_args)
        return self._frames.frame(self._core)

    def close(self):
        self._frames = None

    def get_state(self):
        """Everything the environment carries from step to step, as a dict of Python numbers:
        physics, input-noise generator, episode and step counters, seed root, observation.
        set_state() of it continues bit for bit."""
        return self._core.get_state()

    def set_state(self, state):
        """Restores a get_state() of an environment built with the same arguments."""
        self._core.set_state(state)

    def __getstate__(self):
        # The compiled core is rebuilt from the constructor's arguments and then restored;
        # frames (an OSMesa context) are remade on the next render().
        d = {k: v for k, v in self.__dict__.items() if k not in ("_core", "_frames", "step")}
        d["_core_state"] = self._core.get_state()
        return d

    def __setstate__(self, d):
        d = dict(d)
        core_state = d.pop("_core_state")
        init = d["_init"]
        params = {k: v for k, v in init.items()
                  if k not in ("task", "dt", "engine", "render_mode", "render_width",
                               "render_height", "render_overlay", "render_camera")}
        self.__dict__.update(d)
        self._core = _cac.CartPoleCore(init["task"], init["dt"], init["engine"], **params)
        self._core.set_state(core_state)
        self._frames = None
        self._bind_step()

    @property
    def state(self):
        """(x, x_dot, theta, theta_dot) [m, m/s, rad, rad/s] of the cart-pole now."""
        return np.array(self._core.state)

    @property
    def steps(self):
        """Control steps taken in this episode."""
        return self._core.steps

    @property
    def episode(self):
        """Episodes started since the last seed (1 in the first)."""
        return self._core.episode

    @property
    def success_steps(self):
        """Steps after which an episode is truncated as a success."""
        return self._core.success_steps
