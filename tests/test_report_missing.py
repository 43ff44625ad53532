"""Section 10 of the report (what is missing): the diagnosis's candidates judged against
their own calibrated thresholds, where the residual lies, units in words; the
finding's wording of thresholds that cannot be passed; and where the layout breaks
a long address in a narrow column."""
from __future__ import annotations

from matplotlib.text import Text

from pipeline.diagnosis.finding import finding
from pipeline.report.missing import candidate_rows, feature_words, location_rows, metrics_rows

THRESHOLDS = {"reduction_threshold": 0.5, "structure_threshold_percent": 2.0,
              "reduction_thresholds": {"viscera": 0.30, "plate_dynamics": 1.2, "pair": 0.25}}


def _candidate(names, reduction, delta_ic, rms=1.0):
    return {"names": names, "reduction": reduction, "delta_ic": delta_ic, "rms_percent": rms}


def test_each_candidate_is_judged_by_its_own_threshold_with_the_information_criterion_beside_it():
    diagnosis = {"details": {"thresholds": THRESHOLDS, "ranked": [{"name": "viscera", "score": 0.4}],
                             "candidates": [_candidate(["viscera"], 0.35, +10.0),        # 35 % > 30 %: the IC
                                            _candidate(["viscera"], 0.25, -10.0),        # 25 % < 30 %  is no test
                                            _candidate(["plate_dynamics"], 0.9, -10.0),  # 90 % < 120 %
                                            _candidate(["viscera", "plate_dynamics"], 0.26, -1.0),  # pair: 25 %
                                            {"slot": 2, "skipped": "not ranked high enough"}]}}
    rows = candidate_rows(diagnosis)
    assert [r[0] for r in rows] == ["viscera", "viscera", "plate_dynamics", "viscera + plate_dynamics"]
    assert [r[-1] for r in rows] == ["yes", "no", "no", "yes"]
    assert [r[4] for r in rows] == ["30", "30", "120", "25"]            # thresholds in %
    assert rows[0][1] == "0.40" and rows[3][1] == "n/a"                 # the score test's share: singles only
    assert [r[5] for r in rows] == ["10.0", "-10.0", "-10.0", "-1.0"]   # the change of IC, as stored


def test_locations_in_body_weights_and_milliseconds_with_the_feature_in_words():
    location = {"role": "held_out", "dominant_hz": 21.4,
                "windows": {"windows": {"0-15": {"mean": 0.1234}, "15-40": {"mean": -0.05},
                                        "40-100": {"mean": 0.0}, "100-200": {"mean": None}}},
                "signature": {"peak_value": -1.304, "peak_time_s": 0.0871},
                "features": [{"feature": "heel_compression_m3", "r": 0.713, "lag_s": -0.01}]}
    (row,) = location_rows({"DJ2": location})
    assert row == ["DJ2", "held_out", "0.123", "-0.050", "0.000", "n/a", "-1.30 at 87", "21",
                   "heel compression cubed (r 0.71, lag -10 ms)"]
    assert feature_words("knee_angular_velocity_rad_per_s") == "knee angular velocity"
    assert feature_words("shank_soft_displacement_m") == "shank soft displacement"


def test_metrics_say_n_a_when_no_extension_was_accepted():
    rows = metrics_rows({"rms_error_percent_span": 1.034, "rms_error_percent_40_100ms": 1.15,
                         "peak_grf_error_percent": -1.0}, None)
    assert rows[0][1:] == ("1.03", "n/a") and rows[2][1:] == ("-1.00", "n/a")
    assert all("(% of peak)" in label for label, *_ in rows)


def test_a_threshold_of_100_percent_or_more_is_said_in_words_not_printed_as_a_range():
    verdict = {"verdict": "nothing_missing", "chosen": None, "partial": None}
    mismatch = {"span_s": 0.2, "sign": 1, "peak_bw": 0.4, "start_s": 0.08, "end_s": 0.09, "held_out_rms_percent": 1.0,
                "frequency_hz": None, "spectrum_dominant_hz": 18.0, "feature": None, "signal": "vertical GRF"}
    text = finding(verdict, mismatch, {"rms_percent": 1.0}, thresholds=THRESHOLDS)
    assert "(30 %; plate_dynamics cannot be told from the ordinary misfit" in text
    assert "120" not in text


