"""Seeding: the same seed gives the same episode; the physics is `cac replay`'s for the same
inputs, bit for bit; episode k after reset(seed=S) starts as epoch k of `cac train --seed S`."""

import numpy as np

import cac

ACTIONS = [np.sin(0.3 * k) for k in range(60)]


def trajectory(env, seed, actions=ACTIONS):
    obs, info = env.reset(seed=seed)
    out = [(obs, env.state)]
    for a in actions:
        obs, _, terminated, truncated, _ = env.step([a])
        out.append((obs, env.state))
        if terminated or truncated:
            break
    return out


def test_the_same_seed_gives_the_same_trajectory():
    a = trajectory(cac.CartPoleEnv(), 7)
    b = trajectory(cac.CartPoleEnv(), 7)
    c = trajectory(cac.CartPoleEnv(), 8)
    assert len(a) == len(b)
    for (oa, sa), (ob, sb) in zip(a, b):
        np.testing.assert_array_equal(oa, ob)
        np.testing.assert_array_equal(sa, sb)
    assert not np.array_equal(a[0][1], c[0][1])


def test_reset_without_a_seed_continues_the_seeded_stream():
    env = cac.CartPoleEnv()
    env.reset(seed=5)
    second, _ = env.reset()
    env.reset(seed=5)
    again, _ = env.reset()
    np.testing.assert_array_equal(second, again)


def test_the_physics_is_cac_replays(tmp_path, run_cac):
    env = cac.CartPoleEnv(dt=0.01)
    traj = trajectory(env, 11)
    a_max = 10.0  # the paper's cart acceleration at action 1 [m/s^2]
    forces = tmp_path / "inputs.txt"
    forces.write_text("".join(f"{a_max * np.clip(a, -1, 1)!r}\n" for a in ACTIONS[: len(traj) - 1]))
    start = ",".join(repr(float(v)) for v in traj[0][1])
    p = run_cac("replay", "--state", start, "--forces", forces, "--step", 0.01,
                "--engine", "bullet", "--actuation", "acceleration")
    rows = [line.split(",") for line in p.stdout.strip().splitlines()[1:]]
    replay = np.array([[float(v) for v in row[1:]] for row in rows])
    ours = np.array([s for _, s in traj])
    assert replay.shape == ours.shape
    np.testing.assert_array_equal(ours, replay)


def test_episode_k_starts_as_epoch_k_of_cac_train(tmp_path, run_cac):
    # A trial of `cac train` whose epochs all fail quickly (no learning to speak of in 3 epochs)
    # logs each epoch's length; our episodes with the same seed and the same agent seed match.
    out = tmp_path / "train"
    run_cac("train", "--algo", "cac", "--seed", 4, "--max-epochs", 3, "--quiet", "--out", out)
    lines = (out / "epochs.csv").read_text().strip().splitlines()[1:]
    steps = [int(line.split(",")[1]) for line in lines]
    env = cac.CartPoleEnv()
    agent = cac.Agent("cac", obs_dim=2, dt=0.01, seed=4)
    ours = [cac.run_episode(env, agent, seed=4 if k == 0 else None)[0] for k in range(3)]
    assert ours == steps
