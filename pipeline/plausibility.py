"""Gates for data that parse fine but cannot be right (docs/data.md).

A unit mix-up, a byte flipped in a binary file, a column scaled by 1000 or a
typed-in 550 kg all read without error and then give plausible-looking wrong
numbers. Every stage's output passes these gates; each stops with one
:class:`InputError` line naming the value. The bounds, their sources and which
of them are our estimates are listed in docs/data.md ("Plausibility gates").
"""
from __future__ import annotations

import numpy as np

from pipeline.errors import InputError
from pipeline.kinematics import SEGMENTS
from pipeline.signal import finite_runs, nonfinite_where

# Adult segment lengths between joint centres [m]: a generous envelope around
# de Leva (1996, Table 1) means (foot 0.26 m, shank 0.43 m, thigh 0.42 m for
# males; trunk shoulder-hip about 0.5-0.6 m). Our envelope, not a published range.
SEGMENT_LENGTH_RANGE_M = {
    "foot": (0.10, 0.40), "shank": (0.20, 0.65), "thigh": (0.20, 0.70), "trunk": (0.30, 1.00),
}
# Body mass [kg]. ESTIMATE: a wide envelope around adults; US adults' 5th-95th
# percentiles span roughly 50-135 kg (CDC anthropometric reference data, Fryar et
# al. 2021, Vital Health Stat 3(46)); 20 kg admits children from about 6 years.
BODY_MASS_RANGE_KG = (20.0, 300.0)
# Peak vertical GRF of a landing [BW], two tiers. Impossible (stops): at or below
# 1 BW, from physics (over a landing contact the ground must remove the downward
# momentum, so the mean vertical force exceeds body weight and so does the peak);
# above 100 BW, an ESTIMATE: 2.5 times the seed's rigid model (40.5 BW on a
# heel-first landing: a body without soft tissue, the stiffest landing the model
# allows), beyond it a mis-scaled force or body mass. Unusual (a warning): above
# 12 BW, just above the largest drop-landing peaks reported, 11 BW from 1.28 m
# (McNitt-Gray 1993, J Biomech 26:1037-1046); heel-first landings with heel-pad
# bottoming and stiff landings from higher drops reach 20 BW and more.
LANDING_PEAK_RANGE_BW = (1.0, 100.0)
LANDING_PEAK_UNUSUAL_BW = 12.0
# Any one plate sample [N]. ESTIMATE from vendor measuring ranges: Kistler
# multicomponent plates measure Fz up to 20 kN, AMTI OR6-7 up to 8.9 kN; a larger
# sample is beyond what a lab plate records, so the file is corrupt or mis-scaled.
MAX_PLATE_FORCE_N = 20_000.0
# COP of a plate that knows its corners: inside the outline plus this margin [m]
# wherever the plate carries more than COP_GATE_LOAD_FRACTION of its peak. Near
# touchdown and lift-off the COP of a lightly loaded plate wanders past the edge
# (52 mm at 10 % load in BTK's PiG_Motion-FlatFoot-Hole.c3d, < 5 mm above 25 %),
# hence both numbers. ESTIMATES.
COP_MARGIN_M = 0.05
COP_GATE_LOAD_FRACTION = 0.25
# A plate without corners (OpenSim MOT, Vicon CSV): its COP path under load must
# fit on one plate (the largest common plates are 0.9 x 0.6 m; 1.2 m allows for
# the longest) and lie within a capture volume of the lab origin. ESTIMATES.
MAX_COP_PATH_M = 1.2
MAX_DISTANCE_FROM_LAB_ORIGIN_M = 20.0
# Marker speed [m/s]. ESTIMATE: more than twice the fastest body point in sport
# (a pitcher's hand at release moves with the ball, <= 45 m/s for 100 mph); a drop
# landing reaches about 5 m/s. Faster means a glitch, a label swap or wrong units.
MAX_MARKER_SPEED_M_PER_S = 100.0


def segment_lengths_m(landmarks_m: dict, /) -> dict:
    """Median distance [m] between each segment's end landmarks ((n, 3) arrays)."""
    lengths = {}
    for segment, (upper, lower) in SEGMENTS.items():
        if upper in landmarks_m and lower in landmarks_m:
            distance = np.linalg.norm(landmarks_m[upper] - landmarks_m[lower], axis=1)
            if np.isfinite(distance).any():
                lengths[segment] = float(np.nanmedian(distance))
    return lengths