def test_nothing_missing_above_the_ordinary_misfit_says_the_residual_is_white_not_within():
    """A short, coarse record (11 samples over 0-100 ms at 100 Hz) can leave a held-out error above
    the ordinary misfit whose residual the whiteness test cannot tell from noise: the verdict is
    nothing_missing, and the sentence must not call 8.4 % within a 1.2 % misfit."""
    verdict = {"verdict": "nothing_missing", "chosen": None, "partial": None}
    mismatch = {"span_s": 0.1, "sign": 1, "peak_bw": 0.4, "start_s": 0.02, "end_s": 0.05, "held_out_rms_percent": 8.4,
                "frequency_hz": None, "spectrum_dominant_hz": 18.0, "feature": None, "signal": "vertical GRF"}
    structure = THRESHOLDS["structure_threshold_percent"]
    text = finding(verdict, mismatch, {"rms_percent": 8.4, "whiteness_p": 0.3}, thresholds=THRESHOLDS)
    assert f"(8.4 % of the peak over 0-100 ms) exceeds the base model's ordinary misfit ({structure:.1f} %" in text
    assert "cannot be told from noise (whiteness p = 0.3)" in text and "within" not in text
    within = finding(verdict, mismatch, {"rms_percent": structure / 2}, thresholds=THRESHOLDS)
    assert "is within the base model's ordinary misfit" in within


def test_a_long_address_breaks_after_a_separator_not_mid_word():
    from pipeline.report.layout import text_width_in, wrap
    address = "trunk_coupling.axial.k1_n_per_m"
    width = text_width_in("trunk_coupling.axial", size_pt=7.0) * 1.02
    lines = wrap(address, width_in=width, size_pt=7.0)
    assert "".join(lines) == address and len(lines) >= 2
    assert all(line[-1] in "._" for line in lines[:-1])
    assert all(text_width_in(line, size_pt=7.0) <= width for line in lines)
    # a digest has no separator: cut where it must, nothing lost
    digest = "0123456789abcdef" * 4
    assert "".join(wrap(digest, width_in=width, size_pt=7.0)) == digest


def test_a_rider_mass_the_refit_did_not_fit_is_said_so():
    chosen = {"names": ["viscera"], "values": {"viscera": {"mass_kg": 13.5, "frequency_hz": 2.8, "damping_ratio": 0.04}},
              "rms_percent": 0.7, "rms_late_percent": 0.7, "peak_percent": -0.6, "delta_ic": -5.0}
    verdict = {"verdict": "extension_found", "chosen": chosen, "partial": None}
    mismatch = {"span_s": 0.2, "sign": 1, "peak_bw": 0.4, "start_s": 0.08, "end_s": 0.09, "held_out_rms_percent": 1.0,
                "frequency_hz": None, "feature": None}
    base = {"rms_percent": 1.0, "rms_late_percent": 1.1, "peak_percent": -1.0}
    text = finding(verdict, mismatch, base, thresholds=THRESHOLDS)
    assert "13.5 kg (the score test's estimate, not refitted)" in text
    assert "2.8 Hz," in text and "not refitted" not in text.split("13.5 kg")[0]


def test_the_finding_parameters_with_interval_and_what_was_not_refitted():
    from pipeline.report.missing import parameter_rows
    rows = parameter_rows({"viscera": {
        "mass_kg": {"value": 6.0, "unit": "kg", "low": None, "high": None, "refitted": False, "identifiable": None},
        "frequency_hz": {"value": 5.0, "unit": "Hz", "low": 4.1, "high": 6.12, "refitted": True, "identifiable": True},
        "damping_ratio": {"value": 0.3, "unit": "1", "low": 0.1, "high": 0.9, "refitted": True,
                          "identifiable": False}}})
    assert rows == [["viscera", "mass_kg", "6.00", "kg", "not refitted", "n/a"],
                    ["viscera", "frequency_hz", "5.00", "Hz", "4.10 to 6.12", "yes"],
                    ["viscera", "damping_ratio", "0.300", "1", "0.100 to 0.900", "no"]]
    assert parameter_rows(None) == []



