"""Speed of the fit stage for one subject (target: 60 s or less on this 2-core machine).

Writes two synthetic landings of the seed subject (tests/support/fit_inputs.py:
known parameters, 20 N plate noise, a sub-sample touchdown) and runs
``python -m pipeline fit`` on them in this process, with the default options
(config schema): the staged fit, validation, 1000 bootstrap replicates, the
three variants and the one-at-a-time and Morris sensitivity. The compiled
kernels are warmed first (a fresh install compiles them once, about 25 s, not
counted). ``--profile`` prints the 25 functions with the most cumulative time;
``--repeats N`` runs the command N times and reports medians (wall, and CPU
time over all threads, the steadier figure when other jobs share the cores).

    .venv/bin/python benchmarks/fit_speed.py [--profile] [--repeats N]

Ends with one JSON line: seconds in all (median wall and CPU) and the
evaluations per stage.
"""
from __future__ import annotations

import argparse
import cProfile
import json
import pstats
import statistics
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from model import simulate, simulate_batch  # noqa: E402
from model.files import read_parameter_file  # noqa: E402
from pipeline.cli import main as pipeline_main  # noqa: E402
from tests.support.fit_inputs import SEED_FILE, write_fit_inputs  # noqa: E402


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--profile", action="store_true")
    parser.add_argument("--repeats", type=int, default=1)
    args = parser.parse_args()
    seed = read_parameter_file(SEED_FILE)
    started = time.perf_counter()
    simulate(seed)
    simulate_batch([seed, seed])
    warm_s = time.perf_counter() - started
    walls, cpus = [], []
    for _ in range(max(1, args.repeats)):
        with tempfile.TemporaryDirectory() as folder:
            inputs = write_fit_inputs(folder)
            argv = ["fit", "--params", inputs["params"], "--trials", *inputs["trials"], "--touchdown",
                    *inputs["touchdown"], "--landing", *inputs["landing"], "--grf", inputs["grf"],
                    "--out", inputs["out"]]
            profiler = cProfile.Profile() if args.profile else None
            started, cpu = time.perf_counter(), time.process_time()
            if profiler:
                profiler.enable()
            status = pipeline_main(argv)
            if profiler:
                profiler.disable()
            walls.append(time.perf_counter() - started)
            cpus.append(time.process_time() - cpu)
            fit = json.loads((Path(inputs["out"]) / "fit.json").read_text())
    total_s, cpu_s = statistics.median(walls), statistics.median(cpus)
    if profiler:
        pstats.Stats(profiler).sort_stats("cumulative").print_stats(25)
    # per-stage wall times are in the command's log line ("fit timings: ..."), not in fit.json
    evaluations = {f"{s['stage']}{'' if s['round'] is None else s['round']}": s["evaluations"] for s in fit["stages"]}
    print(f"fit command: {total_s:.1f} s, kernels warmed in {warm_s:.1f} s")
    print(json.dumps({"status": status, "total_s": round(total_s, 2), "cpu_s": round(cpu_s, 2),
                      "walls_s": [round(w, 2) for w in walls], "evaluations": evaluations,
                      "warm_up_s": round(warm_s, 2)}))


if __name__ == "__main__":
    main()
