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
from pipeline.signal import nonfinite_where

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
# Peak vertical GRF of a landing [BW]. Lower bound from physics: over a landing
# contact the ground must remove the downward momentum, so the mean vertical force
# exceeds body weight and so does the peak. Upper bound an ESTIMATE: about twice
# the largest drop-landing peaks reported, 11 BW from 1.28 m (McNitt-Gray 1993,
# J Biomech 26:1037-1046).
LANDING_PEAK_RANGE_BW = (1.0, 20.0)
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


def check_landing_peak(peak_bw, /, *, field: str) -> float:
    """A landing's peak vertical GRF [BW] inside ``LANDING_PEAK_RANGE_BW``."""
    low, high = LANDING_PEAK_RANGE_BW
    if not np.isfinite(peak_bw) or not low < peak_bw <= high:
        hint = (" (a landing needs more than body weight: is the body mass too large?)" if peak_bw <= low
                else " (is the body mass too small, or the force mis-scaled?)")
        raise InputError(None, field, f"a peak vertical force of {low:g}-{high:g} body weights{hint}",
                         f"{peak_bw:.3g} BW")
    return float(peak_bw)