def _text(pages) -> str:
    """The words drawn on the pages (each wrapped line is one text artist), whitespace collapsed."""
    import re
    return re.sub(r"\s+", " ", " ".join(t.get_text() for page in pages for t in page.findobj(Text)))


def test_insufficient_data_is_said_with_its_reason_in_the_section_and_the_summary():
    """One landing (pipeline.diagnosis.stage, conclude): section 10 gives the verdict with its
    reason, the finding with the clue and the remedy, the located residual, and no held-out table
    or refitted candidates; the summary's verdict column and note say what the verdict means."""
    from pipeline.diagnosis.finding import insufficient_finding
    from pipeline.diagnosis.stage import INSUFFICIENT_REASON, NO_HELD_OUT
    from pipeline.report import missing, summary
    from pipeline.report.data import RunInfo, SubjectData
    from pipeline.report.layout import Document

    mismatch = {"span_s": 0.2, "sign": 1, "peak_bw": 0.41, "start_s": 0.0, "end_s": 0.02,
                "held_out_rms_percent": None, "in_sample_rms_percent": 2.08, "frequency_hz": None, "feature": None}
    ranked = [{"name": "heel_pad_bottoming", "score": 0.61}, {"name": "plate_dynamics", "score": 0.16},
              {"name": "viscera", "score": 0.0}]
    location = {"role": "fit", "dominant_hz": 9.1, "windows": {"windows": {"0-15": {"mean": 0.04}}},
                "signature": {"peak_value": 0.41, "peak_time_s": 0.004}, "features": []}
    diagnosis = {"verdict": "insufficient_data", "extension": None, "before": None, "after": None,
                 "mismatch": mismatch, "finding": insufficient_finding(mismatch, ranked, top=3),
                 "details": {"reason": INSUFFICIENT_REASON, "thresholds": THRESHOLDS, "ranked": ranked,
                             "candidates": [{"slot": k, "skipped": NO_HELD_OUT} for k in range(3)]
                             + [{"slot": "pair", "skipped": NO_HELD_OUT}],
                             "locations": {"land01": location}, "held_out_trials": []}}
    one = SubjectData("one-landing", {}, "raw/one-landing/subject.yaml", "0" * 64, diagnosis=diagnosis)

    doc = Document(header="test")
    missing.add(doc, one, None, [])
    text = _text(doc.finish(contents=False))
    assert f"Verdict: insufficient data to decide what is missing. Why: {INSUFFICIENT_REASON}." in text
    assert ("in-sample RMS error 2.1 % of the peak over 0-200 ms on the fitted landing; no landing was held out"
            in text)
    assert "ranks heel_pad_bottoming (0.61) and plate_dynamics (0.16) highest" in text and "viscera" not in text
    assert "not a finding" in text and "record at least two landings of the same task" in text
    assert "land01 fit" in text                                      # where the residual lies, by trial
    assert "has not run" not in text
    assert "Candidates refitted" not in text and "Held-out fit before and after" not in text

    doc = Document(header="test")
    none = SubjectData("no-diagnosis", {}, "raw/no-diagnosis/subject.yaml", "0" * 64)
    summary.add(doc, [one, none], RunInfo(config={}, software={}, git_commit="abc123"))
    text = _text(doc.finish(contents=False))
    assert "insufficient_data (one landing)" in text.replace("_ ", "_")   # a narrow column breaks after "_"
    assert "diagnosis not run" in text
    assert "insufficient_data: the subject has one landing, so no extension can be tested out of sample" in text


def test_the_generic_model_is_said_as_a_clue_with_its_features_in_words():
    from pipeline.report.missing import generic_sentence
    text = generic_sentence({"gain": 0.384, "clues": [{"feature": "heel_compression_m2"},
                                                      {"feature": "hip_angular_velocity_rad_per_s"},
                                                      {"feature": "forefoot_height_m"}, {"feature": "x_m"}]})
    assert "predicts 38 % of the held-out residual's RMS" in text
    assert "leans most on heel compression squared, hip angular velocity, forefoot height." in text
    assert "not a verdict" in text and generic_sentence(None) == "" and generic_sentence({"gain": None}) == ""
