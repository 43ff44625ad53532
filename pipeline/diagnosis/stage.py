"""The diagnosis of one subject, as pure functions (data in, data out): the
workflow runs them as separate jobs (rank, one refit per slot, the pair,
conclude), the benchmark and tests call ``diagnose`` which runs them all.

    context = prepare(apriori, fitted, trials, fit_trials=["drop01"])
    ranking = rank(context)                              # locate, noise, probe: JSON-able
    singles = [refit_slot(context, ranking, slot=k) for k in range(TOP_K)]
    pair = pair_slot(context, ranking, singles, thresholds=...)
    diagnosis = conclude(ranking, singles, pair, thresholds=...)

apriori: the subject model (its values are the fit stage's starting values,
bounds and prior centres); fitted: the fit stage's parameters; trials: every
landing (pipeline.fit TrialData), those in ``fit_trials`` are fitted, the
others held out. With no landing held out (a subject with one landing) the
residual is still located and probed on the fit trial, no candidate is refitted
and the verdict is ``insufficient_data``: a candidate is accepted only by its
out-of-sample improvement, which one landing cannot measure.
"""
from __future__ import annotations

from dataclasses import dataclass, replace

import math

import numpy as np

from model import simulate
from model.parameters import parse_parameters
from model.library import ENTRIES, candidates
from pipeline.diagnosis import decide as decision
from pipeline.diagnosis.candidates import parameter_intervals
from pipeline.diagnosis.features import state_features
from pipeline.diagnosis.generic import generic_gain
from pipeline.diagnosis.finding import (bounds_sentence, finding, insufficient_finding, options_sentence,
                                        widened_sentence, with_caution)
from pipeline.diagnosis.locate import ljung_box, locate
from pipeline.diagnosis.noise import noise_estimates
from pipeline.diagnosis.probe import probe
from pipeline.diagnosis.select import bic, grf_errors_n, held_out_metrics, mean_rms, plate_rms_percent, refit
from pipeline.errors import InputError
from pipeline.fit.engine import OUTPUT_OVERSAMPLING, fit
from pipeline.fit.problem import LOG, Objective, time_shift_parameters
from pipeline.fit.stage import plates_ordered_as
from pipeline.fit.staged import (StagedOptions, coupling_parameters, fits_activation, heel_first, own_pads,
                                 shift_only, torque_parameters, track_fields)
from pipeline.fit.uncertainty import bootstrap

# Refits: the three best-scoring extensions (docs/diagnosis.md: on the calibration suite the true
# extension ranked first or second by the score test; a third slot is margin) and one pair slot.
TOP_K = 3
# The span analysed: 0-200 ms. The seed fits and reports 0-100 ms, but a slow wobbling mass (viscera
# at 5-6 Hz: a half period of 80-100 ms) shows mostly after 100 ms; the base is refitted over the
# span first, so the base and every candidate are judged on the same window.
SPAN_S = 0.200
# Why a slot is not refitted with one landing: an in-sample improvement is what any added freedom
# gives, so a refit could only be judged on a landing it was not fitted to.
NO_HELD_OUT = "no held-out trial: a candidate cannot be tested out of sample with one landing"
# A base parameter at a bound of its a-priori range is refitted once with that range widened: a
# log-scale range start /f .. start x f becomes start /f^2 .. start x f^2 (the heel pad's x/3 becomes
# x/9, a coupling's x/10 becomes x/100), a linear one (the initial torques, +-600 N m) is stretched
# WIDEN_LINEAR times about its middle (+-1500 N m: about the largest lumped two-leg joint moment of a
# landing, 9 N m/kg per leg for an 82 kg subject; ESTIMATE). Wider still is no longer a prior.
WIDEN_LINEAR = 2.5
INSUFFICIENT_REASON = ("one landing: no trial is held out, so no candidate can be tested out of sample (the verdict "
                       "rests on held-out errors); the residual is located and the score test ranked on the fitted "
                       "landing only")


@dataclass
class Context:
    apriori: object
    base: object                # the fitted base ModelParameters
    fit_trials: list
    held_out: list
    objective: Objective
    free: list                  # the fit stage's FreeParameters (no time shifts)
    priors: list
    base_fit: object            # FitResult at the fitted base: residuals and Jacobian
    shifts: dict
    rate_hz: float
    quiet_n: object = None


