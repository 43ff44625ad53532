"""The diagnosis with the model, truth known: the score test ranks the hidden extension first on a
simulated case; a null case with noise is 'nothing_missing'; the stage's records are complete; the
same case with one landing is 'insufficient_data', located, with no held-out numbers.

Cases come from benchmarks/diagnosis/cases.py without nuisance (the benchmark has the nuisance arm);
the base here is the truth without its extension (no staged fit: the score test's job is ranking).
"""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from benchmarks.diagnosis.cases import build_case
from pipeline.adapters.diagnosis import thresholds
from pipeline.diagnosis import stage

REPO = Path(__file__).resolve().parents[1]


def _context(spec, *, base_params=None, trials=2):
    case = build_case({"nuisance": False, "noise_n": 2.0, **spec}, trials=trials)
    fitted = case.model if base_params is None else base_params
    return case, stage.prepare(case.model, fitted, case.trials, fit_trials=[case.trials[0].name],
                               quiet_n=case.flight_noise_n, max_evaluations=3)


BOTTOMING = {"name": "T1", "seed": 11, "extension": {"heel_pad_bottoming": {"stiffness_n_per_m2": 4e9}}}


def test_score_test_ranks_the_hidden_extension_first():
    # heel-pad bottoming at 4e9 N/m^2 (the benchmark's large size); the fit's own parameters are
    # varied in the truth (cases.py), so the base must first absorb what it can (3 engine evaluations)
    case, context = _context(BOTTOMING)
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


def _held_out_values(record, path=""):
    """Every value under a key naming held-out numbers, anywhere in a diagnosis record."""
    if isinstance(record, dict):
        for key, value in record.items():
            if "held_out" in key or key in ("before", "after", "before_trials", "after_trials", "whiteness_p"):
                yield f"{path}.{key}", value
            yield from _held_out_values(value, f"{path}.{key}")
    elif isinstance(record, list):
        for k, value in enumerate(record):
            yield from _held_out_values(value, f"{path}[{k}]")


def test_one_landing_locates_the_residual_and_says_the_data_are_insufficient():
    """The same bottoming case with its first landing alone: nothing is held out, so no candidate is
    refitted (the slots need no model: None for the context), the residual is still located on the
    fitted landing, the score test's ranking is a clue in the finding, and no held-out number is made
    up from in-sample ones."""
    limits = thresholds(REPO / "pipeline" / "diagnosis" / "calibration.yaml")
    case, context = _context(BOTTOMING, trials=1)
    assert [t.name for t in context.fit_trials] == ["drop01"] and context.held_out == []
    ranking = stage.rank(context)
    assert ranking["base"] is None and ranking["held_out"] == []
    assert ranking["base_in_sample"]["sample"] == "in_sample"
    assert ranking["ranked"][0]["name"] == "heel_pad_bottoming"
    singles = [stage.refit_slot(None, ranking, slot=k) for k in range(stage.TOP_K)]
    pair = stage.pair_slot(None, ranking, singles, thresholds=limits)
    for record in singles + [pair]:
        assert record["skipped"] == stage.NO_HELD_OUT and set(record) == {"slot", "skipped"}
    diagnosis = stage.conclude(ranking, singles, pair, thresholds=limits)
    assert diagnosis["verdict"] == "insufficient_data"
    assert diagnosis["extension"] is None and diagnosis["before"] is None and diagnosis["after"] is None
    assert "one landing" in diagnosis["details"]["reason"]
    # where the residual lies is still computed: bottoming acts in the passive impact phase
    mismatch = diagnosis["mismatch"]
    assert mismatch["trial"] == "drop01" and mismatch["sign"] == 1
    assert mismatch["peak_time_s"] < 0.020 and mismatch["start_s"] < 0.020
    assert mismatch["in_sample_rms_percent"] == pytest.approx(ranking["base_in_sample"]["rms_percent"])
    # no held-out numbers anywhere: every such key is null or empty
    held = dict(_held_out_values(diagnosis))
    assert held and all(value in (None, []) for value in held.values()), held
    # the finding: where, in sample; the clue, said not to be a finding; the remedy
    text = diagnosis["finding"]
    assert text.startswith("On drop01, the fitted landing, the recorded vertical GRF ")
    assert "in-sample RMS error" in text and "held-out" not in text
    assert f"{mismatch['in_sample_rms_percent']:.1f} % of the peak" in text
    assert "ranks heel_pad_bottoming (" in text and "not a finding" in text
    assert text.endswith("record at least two landings of the same task (one is fitted, the others test it out "
                         "of sample).")
    assert diagnosis["details"]["in_sample"]["trials"].keys() == {"drop01"}


