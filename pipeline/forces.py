"""Force-plate processing: baseline, summed plates and COP, contact, tidy tables.

Body weight from the plates lives in :mod:`pipeline.bodymass`.

Conventions: forces are what the ground exerts on the subject [N], lab frame;
``vertical_axis`` is the lab axis pointing up (ForcePlates.vertical_axis).
COP is undefined (NaN) where the vertical force is below ``cop_threshold_n``.
"""
from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np
import pandas as pd

from pipeline.errors import InputError
from pipeline.recording import ForcePlate, ForcePlates
from pipeline.settings import CONTACT_THRESHOLD_N, COP_THRESHOLD_N, GRAVITY_M_PER_S2, MIN_FLIGHT_S
from pipeline.signal import check_time, finite_runs, moving_mean_std, nonfinite_where

STANDARD_GRAVITY_M_PER_S2 = GRAVITY_M_PER_S2


def _up(vertical_axis: int) -> np.ndarray:
    if vertical_axis not in (0, 1, 2):
        raise InputError(None, "vertical_axis", "0, 1 or 2", got=vertical_axis)
    return np.eye(3)[vertical_axis]


def _plate_centre_m(plate: ForcePlate) -> np.ndarray:
    """Estimated plate location [m]: mean of the corners, else the median COP."""
    if plate.corners_m is not None:
        return np.asarray(plate.corners_m, dtype=float).mean(axis=0)
    cop = np.asarray(plate.cop_m, dtype=float)
    if np.any(np.isfinite(cop)):
        return np.nan_to_num(np.nanmedian(cop, axis=0))
    return np.zeros(3)


def _moment_reference_m(plate: ForcePlate) -> np.ndarray | None:
    """The point plate.moment_nm is about [m], as the reader recorded it; for a
    plate built without that record, the surface centre when corners are known,
    else the lab origin. None: the file does not say (Vicon CSV)."""
    if plate.moment_reference_m is not None:
        return np.asarray(plate.moment_reference_m, dtype=float)
    if plate.corners_m is not None:
        return np.asarray(plate.corners_m, dtype=float).mean(axis=0)
    return None


def cop_from_wrench(force_n, moment_nm, /, *, vertical_axis: int, surface_height_m: float,
                    cop_threshold_n: float = COP_THRESHOLD_N) -> tuple[np.ndarray, np.ndarray]:
    """COP [m] and free moment [N m] from force (n, 3) [N] and moment about the
    lab origin (n, 3) [N m], on the horizontal plane at ``surface_height_m``.

    With u the up unit vector and h the surface height, the point of application
    r = r_h + h u satisfies M = r x F + T u; its horizontal part gives
    F_v r_h = u x M + h F_h, and T = (M - r x F) . u.  NaN below the threshold.
    """
    force = np.asarray(force_n, dtype=float)
    moment = np.asarray(moment_nm, dtype=float)
    up = _up(vertical_axis)
    f_vertical = force @ up
    f_horizontal = force - np.outer(f_vertical, up)
    loaded = f_vertical >= cop_threshold_n
    with np.errstate(divide="ignore", invalid="ignore"):
        r_h = (np.cross(up, moment) + surface_height_m * f_horizontal) / f_vertical[:, None]
    cop = r_h + surface_height_m * up
    free = (moment - np.cross(cop, force)) @ up
    cop[~loaded] = np.nan
    free[~loaded] = np.nan
    return cop, free


def gate_cop(plate: ForcePlate, /, *, vertical_axis: int, cop_threshold_n: float = COP_THRESHOLD_N
             ) -> ForcePlate:
    """The plate with COP and free moment set to NaN where F_v < threshold [N]."""
    unloaded = ~(np.asarray(plate.force_n) @ _up(vertical_axis) >= cop_threshold_n)
    cop = np.array(plate.cop_m, dtype=float)
    free = np.array(plate.free_moment_nm, dtype=float)
    cop[unloaded] = np.nan
    free[unloaded] = np.nan
    return replace(plate, cop_m=cop, free_moment_nm=free)


@dataclass(frozen=True)
class Baseline:
    """What remove_baseline subtracted: window [s] (file clock), whether it was
    found automatically, and per plate name the force [N], moment [N m] and
    free-moment [N m] offsets."""

    window_s: tuple
    automatic: bool
    force_offset_n: dict
    moment_offset_nm: dict
    free_moment_offset_nm: dict