def span_windows(grf_windows, span_s: float) -> tuple:
    """The fit stage's GRF windows (start_s, end_s, weight) over the diagnosis span: the last one
    stretched to end at ``span_s``, any past it cut there (the fit's defaults, 0-50 ms weighted 2 and
    50-100 ms weighted 1, become 0-50 ms and 50-200 ms)."""
    inside = [(start, min(end, span_s), weight) for start, end, weight in grf_windows if start < span_s]
    if not inside:
        raise InputError(None, "fit.grf_windows", f"a window starting before the diagnosis span ends ({span_s:g} s)",
                         [list(w) for w in grf_windows])
    last = max(range(len(inside)), key=lambda i: inside[i][1])
    inside[last] = (inside[last][0], span_s, inside[last][2])
    return tuple(tuple(float(v) for v in w) for w in inside)


def prepare(apriori, fitted, trials, /, *, fit_trials, quiet_n=None, options: StagedOptions = StagedOptions(),
            span_s: float = SPAN_S, max_evaluations: int = 40, progress=None) -> Context:
    """The base refitted over the diagnosis span from the fit stage's parameters (the fit stage's
    free parameters, bounds and priors, the fit trials' time shifts; one engine call): its
    residuals and Jacobian; the trial split (no held-out trial is accepted: one landing is still
    located and probed, and ``conclude`` says why it cannot be tested). ``progress``: a callable
    taking one line per engine iteration (None: silent)."""
    trials = list(trials)
    chosen = [t for t in trials if t.name in set(fit_trials)]
    if not chosen:
        raise InputError(None, "fit_trials", f"one of the landing trials ({', '.join(t.name for t in trials)})",
                         list(fit_trials))
    # feet on plates of their own keep their sides: the first fitted landing's first foot in every trial
    trials = [plates_ordered_as(t, chosen[0]) for t in trials]
    chosen = [t for t in trials if t.name in set(fit_trials)]
    held_out = [t for t in trials if t.name not in set(fit_trials)]
    torque_free, torque_priors = torque_parameters(apriori, options, activation=fits_activation(chosen, options))
    coupling_free, coupling_priors = coupling_parameters(apriori, [], options, own_pads=own_pads(chosen, options))
    free, priors = torque_free + coupling_free, torque_priors + coupling_priors
    has_angles = all(t.angles_deg for t in chosen)
    for trial in trials:
        if trial.time_s[-1] < span_s - 1e-6:
            raise InputError(None, f"trial {trial.name}", f"a recorded GRF covering 0-{span_s:g} s after touchdown",
                             f"0-{trial.time_s[-1]:.3f} s")
    objective = Objective(grf_windows=span_windows(options.grf_windows, span_s),
                          grf_unit_fraction=options.grf_unit_fraction,
                          angle_tolerance_deg=options.angle_tolerance_deg if has_angles else None,
                          priors=tuple(priors if has_angles else coupling_priors),
                          **track_fields(chosen, options, end_s=span_s))
    if not has_angles:
        free, priors = coupling_free, coupling_priors
    # the fit trials' shifts first, the model fixed (the fitted parameters do not carry them), so that
    # the span's refit starts aligned (pipeline.fit.problem.time_shift_parameters)
    starts = {t.name: shift_only(fitted, t, grf_windows=objective.grf_windows,
                                 grf_unit_fraction=objective.grf_unit_fraction) for t in chosen}
    base_fit = fit(fitted, free=free + time_shift_parameters(chosen, starts=starts), trials=chosen,
                   objective=objective, max_evaluations=max_evaluations,
                   progress=None if progress is None else (lambda line: progress(f"base over 0-{span_s:g} s: {line}")))
    shifts = {t.name: float(base_fit.values.get(f"time_shift_s.{t.name}", 0.0)) for t in chosen}
    rate = OUTPUT_OVERSAMPLING / min(t.sample_interval_s for t in trials)
    return Context(apriori, base_fit.params, chosen, held_out, objective, free, list(priors), base_fit, shifts,
                   rate, quiet_n)


