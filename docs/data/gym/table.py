#!/usr/bin/env python3
"""The tables and the figure of docs/gymnasium.md from the files run.py wrote (plan.json,
tune.csv, picks.json, final.csv, final-curves.csv) and rl-baselines3-zoo's published scores
(zoo.csv): per environment, seeds reaching the goal (Wilson 95%), the score over seeds (mean with
a percentile bootstrap 95% interval, median, range), the steps to the goal, CAC against PG and
the critic-off actor (Fisher's exact test on the counts, the difference of mean scores with its
bootstrap interval), and the zoo beside them.

    /usr/bin/python3 docs/data/gym/table.py      # writes table.md, tuning-table.md, curves.png
"""

import csv
import json
import math
import os
import shutil
import subprocess
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
Z95 = 1.959963984540054
RESAMPLES = 10_000
BOOTSTRAP_SEED = 20_240_032  # any fixed number: the same files give the same intervals
LABELS = {"cac": "CAC", "pg": "PG", "nocritic": "critic off"}


def read_csv(name):
    path = os.path.join(HERE, name)
    if not os.path.isfile(path):
        return []
    with open(path) as f:
        return list(csv.DictReader(f))


def wilson(k, n):
    if n == 0:
        return float("nan"), float("nan")
    p = k / n
    d = 1 + Z95**2 / n
    c = (p + Z95**2 / (2 * n)) / d
    h = Z95 * math.sqrt(p * (1 - p) / n + Z95**2 / (4 * n * n)) / d
    return max(0.0, c - h), min(1.0, c + h)


def fisher(k1, n1, k2, n2):
    """Two-sided Fisher exact test of k1/n1 against k2/n2 (the probabilities of every table with
    the same margins that are no more likely than the observed one)."""
    total, hits = n1 + n2, k1 + k2

    def prob(a):
        return math.comb(n1, a) * math.comb(n2, hits - a) / math.comb(total, hits)

    lo, hi = max(0, hits - n2), min(hits, n1)
    p0 = prob(k1)
    return min(1.0, sum(prob(a) for a in range(lo, hi + 1) if prob(a) <= p0 * (1 + 1e-9)))


def bootstrap_mean(values, rng):
    v = np.asarray(values, dtype=float)
    means = v[rng.integers(0, len(v), size=(RESAMPLES, len(v)))].mean(axis=1)
    return tuple(np.percentile(means, [2.5, 97.5]))


def bootstrap_diff(a, b, rng):
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    da = a[rng.integers(0, len(a), size=(RESAMPLES, len(a)))].mean(axis=1)
    db = b[rng.integers(0, len(b), size=(RESAMPLES, len(b)))].mean(axis=1)
    return tuple(np.percentile(da - db, [2.5, 97.5]))


def fmt(v, digits=1):
    return "–" if v is None or (isinstance(v, float) and math.isnan(v)) else f"{v:.{digits}f}"


def bootstrap_median(values, rng):
    """Percentile bootstrap 95% interval of the median over seeds; a seed that never reached
    the goal is +inf (beyond the budget), so a bound may be +inf."""
    v = np.asarray(values, dtype=float)
    meds = np.median(v[rng.integers(0, len(v), size=(RESAMPLES, len(v)))], axis=1)
    return tuple(np.percentile(meds, [2.5, 97.5], method="lower"))


def to_goal_text(values, budget_text, unit, rng):
    """Median over seeds of the steps (or episodes) to the goal with its bootstrap interval (a
    seed that never reached it counts as beyond the budget), and the range of those that did."""
    reached = sorted(v for v in values if v is not None)
    censored = [v if v is not None else math.inf for v in values]
    if not censored:
        return "–"

    def show(x):
        return f"> {budget_text}" if math.isinf(x) else f"{x / unit:.0f}{'k' if unit > 1 else ''}"

    med = float(np.median(censored))
    lo, hi = bootstrap_median(censored, rng)
    rng_text = f"{show(reached[0])} – {show(reached[-1])}" if reached else "never"
    return f"{show(med)} [{show(lo)}, {show(hi)}] ({rng_text})"


