"""Where the time of one landing, one batch and one fit goes.

One landing of the seed subject (100 ms, wobbling), split into: the
parameter packing (``model.packed.pack``), the compiled integration
(``model.integrator.integrate``), of which the right-hand side
(``model.dynamics.derivatives``, timed alone in a compiled loop at the
landing's own states, times the number of calls the landing makes) and the
integrator's own work (the rest), the compiled observation of the output
samples (``model.observables.observe``) and the result table (pandas,
built only when read).

One batch of varied parameter sets (benchmarks/simulation_speed.py's), split
into: parsing/packing in Python, stacking, the compiled batch kernel on one
and on two threads, and building the result objects; the thread figure is the
two-thread kernel's speed-up over one thread, measured interleaved.

One fit (the staged fit of benchmarks/fit_speed.py's inputs, under cProfile):
the cumulative time of the engine's batched simulation, of ``updated``
(parameter packing by address), of the residuals and of scipy's own work.

The machine is shared: the one-landing and one-thread figures are CPU time of
the timing thread (``time.thread_time``), which the other users' load does not
inflate the way it inflates wall time (at a load average of about 5 on the 2
cores the wall-clock split put two thirds of a landing in the integrator's own
work; in CPU time the right-hand side is nearly all of it). The two-thread
kernel and the thread speed-up are wall time, medians of interleaved repeats.

    .venv/bin/python benchmarks/profile_model.py [--repeats 30] [--batch-size 200] [--no-fit]

Ends with one JSON line.
"""
from __future__ import annotations

import argparse
import cProfile
import json
import os
import pstats
import statistics
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
from numba import njit

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from benchmarks.simulation_speed import SEED, varied_parameter_sets  # noqa: E402
from model.dynamics import derivatives, make_workspace  # noqa: E402
from model.files import read_parameter_file  # noqa: E402
from model.integrator import integrate, integrate_batch  # noqa: E402
from model.observables import observe  # noqa: E402
from model.packed import pack  # noqa: E402
from model.simulation import DEFAULT_ATOL, DEFAULT_RTOL, SimulationResult, _output_times  # noqa: E402


@njit(cache=True)
def _rhs_loop(model, t, states, calls):
    """``calls`` right-hand-side evaluations cycling over the given states."""
    work = make_workspace(model)
    dy = np.empty(states.shape[1])
    total = 0.0
    for c in range(calls):
        s = c % states.shape[0]
        derivatives(t[s], states[s], model, work, dy)
        total += dy[0]
    return total


def _median_ms(samples) -> float:
    return round(1000 * statistics.median(samples), 4)


def landing_profile(params, repeats: int) -> dict:
    t_out = _output_times(0.1, 1200.0)
    args = (DEFAULT_RTOL, DEFAULT_ATOL, 1e-3, 200_000)
    packed = pack(params)
    y_out, _, steps, output_max, _ = integrate(packed.arrays, packed.y0, t_out, *args)
    rhs_calls = 6 * steps + 1      # six new stages per step (FSAL) and the first slope; settle re-evaluations not counted
    _rhs_loop(packed.arrays, t_out, y_out, 10)
    parts = {"pack": [], "integrate": [], "rhs_alone": [], "observe": [], "flags": [], "table": []}
    clock = time.thread_time
    for _ in range(repeats):
        t0 = clock()
        packed = pack(params)
        t1 = clock()
        y_out, status, steps, output_max, _ = integrate(packed.arrays, packed.y0, t_out, *args)
        t2 = clock()
        _rhs_loop(packed.arrays, t_out, y_out, rhs_calls)
        t3 = clock()
        observed = observe(packed.arrays, t_out, y_out)
        t4 = clock()
        result = SimulationResult(packed, params, "wobbling", t_out, y_out, int(status), int(steps), output_max,
                                  observed=observed)
        t5 = clock()
        result.table
        t6 = clock()
        for key, value in zip(parts, (t1 - t0, t2 - t1, t3 - t2, t4 - t3, t5 - t4, t6 - t5)):
            parts[key].append(value)
    ms = {key: _median_ms(values) for key, values in parts.items()}
    ms["integrator_own"] = round(ms["integrate"] - ms["rhs_alone"], 4)
    ms["steps"] = int(steps)
    ms["rhs_calls"] = rhs_calls
    ms["rhs_us_per_call"] = round(1000 * ms["rhs_alone"] / rhs_calls, 3)
    return ms


