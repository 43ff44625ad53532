"""The OpenSim hand-off (processed/<s>/opensim/): files in, OpenSim files out.

``opensim-model``: the subject's parameter file and its landings' markers ->
``model.osim``. ``opensim-trial``: one landing's filtered markers and plates ->
``<trial>_markers.trc``, ``<trial>_grf.mot``, ``<trial>_external_loads.xml``.
``opensim-coordinates``: one simulated landing -> ``<trial>_<variant>_coordinates.mot``.
What each holds and why: :mod:`pipeline.export.opensim`, docs/opensim.md.
Every file is written atomically through :mod:`pipeline.adapters.files`.
"""
from __future__ import annotations

from pathlib import Path

import numpy as np

from pipeline import forces as plate_forces
from pipeline.adapters import files, tables
from pipeline.adapters.forces import corrected_plates
from pipeline.adapters.subject import load_subject
from pipeline.errors import InputError, warn
from pipeline.export import opensim as export
from pipeline.writers import mot, opensim_xml, trc


def _parameters(path):
    from model.files import read_parameter_file

    return read_parameter_file(path)


def _rotation(landing_path):
    document = files.read_json(landing_path)
    try:
        return export.opensim_rotation(document.get("sagittal_frame"))
    except InputError as error:
        raise error.with_file(landing_path) from None


def _markers(table_path, meta_path):
    """Markers (lab frame) of a filtered marker table, labels in the recorded order."""
    table = files.read_csv(table_path)
    labels = [label for label in files.read_json(meta_path)["labels"] if f"{label}_x_m" in table]
    if not labels:
        raise InputError(table_path, "columns", "<label>_x_m, _y_m, _z_m columns of the recorded markers", "none")
    return tables.markers_from_table(table, labels=labels)


def opensim_model(*, subject, params, markers, markers_meta, landing, out):
    """model.osim from the parameter file; each recorded landmark marker at its
    landmark, its lateral position the mean over the landings ``markers``
    (filtered tables, with their meta and landing_kinematics.json, in order)."""
    if not (len(markers) == len(markers_meta) == len(landing)):
        raise InputError(subject, "trials", "one markers.csv, markers_raw.json and landing_kinematics.json per landing",
                         f"{len(markers)}, {len(markers_meta)} and {len(landing)} files")
    model_params = _parameters(params)
    landmarks = load_subject(subject).get("landmarks", {})
    named = export.landmark_markers(landmarks)
    lateral = {name: [] for name in named}
    for table_path, meta_path, landing_path in zip(markers, markers_meta, landing):
        labels, positions = export.with_landmark_markers(_markers(table_path, meta_path), landmarks)
        z = export.to_opensim(positions, _rotation(landing_path))[..., 2]
        for index, label in enumerate(labels):
            if label in lateral:
                lateral[label].extend(z[np.isfinite(z[:, index]), index])
    recorded_markers = {name: (named[name][0], float(np.mean(values))) for name, values in lateral.items() if values}
    try:
        description = export.planar_model(model_params, recorded_markers=recorded_markers)
    except InputError as error:
        raise error.with_file(subject) from None
    text = opensim_xml.model_xml(
        name=model_params.name, gravity_m_per_s2=model_params.gravity_m_per_s2,
        credits=f"Written by the wobblingmass pipeline from {params} (docs/opensim.md)",
        publications="Pain MTG, Challis JH (2006) J Biomech 39:119-124", **description)
    files.write_text(out, text)


def opensim_trial(*, subject, params, markers, markers_meta, landing, forces, forces_meta, cop_threshold_n,
                  trc_out, grf_out, loads_out):
    """One landing's TRC (filtered markers, and the mean of each landmark lumped from
    several), GRF .mot (per plate) and ExternalLoads."""
    rotation = _rotation(landing)
    recorded = _markers(markers, markers_meta)
    labels, positions = export.with_landmark_markers(recorded, load_subject(subject).get("landmarks", {}))
    files_to_write = [(trc_out, trc.trc_text(recorded.time_s, labels, export.to_opensim(positions, rotation),
                                             name=Path(trc_out).name, units="mm"))]
    plates, _, _ = corrected_plates(forces, forces_meta, cop_threshold_n=cop_threshold_n, require_unloaded=False)
    gated = [plate_forces.gate_cop(p, vertical_axis=plates.vertical_axis, cop_threshold_n=cop_threshold_n)
             for p in plates.plates]
    loads = export.plate_loads(gated, vertical_axis=plates.vertical_axis, rotation=rotation)
    try:
        grf_text = mot.mot_text(plates.time_s, mot.grf_columns(loads), name=Path(grf_out).name,
                                in_degrees=False)
    except InputError as error:
        raise error.with_file(forces) from None
    files_to_write.append((grf_out, grf_text))
    try:
        body = export.loaded_body(_parameters(params))
    except InputError as error:
        raise error.with_file(params) from None
    files_to_write.append((loads_out, opensim_xml.external_loads_xml(
        name=Path(loads_out).stem, data_file=Path(grf_out).name,
        forces=export.external_forces([prefix for prefix, *_ in loads], body=body))))
    for path, text in files_to_write:        # every file made before any is written
        files.write_text(path, text)


def opensim_coordinates(*, params, simulation, flags, events, out):
    """A simulated landing as the model's coordinates, in the trial's clock
    (touchdown from events.json): rows up to the first non-finite one (a
    flagged run that failed), with a warning."""
    model_params = _parameters(params)
    table = files.read_csv(simulation)
    sidecar = files.read_json(flags)
    touchdown_s = files.read_json(events).get("touchdown_s")
    if touchdown_s is None:
        raise InputError(events, "touchdown_s", "the landing's touchdown time [s]", "nothing")
    try:
        columns = export.coordinates(model_params, table)
    except InputError as error:
        raise error.with_file(simulation) from None
    finite = np.all([np.isfinite(v) for v in columns.values()], axis=0)
    keep = int(np.argmin(finite)) if not finite.all() else len(finite)
    if keep < 2:
        raise InputError(simulation, "rows", "a simulation with at least two finite rows", f"{keep}")
    if keep < len(finite) or not sidecar.get("ok", True):
        warn(out, "simulation", f"flagged ({'; '.join(sidecar.get('flags', [])) or 'non-finite rows'}); "
             f"{keep} of {len(finite)} rows written")
    time_s = touchdown_s + table["time_from_touchdown_s"].to_numpy(float)[:keep]
    values = export.in_file_units({name: v[:keep] for name, v in columns.items()})
    files.write_text(out, mot.mot_text(time_s, values, name=Path(out).name, in_degrees=True))
