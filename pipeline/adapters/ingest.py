"""Ingest: one trial's raw files to tidy SI tables plus provenance JSON."""
from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import numpy as np

from pipeline import kinematics, plausibility
from pipeline.adapters import files, tables
from pipeline.adapters.subject import load_subject
from pipeline.errors import InputError, warn
from pipeline.readers.mot import PlateColumns
from pipeline.recording import ForcePlates, Markers, Provenance
from pipeline.settings import COP_THRESHOLD_N

AXIS_INDEX = {"x": 0, "y": 1, "z": 2}


def _trial(subject_path, trial):
    subject = load_subject(subject_path)
    if trial not in subject["trials"]:
        raise InputError(subject_path, f"trials.{trial}", "a trial of this subject")
    return subject, subject["trials"][trial], Path(subject_path).parent


def _file_list(value):
    return [value] if isinstance(value, str) else list(value)


def _check_rate(actual_hz, declared_hz, *, file, field):
    if declared_hz is not None and abs(actual_hz - declared_hz) > 1e-3 * declared_hz:
        raise InputError(file, field, f"the declared {declared_hz:g} Hz", f"{actual_hz:.6g} Hz")


def _required_labels(subject, entry):
    if entry["role"] == "landing":
        wanted = {name: labels for name, labels in subject.get("landmarks", {}).items()}
    else:
        wanted = {"bone_markers": entry.get("bone_markers", []), "array_markers": entry.get("array_markers", [])}
    return {f"{'landmarks.' if entry['role'] == 'landing' else ''}{key}": ([v] if isinstance(v, str) else list(v))
            for key, v in wanted.items()}


def _require(markers: Markers, required: dict, *, file):
    """Every label subject.yaml names is in the file with data; the error names the key."""
    from pipeline.readers import require_markers

    for field, labels in required.items():
        try:
            require_markers(markers, labels, file=file)
        except InputError as error:
            raise InputError(file, f"{field}: {error.field}", error.expected, error.got,
                             detail=error.detail) from None


def _read_markers(path, entry, subject):
    from pipeline.readers import read_markers_only

    recording = read_markers_only(path)
    if recording.markers is None or not recording.markers.labels:
        raise InputError(path, "markers", "marker trajectories in this file", "none")
    markers, provenance = recording.markers, recording.provenance
    declared_units = subject.get("lab", {}).get("point_units")
    file_units = provenance.original_units.get("points")
    if declared_units and file_units and file_units != declared_units:
        raise InputError(path, "point units", f"{declared_units} as declared in subject.yaml lab.point_units",
                         file_units)
    return markers, provenance


def _read_video(path, entry):
    from pipeline import video
    from pipeline.video_io import read_video

    if "marker_spacing_m" not in entry:
        raise InputError(path, "marker_spacing_m", "a known marker spacing in subject.yaml to scale the video")
    # high-speed cameras often store a playback rate in the container: a declared
    # marker_rate_hz is the capture rate and wins
    frames, rate_hz = read_video(path, rate_hz=entry.get("marker_rate_hz"))
    spacing = entry["marker_spacing_m"]
    try:
        markers = video.video_markers(frames, rate_hz=rate_hz, known_spacing_m=spacing["distance_m"],
                                      marker_pair=tuple(spacing["markers"]))
    except InputError as error:
        raise error.with_file(path) from None
    provenance = Provenance(path=str(path), sha256=files.sha256_of(path), format="video",
                            original_units={"points": "px"},
                            notes=(f"tracked bright blobs at {rate_hz:g} Hz, scaled by the spacing of markers "
                                   f"{spacing['markers']} = {spacing['distance_m']} m",))
    return markers, provenance


def ingest_markers(*, subject, trial, out, meta):
    document, entry, folder = _trial(subject, trial)
    path = folder / (entry.get("video") or entry.get("markers", ""))
    if "video" in entry:
        markers, provenance = _read_video(path, entry)
    elif "markers" in entry:
        markers, provenance = _read_markers(path, entry, document)
    else:
        raise InputError(subject, f"trials.{trial}", "a markers or video file")
    _check_rate(markers.rate_hz, entry.get("marker_rate_hz"), file=path, field="marker rate")
    _require(markers, _required_labels(document, entry), file=path)
    axis = document.get("lab", {}).get("vertical_axis")
    if axis is not None:
        markers = Markers(markers.time_s, markers.positions_m, markers.labels, AXIS_INDEX[axis])
    lengths = {}
    try:
        if entry["role"] == "landing" and document.get("landmarks"):
            landmarks = kinematics.resolve_landmarks(markers, spec=document["landmarks"])
            lengths = plausibility.check_marker_scale(
                landmarks.positions_m,
                declared_lengths_m=document.get("anthropometry", {}).get("segment_lengths_m"))
        used = sorted({label for labels in _required_labels(document, entry).values() for label in labels})
        if entry["role"] != "landing" and not entry.get("array_markers"):
            used = list(markers.labels)          # the soft-tissue stage then uses every marker
        plausibility.check_marker_motion(markers, used)
    except InputError as error:
        raise error.with_file(path) from None
    info = tables.markers_meta(markers, provenance)
    info["segment_lengths_m"] = lengths
    files.write_csv(out, tables.markers_to_table(markers))
    files.write_json(meta, info)


