#!/usr/bin/python3
"""Speed and memory of cac.CartPoleVectorEnv against Gymnasium's numpy-vectorized
CartPoleVectorEnv (gymnasium.make_vec("CartPole-v1", vectorization_mode="vector_entry_point")),
side by side in one process: every contender steps in every round, the rounds alternate, and
each ratio is taken inside a round, then its median over the rounds. CPU time of step() from
Python (time.process_time; all threads of the process), wall time beside it for the threaded
env; the bare Bullet step (bench/sim_bench BM_BulletForce, CPU time) runs between the rounds.

    PYTHONPATH=build/python[:GYMNASIUM_SRC] /usr/bin/python3 bench/vector_bench.py \\
        [--rounds 5] [--sizes 1,16,64,256,1024,4096] [--sim-bench build/bench/sim_bench]
    ... bench/vector_bench.py --memory      # bytes per environment (fresh interpreters)
    ... bench/vector_bench.py --ref REF/build/python [--ref-bullet-sizes 1024]
                                      # this build against another's module

Every contender runs Gymnasium CartPole-v1's task: explicit Euler at 0.02 s (Bullet:
semi-implicit, the only Euler it has), +-10 N, 12 degrees, a fixed +-2.4 m track, starts in
+-0.05, the 4-vector observation, no noise, 500-step episodes, and the same random actions (a
push of -1 or +1 per environment, drawn per round): episodes end after some tens of steps, so
auto-reset is part of what is timed, as in training. Prints Markdown.
"""

import argparse
import json
import math
import os
import statistics
import subprocess
import sys
import time

import numpy as np

import cac

try:
    import gymnasium
except ImportError:
    gymnasium = None

CPU = time.process_time
WALL = time.perf_counter
# CartPole-v1's task in cac's keys (the start range 0.05 rad is 2.8648 degrees).
GYM_TASK = dict(task="paper2014", dt=0.02, integrator="euler", actuation="force", f_max=10.0,
                fail_theta_deg=12.0, track="absolute", fail_x=2.4, obs_noise_std=0.0,
                observe_cart=True, init_theta_deg=math.degrees(0.05), init_x=0.05,
                init_x_dot=0.05, init_theta_dot=0.05, success_steps=500)
BULLET_TASK = dict(GYM_TASK, integrator="semi-implicit")
NO_ENDS_TASK = dict(GYM_TASK, free_joint=True, fail_x=1e300, success_steps=1000000)


def contenders(n):
    """name -> (env, actions from a {0, 1} push vector, threaded?)."""
    out = {}
    if gymnasium is not None:
        gymnasium.logger.min_level = 50
        g = gymnasium.make_vec("CartPole-v1", num_envs=n, vectorization_mode="vector_entry_point")
        out["gymnasium"] = (g, lambda push: push, False)
    signed = lambda push: 2.0 * push - 1.0  # noqa: E731
    out["cac analytic"] = (cac.CartPoleVectorEnv(n, engine="analytic", **GYM_TASK), signed, False)
    out["cac analytic, copy=False"] = (
        cac.CartPoleVectorEnv(n, engine="analytic", copy=False, **GYM_TASK), signed, False)
    # precision="fast": the opt-in SIMD loop (polynomial sine, reciprocals; not the single
    # environment's bits, within the bounds docs/python.md states).
    out["cac analytic, fast"] = (
        cac.CartPoleVectorEnv(n, engine="analytic", precision="fast", **GYM_TASK), signed, False)
    out["cac analytic, fast, copy=False"] = (
        cac.CartPoleVectorEnv(n, engine="analytic", precision="fast", copy=False, **GYM_TASK),
        signed, False)
    # The same loop with episodes that never end (a free pole, no track limit, no time-out): the
    # difference to the one above is what the auto-resets cost.
    out["fast, copy=False, no episode ends"] = (
        cac.CartPoleVectorEnv(n, engine="analytic", precision="fast", copy=False,
                              **NO_ENDS_TASK), signed, False)
    out["cac bullet"] = (cac.CartPoleVectorEnv(n, engine="bullet", **BULLET_TASK), signed, False)
    out["cac bullet, copy=False"] = (
        cac.CartPoleVectorEnv(n, engine="bullet", copy=False, **BULLET_TASK), signed, False)
    out["cac bullet, 2 threads"] = (
        cac.CartPoleVectorEnv(n, engine="bullet", threads=2, **BULLET_TASK), signed, True)
    for env, _, _ in out.values():
        env.reset(seed=1)
    return out


