"""`python3 -m cac train` and `python3 -m cac evaluate`: every input checked before any output,
the output folder claimed before the run (an earlier run's folder is refused without
--overwrite), every file written whole at the end."""

import csv
import io
import json
import os
import platform
import sys
import tempfile
import time

import numpy as np

from cac import _cac
from cac.gym import preset as presets
from cac.gym import runner
from cac.gym.cli import PROG, check_env_id, import_gymnasium, make_env
from cac.gym.files import OutDir, UsageError, plot_learning_curve, read_text
from cac.gym.parts import PresetError
from cac.gym.progress import Progress

RUN_FORMAT = "cac-gym-run"
RUN_FORMAT_VERSION = 1
TRAIN_RESULTS = ["returns.csv", "evaluations.csv", "policy.json", "config.json", "result.json",
                 "learning_curve.png", "evaluation.json"]
CONFIG_KEYS = ["format", "format_version", "env", "seed", "steps", "algo", "task", "learner_set",
               "sets", "preset", "preset_file", "generic", "gymnasium_version", "cac_version",
               "numpy_version", "python_version", "note"]


def csv_text(header, rows):
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(header)
    w.writerows(rows)
    return buf.getvalue()


def note(text):
    sys.stderr.write(f"{PROG}: note: {text}\n")


def make_agent(algo, task, sets, obs_dim, action_dim, dt, seed):
    kwargs = {k[len(presets.AGENT_PREFIX):]: v for k, v in sets.items()}
    return _cac.Agent(algo, obs_dim=obs_dim, action_dim=action_dim, dt=dt, seed=seed, task=task,
                      **kwargs)


def read_config(path, flag):
    """A run's config.json, checked key by key (it comes from someone else's folder)."""
    c = presets.parse_json(read_text(path, flag), path)
    if not isinstance(c, dict) or c.get("format") != RUN_FORMAT:
        raise PresetError(f"{path}: not a config.json of {PROG} train (format '{RUN_FORMAT}')")
    if c.get("format_version") != RUN_FORMAT_VERSION:
        raise PresetError(f"{path}: format_version: {c.get('format_version')!r} is not "
                          f"{RUN_FORMAT_VERSION}")
    unknown = sorted(set(c) - set(CONFIG_KEYS))
    if unknown:
        raise PresetError(f"{path}: {unknown[0]}: unknown key")
    for key in ("env", "algo"):
        if not isinstance(c.get(key), str):
            raise PresetError(f"{path}: {key}: missing or not a string")
    if c.get("task") is not None and not isinstance(c["task"], str):
        raise PresetError(f"{path}: task: a task name or null")
    presets.check(c.get("preset"), f"{path}: preset", shipped_file=False)
    presets.check_agent_sets(c.get("learner_set", {}), f"{path}: learner_set")
    if c["preset"]["env"] != c["env"]:
        raise PresetError(f"{path}: preset.env: '{c['preset']['env']}' is not env '{c['env']}'")
    return c


