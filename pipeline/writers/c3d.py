"""C3D files: a Recording and its plates' calibration in, an ezc3d object out (pure; the adapter writes it).

What the file holds (C3D User Guide, c3d.org; checked against BTK's real files
Gait.c3d, FunctionalWalk.c3d and PiG_Motion-FlatFoot-Hole.c3d):

- Float storage (``POINT:SCALE`` < 0). Markers in mm (``POINT:UNITS mm``);
  the residual word is -1 for a gap, else ``point_residual_mm`` in steps of
  |POINT:SCALE| = 0.1 mm; ``POINT:Y_SCREEN +Z`` when the lab is Z up.
- Analog channels as ADC counts times ``ANALOG:SCALE`` (ezc3d stores value /
  SCALE and the readers multiply back), ``OFFSET`` 0 (a signed converter),
  ``GEN_SCALE`` 1, ``FORMAT SIGNED``, ``BITS`` from the plate's ADC.
- ``FORCE_PLATFORM`` TYPE 2: channels Fx Fy Fz [N] and Mx My Mz [N mm] about
  the transducer origin, plate frame, the load on the plate; SCALE N/count and
  N mm/count from the diagonal of the plate's calibration. TYPE 4: the six ADC
  voltages (UNITS V, SCALE V/count) and ``CAL_MATRIX`` (6 x 6 per plate,
  column order, rows N/V and N mm/V) with loads = CAL_MATRIX . volts.
  ``CORNERS`` and ``ORIGIN`` in mm as pipeline/readers/plates.py reads them;
  ``ZERO`` the first frames if the plate is unloaded there, else (0, 0).
- ``MANUFACTURER`` names this program (no vendor is claimed): COMPANY
  ``wobblingmass``, SOFTWARE the caller's ``software``.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from pipeline.errors import InputError
from pipeline.readers.plates import COP_MIN_FORCE_N, plate_rotation
from pipeline.recording import ForcePlate, Recording

LOADS = ("Fx", "Fy", "Fz", "Mx", "My", "Mz")          # channel order of C3D TYPE 2/4
MM_PER_M = 1000.0
POINT_SCALE = -0.1            # float storage; residuals in 0.1 mm steps
ZERO_FRAMES = 10              # baseline frames announced when the plate is empty there


@dataclass(frozen=True)
class PlateCalibration:
    """What a C3D file holds of one force plate besides its samples.

    corners_m (4, 3) [m] lab frame, C3D quadrant order (pipeline/readers/plates.py);
    origin_m (3,) [m] plate frame, from the transducer origin to the centre of
    the working surface (FORCE_PLATFORM:ORIGIN); load_per_volt (6, 6): loads
    [N, N, N, N m, N m, N m] = load_per_volt @ ADC input [V] (its diagonal
    gives TYPE 2's SCALE, the whole matrix TYPE 4's CAL_MATRIX);
    volts_per_count [V] the ADC step; adc_bits the ADC's word (ANALOG:BITS).
    The file stores these as 32-bit floats in mm and N mm: values already on
    that grid are written exactly.
    """

    corners_m: np.ndarray
    origin_m: np.ndarray
    load_per_volt: np.ndarray
    volts_per_count: float
    adc_bits: int = 16

    def __post_init__(self):
        shapes = {"corners_m": (4, 3), "origin_m": (3,), "load_per_volt": (6, 6)}
        for name, shape in shapes.items():
            value = np.asarray(getattr(self, name), float)
            if value.shape != shape or not np.all(np.isfinite(value)):
                raise InputError(None, name, f"finite values of shape {shape}", value.shape)
            object.__setattr__(self, name, value)
        if not (np.isfinite(self.volts_per_count) and self.volts_per_count > 0):
            raise InputError(None, "volts_per_count", "a positive ADC step [V]", self.volts_per_count)
        if int(self.adc_bits) != self.adc_bits or not 8 <= self.adc_bits <= 24:
            raise InputError(None, "adc_bits", "an integer between 8 and 24", self.adc_bits)


def transducer_loads(force_n, moment_nm, /, *, reference_m, corners_m, origin_m) -> np.ndarray:
    """(n, 6) loads on the plate [N, N m]: force, then moment about the
    transducer origin, both in the plate frame (the C3D TYPE-2 channels).

    force_n (n, 3) [N] and moment_nm (n, 3) [N m] are the force on the
    subject and its moment about ``reference_m`` ((3,) or (n, 3) [m]), lab
    frame; corners_m and origin_m as :class:`PlateCalibration` holds them. The
    inverse of :func:`pipeline.readers.plates.plate_from_transducer`.
    """
    F = -np.asarray(force_n, float)                    # the subject pushes the plate
    M = -np.asarray(moment_nm, float)
    R = plate_rotation(corners_m)
    transducer = np.asarray(corners_m, float).mean(axis=0) - R @ np.asarray(origin_m, float)
    # moment transfer M_A = M_B + (B - A) x F from the reference to the transducer
    m_transducer = M + np.cross(np.asarray(reference_m, float) - transducer, F)
    return np.column_stack([F @ R, m_transducer @ R])


def plate_loads(plate: ForcePlate, /, *, calibration: PlateCalibration) -> np.ndarray:
    """(n, 6) transducer loads [N, N m] of a Recording's plate, as the file stores them."""
    if plate.moment_reference_m is None:
        raise InputError(None, f"{plate.name} moment_reference_m",
                         "the point the moments are about (to move them to the transducer)")
    if plate.corners_m is None or not np.allclose(plate.corners_m, calibration.corners_m, atol=1e-9):
        raise InputError(None, f"{plate.name} corners_m", "the corners of its plate calibration",
                         None if plate.corners_m is None else np.round(plate.corners_m, 4).tolist())
    return transducer_loads(plate.force_n, plate.moment_nm, reference_m=plate.moment_reference_m,
                            corners_m=calibration.corners_m, origin_m=calibration.origin_m)


