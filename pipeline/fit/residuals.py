"""Residuals of one simulated trial against its recording, by channel.

``grf``: the vertical GRF in the objective's windows, (model - recorded) /
(unit fraction x recorded peak), times weight / sqrt(samples in the window)
(dimensionless), the windows first weighted by what the trial's force rate
resolves of the impact (:func:`rate_weighted_windows`);
``angles``: bone and soft-tissue segment angles at the trial's angle time,
(model - measured) / tolerance, wrapped to (-180, 180] deg first;
``track``: the bone segment angles' trajectories after touchdown (the
recorded marker samples up to the objective's track end), the same
difference / tolerance / sqrt(samples of the segment);
``plates``: with a two-footed model (model/library/two_feet.py) and a trial
whose feet landed on plates of their own, each foot's vertical GRF against
its plate's, in the GRF windows and units, divided by sqrt(2 x samples) so
that both feet missed by 1 % of the peak cost what the summed GRF missed by
1 % does, times the objective's plate weight.

The model's clock starts at the true contact, ``shift`` [s] before the
recorded touchdown: recorded time t is model time t + shift.

A simulation that failed (NaN rows after an integration failure) gives
PENALTY in every residual it cannot supply: a large but finite value, so the
optimiser steps away instead of crashing.
"""
from __future__ import annotations

import numpy as np

from model.library import two_feet
from model.results_table import ground_force_sums
from pipeline.forces import IMPACT_SPAN_S, PEAK_SHORTFALL_LIMIT, rate_resolution

PENALTY = 100.0     # 100 units (100 % of the peak GRF at the default 1 % unit; 100 angle tolerances) per residual


def fit_columns(result) -> dict:
    """The columns of a simulation table the residuals read (time_from_touchdown_s,
    grf_y_n, angle_<body>_rad), without building the whole table (about 20 times
    cheaper: benchmarks/fit_speed.py --profile); rows after a failure are NaN."""
    columns = {"time_from_touchdown_s": result.time_from_touchdown_s, "grf_y_n": ground_force_sums(result)[1]}
    for body in result.params.bodies:
        columns[f"angle_{body}_rad"] = result.angle(body)
    feet = foot_forces(result)
    if feet is not None:
        columns["foot_grf_y_n"] = feet
    invalid = ~np.all(np.isfinite(result.states), axis=1)
    if invalid.any():
        columns = {k: (v if k == "time_from_touchdown_s" else np.where(invalid, np.nan, v)) for k, v in columns.items()}
    return columns


def foot_forces(result) -> np.ndarray | None:
    """The first and the second foot's vertical GRF [N] (2, samples) of a two-footed model (the
    contacts' own forces: a plate-dynamics observer's recorded force is the sum's only), else None."""
    contacts = [c for c in result.packed.components if c.ground_force is not None]
    first, second = two_feet.feet([c.label for c in contacts])
    if not second:
        return None
    names, outputs = result.packed.output_names, result.component_outputs
    force = {c.label: outputs[:, names.index(c.ground_force[1])] for c in contacts}
    return np.array([np.sum([force[label] for label in labels], axis=0) for labels in (first, second)])


def wrap_deg(angle):
    """Angles [deg] wrapped to (-180, 180] (docs/model-parameters.md)."""
    wrapped = (np.asarray(angle, dtype=float) + 180.0) % 360.0 - 180.0
    return np.where(wrapped == -180.0, 180.0, wrapped)


def rate_weighted_windows(windows, /, *, sample_interval_s: float) -> tuple:
    """The GRF windows ((start_s, end_s, weight), ...) weighted by what a force
    sampled every ``sample_interval_s`` [s] resolves of the impact.

    A rate that resolves the impact (:func:`pipeline.forces.rate_resolution`)
    leaves the windows as they are. Otherwise the samples of the impact itself,
    from touchdown to IMPACT_SPAN_S plus half a sample (touchdown is known only
    to a sample; the half keeps a sample off the boundary), are split off every
    window that holds them, with their weight times limit / shortfall: a window
    whose sampled peak can be ``shortfall`` low (all of it at 100 Hz) counts as
    much as one off by the accepted limit, not as a resolved peak. Each part
    keeps its share sqrt(duration fraction) of the window's weight, so splitting
    alone does not change the cost (the residuals divide by sqrt(samples)).
    """
    check = rate_resolution(1.0 / sample_interval_s)
    if check["resolves_impact"]:
        return tuple(windows)
    factor = PEAK_SHORTFALL_LIMIT / check["peak_shortfall_max"]
    split = IMPACT_SPAN_S + sample_interval_s / 2.0
    out = []
    for start, end, weight in windows:
        span = end - start
        if span <= 0 or start >= split:
            out.append((start, end, weight))
            continue
        cut = min(end, split)
        out.append((start, cut, weight * factor * np.sqrt((cut - start) / span)))
        if end > split:
            out.append((cut, end, weight * np.sqrt((end - cut) / span)))
    return tuple(out)