def find_unloaded_window(plates: ForcePlates, /, *, window_s: float = 0.1,
                         max_unloaded_n: float = 50.0) -> tuple[float, float]:
    """The lowest-variance stretch of ``window_s`` [s] in which every plate's
    mean |F| stays below ``max_unloaded_n`` [N] (the flight phase, or an empty
    plate).  Variance is that of the summed vertical force."""
    time_s = check_time(plates.time_s, field="forces.time_s")
    n = int(round(window_s * plates.rate_hz))
    if n < 2 or n > len(time_s):
        raise InputError(None, "window_s", f"a window between 2 samples and the record "
                         f"length {time_s[-1] - time_s[0]:g} s", got=window_s)
    up = _up(plates.vertical_axis)
    worst_mean = np.zeros(len(time_s) - n + 1)
    for plate in plates.plates:
        mean_abs, _ = moving_mean_std(np.linalg.norm(plate.force_n, axis=1), window=n)
        worst_mean = np.maximum(worst_mean, mean_abs)
    vertical = sum(np.asarray(p.force_n) @ up for p in plates.plates)
    _, sd = moving_mean_std(vertical, window=n)
    sd = np.where(np.isfinite(worst_mean) & (worst_mean < max_unloaded_n), sd, np.inf)
    if not np.any(np.isfinite(sd)):
        raise InputError(None, "force", f"an unloaded stretch of {window_s:g} s with mean |F| "
                         f"below {max_unloaded_n:g} N on every plate (or a configured "
                         "quiet_window_s)")
    i = int(np.argmin(sd))
    return float(time_s[i]), float(time_s[i + n - 1])


def remove_baseline(plates: ForcePlates, /, *, quiet_window_s=None, window_s: float = 0.1,
                    max_unloaded_n: float = 50.0, cop_threshold_n: float = COP_THRESHOLD_N
                    ) -> tuple[ForcePlates, Baseline]:
    """Subtract each channel's mean over an unloaded window.

    quiet_window_s (t0, t1) [s] in the file's clock, or None to use
    :func:`find_unloaded_window`.  Force, moment and free moment lose their
    window means; the COP is shifted to match the corrected wrench to first
    order, F_v' (cop' - O) = F_v (cop - O) - u x dM (horizontal parts) with O the
    point the moments are about (see :func:`_moment_reference_m`); this neglects
    the surface height above O times the horizontal-force offset (< 1 mm for
    typical offsets).  The COP is then gated at ``cop_threshold_n`` [N].
    """
    time_s = check_time(plates.time_s, field="forces.time_s")
    automatic = quiet_window_s is None
    if automatic:
        quiet_window_s = find_unloaded_window(plates, window_s=window_s,
                                              max_unloaded_n=max_unloaded_n)
    t0, t1 = (float(v) for v in quiet_window_s)
    in_window = (time_s >= t0) & (time_s <= t1)
    if in_window.sum() < 2:
        raise InputError(None, "quiet_window_s", f"a window inside {time_s[0]:g}-"
                         f"{time_s[-1]:g} s holding at least 2 samples", got=(t0, t1))
    up = _up(plates.vertical_axis)
    horizontal = np.eye(3) - np.outer(up, up)
    new_plates, offsets = [], ({}, {}, {})
    for plate in plates.plates:
        d_force = np.nanmean(plate.force_n[in_window], axis=0)
        d_moment = np.nan_to_num(np.nanmean(plate.moment_nm[in_window], axis=0))
        free_window = plate.free_moment_nm[in_window]
        d_free = float(np.nanmean(free_window)) if np.any(np.isfinite(free_window)) else 0.0
        force = plate.force_n - d_force
        f_old, f_new = plate.force_n @ up, force @ up
        reference = _moment_reference_m(plate)
        if reference is None:
            cop = plate.cop_m   # moment point unknown: keep the device's own COP
        else:
            r_old = (plate.cop_m - reference) @ horizontal
            with np.errstate(divide="ignore", invalid="ignore"):
                cop = plate.cop_m + ((f_old - f_new)[:, None] * r_old
                                     - np.cross(up, d_moment)) / f_new[:, None]
        new_plate = replace(plate, force_n=force, moment_nm=plate.moment_nm - d_moment,
                            cop_m=cop, free_moment_nm=plate.free_moment_nm - d_free)
        new_plates.append(gate_cop(new_plate, vertical_axis=plates.vertical_axis,
                                   cop_threshold_n=cop_threshold_n))
        for store, value in zip(offsets, (d_force.tolist(), d_moment.tolist(), d_free)):
            store[plate.name] = value
    report = Baseline((t0, t1), automatic, *offsets)
    return replace(plates, time_s=time_s.copy(), plates=tuple(new_plates)), report


