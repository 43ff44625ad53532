"""Markers per trial (gap filling, residual-analysis filter) and landing kinematics."""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd

from pipeline import markers as marker_processing
from pipeline.adapters import files, tables
from pipeline.errors import InputError, warn


def _read_markers(table, meta):
    info = files.read_json(meta)
    return tables.markers_from_table(files.read_csv(table), labels=info["labels"],
                                     vertical_axis=info["vertical_axis"]), info


def residuals_table(analyses, /, *, candidate_hz) -> pd.DataFrame:
    """The residual curves R(fc) of every marker coordinate: ``cutoff_hz`` (the
    candidates) then ``<label>_<axis>_residual_m`` (NaN for a marker too short to analyse)."""
    columns = {"cutoff_hz": np.asarray(candidate_hz, dtype=float)}
    for label, found in analyses.items():
        for axis, analysis in zip(tables.AXES, found or (None,) * 3):
            columns[f"{label}_{axis}_residual_m"] = (analysis.residual if analysis is not None
                                                     else np.full(len(candidate_hz), np.nan))
    return pd.DataFrame(columns)


def _noise_lines(analyses):
    """Per marker, [x, y, z] of the noise line's intercept [m] and slope [m/Hz] and the fit range [Hz]."""
    present = [found for found in analyses.values() if found is not None]
    return {
        "curves": "markers_residuals.csv",
        "noise_fit_hz": list(present[0][0].noise_fit_hz) if present else None,
        "noise_residual_m": {label: [a.noise_intercept for a in found]
                             for label, found in analyses.items() if found is not None},
        "noise_slope_m_per_hz": {label: [a.slope_per_hz for a in found]
                                 for label, found in analyses.items() if found is not None},
    }


def process_markers(*, table, meta, max_gap_s, cutoff_search_hz, out, filled_out, quality, residuals):
    markers, info = _read_markers(table, meta)
    low, high = cutoff_search_hz
    # the corrected two-pass design must stay below Nyquist: cap the search at 0.35 x rate
    candidates = np.arange(low, min(high, 0.35 * markers.rate_hz) + 1e-9, 0.5)
    try:
        filled, gaps = marker_processing.fill_gaps(markers, max_gap_s=max_gap_s)
        analyses = marker_processing.residual_analyses(filled, candidate_hz=candidates)
        filtered, cutoffs = marker_processing.filter_markers(filled, analyses=analyses)
    except InputError as error:
        raise error.with_file(info["provenance"]["path"]) from None
    files.write_csv(out, tables.markers_to_table(filtered))
    files.write_csv(filled_out, tables.markers_to_table(filled))
    files.write_csv(residuals, residuals_table(analyses, candidate_hz=candidates))
    files.write_json(quality, {
        "source": info["provenance"]["path"], "rate_hz": markers.rate_hz, "max_gap_s": max_gap_s,
        "cutoff_search_hz": [float(candidates[0]), float(candidates[-1])],
        "cutoffs_hz": {row.label: row.cutoff_hz for row in cutoffs.itertuples()},
        "cutoffs_per_axis_hz": {row.label: [row.cutoff_x_hz, row.cutoff_y_hz, row.cutoff_z_hz]
                                for row in cutoffs.itertuples()},
        "dropped_segments_s": {row.label: row.dropped_segments for row in cutoffs.itertuples() if row.dropped_segments},
        "gaps": gaps.to_dict(orient="records"),
        "gaps_left_unfilled": int((gaps["status"] != "filled").sum()) if len(gaps) else 0,
        "residual_analysis": _noise_lines(analyses),
    })


def angles_table(angles, planar, /, *, touchdown_s: float):
    """The angles.csv table: time, segment and joint angles and landmark
    positions under the names a simulation table uses for the same quantities
    (docs/glossary.md), so the two compare column by column."""
    from pipeline.kinematics import JOINTS, SEGMENTS

    names = {f"{s}_rad": f"angle_{s}_rad" for s in SEGMENTS} | {f"{j}_rad": f"joint_angle_{j}_rad" for j in JOINTS}
    table = angles.rename(columns=names)
    table.insert(1, "time_from_touchdown_s", table["time_s"] - touchdown_s)
    return table.join(planar.drop(columns="time_s"))


