#!/usr/bin/env python3
"""The Pendulum-v1 study of docs/pendulum.md (issue 24, item 5), end to end, one process:
an equal tuning budget for the three learners (the same actor grid on the same seeds), the pick
by a rule fixed beforehand, then 5 seeds never tuned on, the untuned presets on those seeds, the
critic's horizon at CAC's pick, and the plots (gnuplot, the suite's plotter).

    PYTHONPATH=build/python /usr/bin/python3 docs/data/pendulum/run.py [--out docs/data/pendulum]

Writes into --out: tune.csv (every tuning run), tuning-table.md, final.csv and final-returns.csv
(the picks and the untuned presets on the final seeds), final-probe.csv (V and the mean action
of each final learner over (θ, θ̇)), horizon.csv (CAC's τ_c × λ at its pick, final seeds),
summary.md (the tables of docs/pendulum.md), learning_curves.png and value_map.png.
"""

import argparse
import csv
import itertools
import math
import os
import shutil
import subprocess
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "..", "examples"))
import pendulum_v1 as pv  # noqa: E402  (the example is the one implementation of a run)

GRID = (12, 7)  # the swing-up's θ and θ̇ axes (docs/swingup.md): 84 units
EPISODES = 500
TUNING_SEEDS = [1, 2]
FINAL_SEEDS = [11, 12, 13, 14, 15]  # never used in any tuning
# The budget, the same for every learner: its actor step × its exploration's stationary std.
ACTOR_STEPS = [1.0, 3.0, 10.0, 30.0, 100.0]
NOISE_STDS = [0.15, 0.3, 0.6]
# The critic's horizon at CAC's pick, on the final seeds (reported, never used to pick).
TAU_CS = [0.5, 1.0, 2.0, 5.0]  # [s]
LAMBDAS = [1.0, 0.9, 0.5]  # per 0.02 s (critic.bootstrap_dt_ref)
SMOOTH = 20  # episodes of the plotted moving mean (the goal's window)
# The anchor: a hand controller that knows Pendulum-v1's model (energy pumping, then a PD catch
# near upright), on starts of its own seed. Its gains are a first guess (kp 12 > 15/3 N m/rad
# makes upright stable: θ̈ = 15 sin θ + 3u); four other guesses gave the same mean within 0.2.
ANCHOR_EPISODES = 100
ANCHOR_SEED = 1000
ANCHOR_KP, ANCHOR_KD = 12.0, 3.0  # [N m/rad], [N m s/rad]
ANCHOR_CATCH = math.radians(30.0)  # [rad] the PD catch within this of upright
ANCHOR_PUMP = 10.0  # [N m/J] torque per joule of energy missing, in the swing's direction
POLE_INERTIA = 1.0 / 3.0  # [kg m²] m l²/3 of Pendulum-v1's rod (m 1 kg, l 1 m)
POLE_GRAVITY = 5.0  # [N m] m g l/2 (g 10 m/s²)


def rank_key(rows):
    """The pick rule, fixed before the runs: most tuning seeds reaching the goal, then the
    highest mean over the seeds of the last 20 episodes' mean return."""
    reached = sum(r["first"] is not None for r in rows)
    return (reached, float(np.mean([r["last20"] for r in rows])))


def run(gym, code, learner, seed, sets, label, returns_out=None, probe_out=None):
    returns, greedy, probe, cpu = pv.train(gym, learner, seed, EPISODES, code, sets)
    best, first, last = pv.window_stats(returns)
    row = {"setting": label, "learner": learner, "seed": seed,
           "sets": " ".join(f"{k}={v}" for k, v in sets.items()), "best20": best, "first": first,
           "last20": last, "greedy": greedy, "cpu_s": cpu}
    row.update(probe_summary(probe))
    if returns_out is not None:
        returns_out.extend((label, learner, seed, k + 1, r) for k, r in enumerate(returns))
    if probe_out is not None:
        probe_out.extend((label, learner, seed, *p) for p in probe)
    print(f"{label:<34} {seed:>3} best20 {best:8.1f} first {str(first or '-'):>4} last20 {last:8.1f} "
          f"greedy {greedy:8.1f} V(top) {row['v_top']:+.3f} V(hang) {row['v_hang']:+.3f} "
          f"a(+15°) {row['a_plus15']:+.2f} cpu {cpu:.1f}", flush=True)
    return row


def probe_summary(probe):
    """V upright and hanging at rest, and the mean action at ±15° at rest (a catch pushes back:
    θ̈ = 15 sin θ + 3u on Pendulum-v1, so the catch's torque at +15° is negative)."""
    def at(theta_deg):
        theta = math.radians(theta_deg)
        best = min(probe, key=lambda p: (abs(math.remainder(p[0] - theta, 2 * math.pi)), abs(p[1])))
        return best

    return {"v_top": at(0)[2], "v_hang": at(180)[2], "a_plus15": at(15)[3], "a_minus15": at(-15)[3]}


