"""Bad arguments raise ValueError with the CLI's one-line message for the same setting."""

import numpy as np
import pytest

import cac


def cli_error(run_cac, *args):
    p = run_cac(*args, check=False)
    assert p.returncode == 2
    prefix = "cac: error: "
    assert p.stderr.startswith(prefix) and p.stderr.count("\n") == 1
    return p.stderr[len(prefix) :].strip()


@pytest.mark.parametrize(
    "kwargs, setting",
    [
        ({"a_max": "fast"}, "task.a_max=fast"),
        ({"no_such_key": 1}, "task.no_such_key=1"),
        ({"track": "circular"}, "task.track=circular"),
        ({"substeps": 0}, "task.substeps=0"),
        ({"physics__pole_mass": -1.0}, "task.physics.pole_mass=-1.0"),
    ],
)
def test_env_params_fail_as_the_cli_set_does(run_cac, tmp_path, kwargs, setting):
    expected = cli_error(run_cac, "train", "--set", setting, "--out", tmp_path, "--quiet")
    with pytest.raises(ValueError) as e:
        cac.CartPoleEnv(**kwargs)
    assert str(e.value) == expected


def test_agent_params_fail_as_the_cli_set_does(run_cac, tmp_path):
    expected = cli_error(run_cac, "train", "--set", "agent.actor.noise_std=-1", "--out", tmp_path)
    with pytest.raises(ValueError) as e:
        cac.Agent("cac", obs_dim=2, **{"actor.noise_std": -1})
    assert str(e.value) == expected


def test_unknown_task_and_algo_fail_as_the_cli_does(run_cac, tmp_path):
    expected = cli_error(run_cac, "train", "--task", "nope", "--out", tmp_path)
    with pytest.raises(ValueError) as e:
        cac.CartPoleEnv(task="nope")
    assert str(e.value) == expected
    expected = cli_error(run_cac, "train", "--algo", "nope", "--out", tmp_path)
    with pytest.raises(ValueError) as e:
        cac.train(algo="nope")
    assert str(e.value) == expected


def test_bad_call_arguments():
    env = cac.CartPoleEnv()
    env.reset(seed=1)
    with pytest.raises(ValueError, match="action: expected 1 number"):
        env.step([0.0, 1.0])
    with pytest.raises(ValueError, match="action: nan is not a finite number"):
        env.step(float("nan"))
    with pytest.raises(ValueError, match="action: expected 1 number"):
        env.step("left")
    with pytest.raises(ValueError, match="seed"):
        env.reset(seed=-1)
    with pytest.raises(ValueError, match="options"):
        env.reset(options={"start": 1})
    with pytest.raises(ValueError, match="render_mode"):
        cac.CartPoleEnv(render_mode="human")
    with pytest.raises(ValueError, match="dt"):
        cac.CartPoleEnv(dt=0.0)
    with pytest.raises(ValueError, match="engine"):
        cac.CartPoleEnv(engine="mujoco")
    agent = cac.Agent("cac", obs_dim=2)
    with pytest.raises(ValueError, match="obs: expected 2"):
        agent.act([0.0], 0.0)
    with pytest.raises(ValueError, match="reward"):
        agent.act([0.0, 0.0], float("inf"))
    with pytest.raises(ValueError, match="n: the number of environments"):
        cac.CartPoleVectorEnv(0)
    with pytest.raises(ValueError, match="--critic"):
        cac.TwoCue(critic="td")
    with pytest.raises(ValueError):
        cac.load_agent("/nonexistent/policy.json")


