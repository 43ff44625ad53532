"""OpenSim / Motion Analysis ``.trc`` marker files (pure: markers in, text out).

The layout :mod:`pipeline.readers.trc` reads and OpenSim's TRCFileAdapter
writes: ``PathFileType 4 (X/Y/Z) <name>``, the keyword line ``DataRate
CameraRate NumFrames NumMarkers Units OrigDataRate OrigDataStartFrame
OrigNumFrames`` and its values, the label line (each label followed by two
empty fields), the ``X1 Y1 Z1 ...`` line, a blank line, then one row per frame:
frame number, time [s], x y z per marker. Tab-separated. A missing sample is
an empty field (a gap to every TRC reader, OpenSim's included).
"""
from __future__ import annotations

import numpy as np

from pipeline.errors import InputError

UNIT_SCALE = {"mm": 1000.0, "m": 1.0}       # file units per metre


def _rate_hz(time_s) -> float:
    if len(time_s) < 2:
        raise InputError(None, "time_s", "at least two frames (a TRC needs a data rate)", len(time_s))
    steps = np.diff(time_s)
    if not np.all(steps > 0):
        raise InputError(None, "time_s", "strictly increasing times", "a time that does not increase")
    return float(1.0 / np.median(steps))


def trc_text(time_s, labels, positions_m, /, *, name: str, units: str = "mm", decimals: int = 5) -> str:
    """The text of a TRC file.

    time_s (n,) [s]; labels: m unique names, without whitespace; positions_m
    (n, m, 3) [m], NaN where a marker is missing; name: the file name written
    on the first line; units: "mm" (OpenSim's usual) or "m"; decimals: digits
    after the point in those units (5 in mm: 10 nm).
    """
    time_s = np.asarray(time_s, dtype=float)
    positions = np.asarray(positions_m, dtype=float)
    labels = [str(label) for label in labels]
    if units not in UNIT_SCALE:
        raise InputError(None, "units", f"one of {sorted(UNIT_SCALE)}", units)
    if positions.shape != (len(time_s), len(labels), 3):
        raise InputError(None, "positions_m", f"shape (frames, markers, 3) = ({len(time_s)}, {len(labels)}, 3)",
                         positions.shape)
    if len(set(labels)) != len(labels) or any(not label or any(c.isspace() for c in label) for label in labels):
        raise InputError(None, "labels", "unique marker labels without whitespace", labels)
    rate = _rate_hz(time_s)
    n, m = positions.shape[:2]
    lines = [f"PathFileType\t4\t(X/Y/Z)\t{name}",
             "DataRate\tCameraRate\tNumFrames\tNumMarkers\tUnits\tOrigDataRate\tOrigDataStartFrame\tOrigNumFrames",
             f"{rate:.6g}\t{rate:.6g}\t{n}\t{m}\t{units}\t{rate:.6g}\t1\t{n}",
             "Frame#\tTime\t" + "".join(f"{label}\t\t\t" for label in labels).rstrip("\t"),
             "\t\t" + "\t".join(f"X{i + 1}\tY{i + 1}\tZ{i + 1}" for i in range(m)),
             ""]
    positions = np.where(np.isfinite(positions).all(axis=2, keepdims=True), positions, np.nan)  # a gap: all 3 empty
    values = positions.reshape(n, 3 * m) * UNIT_SCALE[units]
    for frame in range(n):
        fields = ["" if not np.isfinite(v) else f"{v:.{decimals}f}" for v in values[frame]]
        lines.append(f"{frame + 1}\t{time_s[frame]:.6f}\t" + "\t".join(fields))
    return "\n".join(lines) + "\n"
