"""Diagnosis adapter: read a subject's model, fit and recordings, run one job of
pipeline.diagnosis.stage, write what it returns (docs/data.md: diagnosis).

Jobs (one Snakemake job each, workflow/rules/diagnosis.smk): ``rank`` (locate,
noise, score test; refits the base over the diagnosis span and writes it),
``refit`` (one slot of the ranking), ``pair``, ``conclude`` (the verdict,
diagnosis.json and the figures); ``diagnose`` runs all in one process.
"""
from __future__ import annotations

import math
import sys
from pathlib import Path

from model.errors import ParameterError
from model.files import read_parameter_file
from model.library import ENTRIES
from pipeline import bodymass, settings
from pipeline.adapters import files
from pipeline.adapters.forces import plate_series
from pipeline.adapters.fit import STAGED_OPTION_NAMES, staged_options
from pipeline.diagnosis import stage
from pipeline.diagnosis.figures import before_after_figure
from pipeline.errors import InputError, warn

QUIET_WINDOW_S = (-0.200, -0.020)      # the unloaded plate before touchdown (flight), for the plate noise
HEADER = "# The base refitted over the diagnosis span (docs/diagnosis.md); layout: docs/model-parameters.md\n"


def thresholds(path) -> dict:
    """The calibrated thresholds (pipeline/diagnosis/calibration.yaml: values and provenance): those
    of heel-first landings at the top, and ``landings`` -> {landing: the same keys} for landings
    calibrated on nulls of their own (forefoot)."""
    document = files.read_yaml(path)
    out = _threshold_values(document, path, where="")
    sections = document.get("landings") or {}
    if not isinstance(sections, dict):
        raise InputError(path, "landings", "a mapping landing -> thresholds", type(sections).__name__)
    if sections:
        out["landings"] = {str(name): _threshold_values(section, path, where=f"landings.{name}.")
                           for name, section in sections.items()}
    return out


def _threshold_values(document, path, *, where: str) -> dict:
    for key in ("reduction_threshold", "structure_threshold_percent"):
        if not isinstance(document, dict) or not isinstance(document.get(key), (int, float)):
            raise InputError(path, where + key, "a number (python -m benchmarks.diagnosis.calibrate writes it)",
                             "missing")
    out = {"reduction_threshold": float(document["reduction_threshold"]),
           "structure_threshold_percent": float(document["structure_threshold_percent"])}
    if isinstance(document.get("reduction_thresholds"), dict):
        out["reduction_thresholds"] = {str(k): float(v) for k, v in document["reduction_thresholds"].items()}
    return out


def _inputs(*, apriori, fitted, fit_json, trials, touchdown, landing, grf):
    from pipeline.adapters.fit import _read_trial       # the fit stage's own reading of a landing

    model = read_parameter_file(apriori)
    fitted_model = read_parameter_file(fitted)
    fit_info = files.read_json(fit_json)
    table = files.read_csv(grf)
    recorded = [_read_trial(name, t, l, table, model)[0] for name, t, l in zip(trials, touchdown, landing)]
    time = table["time_from_touchdown_s"].to_numpy()
    quiet = table["vertical_n"].to_numpy()[(time >= QUIET_WINDOW_S[0]) & (time <= QUIET_WINDOW_S[1])]
    fit_trials = [fit_info.get("fit_trial") or trials[0]]
    return model, fitted_model, recorded, fit_trials, (quiet if quiet.size >= 10 else None)


def _say(line: str) -> None:
    """One progress line on stderr (the rule's log), at once: a refit takes minutes."""
    print(line, file=sys.stderr, flush=True)


