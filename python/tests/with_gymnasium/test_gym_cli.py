"""`python3 -m cac train | evaluate | presets` against the real Gymnasium: the files of a run, the
evaluation's JSON line, determinism for a fixed seed, reruns from config.json, and the refusals
(each one stderr line, exit 2): ids that would import a module, unregistered ids, bad --set
keys and values, an earlier run's folder, outputs that are symlinks, devices or inputs, a
hostile config.json. The learning tests are in test_gym_learning.py."""

import csv
import json
import os
import subprocess
import sys

import pytest

gymnasium = pytest.importorskip("gymnasium")

EVAL_KEYS = ["env", "episodes", "seed", "mean_return", "std_return", "ci95_return", "mean_length"]
PENDULUM_STEPS = 200  # Pendulum-v1's TimeLimit: every episode has this length


def cac_py(*args, cwd):
    return subprocess.run([sys.executable, "-m", "cac", *map(str, args)], capture_output=True,
                          text=True, cwd=cwd, env=dict(os.environ))


def ok(p):
    assert p.returncode == 0, p.stdout + p.stderr
    return p


def refused(p, *words, code=2):
    """Exit `code` with exactly one stderr line containing every word."""
    assert p.returncode == code, p.stdout + p.stderr
    assert p.stderr.count("\n") == 1, p.stderr
    for w in words:
        assert w in p.stderr, (w, p.stderr)
    return p.stderr


@pytest.fixture(scope="module")
def pendulum_run(tmp_path_factory):
    """One short Pendulum-v1 run shared by the read-only checks."""
    d = tmp_path_factory.mktemp("pendulum")
    ok(cac_py("train", "--env", "Pendulum-v1", "--seed", 3, "--steps", 1000, "--out", "run",
              "--set", "evaluation.every_steps=400", "--set", "evaluation.episodes=2", cwd=d))
    return d / "run"