def check_marker_scale(landmarks_m: dict, /, *, declared_lengths_m=None, tolerance_fraction=0.25) -> dict:
    """Segment lengths [m] if they are human-sized, else an InputError.

    ``declared_lengths_m`` (from subject.yaml) tightens the check: a length more
    than ``tolerance_fraction`` away from its declared value is an error too.
    """
    lengths = segment_lengths_m(landmarks_m)
    for segment, length in lengths.items():
        low, high = SEGMENT_LENGTH_RANGE_M[segment]
        if not low <= length <= high:
            ratio = length / np.mean([low, high])
            hint = " (mm and m confused?)" if ratio < 0.01 or ratio > 100 else ""
            raise InputError(None, f"markers ({segment} length)", f"{low}-{high} m between "
                             f"{' and '.join(SEGMENTS[segment])}{hint}", f"{length:.4g} m")
        # only joint-centre-to-joint-centre lengths are comparable: the foot (toe tip vs
        # metatarsal head) and trunk (vertex vs shoulder) are defined differently by labs
        declared = (declared_lengths_m or {}).get(segment) if segment in ("shank", "thigh") else None
        if declared and abs(length - declared) > tolerance_fraction * declared:
            raise InputError(None, f"markers ({segment} length)",
                             f"within {tolerance_fraction:.0%} of subject.yaml's {declared} m", f"{length:.4g} m")
    return lengths


def check_marker_motion(markers, labels, /) -> None:
    """Each named marker stays within reach of the lab and moves no faster than
    ``MAX_MARKER_SPEED_M_PER_S`` between consecutive samples (gaps skipped).

    Only the markers a stage uses are judged: Vicon C3Ds store model outputs
    (moments in N mm, angles in degrees) as POINTs, which no speed bound fits.
    """
    time_s = np.asarray(markers.time_s, dtype=float)
    for label in labels:
        xyz = markers.position(label)
        finite = np.all(np.isfinite(xyz), axis=1)
        far = np.max(np.abs(xyz[finite])) if finite.any() else 0.0
        if far > MAX_DISTANCE_FROM_LAB_ORIGIN_M:
            row = int(np.flatnonzero(finite)[np.argmax(np.max(np.abs(xyz[finite]), axis=1))])
            raise InputError(None, f"marker {label}", f"coordinates within {MAX_DISTANCE_FROM_LAB_ORIGIN_M:g} m "
                             "of the lab origin", f"{far:.4g} m at {time_s[row]:.4f} s")
        rows = np.flatnonzero(finite)
        if len(rows) < 2:
            continue
        speed = np.linalg.norm(np.diff(xyz[rows], axis=0), axis=1) / np.diff(time_s[rows])
        worst = int(np.argmax(speed))
        if speed[worst] > MAX_MARKER_SPEED_M_PER_S:
            hint = " (mm read as m?)" if speed[worst] > 100 * MAX_MARKER_SPEED_M_PER_S else ""
            raise InputError(None, f"marker {label}", f"speeds up to {MAX_MARKER_SPEED_M_PER_S:g} m/s{hint}",
                             f"{speed[worst]:.4g} m/s at {time_s[rows[worst]]:.4f} s")


def check_plate_samples(plates, /) -> None:
    """Every force sample finite and within ``MAX_PLATE_FORCE_N``; the error names
    the plate, the channel, how many samples and where."""
    for plate in plates.plates:
        for axis, name in enumerate("xyz"):
            values = plate.force_n[:, axis]
            bad = nonfinite_where(values, plates.time_s)
            if bad:
                raise InputError(None, f"{plate.name} f{name}", "a finite force in every sample [N]", bad)
            worst = int(np.argmax(np.abs(values)))
            if abs(values[worst]) > MAX_PLATE_FORCE_N:
                raise InputError(None, f"{plate.name} f{name}", f"forces within +-{MAX_PLATE_FORCE_N:g} N "
                                 "(a lab plate's range; corrupt file or wrong units?)",
                                 f"{values[worst]:.4g} N at {plates.time_s[worst]:.4f} s")