def _attributed(error: InputError, *, paths: dict, options) -> InputError:
    """An error of the pure stage, attributed to the file or option that carried the value."""
    if error.file != "<input>":
        return error
    if error.field == "free":       # the fitted values against the bounds the fit options set
        bounds = (f"fit.torque_bound_factor {options.torque_bound_factor:g}, fit.coupling_bound_factor "
                  f"{options.coupling_bound_factor:g}, fit.pad_bound_factor {options.pad_bound_factor:g}")
        return InputError(paths["fitted"], error.field, f"{error.expected} ({bounds}: the diagnosis needs the "
                          "options the fit stage ran with)", error.got, detail=error.detail)
    option = {"trials": "--trials", "fit.grf_windows": "--grf-windows (config fit.grf_windows)"}.get(error.field)
    if option is not None:
        return InputError("command line", option, error.expected, error.got, detail=error.detail)
    if error.field == "fit_trials":
        return error.with_file(paths["fit_json"])
    return error.with_file(paths["grf"] if error.field.startswith("trial ") else paths["fitted"])


def _check_span(recorded, *, span_s, grf) -> None:
    """Every landing's record covers the diagnosis span, else one line naming the file and the
    setting (a GRF export trimmed to the trial's time range can hold 100 ms after touchdown)."""
    for trial in recorded:
        if trial.time_s[-1] < span_s - 1e-6:
            raise InputError(grf, f"trial {trial.name}", f"a recorded GRF covering the diagnosis span 0-{span_s:g} s "
                             "after touchdown (diagnosis.span_s in config.yaml sets the span)",
                             f"0-{trial.time_s[-1]:.3f} s")


def _context(base_path=None, *, span_s, apriori, fitted, fit_json, trials, touchdown, landing, grf, **fit_options):
    paths = {"fitted": base_path or fitted, "fit_json": fit_json, "grf": grf}
    options = staged_options(**fit_options)
    model, fitted_model, recorded, fit_trials, quiet = _inputs(apriori=apriori, fitted=fitted, fit_json=fit_json,
                                                               trials=trials, touchdown=touchdown, landing=landing,
                                                               grf=grf)
    _check_span(recorded, span_s=span_s, grf=grf)
    # the base is refitted once (the rank job, which says how it goes); later jobs start from it
    start, evaluations, progress = ((fitted_model, options.max_evaluations, _say) if base_path is None
                                    else (read_parameter_file(base_path), 1, None))
    try:
        return stage.prepare(model, start, recorded, fit_trials=fit_trials, quiet_n=quiet, options=options,
                             span_s=span_s, max_evaluations=evaluations, progress=progress)
    except InputError as error:
        raise _attributed(error, paths=paths, options=options) from None


def _rate_warning(context, *, source) -> None:
    """One warning when a trial's force rate cannot resolve the impact: what the diagnosis does
    about it and why its verdict then rests on the later part of the landing."""
    from pipeline.fit.residuals import rate_sample_weights
    from pipeline.forces import rate_resolution

    trials = [t for t in context.fit_trials + context.held_out
              if not rate_resolution(1.0 / t.sample_interval_s)["resolves_impact"]]
    if trials:
        worst = max(trials, key=lambda t: t.sample_interval_s)
        factor = float(rate_sample_weights([0.0], sample_interval_s=worst.sample_interval_s)[0])
        warn(source, "force rate", f"trials {', '.join(t.name for t in trials)} are sampled every "
             f"{1e3 * worst.sample_interval_s:.3g} ms or coarser, too coarse for the impact: the diagnosis weighs "
             f"the impact's samples x{factor:.2g} in its refits, held-out error and BIC, and its thresholds were "
             "calibrated on null subjects sampled at 1200 Hz, so its verdict rests on the later part of the landing")


def _caution(fit_json):
    """The fit's suspected calibration error, if it warned of one (pipeline.bodymass)."""
    warnings = files.read_json(fit_json).get("warnings") or []
    return next((w for w in warnings if w.startswith(bodymass.CALIBRATION_SUSPECTED)), None)


def changed_options(*, span_s, **fit_options) -> list:
    """The config keys among the fit's and the diagnosis span whose values are not the defaults the
    thresholds were calibrated with (the benchmark runs the defaults: staged_options_from_config)."""
    given = {f"fit.{name}": fit_options[name] for name in STAGED_OPTION_NAMES}
    defaults = {f"fit.{name}": settings.default("fit", name) for name in STAGED_OPTION_NAMES}
    defaults["fit.grf_windows"] = [float(v) for window in defaults["fit.grf_windows"] for v in window]
    given["fit.grf_windows"] = [float(v) for v in given["fit.grf_windows"]]
    given["diagnosis.span_s"], defaults["diagnosis.span_s"] = span_s, settings.default("diagnosis", "span_s")
    return sorted(key for key in given if given[key] != defaults[key])


