#!/usr/bin/env python3
"""The classic-control table of docs/gymnasium.md (issue 32), end to end through the command line
`python3 -m cac train | evaluate`: the equal tuning budget of plan.json on its tuning seeds, the
picks by its rule (written into presets/gym/*.json), then the shipped presets on the final seeds,
never tuned on, each final learner evaluated over 100 deterministic episodes.

    PYTHONPATH=build/python:GYMNASIUM_DIR /usr/bin/python3 docs/data/gym/run.py \\
        [--stage tune|apply|final|table|all] [--work build/gym-table] [--jobs 2] [--envs ID,...]

Every run is a folder WORK/{tune,final}/ENV/LEARNER/[SETTING/]seed-S; a finished one (with its
evaluation.json) is skipped, so an interrupted stage resumes where it stopped. Writes into
docs/data/gym/: tune.csv, picks.json, final.csv (table.py turns them into table.md and the
figure).
"""

import argparse
import csv
import itertools
import json
import os
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(os.path.dirname(HERE)))
PRESETS = os.path.join(ROOT, "presets", "gym")
PY = sys.executable

RUN_FIELDS = ["env", "learner", "algo", "setting", "sets", "seed", "mean_return", "std_return",
              "ci95_low", "ci95_high", "mean_length", "reached_goal", "steps_to_goal",
              "episodes_to_goal", "episodes", "total_steps", "cpu_s"]


def load_plan():
    with open(os.path.join(HERE, "plan.json")) as f:
        return json.load(f)


def settings(spec, learner):
    """The grid of one learner on one environment: [(setting id, {key: value})], shared axes
    first, the learner's own last, in plan order."""
    rounds = [dict(spec["shared"])]
    if "round2" in spec:  # plan.json's round2_rule: the same grid with one axis extended
        rounds.append({**spec["shared"], **spec["round2"]})
    out = []
    for shared in rounds:
        axes = {**shared, **spec["own"][learner]}
        keys = list(axes)
        for values in itertools.product(*(axes[key] for key in keys)):
            out.append((f"s{len(out) + 1:02d}", dict(zip(keys, values))))
    return out


FAILURE = "failure.txt"  # a run that failed at run time (a diverged learner): a result too


def cac(*args):
    """python3 -m cac ARGS: True, or False after a runtime failure (exit 1); bad usage stops."""
    p = subprocess.run([PY, "-m", "cac", *map(str, args)], capture_output=True, text=True)
    if p.returncode == 1:
        return p.stderr.strip()
    if p.returncode != 0:
        raise RuntimeError(f"python3 -m cac {' '.join(map(str, args))}: {p.stderr.strip()}")
    return None


def finished(folder):
    return any(os.path.isfile(os.path.join(folder, f)) for f in ("evaluation.json", FAILURE))


def run(job):
    """One training run and its evaluation, unless finished (resume)."""
    folder, env, algo, seed, steps, sets, eval_seed, episodes = job
    if finished(folder):
        return folder
    failed = None
    if not os.path.isfile(os.path.join(folder, "result.json")):
        args = ["train", "--env", env, "--algo", algo, "--seed", seed, "--steps", steps, "--out",
                folder, "--quiet", "--overwrite"]
        for s in sets:
            args += ["--set", s]
        failed = cac(*args)
    if failed is None:
        failed = cac("evaluate", folder, "--episodes", episodes, "--seed", eval_seed,
                     "--overwrite")
    if failed is not None:
        with open(os.path.join(folder, FAILURE), "w") as f:
            f.write(failed + "\n")
    print(f"{'FAILED' if failed else 'done'} {folder}", flush=True)
    return folder


def execute(jobs, n):
    with ThreadPoolExecutor(max_workers=n) as pool:
        for _ in pool.map(run, jobs):
            pass