def sum_plates(plates: ForcePlates, /, *, cop_threshold_n: float = COP_THRESHOLD_N) -> ForcePlate:
    """One virtual plate for a two-footed landing.

    Total force [N]; total moment about the **lab origin** [N m], built from each
    plate's COP and free moment (M_i = cop_i x F_i + T_i u; where a plate's COP
    is undefined its small force is taken at the plate centre); combined COP and
    free moment from the summed wrench (:func:`cop_from_wrench`) on the mean
    plate surface height -- not an average of COPs.
    """
    if not plates.plates:
        raise InputError(None, "forces.plates", "at least one force plate", got=0)
    up = _up(plates.vertical_axis)
    total_force = np.zeros_like(np.asarray(plates.plates[0].force_n, dtype=float))
    total_moment = np.zeros_like(total_force)
    heights = []
    for plate in plates.plates:
        force = np.asarray(plate.force_n, dtype=float)
        cop = np.asarray(plate.cop_m, dtype=float)
        defined = np.all(np.isfinite(cop), axis=1)
        centre = _plate_centre_m(plate)
        point = np.where(defined[:, None], cop, centre)
        free = np.where(defined, np.nan_to_num(plate.free_moment_nm), 0.0)
        total_force = total_force + force
        total_moment = total_moment + np.cross(point, force) + np.outer(free, up)
        heights.append(centre @ up if plate.corners_m is not None
                       else (np.nanmedian(cop[defined] @ up) if defined.any() else np.nan))
    height = float(np.nanmean(heights)) if np.any(np.isfinite(heights)) else 0.0
    cop, free = cop_from_wrench(total_force, total_moment, vertical_axis=plates.vertical_axis,
                                surface_height_m=height, cop_threshold_n=cop_threshold_n)
    return ForcePlate(name="sum", force_n=total_force, moment_nm=total_moment, cop_m=cop,
                      free_moment_nm=free, corners_m=None)


# How long after the summed touchdown each plate's own landing is read [s]: the diagnosis's span,
# which holds the landing's peaks (heel-first impact and drop-jump loading alike)
PLATE_LANDING_WINDOW_S = 0.2
# How long before the summed touchdown a plate's own first contact is looked for [s]: the summed
# force crosses the threshold no later than the first foot's plate does, noise aside
PLATE_LOOKBACK_S = 0.01


def plate_landings(plates: ForcePlates, /, *, touchdown_index: int, threshold_n: float = CONTACT_THRESHOLD_N,
                   window_s: float = PLATE_LANDING_WINDOW_S) -> list[dict]:
    """Each plate's own landing, for feet landing on plates of their own (the 2-D model lumps them
    into one foot and one GRF): [{plate, touchdown_offset_s (its first sample above
    ``threshold_n`` minus the summed touchdown's time), peak_vertical_n and time_of_peak_s (its
    largest vertical force within ``window_s`` after the summed touchdown, and when, after it),
    share_at_summed_peak (its part of the summed vertical force at the summed force's peak)}], in
    the file's plate order; a plate never above the threshold in the window is left out."""
    time_s = np.asarray(plates.time_s, float)
    t0 = time_s[touchdown_index]
    start = int(np.searchsorted(time_s, t0 - PLATE_LOOKBACK_S))
    stop = int(np.searchsorted(time_s, t0 + window_s, side="right"))
    vertical = {plate.name: np.nan_to_num(np.asarray(plate.force_n, float)[start:stop, plates.vertical_axis])
                for plate in plates.plates}
    total = np.sum(list(vertical.values()), axis=0)
    after = time_s[start:stop] >= t0
    summed_peak = int(np.argmax(np.where(after, total, -np.inf)))
    out = []
    for name, force in vertical.items():
        above = np.flatnonzero(force > threshold_n)
        if above.size == 0:
            continue
        peak = int(np.argmax(np.where(after, force, -np.inf)))
        out.append({"plate": name, "touchdown_offset_s": float(time_s[start + above[0]] - t0),
                    "peak_vertical_n": float(force[peak]), "time_of_peak_s": float(time_s[start + peak] - t0),
                    "share_at_summed_peak": float(force[summed_peak] / total[summed_peak])
                    if total[summed_peak] > 0 else float("nan")})
    return out