def test_a_base_beyond_its_prior_is_refitted_with_the_range_widened():
    """Round trip: the recordings' heel pad is 6 times stiffer than the a-priori value, beyond the
    fit's x/3 range. The base stops at the bound and the diagnosis says so; refitted with the range
    widened (x/9) it finds the pad's constant and leaves no more than the ordinary misfit, which the
    finding says is a prior that did not fit, not missing physics."""
    from model import parameter_value, updated

    case = build_case({"name": "T5", "seed": 15, "nuisance": False, "noise_n": 2.0}, trials=2)
    truth_a = float(parameter_value(case.model, "heel.normal.a"))
    recorded = [float(parameter_value(case.model, a)) for a in ("heel.normal.a", "metatarsal_heads.normal.a")]
    apriori = updated(case.model, values={"heel.normal.a": recorded[0] / 6, "metatarsal_heads.normal.a": recorded[1] / 6})
    context = stage.prepare(apriori, apriori, case.trials, fit_trials=[case.trials[0].name], quiet_n=case.flight_noise_n)
    ranking = stage.rank(context)
    assert {"address": "heel.normal.a", "bound": "upper"}.items() <= next(
        b for b in ranking["base_at_bounds"] if b["address"] == "heel.normal.a").items()
    widened = ranking["widened_base"]
    pad = next(p for p in widened["parameters"] if p["address"] == "heel.normal.a")
    assert pad["upper"] == pytest.approx(9 * truth_a / 6, rel=1e-9) and pad["at_bound"] is None
    # within 25 %: the truth's couplings are varied too (cases.py) and the pad constant trades off
    # against them over the 40 evaluations (at the a-priori bound the base was 6 times too soft)
    assert pad["value"] == pytest.approx(truth_a, rel=0.25)
    assert widened["rms_percent"] < 0.25 * ranking["base"]["rms_percent"]
    limits = thresholds(REPO / "pipeline" / "diagnosis" / "calibration.yaml")
    diagnosis = stage.conclude(ranking, [{"slot": 0, "skipped": "not needed"}], {"slot": "pair", "skipped": "not needed"},
                               thresholds=limits)
    assert diagnosis["details"]["widened_base"]["absorbs"] is True
    assert "the a-priori range did not fit this subject" in diagnosis["finding"]


def test_widened_ranges():
    from pipeline.fit.problem import LINEAR, FreeParameter

    pad = stage.widened(FreeParameter("heel.normal.a", 1e9 / 3, 3e9))
    assert (pad.lower, pad.upper) == pytest.approx((1e9 / 9, 9e9))
    torque = stage.widened(FreeParameter("ankle_torque.initial_torque_n_m", -600.0, 600.0, scale=LINEAR))
    assert (torque.lower, torque.upper) == pytest.approx((-1500.0, 1500.0))


