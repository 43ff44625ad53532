"""Refit a candidate (the base plus one extension, or two) with the fit
stage's engine and score it out of sample.

The refit frees the base fit's own parameters (the fit stage's torque,
coupling and pad parameters with their bounds and priors, and the fit
trials' time shifts) together with the extension's (pipeline/diagnosis/
candidates.py), starting from the fitted base with the extension at the
score test's linearised size. Rider masses are outer parameters (a small
grid, the lowest training cost kept).

Out of sample: every held-out trial gets its own time shift alone (the model
fixed, as the fit stage validates), then the vertical GRF error over the
diagnosis span (0-200 ms by default; % of that trial's recorded peak; also
0-15, 0-40, 0-100, 40-100 ms and the peak error). The information criterion
is BIC on the fit trials' vertical GRF samples over the span with the noise known (the plate noise, section 3 of
docs/diagnosis.md): chi2 = RSS / sigma^2, BIC = chi2 + k ln n, k the number
of parameters the extension adds. The span's RMS and the BIC weigh the
impact's samples by what the force rate resolves
(:func:`pipeline.fit.residuals.rate_sample_weights`; all 1 at rates that
resolve the impact).
"""
from __future__ import annotations

import math
from dataclasses import replace

import numpy as np

from model import parse_parameters, simulate
from model.library import ENTRIES
from pipeline.diagnosis.candidates import clip_start, free_parameters, outer_grid, read_back, with_twins
from pipeline.fit.engine import fit
from pipeline.fit.metrics import grf_metrics
from pipeline.fit.problem import Objective, time_shift_parameters
from pipeline.fit.residuals import fit_columns, grf_residuals, rate_sample_weights
from pipeline.fit.staged import shift_only

# residual evaluations of a candidate's refit (the fit stage allows 40 per stage; the refit starts at
# the fitted base, so fewer suffice: docs/diagnosis.md, speed)
REFIT_EVALUATIONS = 20


def grf_errors_n(params, trial, *, shift_s: float, rate_hz: float, span_s: float) -> tuple:
    """(time_s, recorded - model [N]) over 0-span_s at the recorded samples, through the fit
    engine's own residual function (one window, weight sqrt(n), unit 1 N)."""
    result = simulate(params.with_initial(trial.initial), duration_s=span_s + 2 * trial.sample_interval_s,
                      output_rate_hz=rate_hz)
    columns = fit_columns(result)
    inside = (trial.time_s >= -1e-9) & (trial.time_s <= span_s + 1e-9)
    n = int(inside.sum())
    error = grf_residuals(columns, trial, shift_s=shift_s, windows=((0.0, span_s, math.sqrt(n)),),
                          unit_fraction=1.0 / trial.peak_grf_n)
    return trial.time_s[inside], -error


def held_out_metrics(params, trials, *, objective: Objective, rate_hz: float, shifts: dict | None = None) -> dict:
    """trial -> {shift_s, rms_error_percent {0-15, 0-40, 0-100 (grf_metrics), 40-100, "span" (0 to
    the objective's end)}, peak_grf_error_percent, time_s, residual_n} for each held-out trial (its
    own time shift, the model fixed). ``shifts``: trial -> the shift already fitted with the model
    (a fit trial's, for its in-sample metrics with one landing), used instead of a new one."""
    span = objective.end_s
    out = {}
    for trial in trials:
        shift = (shifts[trial.name] if shifts is not None and trial.name in shifts else
                 shift_only(params, trial, grf_windows=objective.grf_windows,
                            grf_unit_fraction=objective.grf_unit_fraction, variant=objective.variant))
        fine = simulate(params.with_initial(trial.initial), duration_s=span + 0.005, output_rate_hz=rate_hz)
        metrics = grf_metrics(fine.time_from_touchdown_s, fit_columns(fine)["grf_y_n"], trial.time_s,
                              trial.grf_y_n, shift_s=shift)
        time, residual = grf_errors_n(params, trial, shift_s=shift, rate_hz=rate_hz, span_s=span)

        # the span's score weighs the impact's samples by what the force rate resolves (1 at a rate
        # that resolves it): the held-out structure is judged as the fit weighs the record
        weight = rate_sample_weights(time, sample_interval_s=trial.sample_interval_s)

        def rms(mask, w=1.0):
            return 100.0 * float(np.sqrt(np.mean((w * residual)[mask] ** 2))) / trial.peak_grf_n
        metrics["rms_error_percent"]["40-100"] = rms((time >= 0.040 - 1e-9) & (time <= 0.100 + 1e-9))
        metrics["rms_error_percent"]["span"] = rms(time >= -1e-9, weight)
        out[trial.name] = {"shift_s": shift, "rms_error_percent": metrics["rms_error_percent"],
                           "peak_grf_error_percent": metrics["peak_grf_error_percent"],
                           "time_s": time, "residual_n": residual}
    return out