def testable(landing: str, free: list) -> tuple:
    """The library's candidates for ``landing`` less those the base already fits: torque_onset when
    the fit frees the torque generators' activation (fit.activation_landings)."""
    fitted = {p.address.split(".", 1)[1] for p in free}
    return tuple(name for name in candidates(landing)
                 if not (name == "torque_onset" and "activation_ramp_s" in fitted))


def _series(record: dict) -> dict:
    return {"time_s": [float(v) for v in record["time_s"]], "residual_n": [float(v) for v in record["residual_n"]]}


def _summary(held: dict) -> dict:
    return {"rms_percent": mean_rms(held, "span"), "rms_late_percent": mean_rms(held, "40-100"),
            "peak_percent": float(np.mean([m["peak_grf_error_percent"] for m in held.values()])),
            "trials": {name: {"shift_s": m["shift_s"], "rms_error_percent": m["rms_error_percent"],
                              "peak_grf_error_percent": m["peak_grf_error_percent"]} for name, m in held.items()},
            "series": {name: _series(m) for name, m in held.items()}}


def rank(context: Context) -> dict:
    """Locate the base residual, estimate the noise, probe every extension: a JSON-able record."""
    c = context
    noise = noise_estimates(c.fit_trials + c.held_out, quiet_n=c.quiet_n)
    body_weight = c.base.body_weight_n
    locations, sets = {}, {"fit": [], "held_out": []}
    for trial in c.fit_trials + c.held_out:
        shift = c.shifts.get(trial.name)
        if shift is None:
            shift = held_out_metrics(c.base, [trial], objective=c.objective, rate_hz=c.rate_hz)[trial.name]["shift_s"]
        time, residual = grf_errors_n(c.base, trial, shift_s=shift, rate_hz=c.rate_hz, span_s=c.objective.end_s)
        table = simulate(c.base.with_initial(trial.initial), duration_s=c.objective.end_s + 0.005,
                         output_rate_hz=c.rate_hz).table
        features = state_features(table, time, shift_s=shift)
        record = locate(time, residual / body_weight, noise_sd=noise["plate_noise_n"] / body_weight,
                        scale=float(np.ptp(trial.grf_y_n)) / body_weight, features=features)
        sets["fit" if trial in c.fit_trials else "held_out"].append((trial.name, features, residual / body_weight))
        record["trial"], record["shift_s"], record["role"] = trial.name, shift, (
            "fit" if trial in c.fit_trials else "held_out")
        locations[trial.name] = record
    first = c.fit_trials[0]
    time, residual = grf_errors_n(c.base, first, shift_s=c.shifts[first.name], rate_hz=c.rate_hz,
                                  span_s=c.objective.end_s)
    landing = "heel" if all(heel_first(t) for t in c.fit_trials) else "forefoot"
    tested = testable(landing, c.free)
    ranked = probe(c.base, c.fit_trials, base_residual=c.base_fit.residual_vector, jacobian=c.base_fit.jacobian,
                   shifts=c.shifts, objective=c.objective, n_priors=len(c.base_fit.residuals["_priors"]),
                   grf_residual_bw={"time_s": time, "residual": residual, "scale": float(np.ptp(first.grf_y_n))},
                   extensions=tested, duration_s=c.objective.end_s + 2 * first.sample_interval_s,
                   rate_hz=c.rate_hz)
    base_bic = bic(c.base, c.fit_trials, shifts=c.shifts, noise_n=noise["plate_noise_n"], rate_hz=c.rate_hz,
                   added=0, span_s=c.objective.end_s)
    out = {"noise": noise, "locations": locations, "ranked": ranked, "span_s": c.objective.end_s,
           "fit_trials": [t.name for t in c.fit_trials], "held_out": [t.name for t in c.held_out],
           "base_at_bounds": base_at_bounds(c.free, c.base_fit.values), "channels": channels(c.objective),
           "landing": landing, "candidates": list(tested),
           "generic": generic_gain(sets["fit"], sets["held_out"]) if sets["held_out"] else None}
    if not c.held_out:
        # one landing: the base has no held-out summary (None, so nothing can read in-sample numbers as
        # held-out ones); the fit trial's own residual, at its fitted shift, is kept under its own name
        # for the finding's "where" and the figure
        fitted = held_out_metrics(c.base, c.fit_trials, objective=c.objective, rate_hz=c.rate_hz, shifts=c.shifts)
        return {**out, "base": None, "base_in_sample": {**_summary(fitted), "sample": "in_sample", "bic": base_bic}}
    held = held_out_metrics(c.base, c.held_out, objective=c.objective, rate_hz=c.rate_hz)
    whiteness = [ljung_box(m["residual_n"] / noise["plate_noise_n"])["p_value"] for m in held.values()]
    base = {**_summary(held), "bic": base_bic, "whiteness_p": float(max(whiteness))}
    base["structure"] = base["rms_percent"]
    return {**out, "base": base, "widened_base": widened_base(c, out["base_at_bounds"], base)}