def plate_asymmetry(landings: list, /) -> dict:
    """What :func:`plate_landings` says of the feet, as landings.csv columns: how many plates took
    load, their touchdowns' and peaks' spreads [ms], the plate with the largest share of the
    summed peak and that share [-]; NaN (and "") where fewer than two plates took load."""
    if len(landings) < 2:
        return {"plates_loaded": len(landings), "plate_touchdown_spread_ms": float("nan"),
                "plate_peak_time_spread_ms": float("nan"), "largest_plate": "", "largest_plate_share": float("nan")}
    touchdowns = [p["touchdown_offset_s"] for p in landings]
    peaks = [p["time_of_peak_s"] for p in landings]
    largest = max(landings, key=lambda p: p["share_at_summed_peak"])
    return {"plates_loaded": len(landings), "plate_touchdown_spread_ms": 1e3 * (max(touchdowns) - min(touchdowns)),
            "plate_peak_time_spread_ms": 1e3 * (max(peaks) - min(peaks)), "largest_plate": largest["plate"],
            "largest_plate_share": largest["share_at_summed_peak"]}


@dataclass(frozen=True)
class ContactEvents:
    """Landing contact in the file's clock: indices into the force time vector,
    times [s]; liftoff None / NaN when the record ends in contact."""

    touchdown_index: int
    touchdown_s: float
    liftoff_index: int | None
    liftoff_s: float
    threshold_n: float


def vertical_signal(vertical_force_n, time_s) -> tuple[np.ndarray, np.ndarray]:
    """Checked (force [N], time [s]) arrays: same length, finite, time increasing."""
    time_s = check_time(time_s)
    force = np.asarray(vertical_force_n, dtype=float)
    if force.shape != time_s.shape:
        raise InputError(None, "vertical force", f"{len(time_s)} samples [N] matching time_s",
                         got=f"shape {force.shape}")
    bad = nonfinite_where(force, time_s)
    if bad:
        raise InputError(None, "vertical force", "a finite force in every sample [N]", got=bad)
    return force, time_s


def detect_contact(vertical_force_n, /, *, time_s, threshold_n: float = CONTACT_THRESHOLD_N,
                   min_duration_s: float = 0.010, min_flight_s: float = MIN_FLIGHT_S
                   ) -> ContactEvents:
    """Touchdown and lift-off of a landing from the vertical force [N].

    Loaded stretches are runs above ``threshold_n`` lasting at least
    ``min_duration_s`` [s]; shorter blips are noise and count as unloaded.
    Touchdown is the first sample of the first loaded stretch preceded by at
    least ``min_flight_s`` [s] unloaded (the flight phase; the record's start
    counts as the start of an unloaded stretch), so quiet standing on the plate
    before the drop is skipped.  Lift-off is the first sample of the next
    unloaded stretch of at least ``min_duration_s``.
    """
    force, time_s = vertical_signal(vertical_force_n, time_s)
    rate_hz = 1.0 / np.median(np.diff(time_s))
    n_min = max(1, int(np.ceil(min_duration_s * rate_hz - 1e-9)))
    n_flight = max(1, int(np.ceil(min_flight_s * rate_hz - 1e-9)))
    loaded = [r for r in finite_runs(force > threshold_n) if r[1] - r[0] >= n_min]
    previous_end = 0
    for start, stop in loaded:
        if start - previous_end >= n_flight:
            break
        previous_end = stop
    else:
        raise InputError(None, "vertical force", f"a rise above {threshold_n:g} N lasting "
                         f"{min_duration_s * 1e3:g} ms after a flight phase of at least "
                         f"{min_flight_s * 1e3:g} ms below it", got=f"max {force.max():.1f} N")
    touchdown = int(start)
    liftoff = None
    for low_start, low_stop in finite_runs(force <= threshold_n):
        if low_start > touchdown and (low_stop - low_start >= n_min or low_stop == len(force)):
            liftoff = int(low_start)
            break
    return ContactEvents(touchdown, float(time_s[touchdown]), liftoff,
                         float(time_s[liftoff]) if liftoff is not None else float("nan"),
                         float(threshold_n))


