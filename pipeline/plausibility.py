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
# Any one plate sample [N], two tiers. ESTIMATES from vendor measuring ranges:
# Kistler multicomponent plates measure Fz up to 20 kN, AMTI OR6-7 up to 8.9 kN.
# Above 20 kN is unusual (a warning: a 120 kg athlete's 20 BW landing reaches
# 23.5 kN, and some plates are rated higher); above 50 kN, 2.5 times the common
# range and five times a heavy subject's hardest landing, is beyond what a lab
# plate records, so the file is corrupt or mis-scaled.
MAX_PLATE_FORCE_N = 50_000.0
UNUSUAL_PLATE_FORCE_N = 20_000.0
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


# A force plate's sampling rate [Hz]: lab plates sample at 100 Hz to 10 kHz
# (OpenCap's 2 kHz, S01's 1.2 kHz), and a landing's impact lasts 20-50 ms. Below
# this the time column is in another unit (milliseconds) or the file is not a
# plate record. ESTIMATE.
MIN_PLATE_RATE_HZ = 50.0


def check_plate_rate(plates, /) -> None:
    """The plates' time column gives at least ``MIN_PLATE_RATE_HZ``; a rate that a
    millisecond column would explain says so."""
    if len(plates.time_s) < 2:
        return
    rate_hz = 1.0 / float(np.median(np.diff(plates.time_s)))
    if rate_hz < MIN_PLATE_RATE_HZ * (1 - 1e-9):
        in_ms = 1e3 * rate_hz
        hint = (f"; read as milliseconds it would be {in_ms:.6g} Hz over {plates.time_s[-1] / 1e3:.4g} s: a time "
                "column in ms? OpenSim and this pipeline expect seconds" if in_ms >= MIN_PLATE_RATE_HZ else "")
        raise InputError(None, "time", f"a force plate sampling rate of at least {MIN_PLATE_RATE_HZ:g} Hz with time "
                         f"in seconds", f"{rate_hz:.4g} Hz over {plates.time_s[-1] - plates.time_s[0]:.6g} s{hint}")


# A single sample that leaves both its neighbours by more than this rate times
# the sample interval [N/s] is a spike (a flipped bit, a transmission error), not
# force: the hardest landings load at about 1000 BW/s, 1 MN/s for 100 kg (stiff
# heel-first landings, 0.1 s to peaks near 10 BW); 5 MN/s is five times that.
# ESTIMATE.
MAX_SPIKE_RATE_N_PER_S = 5e6


def _spike(values, time_s):
    """(index, departure [N]) of the largest one-sample spike beyond the bound, or None."""
    if len(values) < 3:
        return None
    before, after = values[1:-1] - values[:-2], values[1:-1] - values[2:]
    departure = np.where(np.sign(before) == np.sign(after), np.minimum(np.abs(before), np.abs(after)), 0.0)
    bound = MAX_SPIKE_RATE_N_PER_S * float(np.median(np.diff(time_s)))
    worst = int(np.argmax(departure))
    return (worst + 1, float(departure[worst])) if departure[worst] > bound else None


def check_plate_samples(plates, /) -> str | None:
    """Every force sample finite and within ``MAX_PLATE_FORCE_N``; the error names
    the plate, the channel, how many samples and where. Returns a warning text
    when a sample exceeds ``UNUSUAL_PLATE_FORCE_N``, else None."""
    check_plate_rate(plates)
    unusual = None
    for plate in plates.plates:
        for axis, name in enumerate("xyz"):
            values = plate.force_n[:, axis]
            bad = nonfinite_where(values, plates.time_s)
            if bad:
                raise InputError(None, f"{plate.name} f{name}", "a finite force in every sample [N]", bad)
            worst = int(np.argmax(np.abs(values)))
            if abs(values[worst]) > MAX_PLATE_FORCE_N:
                raise InputError(None, f"{plate.name} f{name}", f"forces within +-{MAX_PLATE_FORCE_N:g} N "
                                 "(beyond any lab plate's range; corrupt file or wrong units?)",
                                 f"{values[worst]:.4g} N at {plates.time_s[worst]:.4f} s")
            spike = _spike(values, plates.time_s)
            if spike:
                row, departure = spike
                raise InputError(None, f"{plate.name} f{name}", "a force that leaves its neighbouring samples by "
                                 f"at most {MAX_SPIKE_RATE_N_PER_S / 1e6:g} MN/s times the sample interval (a "
                                 "one-sample spike is a corrupt sample, not force)",
                                 f"{values[row]:.4g} N at {plates.time_s[row]:.4f} s, {departure:.4g} N away from "
                                 "both neighbours")
            if abs(values[worst]) > UNUSUAL_PLATE_FORCE_N and unusual is None:
                unusual = (f"{plate.name} f{name} reaches {values[worst]:.4g} N at {plates.time_s[worst]:.4f} s, "
                           f"beyond the {UNUSUAL_PLATE_FORCE_N:g} N range of common plates: kept; check the "
                           "plate's rated range and calibration")
    return unusual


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