def widened(p):
    """A FreeParameter with its range widened (WIDEN_LINEAR's comment): start /f^2 .. start x f^2 on a
    log scale (f from its own bounds, about their geometric middle), WIDEN_LINEAR times the span about
    the middle on a linear one."""
    from dataclasses import replace

    if p.scale == LOG:
        middle, half = math.sqrt(p.lower * p.upper), math.sqrt(p.upper / p.lower)
        return replace(p, lower=middle / half ** 2, upper=middle * half ** 2)
    middle, half = 0.5 * (p.lower + p.upper), 0.5 * (p.upper - p.lower)
    return replace(p, lower=middle - WIDEN_LINEAR * half, upper=middle + WIDEN_LINEAR * half)


def widened_base(context: Context, at_bounds: list, base: dict, /, *, max_evaluations: int = 40) -> dict | None:
    """The base refitted from its fit with the ranges of its parameters at a bound widened
    (:func:`widened`), judged on the held-out trials like a candidate: {parameters: [{address, lower,
    upper, value, at_bound}], rms_percent, rms_late_percent, peak_percent, trials, reduction,
    evaluations}. None when no parameter sits at a bound. Reported beside the verdict, which it does
    not change: whether a wider prior explains the mismatch is the modeller's call (docs/diagnosis.md)."""
    if not at_bounds or not context.held_out:
        return None
    c = context
    names = {b["address"] for b in at_bounds}
    free = [widened(p) if p.address in names else p for p in c.free]
    result = fit(c.base, free=free + time_shift_parameters(c.fit_trials, starts=c.shifts), trials=c.fit_trials,
                 objective=c.objective, max_evaluations=max_evaluations)
    held = held_out_metrics(result.params, c.held_out, objective=c.objective, rate_hz=c.rate_hz)
    summary = {k: v for k, v in _summary(held).items() if k != "series"}
    parameters = [{"address": p.address, "lower": p.lower, "upper": p.upper,
                   "value": float(result.values[p.address]), "at_bound": p.bound_reached(result.values[p.address])}
                  for p in free if p.address in names]
    return {"parameters": parameters, **summary, "reduction": 1.0 - summary["rms_percent"] / base["rms_percent"],
            "evaluations": result.n_evaluations}


def channels(objective: Objective) -> dict:
    """What the decision reads ("decision": the held-out statistic) and what the refits fit ("refit"),
    in words with units: the record of which channels a verdict rests on."""
    refit = [f"vertical GRF {1000 * a:.0f}-{1000 * b:.0f} ms after touchdown (weight {w:g})"
             for a, b, w in objective.grf_windows]
    if objective.angle_tolerance_deg is not None:
        refit.append(f"segment angles at the trial's angle time (tolerance {objective.angle_tolerance_deg:g} deg)")
    if objective.angle_track_tolerance_deg is not None:
        refit.append(f"bone segment angles' trajectories 0-{1000 * objective.angle_track_end_s:.0f} ms after touchdown "
                     f"(tolerance {objective.angle_track_tolerance_deg:g} deg RMS)")
    return {"decision": f"held-out vertical GRF over 0-{1000 * objective.end_s:.0f} ms (RMS, % of each trial's peak)",
            "refit": refit}