def loaded_start(vertical_force_n, /, *, time_s, contact: ContactEvents) -> str | None:
    """One sentence when the record starts loaded (its first sample above the
    contact threshold), None otherwise: a contact before the record's start has
    no touchdown in it, so :func:`detect_contact` took the first landing after a
    flight. An export trimmed to a trial's time range (AddBiomechanics' GRF files
    start inside the drop landing) gives this; so does standing on the plate."""
    force = np.asarray(vertical_force_n, dtype=float)
    if not (np.isfinite(force[0]) and force[0] > contact.threshold_n):
        return None
    return (f"the record starts loaded ({force[0]:.0f} N at {float(time_s[0]):g} s, above the {contact.threshold_n:g} N "
            f"contact threshold): the contact under way there has no touchdown in the record (a file trimmed to "
            f"the trial's time range, or standing on the plate), so the landing analysed is the first after a "
            f"flight, at {contact.touchdown_s:g} s")


def contact_peak_index(vertical_force_n, /, *, contact: ContactEvents) -> int:
    """Index of the largest vertical force [N] between touchdown and lift-off
    (the record's end when it ends in contact)."""
    force = np.asarray(vertical_force_n, dtype=float)
    stop = contact.liftoff_index if contact.liftoff_index is not None else len(force)
    return contact.touchdown_index + int(np.argmax(force[contact.touchdown_index:stop]))


def force_table(plate: ForcePlate, /, *, time_s, vertical_axis: int, touchdown_s: float,
                body_mass_kg: float, forward=None,
                gravity_m_per_s2: float = STANDARD_GRAVITY_M_PER_S2) -> pd.DataFrame:
    """Tidy per-sample table: time_s (touchdown = 0) [s], fx_n fy_n fz_n (lab) [N],
    cop_x_m cop_y_m cop_z_m (lab) [m], free_moment_nm [N m], vertical_n [N],
    vertical_bw and horizontal_bw [BW = mass g].  horizontal_bw is the signed
    component along ``forward`` (a lab 3-vector) if given, else the magnitude."""
    if not (body_mass_kg and body_mass_kg > 0):
        raise InputError(None, "body mass", "a positive mass [kg]", got=body_mass_kg)
    up = _up(vertical_axis)
    force = np.asarray(plate.force_n, dtype=float)
    weight_n = body_mass_kg * gravity_m_per_s2
    vertical = force @ up
    horizontal = force - np.outer(vertical, up)
    if forward is None:
        along = np.linalg.norm(horizontal, axis=1)
    else:
        direction = np.asarray(forward, dtype=float) @ (np.eye(3) - np.outer(up, up))
        along = horizontal @ (direction / np.linalg.norm(direction))
    cop = np.asarray(plate.cop_m, dtype=float)
    return pd.DataFrame({
        "time_s": np.asarray(time_s, dtype=float) - touchdown_s,
        "fx_n": force[:, 0], "fy_n": force[:, 1], "fz_n": force[:, 2],
        "cop_x_m": cop[:, 0], "cop_y_m": cop[:, 1], "cop_z_m": cop[:, 2],
        "free_moment_nm": np.asarray(plate.free_moment_nm, dtype=float),
        "vertical_n": vertical, "vertical_bw": vertical / weight_n,
        "horizontal_bw": along / weight_n})


def landing_summary(vertical_force_n, /, *, time_s, contact: ContactEvents,
                    body_mass_kg: float,
                    gravity_m_per_s2: float = STANDARD_GRAVITY_M_PER_S2) -> dict:
    """Events summary: touchdown_s and liftoff_s (file clock) [s], the peak
    vertical force during contact [N] and [BW], its time after touchdown [s],
    the average loading rate peak / time-to-peak [BW/s] and the largest
    sample-to-sample loading rate before the peak [BW/s]."""
    force, time_s = vertical_signal(vertical_force_n, time_s)
    weight_n = body_mass_kg * gravity_m_per_s2
    start = contact.touchdown_index
    peak = contact_peak_index(force, contact=contact)
    time_to_peak_s = float(time_s[peak] - time_s[start])
    slopes = np.diff(force[start:peak + 1]) / np.diff(time_s[start:peak + 1])
    return {
        "touchdown_s": contact.touchdown_s, "liftoff_s": contact.liftoff_s,
        "threshold_n": contact.threshold_n,
        "peak_vertical_n": float(force[peak]), "peak_vertical_bw": float(force[peak] / weight_n),
        "time_to_peak_s": time_to_peak_s,
        "loading_rate_bw_per_s": (float(force[peak] / weight_n / time_to_peak_s)
                                  if time_to_peak_s > 0 else float("nan")),
        "max_loading_rate_bw_per_s": (float(slopes.max() / weight_n) if len(slopes)
                                      else float("nan")),
        "body_mass_kg": float(body_mass_kg)}