def _float(value):
    return {"type": 4, "value": np.asarray(value, float), "description": "", "is_locked": False}


def _int(value):
    return {"type": 2, "value": np.asarray(value, int), "description": "", "is_locked": False}


def _char(values):
    return {"type": -1, "value": list(values), "description": "", "is_locked": False}


def _set(c3d, group, name, entry):
    params = c3d["parameters"]
    if group not in params:
        params[group] = {"__METADATA__": {"DESCRIPTION": "", "IS_LOCKED": False}}
    params[group][name] = entry


def _frames(recording: Recording):
    markers, forces = recording.markers, recording.forces
    if markers is None or len(markers.time_s) < 2:
        raise InputError(None, "markers", "marker data of at least two frames (C3D frames are "
                         "marker frames)")
    rate = markers.rate_hz
    first = markers.time_s[0] * rate
    if abs(first - round(first)) > 1e-6 or round(first) < 0:
        raise InputError(None, "markers time_s", "a start at a whole frame k / rate, k >= 0",
                         f"{markers.time_s[0]:g} s")
    if not np.allclose(markers.time_s, (round(first) + np.arange(len(markers.time_s))) / rate,
                       atol=1e-9):
        raise InputError(None, "markers time_s", "a uniform frame clock")
    if forces is None:
        return rate, int(round(first)), None
    ratio = forces.rate_hz / rate
    n = len(markers.time_s)
    if abs(ratio - round(ratio)) > 1e-9 or len(forces.time_s) != round(ratio) * n \
            or abs(forces.time_s[0] - markers.time_s[0]) > 1e-9:
        raise InputError(None, "forces time_s", f"{round(ratio) if ratio >= 1 else 'k'} x {n} samples "
                         "from the first marker frame (C3D keeps analog samples per frame)",
                         f"{len(forces.time_s)} at {forces.rate_hz:g} Hz from {forces.time_s[0]:g} s")
    return rate, int(round(first)), int(round(ratio))


def c3d_object(recording: Recording, /, *, plates=(), plate_type=2, point_residual_mm=0.5,
               software="pipeline.writers"):
    """The ezc3d object of ``recording`` (markers, and force plates described
    by ``plates``: one :class:`PlateCalibration` per ForcePlate, same order
    and corners). software: the program named in MANUFACTURER:SOFTWARE.

    plate_type 2 or 4, for every plate (a file mixing both would need a
    CAL_MATRIX slot for its TYPE-2 plates, which readers treat differently).
    """
    import ezc3d

    if recording.analog:
        raise InputError(None, "analog", "no unassigned analog channels (the writers write markers "
                         "and plates)", ", ".join(recording.analog))
    rate, first, ratio = _frames(recording)
    markers = recording.markers
    c3d = ezc3d.c3d()
    c3d["header"]["points"]["first_frame"] = first
    params = c3d["parameters"]
    params["POINT"]["RATE"]["value"] = np.array([rate])
    params["POINT"]["LABELS"]["value"] = list(markers.labels)
    params["POINT"]["DESCRIPTIONS"]["value"] = ["" for _ in markers.labels]
    params["POINT"]["UNITS"]["value"] = ["mm"]
    params["POINT"]["SCALE"]["value"] = np.array([POINT_SCALE])
    if markers.vertical_axis is not None:
        screen_x = "XYZ"[(markers.vertical_axis + 1) % 3]
        _set(c3d, "POINT", "X_SCREEN", _char([f"+{screen_x}"]))
        _set(c3d, "POINT", "Y_SCREEN", _char([f"+{'XYZ'[markers.vertical_axis]}"]))
    if not (np.isfinite(point_residual_mm) and 0 <= point_residual_mm <= 25.0):
        raise InputError(None, "point_residual_mm", "a residual 0-25 mm (one byte of 0.1 mm)",
                         point_residual_mm)
    xyz = np.transpose(markers.positions_m, (2, 1, 0)) * MM_PER_M          # (3, m, n)
    gap = np.isnan(xyz).any(axis=0)
    points = np.ones((4,) + xyz.shape[1:])
    points[:3] = np.where(gap, 0.0, xyz)                                  # a gap's coordinates are 0
    c3d["data"]["points"] = points
    c3d["data"]["meta_points"] = {"residuals": np.where(gap, -1.0, point_residual_mm)[None],
                                  "camera_masks": np.zeros((7,) + gap.shape, bool)}
    _analog(c3d, recording, plates, plate_type, rate * (ratio or 1))
    _set(c3d, "MANUFACTURER", "COMPANY", _char(["wobblingmass"]))
    _set(c3d, "MANUFACTURER", "SOFTWARE", _char([software]))
    return c3d