def base_at_bounds(free, values: dict) -> list:
    """The base fit's parameters at a bound of their a-priori range: [{address, stage, value, bound
    ("lower" | "upper"), limit}] (file units). A mismatch such a parameter could take up is a prior
    that did not fit this subject before it is missing physics."""
    out = []
    for p in free:
        side = p.bound_reached(values[p.address])
        if side:
            out.append({"address": p.address, "stage": p.stage, "value": float(values[p.address]), "bound": side,
                        "limit": float(p.upper if side == "upper" else p.lower)})
    return out


def _candidate(context: Context, ranking: dict, names: list, progress=None) -> dict:
    probes = {r["name"]: r for r in ranking["ranked"]}
    result = refit(context.base, names, probes=probes, base_free=context.free, priors=context.priors,
                   fit_trials=context.fit_trials, shifts=context.shifts, held_out=context.held_out, objective=context.objective,
                   rate_hz=context.rate_hz, noise_n=ranking["noise"]["plate_noise_n"], progress=progress)
    summary = _summary(result["held_out"])
    base = ranking["base"]
    # each extension parameter's 95 % interval, linearised at the refit (the fit stage's block bootstrap)
    uncertainty = bootstrap(result["fit"], priors=context.priors)
    intervals = {name: parameter_intervals(name, result["fit"], uncertainty) for name in names}
    return {"names": list(names), "values": result["values"], "extension_parameters": intervals, **summary,
            "reduction": 1.0 - summary["rms_percent"] / base["rms_percent"],
            "structure_after": summary["rms_percent"], "bic": result["bic"],
            "training_cost": result["training_cost"],
            "k_added": result["k_added"], "evaluations": result["fit"].n_evaluations,
            "seconds": result["fit"].seconds, "params": result["params"].to_mapping()}


def refit_slot(context: Context, ranking: dict, /, *, slot: int, top: int = TOP_K, progress=None) -> dict:
    """The refit of the extension ranked ``slot`` (0-based) by the probe, or a 'not ranked high
    enough' record when ``slot`` >= top or the probe ranked fewer, a skipped record when no trial is
    held out (``context`` is then not used: None will do); ``progress``: as for refit."""
    if not ranking["held_out"]:
        return {"slot": slot, "skipped": NO_HELD_OUT}
    ranked = [r for r in ranking["ranked"] if r["score"] > 0]
    if slot >= top or slot >= len(ranked):
        return {"slot": slot, "skipped": f"not ranked high enough (slot {slot + 1} of {top}; "
                                         f"{len(ranked)} extensions with a positive score)"}
    if progress is not None:
        progress(f"slot {slot + 1} of {top}: {ranked[slot]['name']} (score {ranked[slot]['score']:.2f})")
    return {"slot": slot, **_candidate(context, ranking, [ranked[slot]["name"]], progress)}


def refit_entry(context: Context, ranking: dict, name: str, /, *, values: dict | None = None,
                plate_weight: float | None = None, progress=None) -> dict:
    """Any library entry refitted the way a candidate is (a modeller's own try, or an entry not yet
    a candidate on this landing: model.library.NOT_YET_CANDIDATES), started at the score test's
    linearised size where it ranked the entry, else at ``values`` over the entry's defaults. Its
    record is a slot's; with no calibrated threshold it is a measurement, not a verdict.
    ``plate_weight``: each foot's GRF against its own plate's in the refit's objective as well
    (pipeline.fit.problem.Objective; None: the summed GRF only). Where the trials have a foot on
    each of two plates the record's ``plates`` gives each foot's RMS error, the refit's and the
    base's (its lumped force halved), fitted and held-out trials alike."""
    if name not in ENTRIES:
        raise InputError(None, "entry", f"a library entry, one of {sorted(ENTRIES)}", repr(name))
    if not ranking["held_out"]:
        return {"slot": "entry", "skipped": NO_HELD_OUT}
    probes = {r["name"]: r for r in ranking["ranked"]}
    if name not in probes or values:
        chosen = {**ENTRIES[name].defaults(context.base), **(values or {})}
        ENTRIES[name].values(context.base.to_mapping(), chosen)          # a value outside its bounds: one line
        probes = {**probes, name: {"name": name, "values": chosen, "size_factor": 1.0}}
    if progress is not None:
        progress(f"entry {name}, started at " + ", ".join(f"{k} {v:.4g}" for k, v in probes[name]["values"].items()))
    if plate_weight is not None:
        context = replace(context, objective=replace(context.objective, plate_weight=float(plate_weight)))
    record = _candidate(context, {**ranking, "ranked": list(probes.values())}, [name], progress)
    return {"slot": "entry", **record, "plate_weight": plate_weight,
            "plates": _plate_errors(context, parse_parameters(record["params"]), record)}


