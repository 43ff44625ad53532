"""OpenSim ``.mot`` / ``.sto`` tables (pure: columns in, text out).

The header OpenSim 4's STOFileAdapter and Storage read and write::

    <name>
    version=1
    nRows=<n>
    nColumns=<columns including time>
    inDegrees=yes|no
    endheader
    time<tab><column> ...

then one tab-separated row per sample. Two kinds of table use it here:

* ground reaction forces, one plate per prefix in OpenSim's ExternalLoads
  naming (:func:`grf_columns`): ``<prefix>ground_force_v{x,y,z}`` the force on
  the subject [N], ``<prefix>ground_force_p{x,y,z}`` its point of application
  (the centre of pressure) [m], ``<prefix>ground_torque_{x,y,z}`` the torque
  applied with it there (the free moment) [N m], all in the ground frame;
  ``inDegrees=no``;
* model coordinates, as OpenSim's inverse kinematics writes them: rotations in
  degrees, translations (names ending ``_tx``, ``_ty``, ``_tz``) in metres,
  ``inDegrees=yes``.
"""
from __future__ import annotations

from collections.abc import Mapping

import numpy as np

from pipeline.errors import InputError

FORCE = "ground_force_v"
POINT = "ground_force_p"
TORQUE = "ground_torque_"


def mot_text(time_s, columns: Mapping, /, *, name: str, in_degrees: bool, decimals: int = 8) -> str:
    """The text of a .mot/.sto table: ``time`` then ``columns`` ({name: (n,)
    values}, in order). Every value must be finite (OpenSim reads no gaps in
    a motion or a load); decimals: digits after the point."""
    time_s = np.asarray(time_s, dtype=float)
    if len(time_s) < 1 or not np.all(np.diff(time_s) > 0):
        raise InputError(None, "time", "one or more strictly increasing times", "none or a time that does not increase")
    data = [time_s]
    for label, values in columns.items():
        values = np.asarray(values, dtype=float)
        if values.shape != time_s.shape:
            raise InputError(None, label, f"{len(time_s)} values, one per time", values.shape)
        if not np.all(np.isfinite(values)):
            raise InputError(None, label, "finite values (an OpenSim table holds no gaps)",
                             f"{int((~np.isfinite(values)).sum())} NaN or infinite")
        if not label or any(c.isspace() for c in label) or label == "time":
            raise InputError(None, "columns", "column names without whitespace, other than 'time'", repr(label))
        data.append(values)
    table = np.column_stack(data)
    header = [name, "version=1", f"nRows={len(time_s)}", f"nColumns={table.shape[1]}",
              f"inDegrees={'yes' if in_degrees else 'no'}", "endheader", "\t".join(["time", *columns])]
    body = ["\t".join(f"{v:.{decimals}f}" for v in row) for row in table]
    return "\n".join(header + body) + "\n"


def grf_columns(plates, /) -> dict:
    """ExternalLoads columns of each plate: plates is a sequence of (prefix,
    force_n (n, 3) [N], point_m (n, 3) [m], torque_nm (n, 3) [N m]), already in
    the ground frame; the prefix names the plate in the columns (``1_``, ``R_``,
    or empty for a single unnamed plate) and must be unique."""
    columns, prefixes = {}, set()
    for prefix, force_n, point_m, torque_nm in plates:
        if prefix in prefixes:
            raise InputError(None, "plates", "a unique column prefix per plate", repr(prefix))
        prefixes.add(prefix)
        for stem, values in ((FORCE, force_n), (POINT, point_m), (TORQUE, torque_nm)):
            values = np.asarray(values, dtype=float)
            if values.ndim != 2 or values.shape[1] != 3:
                raise InputError(None, f"{prefix}{stem}", "an (n, 3) array", values.shape)
            for axis, component in enumerate("xyz"):
                columns[f"{prefix}{stem}{component}"] = values[:, axis]
    return columns