def _analog(c3d, recording, plates, plate_type, analog_rate_hz):
    params = c3d["parameters"]
    forces = recording.forces
    calibrations = tuple(plates)
    n_plates = 0 if forces is None else len(forces.plates)
    if len(calibrations) != n_plates:
        raise InputError(None, "plates", f"one PlateCalibration per force plate ({n_plates})", len(calibrations))
    if plate_type not in (2, 4):
        raise InputError(None, "plate_type", "2 or 4", plate_type)
    params["ANALOG"]["RATE"]["value"] = np.array([analog_rate_hz])
    if n_plates == 0:
        c3d["data"]["analogs"] = np.zeros((1, 0, len(recording.markers.time_s)))
        return
    labels, descriptions, units, scale, values, corners, origin, cal = [], [], [], [], [], [], [], []
    for k, (plate, calibration) in enumerate(zip(forces.plates, calibrations), start=1):
        loads = plate_loads(plate, calibration=calibration)      # (n, 6) N, N m, plate frame
        step = calibration.volts_per_count
        if plate_type == 2:
            rows = np.array([1, 1, 1, MM_PER_M, MM_PER_M, MM_PER_M])
            values.append(loads * rows)                         # N and N mm
            scale += list(np.diag(calibration.load_per_volt) * rows * step)
            units += ["N"] * 3 + ["Nmm"] * 3
        else:
            values.append(loads @ np.linalg.inv(calibration.load_per_volt).T)     # volts at the ADC
            scale += [step] * 6
            units += ["V"] * 6
        values[-1] = _as_counts(values[-1], np.asarray(scale[-6:]))
        labels += [f"{name}{k}" for name in LOADS]
        descriptions += [f"plate {k} {name}" for name in LOADS]
        corners.append(calibration.corners_m.T * MM_PER_M)
        origin.append(calibration.origin_m * MM_PER_M)
        cal.append(calibration.load_per_volt * np.array([1, 1, 1, MM_PER_M, MM_PER_M, MM_PER_M])[:, None])
    params["ANALOG"]["LABELS"]["value"] = labels
    params["ANALOG"]["DESCRIPTIONS"]["value"] = descriptions
    params["ANALOG"]["UNITS"]["value"] = units
    params["ANALOG"]["SCALE"]["value"] = np.asarray(scale, float)
    params["ANALOG"]["OFFSET"]["value"] = np.zeros(len(labels), int)
    params["ANALOG"]["GEN_SCALE"]["value"] = np.array([1.0])
    params["ANALOG"]["FORMAT"] = _char(["SIGNED"])
    params["ANALOG"]["BITS"] = _int([max(int(c.adc_bits) for c in calibrations)])
    c3d["data"]["analogs"] = np.concatenate(values, axis=1).T[None]
    fp = params["FORCE_PLATFORM"]
    fp["USED"]["value"] = np.array([n_plates])
    fp["TYPE"]["value"] = np.full(n_plates, plate_type)
    fp["ZERO"]["value"] = np.array(_zero_frames(forces, len(recording.markers.time_s)))
    fp["CORNERS"] = _float(np.stack(corners, axis=-1))                      # (3, 4, plates)
    fp["ORIGIN"] = _float(np.stack(origin, axis=-1))                        # (3, plates)
    fp["CHANNEL"] = _int(np.arange(1, 6 * n_plates + 1).reshape(n_plates, 6).T)
    if plate_type == 4:                                 # TYPE 2 files carry none (FunctionalWalk.c3d)
        fp["CAL_MATRIX"] = _float(np.stack(cal, axis=-1))                   # (6, 6, plates)


def _as_counts(values, scale):
    """Values on the ADC's grid (a quantised recording) rounded onto it, so the
    file stores integer counts as a converter does; others stay as they are
    (float storage holds them to 2**-24)."""
    counts = values / scale
    if np.all(np.abs(counts - np.rint(counts)) < 1e-6):
        return np.rint(counts) * scale
    return values


def _zero_frames(forces, n_frames):
    """FORCE_PLATFORM:ZERO: the first frames as baseline when every plate is
    unloaded there (|F| < the COP threshold), else (0, 0), "no baseline"."""
    per_frame = len(forces.time_s) // n_frames
    frames = min(ZERO_FRAMES, n_frames)
    span = slice(0, frames * per_frame)
    empty = all(np.all(np.linalg.norm(p.force_n[span], axis=1) < COP_MIN_FORCE_N) for p in forces.plates)
    return [1, frames] if empty else [0, 0]
