"""The Gymnasium ids of cac's tasks: gymnasium.make("cac/CartPole-v0") and make_vec.

register_envs() is called by ``import cac`` when gymnasium is importable, and is the package's
``gymnasium.envs`` entry point (read by Gymnasium before 1.0). max_episode_steps is the task's
own success length at its default dt, so TimeLimit and the task truncate on the same step; with
another dt pass max_episode_steps too (docs/python.md).
"""

from cac import _cac

# id -> the task preset and keyword arguments of cac.CartPoleEnv.
ENVS = {
    "cac/CartPole-v0": {"task": "paper2014"},
    "cac/CartPoleSwingUp-v0": {"task": "swingup"},
    "cac/CartPoleLong-v0": {"task": "long"},
    "cac/CartPoleBSA1983-v0": {"task": "bsa1983"},
}


def register_envs():
    """Registers every id of ENVS not yet in gymnasium's registry (a second call is a no-op)."""
    import gymnasium

    for env_id, kwargs in ENVS.items():
        if env_id in gymnasium.registry:
            continue
        steps = _cac.CartPoleCore(kwargs["task"]).success_steps
        gymnasium.register(
            id=env_id,
            entry_point="cac.env:CartPoleEnv",
            vector_entry_point="cac.vector:make_vector_env",
            max_episode_steps=int(steps),
            kwargs=dict(kwargs),
        )
