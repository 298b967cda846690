"""The Python example trains, saves in the toolkit's model format, and the file decides as the
Python network does; compare runs it."""
import importlib.util
import pathlib

import numpy as np
import torch

import formation_bench as fb

ROOT = pathlib.Path(__file__).resolve().parents[2]


def load_example():
    spec = importlib.util.spec_from_file_location("dqn_example", ROOT / "examples" / "python" / "dqn.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def test_saved_model_decides_as_the_python_network(tmp_path):
    ex = load_example()
    args = ex.Args(out=str(tmp_path / "run"), num_envs=4, total_steps=2_400, learning_starts=400, batch=32,
                   buffer=5_000, eval_episodes=0, threads=1)
    path, net = ex.train(args)
    model = fb.Model(str(path))
    assert model.info["stack"] == 3 and model.info["settings"]["trainer"] == "examples/python/dqn.py"
    env = fb.Env(maps="generalization", seed=4, stack=3)
    rng = np.random.default_rng(2)
    observations = []
    obs, _ = env.reset()
    while len(observations) < 1000:
        observations.append(obs)
        obs, _, term, trunc, _ = env.step(int(rng.integers(40)))
        if term or trunc:
            obs, _ = env.reset()
    x = np.array(observations, np.float32)
    with torch.no_grad():
        q = net(torch.from_numpy(x)).numpy()
    np.testing.assert_allclose(model.q_values(x), q, rtol=1e-4, atol=1e-4)
    np.testing.assert_array_equal(model.act(x), q.argmax(1))
    s = fb.compare([f"dqn:model={path}"], maps="easy", episodes=2, seed=1)
    assert s["runs"][0]["episodes"] == 2 and s["runs"][0]["model"]["path"] == str(path)
