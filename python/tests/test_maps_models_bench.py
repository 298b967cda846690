"""Maps, descriptors, models and compare() from Python."""
import json

import numpy as np
import pytest

import formation_bench as fb


def test_make_load_and_describe_maps(tmp_path):
    m = fb.make_map("suite", 12)
    assert m.name == "suite-00012" and len(m.obstacles) > 0
    again = fb.make_map("suite", 12)
    assert again.to_yaml() == m.to_yaml()
    path = tmp_path / "room.yaml"
    m.save(str(path))
    loaded = fb.load_map(str(path))
    assert loaded.name == m.name
    assert fb.parse_map(path.read_text()).name == m.name
    d = fb.describe_map(loaded)
    assert d["path_length_m"] > 0 and 0 <= d["difficulty"] and isinstance(d["difficulty_bin"], str)
    assert fb.make_map("hard").name
    assert fb.make_map("clutter", 150).to_yaml() == fb.load_map("data/maps/clutter/clutter-00150.yaml").to_yaml()
    env = fb.Env(maps=[m, fb.make_map("paper", 3)])
    assert env.reset(seed=1)[1]["map"] == m.name
    assert env.reset()[1]["map"] != m.name


def test_bad_maps_raise(tmp_path):
    with pytest.raises(ValueError, match="family must be"):
        fb.make_map("maze", 1)
    with pytest.raises(ValueError, match="seed must be non-negative"):
        fb.make_map("suite", -1)
    with pytest.raises(ValueError):
        fb.parse_map("format: formation-bench-map/1\nbounds: [1, 2]\n")
    bad = tmp_path / "bad.yaml"
    bad.write_text("not: a map\n")
    with pytest.raises(ValueError, match="bad.yaml"):
        fb.load_map(str(bad))
    with pytest.raises(ValueError):
        fb.load_map(str(tmp_path / "missing.yaml"))


def test_model_acts_and_round_trips(tmp_path):
    model = fb.Model("data/models/leader.pt")
    info = model.info
    assert info["inputs"] == info["observation_size"] * info["stack"]
    x = np.random.default_rng(0).random((5, info["inputs"]), dtype=np.float32)
    q = model.q_values(x)
    assert q.shape == (5, info["n_actions"])
    np.testing.assert_array_equal(model.act(x), q.argmax(1))
    assert isinstance(model.act(x[0]), int)
    sd = model.state_dict()
    out = tmp_path / "copy.pt"
    h = fb.save_model(str(out), sd, stack=info["stack"], actions=info["actions"], sensing=info["sensing"],
                      guidance=info["guidance"], hidden=info["hidden"], layers=info["layers"], head=info["head"])
    assert h.startswith("fnv1a64:")
    np.testing.assert_array_equal(fb.Model(str(out)).q_values(x), q)


def test_bad_models_raise(tmp_path):
    with pytest.raises(ValueError, match="missing.pt"):
        fb.Model(str(tmp_path / "missing.pt"))
    junk = tmp_path / "junk.pt"
    junk.write_bytes(b"not a model")
    with pytest.raises(ValueError, match="junk.pt"):
        fb.Model(str(junk))
    model = fb.Model("data/models/leader.pt")
    with pytest.raises(ValueError, match="shape"):
        model.act(np.zeros(3, np.float32))
    sd = model.state_dict()
    with pytest.raises(ValueError, match="has no 'trunk.0.weight'"):
        fb.save_model(str(tmp_path / "x.pt"), {k: v for k, v in sd.items() if k != "trunk.0.weight"}, stack=3,
                      sensing="follower", actions="golden@0.45")
    with pytest.raises(ValueError, match="wrong shape"):
        fb.save_model(str(tmp_path / "x.pt"), sd, stack=2, sensing="follower", actions="golden@0.45")
    with pytest.raises(ValueError, match="unknown entry"):
        fb.save_model(str(tmp_path / "x.pt"), {**sd, "extra": np.zeros(2, np.float32)}, stack=3, sensing="follower",
                      actions="golden@0.45")
    assert not (tmp_path / "x.pt").exists()


def test_compare_returns_the_summary_as_dicts():
    s = fb.compare(["apf", "ompl"], maps=["easy"], episodes=4, seed=3)
    json.dumps(s)  # plain dicts, lists, numbers and strings
    assert s["format"] == "formation-bench-summary/1"
    assert [r["label"] for r in s["runs"]] == ["apf", "ompl"]
    run = s["runs"][0]
    assert run["episodes"] == 4 and 0 <= run["success_rate"] <= 1
    assert len(s["paired"]) == 1


def test_compare_bad_arguments_raise():
    with pytest.raises(ValueError, match="episodes must be in"):
        fb.compare("apf", episodes=0)
    with pytest.raises(ValueError, match="unknown controller|no such"):
        fb.compare("teleport", episodes=2)
    with pytest.raises(ValueError, match="no such map"):
        fb.compare("apf", maps="nowhere", episodes=2)
    with pytest.raises(TypeError, match="controllers must be"):
        fb.compare([1, 2], episodes=2)
    with pytest.raises(ValueError, match="delay must be in"):
        fb.compare("apf", episodes=2, delay=-3)


def test_readme_python_blocks_run():
    """Every ```python block of the README runs as written."""
    import contextlib
    import io
    import re
    text = open("README.md", encoding="utf-8").read()
    blocks = re.findall(r"```python\n(.*?)```", text, re.S)
    assert blocks
    for b in blocks:
        with contextlib.redirect_stdout(io.StringIO()):
            exec(compile(b, "README.md", "exec"), {})


def test_compare_with_several_followers():
    s = fb.compare("apf", maps="hard", episodes=3, followers=2, formation="wedge")
    run = s["runs"][0]
    assert run["followers"] == 2 and run["formation"] == "wedge"
    assert len(run["per_follower"]) == 2
    with pytest.raises(ValueError, match="followers must be in"):
        fb.compare("apf", maps="hard", episodes=2, followers=7)
