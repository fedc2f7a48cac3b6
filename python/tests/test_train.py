"""cac.train against `cac train`, and the CAC agent in a plain Python loop over CartPoleEnv."""

import json
import os

import numpy as np

import cac

SEED = 1  # `cac train --seed 1` solves the paper's task in a handful of epochs


def python_trial(seed, max_epochs=2000):
    """The trial protocol written in Python over the Gymnasium API: epochs until three
    consecutive successes. Returns (epochs to success or None, the agent)."""
    env = cac.CartPoleEnv()
    agent = cac.Agent("cac", obs_dim=env.observation_space.shape[0], dt=env.dt, seed=seed)
    streak = 0
    for epoch in range(1, max_epochs + 1):
        _, _, truncated = cac.run_episode(env, agent, seed=seed if epoch == 1 else None)
        streak = streak + 1 if truncated else 0
        if streak == 3:
            return epoch, agent
    return None, agent


def test_train_gives_the_epochs_of_cac_train(tmp_path, run_cac):
    for algo, dt, seed in (("cac", 0.01, SEED), ("pg", 0.02, 2)):
        out = tmp_path / f"{algo}"
        run_cac("train", "--algo", algo, "--dt", dt, "--seed", seed, "--max-epochs", 300,
                "--quiet", "--out", out)
        cli = json.loads((out / "result.json").read_text())
        ours = cac.train(task="paper2014", algo=algo, dt=dt, seed=seed, max_epochs=300)
        assert ours["epochs_to_success"] == cli["epochs_to_success"]
        assert (ours["epochs"], ours["steps"]) == (cli["epochs"], cli["steps"])
        lines = (out / "epochs.csv").read_text().strip().splitlines()[1:]
        np.testing.assert_array_equal(ours["log"]["steps"], [int(s.split(",")[1]) for s in lines])


def test_defaults_are_the_clis(tmp_path, run_cac):
    """No algo, task, dt or epoch limit: the CLI's defaults, through the same resolver (the
    task's learner, paper2014.json's default_algo; its dt; here a short run on bsa1983 too)."""
    for task_args, kwargs in (((), {}), (("--task", "bsa1983"), {"task": "bsa1983"})):
        out = tmp_path / ("default" + "".join(task_args))
        run_cac("train", *task_args, "--seed", 3, "--max-epochs", 40, "--quiet", "--out", out)
        cli = json.loads((out / "result.json").read_text())
        config = json.loads((out / "config.json").read_text())
        ours = cac.train(seed=3, max_epochs=40, **kwargs)
        assert (ours["algo"], ours["preset"], ours["task"], ours["dt"]) == (
            config["algo"], config["preset"], config["task_preset"], config["dt"])
        assert (ours["epochs"], ours["steps"]) == (cli["epochs"], cli["steps"])
        lines = (out / "epochs.csv").read_text().strip().splitlines()[1:]
        np.testing.assert_array_equal(ours["log"]["steps"], [int(s.split(",")[1]) for s in lines])
    # The default learner is the task file's default_algo, whichever preset that names.
    with open(os.path.join(cac._cac.data_dir(), "presets", "tasks", "paper2014.json")) as f:
        default_algo = json.load(f)["default_algo"]
    assert cac.train(seed=3, max_epochs=1)["algo"] == default_algo


def greedy_balances(agent, seed):
    """Whether the agent, exploration off, balances a whole episode from seed's start."""
    agent.set_exploration(False)
    env = cac.CartPoleEnv()
    obs, _ = env.reset(seed=seed)
    reward = 0.0
    while True:
        obs, reward, terminated, truncated, _ = env.step(agent.act(obs, reward))
        if terminated or truncated:
            return truncated and env.steps == env.success_steps


def test_a_python_loop_over_the_env_learns_to_balance(tmp_path):
    fresh = cac.Agent("cac", obs_dim=2, dt=0.01, seed=SEED)
    assert not any(greedy_balances(fresh, seed) for seed in (101, 102))  # nothing learnt yet
    epochs, agent = python_trial(SEED)
    assert epochs is not None  # three consecutive 10 s balances
    assert epochs == cac.train(algo="cac", seed=SEED)["epochs_to_success"]  # the C++ loop, step for step
    # The saved agent balances without exploration, on starts it never trained on.
    path = tmp_path / "policy.json"
    agent.save(str(path))
    greedy = cac.load_agent(str(path))
    assert all(greedy_balances(greedy, seed) for seed in (101, 102))


def test_save_and_load_round_trip_the_whole_learner(tmp_path):
    agent = cac.Agent("cac", obs_dim=2, dt=0.01, seed=3)
    for k in range(20):
        agent.act(np.array([0.1, -0.2 + 0.01 * k]), 0.0)
    agent.end_episode(np.array([0.2, 0.0]), -1.0, True)
    path = tmp_path / "a.json"
    agent.save(str(path))
    again = cac.load_agent(str(path))
    assert again.to_json() == agent.to_json()
    assert (again.algo, again.obs_dim, again.action_dim, again.dt) == ("cac", 2, 1, 0.01)
    np.testing.assert_array_equal(again.act([0.0, 0.1], -1.0), agent.act([0.0, 0.1], -1.0))
    assert again.value() == agent.value()
    assert again.intrinsic_reward() == agent.intrinsic_reward()
