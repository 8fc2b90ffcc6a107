#!/usr/bin/env python3
"""The paper's controller over a batch field spec, run through Python: the success rate, and,
given the results of `snookie batch run` on the same spec, a run-by-run comparison.

    PYTHONPATH=build/default/python python3 examples/python/evaluate_paper_controller.py \
        worlds/fields/avoidance_walls_paper.yaml --runs 40 [--compare walls.sqlite]

Each run's world is FieldSpec.world(point, run), the world the batch runs; the success rate
counts runs that end without contact (ok or reached), as `snookie batch report` does.
"""

import argparse
import math
import sqlite3
import sys
import time

import snookie


def wilson(successes: int, n: int, z: float = 1.959963984540054):
    if n == 0:
        return (0.0, 1.0)
    p = successes / n
    centre = (p + z * z / (2 * n)) / (1 + z * z / n)
    half = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / (1 + z * z / n)
    return (max(0.0, centre - half), min(1.0, centre + half))


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("spec")
    parser.add_argument("--runs", type=int, help="runs per grid point (default: the spec's)")
    parser.add_argument("--compare", help="results of `snookie batch run` on the same spec")
    args = parser.parse_args()

    spec = snookie.FieldSpec.load(args.spec)
    runs = args.runs or spec.runs_per_point
    outcomes = {}
    start = time.perf_counter()
    for point in range(spec.grid_points):
        for run in range(runs):
            outcome = snookie.Simulation(spec.world(point, run)).run()
            outcomes[(point, run)] = outcome.result.label
    seconds = time.perf_counter() - start
    n = len(outcomes)
    successes = sum(label in ("ok", "reached") for label in outcomes.values())
    low, high = wilson(successes, n)
    print(f"{n} runs in {seconds:.1f} s: success {successes / n:.3f} "
          f"[{low:.3f}, {high:.3f}] (Wilson 95 %)")

    if args.compare:
        db = sqlite3.connect(args.compare)
        rows = dict(((p, r), o) for p, r, o in
                    db.execute("SELECT point, run, outcome FROM runs"))
        same = [key for key in outcomes if key in rows]
        differ = [key for key in same if rows[key] != outcomes[key]]
        batch_successes = sum(rows[k] in ("ok", "reached") for k in same)
        print(f"batch: {len(same)} of these runs, success {batch_successes / max(1, len(same)):.3f}; "
              f"{len(differ)} outcomes differ")
        if differ:
            for key in differ[:10]:
                print(f"  point {key[0]} run {key[1]}: python {outcomes[key]}, batch {rows[key]}")
            return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
