"""formation_bench.Env: Gymnasium's API, types and shapes, seeding, the evaluator's episodes."""
import numpy as np
import pytest

import formation_bench as fb


def test_spaces_and_types():
    env = fb.Env(maps="hard", seed=3)
    assert env.observation_space.shape == (36,)
    assert env.observation_space.dtype == np.float32
    assert env.action_space.n == 40
    assert env.observation_space.low[15] == 0.0 and env.observation_space.high[15] == 1.0
    obs, info = env.reset()
    assert isinstance(obs, np.ndarray) and obs.dtype == np.float32 and obs.shape == (36,)
    assert isinstance(info, dict) and info["episode"] == 0 and info["map"]
    obs, reward, terminated, truncated, info = env.step(0)
    assert obs.shape == (36,) and isinstance(reward, float)
    assert isinstance(terminated, bool) and isinstance(truncated, bool) and isinstance(info, dict)
    assert set(env.reward_terms) >= {"progress", "formation", "follower_safety", "terminal"}


def test_stack_and_follower_sensing():
    env = fb.Env(maps="easy", sensing="follower", stack=3)
    assert env.observation_space.shape == (171,)
    obs, _ = env.reset(seed=1)
    np.testing.assert_array_equal(obs[:57], obs[57:114])  # the first observation fills every frame
    obs2, *_ = env.step(5)
    np.testing.assert_array_equal(obs2[:114], obs[57:])


def test_path_guidance():
    env = fb.Env(maps="suite", guidance="path", guidance_lookahead_m=1.0)
    obs, info = env.reset(seed=2)
    assert info["map"].startswith("suite-") and obs.shape == (36,)


def test_observations_stay_in_their_bounds():
    env = fb.Env(maps="generalization", seed=11)
    rng = np.random.default_rng(0)
    for _ in range(5):
        obs, _ = env.reset()
        done = False
        while not done:
            assert env.observation_space.contains(obs), obs
            obs, _, term, trunc, _ = env.step(int(rng.integers(40)))
            done = term or trunc


def rollout(env, actions, **reset):
    obs, _ = env.reset(**reset)
    out = [obs]
    for a in actions:
        obs, r, term, trunc, _ = env.step(a)
        out.append(np.append(obs, r))
        if term or trunc:
            break
    return out


def test_seeding():
    actions = [7, 15, 23, 31, 39, 3] * 10
    a = rollout(fb.Env(maps="generalization"), actions, seed=5)
    b = rollout(fb.Env(maps="generalization", seed=99), actions, seed=5)
    for x, y in zip(a, b):
        np.testing.assert_array_equal(x, y)
    c = rollout(fb.Env(maps="generalization"), actions, seed=6)
    assert not np.array_equal(a[0], c[0])
    env = fb.Env(maps="generalization", seed=5)
    env.reset()
    env.reset()
    second = env.reset(options={"episode": 1})[0]
    np.testing.assert_array_equal(second, fb.Env(maps="generalization", seed=5).reset(options={"episode": 1})[0])
    assert env.episode == 1


def test_episodes_are_the_evaluators_decision_by_decision():
    """The model drives the Python world as the evaluator's dqn controller drives its own."""
    path = "data/models/leader.pt"
    model = fb.Model(path)
    runs = fb.episodes(f"dqn:model={path}", maps="generalization", episodes=3, seed=21, trajectories=3)
    env = fb.Env(maps="generalization", seed=21, **model.env_kwargs())
    for k, run in enumerate(runs):
        obs, info = env.reset(options={"episode": k})
        assert info["episode_seed"] == run["seed"]
        poses = [env.leader + env.follower]
        done = False
        while not done:
            obs, _, term, trunc, info = env.step(model.act(obs))
            poses.append(env.leader + env.follower)
            done = term or trunc
        assert info["outcome"] == run["outcome"] and info["decisions"] == run["decisions"]
        expected = np.hstack([run["leader_traj"], run["follower_traj"]])
        np.testing.assert_array_equal(np.array(poses), expected)


def test_render_returns_an_rgb_image():
    env = fb.Env(maps="hard")
    env.reset(seed=2)
    for _ in range(5):
        env.step(4)
    img = env.render()
    assert img.dtype == np.uint8 and img.ndim == 3 and img.shape[2] == 3
    assert img.shape[0] > 100 and img.shape[1] > 100
    assert len(np.unique(img.reshape(-1, 3), axis=0)) > 3  # the room, its obstacles and the robots


BAD_ENVS = [  # (arguments, exception, what its message says)
    ({"maps": "nowhere"}, ValueError, "no such map"),
    ({"delay": 101}, ValueError, "delay must be in"),
    ({"followers": 5}, ValueError, r"followers must be in \[1, 4\]"),
    ({"followers": 0}, ValueError, r"followers must be in \[1, 4\]"),
    ({"formation": "circle"}, ValueError, "formation must be chain or wedge"),
    ({"sensing": "sonar"}, ValueError, "sensing"),
    ({"stack": 0}, ValueError, "stack must be in"),
    ({"conditions": "stormy"}, ValueError, "conditions"),
    ({"guidance": "path", "guidance_lookahead_m": 0.0}, ValueError, "guidance_lookahead_m must be in"),
    ({"guidance": "teleport"}, ValueError, "guidance must be"),
    ({"render_mode": "human"}, ValueError, "render_mode"),
    ({"maps": 3}, TypeError, "maps must be"),
    ({"seed": 1.5}, TypeError, "seed must be an integer"),
    ({"delay": "4"}, TypeError, "delay must be an integer"),
    ({"stack": 2**32 + 1}, ValueError, "stack is out of range"),  # never wrapped to 1
    ({"seed": 2**70}, ValueError, "seed is out of range"),
]


@pytest.mark.parametrize("kwargs,error,message", BAD_ENVS)
def test_bad_settings_raise(kwargs, error, message):
    with pytest.raises(error, match=message):
        fb.Env(**kwargs)


def test_bad_calls_raise():
    env = fb.Env()
    with pytest.raises(RuntimeError, match="call reset"):
        env.step(0)
    env.reset(seed=1)
    with pytest.raises(ValueError, match=r"action must be an integer in \[0, 40\)"):
        env.step(40)
    with pytest.raises(ValueError, match="action must be"):
        env.step(-1)
    with pytest.raises(TypeError, match="action must be an integer"):
        env.step(1.0)
    with pytest.raises(TypeError, match="action must be an integer"):
        env.step(True)
    with pytest.raises(ValueError, match="unknown reset option"):
        env.reset(options={"episodes": 2})
    with pytest.raises(ValueError, match="seed must be a non-negative"):
        env.reset(seed=-1)
    env.step(np.int64(3))  # numpy integers are integers


def test_several_followers_step_and_render():
    for formation in ("chain", "wedge"):
        env = fb.Env(maps="suite", seed=3, followers=3, formation=formation)
        obs, info = env.reset()
        assert obs.shape == env.observation_space.shape  # the paper's observation: the first follower
        for _ in range(20):
            obs, reward, terminated, truncated, info = env.step(4)
            if terminated or truncated:
                break
        assert np.isfinite(reward)
        assert env.render().ndim == 3
