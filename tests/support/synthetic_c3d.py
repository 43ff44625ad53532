"""Small C3D files written with ezc3d, for reader cases no public file covers."""
from __future__ import annotations

import numpy as np

# Plate x = lab +y, plate y = lab +x, plate z = lab -z (down); centre (1.0, 0.5, 0) m.
CORNERS_MM = np.array([[1200.0, 800.0, 0.0], [1200.0, 200.0, 0.0], [800.0, 200.0, 0.0], [800.0, 800.0, 0.0]])


def write_c3d(path, *, analogs, analog_units, plate_types=(), channels=None, point_units=("mm",),
              origin_mm=None, corners_mm=None, point_rate_hz=100.0, analog_rate_hz=1000.0, markers=None,
              plate_parameters=None):
    """A C3D with 2 markers (or ``markers`` (4, m, n)) and analog channels
    ``analogs`` (channels, samples) in final units (SCALE 1), and plates of the
    given TYPEs with ``channels`` (per plate, 1-based) and geometry;
    ``plate_parameters``: further FORCE_PLATFORM parameters by name (FPCOPPOLY)."""
    import ezc3d

    analogs = np.asarray(analogs, dtype=float)
    n_frames = int(round(analogs.shape[1] * point_rate_hz / analog_rate_hz))
    c3d = ezc3d.c3d()
    c3d["parameters"]["POINT"]["RATE"]["value"] = [point_rate_hz]
    c3d["parameters"]["POINT"]["UNITS"]["value"] = list(point_units)
    c3d["parameters"]["ANALOG"]["RATE"]["value"] = [analog_rate_hz]
    c3d["parameters"]["ANALOG"]["LABELS"]["value"] = tuple(f"ch{i + 1}" for i in range(len(analogs)))
    c3d["parameters"]["ANALOG"]["UNITS"]["value"] = tuple(analog_units)
    if markers is None:
        markers = np.ones((4, 2, n_frames))
        markers[:3] = np.arange(n_frames)[None, None, :] + 500.0
    c3d["parameters"]["POINT"]["LABELS"]["value"] = tuple(f"M{i + 1}" for i in range(markers.shape[1]))
    c3d["data"]["points"] = markers
    c3d["data"]["analogs"] = analogs[None]
    if plate_types:
        n = len(plate_types)
        corners = np.repeat(np.asarray(CORNERS_MM if corners_mm is None else corners_mm, float).T[:, :, None], n, axis=2)
        origin = np.zeros((3, n)) if origin_mm is None else np.asarray(origin_mm, float).reshape(3, n)
        plates = c3d["parameters"]["FORCE_PLATFORM"]
        plates["USED"]["value"] = np.array([n])                        # ezc3d's own plate maths wants INTs
        plates["TYPE"]["value"] = np.array([int(t) for t in plate_types])
        plates["CHANNEL"] = {"type": 2, "value": np.asarray(channels, int).T, "description": "", "is_locked": False}
        c3d.add_parameter("FORCE_PLATFORM", "CORNERS", corners)
        c3d.add_parameter("FORCE_PLATFORM", "ORIGIN", origin)
        for name, value in (plate_parameters or {}).items():
            c3d.add_parameter("FORCE_PLATFORM", name, value)
    c3d.write(str(path))
    return path
