"""formation-bench from Python: the leader-follower world with Gymnasium's API, a vector of
worlds stepped in C++ threads, maps, models and the bench (SPEC section 12).

    import formation_bench as fb
    env = fb.Env(maps="hard", seed=1)
    obs, info = env.reset()
    obs, reward, terminated, truncated, info = env.step(env.action_space.sample())

Everything runs in the C++ libraries; this package adds the spaces and the data folder.
"""

import json
import os
import pathlib

import numpy as np

from . import _core
from .spaces import GYMNASIUM, Box, Discrete, MultiDiscrete

__all__ = ["Env", "VectorEnv", "Map", "Model", "load_map", "parse_map", "make_map", "describe_map",
           "save_model", "compare", "episodes", "OUTCOMES", "GYMNASIUM", "data_dir"]


def _find_data_dir():
    """$FB_DATA_DIR, else the repository's data/ above this package, else ./data."""
    if os.environ.get("FB_DATA_DIR"):
        return os.environ["FB_DATA_DIR"]
    here = pathlib.Path(__file__).resolve().parent
    for d in [here, *here.parents]:
        if (d / "data" / "maps").is_dir():
            return str(d / "data")
    return "data"


_core.set_data_dir(_find_data_dir())
data_dir = _core.data_dir
Map, Model = _core.Map, _core.Model
load_map, parse_map, make_map, describe_map = _core.load_map, _core.parse_map, _core.make_map, _core.describe_map
save_model, OUTCOMES = _core.save_model, _core.OUTCOMES


def _observation_space(core):
    return Box(core.observation_low, core.observation_high, (core.observation_size,), np.float32)


class Env(_core.EnvCore):
    """One leader-follower world with Gymnasium's API.

    Env(maps="hard", seed=None, delay=None, conditions="nominal", followers=1, formation="chain",
        sensing="paper", guidance="gate", actions="golden", stack=1, backend="bullet", max_decisions=400,
        guidance_lookahead_m=1.5, guidance_margin_m=0.1, render_mode="rgb_array")

    maps: easy, medium, hard, generalization (or paper), varied, suite, clutter, a map file or folder, a
    Map or a list of Maps. Episode k of seed S is the evaluator's episode k of seed S (its map,
    starts and conditions); reset(seed=S) starts from episode 0 of S, reset() takes the next, and
    reset(options={"episode": k}) episode k. delay: the follower's true delay in decisions (None:
    the conditions' draw, 4 under nominal). Observations are the paper's 36 features (57 with
    sensing="follower"), `stack` of them oldest first; actions index the table (40 by default);
    the reward is eq. 8's. guidance="path" points the waypoint along the map's reference path,
    guidance_lookahead_m ahead, the path keeping guidance_margin_m beyond the robot's radius.
    followers: 1 to 4 in a formation="chain" or "wedge" (docs/formations.md); the observation shows
    the first follower, as the paper's does.
    """

    metadata = {"render_modes": ["rgb_array"], "render_fps": 5}

    def __init__(self, maps="hard", seed=None, delay=None, conditions="nominal", followers=1, formation="chain",
                 sensing="paper",
                 guidance="gate", actions="golden", stack=1, backend="bullet", max_decisions=400,
                 guidance_lookahead_m=1.5, guidance_margin_m=0.1, render_mode="rgb_array"):
        if render_mode not in (None, "rgb_array"):
            raise ValueError(f"render_mode must be 'rgb_array' or None, got {render_mode!r}")
        super().__init__(maps=maps, seed=seed, delay=delay, conditions=conditions, followers=followers,
                         formation=formation, sensing=sensing, guidance=guidance, actions=actions, stack=stack, backend=backend,
                         max_decisions=max_decisions, guidance_lookahead_m=guidance_lookahead_m,
                         guidance_margin_m=guidance_margin_m)
        self.render_mode = render_mode
        self.observation_space = _observation_space(self)
        self.action_space = Discrete(self.n_actions)
        self.spec = None
        self.reward_range = (-float("inf"), float("inf"))

    @property
    def unwrapped(self):
        return self

    def render(self):
        """The episode so far as an RGB array (height, width, 3): the room, both paths, both robots."""
        return self.render_rgb()

    def close(self):
        pass

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()
        return False


