"""Fit stage adapter: read a subject's model, touchdown states and recordings,
run pipeline.fit.stage.fit_subject, write processed/<s>/fit/ (docs/data.md)."""
from __future__ import annotations

import sys
from pathlib import Path

from model.errors import ParameterError
from model.files import read_parameter_file
from pipeline import bodymass
from pipeline.adapters import files
from pipeline.adapters.forces import plate_series
from pipeline.errors import InputError
from pipeline.fit import impact_tests
from pipeline.fit.stage import FitOptions, fit_subject, landing_trial
from pipeline.fit.staged import StagedOptions

HEADER = ("# Fitted model parameters (fit stage, docs/data.md: fit/parameters.yaml). Layout:\n"
          "# docs/model-parameters.md; `python -m model simulate` loads it. What was fitted and\n"
          "# how: fit/parameters.csv and fit/fit.json.\n")


def _say(line: str) -> None:
    print(line, flush=True)


def _read_trial(name, touchdown_path, landing_path, grf, params):
    document = files.read_yaml(touchdown_path)
    if not isinstance(document, dict) or "initial" not in document:
        raise InputError(touchdown_path, "initial", "a mapping holding one touchdown state (initial:)",
                         "none" if not isinstance(document, dict) else "no initial: key")
    try:
        params.with_initial(document["initial"])
    except ParameterError as error:
        raise error.with_file(touchdown_path) from None
    landing = files.read_json(landing_path)
    rows = grf[grf["trial"].astype(str) == name]
    if rows.empty:
        raise InputError("landing_grf.csv", f"trial {name}", "the trial's recorded GRF rows", "none")
    angles = landing.get("angles_after_deg") or {}
    trial = landing_trial(name, initial=document["initial"], time_s=rows["time_from_touchdown_s"].to_numpy(),
                          grf_n=rows["vertical_n"].to_numpy(), angles_deg=angles,
                          angle_time_s=landing.get("after_touchdown_s", 0.040),
                          angle_track_deg=landing.get("angles_track_deg"), plate_grf_n=plate_series(rows))
    return trial, landing.get("angles_touchdown_deg") or {}


def _coupling_start(params, provenance) -> dict:
    entries = (provenance or {}).get("parameters", {})
    out = {}
    for c in params.components:
        if c.type_name != "soft_tissue_coupling":
            continue
        rider = params.bodies[c.body]
        segment = params.bodies[rider.rides_on].segment or rider.rides_on
        values, sources = {}, set()
        for key in ("k1_n_per_m", "c_n_s_per_m"):
            address = f"{c.label}.axial.{key}"
            entry = entries.get(address, {})
            values[key] = entry.get("value")
            sources.add(f"{entry.get('kind', 'unknown')}: {entry.get('source', 'no provenance entry')}")
        out[segment] = {"component": c.label, "source": "; ".join(sorted(sources)), "values": values}
    return out


def _units(provenance) -> dict:
    return {address: entry.get("unit", "") for address, entry in (provenance or {}).get("parameters", {}).items()}


STAGED_OPTION_NAMES = ("grf_windows", "grf_unit_fraction", "angle_tolerance_deg", "torque_bound_factor",
                       "coupling_bound_factor", "pad_bound_factor", "max_rounds", "max_evaluations",
                       "angle_track_landings", "angle_track_tolerance_deg", "own_pad_landings",
                       "activation_landings")


def staged_options(*, grf_windows, grf_unit_fraction, angle_tolerance_deg, torque_bound_factor,
                   coupling_bound_factor, pad_bound_factor, max_rounds, max_evaluations,
                   angle_track_landings, angle_track_tolerance_deg, own_pad_landings,
                   activation_landings) -> StagedOptions:
    """The staged fit's options from the command line's values (config keys fit.*; windows as a flat
    start_s end_s weight list): the fit stage and the diagnosis build them here, so both stages fit
    the same free parameters within the same bounds."""
    if len(grf_windows) % 3 or not grf_windows:
        raise InputError("command line", "--grf-windows (config fit.grf_windows)", "start_s end_s weight, repeated",
                         " ".join(str(v) for v in grf_windows))
    windows = tuple(tuple(grf_windows[i:i + 3]) for i in range(0, len(grf_windows), 3))
    return StagedOptions(angle_tolerance_deg=angle_tolerance_deg, grf_windows=windows,
                         grf_unit_fraction=grf_unit_fraction, coupling_bound_factor=coupling_bound_factor,
                         pad_bound_factor=pad_bound_factor, torque_bound_factor=torque_bound_factor,
                         max_rounds=max_rounds, max_evaluations=max_evaluations,
                         angle_track_landings=angle_track_landings, angle_track_tolerance_deg=angle_track_tolerance_deg,
                         own_pad_landings=own_pad_landings, activation_landings=activation_landings)


def staged_options_from_config(fit: dict) -> StagedOptions:
    """The staged fit's options from a config's ``fit`` section (defaults filled in), for code that
    runs the fit outside the workflow (the diagnosis benchmark) with the options the workflow would."""
    return staged_options(**{name: fit[name] for name in STAGED_OPTION_NAMES if name != "grf_windows"},
                          grf_windows=[v for window in fit["grf_windows"] for v in window])


def _options(args) -> FitOptions:
    return FitOptions(staged=staged_options(**{name: args[name] for name in STAGED_OPTION_NAMES}),
                      replicates=args["replicates"], seed=args["seed"],
                      morris_trajectories=args["morris_trajectories"])