# Shortest rise from touchdown to the impact peak of a heel-first drop landing
# [s]: an estimate. The seed's landings (Pain & Challis, plates at 1200 Hz) are
# matched within 5 % over the first 15 ms; heel-first impact peaks arrive 5-10 ms
# after touchdown, and the shortest sets what a rate must resolve.
IMPACT_RISE_TIME_S = 0.005
# Time from touchdown by which a heel-first impact peak has risen and fallen
# [s]: twice the longest rise (10 ms) of the half-sine impact below. The fit
# weighs these samples by what the rate resolves (pipeline.fit.residuals).
IMPACT_SPAN_S = 0.020
# Largest worst-case shortfall of the sampled impact peak (fraction of the peak)
# accepted without a warning: our choice, the seed's own 5 % agreement over the
# impact window.
PEAK_SHORTFALL_LIMIT = 0.05
# The results the impact's timing and height decide, named as in events.json and
# landings.csv: these are marked when the rate cannot resolve the impact.
RATE_LIMITED_RESULTS = ("peak_vertical_n", "peak_vertical_bw", "time_to_peak_ms", "loading_rate_bw_per_s",
                        "impact-window fit of the GRF")


def rate_resolution(rate_hz: float, /, *, rise_time_s: float = IMPACT_RISE_TIME_S,
                    peak_shortfall_limit: float = PEAK_SHORTFALL_LIMIT) -> dict:
    """What a force sampling rate [Hz] can resolve of an impact that rises to its
    peak in ``rise_time_s`` [s].

    The impact peak is taken as a half sine of duration 2 * rise (peak at the
    rise time). The sample nearest the peak can lie half a sample interval dt
    from it, so the sampled peak is low by up to 1 - cos(pi dt / (4 rise)) (all
    of it once dt >= 2 rise: the samples can straddle the peak); its time is off
    by up to dt / 2, the time to peak (touchdown and peak each dt / 2) by up to
    dt, so the loading rate peak / time-to-peak by up to dt / rise (relative).

    Returns a dict: ``rate_hz``, ``sample_interval_s``, ``impact_rise_time_s``,
    ``samples_per_rise``, ``peak_shortfall_max`` (fraction), ``peak_time_error_max_s``,
    ``loading_rate_error_max`` (fraction), ``resolves_impact`` (the shortfall
    within ``peak_shortfall_limit``), ``unreliable`` (the results of
    :data:`RATE_LIMITED_RESULTS` when it does not, else empty) and ``message``
    (one sentence for a warning, empty when the impact is resolved). A rate that
    is not a positive finite number is an InputError: no real file has one.
    """
    if not (np.isfinite(rate_hz) and rate_hz > 0):
        raise InputError(None, "force rate", "a positive, finite sampling rate [Hz]", rate_hz)
    if not (np.isfinite(rise_time_s) and rise_time_s > 0):
        raise InputError(None, "impact rise time", "a positive, finite time [s]", rise_time_s)
    dt = 1.0 / rate_hz
    angle = np.pi * dt / (4.0 * rise_time_s)
    shortfall = float(1.0 - np.cos(angle)) if angle < np.pi / 2 else 1.0
    resolves = shortfall <= peak_shortfall_limit
    result = {"rate_hz": float(rate_hz), "sample_interval_s": dt, "impact_rise_time_s": float(rise_time_s),
              "samples_per_rise": float(rise_time_s / dt), "peak_shortfall_max": shortfall,
              "peak_time_error_max_s": dt / 2.0, "loading_rate_error_max": float(dt / rise_time_s),
              "resolves_impact": bool(resolves), "unreliable": [] if resolves else list(RATE_LIMITED_RESULTS),
              "message": ""}
    if not resolves:
        result["message"] = (
            f"{rate_hz:.6g} Hz samples every {1e3 * dt:.3g} ms against an impact rising to its peak in "
            f"{1e3 * rise_time_s:.3g} ms: the impact peak "
            f"{'can fall between samples and be missed' if shortfall >= 1 else f'can read up to {100 * shortfall:.0f} % low'}, its time is "
            f"uncertain by +-{1e3 * dt / 2:.3g} ms and the loading rate by up to {100 * dt / rise_time_s:.0f} %, "
            f"so the impact peak, time to peak, loading rate and the impact-window GRF fit are unreliable; "
            f"later, slower parts of the landing (the second peak, the impulse, body weight) are not affected")
    return result
