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