def _plate_errors(context: Context, refitted, record: dict) -> dict | None:
    """trial -> {"role", "refit": {plate: RMS %}, "base": {plate: RMS %}} over the span, for the trials
    with a foot on each of two plates (select.plate_rms_percent); None when no trial has them."""
    out = {}
    for trial in context.fit_trials + context.held_out:
        # the held-out trials' shifts as the refit's held-out metrics found them; a fit trial's, found
        # the same way (the refit moves it within a plate sample, and does not return it)
        shift = (record["trials"][trial.name]["shift_s"] if trial.name in record["trials"] else
                 shift_only(refitted, trial, grf_windows=context.objective.grf_windows,
                            grf_unit_fraction=context.objective.grf_unit_fraction))
        refit_rms = plate_rms_percent(refitted, trial, shift_s=shift, rate_hz=context.rate_hz,
                                      span_s=context.objective.end_s)
        if refit_rms is not None:
            out[trial.name] = {"role": "fit" if trial in context.fit_trials else "held_out", "refit": refit_rms,
                               "base": plate_rms_percent(context.base, trial, shift_s=shift, rate_hz=context.rate_hz,
                                                         span_s=context.objective.end_s)}
    return out or None


def explains(candidate: dict, ranking: dict, thresholds: dict) -> bool:
    return (decision.accepted(candidate, reduction_threshold=decision.reduction_thresholds(thresholds))
            and candidate["structure_after"] <= thresholds["structure_threshold_percent"])


def pair_slot(context: Context, ranking: dict, singles: list, /, *, thresholds: dict | None = None,
              progress=None) -> dict:
    """The two singles with the largest held-out reduction refitted together; a 'not needed'
    record when a single extension explains the residual (with ``thresholds``; None: always
    refit, as the benchmark does so that the thresholds can be applied afterwards); skipped when no
    trial is held out, as the singles are."""
    if not ranking["held_out"]:
        return {"slot": "pair", "skipped": NO_HELD_OUT}
    thresholds = None if thresholds is None else landing_thresholds(thresholds, ranking.get("landing"))
    done = [s for s in singles if "skipped" not in s]
    if thresholds is not None and any(explains(s, ranking, thresholds) for s in done):
        return {"slot": "pair", "skipped": "not needed: a single extension explains the residual"}
    limits = None if thresholds is None else decision.reduction_thresholds(thresholds)
    if limits is not None and not any(s["reduction"] > decision.threshold_of(s, limits) / 2 for s in done):
        return {"slot": "pair", "skipped": "no single extension reduces the held-out error by half the threshold"}
    if len(done) < 2:
        return {"slot": "pair", "skipped": "fewer than two refitted extensions"}
    best = sorted(done, key=lambda s: -s["reduction"])[:2]
    names = [best[0]["names"][0], best[1]["names"][0]]
    if progress is not None:
        progress(f"pair: {' + '.join(names)}")
    return {"slot": "pair", **_candidate(context, ranking, names, progress)}


def _mismatch(ranking: dict) -> dict:
    """Where the residual lies: the fit trial's signature window and peak, its frequency (the
    signature's zero crossings, else the spectrum's dominant frequency), the feature it follows."""
    location = ranking["locations"][ranking["fit_trials"][0]]
    sig = location["signature"]
    frequency = sig.get("frequency_hz")
    start, end = _hot_bins(location["windows"]["bins"], sig["peak_time_s"], sig["sign"])
    base = ranking["base"]
    # one landing: no held-out RMS exists (null); the fit trial's in-sample RMS is given under its own name
    in_sample = {} if base is not None else {"in_sample_rms_percent": ranking["base_in_sample"]["rms_percent"]}
    return {"signal": "vertical GRF", "unit": "BW", "trial": location["trial"],
            "start_s": start, "end_s": end, "peak_bw": sig["peak_value"],
            "signature_window_s": [sig["window_start_s"], sig["window_end_s"]],
            "peak_time_s": sig["peak_time_s"], "sign": sig["sign"],
            "frequency_hz": frequency, "spectrum_dominant_hz": location["dominant_hz"],
            "feature": location["features"][0] if location["features"] else None,
            "windows_bw": {k: v["mean"] for k, v in location["windows"]["windows"].items()},
            "held_out_rms_percent": None if base is None else base["rms_percent"], **in_sample,
            "span_s": ranking["span_s"]}