FIELDS = ["setting", "learner", "seed", "sets", "best20", "first", "last20", "greedy", "v_top",
          "v_hang", "a_plus15", "a_minus15", "cpu_s"]


def write_csv(path, header, rows):
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(header)
        for r in rows:
            w.writerow([fmt(r[k]) for k in header] if isinstance(r, dict) else [fmt(v) for v in r])


def fmt(v):
    if v is None:
        return ""
    if isinstance(v, float):
        return f"{v:.6g}"
    return str(v)


def tune(gym, code):
    rows, picks, table = [], {}, []
    for learner in pv.LEARNERS:
        best = None
        for step, std in itertools.product(ACTOR_STEPS, NOISE_STDS):
            sets = {"actor.learning_rate": step, "actor.noise_std": std}
            label = f"{learner} step {step:g} std {std:g}"
            seed_rows = [run(gym, code, learner, s, sets, label) for s in TUNING_SEEDS]
            rows.extend(seed_rows)
            key = rank_key(seed_rows)
            table.append((learner, step, std, seed_rows, key))
            if best is None or key > best[0]:
                best = (key, sets, label)
        picks[learner] = best
    return rows, picks, table


def tuning_markdown(table, picks):
    out = ["| learner | actor step | noise std | seeds 1, 2: best 20-episode mean | first ≥ −300 | "
           "last-20 mean | greedy mean |", "|---|---:|---:|---|---|---|---|"]
    for learner, step, std, rows, _ in table:
        pick = picks[learner][1] == {"actor.learning_rate": step, "actor.noise_std": std}
        cell = lambda k, f: ", ".join(f(r[k]) for r in rows)  # noqa: E731
        out.append(f"| {'**' + learner + '**' if pick else learner} | {step:g} | {std:g} | "
                   f"{cell('best20', lambda v: f'{v:.0f}')} | {cell('first', lambda v: str(v or '–'))} | "
                   f"{cell('last20', lambda v: f'{v:.0f}')} | {cell('greedy', lambda v: f'{v:.0f}')} |")
    return "\n".join(out) + "\n"


def final_markdown(rows):
    out = ["| learner (setting) | seeds reaching the goal | best 20-episode mean, per seed | "
           "episode where −300 was first reached | last-20 mean | greedy mean | V upright / hanging | "
           "a at +15° / −15° |", "|---|---|---|---|---|---|---|---|"]

    def each(rs, key, form="{:.0f}"):
        return ", ".join("–" if r[key] is None else form.format(r[key]) for r in rs)

    def mean(rs, key):
        return float(np.mean([r[key] for r in rs]))

    for label in dict.fromkeys(r["setting"] for r in rows):
        rs = [r for r in rows if r["setting"] == label]
        reached = sum(r["first"] is not None for r in rs)
        out.append(f"| {label} | {reached}/{len(rs)} | {each(rs, 'best20')} | {each(rs, 'first', '{}')} | "
                   f"{each(rs, 'last20')} (mean {mean(rs, 'last20'):.0f}) | {each(rs, 'greedy')} | "
                   f"{mean(rs, 'v_top'):+.2f} / {mean(rs, 'v_hang'):+.2f} | "
                   f"{mean(rs, 'a_plus15'):+.2f} / {mean(rs, 'a_minus15'):+.2f} |")
    return "\n".join(out) + "\n"


def plot(out, returns):
    """learning_curves.png: the 20-episode moving mean of every final run; value_map.png: V and
    the mean action of CAC's first final seed (gnuplot; skipped, with a note, without it)."""
    if not shutil.which("gnuplot"):
        print("run.py: gnuplot not found: no plots (the CSV files are the result)")
        return
    curves = os.path.join(out, "curves.dat")
    labels = list(dict.fromkeys(r[0] for r in returns))
    with open(curves, "w") as f:
        for label in labels:
            for seed in FINAL_SEEDS:
                r = np.array([x[4] for x in returns if x[0] == label and x[2] == seed])
                if not len(r):
                    continue
                m = np.convolve(r, np.ones(SMOOTH) / SMOOTH, mode="valid")
                f.write(f"# {label} seed {seed}\n")
                for k, v in enumerate(m):
                    f.write(f"{k + SMOOTH} {v:.3f}\n")
                f.write("\n\n")
    colours = ["#1b9e77", "#d95f02", "#7570b3"]
    plots, index = [], 0
    for li, label in enumerate(labels):
        for si, _ in enumerate(FINAL_SEEDS):
            title = f"title '{label}'" if si == 0 else "notitle"
            plots.append(f"'{curves}' index {index} with lines lc rgb '{colours[li % len(colours)]}' {title}")
            index += 1
    script = f"""set terminal pngcairo size 1100,650 font ',11'
set output '{os.path.join(out, 'learning_curves.png')}'
set title 'Pendulum-v1: {SMOOTH}-episode mean return, seeds {FINAL_SEEDS[0]}-{FINAL_SEEDS[-1]} (never tuned on)'
set xlabel 'episode'; set ylabel 'mean return over the last {SMOOTH} episodes'
set yrange [-1600:0]; set key bottom right; set grid
set arrow from graph 0, first -300 to graph 1, first -300 nohead dt 2 lc rgb 'black'
set label 'goal -300' at graph 0.01, first -260
plot {', '.join(plots)}
"""
    subprocess.run(["gnuplot"], input=script, text=True, check=True)
    os.remove(curves)


