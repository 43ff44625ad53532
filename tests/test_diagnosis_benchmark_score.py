"""The diagnosis benchmark's scoring on hand-made case rows (no fit runs): the fixed results.json keys
other tools read, "detectable" (the oracle) kept apart from "named" (the method), a measure that a
right name alone does not pass, false positives with their exact upper bound, pair names read in any
order, and thresholds refused when they come from a scored seed range."""
from __future__ import annotations

import pytest

from benchmarks.diagnosis import stats
from benchmarks.diagnosis.score import (RECOVERY, check_calibration_seeds, expected, named_and_improves,
                                        predicted_label, summary, truth_label)
from benchmarks.diagnosis.suite import load

# the names other tools read (docs/diagnosis.md, "results.json")
FIXED_KEYS = {"identification_accuracy_detectable", "detection_power", "minimum_detectable_size",
              "null_false_positive_rate", "null_false_positive_upper95", "n_scored_nulls", "by_null_kind",
              "out_of_library_unexplained_rate", "misnamed_rate", "top1_accuracy"}


def _sweep(name, size, *, detectable, oracle_gain, predicted, method_gain, extension="heel_pad_bottoming"):
    verdict = "nothing_missing" if predicted == "nothing_missing" else (
        "unexplained" if predicted == "unexplained" else "extension_found")
    return {"name": name, "kind": "sweep", "truth": extension, "predicted": predicted, "pooled_predicted": predicted,
            "verdict": verdict, "detected": verdict != "nothing_missing", "correct": predicted == extension,
            "sweep": {"extension": extension, "size": size, "unit": "N/m^2", "size_index": 0,
                      "parameter": "stiffness_n_per_m2"},
            "effect": {"peak_change_bw": 0.1 * size / 1e9, "rms_change_bw": 0.01 * size / 1e9},
            "detectable": detectable, "oracle": {"gain": oracle_gain}, "method_gain": method_gain}


def _null(name, predicted="nothing_missing"):
    verdict = predicted if predicted in ("nothing_missing", "unexplained") else "extension_found"
    return {"name": name, "kind": "null", "truth": "null", "predicted": predicted, "pooled_predicted": predicted,
            "verdict": verdict, "detected": verdict != "nothing_missing", "correct": predicted == "null",
            "sweep": None, "method_gain": 0.0}


def _rows():
    return [
        # invisible: the truth handed over does not beat the nulls; the method says nothing
        _sweep("a", 1e8, detectable=False, oracle_gain=0.02, predicted="nothing_missing", method_gain=0.0),
        # detectable and named, the method's refit taking up most of the oracle's gain
        _sweep("b", 1e9, detectable=True, oracle_gain=0.60, predicted="heel_pad_bottoming", method_gain=0.55),
        # detectable and named, but the refit delivers a third of what the truth explains
        _sweep("c", 1e10, detectable=True, oracle_gain=0.90, predicted="heel_pad_bottoming", method_gain=0.30),
        # detectable and misnamed
        _sweep("d", 1e10, detectable=True, oracle_gain=0.80, predicted="plate_dynamics", method_gain=0.40),
    ] + [_null(f"n{k}") for k in range(9)] + [_null("n9", "torque_onset")]


def test_the_fixed_keys_are_all_there():
    assert FIXED_KEYS <= set(summary(_rows()))
    assert FIXED_KEYS <= set(summary([]))          # a range not run keeps the keys (values None)


def test_detectable_and_named_are_counted_apart():
    out = summary(_rows())
    e = out["by_extension"]["heel_pad_bottoming"]
    assert (e["oracle_detectable"]["k"], e["oracle_detectable"]["n"]) == (3, 4)
    assert (e["detected"]["k"], e["named_right"]["k"]) == (3, 2)
    assert (e["named_right_among_detectable"]["k"], e["named_right_among_detectable"]["n"]) == (2, 3)
    assert e["detected_among_not_detectable"]["n"] == 1 and e["detected_among_not_detectable"]["k"] == 0
    assert out["identification_accuracy_detectable"] == pytest.approx(2 / 3)
    # every count carries its exact interval
    lo, hi = stats.clopper_pearson(2, 3)
    assert e["named_right_among_detectable"]["interval95"] == pytest.approx([lo, hi])


def test_a_right_name_alone_does_not_pass_named_and_improves():
    rows = {r["name"]: r for r in _rows()}
    assert rows["c"]["correct"] and rows["c"]["method_gain"] < RECOVERY * rows["c"]["oracle"]["gain"]
    assert named_and_improves(rows["b"]) and not named_and_improves(rows["c"]) and not named_and_improves(rows["d"])
    out = summary(_rows())
    assert out["named_and_improves_detectable"] == pytest.approx(1 / 3)
    assert out["named_and_improves_detectable"] < out["identification_accuracy_detectable"]


def test_false_positives_on_nulls_with_their_one_sided_upper_bound():
    out = summary(_rows())
    assert out["n_scored_nulls"] == 10 and out["null_false_positive_rate"] == pytest.approx(0.1)
    assert out["null_false_positive_upper95"] == pytest.approx(stats.upper_bound(1, 10))
    assert out["by_null_kind"]["model"]["n_scored_nulls"] == 10
    assert out["by_null_kind"]["generator"]["n_scored_nulls"] == 0
    # one misnamed case among the four with an effect
    assert out["misnamed_rate"] == pytest.approx(1 / 4)