# The markers' and the plate's clocks agree at touchdown: the lowest foot landmark
# (toe or heel) reaches its contact height within this time of the plate's
# touchdown [s]. Stop beyond the first bound, warn beyond the second. ESTIMATES:
# on OpenCap's 100 Hz drop jumps and the synthetic S01 (240 Hz) the foot arrives
# 0-10 ms after the plate's threshold crossing (one marker frame plus its last
# 2 cm at 3-4 m/s); 50 ms puts the foot 15-20 cm in the air while the plate
# carries the landing, which no landing can do.
SYNC_STOP_S = 0.050
SYNC_WARN_S = 0.020
# "Reached its contact height": within this of its median height over the contact [m].
SYNC_ARRIVAL_M = 0.02
# The ankle joint centre lies over the rear of the foot: its projection on the
# heel-to-toe line, as a fraction from the heel, is 0.26-0.38 on OpenCap's drop
# jumps and 0.22-0.30 on S01; the talus sits on the calcaneus, in the rear third
# of the foot. Above one half the toe and heel labels are swapped. ESTIMATE.
ANKLE_MAX_FRACTION_FROM_HEEL = 0.5
# A declared forward axis lies within this of the feet's heel-to-toe direction
# [deg]: feet turn out by 5-20 deg each in standing and landing, and both legs
# lumped point forward on average; 60 deg off is a wrong axis (90: a side axis,
# 180: the opposite sign). ESTIMATE.
MAX_FORWARD_OFF_FEET_DEG = 60.0


def foot_arrival_offset_s(low_foot_m, time_s, /, *, touchdown_s: float, contact_end_s: float) -> float | None:
    """Time [s] from the plate's touchdown to the lowest foot landmark's arrival at
    its contact height (within ``SYNC_ARRIVAL_M`` of its median over the contact),
    searched from the last sample above it before the contact; None when the
    markers do not show the foot coming down (no flight, or too few samples)."""
    low = np.asarray(low_foot_m, dtype=float)
    t = np.asarray(time_s, dtype=float)
    contact = (t >= touchdown_s) & (t <= contact_end_s) & np.isfinite(low)
    if contact.sum() < 3:
        return None
    level = float(np.median(low[contact])) + SYNC_ARRIVAL_M
    # the flight: the last sample above the level that is not later than the contact's end
    above = np.flatnonzero((low > level) & (t <= contact_end_s))
    if len(above) == 0:
        return None
    # the foot's last descent: the last run above the level that ends before the contact settles
    before = above[t[above] <= touchdown_s + SYNC_STOP_S * 4]
    if len(before) == 0 or before[-1] + 1 >= len(t) or not np.isfinite(low[before[-1] + 1]):
        return None
    i = before[-1]
    fraction = (low[i] - level) / (low[i] - low[i + 1]) if low[i] != low[i + 1] else 0.0
    return float(t[i] + fraction * (t[i + 1] - t[i]) - touchdown_s)


def check_marker_force_sync(offset_s, /, *, field: str) -> str | None:
    """Stops when the foot arrives more than ``SYNC_STOP_S`` from the plate's
    touchdown; returns a warning text beyond ``SYNC_WARN_S``, else None."""
    if offset_s is None or abs(offset_s) <= SYNC_WARN_S:
        return None
    which = "after" if offset_s > 0 else "before"
    if abs(offset_s) > SYNC_STOP_S:
        raise InputError(None, field, f"the foot reaching the ground within {SYNC_STOP_S * 1e3:g} ms of the "
                         "plate's touchdown (marker and force clocks in step; a later foot is in the air while "
                         "the plate carries the landing)",
                         f"the lowest foot landmark arriving {abs(offset_s) * 1e3:.0f} ms {which} it")
    return (f"the lowest foot landmark arrives {abs(offset_s) * 1e3:.0f} ms {which} the plate's touchdown (more "
            f"than {SYNC_WARN_S * 1e3:g} ms): marker and force clocks may be out of step; touchdown angles and "
            "velocities carry the offset")


