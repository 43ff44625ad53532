"""The fit command end to end on inputs written as the earlier stages write
them (tests/support/fit_inputs.py), the output contract (specs 9-contract,
docs/data.md) and one-line errors for bad input."""
import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
import yaml

from model.files import read_parameter_file
from pipeline.cli import main
from tests.support.fit_inputs import write_fit_inputs

REPO = Path(__file__).resolve().parents[1]


def _argv(inputs, **changes):
    k = {**inputs, **changes}
    argv = ["fit", "--params", k["params"], "--trials", *k["trials"], "--touchdown", *k["touchdown"],
            "--landing", *k["landing"], "--grf", k["grf"], "--out", k["out"],
            "--replicates", "200", "--morris-trajectories", "4"]
    return argv


@pytest.fixture(scope="module")
def fitted(tmp_path_factory):
    folder = tmp_path_factory.mktemp("fit")
    inputs = write_fit_inputs(folder)
    assert main(_argv(inputs)) == 0
    return inputs, Path(inputs["out"])


def test_every_contract_file_is_written(fitted):
    _, out = fitted
    for name in ("parameters.yaml", "parameters.csv", "fit.json", "uncertainty.json", "table2.csv", "table4.csv",
                 "table5.csv", "sensitivity.csv", "sensitivity.json"):
        assert (out / name).is_file(), name
    for trial in ("drop01", "drop02"):
        for variant in ("wobbling", "rigid", "rigid_legs"):
            table = pd.read_csv(out / "simulation" / f"{trial}_{variant}.csv")
            assert {"time_from_touchdown_s", "grf_y_n"} <= set(table.columns)


def test_fitted_parameters_load_and_simulate(fitted):
    _, out = fitted
    result = subprocess.run([sys.executable, "-m", "model", "simulate", str(out / "parameters.yaml"),
                             "--out", str(out.parent / "check.csv")], capture_output=True, text=True, cwd=REPO)
    assert result.returncode == 0, result.stderr
    fitted_csv = pd.read_csv(out / "parameters.csv")
    params = read_parameter_file(out / "parameters.yaml")
    from model import parameter_value
    for row in fitted_csv.itertuples():
        if not row.address.startswith("time_shift_s"):
            assert parameter_value(params, row.address) == pytest.approx(row.fitted, rel=1e-6)
            assert row.lower <= row.fitted <= row.upper


def test_contract_keys(fitted):
    _, out = fitted
    fit = json.loads((out / "fit.json").read_text())
    assert fit["fit_trial"] == "drop01" and fit["validation_trials"] == ["drop02"]
    assert set(fit["time_shift_s"]) == {"drop01", "drop02"}
    for trial in ("drop01", "drop02"):
        metrics = fit["metrics"][trial]
        assert set(metrics["rms_error_percent"]) == {"0-15", "0-40", "0-100"}
        assert "peak_grf_error_percent" in metrics and "recorded peak" in metrics["normalisation"]
    assert fit["seed_metrics"]["peak_grf_error_percent"] == 1.2
    assert {s["stage"] for s in fit["stages"]} >= {"torque", "coupling", "joint"}
    assert any("no impact tests" in w for w in fit["warnings"])        # missing pieces are explicit
    uncertainty = json.loads((out / "uncertainty.json").read_text())
    for key in ("method", "replicates", "correlation", "tradeoff_pairs", "not_identifiable", "threshold_r"):
        assert key in uncertainty
    columns = pd.read_csv(out / "parameters.csv").columns
    assert {"address", "unit", "start", "fitted", "lower", "upper", "sd", "relative_sd", "identifiable",
            "stage"} <= set(columns)
    assert list(pd.read_csv(out / "table2.csv").columns) == [
        "trial", "segment", "measured_touchdown_deg", "model_touchdown_deg", "measured_40ms_deg",
        "model_bone_40ms_deg", "model_soft_40ms_deg"]
    assert {"variant", "joint", "peak_torque_n_m", "peak_vertical_jrf_n", "peak_grf_bw", "torque_reduction_percent",
            "jrf_reduction_percent"} <= set(pd.read_csv(out / "table5.csv").columns)
    sensitivity = pd.read_csv(out / "sensitivity.csv")
    assert {"address", "kind", "peak_grf_change_percent_minus20", "peak_grf_change_percent_plus20",
            "grf_80ms_change_percent_minus20", "grf_80ms_change_percent_plus20", "morris_mu_star_peak",
            "morris_mu_star_80ms", "morris_sigma_peak", "morris_sigma_80ms", "rank_oat",
            "rank_morris"} <= set(sensitivity.columns)
    assert set(sensitivity["kind"]) == {"fitted", "a_priori"}
    # sigma, a standard deviation of elementary effects: finite, never negative, and not zero for
    # all items (the landing is not linear in its parameters over +-20 %)
    for output in ("peak", "80ms"):
        sigma = sensitivity[f"morris_sigma_{output}"]
        assert np.isfinite(sigma).all() and (sigma >= 0).all() and (sigma > 0).any()
    finding = json.loads((out / "sensitivity.json").read_text())["late_peak"]["finding"]
    assert "trunk soft tissue" in finding and "%" in finding