def read_csv(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def test_a_run_writes_its_files(pendulum_run):
    for name in ["returns.csv", "evaluations.csv", "policy.json", "config.json", "result.json"]:
        assert (pendulum_run / name).is_file(), name
    rows = read_csv(pendulum_run / "returns.csv")
    assert list(rows[0]) == ["episode", "steps", "total_steps", "return"]
    # until the end of the episode in which the total reaches --steps: 5 episodes of 200
    assert [int(r["episode"]) for r in rows] == [1, 2, 3, 4, 5]
    assert all(int(r["steps"]) == PENDULUM_STEPS for r in rows)
    assert [int(r["total_steps"]) for r in rows] == [200, 400, 600, 800, 1000]
    evals = read_csv(pendulum_run / "evaluations.csv")
    # at the start, at the first episode end past each 400 steps, and at the end
    assert [int(r["total_steps"]) for r in evals] == [0, 400, 800, 1000]
    assert all(int(r["episodes"]) == 2 for r in evals)
    config = json.loads((pendulum_run / "config.json").read_text())
    assert config["env"] == "Pendulum-v1" and config["seed"] == 3 and config["steps"] == 1000
    assert config["gymnasium_version"] == gymnasium.__version__
    assert config["preset"]["evaluation"]["every_steps"] == 400
    result = json.loads((pendulum_run / "result.json").read_text())
    assert result["final_evaluation"]["mean_return"] == float(evals[-1]["mean_return"])


def test_evaluate_prints_one_json_line_and_writes_it(pendulum_run, tmp_path):
    p = ok(cac_py("evaluate", pendulum_run, "--episodes", 4, "--seed", 7, cwd=tmp_path))
    assert p.stdout.count("\n") == 1
    line = json.loads(p.stdout)
    assert list(line) == EVAL_KEYS
    assert line["env"] == "Pendulum-v1" and line["episodes"] == 4 and line["seed"] == 7
    assert line["mean_length"] == PENDULUM_STEPS
    low, high = line["ci95_return"]
    assert low <= line["mean_return"] <= high and line["std_return"] >= 0
    assert (pendulum_run / "evaluation.json").read_text() == p.stdout
    # replaced only with --overwrite, and the same seed gives the same line
    refused(cac_py("evaluate", pendulum_run, "--episodes", 4, "--seed", 7, cwd=tmp_path),
            "evaluation.json", "--overwrite")
    again = ok(cac_py("evaluate", pendulum_run, "--episodes", 4, "--seed", 7, "--overwrite",
                      cwd=tmp_path))
    assert again.stdout == p.stdout


def test_evaluation_does_not_learn(pendulum_run):
    """Exploration off, the actor is frozen and the critic (which learns on) never reaches an
    action: N episodes in one run give what N fresh copies give, one episode each."""
    import cac
    from cac.gym import commands, preset, runner

    c = commands.read_config(str(pendulum_run / "config.json"), "DIR")
    env = gymnasium.make(c["env"])
    code, mapping = preset.build(c["preset"], env, "config")
    setup = runner.Setup(c["preset"], code, mapping)
    agent = cac.load_agent(str(pendulum_run / "policy.json"))
    agent.set_exploration(False)
    together, _ = runner.evaluate(env, agent, setup, 3, seed=5)
    env.reset(seed=5)
    apart = []
    for k in range(3):
        fresh = cac.load_agent(str(pendulum_run / "policy.json"))
        fresh.set_exploration(False)
        if k == 0:
            apart.append(runner.episode(env, fresh, setup, seed=5)[0])
        else:
            apart.append(runner.episode(env, fresh, setup)[0])
    assert together == apart


def test_same_seed_same_bytes_and_a_rerun_from_config(tmp_path):
    args = ["train", "--env", "CartPole-v1", "--steps", 3000, "--set",
            "evaluation.every_steps=1000"]
    ok(cac_py(*args, "--seed", 5, "--out", "a", "--quiet", cwd=tmp_path))
    ok(cac_py(*args, "--seed", 5, "--out", "b", "--quiet", cwd=tmp_path))
    ok(cac_py(*args, "--seed", 6, "--out", "c", "--quiet", cwd=tmp_path))
    ok(cac_py("train", "--config", tmp_path / "a" / "config.json", "--out", "d", "--quiet",
              cwd=tmp_path))
    for name in ["returns.csv", "evaluations.csv", "policy.json"]:
        a = (tmp_path / "a" / name).read_bytes()
        assert (tmp_path / "b" / name).read_bytes() == a, name
        assert (tmp_path / "d" / name).read_bytes() == a, name
    assert (tmp_path / "c" / "returns.csv").read_bytes() != (tmp_path / "a" / "returns.csv").read_bytes()


def test_refusals_name_what_is_wrong(tmp_path):
    t = ["train", "--steps", 10, "--out", "x"]
    refused(cac_py(*t, "--env", "gymnasium.envs.classic_control:CartPoleEnv", cwd=tmp_path),
            "--env", "import a module")
    refused(cac_py(*t, "--env", "NoSuchEnv-v0", cwd=tmp_path), "--env", "not a registered")
    refused(cac_py(*t, "--env", "Cart'Pole\n-v1; system(", cwd=tmp_path), "--env")
    refused(cac_py(*t, "--env", "Pendulum-v1", "--set", "observation.axes.0.centres=1",
                   cwd=tmp_path), "--set", "centres", "is not an integer")
    refused(cac_py(*t, "--env", "Pendulum-v1", "--set", "no_such_key=1", cwd=tmp_path),
            "--set no_such_key")
    refused(cac_py(*t, "--env", "Pendulum-v1", "--set", "agent.no_such_key=1", cwd=tmp_path),
            "agent.no_such_key")
    refused(cac_py(*t, "--env", "Pendulum-v1", "--set", "dt=" + "9" * 300, cwd=tmp_path),
            "--set: dt")
    refused(cac_py(*t, "--env", "Pendulum-v1", "--set", "agent.actor.learning_rate=nan",
                   cwd=tmp_path), "agent.actor.learning_rate")
    refused(cac_py(*t, "--env", "Pendulum-v1", "--set", "reward.gain_per_s='\"\n", cwd=tmp_path),
            "reward.gain_per_s")
    refused(cac_py(*t, "--env", "Pendulum-v1", "--seed", "9" * 300, cwd=tmp_path), "--seed")
    refused(cac_py(*t, "--env", "Pendulum-v1", "--algo", "no-such-learner", cwd=tmp_path),
            "no-such-learner")
    refused(cac_py("train", "--env", "Pendulum-v1", "--steps", 10, "--out", "/dev/full",
                   cwd=tmp_path), "/dev/full", "not a folder")
    assert not (tmp_path / "x").exists()  # bad input: no folder made
    refused(cac_py("evaluate", tmp_path / "none", cwd=tmp_path), "DIR", "not a folder")
    refused(cac_py("frobnicate", cwd=tmp_path), "frobnicate")


def test_an_earlier_run_and_outputs_that_are_links_or_inputs(tmp_path):
    t = ["train", "--env", "CartPole-v1", "--steps", 200, "--quiet", "--set",
         "evaluation.episodes=1"]
    ok(cac_py(*t, "--out", "r", cwd=tmp_path))
    refused(cac_py(*t, "--out", "r", cwd=tmp_path), "earlier run", "--overwrite")
    victim = tmp_path / "victim.txt"
    victim.write_text("keep me\n")
    os.remove(tmp_path / "r" / "returns.csv")
    os.symlink(victim, tmp_path / "r" / "returns.csv")
    refused(cac_py(*t, "--out", "r", "--overwrite", cwd=tmp_path), "returns.csv", "symlink")
    assert victim.read_text() == "keep me\n"
    os.remove(tmp_path / "r" / "returns.csv")
    # an evaluation.json that is the run's own policy (a hard link) or a link to a device
    os.link(tmp_path / "r" / "policy.json", tmp_path / "r" / "evaluation.json")
    refused(cac_py("evaluate", "r", "--episodes", 1, "--overwrite", cwd=tmp_path),
            "evaluation.json", "input")
    os.remove(tmp_path / "r" / "evaluation.json")
    os.symlink("/dev/full", tmp_path / "r" / "evaluation.json")
    refused(cac_py("evaluate", "r", "--episodes", 1, "--overwrite", cwd=tmp_path),
            "evaluation.json", "symlink")
    # --algo given as a learner preset file that is one of the outputs it would overwrite
    import cac

    learner = json.loads(open(os.path.join(cac._cac.data_dir(), "presets", "pg.json")).read())
    learner["name"] = "result"
    (tmp_path / "r" / "result.json").write_text(json.dumps(learner))
    refused(cac_py(*t, "--out", "r", "--overwrite", "--algo", "r/result.json", cwd=tmp_path),
            "result.json", "input of this run")
    assert json.loads((tmp_path / "r" / "result.json").read_text())["name"] == "result"


def test_a_hostile_config_json_is_refused(tmp_path):
    ok(cac_py("train", "--env", "CartPole-v1", "--steps", 200, "--out", "r", "--quiet",
              cwd=tmp_path))
    path = tmp_path / "r" / "config.json"
    good = json.loads(path.read_text())

    def with_config(change):
        c = json.loads(json.dumps(good))
        change(c)
        path.write_text(json.dumps(c))
        return cac_py("evaluate", "r", "--episodes", 1, "--overwrite", cwd=tmp_path)

    refused(with_config(lambda c: c.update(env="os:system")), "config.json", "os:system")
    refused(with_config(lambda c: (c.update(env="os:system"), c["preset"].update(env="os:system"))),
            "config.json", "os:system")
    refused(with_config(lambda c: c.update(env="Unregistered-v9")), "config.json", "registered")
    refused(with_config(lambda c: c["preset"]["observation"].update(kind="exec")),
            "config.json", "observation.kind")
    refused(with_config(lambda c: c["preset"].update(dt=float("nan"))), "config.json")
    refused(with_config(lambda c: c["preset"]["action"].update(actions=[0, 7])), "actions[1]")
    # a policy of another shape than the preset's code
    refused(with_config(lambda c: c["preset"]["observation"]["axes"].pop()), "policy.json",
            "inputs")
    path.write_text('{"format": "cac-gym-run", "format_version": 1, "env": [')
    refused(cac_py("evaluate", "r", cwd=tmp_path), "config.json", "JSON")


def test_an_environment_without_a_preset_gets_a_generic_one(tmp_path):
    p = ok(cac_py("train", "--env", "CartPole-v0", "--steps", 300, "--out", "g", "--set",
                  "evaluation.episodes=1", cwd=tmp_path))
    assert "generic" in p.stderr
    config = json.loads((tmp_path / "g" / "config.json").read_text())
    assert config["generic"] is True and config["preset"]["observation"]["kind"] == "scaled"
    ok(cac_py("evaluate", "g", "--episodes", 2, cwd=tmp_path))
    shown = ok(cac_py("presets", "MountainCar-v0", cwd=tmp_path))
    assert json.loads(shown.stdout)["env"] == "MountainCar-v0"
    generic = ok(cac_py("presets", "Acrobot-v1", cwd=tmp_path))
    assert json.loads(generic.stdout)["env"] == "Acrobot-v1"


def test_progress_records_off_a_terminal(tmp_path):
    p = ok(cac_py("train", "--env", "Pendulum-v1", "--steps", 2000, "--out", "r",
                  "--progress-interval", "0.000001", cwd=tmp_path))
    records = [line for line in p.stderr.splitlines() if line.startswith("python3 -m cac train: ")]
    assert records and all(" steps" in r for r in records), p.stderr
    quiet = ok(cac_py("train", "--env", "Pendulum-v1", "--steps", 400, "--out", "q", "--quiet",
                      "--progress-interval", "0.000001", cwd=tmp_path))
    assert quiet.stderr == "" and quiet.stdout == ""


def test_presets_lists_the_shipped_files(tmp_path, cac_bin):
    listed = ok(cac_py("presets", cwd=tmp_path)).stdout
    cpp = subprocess.run([cac_bin, "presets"], capture_output=True, text=True).stdout
    for env_id in ["CartPole-v1", "Acrobot-v1", "MountainCar-v0", "MountainCarContinuous-v0",
                   "Pendulum-v1"]:
        assert f"  {env_id} " in listed and f"  {env_id} " in cpp