# Python's limits are the CLI's (the same checks in C++, tasks/cartpole/trial_limits.h), and the
# message is the CLI's but for the name of the argument.
@pytest.mark.parametrize(
    "kwargs, match",
    [
        ({"dt": 1e-7}, r"^dt: must be in \[1e-05, 1\] s, got 1e-07$"),
        ({"dt": 2}, r"^dt: must be in \[1e-05, 1\] s, got 2$"),
        ({"dt": "0.01"}, r"^dt: expected 1 number\(s\), got a str$"),
        ({"dt": 10**400}, r"^dt: 1000.*\.\.\. is out of range for a real number$"),
        ({"success_s": 1e300}, r"^task.success_s: a successful epoch of .* exceeds the limit"),
        ({"substeps": 10**6}, r"^task.substeps: 1000000 exceeds the limit of 1000$"),
    ],
)
def test_env_limits_are_the_clis(kwargs, match):
    with pytest.raises(ValueError, match=match):
        cac.CartPoleEnv(**kwargs)


def test_env_limits_match_the_cli_message(run_cac, tmp_path):
    expected = cli_error(run_cac, "train", "--set", "task.substeps=1000000", "--out", tmp_path)
    with pytest.raises(ValueError) as e:
        cac.CartPoleEnv(substeps=10**6)
    assert str(e.value) == expected


@pytest.mark.parametrize("action", ["0.5", b"0.5", 1 + 1j, [0.5j], ["0.5"], [None]])
def test_actions_must_be_real_numbers(action):
    env = cac.CartPoleEnv()
    env.reset(seed=1)
    with pytest.raises(ValueError, match=r"^action: expected 1 number"):
        env.step(action)
    env.step(0.5)  # still usable
    env.step(np.array([0.5], dtype=np.float32))
    env.step(1)


def test_render_sizes_are_refused_up_front():
    with pytest.raises(ValueError, match=r"render width 1000000000 must be in 1..16384"):
        cac.CartPoleEnv(render_mode="rgb_array", render_width=10**9)
    if cac.has_render:  # checked whatever the mode, not at the first render()
        with pytest.raises(ValueError, match=r"render height"):
            cac.CartPoleEnv(render_height=0)
        with pytest.raises(ValueError, match=r"render width: must be in"):
            cac.CartPoleEnv(render_width=10**30)
        with pytest.raises(ValueError, match=r"render width: expected an integer, got a float"):
            cac.CartPoleEnv(render_width=640.5)


@pytest.mark.parametrize(
    "kwargs, match",
    [
        ({"nets": 10**9}, r"^--nets: 1000000000 exceeds the limit of 100000$"),
        ({"nets": 10**30}, r"^--nets: must be in \[0, 2147483647\], got 1000"),
        ({"late": 2 * 10**9}, r"^--late: 2000000000 exceeds the limit of 1000000000 trials$"),
        ({"early": 1.5}, r"^--early: expected an integer, got a float$"),
        ({"nets": 0}, r"^--nets: must be >= 1, got 0$"),
        ({"no_such_key": 1}, r"unknown key"),
    ],
)
def test_two_cue_counts_are_refused_up_front(kwargs, match):
    with pytest.raises(ValueError, match=match):
        cac.TwoCue(**kwargs)  # before run(): nothing is allocated for a billion nets


def test_train_counts_and_learner(run_cac, tmp_path):
    with pytest.raises(ValueError, match=r"^max_epochs: must be in \[1, 1000000000\], got 1000"):
        cac.train(max_epochs=10**20)
    with pytest.raises(ValueError, match=r"^max_epochs: expected an integer, got a str"):
        cac.train(max_epochs="10")
    with pytest.raises(ValueError, match=r"^dt: must be in"):
        cac.train(dt=1e-7)
    # What ran is what is recorded: a learner other than the preset's is refused, as the CLI does.
    expected = cli_error(run_cac, "train", "--set", "agent.algo=asace", "--out", tmp_path)
    with pytest.raises(ValueError) as e:
        cac.train(agent__algo="asace")
    assert str(e.value) == expected


def test_agent_dt_is_checked_as_the_clis():
    with pytest.raises(ValueError, match=r"^dt: must be in \[1e-05, 1\] s, got 2$"):
        cac.Agent("cac", obs_dim=2, dt=2)
    with pytest.raises(ValueError, match=r"^dt: "):
        cac.Agent("cac", obs_dim=2, dt="fast")
    cac.Agent("cac", obs_dim=2, dt=0.02)