def row(folder, env, learner, algo, setting, sets, seed, goal):
    if os.path.isfile(os.path.join(folder, FAILURE)):
        with open(os.path.join(folder, FAILURE)) as f:
            why = f.read().strip()
        print(f"{folder}: {why}")
        return {"env": env, "learner": learner, "algo": algo, "setting": setting,
                "sets": " ".join(sets), "seed": seed, "mean_return": None, "std_return": None,
                "ci95_low": None, "ci95_high": None, "mean_length": None, "reached_goal": 0,
                "steps_to_goal": None, "episodes_to_goal": None, "episodes": None,
                "total_steps": None, "cpu_s": None}
    with open(os.path.join(folder, "evaluation.json")) as f:
        ev = json.load(f)
    with open(os.path.join(folder, "result.json")) as f:
        res = json.load(f)
    with open(os.path.join(folder, "evaluations.csv")) as f:
        checks = list(csv.DictReader(f))
    # the first greedy check at or above the goal: its total steps and training episodes
    first = next((c for c in checks if float(c["mean_return"]) >= goal), None)
    return {"env": env, "learner": learner, "algo": algo, "setting": setting,
            "sets": " ".join(sets), "seed": seed, "mean_return": ev["mean_return"],
            "std_return": ev["std_return"], "ci95_low": ev["ci95_return"][0],
            "ci95_high": ev["ci95_return"][1], "mean_length": ev["mean_length"],
            "reached_goal": int(ev["mean_return"] >= goal),
            "steps_to_goal": None if first is None else int(first["total_steps"]),
            "episodes_to_goal": None if first is None else int(first["episode"]),
            "episodes": res["episodes"], "total_steps": res["total_steps"], "cpu_s": res["cpu_s"]}


def write_rows(name, rows):
    with open(os.path.join(HERE, name), "w", newline="") as f:
        w = csv.DictWriter(f, RUN_FIELDS, lineterminator="\n")
        w.writeheader()
        for r in rows:
            w.writerow({k: ("" if r[k] is None else f"{r[k]:.6g}" if isinstance(r[k], float)
                            else r[k]) for k in RUN_FIELDS})


def set_texts(sets):
    return [f"{k}={json.dumps(v)}" for k, v in sets.items()]


def tune_jobs(plan, envs, work, learners=None):
    jobs, meta = [], []
    for env in envs:
        spec = plan["envs"][env]
        for learner, algo in spec["learners"].items():
            if learners is not None and learner not in learners:
                continue
            for setting, sets in settings(spec, learner):
                for seed in spec.get("tuning_seeds", plan["tuning_seeds"]):
                    folder = os.path.join(work, "tune", env, learner, setting, f"seed-{seed}")
                    jobs.append((folder, env, algo, seed, spec["steps"], set_texts(sets),
                                 plan["eval_seed_offset"] + seed, plan["eval_episodes"]))
                    meta.append((folder, env, learner, algo, setting, set_texts(sets), seed,
                                 spec["goal"]))
    return jobs, meta


def pick(rows):
    """plan.json's rule: most seeds reaching the goal, then the highest mean, then grid order."""
    by = {}
    for r in rows:
        by.setdefault((r["env"], r["learner"], r["setting"]), []).append(r)
    picks = {}
    for (env, learner, setting), rs in sorted(by.items()):
        # a failed run (diverged) counts as the worst mean
        means = [r["mean_return"] if r["mean_return"] is not None else float("-inf") for r in rs]
        key = (sum(r["reached_goal"] for r in rs), sum(means) / len(rs))
        best = picks.get((env, learner))
        if best is None or key > best["key"]:
            picks[(env, learner)] = {"setting": setting, "sets": rs[0]["sets"], "key": key,
                                     "seeds_reaching": key[0], "mean_return": key[1]}
    return {f"{e}/{lrn}": {k: v for k, v in p.items() if k != "key"}
            for (e, lrn), p in picks.items()}


