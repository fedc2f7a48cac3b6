"""Per-environment presets as data: presets/gym/*.json, one file per Gymnasium id, or a generic
preset built from an environment's spaces when none is shipped (presets/README.md has the
format). Every value is checked here and by the parts it builds (cac.gym.parts); a bad one
raises PresetError naming the file or flag and the key.
"""

import copy
import glob
import json
import math
import os

from cac import _cac
from cac.gym import parts
from cac.gym.parts import PresetError, check_keys, integer, number

TOP_KEYS = ["env", "summary", "provenance", "dt", "dt_note", "observation", "action", "reward",
            "evaluation", "learner", "generic", "note"]
REWARD_KEYS = ["offset_per_s", "gain_per_s", "on_terminated", "note"]
EVAL_KEYS = ["every_steps", "episodes", "threshold", "threshold_note"]
LEARNER_KEYS = ["default", "task", "presets"]
LEARNER_PRESET_KEYS = ["task", "set", "provenance"]
AGENT_PREFIX = "agent."  # the learner's keys: `cac train --set agent.*`
MAX_STEPS = 10**10
MAX_DT = 60.0  # [s] a bound on the control step that every learner time constant refers to
# The generic code: a grid of at most this many units (the swing-up grids have 84 and 756), at
# least 3 and at most 12 centres per axis; beyond 6 inputs or with an unbounded input, the
# inputs scaled by their bounds instead.
GENERIC_UNITS = 1000
GENERIC_MAX_GRID_DIMS = 6


def presets_dir():
    """The shipped per-environment presets: <data dir>/presets/gym (CAC_DATA_DIR, else beside
    the installed module or the source tree)."""
    return os.path.join(_cac.data_dir(), "presets", "gym")


def parse_json(text, where):
    def refuse(name):
        raise PresetError(f"{where}: {name} is not a JSON number")

    try:
        return json.loads(text, parse_constant=refuse)
    except (ValueError, RecursionError) as e:
        if isinstance(e, PresetError):
            raise
        raise PresetError(f"{where}: not valid JSON ({e})") from None


def shipped():
    """{env id: (file, preset)} of every presets/gym/*.json, each checked on its own (without
    the environment: its parts are checked when a run builds them)."""
    out = {}
    for path in sorted(glob.glob(os.path.join(presets_dir(), "*.json"))):
        from cac.gym.files import read_text

        raw = parse_json(read_text(path, "preset"), path)
        check(raw, path)
        if raw["env"] in out:
            raise PresetError(f"{path}: env: '{raw['env']}' is also the env of {out[raw['env']][0]}")
        out[raw["env"]] = (path, raw)
    return out


def check(p, where, shipped_file=True):
    """The preset's own keys (the parts need the environment: see build)."""
    if not isinstance(p, dict):
        raise PresetError(f"{where}: a preset is a JSON object")
    check_keys(p, TOP_KEYS, where)
    for key in ["env", "dt", "observation", "action", "reward", "evaluation", "learner"]:
        if key not in p:
            raise PresetError(f"{where}: {key}: missing")
    if not isinstance(p["env"], str) or ":" in p["env"]:
        raise PresetError(f"{where}: env: {parts._show(p['env'])} is not a Gymnasium id without ':'")
    if shipped_file and not isinstance(p.get("provenance"), dict):
        raise PresetError(f"{where}: provenance: missing (where its numbers come from)")
    if number(p["dt"], f"{where}: dt", positive=True) > MAX_DT:
        raise PresetError(f"{where}: dt: {p['dt']:g} s is beyond {MAX_DT:g} s (a control step)")
    r = p["reward"]
    if not isinstance(r, dict):
        raise PresetError(f"{where}: reward: must be an object")
    check_keys(r, REWARD_KEYS, f"{where}: reward")
    for key in REWARD_KEYS[:3]:
        number(r.get(key, 0.0), f"{where}: reward.{key}")
    e = p["evaluation"]
    if not isinstance(e, dict):
        raise PresetError(f"{where}: evaluation: must be an object")
    check_keys(e, EVAL_KEYS, f"{where}: evaluation")
    integer(e.get("every_steps"), f"{where}: evaluation.every_steps", 1, MAX_STEPS)
    integer(e.get("episodes"), f"{where}: evaluation.episodes", 1, 10**6)
    if e.get("threshold") is not None:
        number(e["threshold"], f"{where}: evaluation.threshold")
    check_learner(p["learner"], f"{where}: learner")