def _hot_bins(bins: list, peak_time_s, sign) -> tuple:
    """The run of 10 ms bins around the residual's peak whose signed mean has the peak's sign and at
    least half the peak bin's size: where the mismatch lies, in words ("between A and B ms")."""
    if peak_time_s is None or not bins:
        return None, None
    k = next((i for i, b in enumerate(bins) if b["start_s"] - 1e-9 <= peak_time_s <= b["end_s"] + 1e-9), 0)
    level = 0.5 * abs(bins[k]["mean"] or 0.0)

    def hot(i):
        m = bins[i]["mean"]
        return m is not None and m * sign > 0 and abs(m) >= level
    first = last = k
    while first > 0 and hot(first - 1):
        first -= 1
    while last < len(bins) - 1 and hot(last + 1):
        last += 1
    return bins[first]["start_s"], bins[last]["end_s"]


def _metrics(record: dict) -> dict:
    return {"rms_error_percent_span": record["rms_percent"], "rms_error_percent_40_100ms": record["rms_late_percent"],
            "peak_grf_error_percent": record["peak_percent"]}


def landing_thresholds(thresholds: dict, landing: str | None) -> dict:
    """The thresholds for a landing: its own section (calibrated on nulls that land that way) when the
    calibration has one, else the heel-first ones (top level), with ``calibrated_on`` saying which."""
    own = (thresholds.get("landings") or {}).get(landing or "heel")
    chosen = own if own is not None else {k: v for k, v in thresholds.items() if k != "landings"}
    return {**chosen, "calibrated_on": f"{landing} landings" if own is not None else "heel-first landings"}


def conclude(ranking: dict, singles: list, pair: dict | None, /, *, thresholds: dict) -> dict:
    """diagnosis.json's content (docs/data.md): the stable core and the details."""
    thresholds = landing_thresholds(thresholds, ranking.get("landing"))
    if not ranking["held_out"]:
        return _insufficient(ranking, singles, pair, thresholds=thresholds)
    singles = [_with_ic(s, ranking["base"]) for s in singles]
    pair = None if pair is None else _with_ic(pair, ranking["base"])
    done = [s for s in singles if "skipped" not in s]
    pair_done = pair if pair is not None and "skipped" not in pair else None
    verdict = decision.decide(ranking["base"], done, pair_done,
                              reduction_threshold=decision.reduction_thresholds(thresholds),
                              structure_threshold=thresholds["structure_threshold_percent"],
                              whiteness_p=ranking["base"]["whiteness_p"])
    chosen = verdict["chosen"]
    base = ranking["base"]
    mismatch = _mismatch(ranking)
    extension = None if chosen is None else (chosen["names"][0] if len(chosen["names"]) == 1 else chosen["names"])
    return {
        "verdict": verdict["verdict"], "extension": extension, "mismatch": mismatch,
        "extension_parameters": None if chosen is None else chosen.get("extension_parameters"),
        "before": _metrics(base), "after": _metrics(chosen) if chosen else None,
        "finding": with_caution(finding(verdict, mismatch, base, thresholds=thresholds)
                                + bounds_sentence(ranking.get("base_at_bounds") or [])
                                + widened_sentence(ranking.get("widened_base"), base,
                                                   structure_threshold=thresholds["structure_threshold_percent"])
                                + options_sentence(ranking.get("options_changed") or []),
                                ranking.get("caution")),
        "details": {
            "reason": verdict["reason"], "thresholds": thresholds,
            "widened_base": _widened_record(ranking.get("widened_base"),
                                            structure_threshold=thresholds["structure_threshold_percent"]),
            "before_trials": base["trials"], "after_trials": chosen["trials"] if chosen else None,
            "extension_values": chosen["values"] if chosen else None,
            "remaining_structure": verdict["remaining_structure"],
            "base_at_bounds": ranking.get("base_at_bounds") or [], "channels": ranking.get("channels"),
            "options_changed": ranking.get("options_changed") or [],
            "generic": ranking.get("generic"),
            "effective_samples": decision.effective_samples(base),
            "noise": ranking["noise"], "whiteness_p": base["whiteness_p"],
            "bic_base": base["bic"], "fit_trials": ranking["fit_trials"], "held_out_trials": ranking["held_out"],
            "ranked": [{k: v for k, v in r.items() if k != "round_off"} for r in ranking["ranked"]],
            "candidates": [_public(s) for s in singles] + ([_public(pair)] if pair is not None else []),
            "locations": {name: {k: v for k, v in loc.items()} for name, loc in ranking["locations"].items()},
        },
    }


