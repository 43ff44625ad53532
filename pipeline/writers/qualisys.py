"""Qualisys QTM TSV exports (pure: markers or one force plate in, bytes out; the adapter writes them).

The layout is the one pipeline/readers/qualisys.py accepts and docs/formats.md
describes: ``KEY<tab>value`` header lines, a column row, tab-separated rows,
CRLF line ends and trailing tabs as QTM writes them. Markers in mm with three
decimals (1 um), forces in N, moments in N m and COP in mm with six decimals.
Forces are the load *on the plate* (QTM's convention, QTM manual "Force data
information"), in the lab frame ("global") or the plate's own ("local").
"""
from __future__ import annotations

import re

import numpy as np

from pipeline.errors import InputError
from pipeline.readers.plates import plate_rotation
from pipeline.readers.qualisys import CORNERS, FORCE_COLUMNS
from pipeline.recording import ForcePlate, Markers

MARKER_DECIMALS = 3      # mm
FORCE_DECIMALS = 6       # N, N m, mm
TIME_STAMP = re.compile(r"\d{4}-\d{2}-\d{2}, \d{2}:\d{2}:\d{2}(\.\d+)?")
FRAMES = {"lab": "Force data in global (lab) coordinates",
          "plate": "Force data in local (force plate) coordinates"}


def _check_stamp(time_stamp: str) -> str:
    """The recording date QTM prints, e.g. "2006-05-04, 10:00:00"; taken from
    the caller, never from the clock, so reruns give the same bytes."""
    if not isinstance(time_stamp, str) or not TIME_STAMP.fullmatch(time_stamp):
        raise InputError(None, "time_stamp", '"YYYY-MM-DD, HH:MM:SS" (a fixed date, not the clock)',
                         repr(time_stamp))
    return time_stamp


def _rate(time_s, field) -> float:
    if len(time_s) < 2:
        raise InputError(None, field, "at least two samples", len(time_s))
    return float(1.0 / np.median(np.diff(time_s)))


def _text(lines) -> bytes:
    return ("\r\n".join(lines) + "\r\n").encode("utf-8")


def marker_export(markers: Markers, /, *, time_stamp: str, n_cameras: int = 8) -> bytes:
    """QTM 3D export: gaps as empty fields (as QTM 2 writes them), mm."""
    stamp = _check_stamp(time_stamp)
    rate = _rate(markers.time_s, "markers time_s")
    labels = list(markers.labels)
    head = ["FILE_VERSION\t2.0.0", f"NO_OF_FRAMES\t{len(markers.time_s)}", f"NO_OF_CAMERAS\t{n_cameras}",
            f"NO_OF_MARKERS\t{len(labels)}", f"FREQUENCY\t{rate:g}", "NO_OF_ANALOG\t0",
            "ANALOG_FREQUENCY\t0", "DESCRIPTION\t--", f"TIME_STAMP\t{stamp}", "DATA_INCLUDED\t3D",
            "MARKER_NAMES\t" + "\t".join(labels) + "\t",
            "TRAJECTORY_TYPES\t" + "\t".join("Measured" for _ in labels) + "\t",
            "Frame\tTime\t" + "\t".join(f"{m} {a}" for m in labels for a in "XYZ") + "\t"]
    mm = markers.positions_m.reshape(len(markers.time_s), -1) * 1000.0
    # one format string per row (a gap's "nan" emptied after): ten times faster than a call per value
    template = "\t".join([f"%.{MARKER_DECIMALS}f"] * mm.shape[1])
    rows = [f"{i + 1}\t{t:.5f}\t" + (template % tuple(row)).replace("nan", "") + "\t"
            for i, (t, row) in enumerate(zip(markers.time_s, mm))]
    return _text(head + rows)


def plate_on_centre(plate: ForcePlate, /):
    """Force and moment *on the plate* about its surface centre, lab frame
    [N, N m], and the centre [m]: what QTM prints (the reader assumes it)."""
    if plate.corners_m is None or plate.moment_reference_m is None:
        raise InputError(None, f"{plate.name} corners_m", "plate corners and the moment's reference point")
    centre = np.asarray(plate.corners_m, float).mean(axis=0)
    force = np.asarray(plate.force_n, float)
    # M_c = M_ref + (ref - c) x F on the subject; the plate feels the opposite
    moment = plate.moment_nm + np.cross(np.asarray(plate.moment_reference_m, float) - centre, force)
    return -force, -moment, centre


def force_export(time_s, plate: ForcePlate, /, *, time_stamp: str, frame: str = "lab",
                 manufacturer: str = "", model: str = "") -> bytes:
    """QTM force export ``<trial>_f_<n>.tsv`` of one plate.

    frame "lab": force on the plate, moment about the surface centre and COP
    in lab axes; "plate": the same in the plate's axes (z down), COP relative to
    the surface centre. The plate's corners are printed in the lab, mm.
    """
    stamp = _check_stamp(time_stamp)
    if frame not in FRAMES:
        raise InputError(None, "force_frame", "'lab' or 'plate'", repr(frame))
    time_s = np.asarray(time_s, float)
    rate = _rate(time_s, "forces time_s")
    force, moment, centre = plate_on_centre(plate)
    cop = np.asarray(plate.cop_m, float)
    if frame == "plate":
        R = plate_rotation(plate.corners_m)
        force, moment, cop = force @ R, moment @ R, (cop - centre) @ R
    corners_mm = np.asarray(plate.corners_m, float) * 1000.0
    head = [f"NO_OF_SAMPLES\t{len(time_s)}", f"FREQUENCY\t{rate:g}", f"TIME_STAMP\t{stamp}",
            f"FIRST_SAMPLE\t{int(round(time_s[0] * rate))}", f"DESCRIPTION\t{FRAMES[frame]}",
            "DATA_INCLUDED\tForce"]
    head += [f"FORCE_PLATE_TYPE\t{manufacturer}"] if manufacturer else []
    head += [f"FORCE_PLATE_MODEL\t{model}"] if model else []
    head += [f"FORCE_PLATE_NAME\t{plate.name}"]
    for name, corner in zip(CORNERS, corners_mm):
        head += [f"FORCE_PLATE_CORNER_{name}_{a}\t{v:.3f}" for a, v in zip("XYZ", corner)]
    side_x = np.linalg.norm(corners_mm[0] - corners_mm[1])
    side_y = np.linalg.norm(corners_mm[0] - corners_mm[3])
    head += [f"FORCE_PLATE_LENGTH\t{side_x:.3f}", f"FORCE_PLATE_WIDTH\t{side_y:.3f}",
             "SAMPLE\tTIME\t" + "\t".join(FORCE_COLUMNS) + "\t"]
    # an undefined COP (unloaded plate) is printed as 0, which the reader gates away
    table = np.column_stack([force, moment, np.nan_to_num(cop * 1000.0)])
    first = int(round(time_s[0] * rate))
    rows = [f"{first + i + 1}\t{t:.6f}\t" + "\t".join(f"{v:.{FORCE_DECIMALS}f}" for v in row) + "\t"
            for i, (t, row) in enumerate(zip(time_s, table))]
    return _text(head + rows)