def check_learner(sec, where):
    if not isinstance(sec, dict):
        raise PresetError(f"{where}: must be an object")
    check_keys(sec, LEARNER_KEYS, where)
    if not isinstance(sec.get("default"), str):
        raise PresetError(f"{where}.default: the learner preset of a run without --algo")
    if sec.get("task") is not None and not isinstance(sec["task"], str):
        raise PresetError(f"{where}.task: a task name or null")
    presets = sec.get("presets", {})
    if not isinstance(presets, dict):
        raise PresetError(f"{where}.presets: must be an object (learner preset -> its keys here)")
    for name, entry in presets.items():
        w = f"{where}.presets.{name}"
        if not isinstance(entry, dict):
            raise PresetError(f"{w}: must be an object")
        check_keys(entry, LEARNER_PRESET_KEYS, w)
        if entry.get("task") is not None and not isinstance(entry["task"], str):
            raise PresetError(f"{w}.task: a task name or null")
        check_agent_sets(entry.get("set", {}), f"{w}.set")


def check_agent_sets(sets, where):
    if not isinstance(sets, dict):
        raise PresetError(f"{where}: must be an object of {AGENT_PREFIX}* keys")
    for key, value in sets.items():
        if not key.startswith(AGENT_PREFIX):
            raise PresetError(f"{where}.{key}: a learner key starts with '{AGENT_PREFIX}'")
        if not isinstance(value, (bool, int, float, str)):
            raise PresetError(f"{where}.{key}: {parts._show(value)} is not a number, bool or string")


def build(p, env, where):
    """(code, action mapping) of preset `p` on the environment `env`."""
    code = parts.build(parts.CODES, "observation code", p["observation"], env.observation_space,
                       f"{where}: observation")
    act = parts.build(parts.ACTIONS, "action mapping", p["action"], env.action_space,
                      f"{where}: action")
    return code, act


def learner(p, algo):
    """(algo, task, {agent.* key: value}, the preset's note on it) for --algo `algo` (None: the
    preset's default): the preset's tuned keys for that learner, or none if it has no section."""
    sec = p["learner"]
    name = algo or sec["default"]
    entry = sec.get("presets", {}).get(name)
    if entry is None:
        return name, sec.get("task"), {}, f"no tuned keys for --algo {name} in this preset"
    return name, entry.get("task", sec.get("task")), dict(entry.get("set", {})), None


def env_dt(env):
    """The environment's own step [s] where it has one (Pendulum's dt, CartPole's tau), else
    1/render_fps, else 0.02 s; with where it came from."""
    u = env.unwrapped
    for attr in ("dt", "tau"):
        v = getattr(u, attr, None)
        if isinstance(v, (int, float)) and not isinstance(v, bool) and 0 < v < math.inf:
            return float(v), f"the environment's {attr}"
    fps = (getattr(u, "metadata", None) or {}).get("render_fps")
    if isinstance(fps, (int, float)) and not isinstance(fps, bool) and fps > 0:
        return 1.0 / fps, "1/render_fps of the environment"
    return 0.02, "no step length known: 0.02 s"