def rate_sample_weights(time_s, /, *, sample_interval_s: float) -> np.ndarray:
    """Per-sample weights of a GRF record at ``time_s`` [s from touchdown]: the
    factor :func:`rate_weighted_windows` gives the impact's samples (touchdown to
    IMPACT_SPAN_S plus half a sample) at a rate that cannot resolve the impact,
    1 elsewhere and at every rate that resolves it. For scores computed sample
    by sample (the diagnosis's held-out error and BIC): a weight w is the plate
    noise read as noise / w, the impact's timing uncertainty added to it."""
    time_s = np.asarray(time_s, dtype=float)
    check = rate_resolution(1.0 / sample_interval_s)
    if check["resolves_impact"]:
        return np.ones_like(time_s)
    factor = PEAK_SHORTFALL_LIMIT / check["peak_shortfall_max"]
    split = IMPACT_SPAN_S + sample_interval_s / 2.0
    return np.where((time_s >= -1e-9) & (time_s < split), factor, 1.0)


def rate_weighting_text(windows, /, *, sample_interval_s: float) -> str | None:
    """One sentence on how :func:`rate_weighted_windows` weighs a trial's
    windows (None when the rate resolves the impact and nothing changes)."""
    weighted = rate_weighted_windows(windows, sample_interval_s=sample_interval_s)
    if weighted == tuple(windows):
        return None
    parts = ", ".join(f"{1e3 * a:g}-{1e3 * b:g} ms x{w:.3g}" for a, b, w in weighted)
    return (f"force sampled every {1e3 * sample_interval_s:.3g} ms does not resolve the impact: its samples "
            f"(0-{1e3 * (IMPACT_SPAN_S + sample_interval_s / 2):g} ms) weighed by what the rate resolves "
            f"(GRF windows {parts})")


def _windowed(model_t, pairs, trial, *, shift_s: float, windows, unit: float) -> np.ndarray:
    """(model - recorded) / unit for each (model series, recorded series) pair, window by window,
    times the window's weight / sqrt(pairs x samples in the window); PENALTY where not finite."""
    parts = []
    for start, end, weight in windows:
        inside = (trial.time_s >= start - 1e-9) & (trial.time_s <= end + 1e-9)
        n = int(inside.sum())
        if n == 0:
            continue
        for model, recorded in pairs:
            error = (np.interp(trial.time_s[inside] + shift_s, model_t, model) - recorded[inside]) / unit
            parts.append(np.where(np.isfinite(error), error * weight / np.sqrt(len(pairs) * n), PENALTY))
    return np.concatenate(parts) if parts else np.zeros(0)


def grf_residuals(table, trial, *, shift_s: float, windows, unit_fraction: float = 0.01) -> np.ndarray:
    return _windowed(np.asarray(table["time_from_touchdown_s"]), [(np.asarray(table["grf_y_n"]), trial.grf_y_n)],
                     trial, shift_s=shift_s, windows=windows, unit=trial.peak_grf_n * unit_fraction)


def plate_residuals(table, trial, *, shift_s: float, windows, unit_fraction: float = 0.01,
                    weight: float = 1.0) -> np.ndarray:
    """Each foot's vertical GRF against its own plate's (the trial's plates in the feet's order,
    pipeline.fit.stage.first_foot_first), window by window as :func:`grf_residuals`; empty when
    the model has one foot or the trial lacks two plates."""
    feet = table.get("foot_grf_y_n") if hasattr(table, "get") else None
    if feet is None or len(trial.plate_grf_y_n) != 2:
        return np.zeros(0)
    return _windowed(np.asarray(table["time_from_touchdown_s"]), list(zip(feet, trial.plate_grf_y_n.values())),
                     trial, shift_s=shift_s, windows=windows, unit=trial.peak_grf_n * unit_fraction / weight)


