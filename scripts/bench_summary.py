#!/usr/bin/python3
"""Turns the raw output of scripts/bench.sh (OUT/*.json, sweeps.txt, ...) into the Markdown
tables of BENCHMARKS.md. Usage: bench_summary.py OUT"""
import glob
import json
import os
import statistics
import sys

out = sys.argv[1]


COUNTERS = {}  # name -> {counter: [value per repetition]}: bytes per world, per trial, ...


def per_item_ns(path):
    """name -> list of ns per item (one per repetition) from a Google Benchmark JSON file."""
    res = {}
    with open(path) as f:
        data = json.load(f)
    unit_ns = {"ns": 1.0, "us": 1e3, "ms": 1e6, "s": 1e9}
    for b in data["benchmarks"]:
        if b.get("run_type") != "iteration":
            continue
        if "items_per_second" in b:
            ns = 1e9 / b["items_per_second"]
        else:  # one item per iteration (a rendered frame, a whole episode)
            ns = b["real_time"] * unit_ns[b.get("time_unit", "ns")]
        name = b["run_name"].removesuffix("/real_time")
        res.setdefault(name, []).append(ns)
        for c in ("bytes_per_world", "bytes_per_trial", "steps_per_trial"):
            if c in b:
                COUNTERS.setdefault(name, {}).setdefault(c, []).append(b[c])
    return res


def fmt(ns):
    if ns >= 1e6:
        return f"{ns / 1e6:.2f} ms"
    if ns >= 1e3:
        return f"{ns / 1e3:.3f} µs"
    return f"{ns:.1f} ns"


def spread(xs):
    return f"{fmt(statistics.median(xs))} ({fmt(min(xs))} – {fmt(max(xs))})"


def read(name):
    path = os.path.join(out, name)
    return open(path).read().strip() if os.path.exists(path) else ""


print(f"Machine: {read('machine.txt')}\n")
print("Load average (1, 5, 15 min) at each stage:\n")
for line in read("load.txt").splitlines():
    print(f"- {line}")
print()

micro = {}
for name in ("sim", "core", "trial", "cues", "render"):
    path = os.path.join(out, name + ".json")
    if os.path.exists(path):
        micro.update(per_item_ns(path))
print("| benchmark | median per item (min – max over repetitions) |\n|---|---|")
for k, v in micro.items():
    print(f"| `{k}` | {spread(v)} |")
print()
if COUNTERS:
    print("| benchmark | counter | median (min – max) |\n|---|---|---|")
    for k, cs in COUNTERS.items():
        for c, xs in cs.items():
            print(f"| `{k}` | {c} | {statistics.median(xs):.1f} ({min(xs):.1f} – {max(xs):.1f}) |")
    print()

ratios = []
if "BM_BulletForce" in micro and "BM_AnalyticForce/SemiImplicit" in micro:
    b = statistics.median(micro["BM_BulletForce"])
    a = statistics.median(micro["BM_AnalyticForce/SemiImplicit"])
    ratios.append(("Bullet force step / analytic force step (same run, interleaved)", b / a))

bullet, train, task, pg = [], [], [], []
for r in sorted(glob.glob(os.path.join(out, "pair_bullet_*.json"))):
    idx = r.rsplit("_", 1)[1].removesuffix(".json")
    bb = per_item_ns(r)["BM_BulletForce"][0]
    tt = per_item_ns(os.path.join(out, f"pair_train_{idx}.json"))
    bullet.append(bb)
    train.append(tt["BM_Train/cac_bullet"][0])
    pg.append(tt["BM_Train/pg_bullet"][0])
    task.append(tt["BM_TaskBullet"][0])
if bullet:
    print("Alternating rounds (one repetition of each per round):\n")
    print("| per step | median (min – max) |\n|---|---|")
    print(f"| bare Bullet step `BM_BulletForce` | {spread(bullet)} |")
    print(f"| task step (Bullet + reward, termination, observation) `BM_TaskBullet` | {spread(task)} |")
    print(f"| full CAC control step `BM_Train/cac_bullet` | {spread(train)} |")
    print(f"| full PG control step `BM_Train/pg_bullet` | {spread(pg)} |")
    print()
    per_round = [t / b for t, b in zip(train, bullet)]
    ratios.append(("full CAC control step / bare Bullet step (median of per-round ratios)",
                   statistics.median(per_round)))
    ratios.append(("task step / bare Bullet step",
                   statistics.median([t / b for t, b in zip(task, bullet)])))
    # Within one process, so robust to the VM changing speed between the two programs.
    ratios.append(("full CAC control step / task step (same process, median over rounds)",
                   statistics.median([t / k for t, k in zip(train, task)])))

sweeps = {}
for line in read("sweeps.txt").splitlines():
    parts = line.split()
    sweeps[parts[0]] = (float(parts[1]), " ".join(parts[2:]))
if sweeps:
    print("| sweep | wall time | load at the end |\n|---|---|---|")
    for k, (t, ld) in sweeps.items():
        print(f"| {k} | {t:.1f} s | {ld} |")
    print()
    if "threads1" in sweeps and "threads2" in sweeps:
        ratios.append(("sweep speed-up, 2 threads / 1", sweeps["threads1"][0] / sweeps["threads2"][0]))
    if "ranks1" in sweeps and "ranks2" in sweeps:
        ratios.append(("sweep speed-up, 2 ranks / 1", sweeps["ranks1"][0] / sweeps["ranks2"][0]))
    for name in ("threads1", "ranks2"):
        csv = os.path.join(out, f"sweep_{name}", "trials.csv")
        if os.path.exists(csv):
            walls = [float(l.split(",")[8]) for l in open(csv).read().splitlines()[1:]]
            print(f"Per-trial wall_s ({name}): n = {len(walls)}, mean {statistics.mean(walls):.3f} s, "
                  f"median {statistics.median(walls):.3f} s, min {min(walls):.3f} s, "
                  f"max {max(walls):.3f} s, sum {sum(walls):.1f} s\n")

video = read("video.txt")
if video:
    print("Video of a 10 s, 50 fps episode (`cac render --policy`, 640×480), alternating rounds:\n")
    print("| variant | wall times [s] | median |\n|---|---|---|")
    runs = {}
    for line in video.splitlines():
        name, secs = line.split()[:2]
        runs.setdefault(name, []).append(float(secs))
    for name, xs in runs.items():
        print(f"| {name} | {', '.join(f'{x:.1f}' for x in xs)} | {statistics.median(xs):.1f} s |")
    print()

print("| ratio (side by side) | value |\n|---|---|")
for k, v in ratios:
    print(f"| {k} | {v:.2f}× |")
print()

prof = read("profile.txt")
if prof:
    print("perf profile of the learning loop, a 12-trial `cac sweep` (self time, symbols ≥ 1.5 %):\n")
    print("```")
    print(prof)
    print("```")
