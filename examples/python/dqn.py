#!/usr/bin/env python3
"""A one-file Dueling double DQN (CleanRL style) on formation_bench.VectorEnv, saved in the
toolkit's model file format so that `compare --controllers dqn:model=FILE` runs it.

    PYTHONPATH=build/python python3 examples/python/dqn.py --out runs/python-dqn

Everything the run does reads top to bottom in train(); every setting is a field of Args with
its flag. The network is the paper's (3 x Linear 256 + LayerNorm + ReLU, value and advantage
streams), named as the C++ QNetwork names its parameters, so save_model takes its state_dict.
"""
import argparse
import dataclasses
import json
import os
import pathlib
import time

import numpy as np
import torch
import torch.nn as nn
import torch.nn.functional as F

import formation_bench as fb


@dataclasses.dataclass
class Args:
    out: str = "runs/python-dqn"      # output folder: model.pt, settings.json, training.csv
    seed: int = 1                     # seeds the worlds, the network and exploration
    maps: str = "generalization"      # training rooms (a fresh seeded room per episode)
    num_envs: int = 12                # worlds stepped together
    total_steps: int = 600_000        # transitions collected (all worlds together)
    max_minutes: float = 13.0         # stop early (and save) after this long
    stack: int = 3                    # observations stacked (the paper's 3)
    buffer: int = 100_000             # replay capacity
    batch: int = 128                  # minibatch size
    gamma: float = 0.99               # discount
    lr: float = 3e-4                  # Adam's learning rate, annealed linearly to 0
    tau: float = 0.005                # Polyak rate of the target network
    average_tau: float = 1e-3         # rate of the weight average that is saved (0: save the online net)
    learning_starts: int = 5_000      # transitions before the first update
    updates_per_step: int = 1         # gradient updates per step of every world
    eps_start: float = 1.0            # exploration, linear from eps_start ...
    eps_end: float = 0.05             # ... to eps_end ...
    eps_fraction: float = 0.4         # ... over this fraction of total_steps
    grad_clip: float = 10.0           # gradient-norm clip
    threads: int = 2                  # VectorEnv threads
    torch_threads: int = 1            # torch's threads (on 2 cores one is faster: 5 ms an update, not 29)
    eval_episodes: int = 200          # compare on hard at the end (0: skip)


def parse_args():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    for f in dataclasses.fields(Args):
        p.add_argument("--" + f.name.replace("_", "-"), type=type(f.default), default=f.default)
    a = Args(**vars(p.parse_args()))
    if a.num_envs < 1 or a.total_steps < a.num_envs or a.batch < 1 or a.buffer < a.batch:
        p.error("need num_envs >= 1, total_steps >= num_envs and buffer >= batch >= 1")
    return a


class QNetwork(nn.Module):
    """The paper's Dueling network (SPEC section 5), parameter names as in learning/q_network.cpp."""

    def __init__(self, inputs, actions, hidden=256, layers=3, head=128):
        super().__init__()
        trunk, n = [], inputs
        for _ in range(layers):
            trunk += [nn.Linear(n, hidden), nn.LayerNorm(hidden), nn.ReLU()]
            n = hidden
        self.trunk = nn.Sequential(*trunk)
        self.value = nn.Sequential(nn.Linear(hidden, head), nn.ReLU(), nn.Linear(head, 1))
        self.advantage = nn.Sequential(nn.Linear(hidden, head), nn.ReLU(), nn.Linear(head, actions))

    def forward(self, x):
        f = self.trunk(x)
        a = self.advantage(f)
        return self.value(f) + a - a.mean(1, keepdim=True)


class Replay:
    """Uniform replay of (obs, action, reward, next obs, terminated) in numpy arrays."""

    def __init__(self, capacity, size, rng):
        self.obs = np.zeros((capacity, size), np.float32)
        self.next_obs = np.zeros((capacity, size), np.float32)
        self.action = np.zeros(capacity, np.int64)
        self.reward = np.zeros(capacity, np.float32)
        self.terminated = np.zeros(capacity, np.float32)
        self.capacity, self.n, self.i, self.rng = capacity, 0, 0, rng

    def add(self, obs, action, reward, next_obs, terminated):
        for k in range(len(action)):
            j = self.i
            self.obs[j], self.next_obs[j] = obs[k], next_obs[k]
            self.action[j], self.reward[j], self.terminated[j] = action[k], reward[k], terminated[k]
            self.i = (j + 1) % self.capacity
            self.n = min(self.n + 1, self.capacity)

    def sample(self, batch):
        j = self.rng.integers(0, self.n, batch)
        return tuple(torch.from_numpy(x[j]) for x in (self.obs, self.action, self.reward, self.next_obs, self.terminated))


def save(net, path, args):
    weights = {k: v.detach().numpy() for k, v in net.state_dict().items()}
    settings = {k: str(v) for k, v in dataclasses.asdict(args).items() if k not in ("out", "max_minutes", "eval_episodes")}
    settings["trainer"] = "examples/python/dqn.py"
    return fb.save_model(str(path), weights, stack=args.stack, actions="golden", sensing="paper", guidance="gate",
                         settings=settings)


