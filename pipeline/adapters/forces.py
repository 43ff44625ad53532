"""Forces per trial (baseline, plates summed, COP, touchdown) and body mass per subject."""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd

from pipeline import bodymass
from pipeline import forces as plate_forces
from pipeline.adapters import files, tables
from pipeline.adapters.subject import load_subject
from pipeline import plausibility
from pipeline.errors import InputError, warn

PLATE_COLUMN_PREFIX, PLATE_COLUMN_SUFFIX = "plate_", "_vertical_n"     # forces.csv: one plate's vertical force


def corrected_plates(table_path, meta_path, *, cop_threshold_n, require_unloaded, max_unloaded_n=50.0):
    """A trial's plates (forces_raw), checked, with the baseline removed; a baseline report and the meta.

    A quiet-standing trial may never unload the plate; without an unloaded
    stretch its plate zero is taken as recorded, and the report says so.
    """
    meta = files.read_json(meta_path)
    plates = tables.plates_from_table(files.read_csv(table_path), meta=meta)
    try:
        plausibility.check_vertical_axis(plates)
        plausibility.check_saturation(plates, min_load_n=max_unloaded_n)
        try:
            plates, found = plate_forces.remove_baseline(plates, cop_threshold_n=cop_threshold_n)
            baseline = {"window_s": list(found.window_s), "automatic": found.automatic,
                        "force_offset_n": found.force_offset_n}
        except InputError:
            if require_unloaded:
                raise
            baseline = {"window_s": None, "note": "no unloaded stretch: plate zero as recorded"}
    except InputError as error:
        raise error.with_file(meta["provenance"]["path"]) from None
    return plates, baseline, meta


def _summed_plate(table_path, meta_path, *, cop_threshold_n, require_unloaded, max_unloaded_n=50.0):
    """Sum of a trial's plates with the baseline removed, a baseline report, the meta and the plates."""
    plates, baseline, meta = corrected_plates(table_path, meta_path, cop_threshold_n=cop_threshold_n,
                                              require_unloaded=require_unloaded, max_unloaded_n=max_unloaded_n)
    try:
        total = plate_forces.sum_plates(plates, cop_threshold_n=cop_threshold_n)
    except InputError as error:
        raise error.with_file(meta["provenance"]["path"]) from None
    if baseline["window_s"] is not None:
        # the plate's noise: what varies in the summed vertical force while nothing stands on it
        t0, t1 = baseline["window_s"]
        unloaded = (plates.time_s >= t0) & (plates.time_s <= t1)
        baseline["noise_sd_n"] = float(np.std(_vertical(total, plates.vertical_axis)[unloaded], ddof=1))
    return plates.time_s, total, plates.vertical_axis, baseline, meta, plates


def _vertical(total, vertical_axis):
    return total.force_n[:, vertical_axis]


def _check_zero(vertical, time_s, *, threshold_n, min_flight_s, source, min_duration_s=0.010):
    """The ground never pulls; a plate zero that moves across the record's unloaded
    stretches is a warning line (a larger drift stops at the pull or the touchdown's rise)."""
    try:
        plausibility.check_no_pull(vertical, time_s, threshold_n=threshold_n, min_duration_s=min_duration_s)
    except InputError as error:
        raise error.with_file(source) from None
    move_n, at_s = plausibility.zero_drift_n(vertical, time_s, threshold_n=threshold_n,
                                             min_duration_s=min_flight_s)
    if abs(move_n) > plausibility.ZERO_DRIFT_WARN_N:
        warn(source, "vertical force", f"the plate zero moves by {move_n:+.1f} N (at {at_s:.3f} s) across the "
             f"unloaded parts of the record, more than {plausibility.ZERO_DRIFT_WARN_N:g} N: a drifting "
             "amplifier; forces and the body mass carry this offset")


