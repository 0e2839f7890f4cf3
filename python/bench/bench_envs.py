"""Environment steps per second of qms/Reach-v0's vector environment (100 Hz control, 10 plant
steps per environment step) for N = 1, 16, 256, 1024, the Python overhead of a batched step,
and the cost of a Python controller's call per controller step.

    python3 python/bench/bench_envs.py [--seconds 3]
"""

import argparse
import os
import sys
import time

import gymnasium
import numpy as np

import qms

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "tests"))
from controllers import HoverPD  # noqa: E402


class _Timed:
    """The Rust batch, its step timed (the rest of a `step` is the Python side)."""

    def __init__(self, inner):
        self.inner, self.seconds = inner, 0.0

    def step(self, *arrays):
        t0 = time.perf_counter()
        self.inner.step(*arrays)
        self.seconds += time.perf_counter() - t0

    def __getattr__(self, name):
        return getattr(self.inner, name)


def vector_rate(n, seconds):
    venv = gymnasium.make_vec("qms/Reach-v0", num_envs=n, vectorization_mode="vector_entry_point")
    venv.reset(seed=0)
    actions = np.zeros((n, 6))
    timed = _Timed(venv._env)
    venv._env = timed
    steps, start = 0, time.perf_counter()
    while time.perf_counter() - start < seconds:
        venv.step(actions)
        steps += 1
    wall = time.perf_counter() - start
    return steps * n / wall, steps * n / timed.seconds, 1.0 - timed.seconds / wall


def controller_cost(seconds_of_flight=20.0):
    scenario = qms.Scenario.paper().until(seconds_of_flight)
    t0 = time.perf_counter()
    qms.run(scenario, controller="pid")
    base = time.perf_counter() - t0
    pd = HoverPD()
    t0 = time.perf_counter()
    qms.run(scenario, controller=pd)
    with_python = time.perf_counter() - t0
    return (with_python - base) / pd.calls, pd.calls


def rotorpy_rate(n, seconds):
    """RotorPy's own batched environment (its default: one RK4 step of 10 ms per environment
    step, a Crazyflie, motor-speed commands, on the CPU). `pip install rotorpy torchdiffeq
    roma stable-baselines3` (rotorpy 3.0.0 imports the last three without declaring them;
    its vector environment is a Stable-Baselines3 `VecEnv`)."""
    import torch
    from rotorpy.learning.quadrotor_environments import make_default_vec_env
    from rotorpy.vehicles.crazyflie_params import quad_params

    torch.set_num_threads(os.cpu_count())
    env = make_default_vec_env(n, quad_params, "cmd_motor_speeds", torch.device("cpu"))
    env.reset()
    actions = np.zeros((n, 4), dtype=np.float32)
    steps, start = 0, time.perf_counter()
    while time.perf_counter() - start < seconds:
        env.step(actions)
        steps += 1
    return steps * n / (time.perf_counter() - start)


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--seconds", type=float, default=3.0)
    parser.add_argument("--rotorpy", action="store_true",
                        help="also time RotorPy's batched environment (pip install rotorpy torchdiffeq "
                             "roma stable-baselines3)")
    args = parser.parse_args()
    print(f"cores: {os.cpu_count()}")
    print("| N | env steps/s | in Rust alone | Python overhead |")
    print("|---|---|---|---|")
    for n in [1, 16, 256, 1024]:
        rate, rust, overhead = vector_rate(n, args.seconds)
        print(f"| {n} | {rate:,.0f} | {rust:,.0f} | {100 * overhead:.1f}% |")
    if args.rotorpy:
        print("RotorPy (one 10 ms RK4 step per environment step; QMS takes ten of 1 ms):")
        print("| N | env steps/s | plant steps/s |")
        print("|---|---|---|")
        for n in [1, 16, 256, 1024]:
            rate = rotorpy_rate(n, args.seconds)
            print(f"| {n} | {rate:,.0f} | {rate:,.0f} |")
    cost, calls = controller_cost()
    print(f"Python controller: {cost * 1e6:.1f} us per call over {calls} calls "
          "(a 20 s paper run with HoverPD against the same run with pid)")


if __name__ == "__main__":
    main()
