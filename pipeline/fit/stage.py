"""The fit stage for one subject, as one pure function: the seed's staged
identification on one landing trial, validation on the others (each from
its own touchdown state), uncertainty, the three variants (Table 5), the
Table 2 angles and the sensitivity. The adapter (pipeline/adapters/fit.py)
reads the files and writes what this returns.
"""
from __future__ import annotations

import math
import time
from dataclasses import dataclass, field, replace

import numpy as np
import pandas as pd

from model import parameter_value, simulate
from pipeline import settings
from pipeline.errors import InputError
from pipeline.fit import sensitivity as sens
from pipeline.fit.engine import fit
from pipeline.fit.loads import table5
from pipeline.fit.metrics import SEED_METRICS, grf_metrics
from pipeline.fit.problem import TrialData
from pipeline.fit.residuals import rate_weighting_text, segment_angles_deg, track_residuals, wrap_deg
from pipeline.fit.staged import StagedOptions, shift_only, staged_fit
from pipeline.fit.uncertainty import bootstrap

GRF_SPAN_S = 0.100          # the seed's first 100 ms
FIRST_FOOT_EARLY_S = 0.020  # two plates loaded within a sample: the first foot carries more over 0-20 ms


@dataclass(frozen=True)
class FitOptions:
    staged: StagedOptions = field(default_factory=StagedOptions)
    replicates: int = settings.FIT_BOOTSTRAP_REPLICATES
    seed: int = settings.FIT_RANDOM_SEED
    morris_trajectories: int = settings.FIT_MORRIS_TRAJECTORIES


def landing_trial(name: str, /, *, initial, time_s, grf_n, angles_deg, angle_time_s: float,
                  angle_track_deg=None, plate_grf_n=None) -> TrialData:
    """A recorded landing as the engine takes it; refuses a GRF that does not
    cover 0-100 ms (InputError naming the field, for the adapter to attribute).
    angle_track_deg: landing_kinematics.json's ``angles_track_deg``
    ({"time_from_touchdown_s": [...], segment: [...]}, None: no trajectories);
    plate_grf_n: each loaded plate's vertical force [N] at ``time_s`` ({plate: array},
    None: not recorded apart); kept only when exactly two plates took the load (a foot on each)."""
    time_s = np.asarray(time_s, dtype=float)
    grf_n = np.asarray(grf_n, dtype=float)
    after = time_s >= -1e-9
    if after.sum() < 3 or time_s[after][-1] < GRF_SPAN_S - 1e-6:
        covered = f"0-{time_s[after][-1]:.3f} s" if after.any() else "nothing after touchdown"
        raise InputError(None, f"trial {name}: vertical_n", "a recorded GRF covering 0-0.100 s after touchdown",
                         covered)
    interval = float(np.median(np.diff(time_s[after])))
    angles = {k: float(v) for k, v in (angles_deg or {}).items() if v is not None and math.isfinite(v)}
    track_time, track = np.zeros(0), {}
    if angle_track_deg:
        track_time = np.asarray(angle_track_deg.get("time_from_touchdown_s") or [], dtype=float)
        for segment, values in angle_track_deg.items():
            if segment == "time_from_touchdown_s":
                continue
            values = np.array([math.nan if v is None else v for v in values], dtype=float)
            if values.shape != track_time.shape:
                raise InputError(None, f"trial {name}: angles_track_deg.{segment}",
                                 f"{track_time.size} angles, one per time_from_touchdown_s", values.size)
            track[segment] = values
    plates = {}
    if plate_grf_n and len(plate_grf_n) == 2:
        for plate, values in plate_grf_n.items():
            values = np.asarray(values, dtype=float)
            if values.shape != time_s.shape:
                raise InputError(None, f"trial {name}: plate {plate} vertical force",
                                 f"{time_s.size} samples, one per time_from_touchdown_s", values.size)
            plates[str(plate)] = np.nan_to_num(values[after])
        plates = first_foot_first(time_s[after], plates)
    return TrialData(name, dict(initial), time_s[after], grf_n[after], angles, angle_time_s=float(angle_time_s),
                     sample_interval_s=interval, angle_track_time_s=track_time, angle_track_deg=track,
                     plate_grf_y_n=plates)


def first_foot_first(time_s, plates: dict, /, *, threshold_n: float = settings.CONTACT_THRESHOLD_N,
                     early_s: float = FIRST_FOOT_EARLY_S) -> dict:
    """The two plates ordered as a two-footed model's feet (model/library/two_feet.py): its first
    foot lands first and its second a gap later, so the first is the plate above ``threshold_n``
    [N] first; within one sample of each other, the plate carrying more over the first ``early_s``
    [s] (its impulse). The lumped model's feet have no side: this names which plate each stands for."""
    names = list(plates)
    time_s = np.asarray(time_s, dtype=float)
    interval = float(np.median(np.diff(time_s)))
    onset = {n: (time_s[np.argmax(plates[n] > threshold_n)] if (plates[n] > threshold_n).any() else np.inf)
             for n in names}
    early = time_s <= early_s + 1e-9
    impulse = {n: float(np.sum(plates[n][early])) for n in names}
    a, b = names
    if abs(onset[a] - onset[b]) > interval * 1.001:
        first = a if onset[a] < onset[b] else b
    else:
        first = a if impulse[a] >= impulse[b] else b
    return {first: plates[first], **{n: plates[n] for n in names if n != first}}