def check_foot_labels(heel_x_m, toe_x_m, ankle_x_m, /) -> float | None:
    """Median position of the ankle along heel -> toe (0 heel, 1 toe), if at most
    ``ANKLE_MAX_FRACTION_FROM_HEEL``; an InputError if over the front of the foot."""
    heel, toe, ankle = (np.asarray(v, dtype=float) for v in (heel_x_m, toe_x_m, ankle_x_m))
    length = toe - heel
    fine = np.isfinite(length) & np.isfinite(ankle) & (np.abs(length) > 1e-3)
    if not fine.any():
        return None
    fraction = float(np.median((ankle[fine] - heel[fine]) / length[fine]))
    if fraction > ANKLE_MAX_FRACTION_FROM_HEEL:
        raise InputError(None, "landmarks.toe and landmarks.heel", "the ankle over the rear half of the foot "
                         f"(at most {ANKLE_MAX_FRACTION_FROM_HEEL:g} of the way from heel to toe; are the toe "
                         "and heel labels swapped?)", f"the ankle at {fraction:.2f} of the way")
    return fraction


# The ground is the only horizontal force on a landing body (air drag on a 3 m/s
# body is under 1 % of its weight), so the plate's horizontal impulse over the
# contact, divided by the body mass, equals the body's change of horizontal
# velocity. The hip landmark stands in for the centre of mass: on OpenCap's drop
# jumps the two agree within 0.06 m/s of a 1.1-1.3 m/s change (hip and shoulder
# differ by up to 0.17 m/s). A mismatch beyond both bounds below is a plate whose
# horizontal axes are turned against the markers' (plate corners in the wrong
# order, a mirrored or rotated lab frame). ESTIMATES.
HORIZONTAL_IMPULSE_TOLERANCE_M_PER_S = 0.5
HORIZONTAL_IMPULSE_TOLERANCE_FRACTION = 0.5


def check_horizontal_impulse(impulse_per_kg, hip_change_m_per_s, /, *, field: str, axes: str) -> None:
    """The plate's horizontal impulse per kg [m/s] (2-vector, lab) matches the hip's
    horizontal velocity change [m/s] within the bounds above."""
    impulse, change = np.asarray(impulse_per_kg, dtype=float), np.asarray(hip_change_m_per_s, dtype=float)
    if not (np.all(np.isfinite(impulse)) and np.all(np.isfinite(change))):
        return
    miss = float(np.linalg.norm(impulse - change))
    bound = max(HORIZONTAL_IMPULSE_TOLERANCE_M_PER_S, HORIZONTAL_IMPULSE_TOLERANCE_FRACTION * np.linalg.norm(change))
    if miss > bound:
        shown = lambda v: "(" + ", ".join(f"{x:+.2f}" for x in v) + f") m/s along ({axes})"  # noqa: E731
        raise InputError(None, field, "a horizontal impulse per kg over the contact equal to the body's change of "
                         f"horizontal velocity within {bound:.2g} m/s (the ground is the only horizontal force: plate "
                         "axes turned against the markers', e.g. plate corners in the wrong order?)",
                         f"{shown(impulse)} from the plate, {shown(change)} at the hip")


# A loaded stretch of the plate before the landing found (skipped: no flight before
# it) whose peak exceeds its median by this factor holds an impact, not quiet
# standing: quiet standing sways by a few percent of body weight, a landing peaks
# at 2-20 BW. ESTIMATE.
EARLIER_IMPACT_PEAK_TO_MEDIAN = 1.5


def earlier_impact(vertical_n, time_s, /, *, touchdown_index: int, threshold_n: float):
    """(start [s], end [s], peak [N], median [N]) of a loaded stretch before
    ``touchdown_index`` that holds an impact (see ``EARLIER_IMPACT_PEAK_TO_MEDIAN``), or None."""
    vertical = np.asarray(vertical_n, dtype=float)[:touchdown_index]
    for start, stop in finite_runs(vertical > threshold_n):
        stretch = vertical[start:stop]
        if stop - start >= 3 and np.max(stretch) > EARLIER_IMPACT_PEAK_TO_MEDIAN * np.median(stretch):
            return float(time_s[start]), float(time_s[stop - 1]), float(np.max(stretch)), float(np.median(stretch))
    return None
