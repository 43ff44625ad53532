"""Section 10, what is missing: the diagnosis stage's verdict when it has
run (the finding, where the residual lies, every refitted candidate against its
calibrated threshold, the held-out fit before and after, the figure), and every
piece of this report that could not be filled, in one list."""
from __future__ import annotations

from model.library import two_feet
from pipeline.diagnosis.decide import reduction_thresholds, threshold_of
from pipeline.report import fmt
from pipeline.report.data import SubjectData

TITLE = "What is missing"
VERDICTS = {"nothing_missing": "nothing detectable is missing",
            "extension_found": "an extension of the model explains the mismatch",
            "unexplained": "unexplained: no physics in the library accounts for the residual",
            "insufficient_data": "insufficient data to decide what is missing"}
WINDOWS = ("0-15", "15-40", "40-100", "100-200")
METRICS = (("rms_error_percent_span", "held-out RMS error over the diagnosis span (% of peak)"),
           ("rms_error_percent_40_100ms", "held-out RMS error, 40-100 ms (% of peak)"),
           ("peak_grf_error_percent", "held-out peak GRF error (% of peak)"))


# the feature names of pipeline/diagnosis/features.py, unit suffix as words
FEATURE_SUFFIXES = (("_rad_per_s", ""), ("_m_per_s", ""), ("_m3", " cubed"), ("_m2", " squared"), ("_m", ""),
                    ("_s", ""))


def feature_words(name: str) -> str:
    """'heel_compression_m3' -> 'heel compression cubed' (the correlation is unit-free)."""
    for suffix, words in FEATURE_SUFFIXES:
        if name.endswith(suffix):
            name = name[:-len(suffix)] + words
            break
    return name.replace("_", " ")


def _ms(seconds) -> str:
    return fmt.num(None if seconds is None else 1000.0 * seconds, 0)


def location_rows(locations: dict) -> list:
    """Per trial: the signed mean residual (recorded - model) in each window [BW], the largest
    residual [BW] and its time [ms], the dominant frequency [Hz], the best-correlated state feature."""
    rows = []
    for name, loc in locations.items():
        means = loc.get("windows", {}).get("windows", {})
        signature = loc.get("signature") or {}
        feature = (loc.get("features") or [None])[0]
        follows = fmt.MISSING if not feature else (
            f"{feature_words(feature['feature'])} (r {fmt.num(feature['r'], 2)}, lag {_ms(feature['lag_s'])} ms)")
        rows.append([name, loc.get("role", ""), *[fmt.num((means.get(w) or {}).get("mean"), 3) for w in WINDOWS],
                     f"{fmt.num(signature.get('peak_value'), 2)} at {_ms(signature.get('peak_time_s'))}",
                     fmt.num(loc.get("dominant_hz"), 0), follows])
    return rows


def candidate_rows(diagnosis: dict) -> list:
    """Every refitted candidate: held-out RMS after [% of peak], its reduction against its own
    calibrated threshold [%], the change of the misfit information criterion (decide.delta_ic,
    stored beside each candidate; reported, not a test), and whether it is accepted."""
    details = diagnosis.get("details", {})
    limits = reduction_thresholds(details["thresholds"]) if details.get("thresholds") else None
    shares = {r["name"]: r.get("score") for r in details.get("ranked", [])}
    rows = []
    for c in details.get("candidates", []):
        if "skipped" in c:
            continue
        names = c["names"]
        threshold = threshold_of(c, limits) if limits is not None else None
        change = c.get("delta_ic")
        passes = threshold is not None and c["reduction"] > threshold
        rows.append([" + ".join(names), fmt.num(shares.get(names[0]) if len(names) == 1 else None, 2),
                     fmt.num(c["rms_percent"], 2), fmt.num(100 * c["reduction"], 0),
                     fmt.num(None if threshold is None else 100 * threshold, 0), fmt.num(change, 1),
                     "yes" if passes else "no"])
    return rows


def generic_sentence(generic) -> str:
    """The generic residual model in words: how much of the held-out residual a linear model in the
    base's state features predicts, and the features it leans on (a clue, not a verdict)."""
    if not generic or generic.get("gain") is None:
        return ""
    clues = ", ".join(feature_words(c["feature"]) for c in generic.get("clues", [])[:3])
    return (f"A generic model of the residual (a ridge regression on the base simulation's state features, fitted "
            f"on the fitted landing) predicts {100 * generic['gain']:.0f} % of the held-out residual's RMS; it leans "
            f"most on {clues}. A clue to where the model's physics differs from the recording's, not a verdict: it "
            "predicts the residual of recordings made by other, equivalent physics as well (docs/diagnosis.md, "
            "the generic residual model).")