def _fit_entry(fit, *, unit, scale=1.0):
    """One flight fit as JSON, its rate and residual in ``unit`` (m or deg)."""
    if fit is None:
        return None
    rate_unit = "velocity_m_per_s" if unit == "m" else "angular_velocity_deg_per_s"
    return {rate_unit: scale * fit.rate, f"residual_rms_{unit}": scale * fit.residual_rms,
            "window_s": fit.window_s, "n_samples": fit.n_samples, "model": fit.model}


def _rate(fit, scale=1.0):
    return None if fit is None else scale * fit.rate


def _first_contact(forces, frame, planar, touchdown_s, window_s):
    """First contact from forces.csv's centre of pressure (lab) projected on the sagittal forward axis."""
    from pipeline import touchdown

    table = files.read_csv(forces)
    cop_forward = table[["cop_x_m", "cop_y_m", "cop_z_m"]].to_numpy(dtype=float) @ frame.projection[0]
    return touchdown.first_contact(cop_forward, table["vertical_n"].to_numpy(dtype=float), planar,
                                   force_time_s=table["time_s"].to_numpy(dtype=float),
                                   touchdown_s=touchdown_s, window_s=window_s)


def _check_orientation(subject, document, source, frame, planar, landmarks):
    """The declared forward axis points the way the feet do (heel to toe, within
    ``plausibility.MAX_FORWARD_OFF_FEET_DEG``), and the ankle lies over the rear of
    the foot (toe and heel labels not swapped)."""
    from pipeline import plausibility

    if {"heel_x_m", "toe_x_m", "ankle_x_m"} <= set(planar):
        try:
            plausibility.check_foot_labels(planar["heel_x_m"], planar["toe_x_m"], planar["ankle_x_m"])
        except InputError as error:
            raise error.with_file(subject) from None
    declared = document.get("lab", {}).get("forward_axis")
    if declared is not None and {"heel", "toe"} <= set(landmarks.positions_m):
        up = frame.projection[1]
        feet = np.nanmedian(landmarks.positions_m["toe"] - landmarks.positions_m["heel"], axis=0)
        feet = feet - (feet @ up) * up
        if np.all(np.isfinite(feet)) and np.linalg.norm(feet) > 0:
            off_deg = float(np.degrees(np.arccos(np.clip(frame.projection[0] @ feet / np.linalg.norm(feet), -1, 1))))
            if off_deg > plausibility.MAX_FORWARD_OFF_FEET_DEG:
                raise InputError(subject, "lab.forward_axis", "the direction the feet point (heel to toe in "
                                 f"{Path(source).name}, within {plausibility.MAX_FORWARD_OFF_FEET_DEG:g} deg)",
                                 f"'{declared}', {off_deg:.0f} deg from the feet")


def _check_sync(planar, event, source):
    """The foot reaches the ground when the plate says it does (one clock)."""
    from pipeline import plausibility

    if not {"heel_y_m", "toe_y_m"} <= set(planar) or event["touchdown_s"] is None:
        return
    time_s = planar["time_s"].to_numpy(dtype=float)
    low = np.fmin(planar["heel_y_m"].to_numpy(dtype=float), planar["toe_y_m"].to_numpy(dtype=float))
    end_s = event["liftoff_s"] if event["liftoff_s"] is not None else float(time_s[-1])
    offset = plausibility.foot_arrival_offset_s(low, time_s, touchdown_s=event["touchdown_s"], contact_end_s=end_s)
    field = f"touchdown (plate {event['touchdown_s']:.3f} s, {Path(event['source']).name})"
    try:
        unusual = plausibility.check_marker_force_sync(offset, field=field)
    except InputError as error:
        raise error.with_file(source) from None
    if unusual:
        warn(source, field, unusual)


# The segment angles written after touchdown for the fit's trajectory target: the diagnosis's
# default span (0.2 s) and a margin for a longer one.
TRACK_SPAN_S = 0.3