def diagnose_rank(*, out, base, **inputs):
    context = _context(**inputs)
    _rate_warning(context, source=inputs["grf"])
    changed = changed_options(span_s=inputs["span_s"], **{n: inputs[n] for n in STAGED_OPTION_NAMES})
    if changed:
        warn("config", ", ".join(changed), "not the default the diagnosis thresholds were calibrated with: "
             "the calibrated false-positive rate may not hold")
    files.write_yaml(base, context.base.to_mapping(), header=HEADER)
    # the bounds the diagnosis refits within: the fit stage's (fit.json objective.bounds), same options
    ranking = {**stage.rank(context), "bounds": {p.address: [p.lower, p.upper] for p in context.free}}
    caution = _caution(inputs["fit_json"])
    ranking = {**ranking, "options_changed": changed} if changed else ranking
    files.write_json(out, {**ranking, "caution": caution} if caution else ranking)


def _stored(candidate):
    """The record as stored: without the parameter set (written as YAML beside it) and without the
    wall time, which goes to the log (stored outputs are byte-identical from run to run)."""
    if "seconds" in candidate:
        print(f"refit {' + '.join(candidate['names'])}: {candidate['evaluations']} evaluations in "
              f"{candidate['seconds']:.1f} s", file=sys.stderr)
    return {k: v for k, v in candidate.items() if k not in ("params", "seconds")}


def _slot_context(ranked: dict, base, inputs):
    """The refit context, or None with no held-out trial: the slot is then skipped without a model,
    so a one-landing subject's static slot jobs end at once instead of refitting the base."""
    return _context(base, **inputs) if ranked["held_out"] else None


def diagnose_refit(*, base, ranking, slot, out, params_out, **inputs):
    ranked = files.read_json(ranking)
    record = stage.refit_slot(_slot_context(ranked, base, inputs), ranked, slot=slot, progress=_say)
    files.write_json(out, _stored(record))
    files.write_yaml(params_out, record.get("params") or {}, header=HEADER)


NO_PLATES = "no trial has a foot on each of two plates (landing_grf.csv: plate_<name>_vertical_n)"


def diagnose_entry(*, base, ranking, entry, values, out, params_out, plate_weight=None, only_with_plates=False,
                   **inputs):
    """One library entry of the user's choice refitted as a candidate (stage.refit_entry); with
    ``only_with_plates``, a skipped record unless a trial has a foot on each of two plates."""
    ranked = files.read_json(ranking)
    if only_with_plates and not _has_two_plates(inputs["grf"], inputs["trials"]):
        files.write_json(out, {"slot": "entry", "skipped": NO_PLATES})
        files.write_yaml(params_out, {}, header=HEADER)
        print(f"{entry}: skipped: {NO_PLATES}")
        return
    chosen = {}
    for item in values or []:
        key, sep, number = item.partition("=")
        try:
            chosen[key] = float(number)
        except ValueError:
            raise InputError("command line", "--values", "name=number pairs, e.g. heel_gap_m=0.005", item) from None
        if not sep:
            raise InputError("command line", "--values", "name=number pairs, e.g. heel_gap_m=0.005", item)
    if entry not in ENTRIES:
        raise InputError("command line", "--entry", f"a library entry, one of {sorted(ENTRIES)}", repr(entry))
    try:
        ENTRIES[entry].values(read_parameter_file(base).to_mapping(), chosen)     # names and bounds, one line
    except ParameterError as error:
        raise InputError("command line", f"--entry {entry} --values: {error.path}", error.expected,
                         error.got) from None
    if plate_weight is not None and not (math.isfinite(plate_weight) and plate_weight > 0):
        raise InputError("command line", "--plate-weight", "a positive number", plate_weight)
    record = stage.refit_entry(_slot_context(ranked, base, inputs), ranked, entry, values=chosen,
                               plate_weight=plate_weight, progress=_say)
    files.write_json(out, _stored(record))
    files.write_yaml(params_out, record.get("params") or {}, header=HEADER)
    if "skipped" not in record:
        print(f"{entry}: held-out RMS error over the span {ranked['base']['rms_percent']:.2f} -> "
              f"{record['rms_percent']:.2f} % of the peak (reduction {record['reduction']:.3f}; no calibrated "
              f"threshold is applied)")
        for trial, errors in (record.get("plates") or {}).items():
            print(f"{trial} ({errors['role'].replace('_', '-')}), each foot's RMS error against its plate, % of "
                  "the summed peak: " + ", ".join(f"{plate} {errors['base'][plate]:.2f} -> {value:.2f}"
                                                  for plate, value in errors["refit"].items())
                  + " (base: the lumped force halved)")


