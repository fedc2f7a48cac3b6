"""cac: the Bullet cart-pole of Johard & Ruffaldi (ICRA 2014) and its connectionist actor-critic.

``CartPoleEnv`` and ``CartPoleVectorEnv`` follow Gymnasium's ``Env`` and vector APIs (they
subclass ``gymnasium.Env`` when gymnasium is importable); ``Agent`` is the CAC learner for any
environment with that API (``run_episode`` is `cac train`'s episode loop for it);
``RbfCode`` is the swing-up learners' normalized Gaussian grid code, for any environment's
input; ``train`` runs one trial as ``cac train`` does; ``TwoCue`` runs the two-cue experiment of
``cac cues``. With gymnasium importable, ``import cac`` registers
``cac/CartPole-v0`` and the other ids of ``cac.registration.ENVS``. See docs/python.md.
"""

from cac._cac import (
    MAX_VECTOR_ENVS,
    Agent,
    RbfCode,
    __version__,
    algo_names,
    has_render,
    load_agent,
    task_names,
)
from cac.env import CartPoleEnv
from cac.experiments import TwoCue, train
from cac.loop import run_episode
from cac.spaces import HAVE_GYMNASIUM, Box
from cac.vector import CartPoleVectorEnv

if HAVE_GYMNASIUM:
    from cac.registration import register_envs

    register_envs()

__all__ = [
    "MAX_VECTOR_ENVS",
    "Agent",
    "__version__",
    "Box",
    "CartPoleEnv",
    "CartPoleVectorEnv",
    "RbfCode",
    "TwoCue",
    "algo_names",
    "has_render",
    "load_agent",
    "run_episode",
    "task_names",
    "train",
]
