"""examples/pendulum_v1.py (docs/pendulum.md) against Gymnasium's Pendulum-v1, short: it runs,
writes one row per episode with Gymnasium's own returns, and refuses a bad argument with exit 2
and one line naming it. The learning result is docs/data/pendulum's, not a test's."""

import csv
import os
import pathlib
import subprocess
import sys

EXAMPLE = pathlib.Path(__file__).resolve().parents[3] / "examples" / "pendulum_v1.py"
EPISODES = 3
PENDULUM_STEPS = 200  # Pendulum-v1's TimeLimit
WORST_STEP_COST = 3.14159265**2 + 0.1 * 8**2 + 0.001 * 2**2  # Pendulum-v1's largest cost


def run(*args, cwd):
    return subprocess.run([sys.executable, str(EXAMPLE), *args], capture_output=True, text=True,
                          env=dict(os.environ), cwd=cwd)


def test_a_short_run_writes_gymnasiums_returns(tmp_path):
    p = run("--learner", "cac", "--seeds", "1", "--episodes", str(EPISODES), "--out", "out",
            cwd=tmp_path)
    assert p.returncode == 0, p.stdout + p.stderr
    with open(tmp_path / "out" / "returns.csv") as f:
        rows = list(csv.DictReader(f))
    assert [int(r["episode"]) for r in rows] == list(range(1, EPISODES + 1))
    for r in rows:  # 200 steps, each costing at most the worst cost: a return of Pendulum-v1's
        assert -PENDULUM_STEPS * WORST_STEP_COST <= float(r["return"]) <= 0.0
    with open(tmp_path / "out" / "probe.csv") as f:
        probe = list(csv.DictReader(f))
    assert all(-1.0 <= float(r["action"]) <= 1.0 for r in probe)
    # the same seed gives the same returns (every random number from the seeds)
    again = run("--learner", "cac", "--seeds", "1", "--episodes", str(EPISODES), "--out", "again",
                cwd=tmp_path)
    assert again.returncode == 0, again.stderr
    first = (tmp_path / "out" / "returns.csv").read_text()
    assert (tmp_path / "again" / "returns.csv").read_text() == first


def test_bad_arguments_exit_2_naming_them(tmp_path):
    p = run("--set", "actor.no_such_key=1", "--episodes", "1", cwd=tmp_path)
    assert p.returncode == 2
    assert p.stderr.count("\n") == 1 and "no_such_key" in p.stderr
    p = run("--grid", "1,7", "--episodes", "1", cwd=tmp_path)
    assert p.returncode == 2
    assert p.stderr == ("pendulum_v1.py: centres[0]: must be an integer >= 3 on a periodic axis,"
                        " got 1\n")