def plot_value_map(out, probe, label, seed):
    if not shutil.which("gnuplot"):
        return
    data = os.path.join(out, "map.dat")
    rows = [p for p in probe if p[0] == label and p[2] == seed]
    # θ = -180° again at +180° (the same state), so that the map's last column is drawn
    rows += [(*p[:3], math.pi, *p[4:]) for p in rows if p[3] == min(q[3] for q in rows)]
    with open(data, "w") as f:
        last = None
        for p in sorted(rows, key=lambda p: (p[3], p[4])):
            if last is not None and p[3] != last:
                f.write("\n")
            f.write(f"{math.degrees(p[3]):.1f} {p[4]:.3f} {p[5]:.5f} {p[6]:.5f}\n")
            last = p[3]
    script = f"""set terminal pngcairo size 1200,500 font ',11'
set output '{os.path.join(out, 'value_map.png')}'
set multiplot layout 1,2 title '{label}, seed {seed}, after {EPISODES} episodes (θ = 0 upright)'
set xlabel 'θ [deg]'; set ylabel 'θdot [rad/s]'; set view map; set pm3d map
set palette defined (-1 'blue', 0 'white', 1 'red')
set title 'critic V(θ, θdot) [reward units: +τ_c resting upright]'; set cbrange [-2.5:2.5]
splot '{data}' using 1:2:3 with pm3d notitle
set title 'mean action a (torque 2a N m)'; set cbrange [-1:1]
splot '{data}' using 1:2:4 with pm3d notitle
unset multiplot
"""
    subprocess.run(["gnuplot"], input=script, text=True, check=True)
    os.remove(data)


def hand_controller(obs):
    """The anchor's torque [N m]: the energy E (0 upright at rest) pumped up to 0, then the catch."""
    c, s, w = obs
    theta = math.atan2(s, c)
    if abs(theta) < ANCHOR_CATCH:
        u = -(ANCHOR_KP * theta + ANCHOR_KD * w)
    else:
        energy = 0.5 * POLE_INERTIA * w * w + POLE_GRAVITY * (c - 1.0)
        u = -ANCHOR_PUMP * energy * math.copysign(1.0, w) if w != 0 else pv.MAX_TORQUE
    return max(-pv.MAX_TORQUE, min(pv.MAX_TORQUE, u))


def anchor(gym):
    """The hand controller's mean and worst return over ANCHOR_EPISODES random starts."""
    env = gym.make("Pendulum-v1")
    env.reset(seed=ANCHOR_SEED)
    returns = []
    for _ in range(ANCHOR_EPISODES):
        obs, _ = env.reset()
        total, done = 0.0, False
        while not done:
            obs, r, terminated, truncated, _ = env.step(np.array([hand_controller(obs)]))
            total += r
            done = terminated or truncated
        returns.append(total)
    env.close()
    return float(np.mean(returns)), float(np.min(returns))


def held_markdown(returns):
    """After a run first reached the goal: the share of its later 20-episode windows still at
    or above it and the worst of them; and every run's mean over its last 100 episodes."""
    out = ["| learner (setting) | per seed: windows ≥ −300 after the first, worst window | "
           "mean of the last 100 episodes, per seed |", "|---|---|---|"]
    for label in dict.fromkeys(r[0] for r in returns):
        held, last100 = [], []
        for seed in FINAL_SEEDS:
            r = np.array([x[4] for x in returns if x[0] == label and x[2] == seed])
            means = np.convolve(r, np.ones(pv.GOAL_WINDOW) / pv.GOAL_WINDOW, mode="valid")
            hit = np.nonzero(means >= pv.GOAL_RETURN)[0]
            after = means[hit[0]:] if len(hit) else None
            held.append("–" if after is None else
                        f"{100 * np.mean(after >= pv.GOAL_RETURN):.0f}% ({after.min():.0f})")
            last100.append(f"{r[-100:].mean():.0f}")
        out.append(f"| {label} | {', '.join(held)} | {', '.join(last100)} |")
    return "\n".join(out) + "\n"