def train(a):
    out = pathlib.Path(a.out)
    out.mkdir(parents=True, exist_ok=True)
    torch.manual_seed(a.seed)
    torch.set_num_threads(a.torch_threads)
    rng = np.random.default_rng(a.seed)
    envs = fb.VectorEnv(a.num_envs, threads=a.threads, maps=a.maps, seed=a.seed * 1000, stack=a.stack)
    n_actions, size = envs.single_action_space.n, envs.single_observation_space.shape[0]
    q, target, average = QNetwork(size, n_actions), QNetwork(size, n_actions), QNetwork(size, n_actions)
    target.load_state_dict(q.state_dict())
    average.load_state_dict(q.state_dict())
    opt = torch.optim.Adam(q.parameters(), lr=a.lr)
    replay = Replay(a.buffer, size, rng)

    obs, _ = envs.reset(seed=a.seed * 1000)
    reset_now = np.zeros(a.num_envs, bool)  # worlds whose next step is their auto-reset
    log = open(out / "training.csv", "w")
    log.write("steps,episodes,success_last_100,epsilon,lr,loss,wall_s\n")
    outcomes, episodes, loss_v, t0 = [], 0, float("nan"), time.time()
    steps = 0
    while steps < a.total_steps and time.time() - t0 < 60 * a.max_minutes:
        frac = steps / a.total_steps
        eps = max(a.eps_end, a.eps_start - (a.eps_start - a.eps_end) * frac / a.eps_fraction)
        with torch.no_grad():
            greedy = q(torch.from_numpy(obs)).argmax(1).numpy()
        explore = rng.random(a.num_envs) < eps
        actions = np.where(explore, rng.integers(0, n_actions, a.num_envs), greedy)
        next_obs, reward, terminated, truncated, info = envs.step(actions)
        keep = ~reset_now  # a world's auto-reset step is no transition
        replay.add(obs[keep], actions[keep], reward[keep], next_obs[keep], terminated[keep])
        ended = (terminated | truncated) & keep
        outcomes += list(info["outcome"][ended] == 1)
        episodes += int(ended.sum())
        reset_now = terminated | truncated
        obs = next_obs
        steps += a.num_envs

        if replay.n >= a.learning_starts:
            for g in opt.param_groups:
                g["lr"] = a.lr * (1.0 - frac)
            for _ in range(a.updates_per_step):
                o, act, r, o2, term = replay.sample(a.batch)
                with torch.no_grad():  # double DQN: the online net picks, the target net values
                    best = q(o2).argmax(1, keepdim=True)
                    y = r + a.gamma * (1.0 - term) * target(o2).gather(1, best).squeeze(1)
                loss = F.smooth_l1_loss(q(o).gather(1, act.unsqueeze(1)).squeeze(1), y)
                opt.zero_grad()
                loss.backward()
                nn.utils.clip_grad_norm_(q.parameters(), a.grad_clip)
                opt.step()
                with torch.no_grad():
                    for pt, pa, p in zip(target.parameters(), average.parameters(), q.parameters()):
                        pt.lerp_(p, a.tau)
                        pa.lerp_(p, a.average_tau if a.average_tau > 0 else 1.0)
                loss_v = float(loss)
        if steps % (a.num_envs * 1000) == 0:
            rate = np.mean(outcomes[-100:]) if outcomes else float("nan")
            log.write(f"{steps},{episodes},{rate:.3f},{eps:.3f},{opt.param_groups[0]['lr']:.3g},{loss_v:.4f},"
                      f"{time.time() - t0:.1f}\n")
            log.flush()
            print(f"steps {steps} episodes {episodes} success(last 100, exploring) {rate:.2f} eps {eps:.2f} "
                  f"loss {loss_v:.3f} {time.time() - t0:.0f} s", flush=True)
    wall = time.time() - t0
    model, saved = out / "model.pt", average if a.average_tau > 0 else q
    h = save(saved, model, a)
    (out / "settings.json").write_text(json.dumps({**dataclasses.asdict(a), "steps": steps, "episodes": episodes,
                                                   "wall_s": round(wall, 1), "model_hash": h}, indent=1) + "\n")
    print(f"saved {model} ({h}) after {steps} steps, {episodes} episodes, {wall:.0f} s")
    return model, saved


def main():
    a = parse_args()
    model, _ = train(a)
    if a.eval_episodes > 0:
        s = fb.compare([f"dqn:model={model}"], maps="hard", episodes=a.eval_episodes, seed=1, threads=a.threads)
        r = s["runs"][0]
        print(f"compare on hard ({r['episodes']} episodes): success {100 * r['success_rate']:.1f}% "
              f"[{100 * r['success_rate_ci95'][0]:.1f}, {100 * r['success_rate_ci95'][1]:.1f}]")
        (pathlib.Path(a.out) / "compare_hard.json").write_text(json.dumps(s, indent=1) + "\n")


if __name__ == "__main__":
    main()