def test_fit_metrics_on_both_trials_are_near_the_noise(fitted):
    _, out = fitted
    fit = json.loads((out / "fit.json").read_text())
    for trial in ("drop01", "drop02"):
        # 20 N noise on a ~14 kN peak is 0.15 %; the held-out trial has its own touchdown
        assert fit["metrics"][trial]["rms_error_percent"]["0-100"] < 1.2
        assert abs(fit["metrics"][trial]["peak_grf_error_percent"]) < 2.5


def _error_line(capsys, argv):
    assert main(argv) == 2
    lines = [line for line in capsys.readouterr().err.splitlines() if line.strip()]
    assert len(lines) == 1, lines
    return lines[0]


def test_grf_shorter_than_100_ms_is_one_line(tmp_path, capsys):
    inputs = write_fit_inputs(tmp_path)
    table = pd.read_csv(inputs["grf"])
    table[table.time_from_touchdown_s <= 0.08].to_csv(inputs["grf"], index=False)
    line = _error_line(capsys, _argv(inputs))
    assert "landing_grf.csv" in line and "vertical_n" in line and "0.100 s" in line


def test_missing_touchdown_state_is_one_line(tmp_path, capsys):
    inputs = write_fit_inputs(tmp_path)
    Path(inputs["touchdown"][1]).write_text(yaml.safe_dump({"other": 1}))
    line = _error_line(capsys, _argv(inputs))
    assert "drop02.yaml" in line and "initial" in line


def test_no_landing_trial_is_one_line(tmp_path, capsys):
    inputs = write_fit_inputs(tmp_path)
    line = _error_line(capsys, _argv(inputs, trials=["drop09"], touchdown=inputs["touchdown"][:1],
                                     landing=inputs["landing"][:1]))
    assert "landing_grf.csv" in line and "drop09" in line


def test_no_trials_at_all_is_one_line(tmp_path, capsys):
    inputs = write_fit_inputs(tmp_path)
    line = _error_line(capsys, ["fit", "--params", inputs["params"], "--grf", inputs["grf"], "--out", inputs["out"]])
    assert "parameters.yaml" in line and "trials" in line and "landing trial" in line


def test_a_second_fit_gives_the_same_bytes(fitted, tmp_path):
    """Seeded bootstrap and Morris, deterministic optimiser, wall times only in the log:
    every file the fit stage writes is byte-identical when it runs again."""
    inputs, out = fitted
    again = dict(inputs, out=str(tmp_path / "again"))
    assert main(_argv(again)) == 0
    written = sorted(p.relative_to(out) for p in out.rglob("*") if p.is_file())
    assert written and written == sorted(p.relative_to(tmp_path / "again")
                                         for p in (tmp_path / "again").rglob("*") if p.is_file())
    for name in written:
        assert (out / name).read_bytes() == (tmp_path / "again" / name).read_bytes(), name