def time_steps(env, actions, calls):
    c0, w0 = CPU(), WALL()
    for _ in range(calls):
        env.step(actions)
    return CPU() - c0, WALL() - w0


def bare_bullet_ns(sim_bench):
    """CPU ns of one BM_BulletForce step (the task's actuation), or None without the binary."""
    if not sim_bench or not os.path.exists(sim_bench):
        return None
    r = subprocess.run([sim_bench, "--benchmark_filter=BM_BulletForce$",
                        "--benchmark_min_time=0.2", "--benchmark_format=json"],
                       capture_output=True, text=True, check=True)
    b = [x for x in json.loads(r.stdout)["benchmarks"] if x["run_type"] == "iteration"][0]
    return 1e9 / b["items_per_second"]


def breakdown(n, steps):
    """What an analytic env-step at n environments is made of: the Python call (a step of one
    environment, per call: with fresh arrays, and with copy=False for the breakdowns that count
    the arrays apart), the arrays (copy=True against copy=False) and the auto-resets (the
    reset cost per environment times the share of env-steps that restart under the timed
    loop's actions: one push per environment, held for all its steps, so episodes are shorter
    than under a new push per step)."""
    one = cac.CartPoleVectorEnv(1, engine="analytic", **GYM_TASK)
    one.reset(seed=1)
    a1 = np.ones(1)
    calls = max(steps, 2000)
    call_us = time_steps(one, a1, calls)[0] / calls * 1e6
    bare_call = cac.CartPoleVectorEnv(1, engine="analytic", copy=False, **GYM_TASK)
    bare_call.reset(seed=1)
    call_nocopy_us = time_steps(bare_call, a1, calls)[0] / calls * 1e6
    vec = cac.CartPoleVectorEnv(n, engine="analytic", copy=False, **GYM_TASK)
    rng = np.random.default_rng(7)
    resets_per_step = []
    vec.reset(seed=1)
    ended = np.zeros(n, dtype=bool)
    push = 2.0 * rng.integers(0, 2, size=n) - 1.0
    for _ in range(200):
        _, _, te, tr, _ = vec.step(push)
        resets_per_step.append(ended.mean())
        ended = te | tr
    c0 = CPU()
    for s in range(20):
        vec.reset(seed=s)
    reset_ns = (CPU() - c0) / (20 * n) * 1e9
    return call_us, call_nocopy_us, reset_ns, statistics.mean(resets_per_step)