def apply_picks(plan, envs):
    """Writes each pick into its environment's preset: the learner's keys and their provenance."""
    with open(os.path.join(HERE, "picks.json")) as f:
        picks = json.load(f)
    for env in envs:
        spec = plan["envs"][env]
        path = os.path.join(PRESETS, f"{env}.json")
        with open(path) as f:
            p = json.load(f)
        for learner, algo in spec["learners"].items():
            chosen = picks[f"{env}/{learner}"]
            entry = p["learner"]["presets"].setdefault(algo, {})
            keys = entry.setdefault("set", {})
            for text in chosen["sets"].split():
                k, _, v = text.partition("=")
                keys[k] = json.loads(v)
            seeds = spec.get("tuning_seeds", plan["tuning_seeds"])
            entry["provenance"] = {
                "tuned": True, "setting": chosen["setting"],
                "seeds": ", ".join(map(str, seeds)),
                "budget": plan["budget"] + f" ({spec['steps']} steps)",
                "tuning_result": f"{chosen['seeds_reaching']}/{len(seeds)} tuning "
                                 f"seeds reached {spec['goal']:g}; their mean {chosen['mean_return']:.1f}",
                "docs": "docs/gymnasium.md, Tuning"}
        p["provenance"] = {"tuned": True,
                           "seeds": ", ".join(map(str, spec.get("tuning_seeds",
                                                                plan["tuning_seeds"]))),
                           "budget": plan["budget"], "docs": "docs/gymnasium.md, " + env}
        with open(path, "w") as f:
            f.write(json.dumps(p, indent=2, ensure_ascii=False) + "\n")
        print(f"wrote {path}")


def final_jobs(plan, envs, work):
    jobs, meta = [], []
    for env in envs:
        spec = plan["envs"][env]
        entries = [(learner, algo, []) for learner, algo in spec["learners"].items()]
        for name, v in spec.get("variants", {}).items():
            entries.append((name, spec["learners"][v["learner"]], v["set"]))
        for learner, algo, sets in entries:
            for seed in plan["final_seeds"]:
                folder = os.path.join(work, "final", env, learner, f"seed-{seed}")
                jobs.append((folder, env, algo, seed, spec["steps"], sets,
                             plan["eval_seed_offset"] + seed, plan["eval_episodes"]))
                meta.append((folder, env, learner, algo, "preset", sets, seed, spec["goal"]))
    return jobs, meta


def write_curves(meta):
    """final-curves.csv: every final run's greedy checks (evaluations.csv), the checkpoint k
    being the k-th multiple of the check interval (0: before learning)."""
    with open(os.path.join(HERE, "final-curves.csv"), "w", newline="") as f:
        w = csv.writer(f, lineterminator="\n")
        w.writerow(["env", "learner", "seed", "checkpoint", "total_steps", "mean_return"])
        for folder, env, learner, _, _, _, seed, _ in meta:
            path = os.path.join(folder, "evaluations.csv")
            if not os.path.isfile(path):
                continue
            with open(path) as g:
                for k, c in enumerate(csv.DictReader(g)):
                    w.writerow([env, learner, seed, k, c["total_steps"],
                                f"{float(c['mean_return']):.6g}"])


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--stage", default="all", choices=["tune", "apply", "final", "table", "all"])
    ap.add_argument("--work", default=os.path.join(ROOT, "build", "gym-table"))
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--envs", help="a comma-separated subset of plan.json's environments")
    ap.add_argument("--learners", help="tune stage: a comma-separated subset (cac,pg,nocritic)")
    a = ap.parse_args()
    plan = load_plan()
    envs = a.envs.split(",") if a.envs else list(plan["envs"])
    if a.stage in ("tune", "all"):
        jobs, meta = tune_jobs(plan, envs, a.work, a.learners.split(",") if a.learners else None)
        execute(jobs, a.jobs)
        _, all_meta = tune_jobs(plan, list(plan["envs"]), a.work)
        rows = [row(*m) for m in all_meta if finished(m[0])]
        write_rows("tune.csv", rows)
        with open(os.path.join(HERE, "picks.json"), "w") as f:
            f.write(json.dumps(pick(rows), indent=2) + "\n")
    if a.stage in ("apply", "all"):
        apply_picks(plan, envs)
    if a.stage in ("final", "all"):
        jobs, meta = final_jobs(plan, envs, a.work)
        execute(jobs, a.jobs)
        _, all_meta = final_jobs(plan, list(plan["envs"]), a.work)
        write_rows("final.csv", [row(*m) for m in all_meta if finished(m[0])])
        write_curves(all_meta)
    if a.stage in ("table", "all"):
        subprocess.run([PY, os.path.join(HERE, "table.py"), "--work", a.work], check=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
