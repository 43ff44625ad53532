"""What the integrator's steps buy: accuracy against steps for a few settings.

For the seed subject (three variants) and the seed with each library
extension on at its default size (wobbling), and for each integrator setting
(rtol, atol, max_step_s), prints the integrator steps and the largest change
of peak GRF and of every output column of the result table when both
tolerances are tightened tenfold (the project's accuracy test: peak GRF
within 0.1 %), and the error of the same against a tight reference run
(rtol 1e-10, atol 1e-12). A column's change is its largest absolute change
over the landing divided by its own peak magnitude (columns whose peak is
below 1e-9 in SI units are skipped).

    .venv/bin/python benchmarks/step_control.py [--settings 1e-5,1e-7,1e-3 1e-4,1e-6,1e-3 ...]

Ends with one JSON line.
"""
from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from model.files import read_parameter_file  # noqa: E402
from model.library import EXTENSIONS  # noqa: E402
from model.parameters import parse_parameters  # noqa: E402
from model.simulation import DEFAULT_ATOL, DEFAULT_RTOL, simulate  # noqa: E402

SEED = ROOT / "model" / "params" / "pain_challis_2006.yaml"
TIGHT = {"rtol": 1e-10, "atol": 1e-12}


def cases(params):
    out = {f"seed/{variant}": (params, variant) for variant in ("wobbling", "rigid", "rigid_legs")}
    out.update({f"{name}/wobbling": (parse_parameters(extension.apply(params)), "wobbling")
                for name, extension in EXTENSIONS.items()})
    return out


def column_change(table, other) -> tuple[float, str]:
    """Largest |change| / peak over the columns, and that column's name."""
    worst, where = 0.0, ""
    for column in other.columns:
        reference = other[column].to_numpy()
        peak = np.nanmax(np.abs(reference))
        if not peak > 1e-9:
            continue
        change = np.nanmax(np.abs(table[column].to_numpy() - reference)) / peak
        if change > worst:
            worst, where = float(change), column
    return worst, where


def peak_change(table, other) -> float:
    return float(abs(table.grf_y_n.max() / other.grf_y_n.max() - 1.0))


def measure(params, variant, rtol, atol, max_step_s, reference) -> dict:
    result = simulate(params, variant=variant, rtol=rtol, atol=atol, max_step_s=max_step_s)
    tighter = simulate(params, variant=variant, rtol=rtol / 10, atol=atol / 10, max_step_s=max_step_s)
    tenfold_column, tenfold_where = column_change(result.table, tighter.table)
    error_column, error_where = column_change(result.table, reference)
    return {"steps": result.steps, "ok": result.ok,
            "tenfold_peak_grf_percent": 100 * peak_change(result.table, tighter.table),
            "tenfold_column_percent": 100 * tenfold_column, "tenfold_column": tenfold_where,
            "reference_peak_grf_percent": 100 * peak_change(result.table, reference),
            "reference_column_percent": 100 * error_column, "reference_column": error_where}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--settings", nargs="+", default=[f"{DEFAULT_RTOL},{DEFAULT_ATOL},1e-3"],
                        help="rtol,atol,max_step_s triples")
    args = parser.parse_args()
    params = read_parameter_file(SEED)
    report = {}
    for name, (p, variant) in cases(params).items():
        reference = simulate(p, variant=variant, **TIGHT).table
        for setting in args.settings:
            rtol, atol, max_step_s = (float(x) for x in setting.split(","))
            row = measure(p, variant, rtol, atol, max_step_s, reference)
            report.setdefault(setting, {})[name] = row
            print(f"{setting:>20} {name:>28}: {row['steps']:4d} steps, tenfold peak "
                  f"{row['tenfold_peak_grf_percent']:.4f} %, column {row['tenfold_column_percent']:.4f} % "
                  f"({row['tenfold_column']}); vs reference peak {row['reference_peak_grf_percent']:.4f} %, "
                  f"column {row['reference_column_percent']:.4f} % ({row['reference_column']})")
    print(json.dumps(report))


if __name__ == "__main__":
    main()