def segment_angles_deg(table, params, at_s: float) -> dict:
    """Model angles [deg] at model time ``at_s``: {(segment, "bone"|"soft"): angle}.

    A skeleton body carries its ``segment``; its soft tissue
    (``BodyPlan.soft_tissue_of``, the heaviest rider) is that segment's soft
    tissue. Other riders on the same bone (viscera, arms) are no recorded
    segment's: their angles are not measured, and taking one for the soft
    tissue would hold it to the segment's measured angle."""
    model_t = np.asarray(table["time_from_touchdown_s"])
    out = {}
    for name, body in params.bodies.items():
        bone = params.bodies.get(getattr(body, "rides_on", None) or "")
        segment = getattr(bone if bone is not None else body, "segment", None)
        if segment is None or (bone is not None and params.plan.soft_tissue_of(body.rides_on) != name):
            continue
        kind = "soft" if bone is not None else "bone"
        value = np.interp(at_s, model_t, np.asarray(table[f"angle_{name}_rad"]))
        out[(segment, kind)] = float(wrap_deg(np.degrees(value)))
    return out


def angle_residuals(table, params, trial, *, shift_s: float, tolerance_deg: float):
    """Residual array and the (segment, kind) labels, in a fixed order."""
    model = segment_angles_deg(table, params, trial.angle_time_s + shift_s)
    labels = sorted(key for key in model if key[0] in trial.angles_deg)
    values = np.array([wrap_deg(model[key] - trial.angles_deg[key[0]]) / tolerance_deg for key in labels])
    return np.where(np.isfinite(values), values, PENALTY), labels


def track_residuals(table, params, trial, *, shift_s: float, tolerance_deg: float, end_s: float):
    """Residual array of the bone angles' trajectories and the (segment, time_s) labels, in a fixed order."""
    model_t = np.asarray(table["time_from_touchdown_s"])
    times = np.asarray(trial.angle_track_time_s, dtype=float)
    inside = (times >= -1e-9) & (times <= end_s + 1e-9)
    bodies = {body.segment: name for name, body in params.bodies.items()
              if getattr(body, "rides_on", None) is None and getattr(body, "segment", None) is not None}
    parts, labels = [], []
    for segment in sorted(s for s in trial.angle_track_deg if s in bodies):
        measured = np.asarray(trial.angle_track_deg[segment], dtype=float)
        use = inside & np.isfinite(measured)
        n = int(use.sum())
        if n == 0:
            continue
        model = np.degrees(np.interp(times[use] + shift_s, model_t, np.asarray(table[f"angle_{bodies[segment]}_rad"])))
        error = wrap_deg(model - measured[use]) / tolerance_deg / np.sqrt(n)
        parts.append(np.where(np.isfinite(error), error, PENALTY))
        labels += [(segment, float(t)) for t in times[use]]
    return (np.concatenate(parts) if parts else np.zeros(0)), labels


def trial_residuals(table, params, trial, *, shift_s: float, objective) -> dict:
    """{"grf", "angles", "plates", "track": array} (a channel absent from the objective or the trial is empty)."""
    windows = rate_weighted_windows(objective.grf_windows, sample_interval_s=trial.sample_interval_s)
    out = {"grf": grf_residuals(table, trial, shift_s=shift_s, windows=windows,
                                unit_fraction=objective.grf_unit_fraction)}
    if objective.angle_tolerance_deg is not None:
        out["angles"], _ = angle_residuals(table, params, trial, shift_s=shift_s,
                                           tolerance_deg=objective.angle_tolerance_deg)
    else:
        out["angles"] = np.zeros(0)
    out["plates"] = np.zeros(0)
    if objective.plate_weight is not None:
        out["plates"] = plate_residuals(table, trial, shift_s=shift_s, windows=windows,
                                        unit_fraction=objective.grf_unit_fraction, weight=objective.plate_weight)
    out["track"] = np.zeros(0)
    if objective.angle_track_tolerance_deg is not None:
        out["track"], _ = track_residuals(table, params, trial, shift_s=shift_s,
                                          tolerance_deg=objective.angle_track_tolerance_deg,
                                          end_s=objective.angle_track_end_s)
    return out
