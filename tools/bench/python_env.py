#!/usr/bin/env python3
"""Costs of the Python environments against the C++ closed loop in the same world, as ratios
measured in one run (the machine's speed drifts from hour to hour; compare only within a run).

    PYTHONPATH=build/default/python python3 tools/bench/python_env.py [--seconds 5] [--repeat 3]

* C++ closed loop: Simulation.run() of the spec's run 0 with the autopilot on its set points
  (avoidance off, as the environment flies it), per controller tick.
* AvoidanceEnv.step, set points and thrusters, per step (one tick).
* VectorEnv of n environments on 2 threads (and on 1) against n AvoidanceEnvs stepped one
  after the other.
The walls are 1-2 m ahead: in the default 5 s no run reaches one, so every step is a cruise.
The Python overhead is (env step - C++ tick) / C++ tick.
"""

import argparse
import os
import sys
import time

import numpy as np

import snookie
from snookie.env import AvoidanceEnv, VectorEnv

HERE = os.path.dirname(os.path.abspath(__file__))
SPEC = os.path.join(HERE, "..", "..", "worlds", "fields", "avoidance_walls_paper.yaml")


def best_of(repeat, f):
    return min(f() for _ in range(repeat))


def cpp_tick(spec, seconds):
    world = snookie.FieldSpec.load(spec).world(0, 0)
    sim = snookie.Simulation(world, duration=seconds, avoidance=False, stop_on_contact=True,
                             record_interval=0.1)  # as the environment runs it
    t = time.perf_counter()
    sim.run()
    ticks = sim.step_count * sim.dt * world.control_rate
    return (time.perf_counter() - t) / ticks


def env_step(spec, seconds, action_mode, action):
    env = AvoidanceEnv(spec, action=action_mode, time_limit=seconds)
    env.reset(options={"point": 0, "run": 0})
    n = 0
    t = time.perf_counter()
    while True:
        _, _, term, trunc, _ = env.step(action)
        n += 1
        if term or trunc:
            break
    return (time.perf_counter() - t) / n


def serial_step(spec, seconds, n):
    envs = [AvoidanceEnv(spec, time_limit=seconds) for _ in range(n)]
    for i, env in enumerate(envs):
        env.reset(seed=i)
    steps = int(seconds * 100) - 1
    t = time.perf_counter()
    for _ in range(steps):
        for env in envs:
            env.step([0.0, 0.1])
    return (time.perf_counter() - t) / steps


def vector_step(spec, seconds, n, threads):
    vec = VectorEnv(n, spec, threads=threads, time_limit=seconds)
    vec.reset(seed=0)
    actions = np.tile([0.0, 0.1], (n, 1))
    steps = int(seconds * 100) - 1
    t = time.perf_counter()
    for _ in range(steps):
        vec.step(actions)
    return (time.perf_counter() - t) / steps


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--spec", default=SPEC)
    parser.add_argument("--seconds", type=float, default=5.0)
    parser.add_argument("--repeat", type=int, default=3)
    args = parser.parse_args()
    s, r = args.spec, args.repeat
    cpp = best_of(r, lambda: cpp_tick(s, args.seconds))
    sp = best_of(r, lambda: env_step(s, args.seconds, "setpoints", [0.0, 0.1]))
    th = best_of(r, lambda: env_step(s, args.seconds, "thrusters", [0.3, 0.3, 0.3, 0.3, 0, 0]))
    print(f"C++ closed loop: {cpp * 1e6:.1f} us per tick")
    print(f"AvoidanceEnv, set points: {sp * 1e6:.1f} us per step "
          f"({1 / sp:.0f} steps/s), Python overhead {100 * (sp - cpp) / cpp:.0f} %")
    print(f"AvoidanceEnv, thrusters: {th * 1e6:.1f} us per step, "
          f"Python overhead {100 * (th - cpp) / cpp:.0f} %")
    for n in (2, 8):
        serial = best_of(r, lambda: serial_step(s, args.seconds, n))
        one = best_of(r, lambda: vector_step(s, args.seconds, n, 1))
        pooled = best_of(r, lambda: vector_step(s, args.seconds, n, 2))
        print(f"VectorEnv({n}): {pooled * 1e6 / n:.1f} us per env step on 2 threads, "
              f"{one * 1e6 / n:.1f} on 1, {serial * 1e6 / n:.1f} for {n} AvoidanceEnvs one "
              f"after the other: {serial / pooled:.2f}x faster than serial; "
              f"{n / pooled:.0f} env steps/s")
    return 0


if __name__ == "__main__":
    sys.exit(main())
