"""In-process A/B of the model between a base commit and this tree, and the
check that both give the same physics.

The base commit's ``model/`` is unpacked (``git archive``) into a work folder
as the package ``model_base`` (its ``model.`` imports renamed), so both
versions run in ONE process: every round times base and new alternately (the
order swapped each round), and the report gives the median over rounds of the
ratio new / base. On a machine shared with other users the ratio is what to
read; the absolute times move with their load.

Timed per round: ``pack`` of every set of a batch (Python), one 100 ms seed
landing (``simulate``, median of ``--landings``, wall and CPU time of the
thread: under other users' load the CPU time is the steadier figure), ``simulate_batch`` of
``--batch-size`` varied sets (benchmarks/simulation_speed.py's) on one and on
two threads (wall throughput and CPU time per set), and ``updated`` + ``simulate_batch`` for the 18 sets of a
17-parameter forward-difference Jacobian (what a fit pays per iteration).

``--check`` compares the outputs instead: for the seed's three variants and
the seed with each library extension on (wobbling), and for a batch of varied
sets, the largest change of peak GRF, of every output column of the result
table (relative to the column's peak) and of the energy balance (relative to
the energy dissipated).

    .venv/bin/python benchmarks/ab_inprocess.py [--base main] [--rounds 7] [--batch-size 200] [--check]

Ends with one JSON line.
"""
from __future__ import annotations

import argparse
import importlib
import json
import re
import statistics
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from benchmarks.simulation_speed import SEED, VARIED  # noqa: E402
from benchmarks.step_control import column_change, peak_change  # noqa: E402

_IMPORT = re.compile(r"(\bfrom model)(\.|\s+import\b)|(\bimport model)(\.)|([\"'])model\.")


def unpack_base(commit: str, folder: Path) -> str:
    """Unpack ``commit``'s model/ as package ``model_base`` under ``folder``; returns the full hash."""
    full = subprocess.run(["git", "rev-parse", commit], cwd=ROOT, capture_output=True, text=True,
                          check=True).stdout.strip()
    target = folder / full[:12]
    if not (target / "model_base" / "__init__.py").is_file():
        target.mkdir(parents=True, exist_ok=True)
        archive = subprocess.run(["git", "archive", full, "model"], cwd=ROOT, capture_output=True, check=True)
        subprocess.run(["tar", "-x", "-C", str(target)], input=archive.stdout, check=True)
        (target / "model").rename(target / "model_base")
        for path in (target / "model_base").rglob("*.py"):
            text = _IMPORT.sub(lambda m: (m.group(1) and m.group(1) + "_base" + m.group(2))
                               or (m.group(3) and m.group(3) + "_base" + m.group(4))
                               or m.group(5) + "model_base.", path.read_text())
            path.write_text(text)
    sys.path.insert(0, str(target))
    return full


class Version:
    """One version of the model package: its simulate, simulate_batch, pack, updated and parameters."""

    def __init__(self, package: str):
        self.name = package
        files = importlib.import_module(f"{package}.files")
        simulation = importlib.import_module(f"{package}.simulation")
        self.simulate, self.simulate_batch = simulation.simulate, simulation.simulate_batch
        self.pack = importlib.import_module(f"{package}.packed").pack
        addresses = importlib.import_module(f"{package}.addresses")
        self.updated, self.addresses, self.value = addresses.updated, addresses.parameter_addresses, addresses.parameter_value
        self.parse = importlib.import_module(f"{package}.parameters").parse_parameters
        self.extensions = importlib.import_module(f"{package}.library").EXTENSIONS
        self.seed = files.read_parameter_file(SEED)


def varied_sets(version: Version, count: int, seed: int = 20060101) -> list:
    """benchmarks/simulation_speed.py's varied parameter sets, built with this version's own ``updated``."""
    rng = np.random.default_rng(seed)
    base = {address: version.value(version.seed, address) for address in VARIED}
    return [version.updated(version.seed, values={a: v * float(np.exp(rng.uniform(np.log(0.5), np.log(2.0))))
                                                  for a, v in base.items()}) for _ in range(count)]


def jacobian_values(version: Version) -> list[dict]:
    """The base point and the 17 forward-difference points of a Jacobian over the first 17 varied parameters."""
    base = {a: float(version.value(version.seed, a)) for a in VARIED[:17]}
    return [base] + [{**base, a: base[a] * 1.01} for a in base]


