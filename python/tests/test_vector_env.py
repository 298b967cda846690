"""formation_bench.VectorEnv: numpy arrays for n worlds, auto-reset, the same episodes as Env."""
import numpy as np
import pytest

import formation_bench as fb


def test_shapes_and_dtypes():
    venv = fb.VectorEnv(4, maps="hard", seed=1, stack=3)
    assert "final_obs" not in venv.step(np.zeros(4, dtype=np.int64))[4]  # next_step: none handed back
    assert venv.single_observation_space.shape == (108,)
    assert venv.observation_space.shape == (4, 108)
    assert venv.single_action_space.n == 40 and venv.action_space.shape == (4,)
    obs, info = venv.reset()
    assert obs.shape == (4, 108) and obs.dtype == np.float32 and isinstance(info, dict)
    obs, rew, term, trunc, info = venv.step(np.zeros(4, dtype=np.int64))
    assert rew.dtype == np.float64 and term.dtype == np.bool_ and trunc.dtype == np.bool_
    assert info["outcome"].shape == (4,)


def test_worlds_match_single_envs_and_next_step_reset():
    n, seed = 3, 40
    venv = fb.VectorEnv(n, threads=2, maps="generalization", seed=seed)
    envs = [fb.Env(maps="generalization", seed=seed + i) for i in range(n)]
    obs, _ = venv.reset()
    single = [e.reset()[0] for e in envs]
    np.testing.assert_array_equal(obs, np.array(single))
    rng = np.random.default_rng(1)
    ended = np.zeros(n, bool)
    resets = 0
    for _ in range(300):
        actions = rng.integers(0, 40, n)
        obs, rew, term, trunc, info = venv.step(actions)
        for i, e in enumerate(envs):
            if ended[i]:  # next-step auto-reset: the first observation, reward 0, no flags
                o, _ = e.reset()
                assert rew[i] == 0 and not term[i] and not trunc[i]
                resets += 1
            else:
                o, r, t, tr, _ = e.step(int(actions[i]))
                assert rew[i] == r and term[i] == t and trunc[i] == tr
            np.testing.assert_array_equal(obs[i], o)
        ended = term | trunc
    assert resets > 0


def test_same_step_reset_hands_back_the_last_observation():
    venv = fb.VectorEnv(2, autoreset_mode="same_step", maps="hard", seed=7)
    env = fb.Env(maps="hard", seed=7)
    venv.reset()
    env.reset()
    seen_final = False
    for _ in range(500):
        obs, rew, term, trunc, info = venv.step(np.array([39, 39]))  # straight into a wall
        o, r, t, tr, _ = env.step(39)
        if t or tr:
            assert info["_final_obs"][0]
            np.testing.assert_array_equal(info["final_obs"][0], o)
            np.testing.assert_array_equal(obs[0], env.reset()[0])
            seen_final = True
            break
        np.testing.assert_array_equal(obs[0], o)
    assert seen_final


def test_bad_arguments_raise():
    with pytest.raises(ValueError, match="num_envs"):
        fb.VectorEnv(0)
    with pytest.raises(ValueError, match="autoreset_mode"):
        fb.VectorEnv(2, autoreset_mode="never")
    with pytest.raises(ValueError, match="num_envs is out of range"):
        fb.VectorEnv(2**32 + 2)
    with pytest.raises(ValueError, match="threads must be in"):
        fb.VectorEnv(2, threads=0)
    with pytest.raises(TypeError, match="num_envs must be an integer"):
        fb.VectorEnv("2")
    venv = fb.VectorEnv(2)
    venv.reset(seed=1)
    with pytest.raises(ValueError, match=r"actions must be an integer array of shape \(2,\)"):
        venv.step(np.zeros(3, dtype=np.int64))
    with pytest.raises(ValueError, match=r"actions\[1\] must be in \[0, 40\)"):
        venv.step(np.array([0, 40]))
    with pytest.raises(ValueError, match="actions must be"):
        venv.step("left")
    with pytest.raises(ValueError, match="no such map"):
        fb.VectorEnv(2, maps="nowhere")


def test_steps_from_several_threads_take_turns():
    import threading
    venv = fb.VectorEnv(8, maps="hard", seed=3)
    venv.reset()
    errors = []

    def run():
        try:
            for _ in range(200):
                venv.step(np.random.default_rng().integers(0, 40, 8))
        except Exception as e:  # pragma: no cover - the test fails with it
            errors.append(e)

    threads = [threading.Thread(target=run) for _ in range(3)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert not errors