def plates_ordered_as(trial: TrialData, reference: TrialData) -> TrialData:
    """``trial`` with its plates in ``reference``'s order when both have the same two plates: a foot
    keeps its side from trial to trial, so the model's first foot stands for the plate that was first
    in the fitted landing, whoever lands first in another."""
    if len(trial.plate_grf_y_n) != 2 or set(trial.plate_grf_y_n) != set(reference.plate_grf_y_n):
        return trial
    return replace(trial, plate_grf_y_n={name: trial.plate_grf_y_n[name] for name in reference.plate_grf_y_n})


def _stage_rows(staged) -> list[dict]:
    rows = []
    for number, stage in enumerate(staged.rounds, start=1):
        for name in ("torque", "coupling"):
            if stage.get(name) is not None:
                rows.append(_stage_row(f"{name}", number, stage[name]))
    if staged.joint is not None:
        rows.append(_stage_row("joint", None, staged.joint))
    return rows


def _stage_row(name, number, result) -> dict:
    return {"stage": name, "round": number, "iterations": result.n_jacobians, "evaluations": result.n_evaluations,
            "cost_start": result.cost_start, "cost_end": result.cost, "seconds": result.seconds,
            "failures": result.failures, "message": result.message,
            "parameters": [p.address for p in result.free]}


def _parameter_table(params, staged, uncertainty, units) -> pd.DataFrame:
    """One row per fitted parameter; ``start`` is the subject model's (a-priori) value."""
    final = staged.final
    not_identifiable = {entry["address"] for entry in uncertainty["not_identifiable"]}
    rows = []
    for p in final.free:
        rows.append({"address": p.address, "unit": "s" if p.is_time_shift else units.get(p.address, ""),
                     "start": 0.0 if p.is_time_shift else float(parameter_value(params, p.address)),
                     "fitted": final.values[p.address],
                     "lower": p.lower, "upper": p.upper, "scale": p.scale,
                     "sd": uncertainty["sd"][p.address], "relative_sd": uncertainty["relative_sd"][p.address],
                     "identifiable": p.address not in not_identifiable,
                     "at_bound": p.address in uncertainty["at_bound"], "stage": p.stage,
                     "tied": " ".join(p.tied + tuple(f"-{a}" for a in p.opposed))})
    return pd.DataFrame(rows)


def _table2(trial, params, table, shift_s, touchdown_deg) -> list[dict]:
    at_touchdown = segment_angles_deg(table, params, 0.0)
    later = segment_angles_deg(table, params, trial.angle_time_s + shift_s)
    rows = []
    for segment in sorted({segment for segment, _ in at_touchdown}):
        rows.append({"trial": trial.name, "segment": segment,       # every angle wrapped to (-180, 180]
                     "measured_touchdown_deg": float(wrap_deg(touchdown_deg.get(segment, math.nan))),
                     "model_touchdown_deg": at_touchdown.get((segment, "bone"), math.nan),
                     "measured_40ms_deg": float(wrap_deg(trial.angles_deg.get(segment, math.nan))),
                     "model_bone_40ms_deg": later.get((segment, "bone"), math.nan),
                     "model_soft_40ms_deg": later.get((segment, "soft"), math.nan)})
    return rows


def track_rms_deg(table, params, trial, *, shift_s: float, end_s: float) -> dict:
    """segment -> RMS of model - measured bone angle [deg] over the trial's trajectory samples 0-end_s."""
    values, labels = track_residuals(table, params, trial, shift_s=shift_s, tolerance_deg=1.0, end_s=end_s)
    out = {}
    for segment in sorted({seg for seg, _ in labels}):
        rows = np.array([seg == segment for seg, _ in labels])
        out[segment] = float(np.sqrt(np.sum(values[rows] ** 2)))      # the residuals carry 1 / sqrt(n)
    return out