def _contact_summary(vertical, time_s, *, threshold_n, min_flight_s, source):
    """Touchdown, lift-off and the contact's peak; raises (naming ``source``) if no landing."""
    try:
        contact = plate_forces.detect_contact(vertical, time_s=time_s, threshold_n=threshold_n,
                                              min_flight_s=min_flight_s)
    except InputError as error:
        raise error.with_file(source) from None
    start = plate_forces.loaded_start(vertical, time_s=time_s, contact=contact)
    if start:
        warn(source, "force start", start)
    peak = plate_forces.contact_peak_index(vertical, contact=contact)
    earlier = plausibility.earlier_impact(vertical, time_s, touchdown_index=contact.touchdown_index,
                                          threshold_n=threshold_n)
    if earlier:
        start_s, end_s, peak_n, median_n = earlier
        warn(source, "touchdown", f"the plate is loaded from {start_s:.3f} to {end_s:.3f} s with a peak of "
             f"{peak_n:.0f} N ({peak_n / median_n:.1f} times its median): an impact with no flight before it, "
             f"so not taken as the landing; the landing reported starts at {contact.touchdown_s:.3f} s after a "
             "flight. If the subject stood on the plate before the drop, the earlier impact is the landing meant")
    try:
        plausibility.check_landing_rise(vertical, time_s, touchdown_index=contact.touchdown_index, peak_index=peak)
    except InputError as error:
        raise error.with_file(source) from None
    return {"touchdown_s": contact.touchdown_s, "touchdown_index": contact.touchdown_index,
            "liftoff_s": contact.liftoff_s, "liftoff_index": contact.liftoff_index,
            "peak_vertical_n": float(vertical[peak]), "time_to_peak_s": float(time_s[peak] - contact.touchdown_s)}


def plate_columns(plates, landings) -> dict:
    """Each loaded plate's own vertical force [N] (baseline removed), as forces.csv columns
    ``plate_<name>_vertical_n``, when two or more plates took the landing's load (a foot on each:
    what a two-footed model is compared with, pipeline.fit.residuals.plate_residuals); none else."""
    if len(landings) < 2:
        return {}
    loaded = {landing["plate"] for landing in landings}
    return {f"{PLATE_COLUMN_PREFIX}{plate.name}{PLATE_COLUMN_SUFFIX}": _vertical(plate, plates.vertical_axis)
            for plate in plates.plates if plate.name in loaded}


def plate_series(frame) -> dict:
    """{plate name: its vertical force [N]} from a table holding :func:`plate_columns`'s columns
    (forces.csv, landing_grf.csv rows of one trial); a plate with no value in these rows is left out."""
    out = {}
    for column in frame.columns:
        if column.startswith(PLATE_COLUMN_PREFIX) and column.endswith(PLATE_COLUMN_SUFFIX):
            values = frame[column].to_numpy(dtype=float)
            if np.isfinite(values).any():
                out[column[len(PLATE_COLUMN_PREFIX):-len(PLATE_COLUMN_SUFFIX)]] = values
    return out


def process_forces(*, table, meta, contact_threshold_n, cop_threshold_n, min_flight_s, find_touchdown=True,
                   out, events):
    time_s, total, axis, baseline, info, plates = _summed_plate(table, meta, cop_threshold_n=cop_threshold_n,
                                                                require_unloaded=find_touchdown)
    vertical = _vertical(total, axis)
    source = info["provenance"]["path"]
    if baseline["window_s"] is not None:
        _check_zero(vertical, time_s, threshold_n=contact_threshold_n, min_flight_s=min_flight_s, source=source)
    contact = (_contact_summary(vertical, time_s, threshold_n=contact_threshold_n, min_flight_s=min_flight_s,
                                source=source) if find_touchdown
               else {"touchdown_s": None, "touchdown_index": None, "liftoff_s": None, "liftoff_index": None})
    cop = total.cop_m
    touchdown_s = contact["touchdown_s"] if contact["touchdown_s"] is not None else np.nan
    frame = pd.DataFrame({
        "time_s": time_s, "time_from_touchdown_s": time_s - touchdown_s,
        "fx_n": total.force_n[:, 0], "fy_n": total.force_n[:, 1], "fz_n": total.force_n[:, 2],
        "cop_x_m": cop[:, 0], "cop_y_m": cop[:, 1], "cop_z_m": cop[:, 2],
        "free_moment_nm": total.free_moment_nm, "vertical_n": vertical})
    rate_hz = float(1.0 / np.median(np.diff(time_s)))
    try:
        rate_check = plate_forces.rate_resolution(rate_hz)
    except InputError as error:
        raise error.with_file(source) from None
    if find_touchdown and not rate_check["resolves_impact"]:
        warn(source, "force rate", rate_check["message"])
    summary = {
        "source": source, "vertical_axis": axis, "rate_hz": rate_hz, "rate_check": rate_check,
        "plates": [p["name"] for p in info["plates"]],
        "baseline": baseline,
        "contact_threshold_n": contact_threshold_n, "cop_threshold_n": cop_threshold_n, **contact,
    }
    if find_touchdown:
        # each plate's own landing: with a foot on each plate, what the lumped model cannot show
        summary["plate_landings"] = plate_forces.plate_landings(plates, touchdown_index=contact["touchdown_index"],
                                                                threshold_n=contact_threshold_n)
        frame = frame.assign(**plate_columns(plates, summary["plate_landings"]))
    files.write_csv(out, frame)
    files.write_json(events, summary)