def plate_rms_percent(params, trial, *, shift_s: float, rate_hz: float, span_s: float) -> dict | None:
    """{plate: RMS error [% of the summed peak] of its foot's vertical GRF over 0-span_s} for a trial
    with a foot on each of two plates (pipeline.fit.residuals.plate_residuals' pairing): a two-footed
    model's own feet, a one-footed model's lumped force shared half and half (what the lumped
    model says of each foot); None without two plates."""
    if len(trial.plate_grf_y_n) != 2:
        return None
    result = simulate(params.with_initial(trial.initial), duration_s=span_s + 0.005, output_rate_hz=rate_hz)
    columns = fit_columns(result)
    feet = columns.get("foot_grf_y_n")
    if feet is None:
        feet = np.array([0.5 * columns["grf_y_n"]] * 2)
    inside = (trial.time_s >= -1e-9) & (trial.time_s <= span_s + 1e-9)
    out = {}
    for foot, (plate, recorded) in zip(feet, trial.plate_grf_y_n.items()):
        error = np.interp(trial.time_s[inside] + shift_s, columns["time_from_touchdown_s"], foot) - recorded[inside]
        out[plate] = 100.0 * float(np.sqrt(np.mean(error ** 2))) / trial.peak_grf_n
    return out


def bic(params, trials, *, shifts: dict, noise_n: float, rate_hz: float, added: int, span_s: float) -> dict:
    """{"chi2", "n", "k_added", "bic"} on the fit trials' vertical GRF over 0-span_s."""
    rss, n = 0.0, 0
    for trial in trials:
        time, error = grf_errors_n(params, trial, shift_s=shifts.get(trial.name, 0.0), rate_hz=rate_hz,
                                   span_s=span_s)
        error = error * rate_sample_weights(time, sample_interval_s=trial.sample_interval_s)   # noise / weight
        rss += float(error @ error)
        n += error.size
    chi2 = rss / noise_n ** 2
    return {"chi2": chi2, "n": n, "k_added": added, "bic": chi2 + added * math.log(n)}


def contact_reach(params, trials, *, span_s: float, rate_hz: float) -> dict:
    """contact label -> its largest compression [m] over ``trials`` (each from its own touchdown
    state, 0 to span_s): how far below the ground each pad goes in ``params``."""
    out = {}
    for trial in trials:
        table = simulate(params.with_initial(trial.initial), duration_s=span_s, output_rate_hz=rate_hz).table
        for c in params.components:
            if c.type_name == "contact":
                depth = float(np.nanmax(table[f"contact_{c.label}_penetration_m"]))
                out[c.label] = max(out.get(c.label, 0.0), depth)
    return out


def mean_rms(metrics: dict, window: str = "span") -> float:
    return float(np.mean([m["rms_error_percent"][window] for m in metrics.values()]))


def refit(base, names, /, *, probes: dict, base_free, priors, fit_trials, held_out, objective: Objective,
          rate_hz: float, noise_n: float, shifts: dict | None = None,
          max_evaluations: int = REFIT_EVALUATIONS, progress=None) -> dict:
    """The base (fitted ModelParameters) plus the extensions ``names`` refitted and scored.

    probes: name -> the probe record (values of the best shape, size_factor); base_free,
    priors: the fit stage's FreeParameters and Priors (without time shifts); shifts: the base's
    fitted time shifts (trial name -> s), where the refit starts them; progress: a callable
    taking one line per start and per iteration of the engine (None: silent)."""
    mapping = base.to_mapping()
    starts = {}
    for name in names:
        extension, record = ENTRIES[name], probes[name]
        values = dict(record["values"])
        size = next(p for p in extension.parameters if p.name == extension.size)
        estimate = values[size.name] * max(record["size_factor"], 0.2)
        values[size.name] = min(max(estimate, 1e-3 * size.high), 0.9 * size.high)
        starts[name] = values
    grids = [outer_grid(name, starts[name][ENTRIES[name].size], ENTRIES[name]) for name in names]
    reach = contact_reach(base, fit_trials, span_s=objective.end_s, rate_hz=rate_hz) if "two_feet" in names else None
    best = None
    combos = list(_product(grids))
    title = " + ".join(names)
    for number, combo in enumerate(combos, start=1):
        where = f"refit {title}, start {number} of {len(combos)}"
        say = None if progress is None else (lambda line, where=where: progress(f"{where}: {line}"))
        if say is not None:
            outer = ", ".join(f"{key} {value:.3g}" for part in combo for key, value in part.items())
            say(f"at most {max_evaluations} evaluations" + (f" ({outer})" if outer else ""))
        extended = mapping
        for name, outer in zip(names, combo):
            extended = ENTRIES[name].apply(extended, **{**starts[name], **outer})
        params = parse_parameters(extended)
        added = [p for name in names for p in free_parameters(name, params, reach=reach)]
        start = clip_start(added, params)
        added = [replace(p, start=start[p.address]) for p in added]
        free = with_twins(base_free, params) + added + time_shift_parameters(fit_trials, starts=shifts)
        result = fit(params, free=free, trials=fit_trials,
                     objective=replace(objective, priors=tuple(priors)),
                     max_evaluations=max_evaluations, progress=say)
        if best is None or result.cost < best[0].cost:
            best = (result, combo, len(added) + sum(len(o) for o in combo))
    result, combo, k = best
    shifts = {t.name: float(result.values.get(f"time_shift_s.{t.name}", 0.0)) for t in fit_trials}
    return {"names": list(names), "params": result.params, "fit": result,
            "values": {name: read_back(name, result.params) for name in names},
            "shifts": shifts, "training_cost": result.cost, "k_added": k,
            "held_out": held_out_metrics(result.params, held_out, objective=objective, rate_hz=rate_hz),
            "bic": bic(result.params, fit_trials, shifts=shifts, noise_n=noise_n, rate_hz=rate_hz, added=k,
                       span_s=objective.end_s)}


def _product(grids):
    import itertools
    return itertools.product(*grids)