def fit_subject(params, /, *, trials, fit_trial: str, touchdown_angles_deg=None, units=None,
                options: FitOptions = FitOptions(), progress=None) -> dict:
    """Everything the fit stage writes, as data (see docs/data.md, "fit/").

    params: the subject model (ModelParameters); trials: TrialData of every
    landing (each with its own touchdown state); fit_trial: the one fitted;
    touchdown_angles_deg: trial -> measured segment angles at touchdown [deg]
    (Table 2); units: address -> unit text (the subject model's provenance).
    """
    say = progress or (lambda line: None)
    started = time.perf_counter()
    by_name = {t.name: t for t in trials}
    if fit_trial not in by_name:
        raise InputError(None, "fit_trial", f"one of the landing trials ({', '.join(by_name)})", fit_trial)
    warnings = []
    for trial in trials:
        first = trial.initial.get("first_contact")
        first = [first] if isinstance(first, str) else list(first or [])
        if "heel" not in first:
            warnings.append(f"trial {trial.name}: first contact {', '.join(first) or 'unknown'}, not heel-first as "
                            "the seed's landings: fitted anyway (the seed's passive heel-pad phase may not apply)")
        weighting = rate_weighting_text(options.staged.grf_windows, sample_interval_s=trial.sample_interval_s)
        if weighting:
            warnings.append(f"trial {trial.name}: {weighting}")
    fitted_trial = by_name[fit_trial]
    say(f"fitting trial {fit_trial}; validating on {', '.join(n for n in by_name if n != fit_trial) or 'none'}")
    staged = staged_fit(params, fit_trial=fitted_trial, options=options.staged, progress=say)
    warnings += staged.warnings
    fitted = staged.params
    say(f"uncertainty: {options.replicates} bootstrap replicates")
    uncertainty = bootstrap(staged.final, priors=staged.priors, replicates=options.replicates, seed=options.seed)
    shifts = {fit_trial: float(staged.final.values.get(f"time_shift_s.{fit_trial}", 0.0))}
    simulations, metrics, table2_rows = {}, {}, []
    for trial in trials:
        if trial.name not in shifts:
            shifts[trial.name] = shift_only(fitted, trial, grf_windows=options.staged.grf_windows,
                                            grf_unit_fraction=options.staged.grf_unit_fraction)
        own = fitted.with_initial(trial.initial)
        simulations[trial.name] = {variant: simulate(own, variant=variant, duration_s=GRF_SPAN_S + 0.005,
                                                     output_rate_hz=1.0 / trial.sample_interval_s)
                                   for variant in own.variants}
        for variant, result in simulations[trial.name].items():
            if not result.ok:
                warnings.append(f"trial {trial.name}, {variant}: " + "; ".join(result.flags))
        fine = simulate(own, duration_s=GRF_SPAN_S + 0.005, output_rate_hz=4.0 / trial.sample_interval_s).table
        metrics[trial.name] = grf_metrics(fine["time_from_touchdown_s"], fine["grf_y_n"], trial.time_s,
                                          trial.grf_y_n, shift_s=shifts[trial.name])
        if trial.angle_track_deg:
            metrics[trial.name]["angle_track_rms_deg"] = track_rms_deg(fine, own, trial, shift_s=shifts[trial.name],
                                                                       end_s=GRF_SPAN_S)
        table2_rows += _table2(trial, own, fine, shifts[trial.name], (touchdown_angles_deg or {}).get(trial.name, {}))
    say("sensitivity: one at a time and Morris")
    own = fitted.with_initial(fitted_trial.initial)
    items = sens.sensitivity_items(own, staged.final.free)
    base, oat = sens.one_at_a_time(own, items)
    morris = sens.morris(own, items, base=base, trajectories=options.morris_trajectories, seed=options.seed)
    sensitivity = sens.ranked(oat, morris)
    finding = sens.late_peak_finding(sensitivity)
    if not fitted_trial.angles_deg:
        warnings.append(f"trial {fit_trial}: no segment angles at 40 ms: torque generators kept a priori")
    seconds = time.perf_counter() - started
    say(f"fit stage done in {seconds:.1f} s")
    return {
        "params": fitted, "staged": staged, "uncertainty": uncertainty, "shifts": shifts,
        "simulations": simulations, "metrics": metrics, "table2": pd.DataFrame(table2_rows),
        "table5": table5(simulations[fit_trial]), "sensitivity": sensitivity,
        "sensitivity_info": {
            "baseline_peak_grf_n": float(base[0]), "baseline_grf_80ms_n": float(base[1]),
            "late_window_s": list(sens.LATE_WINDOW_S), "step_fraction": sens.STEP_FRACTION,
            "morris": {"levels": sens.MORRIS_LEVELS, "trajectories": options.morris_trajectories,
                       "seed": options.seed, "runs": options.morris_trajectories * (len(items) + 1)},
            "method": sens.__doc__.strip(), "late_peak": finding,
            "ranking_changes": sens.ranking_changes(sensitivity),
            "trial": fit_trial, "variant": "wobbling"},
        "parameters": _parameter_table(staged.start or params, staged, uncertainty, units or {}),
        "stages": _stage_rows(staged), "stop_reason": staged.stop_reason, "warnings": warnings,
        "seconds": seconds, "seed_metrics": SEED_METRICS,
    }