def parameter_rows(extension_parameters) -> list:
    """One row per parameter of the found extension(s): value, unit, 95 % interval, identifiable."""
    rows = []
    for name, parameters in (extension_parameters or {}).items():
        for parameter, p in parameters.items():
            interval = ("not refitted" if not p.get("refitted") else p["note"] if p.get("note") else
                        f"{fmt.sig(p.get('low'), 3)} to {fmt.sig(p.get('high'), 3)}")
            identifiable = fmt.MISSING if p.get("identifiable") is None else ("yes" if p["identifiable"] else "no")
            rows.append([name, parameter, fmt.sig(p.get("value"), 3), p.get("unit", ""), interval, identifiable])
    return rows


def metrics_rows(before, after) -> list:
    return [(label, fmt.num((before or {}).get(key), 2), fmt.num((after or {}).get(key), 2))
            for key, label in METRICS]


def _verdict_line(diagnosis: dict) -> str:
    extension = diagnosis.get("extension")
    named = "" if not extension else f" ({' plus '.join(extension) if isinstance(extension, list) else extension})"
    more = ("; it leaves more than the ordinary misfit: something else may be missing as well"
            if diagnosis.get("verdict") == "extension_found" and diagnosis.get("details", {}).get("remaining_structure")
            else "")
    line = f"Verdict: {VERDICTS.get(diagnosis.get('verdict'), diagnosis.get('verdict'))}{named}{more}."
    reason = (diagnosis.get("details") or {}).get("reason")
    # the verdict that depends on the data rather than the physics says why beside it
    if diagnosis.get("verdict") == "insufficient_data" and reason:
        line += f" Why: {reason}."
    return line


def add(doc, subject: SubjectData, run, absent: list) -> list:
    doc.section(10, TITLE)
    diagnosis = subject.diagnosis
    if diagnosis is None:
        doc.notice("the diagnosis stage has not run (processed/"
                   f"{subject.name}/diagnosis.json absent): it will locate where simulation and recording differ, "
                   "name the physics the model leaves out, add it and refit (see docs/diagnosis.md).")
    else:
        _diagnosis(doc, diagnosis, subject.diagnosis_figure)
        if subject.diagnosis_plates and subject.diagnosis_plates.get("plates"):
            _plates(doc, subject.diagnosis_plates)
    doc.heading("Not available in this report")
    if absent:
        doc.bullets(absent, size_pt=7.5)
    else:
        doc.paragraph("Every section above has its inputs.")
    return []


def plate_rows(record: dict) -> list:
    """One row per trial and plate of a two-feet refit fitted to each plate (diagnosis/plates.json)."""
    rows = []
    for trial, errors in record["plates"].items():
        for plate, after in errors["refit"].items():
            rows.append([trial, errors["role"].replace("_", "-"), plate, fmt.num(errors["base"][plate], 2),
                         fmt.num(after, 2)])
    return rows


def plates_sentence(record: dict) -> str:
    """What the two-feet refit says, in one paragraph: the split it found and the summed force's change."""
    share = (record.get("extension_parameters") or {}).get("two_feet", {}).get("first_foot_share", {})
    interval = (f" (95 % interval {share['low']:.2f}-{share['high']:.2f})"
                if share.get("low") is not None and share.get("high") is not None else "")
    bounds = next(p for p in two_feet.PARAMETERS if p.name == "first_foot_share")
    value = share.get("value", float("nan"))
    if min(abs(value - bounds.low), abs(value - bounds.high)) < 1e-3:
        interval += f", at a bound of its range {bounds.low:g}-{bounds.high:g}: the data would take it further"
    after = record["rms_percent"]
    before = after / (1.0 - record["reduction"]) if record["reduction"] < 1.0 else float("nan")
    first = next(iter(next(iter(record["plates"].values()))["refit"]))
    return (f"The feet landed on plates of their own, so the model was also refitted as two feet (the library's "
            f"two_feet: the pads split between the feet, the second foot's soles a gap higher), each foot against "
            f"its own plate. The first foot (plate {first}, the one loaded first in the fitted landing) keeps a "
            f"share of {share.get('value', float('nan')):.2f} of the pads{interval}. The held-out summed GRF goes "
            f"from {before:.2f} % to {after:.2f} % RMS of the peak over the diagnosis span. This is a measurement, "
            "not a verdict: no threshold was calibrated for it, and the legs stay one lumped leg.")