def _no_plate(recording) -> str:
    """What a file without plates holds instead, and how to declare its plates."""
    from pipeline.readers.mot import guess_plates

    loose = guess_plates(list(recording.analog or {}))[1] if recording.provenance.format == "mot" else ()
    if not loose:
        return "none"
    return (f"none: {len(loose)} columns look like forces but match no plate naming ({', '.join(loose)}); "
            "declare which columns are one plate's force, point and torque with an OpenSim ExternalLoads "
            ".xml named under forces:, or a plates: mapping of the trial in subject.yaml")


def _combine_plates(recordings, paths):
    """Plates of several files (Qualisys writes one file per plate) on one clock,
    and the file each plate came from (by plate name)."""
    first = recordings[0].forces
    plates, sources = [], []
    for recording, path in zip(recordings, paths):
        forces = recording.forces
        if forces is None or not forces.plates:
            raise InputError(path, "force plates", "at least one force plate in this file", _no_plate(recording))
        if len(forces.time_s) != len(first.time_s) or not np.allclose(forces.time_s, first.time_s):
            raise InputError(path, "force time", f"the same samples as {paths[0].name}")
        plates.extend(forces.plates)
        sources.extend([path] * len(forces.plates))
    names = [plate.name for plate in plates]
    if len(set(names)) != len(names):
        plates = [replace(p, name=f"{p.name}_{i + 1}") for i, p in enumerate(plates)]
    combined = ForcePlates(time_s=first.time_s, plates=tuple(plates), vertical_axis=first.vertical_axis)
    return combined, {plate.name: path for plate, path in zip(plates, sources)}


def _check_plates(plates, sources):
    """Plausibility gates on the plates a trial uses, each error naming its file."""
    for plate in plates.plates:
        one = ForcePlates(plates.time_s, (plate,), plates.vertical_axis)
        try:
            unusual = plausibility.check_plate_samples(one)
            plausibility.check_cop_on_plate(one)
        except InputError as error:
            raise error.with_file(sources[plate.name]) from None
        if unusual:
            warn(sources[plate.name], "force", unusual)


def ingest_forces(*, subject, trial, out, meta, cop_threshold_n=COP_THRESHOLD_N):
    from pipeline.readers import read_forces

    document, entry, folder = _trial(subject, trial)
    if "forces" not in entry:
        raise InputError(subject, f"trials.{trial}.forces", "a force file")
    paths = [folder / name for name in _file_list(entry["forces"])]
    wanted = entry.get("plates")
    declared = None
    if isinstance(wanted, dict):             # a column mapping: these plates, no naming guessed
        declared = [PlateColumns.from_identifiers(name, **columns) for name, columns in wanted.items()]
        wanted = None
    recordings = [read_forces(path, cop_min_force_n=cop_threshold_n, plate_columns=declared) for path in paths]
    plates, sources = _combine_plates(recordings, paths)
    if wanted:
        missing = sorted(set(wanted) - {p.name for p in plates.plates})
        if missing:
            raise InputError(paths[0], f"plates: {missing[0]}", "a plate name in the file",
                             ", ".join(p.name for p in plates.plates))
        plates = ForcePlates(plates.time_s, tuple(p for p in plates.plates if p.name in wanted), plates.vertical_axis)
    _check_rate(plates.rate_hz, entry.get("force_rate_hz"), file=paths[0], field="force rate")
    axis = document.get("lab", {}).get("vertical_axis")
    if axis is not None:
        plates = ForcePlates(plates.time_s, plates.plates, AXIS_INDEX[axis])
    _check_plates(plates, sources)
    info = tables.plates_meta(plates, recordings[0].provenance)
    info["files"] = [{"path": str(r.provenance.path), "sha256": r.provenance.sha256} for r in recordings]
    # an ExternalLoads file declares the plates of the .mot it names: both are inputs
    info["files"] += [{"path": str(path), "sha256": files.sha256_of(path)} for path in paths
                      if path.suffix.lower() == ".xml"]
    files.write_csv(out, tables.plates_to_table(plates))
    files.write_json(meta, info)