def learner_rows(plan, rows, env, rng):
    spec = plan["envs"][env]
    names = list(spec["learners"]) + list(spec.get("variants", {}))
    out, by = [], {}
    for name in names:
        rs = [r for r in rows if r["env"] == env and r["learner"] == name]
        if not rs:
            continue
        scores = [float(r["mean_return"]) if r["mean_return"] else math.nan for r in rs]
        ok = [s for s in scores if not math.isnan(s)]
        k = sum(int(r["reached_goal"]) for r in rs)
        by[name] = (k, len(rs), ok)
        lo, hi = wilson(k, len(rs))
        blo, bhi = bootstrap_mean(ok, rng) if ok else (math.nan, math.nan)
        steps = [int(r["steps_to_goal"]) if r["steps_to_goal"] else None for r in rs]
        eps = [int(r["episodes_to_goal"]) if r.get("episodes_to_goal") else None for r in rs]
        label = LABELS.get(name, name)
        budget_k = f"{spec['steps'] // 1000}k"
        out.append(f"| {label} (`{rs[0]['algo']}`) | **{k}/{len(rs)}** [{lo:.2f}, {hi:.2f}] | "
                   f"{fmt(np.mean(ok) if ok else None)} [{fmt(blo)}, {fmt(bhi)}] | "
                   f"{fmt(float(np.median(ok)) if ok else None)} ({fmt(min(ok) if ok else None)} – "
                   f"{fmt(max(ok) if ok else None)}) | "
                   f"{to_goal_text(steps, budget_k, 1000, rng)} | "
                   f"{to_goal_text(eps, 'budget', 1, rng)} |"
                   + ("" if len(ok) == len(rs) else f" {len(rs) - len(ok)} diverged |"))
    return out, by


def comparisons(by, rng):
    out = []
    if "cac" not in by:
        return out
    k1, n1, s1 = by["cac"]
    for other in ("pg", "nocritic"):
        if other not in by:
            continue
        k2, n2, s2 = by[other]
        lo, hi = bootstrap_diff(s1, s2, rng) if s1 and s2 else (math.nan, math.nan)
        out.append(f"CAC vs {LABELS[other]}: {k1}/{n1} against {k2}/{n2}, Fisher p = "
                   f"{fisher(k1, n1, k2, n2):.3g}; mean score difference "
                   f"{np.mean(s1) - np.mean(s2):+.1f} [{lo:+.1f}, {hi:+.1f}]")
    return out


def zoo_rows(env):
    return [f"| rl-baselines3-zoo {r['algo'].upper()} (one run, tuned) | – | {r['mean_reward']} "
            f"(± {r['std_reward']} over episodes) | – | budget {r['n_timesteps']} | – |"
            for r in read_csv("zoo.csv") if r["env"] == env]


def tuning_markdown(plan, tune, picks):
    out = []
    for env, spec in plan["envs"].items():
        seeds = spec.get("tuning_seeds", plan["tuning_seeds"])
        out.append(f"\n## {env} ({spec['steps']} steps, goal {spec['goal']:g}, tuning seeds "
                   f"{', '.join(map(str, seeds))})\n")
        out.append("| learner | setting | keys | seeds reaching | mean return per tuning seed |")
        out.append("|---|---|---|---|---|")
        for learner in spec["learners"]:
            pick = picks.get(f"{env}/{learner}", {}).get("setting")
            settings = sorted({r["setting"] for r in tune if r["env"] == env
                               and r["learner"] == learner})
            for s in settings:
                rs = [r for r in tune if r["env"] == env and r["learner"] == learner
                      and r["setting"] == s]
                keys = rs[0]["sets"].replace("agent.", "")
                mark = "**" if s == pick else ""
                out.append(f"| {mark}{LABELS[learner]}{mark} | {s} | {keys} | "
                           f"{sum(int(r['reached_goal']) for r in rs)}/{len(rs)} | "
                           f"{', '.join(fmt(float(r['mean_return']) if r['mean_return'] else None, 0) for r in rs)} |")
    return "\n".join(out) + "\n"