def _plates(doc, record: dict) -> None:
    doc.paragraph(plates_sentence(record), size_pt=7.5)
    doc.table(["trial", "role", "plate", "base: lumped force halved (% of peak)", "two feet (% of peak)"],
              plate_rows(record), title="Each foot against its own plate: RMS error over the diagnosis span",
              size_pt=6.5, note="Percent of the trial's summed peak vertical GRF. The base has one foot: its force "
                                "is read as half on each plate.")


def _diagnosis(doc, diagnosis: dict, figure) -> None:
    doc.paragraph(_verdict_line(diagnosis), size_pt=9.0)
    doc.paragraph(diagnosis.get("finding", fmt.MISSING))
    details = diagnosis.get("details", {})
    if details.get("locations"):
        doc.table(["trial", "role", *[f"mean {w} ms (BW)" for w in WINDOWS], "largest (BW) at (ms)",
                   "dominant frequency (Hz)", "follows (state feature)"], location_rows(details["locations"]),
                  title="Where the model and the recording differ: recorded minus model vertical GRF", size_pt=6.5,
                  note="Signed means per window after touchdown; 'follows': the model-state feature best correlated "
                       "with the residual (r over lags of +-10 ms). Fitted trials are fitted over the diagnosis span, "
                       "held-out trials only time-shifted.")
    rows = candidate_rows(diagnosis)
    if rows:
        doc.table(["extension (docs/physics-library.md)", "share explained (score test)",
                   "held-out RMS after (% of peak)", "reduction (%)", "threshold (%)", "change of IC",
                   "accepted"], rows, title="Candidates refitted", size_pt=6.5,
                  note="An extension is accepted when its held-out reduction exceeds its own threshold, calibrated "
                       "on null subjects, model-made with nuisance and generator-made (docs/diagnosis.md; "
                       "false-positive rate at most 10 %). The change of the information criterion (the misfit's "
                       "own variance and effective sample size, n_eff ln(RSS ratio) + k ln n_eff on the fitted "
                       "landing; negative: better) is reported beside it, not a test. A threshold of 100 % or more "
                       "cannot be passed: that extension is not distinguishable from the base model's ordinary "
                       "misfit.")
    generic = generic_sentence(details.get("generic"))
    if generic:
        doc.paragraph(generic, size_pt=7.5)
    found = parameter_rows(diagnosis.get("extension_parameters"))
    if found:
        doc.table(["extension", "parameter", "value", "unit", "95 % interval", "identifiable"], found,
                  title="The finding's parameters", size_pt=6.5,
                  note="Linearised at the refit: the fit stage's block bootstrap of the refit's residuals, carried "
                       "through to each parameter (ln scale for positive ones). 'not refitted': a value the refit "
                       "holds (a rider's mass, set at the score test's estimate); 'no': a parameter it depends on is "
                       "not identifiable or sits at a bound.")
    if diagnosis.get("before") or diagnosis.get("after"):
        doc.table(["fit metric", "base model", "with the accepted extension"],
                  metrics_rows(diagnosis.get("before"), diagnosis.get("after")),
                  title="Held-out fit before and after",
                  note="Mean over the held-out trials; n/a: no extension was accepted.")
    if figure is not None and diagnosis.get("verdict") == "insufficient_data":
        doc.image(figure, height_in=4.2,
                  caption="The fitted landing (in sample: no landing was held out): the recorded vertical GRF "
                          "against the base model refitted to it (top); recorded minus model (bottom). Look for "
                          "where the residual is largest; a second landing would test what might remove it.")
    elif figure is not None:
        doc.image(figure, height_in=4.2,
                  caption="Held-out landings: the recorded vertical GRF against the fitted base model and, when "
                          "the diagnosis found one, the base plus the extension (top); recorded minus model "
                          "(bottom). Look for where the residual is largest and whether the extension removes it.")