class VectorEnv(_core.VectorCore):
    """num_envs worlds stepped together in C++ threads, with Gymnasium's vector API.

    VectorEnv(num_envs, threads=None, autoreset_mode="next_step", **Env arguments)

    step(actions) takes an integer array (num_envs,) and returns observations (num_envs, size)
    float32, rewards float64, terminated and truncated bool arrays and an info dict whose
    "outcome" array holds, per world, 0 while it runs and else 1 + the index of its outcome in
    OUTCOMES[1:]. Auto-reset as Gymnasium's: "next_step" (its default) resets a world that ended
    at the next call, which returns its first observation with reward 0 and ignores its action;
    "same_step" resets it at once and returns its last observation in info["final_obs"] where
    info["_final_obs"] is set. World i's base seed is seed + i.
    """

    metadata = {"render_modes": ["rgb_array"], "autoreset_mode": "next_step"}

    def __init__(self, num_envs, threads=None, autoreset_mode="next_step", maps="hard", seed=None, delay=None,
                 conditions="nominal", followers=1, formation="chain",
                 sensing="paper", guidance="gate", actions="golden", stack=1,
                 backend="bullet", max_decisions=400, guidance_lookahead_m=1.5, guidance_margin_m=0.1):
        if threads is None:
            threads = max(1, min(os.cpu_count() or 1, 256))
        super().__init__(num_envs, threads, autoreset_mode, maps=maps, seed=seed, delay=delay, conditions=conditions,
                         followers=followers, formation=formation, sensing=sensing, guidance=guidance, actions=actions, stack=stack,
                         backend=backend, max_decisions=max_decisions, guidance_lookahead_m=guidance_lookahead_m,
                         guidance_margin_m=guidance_margin_m)
        self.autoreset_mode = autoreset_mode
        first = self.env(0)
        self.single_observation_space = _observation_space(first)
        self.single_action_space = Discrete(first.n_actions)
        n = self.num_envs
        self.observation_space = Box(np.tile(first.observation_low, (n, 1)), np.tile(first.observation_high, (n, 1)),
                                     (n, first.observation_size), np.float32)
        self.action_space = MultiDiscrete(np.full(n, first.n_actions))

    def render(self):
        """Every world's episode so far as RGB arrays."""
        return [self.env(i).render_rgb() for i in range(self.num_envs)]

    def close(self):
        pass


def compare(controllers, maps="hard", episodes=500, seed=1, delay=None, delays=None, conditions="nominal",
            model=None, threads=2, backend="bullet", leader_only=False, followers=1, formation="chain"):
    """Runs controllers over the same episodes as `compare` does and returns its summary.json as
    plain dicts: {"format", "runs": [...], "paired": [...]}. controllers and maps: a name or a
    list (presets, NAME:key=value specs; map sets, files, folders). followers: 1 to 4 in a
    formation="chain" or "wedge"."""
    return json.loads(_core.compare_json(controllers, maps=maps, episodes=episodes, seed=seed, delay=delay,
                                         delays=delays, conditions=conditions, model=model, threads=threads,
                                         backend=backend, leader_only=leader_only, followers=followers,
                                         formation=formation))


def episodes(controller, maps="hard", episodes=10, seed=1, delay=None, conditions="nominal", model=None, threads=2,
             backend="bullet", leader_only=False, followers=1, formation="chain", trajectories=0):
    """One controller's episodes as the evaluator scores them: a dict per episode (outcome,
    decisions, clearances, formation error, ...), the first `trajectories` (at most 20) with their
    poses per decision as arrays (decisions + 1, 3) under "leader_traj" and "follower_traj"."""
    return _core.episodes(controller, maps=maps, episodes=episodes, seed=seed, delay=delay, conditions=conditions,
                          model=model, threads=threads, backend=backend, leader_only=leader_only,
                          followers=followers, formation=formation, trajectories=trajectories)