def check_cop_on_plate(plates, /) -> None:
    """Where a plate carries more than ``COP_GATE_LOAD_FRACTION`` of its peak, its
    COP lies on the plate (corners known) or on a plate-sized path near the lab
    (corners unknown)."""
    up = plates.vertical_axis
    horizontal = [a for a in range(3) if a != up]
    for plate in plates.plates:
        vertical = plate.force_n[:, up]
        peak = np.max(vertical) if len(vertical) else 0.0
        loaded = (vertical > COP_GATE_LOAD_FRACTION * peak) & np.all(np.isfinite(plate.cop_m), axis=1)
        if peak <= 0 or not loaded.any():
            continue
        cop = plate.cop_m[loaded][:, horizontal]
        time_s = plates.time_s[loaded]
        if plate.corners_m is not None:
            corners = np.asarray(plate.corners_m)[:, horizontal]
            low, high = corners.min(axis=0) - COP_MARGIN_M, corners.max(axis=0) + COP_MARGIN_M
            outside = np.max(np.maximum(low - cop, 0.0) + np.maximum(cop - high, 0.0), axis=1)
            worst = int(np.argmax(outside))
            if outside[worst] > 0:
                raise InputError(None, f"{plate.name} COP", f"a COP within {COP_MARGIN_M * 1e3:g} mm of the "
                                 f"plate outline while loaded", f"{outside[worst] + COP_MARGIN_M:.4g} m outside "
                                 f"at {time_s[worst]:.4f} s")
            continue
        far = np.max(np.abs(cop))
        if far > MAX_DISTANCE_FROM_LAB_ORIGIN_M:
            raise InputError(None, f"{plate.name} COP", f"a COP within {MAX_DISTANCE_FROM_LAB_ORIGIN_M:g} m of "
                             "the lab origin (wrong units?)", f"{far:.4g} m")
        path = float(np.max(np.ptp(cop, axis=0)))
        if path > MAX_COP_PATH_M:
            raise InputError(None, f"{plate.name} COP", f"a COP path under load that fits on one plate "
                             f"(<= {MAX_COP_PATH_M:g} m; wrong units?)", f"{path:.4g} m")


def check_body_mass(mass_kg, /, *, field: str) -> float:
    """``mass_kg`` if finite and inside ``BODY_MASS_RANGE_KG``."""
    low, high = BODY_MASS_RANGE_KG
    if mass_kg is None or not np.isfinite(mass_kg) or not low <= mass_kg <= high:
        hint = " (forces scaled by 1000 or in the wrong unit?)" if mass_kg and mass_kg > 10 * high else ""
        raise InputError(None, field, f"a body mass of {low:g}-{high:g} kg{hint}",
                         f"{mass_kg:.6g} kg" if mass_kg is not None else None)
    return float(mass_kg)


def check_landing_peak(peak_bw, /, *, field: str) -> str | None:
    """Stops on a landing's peak vertical GRF [BW] outside ``LANDING_PEAK_RANGE_BW``;
    returns a warning text above ``LANDING_PEAK_UNUSUAL_BW`` (unusual, physical), else None."""
    low, high = LANDING_PEAK_RANGE_BW
    if not np.isfinite(peak_bw) or not low < peak_bw <= high:
        hint = (" (a landing needs more than body weight: is the body mass too large?)" if peak_bw <= low
                else " (is the body mass too small, or the force mis-scaled?)")
        raise InputError(None, field, f"a peak vertical force of {low:g}-{high:g} body weights{hint}",
                         f"{peak_bw:.3g} BW")
    if peak_bw > LANDING_PEAK_UNUSUAL_BW:
        return (f"{peak_bw:.3g} BW, above the {LANDING_PEAK_UNUSUAL_BW:g} BW of the stiffest drop landings "
                "reported: kept (heel-pad bottoming or a high drop can reach it); check the body mass and the "
                "force calibration")
    return None


# A plate channel held at its largest value for this long [s] is clipped (an
# amplifier or ADC at the end of its range): a landing's force changes by tens of
# newtons per millisecond near its peak, so even a 16-bit ADC step (about 0.3 N on
# a 10 kN range) is crossed within a sample. ESTIMATE.
SATURATION_MIN_HOLD_S = 0.005
# A landing's vertical force rises from the contact threshold to half its peak
# within this time [s]: drop-landing impact peaks come 5-40 ms after contact
# (McNitt-Gray 1993, J Biomech 26:1037-1046; OpenCap's forefoot drop jumps reach
# half their peak in 24-32 ms). A slower rise is the plate's zero drifting up
# through the threshold, or a step onto the plate. ESTIMATE: 150 ms.
MAX_LANDING_RISE_S = 0.15
# The plate's zero across the unloaded parts of one record [N], after the
# baseline is removed: a move above this is a warning (1.5 % of a 70 kg body
# weight). ESTIMATE; piezoelectric plates drift by a few N per minute when their
# charge amplifiers are not reset. A larger drift either crosses the contact
# threshold (a slow "touchdown": MAX_LANDING_RISE_S) or pulls the vertical force
# below zero (the ground cannot pull: check_no_pull).
ZERO_DRIFT_WARN_N = 10.0