def test_the_minimum_detectable_size_is_in_the_extensions_unit():
    m = summary(_rows())["minimum_detectable_size"]["heel_pad_bottoming"]
    assert m["unit"] == "N/m^2"
    # detected 0 of 1 at 1e8, 1 of 1 at 1e9 and 2 of 2 at 1e10: 50 % halfway between 1e8 and 1e9 in log size
    assert m["power_50"] == pytest.approx(10 ** 8.5, rel=1e-9) and m["power_50_bound"] == "interpolated"
    # the oracle's: detectable 0 of 1, 1 of 1, 2 of 2 as well, from its own counts
    rows = _rows()
    rows[1]["detectable"] = False                  # 0 of 1 at 1e9 now: 50 % halfway between 1e9 and 1e10
    o = summary(rows)["oracle_minimum_detectable_size"]["heel_pad_bottoming"]
    assert o["power_50"] == pytest.approx(10 ** 9.5, rel=1e-9) and o["unit"] == "N/m^2"


def test_two_effects_are_one_name_in_any_order():
    answer = {"extension": {"viscera": {}, "heel_pad_bottoming": {}}}
    found = {"verdict": "extension_found", "extension": ["heel_pad_bottoming", "viscera"]}
    assert truth_label(answer) == predicted_label(found) == "heel_pad_bottoming + viscera"
    # the right verdict: the name; on a null nothing_missing; out of the library unexplained
    assert expected("viscera") == "viscera" and expected("null") == "nothing_missing"
    assert expected(truth_label({"out_of_library": "hamstring_mass"})) == "unexplained"


def test_thresholds_from_a_scored_range_are_refused():
    ranges = load()["ranges"]
    check_calibration_seeds("1000-1058", ranges, where="calibration.yaml: provenance")
    with pytest.raises(SystemExit, match=r"calibration.yaml: provenance: seeds: expected calibration seeds only"):
        check_calibration_seeds(f"1000-{ranges['development']['seeds_from']}", ranges,
                                where="calibration.yaml: provenance")
    with pytest.raises(SystemExit, match="got 70000-70010"):
        check_calibration_seeds([70000, 70010], ranges, where="records")


def test_results_md_says_which_subset_ran_and_with_what_command():
    from benchmarks.diagnosis.score import markdown

    result = {**summary(_rows()), "seeds": [20000, 27009], "final": summary([]), "design_commit": "abc1234",
              "oracle_null_thresholds": {}, "oracle_null_seeds": None, "seconds_per_job": {}, "code": "0" * 16,
              "thresholds": {"reduction_thresholds": {"heel_pad_bottoming": 0.24}, "reduction_threshold": 0.58,
                             "structure_threshold_percent": 1.18},
              "run": {"subset": "quick", "ranges": ["development"], "status": 0, "cores": 1,
                      "command": "python -m benchmarks.diagnosis --quick --cores 1", "workflow_seconds": 600.0},
              "cases": []}
    text = markdown(result)
    assert "**The `quick` subset** of suite.yaml" in text and "not the full suite" in text
    assert "`python -m benchmarks.diagnosis --quick --cores 1` (1 core)" in text
    assert "### Final seeds\n\nNot run." in text


def test_generator_nulls_are_counted_apart_and_together(monkeypatch):
    # records as run.py writes them (the method's ranking and refits replaced by a stub verdict):
    # two model-level nulls, one read as a false positive, and two generator nulls, both clean
    import pipeline.diagnosis.stage as stage
    from benchmarks.diagnosis.score import case_rows

    said = {"dev-null-r01": "nothing_missing", "dev-null-r02": "extension_found",
            "dev-gnull-r01": "nothing_missing", "dev-gnull-r02": "nothing_missing"}

    def conclude(ranking, singles, pair, /, *, thresholds):
        verdict = said[ranking["case"]]
        return {"verdict": verdict, "extension": "viscera" if verdict == "extension_found" else None,
                "before": {"rms_error_percent_span": 5.0},
                "after": {"rms_error_percent_span": 4.0} if verdict == "extension_found" else None}

    monkeypatch.setattr(stage, "conclude", conclude)
    records = {}
    for name in said:
        kind = "generator_null" if "-gnull-" in name else "null"
        spec = {"name": name, "range": "development", "kind": kind, "seed": 1}
        records[name] = {"method": {"spec": spec, "answer": {"extension": None, "out_of_library": None, "noise_n": 1.0},
                                    "ranking": {"case": name, "ranked": []}, "singles": [], "pair": None,
                                    "seconds": 1.0}}
    out = summary(case_rows(records, thresholds={}, detect={}))
    kinds = out["by_null_kind"]
    assert (kinds["generator"]["n_scored_nulls"], kinds["generator"]["null_false_positive_rate"]) == (2, 0.0)
    assert kinds["generator"]["null_false_positive_upper95"] == pytest.approx(stats.upper_bound(0, 2))
    assert (kinds["model"]["n_scored_nulls"], kinds["model"]["null_false_positive_rate"]) == (2, 0.5)
    assert out["n_scored_nulls"] == 4 and out["null_false_positive_rate"] == pytest.approx(0.25)
    assert out["null_false_positive_upper95"] == pytest.approx(stats.upper_bound(1, 4))
    assert out["counts"]["generator_nulls"] == 2
