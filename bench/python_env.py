#!/usr/bin/env python3
"""Steps per second of formation_bench.Env and VectorEnv(16) with random actions on hard, beside
BM_EnvStep/bullet (bench_world) measured in the same run.

    PYTHONPATH=build/python /usr/bin/python3 bench/python_env.py [--seconds 5] [--bench build/bin/bench_world]

Targets (SPEC section 12, issue "The world and the bench from Python"): VectorEnv(16) at least
150,000 steps/s on 2 cores; one Env at least half of BM_EnvStep's decisions per second.
"""
import argparse
import json
import os
import subprocess
import time

import numpy as np

import formation_bench as fb


def env_rate(seconds, maps):
    env = fb.Env(maps=maps, seed=1)
    actions = np.random.default_rng(0).integers(0, env.action_space.n, 1 << 16).tolist()
    env.reset()
    steps, t0, k = 0, time.perf_counter(), 0
    while True:
        for _ in range(1000):
            _, _, term, trunc, _ = env.step(actions[k])
            k = (k + 1) & 0xFFFF
            if term or trunc:
                env.reset()
        steps += 1000
        if time.perf_counter() - t0 >= seconds:
            return steps / (time.perf_counter() - t0)


def vector_rate(seconds, n, threads, maps):
    venv = fb.VectorEnv(n, threads=threads, maps=maps, seed=1)
    actions = np.random.default_rng(0).integers(0, 40, (256, n))
    venv.reset()
    steps, t0, k = 0, time.perf_counter(), 0
    while True:
        for _ in range(100):
            venv.step(actions[k])
            k = (k + 1) & 255
        steps += 100 * n
        if time.perf_counter() - t0 >= seconds:
            return steps / (time.perf_counter() - t0)


def bm_env_step(binary):
    out = subprocess.run([binary, "--benchmark_filter=BM_EnvStep/bullet$", "--benchmark_format=json"],
                         check=True, capture_output=True, text=True).stdout
    b = json.loads(out)["benchmarks"][0]
    return b["items_per_second"]


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--seconds", type=float, default=5.0)
    p.add_argument("--maps", default="hard")
    p.add_argument("--bench", default="build/bin/bench_world")
    p.add_argument("--threads", type=int, default=os.cpu_count() or 1)
    a = p.parse_args()
    bm = bm_env_step(a.bench)
    single = env_rate(a.seconds, a.maps)
    vec = vector_rate(a.seconds, 16, a.threads, a.maps)
    print(f"BM_EnvStep/bullet      {bm:10.0f} decisions/s (C++, v = 0.3 m/s, random w)")
    print(f"Env                    {single:10.0f} steps/s ({single / bm:.2f} x BM_EnvStep; target >= 0.5)")
    print(f"VectorEnv(16), {a.threads} threads {vec:10.0f} steps/s ({vec / bm:.2f} x BM_EnvStep; target >= 150,000)")


if __name__ == "__main__":
    main()