def test_a_landing_takes_the_thresholds_calibrated_on_its_own_nulls(tmp_path):
    import yaml

    from pipeline.errors import InputError

    document = yaml.safe_load((REPO / "pipeline" / "diagnosis" / "calibration.yaml").read_text())
    document.pop("landings", None)          # the heel-first thresholds alone
    own = {"reduction_threshold": 0.5, "reduction_thresholds": {"viscera": 0.3}, "structure_threshold_percent": 2.5}
    path = tmp_path / "calibration.yaml"
    path.write_text(yaml.safe_dump({**document, "landings": {"forefoot": own}}))
    limits = thresholds(path)
    forefoot = stage.landing_thresholds(limits, "forefoot")
    assert forefoot["structure_threshold_percent"] == 2.5 and forefoot["reduction_thresholds"] == {"viscera": 0.3}
    assert forefoot["calibrated_on"] == "forefoot landings"
    heel = stage.landing_thresholds(limits, "heel")
    assert heel["structure_threshold_percent"] == document["structure_threshold_percent"]
    assert heel["calibrated_on"] == "heel-first landings" and "landings" not in heel
    # a landing without a section of its own falls back to the heel-first thresholds, and says so
    path.write_text(yaml.safe_dump(document))
    assert stage.landing_thresholds(thresholds(path), "forefoot")["calibrated_on"] == "heel-first landings"
    # the committed file has the forefoot section, from forefoot calibration seeds
    committed = thresholds(REPO / "pipeline" / "diagnosis" / "calibration.yaml")
    assert stage.landing_thresholds(committed, "forefoot")["calibrated_on"] == "forefoot landings"
    path.write_text(yaml.safe_dump({**document, "landings": {"forefoot": {"reduction_threshold": 0.5}}}))
    with pytest.raises(InputError, match=r"landings\.forefoot\.structure_threshold_percent: expected a number"):
        thresholds(path)


def test_a_forefoot_landing_refits_each_pad_on_its_own():
    """The diagnosis rebuilds the fit's free parameters: with fit.own_pad_landings forefoot, on a
    landing that is not heel-first the metatarsal pad's a and c are its own (docs/fit.md, item 8);
    on a heel-first one, and by default on any, they follow the heel pad's."""
    from pipeline.fit.staged import StagedOptions

    def pads(landing, options):
        case = build_case({"name": "T6", "seed": 16, "nuisance": False, "noise_n": 2.0, "landing": landing}, trials=2)
        context = stage.prepare(case.model, case.model, case.trials, fit_trials=[case.trials[0].name],
                                quiet_n=case.flight_noise_n, max_evaluations=2, options=options)
        return {p.address: p.tied for p in context.free if p.stage == "heel_pad"}

    tied = {"heel.normal.a": ("metatarsal_heads.normal.a",), "heel.normal.c": ("metatarsal_heads.normal.c",)}
    own = StagedOptions(own_pad_landings="forefoot")
    assert pads("heel", own) == tied and pads("forefoot", StagedOptions()) == tied
    assert pads("forefoot", own) == {"heel.normal.a": (), "heel.normal.c": (),
                                     "metatarsal_heads.normal.a": (), "metatarsal_heads.normal.c": ()}


def test_a_second_foots_gap_is_bounded_so_that_it_lands():
    """two_feet's refit frees each second-foot contact's gap, at most SECOND_FOOT_REACH of how far the
    first foot's pad is compressed on the fitted landing (select.contact_reach measures it), else the
    library's bound."""
    from model import parse_parameters
    from model.files import read_parameter_file
    from model.library import ENTRIES
    from pipeline.diagnosis.candidates import SECOND_FOOT_REACH, free_parameters
    from pipeline.diagnosis.select import contact_reach
    from pipeline.fit.problem import TrialData

    base = read_parameter_file(REPO / "model" / "params" / "pain_challis_2006.yaml")
    params = parse_parameters(ENTRIES["two_feet"].apply(base.to_mapping(), heel_gap_m=0.002))
    trial = TrialData("drop", base.to_mapping()["initial"], np.zeros(3), np.zeros(3))
    reach = contact_reach(base, [trial], span_s=0.1, rate_hz=4800.0)
    assert 0.003 < reach["heel"] <= 0.018                     # the seed's heel pad: mm, within its 18 mm
    bounded = {p.address: p.upper for p in free_parameters("two_feet", params, reach=reach)}
    assert bounded == {"heel_2.gap_m": pytest.approx(SECOND_FOOT_REACH * reach["heel"]),
                       "metatarsal_heads_2.gap_m": pytest.approx(max(SECOND_FOOT_REACH * reach["metatarsal_heads"],
                                                                     1e-4)),
                       "heel.force_share": 0.8}            # the first foot's share, library bounds 0.2-0.8
    assert {p.upper for p in free_parameters("two_feet", params) if p.address.endswith("gap_m")} == {0.03}