def _widened_record(widened_base: dict | None, /, *, structure_threshold: float) -> dict | None:
    """details.widened_base: the refit with wider priors and whether it leaves no more than the
    ordinary misfit (``absorbs``: the base's own calibrated structure threshold, the same statistic)."""
    if widened_base is None:
        return None
    return {**widened_base, "absorbs": bool(widened_base["rms_percent"] <= structure_threshold)}


def _with_ic(candidate: dict, base: dict) -> dict:
    """A refitted candidate with its change of the misfit information criterion (decide.delta_ic)."""
    if "skipped" in candidate:
        return candidate
    return {**candidate, "delta_ic": decision.delta_ic(candidate, base)}


def _insufficient(ranking: dict, singles: list, pair: dict | None, /, *, thresholds: dict) -> dict:
    """diagnosis.json with no landing held out: where the residual lies and what the score test
    ranks (a clue), no held-out numbers (before, after and their per-trial details are null; the
    fit trial's own metrics are under details.in_sample, labelled as such)."""
    in_sample = ranking["base_in_sample"]
    mismatch = _mismatch(ranking)
    return {
        "verdict": "insufficient_data", "extension": None, "mismatch": mismatch, "extension_parameters": None,
        "before": None, "after": None,
        "finding": with_caution(insufficient_finding(mismatch, ranking["ranked"], top=TOP_K)
                                + bounds_sentence(ranking.get("base_at_bounds") or []), ranking.get("caution")),
        "details": {
            "reason": INSUFFICIENT_REASON, "thresholds": thresholds, "before_trials": None, "after_trials": None,
            "in_sample": {**_metrics(in_sample), "trials": in_sample["trials"],
                          "note": "the fitted landing's own residual: not a test of the model"},
            "extension_values": None, "remaining_structure": None,
            "base_at_bounds": ranking.get("base_at_bounds") or [],
            "options_changed": ranking.get("options_changed") or [], "noise": ranking["noise"], "whiteness_p": None,
            "bic_base": in_sample["bic"], "fit_trials": ranking["fit_trials"], "held_out_trials": ranking["held_out"],
            "ranked": [{k: v for k, v in r.items() if k != "round_off"} for r in ranking["ranked"]],
            "candidates": [_public(s) for s in singles] + ([_public(pair)] if pair is not None else []),
            "locations": {name: dict(loc) for name, loc in ranking["locations"].items()},
        },
    }


def _public(candidate: dict) -> dict:
    return {k: v for k, v in candidate.items() if k not in ("params", "series")}


def diagnose(apriori, fitted, trials, /, *, fit_trials, thresholds: dict, quiet_n=None,
             options: StagedOptions = StagedOptions(), span_s: float = SPAN_S) -> dict:
    """Everything, in one process: {"diagnosis": ..., "ranking": ..., "singles": ..., "pair": ...}."""
    context = prepare(apriori, fitted, trials, fit_trials=fit_trials, quiet_n=quiet_n, options=options,
                      span_s=span_s)
    ranking = rank(context)
    singles = [refit_slot(context, ranking, slot=k) for k in range(TOP_K)]
    pair = pair_slot(context, ranking, singles, thresholds=thresholds)
    return {"diagnosis": conclude(ranking, singles, pair, thresholds=thresholds), "ranking": ranking,
            "singles": singles, "pair": pair}