def _peak_forces(impact_events) -> dict:
    """segment -> mean peak vertical force [N] of its impact tests (events.json ``peak_vertical_n``)."""
    peaks = {}
    for item in impact_events:
        segment, _, path = item.partition("=")
        if not path:
            raise InputError(item, "--impact-events", "SEGMENT=EVENTS_JSON", item)
        value = files.read_json(path).get("peak_vertical_n")
        if value is None:
            raise InputError(path, "peak_vertical_n", "the impact test's peak vertical force [N]", "missing")
        peaks.setdefault(segment, []).append(float(value))
    return {segment: sum(values) / len(values) for segment, values in peaks.items()}


def fit_command(*, params, provenance, trials, touchdown, landing, grf, softtissue, impact_events, fit_trial, out,
                **options):
    """``python -m pipeline fit``: every output of the fit stage into ``out`` (a folder)."""
    if not trials:
        raise InputError(params, "trials", "at least one landing trial with a touchdown state", "none")
    if len(touchdown) != len(trials) or len(landing) != len(trials):
        raise InputError(params, "touchdown", "one touchdown state and one landing_kinematics.json per trial",
                         f"{len(touchdown)} and {len(landing)} for {len(trials)} trials")
    model = read_parameter_file(params)
    provenance_data = files.read_json(provenance) if provenance and Path(provenance).exists() else None
    grf_table = files.read_csv(grf)
    for column in ("trial", "time_from_touchdown_s", "vertical_n"):
        if column not in grf_table.columns:
            raise InputError(grf, column, "a column of landing_grf.csv", "missing")
    recorded, touchdown_angles = [], {}
    for name, touchdown_path, landing_path in zip(trials, touchdown, landing):
        try:
            trial, angles = _read_trial(name, touchdown_path, landing_path, grf_table, model)
        except InputError as error:
            raise (error if error.file not in ("<input>", "landing_grf.csv") else error.with_file(grf)) from None
        recorded.append(trial)
        touchdown_angles[name] = angles
    chosen = fit_trial or trials[0]
    try:
        result = fit_subject(model, trials=recorded, fit_trial=chosen, touchdown_angles_deg=touchdown_angles,
                             units=_units(provenance_data), options=_options(options), progress=_say)
    except InputError as error:
        raise (error if error.file != "<input>" else error.with_file(params)) from None
    measured = {Path(p).stem: files.read_json(p) for p in softtissue}
    table4, spectra, impact_warnings = impact_tests.table4(result["params"], measured,
                                                           peak_force_n=_peak_forces(impact_events))
    suspicion = bodymass.calibration_suspicion(
        ((provenance_data or {}).get("parameters", {}).get("body_mass_kg") or {}).get("source"))
    _write(Path(out), result, table4, spectra, impact_warnings + ([suspicion] if suspicion else []) +
           ([] if provenance_data else [f"{provenance}: no provenance, coupling start sources unknown"]),
           _coupling_start(model, provenance_data), chosen, trials)


def _log_timings(result) -> None:
    """Wall times go to the log, not into fit.json, so that a rebuild gives the same bytes."""
    stages = ", ".join(f"{s['stage']}{'' if s['round'] is None else s['round']} {s['seconds']:.1f} s"
                       for s in result["stages"])
    print(f"fit timings: {result['seconds']:.1f} s in all ({stages})", file=sys.stderr)


def _write(out: Path, result, table4, spectra, extra_warnings, coupling_start, chosen, trials) -> None:
    params = result["params"]
    files.write_yaml(out / "parameters.yaml", params.to_mapping(), header=HEADER)
    files.write_csv(out / "parameters.csv", result["parameters"])
    uncertainty = dict(result["uncertainty"])
    files.write_json(out / "uncertainty.json", uncertainty)
    warnings = list(result["warnings"]) + list(extra_warnings)
    files.write_json(out / "fit.json", {
        "fit_trial": chosen, "validation_trials": [t for t in trials if t != chosen],
        "time_shift_s": result["shifts"], "stop_reason": result["stop_reason"],
        "stages": [{k: v for k, v in stage.items() if k != "seconds"} for stage in result["stages"]],
        "metrics": result["metrics"], "seed_metrics": result["seed_metrics"], "coupling_start": coupling_start,
        "objective": _objective_text(result["staged"]), "warnings": warnings,
    })
    _log_timings(result)
    files.write_csv(out / "table2.csv", result["table2"])
    files.write_csv(out / "table4.csv", table4)
    for segment in impact_tests.SEGMENTS:     # header only where the subject has no such test (Table 4 says so)
        files.write_csv(out / f"softtissue_{segment}_model_spectrum.csv",
                        spectra.get(segment, impact_tests.EMPTY_SPECTRUM))
    files.write_csv(out / "table5.csv", result["table5"])
    files.write_csv(out / "sensitivity.csv", result["sensitivity"])
    files.write_json(out / "sensitivity.json", result["sensitivity_info"])
    for trial, variants in result["simulations"].items():
        for variant, simulation in variants.items():
            files.write_csv(out / "simulation" / f"{trial}_{variant}.csv", simulation.table)
    for line in warnings:
        print(f"warning: {line}", file=sys.stderr)


def _objective_text(staged) -> dict:
    final = staged.final
    return {"free": [p.address for p in final.free],
            "bounds": {p.address: [p.lower, p.upper] for p in final.free},   # from the fit.* bound factors
            "priors": [{"address": p.address, "centre": p.centre, "sd": p.sd} for p in staged.priors],
            "notes": "docs/fit.md: GRF windows and weights, GRF unit, angle tolerance, priors and bounds"}