def landing_kinematics(*, subject, markers, filled_markers, meta, events, forces, after_touchdown_s,
                       flight_window_s, flight_angle_window_s,
                       first_contact_window_s, gravity_m_per_s2, angles, landing):
    """Angles from the low-passed markers (at touchdown: the flight fit's value); touchdown
    velocities from the flight in the gap-filled, unfiltered markers; first contact from the
    force plate's COP."""
    from pipeline import kinematics, touchdown
    from pipeline.adapters.subject import load_subject

    document = load_subject(subject)
    marker_set, info = _read_markers(markers, meta)
    unfiltered, _ = _read_markers(filled_markers, meta)
    event = files.read_json(events)
    touchdown_s = event["touchdown_s"]
    source = info["provenance"]["path"]
    spec = document.get("landmarks", {})
    try:
        landmarks = kinematics.resolve_landmarks(marker_set, spec=spec)
        frame = kinematics.sagittal_frame(landmarks, forward=document.get("lab", {}).get("forward_axis"))
        planar = kinematics.project_landmarks(landmarks, frame=frame)
        table = kinematics.segment_angles(planar)
        at = kinematics.landing_angles(table, touchdown_s=touchdown_s, after_s=after_touchdown_s)
        track_time_s, track = kinematics.angle_track(table, touchdown_s=touchdown_s, span_s=TRACK_SPAN_S)
        # the same frame for both tables, so the filtered angles and the fitted rates share axes
        flight_planar = kinematics.project_landmarks(kinematics.resolve_landmarks(unfiltered, spec=spec), frame=frame)
        rates = touchdown.touchdown_velocities(flight_planar, touchdown_s=touchdown_s, window_s=flight_window_s,
                                               angle_window_s=flight_angle_window_s, gravity_m_per_s2=gravity_m_per_s2)
    except InputError as error:
        raise error.with_file(source) from None
    _check_orientation(subject, document, source, frame, flight_planar, landmarks)
    _check_sync(flight_planar, event, source)
    contact = _first_contact(forces, frame, flight_planar, touchdown_s, first_contact_window_s)
    files.write_csv(angles, angles_table(table, planar, touchdown_s=touchdown_s))
    degrees = lambda values: {name: float(np.degrees(v)) for name, v in values.items()}  # noqa: E731
    # at touchdown the flight fit's value, not the low-passed angle: the filter spreads the impact's
    # rotation over the samples before it (the record without a flight keeps the filtered value); on the
    # filtered value's branch, so the +40 ms value still continues from it
    at_touchdown = {name: value + float(kinematics.wrap_angle(rates.angles[name].value - value))
                    if rates.angles.get(name) is not None else value for name, value in at.touchdown_rad.items()}
    files.write_json(landing, {
        "source": source, "touchdown_s": touchdown_s, "after_touchdown_s": after_touchdown_s,
        "sagittal_frame": {"forward_lab": frame.projection[0], "up_lab": frame.projection[1], **frame.how},
        "angles_touchdown_deg": degrees(at_touchdown),
        "angles_after_deg": degrees(at.after_rad),
        "angles_track_deg": {"time_from_touchdown_s": track_time_s,
                             **{name: np.degrees(values) for name, values in track.items()}},
        "angular_velocity_touchdown_deg_per_s": {n: _rate(f, np.degrees(1.0)) for n, f in rates.angles.items()},
        "landmark_velocity_touchdown_m_per_s": {n: [_rate(fx), _rate(fy)] for n, (fx, fy) in rates.landmarks.items()},
        "com_velocity_touchdown_m_per_s": [_rate(f) for f in rates.com], "com_note": kinematics.COM_NOTE,
        "touchdown_velocity_fits": {
            "note": rates.note, "flight_window_s": rates.window_s, "gravity_m_per_s2": rates.gravity_m_per_s2,
            "flight_angle_window_s": rates.angle_window_s,
            "min_samples": {model: touchdown.min_flight_samples(model) for model in touchdown.PARAMETERS},
            "com": {axis: _fit_entry(f, unit="m") for axis, f in zip("xy", rates.com)},
            "landmarks": {n: {axis: _fit_entry(f, unit="m") for axis, f in zip("xy", pair)}
                          for n, pair in rates.landmarks.items()},
            "angles": {n: _fit_entry(f, unit="deg", scale=np.degrees(1.0)) for n, f in rates.angles.items()},
        },
        "first_contact": contact.contact,
        "first_contact_evidence": {"cop_fraction_heel_to_toe": contact.cop_fraction, "window_s": contact.window_s,
                                   "n_samples": contact.n_samples, "note": contact.note,
                                   "heel_max_fraction": touchdown.HEEL_MAX_FRACTION,
                                   "forefoot_min_fraction": touchdown.FOREFOOT_MIN_FRACTION,
                                   "source": event["source"]},
        "convention": "segment angles from the vertical, clockwise positive, axis upper->lower landmark "
                      "(toe->heel for the foot); joint angle = distal - proximal (docs/model-parameters.md); "
                      "touchdown value in (-180, 180] deg, later values continuous from it (no 360 deg jumps), "
                      "as in landings.csv and landing.png",
    })