def plot(plan):
    """curves.png: per environment, the mean over the final seeds of the greedy checks (5
    episodes every 10k steps) against the steps, one line per learner, the goal dashed."""
    curves = read_csv("final-curves.csv")
    if not curves or not shutil.which("gnuplot"):
        print("table.py: no final-curves.csv or no gnuplot: no curves.png")
        return
    envs = [e for e in plan["envs"] if any(c["env"] == e for c in curves)]  # with final runs
    lines = ["set terminal pngcairo size 1500,900 font ',10'", "set output 'curves.png'",
             "set multiplot layout 2,3", "set key bottom right", "set grid",
             "set xlabel 'steps'", "set ylabel 'greedy mean return (5 episodes), mean over seeds'"]
    blocks = []
    for env in envs:
        spec = plan["envs"][env]
        lines.append(f"set title '{env}'")
        plots = []
        for learner in spec["learners"]:
            rs = [c for c in curves if c["env"] == env and c["learner"] == learner]
            by = {}
            for c in rs:
                by.setdefault(int(c["checkpoint"]), []).append(float(c["mean_return"]))
            if not by:
                continue
            every = spec.get("every_steps", 10000)
            blocks.append([f'"{LABELS[learner]}"'] + [f"{k * every} {np.mean(v):.6g}"
                                                     for k, v in sorted(by.items())] + ["e"])
            plots.append("'-' using 1:2 with lines lw 2 title columnheader")
        blocks.append(['"goal"', f"0 {spec['goal']}", f"{spec['steps']} {spec['goal']}", "e"])
        plots.append("'-' using 1:2 with lines dt 2 lc rgb 'black' title columnheader")
        lines.append("plot " + ", ".join(plots))
        lines.extend(sum(blocks, []))
        blocks = []
    lines.append("unset multiplot")
    subprocess.run(["gnuplot"], input="\n".join(lines) + "\n", text=True, check=True, cwd=HERE)


def main():
    with open(os.path.join(HERE, "plan.json")) as f:
        plan = json.load(f)
    final, tune = read_csv("final.csv"), read_csv("tune.csv")
    picks = {}
    if os.path.isfile(os.path.join(HERE, "picks.json")):
        with open(os.path.join(HERE, "picks.json")) as f:
            picks = json.load(f)
    out = ["# The classic-control table (docs/gymnasium.md): final seeds "
           f"{plan['final_seeds'][0]}–{plan['final_seeds'][-1]}, never tuned on\n",
           "Score: the final learner's mean return over 100 deterministic episodes (exploration "
           "off, no learning), per seed; a seed reaches the goal when its score does. Steps and "
           "training episodes to the goal: at the first greedy check (5 episodes at the first "
           "episode end past every 10k steps) at or above it, an earlier and noisier reading "
           "than the score; median over seeds (a seed that never reached it counts as beyond "
           "the budget) with a percentile bootstrap 95% interval, and the range of those that "
           "did.\n"]
    for k, (env, spec) in enumerate(plan["envs"].items()):
        # a stream per environment: one environment's rows never move another's intervals
        rng = np.random.default_rng([BOOTSTRAP_SEED, k])
        out.append(f"\n## {env}: goal {spec['goal']:g} within {spec['steps']:,} steps\n")
        out.append("| learner | seeds reaching the goal [Wilson 95%] | score, mean over seeds "
                   "[bootstrap 95%] | median (min – max) | steps to the goal, median [bootstrap 95%] "
                   "(range) | training episodes to the goal, median [bootstrap 95%] (range) |")
        out.append("|---|---|---|---|---|---|")
        rows, by = learner_rows(plan, final, env, rng)
        if not rows:
            out.append("| no final runs (docs/gymnasium.md: the tuning was not finished) "
                       "| – | – | – | – | – |")
        out.extend(rows + zoo_rows(env))
        out.append("")
        out.extend(f"- {c}" for c in comparisons(by, rng))
    with open(os.path.join(HERE, "table.md"), "w") as f:
        f.write("\n".join(out) + "\n")
    with open(os.path.join(HERE, "tuning-table.md"), "w") as f:
        f.write("# Tuning (docs/gymnasium.md): every setting run, on its environment's tuning "
                "seeds; the pick in bold\n")
        f.write(tuning_markdown(plan, tune, picks))
    plot(plan)
    return 0


if __name__ == "__main__":
    sys.exit(main())