def _quiet_standing_mass(frame, *, gravity):
    try:
        quiet = bodymass.body_weight_from_quiet_standing(frame["vertical_n"].to_numpy(), time_s=frame["time_s"].to_numpy(),
                                                       gravity_m_per_s2=gravity)
    except InputError:
        return None
    return {"method": "quiet standing", "mass_kg": quiet.mass_kg, "sd_n": quiet.sd_n, "window_s": list(quiet.window_s)}


def _flight_windows(frame, event, *, threshold_n):
    """(before, after) flight windows [s] around the landing contact, or None where absent."""
    time_s, vertical = frame["time_s"].to_numpy(), frame["vertical_n"].to_numpy()
    before = (max(time_s[0], event["touchdown_s"] - 0.15), event["touchdown_s"] - 0.01)
    after = None
    if event["liftoff_index"] is not None:
        later = np.flatnonzero((vertical > threshold_n) & (time_s > event["liftoff_s"]))
        end = time_s[later[0]] if len(later) else time_s[-1]
        if end - event["liftoff_s"] > 0.1:
            after = (event["liftoff_s"] + 0.02, end - 0.02)
    return before if before[1] - before[0] > 0.05 else None, after


def _impulse_mass(frame, event, markers, hip_labels, vertical_axis, *, gravity):
    """Impulse-momentum mass over the contact, flight velocities from the hip landmark."""
    before, after = _flight_windows(frame, event, threshold_n=event["contact_threshold_n"])
    if before is None or after is None:
        return None
    axis = "xyz"[vertical_axis]
    height = markers[[f"{label}_{axis}_m" for label in hip_labels]].mean(axis=1).to_numpy()
    t = markers["time_s"].to_numpy()
    fits = []
    for (start, end), at in ((before, event["touchdown_s"]), (after, event["liftoff_s"])):
        inside = (t >= start) & (t <= end)
        fits.append(bodymass.free_fall_velocity(height[inside], time_s=t[inside], at_s=at, gravity_m_per_s2=gravity))
    mass = bodymass.body_mass_from_impulse(frame["vertical_n"].to_numpy(), time_s=frame["time_s"].to_numpy(),
                                           start_s=event["touchdown_s"], end_s=event["liftoff_s"],
                                           velocity_start_m_per_s=fits[0][0], velocity_end_m_per_s=fits[1][0],
                                           gravity_m_per_s2=gravity)
    return {"method": "impulse-momentum over the contact, free-fall velocities of the hip landmark",
            "mass_kg": mass, "touchdown_velocity_m_per_s": fits[0][0], "takeoff_velocity_m_per_s": fits[1][0],
            "flight_fit_rms_m": [fits[0][1], fits[1][1]]}