def check_saturation(plates, /, *, min_load_n: float) -> None:
    """No plate force channel that carries more than ``min_load_n`` [N] holds its
    largest magnitude for ``SATURATION_MIN_HOLD_S`` or longer (a flat top)."""
    rate_hz = 1.0 / float(np.median(np.diff(plates.time_s)))
    n_hold = max(3, int(np.ceil(SATURATION_MIN_HOLD_S * rate_hz - 1e-9)))
    for plate in plates.plates:
        for axis, name in enumerate("xyz"):
            values = np.asarray(plate.force_n[:, axis], dtype=float)
            for extreme in (np.nanmax(values), np.nanmin(values)):
                if not abs(extreme) > min_load_n:
                    continue
                held = np.abs(values - extreme) <= 1e-6 * abs(extreme)
                runs = finite_runs(held)
                start, stop = max(runs, key=lambda r: r[1] - r[0])
                if stop - start >= n_hold:
                    raise InputError(None, f"{plate.name} f{name}", "a force that never holds its extreme value "
                                     f"for {SATURATION_MIN_HOLD_S * 1e3:g} ms (a flat top is a saturated "
                                     "amplifier or ADC: the true peak is unknown)",
                                     f"{extreme:.6g} N held for {(stop - start) / rate_hz * 1e3:.3g} ms from "
                                     f"{plates.time_s[start]:.4f} s")


def check_landing_rise(vertical_n, time_s, /, *, touchdown_index: int, peak_index: int) -> float:
    """Time [s] from touchdown to half the contact's peak, if within ``MAX_LANDING_RISE_S``."""
    vertical = np.asarray(vertical_n, dtype=float)
    half = vertical[touchdown_index:peak_index + 1] >= 0.5 * vertical[peak_index]
    rise_s = float(time_s[touchdown_index + int(np.argmax(half))] - time_s[touchdown_index])
    if rise_s > MAX_LANDING_RISE_S:
        raise InputError(None, "vertical force", f"a landing's rise from touchdown to half its peak within "
                         f"{MAX_LANDING_RISE_S * 1e3:g} ms (a slower rise is the plate zero drifting through the "
                         "contact threshold, or a step onto the plate)",
                         f"{rise_s * 1e3:.0f} ms from the touchdown found at {time_s[touchdown_index]:.3f} s")
    return rise_s


def zero_drift_n(vertical_n, time_s, /, *, threshold_n: float, min_duration_s: float) -> tuple[float, float]:
    """(largest move [N], time [s]) of the plate's zero across the unloaded stretches
    (|F_v| below ``threshold_n`` for ``min_duration_s`` or more) of a record whose
    baseline was removed: each stretch's straight-line fit at its two ends. The
    caller warns above ``ZERO_DRIFT_WARN_N``."""
    vertical = np.asarray(vertical_n, dtype=float)
    time_s = np.asarray(time_s, dtype=float)
    rate_hz = 1.0 / float(np.median(np.diff(time_s)))
    worst, where = 0.0, float(time_s[0])
    for start, stop in finite_runs(np.abs(vertical) < threshold_n):
        if (stop - start) / rate_hz < min_duration_s or stop - start < 3:
            continue
        t, v = time_s[start:stop], vertical[start:stop]
        slope, intercept = np.polyfit(t - t[0], v, 1)
        for end_s, level in ((t[0], intercept), (t[-1], intercept + slope * (t[-1] - t[0]))):
            if abs(level) > abs(worst):
                worst, where = float(level), float(end_s)
    return worst, where


def check_no_pull(vertical_n, time_s, /, *, threshold_n: float, min_duration_s: float) -> None:
    """The ground pushes and never pulls: the vertical force stays above
    ``-threshold_n`` [N] except for blips shorter than ``min_duration_s`` [s]."""
    vertical = np.asarray(vertical_n, dtype=float)
    rate_hz = 1.0 / float(np.median(np.diff(time_s)))
    for start, stop in finite_runs(vertical < -threshold_n):
        if (stop - start) / rate_hz >= min_duration_s:
            low = start + int(np.argmin(vertical[start:stop]))
            raise InputError(None, "vertical force", f"a ground that pushes (above -{threshold_n:g} N once the "
                             "baseline is removed; lower is a drifting plate zero, a wrong sign or a wrong "
                             "vertical axis)", f"{vertical[low]:.1f} N at {time_s[low]:.3f} s, below "
                             f"-{threshold_n:g} N for {(stop - start) / rate_hz * 1e3:.0f} ms")


def check_vertical_axis(plates, /) -> None:
    """The declared vertical axis carries the largest force: the body's weight
    and the landing's impact act along it, any horizontal force is smaller
    (friction: a landing's horizontal peak is well under its vertical one)."""
    total = sum(np.asarray(plate.force_n, dtype=float) for plate in plates.plates)
    peaks = np.nanmax(np.abs(total), axis=0)
    up = plates.vertical_axis
    largest = int(np.argmax(peaks))
    if largest != up and peaks[largest] > 0:
        raise InputError(None, "vertical axis", f"the lab axis that carries the weight and the impact ('{'xyz'[up]}' "
                         f"declared; set lab.vertical_axis in subject.yaml)",
                         f"at most {peaks[up]:.4g} N along {'xyz'[up]} but {peaks[largest]:.4g} N along "
                         f"{'xyz'[largest]}")