def batch_profile(params, size: int, repeats: int) -> dict:
    sets = varied_parameter_sets(params, size)
    t_out = _output_times(0.1, 1200.0)
    args = (DEFAULT_RTOL, DEFAULT_ATOL, 1e-3, 200_000)
    from concurrent.futures import ThreadPoolExecutor

    def adaptive(y0s):              # no set replays steps; every observation
        return np.zeros((0, 0)), np.zeros(y0s.shape[0], dtype=np.int64), False

    def kernel(stacked, y0s, threads):
        if threads == 1:
            return [integrate_batch(stacked, y0s, t_out, *args, *adaptive(y0s))]
        half = -(-y0s.shape[0] // threads)
        pieces = [(tuple(a[i:i + half] for a in stacked), y0s[i:i + half]) for i in range(0, y0s.shape[0], half)]
        with ThreadPoolExecutor(max_workers=threads) as pool:
            return list(pool.map(lambda piece: integrate_batch(piece[0], piece[1], t_out, *args,
                                                               *adaptive(piece[1])), pieces))

    packed = [pack(p) for p in sets]
    stacked = tuple(np.stack([item.arrays[k] for item in packed]) for k in range(len(packed[0].arrays)))
    y0s = np.stack([item.y0 for item in packed])
    kernel(tuple(a[:2] for a in stacked), y0s[:2], 1)
    parts = {"pack_cpu": [], "stack_cpu": [], "kernel_1_thread_cpu": [], "kernel_1_thread_wall": [],
             "kernel_2_threads_wall": [], "results_cpu": []}
    clock, wall = time.thread_time, time.perf_counter
    for _ in range(repeats):
        t0 = clock()
        packed = [pack(p) for p in sets]
        t1 = clock()
        stacked = tuple(np.stack([item.arrays[k] for item in packed]) for k in range(len(packed[0].arrays)))
        y0s = np.stack([item.y0 for item in packed])
        t2 = clock()
        w2 = wall()
        kernel(stacked, y0s, 1)
        t3 = clock()
        w3 = wall()
        y_out, status, steps, observed, output_max, _, _ = kernel(stacked, y0s, 2)[0]
        w4 = wall()
        t4 = clock()
        n = y_out.shape[0]
        [SimulationResult(packed[j], sets[j], "wobbling", t_out, y_out[j], int(status[j]), int(steps[j]),
                          output_max[j], observed=tuple(a[j] for a in observed)) for j in range(n)]
        t5 = clock()
        for key, value in zip(parts, (t1 - t0, t2 - t1, t3 - t2, w3 - w2, w4 - w3, (t5 - t4) * size / n)):
            parts[key].append(value)
    per_set = {f"{key}_ms_per_set": round(_median_ms(values) / size, 4) for key, values in parts.items()}
    per_set["thread_speedup"] = round(statistics.median(a / b for a, b in zip(parts["kernel_1_thread_wall"],
                                                                               parts["kernel_2_threads_wall"])), 3)
    per_set["batch_size"] = size
    return per_set


def fit_profile() -> dict:
    from model import simulate, simulate_batch
    from pipeline.cli import main as pipeline_main
    from tests.support.fit_inputs import SEED_FILE, write_fit_inputs

    seed = read_parameter_file(SEED_FILE)
    simulate(seed)
    simulate_batch([seed, seed])
    profiler = cProfile.Profile()
    with tempfile.TemporaryDirectory() as folder:
        inputs = write_fit_inputs(folder)
        argv = ["fit", "--params", inputs["params"], "--trials", *inputs["trials"], "--touchdown",
                *inputs["touchdown"], "--landing", *inputs["landing"], "--grf", inputs["grf"], "--out", inputs["out"]]
        started = time.perf_counter()
        profiler.enable()
        pipeline_main(argv)
        profiler.disable()
        total = time.perf_counter() - started
    stats = pstats.Stats(profiler)
    wanted = {"staged_fit": ("staged.py", "staged_fit"), "fit_subject": ("stage.py", "fit_subject"),
              "engine_fit": ("engine.py", "fit"), "least_squares": ("_lsq/least_squares.py", "least_squares"),
              "engine_simulate": ("engine.py", "simulate"), "simulate_batch": ("simulation.py", "simulate_batch"),
              "integrate_batch_threads_wait": ("_base.py", "result_iterator"),
              "pack": ("packed.py", "pack"), "updated": ("addresses.py", "updated"),
              "parse_parameters": ("parameters.py", "parse_parameters"),
              "SimulationResult": ("simulation.py", "__init__"),
              "fit_columns": ("residuals.py", "fit_columns"), "trial_residuals": ("residuals.py", "trial_residuals"),
              "build_table": ("results_table.py", "build_table"), "morris": ("sensitivity.py", "morris")}
    found = {}
    for (filename, _, name), row in stats.stats.items():
        for key, (suffix, function) in wanted.items():
            if name == function and filename.endswith(suffix):
                found[key] = round(found.get(key, 0.0) + row[3], 3)
    found["whole_command_s"] = round(total, 2)
    return found


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=30)
    parser.add_argument("--batch-size", type=int, default=200)
    parser.add_argument("--batch-repeats", type=int, default=5)
    parser.add_argument("--no-fit", action="store_true")
    args = parser.parse_args()
    params = read_parameter_file(SEED)
    report = {"landing_ms": landing_profile(params, args.repeats)}
    print("one landing [ms]:", report["landing_ms"])
    report["batch"] = batch_profile(params, args.batch_size, args.batch_repeats)
    print("batch [ms per set]:", report["batch"])
    if not args.no_fit:
        report["fit_cumulative_s"] = fit_profile()
        print("fit [s, cumulative under cProfile]:", report["fit_cumulative_s"])
    report["load_average_1min"] = round(os.getloadavg()[0], 2)
    print(json.dumps(report))


if __name__ == "__main__":
    main()