def _horizontal_momentum_check(frame, event, markers, hip_labels, *, mass_kg):
    """The plate's horizontal impulse over the contact against the hip's horizontal
    velocity change between the flights around it (plausibility.check_horizontal_impulse)."""
    before, after = _flight_windows(frame, event, threshold_n=event["contact_threshold_n"])
    if before is None or after is None:
        return
    up = event["vertical_axis"]
    horizontal = [a for a in range(3) if a != up]
    t = markers["time_s"].to_numpy()
    hip = np.stack([markers[[f"{label}_{'xyz'[a]}_m" for label in hip_labels]].mean(axis=1).to_numpy()
                    for a in horizontal], axis=1)
    velocity = []
    for start, end in (before, after):
        inside = (t >= start) & (t <= end) & np.all(np.isfinite(hip), axis=1)
        if inside.sum() < 3:
            return
        velocity.append(np.polyfit(t[inside], hip[inside], 1)[0])   # horizontal flight: constant velocity
    time_s = frame["time_s"].to_numpy()
    force = frame[[f"f{'xyz'[a]}_n" for a in horizontal]].to_numpy()
    contact = (time_s >= event["touchdown_s"]) & (time_s <= event["liftoff_s"])
    impulse = np.trapezoid(force[contact], time_s[contact], axis=0)
    try:
        plausibility.check_horizontal_impulse(impulse / mass_kg, velocity[1] - velocity[0],
                                              field=f"horizontal force with the {mass_kg:.1f} kg body mass",
                                              axes=", ".join("xyz"[a] for a in horizontal))
    except InputError as error:
        raise error.with_file(event["source"]) from None


def body_mass(*, subject, forces, events, markers, tolerance_fraction, gravity, out):
    """Body mass from quiet standing, else impulse-momentum, compared with subject.yaml."""
    document = load_subject(subject)
    hip = document.get("landmarks", {}).get("hip")
    hip_labels = [hip] if isinstance(hip, str) else (hip or [])
    markers_by_trial = {Path(p).parent.name: Path(p) for p in markers}
    estimates = []
    for force_path, event_path in zip(map(Path, forces), events):
        trial = force_path.parent.name
        frame, event = files.read_csv(force_path), files.read_json(event_path)
        estimate = _quiet_standing_mass(frame, gravity=gravity)
        if estimate is None and event["touchdown_s"] is not None and trial in markers_by_trial and hip_labels:
            marker_path = markers_by_trial[trial]
            axis = files.read_json(marker_path.with_name("markers_raw.json"))["vertical_axis"]
            estimate = _impulse_mass(frame, event, files.read_csv(marker_path), hip_labels,
                                     event["vertical_axis"] if axis is None else axis, gravity=gravity)
        if estimate is not None:
            try:
                plausibility.check_body_mass(estimate["mass_kg"], field=f"body mass ({estimate['method']})")
            except InputError as error:
                raise error.with_file(event["source"]) from None
            estimates.append({"trial": trial, **estimate})
    from_force = float(np.median([e["mass_kg"] for e in estimates])) if estimates else None
    from_subject = document.get("anthropometry", {}).get("body_mass_kg")
    try:
        if from_subject is not None:
            plausibility.check_body_mass(from_subject, field="anthropometry.body_mass_kg")
        chosen = bodymass.resolve_body_mass(from_force_kg=from_force, from_subject_kg=from_subject,
                                                tolerance_fraction=tolerance_fraction)
    except InputError as error:
        raise error.with_file(subject) from None
    for force_path, event_path in zip(map(Path, forces), events):
        trial, event = force_path.parent.name, files.read_json(event_path)
        if event["touchdown_s"] is not None and trial in markers_by_trial and hip_labels:
            _horizontal_momentum_check(files.read_csv(force_path), event, files.read_csv(markers_by_trial[trial]),
                                       hip_labels, mass_kg=chosen.mass_kg)
    spread = (float(np.ptp([e["mass_kg"] for e in estimates]) / from_force) if len(estimates) > 1 else None)
    # a disagreement is kept (the lab may know better) but must be seen during the run
    if chosen.flagged:
        warn(subject, "anthropometry.body_mass_kg", chosen.note)
    if spread is not None and spread > tolerance_fraction:
        masses = ", ".join(f"{e['trial']} {e['mass_kg']:.1f} kg" for e in estimates)
        warn(subject, "body mass", f"force-plate estimates differ by {spread:.0%} between trials "
             f"(more than {tolerance_fraction:.0%}): {masses}; using their median {from_force:.1f} kg")
    files.write_json(out, {"body_mass_kg": chosen.mass_kg, "source": chosen.source, "note": chosen.note,
                           "flagged": chosen.flagged or (spread is not None and spread > tolerance_fraction), "from_force_kg": from_force, "from_subject_kg": from_subject,
                           "estimates": estimates, "relative_spread_between_trials": spread,
                           "gravity_m_per_s2": gravity})
