#!/usr/bin/env python3
"""Learns wall avoidance with the cross-entropy method (NumPy only): a small policy from the
eight filtered voltages to a bearing change, trained in snookie.env.AvoidanceEnv on walls at
±80° incidence, then compared with the paper's controller on walls it has not seen.

    PYTHONPATH=build/default/python python3 examples/python/train_cem.py --out out/cem

The policy: bearing change = (π/2) tanh(w · (U_hp / 1 mV) + b), nine numbers; the speed stays
0.1 m/s. Each iteration draws `population` policies from a Gaussian, scores each on the same
`episodes` training walls (drawn once), and refits the Gaussian to the best fifth. The
environment's reward is kept but for the collision penalty (--collision-reward, -100): at the
default -10 a metre or two of progress into the wall outscores avoiding it. The
learning curve (mean and best score per iteration) goes to OUT/learning_curve.png when
matplotlib is there (python3-matplotlib).
"""

import argparse
import json
import math
import os
import sys

import numpy as np

import snookie
from snookie.env import AvoidanceEnv

HERE = os.path.dirname(os.path.abspath(__file__))
SPEC = os.path.join(HERE, "..", "..", "worlds", "fields", "avoidance_walls_paper.yaml")


def policy_action(theta: np.ndarray, obs: np.ndarray) -> np.ndarray:
    z = float(theta[:8] @ (obs[:8] * 1e3) + theta[8])
    return np.array([0.5 * math.pi * math.tanh(z), 0.1])


def episode(env: AvoidanceEnv, theta: np.ndarray, seed: int):
    obs, _ = env.reset(seed=seed)
    total, info = 0.0, {}
    while True:
        obs, reward, terminated, truncated, info = env.step(policy_action(theta, obs))
        total += reward
        if terminated or truncated:
            return total, info


def heading_change(sim: snookie.Simulation) -> float:
    return abs(math.atan2(math.sin(sim.state().yaw), math.cos(sim.state().yaw)))


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--spec", default=SPEC)
    parser.add_argument("--iterations", type=int, default=15)
    parser.add_argument("--population", type=int, default=20)
    parser.add_argument("--episodes", type=int, default=6)
    parser.add_argument("--episode-seconds", type=float, default=40.0)
    parser.add_argument("--test-walls", type=int, default=20)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--collision-reward", type=float, default=-100.0,
                        help="per contact; it must outweigh the progress made before one")
    parser.add_argument("--out", default="out/cem")
    args = parser.parse_args()
    os.makedirs(args.out, exist_ok=True)

    rng = np.random.default_rng(args.seed)
    env = AvoidanceEnv(args.spec, time_limit=args.episode_seconds,
                       collision_reward=args.collision_reward)
    mean, std = np.zeros(9), np.full(9, 1.0)
    elite = max(2, args.population // 5)
    curve = []
    seeds = rng.integers(2**31 - 1, size=args.episodes)  # the training walls, kept throughout
    for it in range(args.iterations):
        thetas = mean + std * rng.standard_normal((args.population, 9))
        scores = np.array([np.mean([episode(env, th, int(s))[0] for s in seeds])
                           for th in thetas])
        best = thetas[np.argsort(scores)[-elite:]]
        mean, std = best.mean(axis=0), best.std(axis=0) + 0.05
        curve.append((float(scores.mean()), float(scores.max())))
        print(f"iteration {it + 1}: mean score {scores.mean():.2f}, best {scores.max():.2f}",
              flush=True)

    # Unseen walls (runs the training never drew: seeds from another generator), the learned
    # policy against the paper's controller (the world's own autopilot with §VI).
    spec = snookie.FieldSpec.load(args.spec)
    test_rng = np.random.default_rng(args.seed + 1_000_003)
    learned = {"collisions": 0, "turned_round": 0}
    paper = {"collisions": 0, "turned_round": 0}
    for _ in range(args.test_walls):
        seed = int(test_rng.integers(2**31 - 1))
        _, info = episode(env, mean, seed)
        learned["collisions"] += info["outcome"] == "collision"
        learned["turned_round"] += heading_change(env.simulation) > math.pi / 2
        sim = snookie.Simulation(spec.world(info["point"], info["run"]),
                                 duration=args.episode_seconds, stop_on_contact=True)
        outcome = sim.run()
        paper["collisions"] += outcome.result == snookie.Result.COLLISION
        paper["turned_round"] += heading_change(sim) > math.pi / 2
    summary = {"iterations": args.iterations, "population": args.population,
               "episodes": args.episodes, "test_walls": args.test_walls,
               "policy": mean.tolist(), "curve": curve, "learned": learned, "paper": paper}
    with open(os.path.join(args.out, "summary.json"), "w") as f:
        json.dump(summary, f, indent=2)
    print(f"{args.test_walls} unseen walls: learned policy {learned['collisions']} collisions, "
          f"{learned['turned_round']} turned round; paper's controller {paper['collisions']} "
          f"collisions, {paper['turned_round']} turned round")

    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("matplotlib not installed: no learning curve", file=sys.stderr)
        return 0
    fig, ax = plt.subplots(figsize=(6, 3.5), dpi=120)
    x = np.arange(1, len(curve) + 1)
    ax.plot(x, [c[0] for c in curve], "o-", label="population mean")
    ax.plot(x, [c[1] for c in curve], "s--", label="best")
    ax.set_xlabel("iteration")
    ax.set_ylabel(f"score (mean of {args.episodes} episodes)")
    ax.set_title("Cross-entropy method, walls at ±80° incidence")
    ax.legend()
    fig.tight_layout()
    fig.savefig(os.path.join(args.out, "learning_curve.png"))
    return 0


if __name__ == "__main__":
    sys.exit(main())
