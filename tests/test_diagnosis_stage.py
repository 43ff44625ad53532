"""The diagnosis with the model, truth known: the score test ranks the hidden extension first on a
simulated case; a null case with noise is 'nothing_missing'; the stage's records are complete.

Cases come from benchmarks/diagnosis/cases.py without nuisance (the benchmark has the nuisance arm);
the base here is the truth without its extension (no staged fit: the score test's job is ranking).
"""
from __future__ import annotations

from pathlib import Path

import pytest

from benchmarks.diagnosis.cases import build_case
from pipeline.adapters.diagnosis import thresholds
from pipeline.diagnosis import stage

REPO = Path(__file__).resolve().parents[1]


def _context(spec, *, base_params=None):
    case = build_case({"nuisance": False, "noise_n": 2.0, **spec}, trials=2)
    fitted = case.model if base_params is None else base_params
    return case, stage.prepare(case.model, fitted, case.trials, fit_trials=[case.trials[0].name],
                               quiet_n=case.flight_noise_n, max_evaluations=3)


def test_score_test_ranks_the_hidden_extension_first():
    # heel-pad bottoming at 4e9 N/m^2 (the benchmark's large size); the fit's own parameters are
    # varied in the truth (cases.py), so the base must first absorb what it can (3 engine evaluations)
    case, context = _context({"name": "T1", "seed": 11, "extension": {"heel_pad_bottoming": {"stiffness_n_per_m2": 4e9}}})
    ranking = stage.rank(context)
    ranked = ranking["ranked"]
    assert ranked[0]["name"] == "heel_pad_bottoming"
    assert ranked[0]["score"] > 2 * ranked[1]["score"]
    assert 0.0 <= ranked[0]["absorbed"] < 1.0 and ranked[0]["size_factor"] > 0
    # located where bottoming acts: the passive impact phase, a positive residual (recorded above the model)
    location = ranking["locations"]["drop01"]
    assert location["signature"]["peak_time_s"] < 0.020
    assert location["windows"]["windows"]["0-15"]["rms"] > location["windows"]["windows"]["40-100"]["rms"]


def test_null_case_with_noise_is_nothing_missing():
    # the truth is the a-priori model itself plus 2 N plate noise: the base fit explains everything
    case = build_case({"name": "T2", "seed": 12, "nuisance": False, "noise_n": 2.0}, trials=2)
    truth = case.model
    # the decision path with the top-ranked candidate only (the full three slots and the pair are
    # exercised by test_diagnosis_command.py; this keeps the suite's time down)
    limits = thresholds(REPO / "pipeline" / "diagnosis" / "calibration.yaml")     # the stage's own thresholds
    context = stage.prepare(truth, truth, case.trials, fit_trials=[case.trials[0].name], quiet_n=case.flight_noise_n)
    ranking = stage.rank(context)
    singles = [stage.refit_slot(context, ranking, slot=0)]
    pair = {"slot": "pair", "skipped": "not needed"}
    out = {"diagnosis": stage.conclude(ranking, singles, pair, thresholds=limits)}
    diagnosis = out["diagnosis"]
    assert diagnosis["verdict"] == "nothing_missing"
    assert diagnosis["extension"] is None and diagnosis["after"] is None
    assert diagnosis["finding"].startswith("Nothing detectable is missing")
    for key in ("verdict", "extension", "mismatch", "before", "after", "finding"):
        assert key in diagnosis
    # the plate noise is estimated from the flight within 15 % (240 x 2 samples: SE about 3 %)
    assert diagnosis["details"]["noise"]["plate_noise_n"] == pytest.approx(2.0, rel=0.15)
    # the base is the truth: its held-out error is noise (2 N of a 13 kN peak, 0.015 %) plus the
    # model's linear interpolation at 4 x the plate rate (under 0.5 % at the impact peak, docs/fit.md)
    assert diagnosis["before"]["rms_error_percent_span"] < 0.3