def _has_two_plates(grf, trials) -> bool:
    table = files.read_csv(grf)
    return any(len(plate_series(rows)) == 2 for name, rows in table.groupby(table["trial"].astype(str))
               if name in set(trials))


def diagnose_pair(*, base, ranking, singles, calibration, out, params_out, **inputs):
    ranked = files.read_json(ranking)
    record = stage.pair_slot(_slot_context(ranked, base, inputs), ranked, [files.read_json(p) for p in singles],
                             thresholds=thresholds(calibration), progress=_say)
    files.write_json(out, _stored(record))
    files.write_yaml(params_out, record.get("params") or {}, header=HEADER)


def diagnose_conclude(*, ranking, singles, pair, calibration, grf, fitted, out, figure):
    limits = thresholds(calibration)
    ranked = files.read_json(ranking)
    single_records = [files.read_json(p) for p in singles]
    pair_record = files.read_json(pair)
    diagnosis = stage.conclude(ranked, single_records, pair_record, thresholds=limits)
    files.write_json(out, diagnosis)
    chosen = next((c for c in single_records + [pair_record] if "skipped" not in c
                   and c["names"] == ([diagnosis["extension"]] if isinstance(diagnosis["extension"], str)
                                      else diagnosis["extension"])), None)
    table = files.read_csv(grf)
    recorded = {name: (rows["time_from_touchdown_s"].to_numpy(), rows["vertical_n"].to_numpy())
                for name, rows in table.groupby(table["trial"].astype(str))}
    weight = read_parameter_file(fitted).body_weight_n
    label = diagnosis["extension"] if isinstance(diagnosis["extension"], str) else " + ".join(diagnosis["extension"] or [])
    # one landing: no held-out residual exists; the figure shows the fitted landing's, titled as in sample
    before, role = ((ranked["base"], "held out") if ranked["base"] is not None
                    else (ranked["base_in_sample"], "fitted, in sample"))
    files.write_figure(figure, before_after_figure(before, chosen, recorded, body_weight_n=weight,
                                                   label=label, verdict=diagnosis["verdict"],
                                                   locations=ranked.get("locations"), role=role))
    print(diagnosis["finding"])


def diagnose(*, calibration, out, figure, **inputs):
    """Every job in one process (for people; the workflow runs them as separate jobs)."""
    folder = Path(out).parent / "diagnosis"
    diagnose_rank(out=folder / "ranking.json", base=folder / "base.yaml", **inputs)
    singles = []
    for slot in range(stage.TOP_K):
        diagnose_refit(base=folder / "base.yaml", ranking=folder / "ranking.json", slot=slot,
                       out=folder / f"refit_{slot + 1}.json", params_out=folder / f"refit_{slot + 1}.yaml", **inputs)
        singles.append(folder / f"refit_{slot + 1}.json")
    diagnose_pair(base=folder / "base.yaml", ranking=folder / "ranking.json", singles=singles,
                  calibration=calibration, out=folder / "pair.json", params_out=folder / "pair.yaml", **inputs)
    diagnose_conclude(ranking=folder / "ranking.json", singles=singles, pair=folder / "pair.json",
                      calibration=calibration, grf=inputs["grf"], fitted=inputs["fitted"], out=out, figure=figure)