def time_round(version: Version, sets, jac_points, landings: int) -> dict:
    out = {}
    t0 = time.perf_counter()
    for p in sets:
        version.pack(p)
    out["pack_ms_per_set"] = 1e3 * (time.perf_counter() - t0) / len(sets)
    single, single_cpu = [], []
    for _ in range(landings):
        t0, c0 = time.perf_counter(), time.thread_time()
        version.simulate(version.seed)
        single.append(time.perf_counter() - t0)
        single_cpu.append(time.thread_time() - c0)
    out["landing_ms"] = 1e3 * statistics.median(single)
    out["landing_cpu_ms"] = 1e3 * statistics.median(single_cpu)
    for threads in (1, 2):
        t0, c0 = time.perf_counter(), time.process_time()
        version.simulate_batch(sets, threads=threads)
        out[f"batch_{threads}_thread_per_s"] = len(sets) / (time.perf_counter() - t0)
        out[f"batch_{threads}_thread_cpu_ms_per_set"] = 1e3 * (time.process_time() - c0) / len(sets)
    t0 = time.perf_counter()
    candidates = [version.updated(version.seed, values=v) for v in jac_points]
    version.simulate_batch(candidates, threads=2)
    out["jacobian_17_ms"] = 1e3 * (time.perf_counter() - t0)
    out["jacobian_17_in_landings"] = out["jacobian_17_ms"] / out["landing_ms"]
    return out


def speed(versions, args) -> dict:
    data = {}
    for v in versions:
        sets = varied_sets(v, args.batch_size)
        data[v.name] = (sets, jacobian_values(v))
        v.simulate(v.seed)
        v.simulate_batch(sets[:4], threads=2)                  # compile or load both kernels
    rows = {v.name: [] for v in versions}
    for r in range(args.rounds):
        for v in (versions if r % 2 == 0 else versions[::-1]):
            rows[v.name].append(time_round(v, *data[v.name], args.landings))
        print(f"round {r}: " + "; ".join(f"{name} " + ", ".join(f"{k} {x[-1][k]:.4g}" for k in x[-1])
                                         for name, x in rows.items()), flush=True)
    base, new = (rows[v.name] for v in versions)
    keys = list(base[0])
    return {"median_base": {k: statistics.median(x[k] for x in base) for k in keys},
            "median_new": {k: statistics.median(x[k] for x in new) for k in keys},
            "ratio_new_over_base": {k: statistics.median(b[k] / a[k] for a, b in zip(base, new)) for k in keys}}


def compare_tables(a, b) -> dict:
    """Changes of b against a: peak GRF, worst column (relative to its peak), energy balance."""
    worst, where = column_change(b, a)
    energy_columns = [c for c in a.columns if c.startswith("energy_") and c != "energy_dissipated_j"]
    balance_a = a[energy_columns].sum(axis=1) + a.energy_dissipated_j
    balance_b = b[energy_columns].sum(axis=1) + b.energy_dissipated_j
    dissipated = max(float(np.abs(a.energy_dissipated_j).max()), 1e-12)
    return {"peak_grf": peak_change(b, a), "column": worst, "where": where,
            "energy_balance": float(np.abs((balance_b - balance_b.iloc[0]) - (balance_a - balance_a.iloc[0])).max())
            / dissipated}


def check(versions) -> dict:
    base, new = versions
    cases = {f"seed/{variant}": (variant, lambda v: v.seed) for variant in ("wobbling", "rigid", "rigid_legs")}
    for name in new.extensions:
        cases[f"{name}/wobbling"] = ("wobbling", lambda v, name=name: v.parse(v.extensions[name].apply(v.seed)))
    report = {}
    for case, (variant, make) in cases.items():
        a = base.simulate(make(base), variant=variant)
        b = new.simulate(make(new), variant=variant)
        row = compare_tables(a.table, b.table)
        row.update(steps_base=a.steps, steps_new=b.steps, ok=a.ok and b.ok)
        report[case] = row
        print(f"{case:>28}: steps {a.steps} -> {b.steps}, peak GRF {100 * row['peak_grf']:.5f} %, worst column "
              f"{100 * row['column']:.5f} % ({row['where']}), energy balance {100 * row['energy_balance']:.5f} % "
              "of dissipated", flush=True)
    sets_a, sets_b = varied_sets(base, 100), varied_sets(new, 100)
    batch = [compare_tables(a.table, b.table) for a, b in zip(base.simulate_batch(sets_a), new.simulate_batch(sets_b))]
    report["varied_batch_100"] = {key: max(row[key] for row in batch) for key in ("peak_grf", "column",
                                                                                   "energy_balance")}
    print("100 varied sets (worst):", report["varied_batch_100"])
    return report


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--base", default="main", help="commit whose model/ is the baseline")
    parser.add_argument("--workdir", type=Path, default=Path("/tmp/ab_inprocess"))
    parser.add_argument("--rounds", type=int, default=7)
    parser.add_argument("--landings", type=int, default=15)
    parser.add_argument("--batch-size", type=int, default=200)
    parser.add_argument("--check", action="store_true", help="compare outputs instead of timing")
    args = parser.parse_args()
    commit = unpack_base(args.base, args.workdir)
    versions = [Version("model_base"), Version("model")]
    report = {"base": commit}
    report.update(check(versions) if args.check else speed(versions, args))
    print(json.dumps(report))


if __name__ == "__main__":
    main()