def speed(args):
    sizes = [int(s) for s in args.sizes.split(",")]
    rng = np.random.default_rng(2024)
    table = {}  # (n, name) -> list of (cpu ns, wall ns) per env-step
    bare = []
    for r in range(args.rounds):
        for n in sizes:
            envs = contenders(n)
            calls = max(20, min(20000, args.steps // n))
            push = rng.integers(0, 2, size=n)
            for name, (env, act, _) in envs.items():
                a = act(push)
                time_steps(env, a, 3)  # warm
                cpu, wall = time_steps(env, a, calls)
                table.setdefault((n, name), []).append((cpu / calls / n * 1e9,
                                                        wall / calls / n * 1e9))
        b = bare_bullet_ns(args.sim_bench)
        if b is not None:
            bare.append(b)
    names = list(dict.fromkeys(name for _, name in table))
    load = open("/proc/loadavg").read().split()[:3]
    print(f"cac.CartPoleVectorEnv, {args.rounds} alternating rounds, ~{args.steps} env-steps per "
          f"contender and size per round, CPU time per env-step (load {' '.join(load)}; "
          f"{os.cpu_count()} CPUs):\n")
    print("| envs | " + " | ".join(names) + " |")
    print("|---:|" + "---:|" * len(names))

    def med(n, name, k=0):
        return statistics.median(x[k] for x in table[(n, name)])

    for n in sizes:
        cells = [f"{med(n, name):.1f} ns" for name in names]
        print(f"| {n} | " + " | ".join(cells) + " |")
    if bare:
        print(f"\nBare Bullet step (`sim_bench BM_BulletForce`, between the rounds): "
              f"{statistics.median(bare):.1f} ns ({min(bare):.1f} – {max(bare):.1f}).")

    def ratio(n, num, den, k=0):  # per round, then the median
        return statistics.median(a[k] / b[k] for a, b in zip(table[(n, num)], table[(n, den)]))

    print("\n| ratio, per round then the median | " + " | ".join(str(n) for n in sizes) + " |")
    print("|---|" + "---:|" * len(sizes))
    rows = []
    if gymnasium is not None:
        rows += [("Gymnasium / cac analytic (CPU per env-step)", "gymnasium", "cac analytic", 0),
                 ("Gymnasium / cac analytic, copy=False", "gymnasium",
                  "cac analytic, copy=False", 0),
                 ("Gymnasium / cac analytic, fast", "gymnasium", "cac analytic, fast", 0),
                 ("Gymnasium / cac analytic, fast, copy=False", "gymnasium",
                  "cac analytic, fast, copy=False", 0),
                 ("Gymnasium / cac bullet", "gymnasium", "cac bullet", 0)]
    rows += [("cac analytic (exact) / fast", "cac analytic", "cac analytic, fast", 0)]
    rows += [("cac bullet, 2 threads / 1 thread, wall time", "cac bullet, 2 threads",
              "cac bullet", 1),
             ("cac bullet, 2 threads / 1 thread, CPU time", "cac bullet, 2 threads",
              "cac bullet", 0)]
    for label, num, den, k in rows:
        print(f"| {label} | " + " | ".join(f"{ratio(n, num, den, k):.2f}x" for n in sizes) + " |")
    if bare:
        b = statistics.median(bare)
        print("| cac bullet per env-step / bare Bullet step (CPU) | " +
              " | ".join(f"{med(n, 'cac bullet') / b:.2f}x" for n in sizes) + " |")
        print("| cac bullet, copy=False, per env-step / bare Bullet step (CPU) | " +
              " | ".join(f"{med(n, 'cac bullet, copy=False') / b:.2f}x" for n in sizes) + " |")
        print("| cac bullet, 2 threads, per env-step (wall) / bare Bullet step | " +
              " | ".join(f"{med(n, 'cac bullet, 2 threads', 1) / b:.2f}x" for n in sizes) + " |")
    n = max(sizes)
    call_us, call_nocopy_us, reset_ns, share = breakdown(n, args.steps)
    if bare and (1, "cac bullet") in table:
        b, t1, call_ns = statistics.median(bare), med(1, "cac bullet"), call_us * 1e3
        print(f"\nWhere a Bullet env-step at 1 environment goes ({t1:.0f} ns, CPU): the Python "
              f"call {call_ns:.0f} ns (a step() of one analytic environment, its own physics and "
              f"rules some 20 ns of it) = {call_ns / b:.2f}x the bare step; the compiled "
              f"env-step the remaining {t1 - call_ns:.0f} ns = {(t1 - call_ns) / b:.2f}x. At n "
              f"environments the call adds {call_ns / b:.2f}x / n.")
        t1, call_ns = med(1, "cac bullet, copy=False"), call_nocopy_us * 1e3
        print(f"With copy=False ({t1:.0f} ns): the call {call_ns:.0f} ns = {call_ns / b:.2f}x "
              f"the bare step, the compiled env-step {t1 - call_ns:.0f} ns = "
              f"{(t1 - call_ns) / b:.2f}x; at n environments the call adds {call_ns / b:.2f}x / n.")
    name = "cac analytic"
    total = med(n, name)
    arrays = total - med(n, name + ", copy=False")
    # The call without its arrays (copy=False): the arrays are counted apart, as the difference.
    call = call_nocopy_us * 1e3 / n
    rest = total - call - arrays - reset_ns * share
    print(f"\nWhere an analytic env-step at {n} environments goes ({total:.1f} ns, CPU): the "
          f"Python call {call_nocopy_us:.2f} µs per step() of one environment with copy=False, "
          f"{call:.2f} ns per env-step at {n}; fresh arrays (copy=True against "
          f"copy=False) {arrays:.1f} ns; auto-reset {reset_ns:.1f} ns per reset x "
          f"{share:.3f} resets per env-step = {reset_ns * share:.1f} ns; the physics, rules "
          f"and observation the remaining {rest:.1f} ns.")
    # The fast env's auto-resets, measured: its loop with and without episode ends, per round.
    name = "cac analytic, fast"
    total = med(n, name)
    arrays = total - med(n, name + ", copy=False")
    resets = statistics.median(a[0] - b[0] for a, b in zip(
        table[(n, name + ", copy=False")], table[(n, "fast, copy=False, no episode ends")]))
    rest = total - call - arrays - resets
    print(f"\nWhere a fast analytic env-step at {n} environments goes ({total:.1f} ns, CPU): the "
          f"Python call {call:.2f} ns; fresh arrays (copy=True against copy=False) "
          f"{arrays:.1f} ns; auto-reset {resets:.2f} ns (copy=False with against without "
          f"episode ends, per round, then the median: {resets / share:.1f} ns per reset x "
          f"{share:.3f} resets per env-step); the physics, rules and observation the remaining "
          f"{rest:.1f} ns.")


MEMORY_PROBE = """
import sys, numpy as np, cac
def vm(key):
    for line in open('/proc/self/status'):
        if line.startswith(key):
            return int(line.split()[1]) * 1024
n, engine = int(sys.argv[1]), sys.argv[2]
kwargs = {} if engine == "none" else dict(engine=engine)
rss, size = vm('VmRSS'), vm('VmSize')
vec = cac.CartPoleVectorEnv(n, **kwargs) if engine != "none" else None
if vec is not None:
    vec.reset(seed=1)
    vec.step(np.zeros(n))
print(vm('VmRSS') - rss, vm('VmSize') - size)
"""


REF_PROBE = """
import math, sys, time, numpy as np, cac
n = int(sys.argv[1])
task = dict(task="paper2014", dt=0.02, integrator="euler", actuation="force", f_max=10.0,
            fail_theta_deg=12.0, track="absolute", fail_x=2.4, obs_noise_std=0.0,
            observe_cart=True, init_theta_deg=math.degrees(0.05), init_x=0.05, init_x_dot=0.05,
            init_theta_dot=0.05, success_steps=500)
if sys.argv[2] == "bullet":
    task["integrator"] = "semi-implicit"  # the only Euler Bullet has
if sys.argv[2] == "fast":  # the opt-in fast analytic env
    vec = cac.CartPoleVectorEnv(n, engine="analytic", precision="fast", **task)
else:
    vec = cac.CartPoleVectorEnv(n, engine=sys.argv[2], **task)
vec.reset(seed=1)
push = 2.0 * np.random.default_rng(1).integers(0, 2, size=n) - 1.0
for _ in range(5):
    vec.step(push)
calls = max(20, 1000000 // n)
c0 = time.process_time()
for _ in range(calls):
    vec.step(push)
print((time.process_time() - c0) / calls / n * 1e9)
"""


def against_ref(args):
    """The analytic vector env, exact and precision="fast" (at the largest of --sizes), and the
    Bullet one (at each of --ref-bullet-sizes) of this build and of another build's module (an
    older version's), each in a fresh interpreter, alternating round by round; the bare Bullet
    step between the rounds."""
    sizes = [int(s) for s in args.sizes.split(",")]
    runs = [("analytic", max(sizes)), ("fast", max(sizes))] + [("bullet", int(m))
                                         for m in args.ref_bullet_sizes.split(",")]
    here = os.environ.get("PYTHONPATH", "")
    load0 = " ".join(open("/proc/loadavg").read().split()[:3])
    res = {}
    bare = []
    for _ in range(args.rounds):
        for engine, m in runs:
            for tag, path in (("this build", here), ("ref", args.ref)):
                r = subprocess.run([sys.executable, "-c", REF_PROBE, str(m), engine],
                                   env=dict(os.environ, PYTHONPATH=path), capture_output=True,
                                   text=True, check=True)
                res.setdefault((engine, m, tag), []).append(float(r.stdout))
        b = bare_bullet_ns(args.sim_bench)
        if b is not None:
            bare.append(b)
    load = " ".join(open("/proc/loadavg").read().split()[:3])
    print(f"\nThis build against {args.ref} ({args.rounds} alternating rounds, fresh interpreters, "
          f"CartPole-v1's task, CPU per env-step; load {load0} at the start, {load} at the "
          f"end):\n")
    b = statistics.median(bare) if bare else None
    extra = " this build / bare step | ref / bare step |" if b else ""
    print("| vector env | this build | ref | ref / this build, per round then the median |" +
          extra)
    print("|---|---:|---:|---:|" + ("---:|---:|" if b else ""))
    for engine, m in runs:
        new, old = res[(engine, m, "this build")], res[(engine, m, "ref")]
        ratio = statistics.median(o / x for o, x in zip(old, new))
        cells = ""
        if b and engine == "bullet":
            cells = f" {statistics.median(new) / b:.2f}x | {statistics.median(old) / b:.2f}x |"
        elif b:
            cells = " | |"
        print(f"| {engine}, {m} envs | {statistics.median(new):.1f} ns | "
              f"{statistics.median(old):.1f} ns | {ratio:.2f}x |" + cells)
    if b:
        print(f"\nBare Bullet step (`sim_bench BM_BulletForce`, between the rounds): {b:.1f} ns "
              f"({min(bare):.1f} – {max(bare):.1f}).")


def memory(args):
    n = 4096
    print(f"Memory of cac.CartPoleVectorEnv({n}) (paper2014 task) after reset and one step, in a "
          f"fresh interpreter: growth of the resident set and of the address space, per "
          f"environment.\n")
    print("| engine | resident per env | address space per env |\n|---|---:|---:|")
    for engine in ("bullet", "analytic"):
        r = subprocess.run([sys.executable, "-c", MEMORY_PROBE, str(n), engine],
                           capture_output=True, text=True, check=True)
        rss, size = (int(v) for v in r.stdout.split())
        print(f"| {engine} | {rss / n / 1024:.2f} KiB | {size / n / 1024:.2f} KiB |")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--rounds", type=int, default=5)
    ap.add_argument("--sizes", default="1,16,64,256,1024,4096")
    ap.add_argument("--steps", type=int, default=200000, help="env-steps per contender, size "
                    "and round")
    ap.add_argument("--sim-bench", default="build/bench/sim_bench")
    ap.add_argument("--memory", action="store_true")
    ap.add_argument("--ref", help="another build's python folder (PYTHONPATH) to time against")
    # 0.2.0's (412dbfb's) Bullet worlds are 7 MB each: 4,096 of them would need 29 GB.
    ap.add_argument("--ref-bullet-sizes", default="1024", help="with --ref: the Bullet vector "
                    "env's sizes (default 1024)")
    args = ap.parse_args()
    if args.memory:
        memory(args)
    elif args.ref:
        against_ref(args)
    else:
        speed(args)
    return 0


if __name__ == "__main__":
    sys.exit(main())
