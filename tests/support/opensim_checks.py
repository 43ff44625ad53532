"""OpenSim's own tools run on an export (tests only: the pipeline never imports opensim)."""
from __future__ import annotations

from pathlib import Path

import numpy as np
import opensim as osim


def inverse_kinematics(model_file, markers_file, out_folder, *, labels, riders, start_s=None, end_s=None):
    """OpenSim's InverseKinematicsTool with the exported model on a .trc: the wobbling
    masses' coordinates locked (skin markers do not track soft tissue), each of ``labels``
    a task of weight 1. Returns (RMS marker error per frame [m], the IK motion table)."""
    out_folder = Path(out_folder)
    model = osim.Model(str(model_file))
    for rider in riders:
        for suffix in ("rz", "tx", "ty"):
            model.getCoordinateSet().get(f"{rider}_{suffix}").set_locked(True)
    model.initSystem()
    markers = osim.TimeSeriesTableVec3(str(markers_file))
    times = markers.getIndependentColumn()
    tool = osim.InverseKinematicsTool()
    tool.setModel(model)
    tool.setMarkerDataFileName(str(markers_file))
    tool.set_report_errors(True)
    tool.setStartTime(times[0] if start_s is None else start_s)
    tool.setEndTime(times[len(times) - 1] if end_s is None else end_s)
    tool.setResultsDir(str(out_folder))
    tool.setOutputMotionFileName(str(out_folder / "ik.mot"))
    for label in labels:
        task = osim.IKMarkerTask()
        task.setName(label)
        task.setWeight(1.0)
        tool.getIKTaskSet().cloneAndAppend(task)
    if not tool.run():
        raise RuntimeError(f"InverseKinematicsTool failed on {markers_file}")
    errors = osim.TimeSeriesTable(str(out_folder / "_ik_marker_errors.sto"))
    return np.asarray(errors.getDependentColumn("marker_error_RMS").to_numpy()), \
        osim.TimeSeriesTable(str(out_folder / "ik.mot"))


def replay_error_m(model_file, coordinates_file, table, *, landmarks, rows) -> float:
    """The largest distance [m] between a model marker, with the model posed by the
    coordinates file as OpenSim reads it (degrees for rotations, metres for translations),
    and the simulation table's own ``<landmark>_x_m``, ``_y_m`` at ``rows``."""
    model = osim.Model(str(model_file))
    state = model.initSystem()
    motion = osim.TimeSeriesTable(str(coordinates_file))
    in_degrees = motion.getTableMetaDataAsString("inDegrees") == "yes"
    coordinates = model.getCoordinateSet()
    worst = 0.0
    for row in rows:
        for name in motion.getColumnLabels():
            coordinate = coordinates.get(name)
            value = motion.getDependentColumn(name)[row]
            if in_degrees and coordinate.getMotionType() == osim.Coordinate.Rotational:
                value = np.radians(value)
            coordinate.setValue(state, float(value), False)
        model.assemble(state)
        model.realizePosition(state)
        for landmark in landmarks:
            where = model.getMarkerSet().get(landmark).getLocationInGround(state)
            worst = max(worst, float(np.hypot(where.get(0) - table[f"{landmark}_x_m"].iloc[row],
                                              where.get(1) - table[f"{landmark}_y_m"].iloc[row])))
    return worst


def check_export(subject_folder, out_folder) -> dict:
    """OpenSim's checks of one subject's processed/<s>/opensim/: the model's total mass and
    body count, per landing the RMS marker error of inverse kinematics over all frames [m]
    and the bodies its ExternalLoads load, per simulation the replay error [m]."""
    import pandas as pd

    from model.files import read_parameter_file
    from pipeline.export.opensim import model_landmarks

    subject_folder, out_folder = Path(subject_folder), Path(out_folder)
    folder = subject_folder / "opensim"
    params = read_parameter_file(subject_folder / "model" / "parameters.yaml")
    model = osim.Model(str(folder / "model.osim"))
    state = model.initSystem()
    names = {model.getMarkerSet().get(i).getName() for i in range(model.getMarkerSet().getSize())}
    out = {"mass_kg": model.getTotalMass(state), "bodies": model.getBodySet().getSize(), "ik_rms_m": {},
           "ik_worst_frame_m": {}, "loads_on": {}, "replay_error_m": {}}
    for trc_file in sorted(folder.glob("*_markers.trc")):
        trial = trc_file.name[: -len("_markers.trc")]
        labels = [label for label in osim.TimeSeriesTableVec3(str(trc_file)).getColumnLabels() if label in names]
        (out_folder / trial).mkdir(parents=True, exist_ok=True)
        rms, _ = inverse_kinematics(folder / "model.osim", trc_file, out_folder / trial, labels=labels,
                                    riders=params.plan.riders)
        out["ik_rms_m"][trial] = float(np.sqrt(np.mean(rms ** 2)))
        out["ik_worst_frame_m"][trial] = float(np.max(rms))
        loads = osim.ExternalLoads(str(folder / f"{trial}_external_loads.xml"), True)
        out["loads_on"][trial] = sorted({loads.get(i).get_applied_to_body() for i in range(loads.getSize())})
        loaded = osim.Model(str(folder / "model.osim"))
        loaded.addModelComponent(loads)
        loaded.initSystem()                            # the loads find their .mot and the foot
    landmarks = list(model_landmarks(params.plan))
    for motion in sorted(folder.glob("*_coordinates.mot")):
        table = pd.read_csv(subject_folder / "simulation" / (motion.name[: -len("_coordinates.mot")] + ".csv"))
        rows = range(0, osim.TimeSeriesTable(str(motion)).getNumRows(), 25)
        out["replay_error_m"][motion.name] = replay_error_m(folder / "model.osim", motion, table,
                                                            landmarks=landmarks, rows=rows)
    return out


def assert_export_passes(subject_folder, out_folder, *, ik_bound_m: float) -> dict:
    """check_export's findings against docs/opensim.md's promises: the model's mass is the sum of
    the parameter file's bodies (each bone and wobbling mass a body), inverse kinematics leaves an
    RMS marker error of at most ``ik_bound_m`` on every landing, each ExternalLoads loads the foot,
    and replaying each simulated landing (three variants a landing) puts the landmarks within 1 mm
    of the simulation's own. Returns the findings."""
    import pytest

    from model.files import read_parameter_file

    params = read_parameter_file(Path(subject_folder) / "model" / "parameters.yaml")
    found = check_export(subject_folder, out_folder)
    assert found["mass_kg"] == pytest.approx(sum(b.mass_kg for b in params.plan.bodies.values()), rel=1e-9)
    assert found["bodies"] == len(params.plan.bodies)
    assert found["ik_rms_m"] and all(rms <= ik_bound_m for rms in found["ik_rms_m"].values()), found["ik_rms_m"]
    assert all(bodies == ["foot"] for bodies in found["loads_on"].values()), found["loads_on"]
    assert len(found["replay_error_m"]) == 3 * len(found["ik_rms_m"])
    assert all(error <= 1e-3 for error in found["replay_error_m"].values()), found["replay_error_m"]
    return found