def train(args):
    gym = import_gymnasium()
    inputs = []
    if args.config:
        if args.env or args.algo or args.set:
            raise UsageError("--config: reruns the stored run; its env, learner and keys are in "
                             "the file (--seed and --steps may change)")
        c = read_config(args.config, "--config")
        inputs.append(args.config)
        env_id = check_env_id(gym, c["env"], f"{args.config}: env")
        p, source = c["preset"], f"{args.config}: preset"
        algo, task, learner_set = c["algo"], c.get("task"), dict(c.get("learner_set", {}))
        seed = args.seed if args.seed is not None else c.get("seed")
        steps = args.steps if args.steps is not None else c.get("steps")
        sets_text, preset_file = list(c.get("sets", [])), c.get("preset_file")
        generic = c.get("generic") is True
        missing = None
        for key, v, lo, hi in (("seed", seed, 0, 2**64 - 1), ("steps", steps, 1, presets.MAX_STEPS)):
            presets.integer(v, f"{args.config}: {key}", lo, hi)
    else:
        if not args.env:
            raise UsageError("--env: required (a registered Gymnasium id), or --config")
        if args.steps is None:
            raise UsageError("--steps: required (the run's step budget)")
        env_id = check_env_id(gym, args.env, "--env")
        seed = 1 if args.seed is None else args.seed
        steps, sets_text = args.steps, list(args.set)
        shipped = presets.shipped()
        env = make_env(gym, env_id)
        if env_id in shipped:
            preset_file, p = shipped[env_id]
            source, generic = preset_file, False
        else:
            p, preset_file, generic = presets.generic(env, env_id), None, True
            source = f"the generic preset of {env_id}"
        env.close()
        sets = presets.split_sets(sets_text)
        p, agent_sets = presets.apply_sets(p, sets)
        if any(not k.startswith(presets.AGENT_PREFIX) for k, _ in sets):
            source += " with --set"
        algo, task, learner_set, missing = presets.learner(p, args.algo)
        learner_set.update(agent_sets)
        if args.algo and presets.is_file(args.algo):
            inputs.append(args.algo)
    env, eval_env = make_env(gym, env_id), make_env(gym, env_id)
    code, mapping = presets.build(p, env, source)
    setup = runner.Setup(p, code, mapping)
    agent = make_agent(algo, task, learner_set, code.units, mapping.action_dim, setup.dt, seed)
    if generic and not args.quiet:
        note(f"no preset for {env_id} in {presets.presets_dir()}: a generic one built from its "
             "spaces (untuned; config.json holds it)")
    if missing and args.algo and not args.quiet:
        note(missing)
    out = OutDir(args.out, "--out", TRAIN_RESULTS, args.overwrite, inputs)
    config = {
        "format": RUN_FORMAT, "format_version": RUN_FORMAT_VERSION, "env": env_id, "seed": seed,
        "steps": steps, "algo": algo, "task": task, "learner_set": learner_set,
        "sets": sets_text, "preset": p, "preset_file": preset_file, "generic": generic,
        "gymnasium_version": gym.__version__, "cac_version": _cac.__version__,
        "numpy_version": np.__version__, "python_version": platform.python_version(),
    }
    progress = Progress(f"{PROG} train", "steps", args.quiet, args.progress_interval)
    start = time.process_time()
    try:
        episodes, evaluations = runner.train(
            env, eval_env, agent, setup, seed, steps, p["evaluation"],
            on_progress=lambda total, k: progress.update(min(total, steps), steps))
    finally:
        progress.finish()
    cpu_s = time.process_time() - start
    threshold = p["evaluation"].get("threshold")
    reached = runner.steps_to_threshold(evaluations, threshold)
    final = evaluations[-1]
    result = {"env": env_id, "algo": algo, "seed": seed, "steps": steps,
              "episodes": len(episodes), "total_steps": episodes[-1][2] if episodes else 0,
              "final_evaluation": {"episodes": p["evaluation"]["episodes"],
                                   "mean_return": final[2], "std_return": final[3],
                                   "mean_length": final[4]},
              "threshold": threshold, "steps_to_threshold": reached, "cpu_s": round(cpu_s, 3)}
    with tempfile.TemporaryDirectory() as d:
        agent.save(os.path.join(d, "policy.json"))
        with open(os.path.join(d, "policy.json"), "rb") as f:
            policy = f.read()
    out.write("returns.csv", csv_text(["episode", "steps", "total_steps", "return"],
                                      [(k, n, t, repr(r)) for k, n, t, r in episodes]), inputs)
    out.write("evaluations.csv", csv_text(
        ["total_steps", "episode", "episodes", "mean_return", "std_return", "mean_length"],
        [(t, k, p["evaluation"]["episodes"], repr(m), repr(s), repr(n))
         for t, k, m, s, n in evaluations]), inputs)
    out.write("policy.json", policy, inputs)
    out.write("config.json", json.dumps(config, indent=2) + "\n", inputs)
    out.write("result.json", json.dumps(result, indent=2) + "\n", inputs)
    why = plot_learning_curve(out, env_id, [(t, r) for _, _, t, r in episodes],
                              [(t, m) for t, _, m, _, _ in evaluations], threshold)
    out.close()
    if why and not args.quiet:
        sys.stderr.write(f"{PROG}: warning: {why}\n")
    if not args.quiet:
        print(f"{env_id} {algo} seed {seed}: {result['total_steps']} steps in {len(episodes)} "
              f"episodes; greedy mean return {final[2]:.6g} over {p['evaluation']['episodes']} "
              f"episodes; threshold {threshold if threshold is not None else '-'} reached at "
              f"{reached if reached is not None else 'never'}; {args.out}")
    return 0


def evaluate(args):
    gym = import_gymnasium()
    d = args.dir
    if not os.path.isdir(d):
        raise UsageError(f"DIR {d}: not a folder")
    config_path, policy_path = os.path.join(d, "config.json"), os.path.join(d, "policy.json")
    c = read_config(config_path, "DIR")
    env_id = check_env_id(gym, c["env"], f"{config_path}: env")
    if c.get("gymnasium_version") != gym.__version__:
        sys.stderr.write(f"{PROG}: warning: {config_path}: trained with Gymnasium "
                         f"{c.get('gymnasium_version')!s:.40}, evaluated with {gym.__version__}\n")
    env = make_env(gym, env_id)
    code, mapping = presets.build(c["preset"], env, f"{config_path}: preset")
    setup = runner.Setup(c["preset"], code, mapping)
    read_text(policy_path, "DIR")  # a regular, readable file, before the parser sees it
    agent = _cac.load_agent(policy_path)
    if agent.obs_dim != code.units or agent.action_dim != mapping.action_dim:
        raise PresetError(f"{policy_path}: a learner of {agent.obs_dim} inputs and "
                          f"{agent.action_dim} outputs, not the preset's {code.units} and "
                          f"{mapping.action_dim}")
    agent.set_exploration(False)
    out = OutDir(d, "DIR", ["evaluation.json"], args.overwrite, [config_path, policy_path])
    returns, lengths = runner.evaluate(env, agent, setup, args.episodes, args.seed)
    line = json.dumps(runner.summary(env_id, returns, lengths, args.seed))
    out.write("evaluation.json", line + "\n", [config_path, policy_path])
    out.close()
    print(line)
    return 0
