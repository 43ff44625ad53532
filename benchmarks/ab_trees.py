"""Interleaved A/B of the model's speed between two source trees (e.g. this one
and an older commit unpacked with ``git archive <commit> | tar -x -C DIR``).

Each round runs one fresh process per tree, alternating, so the load from
other users of the shared machine falls on both alike. A process takes its
tree's own ``benchmarks/simulation_speed.py`` parameter sets (the seed
subject varied log-uniformly x0.5-x2, fixed seed) and times: ``pack`` of
every set (Python), ``simulate_batch`` on one thread and on two threads,
and single 100 ms landings. Read the ratios B / A, not the absolute times.

    .venv/bin/python benchmarks/ab_trees.py A_DIR B_DIR [--rounds 4] [--batch-size 200]

Ends with one JSON line (medians over rounds, per tree, and the ratios).
"""
from __future__ import annotations

import argparse
import json
import statistics
import subprocess
import sys
from pathlib import Path

CHILD = r"""
import json, sys, time, statistics
sys.path.insert(0, '.')
from benchmarks.simulation_speed import SEED, varied_parameter_sets
from model.files import read_parameter_file
from model.packed import pack
from model.simulation import simulate, simulate_batch
size = int(sys.argv[1])
params = read_parameter_file(SEED)
sets = varied_parameter_sets(params, size)
simulate(params); simulate_batch(sets[:4], threads=2)
t0 = time.perf_counter(); [pack(p) for p in sets]; pack_s = time.perf_counter() - t0
t0 = time.perf_counter(); one = simulate_batch(sets, threads=1); one_s = time.perf_counter() - t0
t0 = time.perf_counter(); simulate_batch(sets, threads=2); two_s = time.perf_counter() - t0
single = []
for _ in range(20):
    t0 = time.perf_counter(); simulate(params); single.append(time.perf_counter() - t0)
print(json.dumps({"pack_ms_per_set": 1e3 * pack_s / size, "batch_1_thread_per_s": size / one_s,
                  "batch_2_threads_per_s": size / two_s, "landing_ms": 1e3 * statistics.median(single),
                  "fastest_landing_ms": 1e3 * min(single),
                  "mean_steps": sum(r.steps for r in one) / size}))
"""


def run(tree: Path, size: int) -> dict:
    out = subprocess.run(["nice", "-n", "10", sys.executable, "-c", CHILD, str(size)], cwd=tree,
                         capture_output=True, text=True, check=True)
    return json.loads(out.stdout.strip().splitlines()[-1])


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("a", type=Path)
    parser.add_argument("b", type=Path)
    parser.add_argument("--rounds", type=int, default=4)
    parser.add_argument("--batch-size", type=int, default=200)
    args = parser.parse_args()
    rows = {"a": [], "b": []}
    for r in range(args.rounds):
        for key, tree in (("a", args.a), ("b", args.b)) if r % 2 == 0 else (("b", args.b), ("a", args.a)):
            rows[key].append(run(tree, args.batch_size))
            print(key, r, rows[key][-1], flush=True)
    medians = {key: {name: statistics.median(row[name] for row in values) for name in values[0]}
               for key, values in rows.items()}
    ratios = {name: statistics.median(b[name] / a[name] for a, b in zip(rows["a"], rows["b"]))
              for name in rows["a"][0]}
    print(json.dumps({"a": str(args.a), "b": str(args.b), "medians": medians, "ratio_b_over_a": ratios}))


if __name__ == "__main__":
    main()