def generic(env, env_id):
    """A preset from the spaces alone (untuned): a grid sized for the dimension, or the inputs
    scaled by their bounds; the action space's own range or values; the reward as its rate."""
    obs, act = env.observation_space, env.action_space
    kind = type(obs).__name__
    if kind == "Discrete":
        observation = {"kind": "onehot"}
    elif kind == "Box" and len(obs.shape) == 1:
        d = int(obs.shape[0])
        bounded = all(math.isfinite(float(obs.low[i])) and math.isfinite(float(obs.high[i]))
                      and float(obs.low[i]) < float(obs.high[i]) for i in range(d))
        if bounded and d <= GENERIC_MAX_GRID_DIMS:
            n = max(3, min(12, int(math.floor(GENERIC_UNITS ** (1.0 / d) + 1e-9))))
            observation = {"kind": "rbf", "axes": [{"input": i, "centres": n, "range": "space"}
                                                   for i in range(d)]}
        else:
            axes = []
            for i in range(d):
                finite = math.isfinite(float(obs.low[i])) and math.isfinite(float(obs.high[i]))
                axes.append({"input": i, "range": "space"} if finite else {"input": i, "scale": 1.0})
            observation = {"kind": "scaled", "axes": axes,
                           "note": "unbounded inputs are taken as they are (scale 1)"}
    else:
        raise PresetError(f"--env {env_id}: no preset, and no generic code for the observation "
                          f"space {obs} (a 1-D Box or Discrete)")
    if type(act).__name__ == "Discrete":
        action = {"kind": "discrete"}
    elif type(act).__name__ == "Box":
        action = {"kind": "continuous", "range": "space"}
    else:
        raise PresetError(f"--env {env_id}: no preset, and no generic action mapping for {act}")
    dt, dt_note = env_dt(env)
    grid = observation["kind"] == "rbf"
    threshold = getattr(env.spec, "reward_threshold", None)
    return {
        "env": env_id,
        "generic": True,
        "summary": "generic: built from the spaces, untuned",
        "dt": dt,
        "dt_note": dt_note,
        "observation": observation,
        "action": action,
        "reward": {"offset_per_s": 0.0, "gain_per_s": 1.0, "on_terminated": 0.0},
        "evaluation": {"every_steps": 10000, "episodes": 5,
                       "threshold": float(threshold) if threshold is not None else None},
        # A grid code goes with the swing-up learners (one tanh unit on the code, OU noise).
        "learner": {"default": "cac", "task": "swingup" if grid else None, "presets": {}},
    }


def split_sets(texts):
    """--set KEY=VALUE texts as [(key, value)], values as JSON where they parse, else strings."""
    out = []
    for text in texts:
        key, sep, value = text.partition("=")
        if not sep or not key:
            raise PresetError(f"--set: expected KEY=VALUE, got {parts._show(text)}")
        try:
            parsed = parse_json(value, f"--set {key}")
        except PresetError:
            parsed = value
        out.append((key.replace("[", ".").replace("]", ""), parsed))
    return out


def apply_sets(p, sets):
    """(a copy of preset `p` with the environment keys of `sets` applied, the learner's
    {agent.* key: value} of `sets`). An environment key must name a value of the preset (or a
    key its part allows, checked when the part is built)."""
    p = copy.deepcopy(p)
    agent = {}
    for key, value in sets:
        if key.startswith(AGENT_PREFIX):
            if not isinstance(value, (bool, int, float, str)):
                raise PresetError(f"--set {key}: {parts._show(value)} is not a number, bool or "
                                  "string")
            agent[key] = value
            continue
        path = key.split(".")
        if path[0] in ("env", "learner", "generic", "provenance", "summary"):
            raise PresetError(f"--set {key}: not a key --set changes (--env, --algo and "
                              f"{AGENT_PREFIX}* keys do)")
        if path[0] not in p:
            raise PresetError(f"--set {key}: no key '{path[0]}' in the preset (keys there: "
                              f"{', '.join(k for k in p if k not in ('env', 'learner'))})")
        node = p
        for step in path[:-1]:
            node = _child(node, step, key)
        _set(node, path[-1], value, key)
    check(p, "--set", shipped_file=False)
    return p, agent


def _child(node, step, key):
    if isinstance(node, list):
        if not step.isdigit() or int(step) >= len(node):
            raise PresetError(f"--set {key}: no item {step} in that list")
        return node[int(step)]
    if isinstance(node, dict):
        if step not in node:
            raise PresetError(f"--set {key}: no key '{step}' in the preset "
                              f"(keys there: {', '.join(node) or 'none'})")
        return node[step]
    raise PresetError(f"--set {key}: '{step}' is inside a value, not an object")


def _set(node, last, value, key):
    if isinstance(node, list):
        _child(node, last, key)
        node[int(last)] = value
    elif isinstance(node, dict):
        node[last] = value  # a new key is checked by the preset's or the part's key list
    else:
        raise PresetError(f"--set {key}: '{last}' is inside a value, not an object")


def is_file(name):
    """A learner preset given as a file (as the C++ CLI: a name ending in .json)."""
    return name.endswith(".json")