def redraw(out):
    """The plots again from the stored CSVs (the picks are the final rows not named untuned)."""
    def read(name, numeric):
        with open(os.path.join(out, name)) as f:
            rows = list(csv.reader(f))[1:]
        return [(r[0], r[1], int(r[2]), *map(float, r[3:])) for r in rows if numeric]

    returns = [r for r in read("final-returns.csv", True) if "untuned" not in r[0]]
    returns = [(*r[:3], int(r[3]), r[4]) for r in returns]
    probe = read("final-probe.csv", True)
    plot(out, returns)
    cac_label = next(r[0] for r in returns if r[1] == "cac")
    plot_value_map(out, probe, cac_label, FINAL_SEEDS[0])
    return 0


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--out", default=HERE)
    p.add_argument("--plots-only", action="store_true",
                   help="redraw the plots from final-returns.csv and final-probe.csv in --out")
    a = p.parse_args()
    if a.plots_only:
        return redraw(a.out)
    gym = pv.import_gymnasium()
    if gym is None:
        print("run.py: needs gymnasium: `pip install gymnasium` (docs/gymnasium.md)",
              file=sys.stderr)
        return 2
    os.makedirs(a.out, exist_ok=True)
    code = pv.make_code(GRID)

    tune_rows, picks, table = tune(gym, code)
    write_csv(os.path.join(a.out, "tune.csv"), FIELDS, tune_rows)
    with open(os.path.join(a.out, "tuning-table.md"), "w") as f:
        f.write(tuning_markdown(table, picks))

    final_rows, returns, probe = [], [], []
    for learner, (_, sets, label) in picks.items():
        for seed in FINAL_SEEDS:
            final_rows.append(run(gym, code, learner, seed, sets, label, returns, probe))
    for learner in pv.LEARNERS:  # zero tuning: the presets' swing-up sections as they are
        for seed in FINAL_SEEDS:
            final_rows.append(run(gym, code, learner, seed, {}, f"{learner} untuned", returns, probe))
    write_csv(os.path.join(a.out, "final.csv"), FIELDS, final_rows)
    write_csv(os.path.join(a.out, "final-returns.csv"), ["setting", "learner", "seed", "episode", "return"], returns)
    write_csv(os.path.join(a.out, "final-probe.csv"),
              ["setting", "learner", "seed", "theta", "theta_dot", "value", "action"], probe)

    horizon_rows = []
    cac_sets = picks["cac"][1]
    for tau_c, lam in itertools.product(TAU_CS, LAMBDAS):
        sets = {**cac_sets, "tau_c": tau_c, "critic.bootstrap_lambda": lam}
        label = f"cac tau_c {tau_c:g} lambda {lam:g}"
        horizon_rows.extend(run(gym, code, "cac", s, sets, label) for s in FINAL_SEEDS)
    write_csv(os.path.join(a.out, "horizon.csv"), FIELDS, horizon_rows)

    with open(os.path.join(a.out, "summary.md"), "w") as f:
        f.write(f"# Pendulum-v1 (docs/pendulum.md): {EPISODES} episodes, grid {GRID[0]}x{GRID[1]}\n\n")
        f.write("## Picks (tuning seeds " + ", ".join(map(str, TUNING_SEEDS)) + ")\n\n")
        for learner, (key, sets, label) in picks.items():
            f.write(f"- {learner}: {label} (seeds reaching the goal {key[0]}/2, mean last-20 {key[1]:.1f})\n")
        f.write("\n## Final seeds " + ", ".join(map(str, FINAL_SEEDS)) + "\n\n")
        f.write(final_markdown(final_rows))
        f.write("\n## CAC's critic horizon at its pick (final seeds; not used to pick)\n\n")
        f.write(final_markdown(horizon_rows))
        mean, worst = anchor(gym)
        f.write(f"\n## Anchor: a hand controller that knows the model\n\nEnergy pumping, then a PD "
                f"catch within 30°: mean return {mean:.1f} over {ANCHOR_EPISODES} random starts "
                f"(seed {ANCHOR_SEED}), worst {worst:.1f}.\n")
        f.write("\n## Holding the goal (final seeds)\n\n")
        f.write(held_markdown(returns))
    plot(a.out, [r for r in returns if "untuned" not in r[0]])
    plot_value_map(a.out, probe, picks["cac"][2], FINAL_SEEDS[0])
    return 0


if __name__ == "__main__":
    sys.exit(main())
