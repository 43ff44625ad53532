"""The C3D and Qualisys writers on plain data (no generator): read(write(x)) is x
within what the format stores.

The truth is a hand-built landing: two markers (one with a gap) and one plate
carrying a standing load plus an impact, its centre of pressure moving along
the plate and a small free moment. Corners and ORIGIN are whole or binary
fractions of mm, and the calibration gains and cross-talk are binary fractions,
so the plate description is exact in C3D's 32-bit floats; only the samples are
rounded. Tolerances:

- C3D stores each value as a 32-bit float: half an ulp, 2**-24 of the value,
  per stored number. Markers are mm; plate channels N and N mm (TYPE 2) or
  volts (TYPE 4, loads = CAL_MATRIX . volts, so a load's bound is
  |CAL| . 2**-24 |volts|). A rotation into the lab keeps a vector's error
  norm; moving a moment from the transducer to the surface centre adds
  |ORIGIN| times the force's error. Doubled for double-precision arithmetic.
- QTM TSV prints markers with 3 decimals of mm and force, moment and COP with
  6 decimals (N, N m, mm): half a printed step per number, sqrt(3) of it per
  vector.
"""
from __future__ import annotations

import ast
from pathlib import Path

import numpy as np
import pytest

from pipeline.errors import InputError
from pipeline.readers import read
from pipeline.readers.plates import plate_rotation
from pipeline.recording import ForcePlate, ForcePlates, Markers, Provenance, Recording
from pipeline.writers import c3d, qualisys

REPO = Path(__file__).resolve().parents[1]
F32 = 2.0 ** -24
STAMP = "2006-05-04, 10:00:00"
# plate x = lab +y, plate z = lab -z (down); surface centre (1.0, 0.5, 0) m
CORNERS_M = np.array([[1.2, 0.8, 0.0], [1.2, 0.2, 0.0], [0.8, 0.2, 0.0], [0.8, 0.8, 0.0]])
ORIGIN_M = np.array([0.0005, -0.00025, -0.040])
GAINS = np.array([2000.0, 2000.0, 4000.0, 400.0, 400.0, 200.0])     # N/V, N m/V
CROSS_TALK = np.eye(6) + (np.arange(36).reshape(6, 6) % 5 - 2) / 256.0 * (1 - np.eye(6))


def truth():
    rate, per_frame, n = 200.0, 5, 60
    frames = np.arange(n) / rate
    t = np.arange(n * per_frame) / (rate * per_frame)
    positions = np.stack([np.column_stack([1.0 + 0.1 * frames, 0.5 + 0 * frames, 0.9 - 0.3 * frames]),
                          np.column_stack([1.05 + 0 * frames, 0.45 + 0.02 * frames, 0.5 - 0.1 * frames])], axis=1)
    positions[20:24, 1] = np.nan                                        # a gap
    markers = Markers(time_s=frames, positions_m=positions, labels=("KNEE", "ANKLE"), vertical_axis=2)
    impact = 2500.0 * np.sin(np.pi * np.clip(t / 0.15, 0, 1)) ** 2
    force = np.column_stack([-0.1 * impact, 0.05 * impact, 700.0 + impact])    # on the subject
    centre = CORNERS_M.mean(axis=0)
    cop = centre + np.column_stack([0.1 * t - 0.01, -0.02 + 0 * t, 0 * t])
    free = 2.0 * np.sin(9.0 * t)
    moment = np.cross(cop - centre, force) + np.outer(free, [0.0, 0.0, 1.0])  # about the centre
    plate = ForcePlate(name="plate1", force_n=force, moment_nm=moment, cop_m=cop, free_moment_nm=free,
                       corners_m=CORNERS_M, moment_reference_m=centre)
    return Recording(provenance=Provenance(path="", sha256="", format="hand-built"), markers=markers,
                     forces=ForcePlates(time_s=t, plates=(plate,), vertical_axis=2))


def calibration(plate_type):
    matrix = np.diag(GAINS) if plate_type == 2 else GAINS[:, None] * CROSS_TALK
    return c3d.PlateCalibration(corners_m=CORNERS_M, origin_m=ORIGIN_M, load_per_volt=matrix,
                                volts_per_count=20.0 / 2 ** 16, adc_bits=16)


def assert_markers(ours, theirs, bound_m):
    assert theirs.labels == ours.labels
    assert np.allclose(theirs.time_s, ours.time_s, rtol=0, atol=1e-12)
    assert np.array_equal(np.isnan(theirs.positions_m), np.isnan(ours.positions_m))
    ok = ~np.isnan(ours.positions_m)
    assert np.all(np.abs(theirs.positions_m[ok] - ours.positions_m[ok]) <= bound_m(ours.positions_m[ok]))


@pytest.mark.parametrize("plate_type", [2, 4])
def test_c3d_writer_round_trip_within_float32(tmp_path, plate_type):
    rec, cal = truth(), calibration(plate_type)
    path = tmp_path / "land.c3d"
    c3d.c3d_object(rec, plates=[cal], plate_type=plate_type).write(str(path))
    back = read(path)
    assert_markers(rec.markers, back.markers, lambda x: 2 * F32 * np.abs(x * 1000.0) / 1000.0)
    assert np.allclose(back.forces.time_s, rec.forces.time_s, rtol=0, atol=1e-12)
    ours, theirs = rec.forces.plates[0], back.forces.plates[0]
    assert np.allclose(theirs.moment_reference_m, ours.moment_reference_m, rtol=0, atol=1e-12)
    loads = c3d.plate_loads(ours, calibration=cal)                     # (n, 6) as the channels hold them
    if plate_type == 2:
        channel = F32 * np.abs(loads)
    else:
        volts = loads @ np.linalg.inv(cal.load_per_volt).T
        channel = (F32 * np.abs(volts)) @ np.abs(cal.load_per_volt).T
    e_force = np.linalg.norm(channel[:, :3], axis=1)
    e_moment = np.linalg.norm(channel[:, 3:], axis=1) + np.linalg.norm(ORIGIN_M) * e_force
    assert np.all(np.linalg.norm(theirs.force_n - ours.force_n, axis=1) <= 2 * e_force)
    assert np.all(np.linalg.norm(theirs.moment_nm - ours.moment_nm, axis=1) <= 2 * e_moment)
    # COP = centre + (up x M_c) / F_up (no free-moment part): first order in both errors
    arm = np.linalg.norm(ours.cop_m - ours.moment_reference_m, axis=1)
    e_cop = (e_moment + arm * e_force) / np.abs(ours.force_n[:, 2])
    assert np.all(np.linalg.norm(theirs.cop_m - ours.cop_m, axis=1) <= 2 * e_cop)


@pytest.mark.parametrize("frame", ["lab", "plate"])
def test_qualisys_writer_round_trip_within_printed_digits(tmp_path, frame):
    rec = truth()
    plate = rec.forces.plates[0]
    marker_path, force_path = tmp_path / "land01.tsv", tmp_path / "land01_f_1.tsv"
    marker_path.write_bytes(qualisys.marker_export(rec.markers, time_stamp=STAMP))
    force_path.write_bytes(qualisys.force_export(rec.forces.time_s, plate, time_stamp=STAMP, frame=frame))
    back = read(marker_path)
    assert_markers(rec.markers, back.markers, lambda x: 0.5e-6 + 4 * np.finfo(float).eps * np.abs(x))
    theirs = back.forces.plates[0]
    assert theirs.name == plate.name
    assert np.allclose(back.forces.time_s, rec.forces.time_s, rtol=0, atol=1e-12)
    half = 0.5e-6 * np.sqrt(3)                                          # per vector, N or N m
    assert np.all(np.linalg.norm(theirs.force_n - plate.force_n, axis=1) <= 2 * half)
    moment_here = plate.moment_nm + np.cross(plate.moment_reference_m - theirs.moment_reference_m, plate.force_n)
    assert np.all(np.linalg.norm(theirs.moment_nm - moment_here, axis=1) <= 2 * half)
    assert np.all(np.linalg.norm(theirs.cop_m - plate.cop_m, axis=1) <= 2 * half * 1e-3)   # mm printed
    # free moment = M_up - ((COP - centre) x F)_up, first order in the printed errors
    arm = np.linalg.norm(plate.cop_m - plate.moment_reference_m, axis=1)
    e_free = half + arm * half + np.linalg.norm(plate.force_n, axis=1) * half * 1e-3
    assert np.all(np.abs(theirs.free_moment_nm - plate.free_moment_nm) <= 2 * e_free)


def test_plate_calibration_of_the_wrong_shape_is_one_line_naming_the_field():
    with pytest.raises(InputError) as error:
        c3d.PlateCalibration(corners_m=CORNERS_M[:3], origin_m=ORIGIN_M, load_per_volt=np.eye(6),
                             volts_per_count=1e-3)
    assert error.value.field == "corners_m"
    assert "\n" not in str(error.value)


def test_plate_calibration_matrix_is_exact_in_float32():
    """The premise of the bounds above: the plate description is stored without rounding."""
    cal = calibration(4)
    rows = np.array([1, 1, 1, 1000.0, 1000.0, 1000.0])[:, None]
    for value in (cal.corners_m * 1000.0, cal.origin_m * 1000.0, cal.load_per_volt * rows):
        assert np.array_equal(np.float32(value), value)
    assert plate_rotation(CORNERS_M)[:, 2] @ [0, 0, 1] == -1.0          # z into the floor


def imported_modules(path):
    """Every module a file imports, at any depth (a function's late import too)."""
    found = set()
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.Import):
            found |= {alias.name for alias in node.names}
        elif isinstance(node, ast.ImportFrom) and node.module:
            found |= {node.module} | {f"{node.module}.{alias.name}" for alias in node.names}
    return found


def test_writers_know_nothing_of_the_generator_and_nothing_imports_it_from_below():
    """Static check of the layering: the writers import only the shared data
    classes, errors and the readers' format constants; outside the generator
    itself no module of pipeline/ imports pipeline.synthetic."""
    allowed = ("pipeline.errors", "pipeline.recording", "pipeline.readers", "pipeline.writers")
    for path in (REPO / "pipeline" / "writers").glob("*.py"):
        ours = {m for m in imported_modules(path) if m == "pipeline" or m.startswith("pipeline.")}
        assert all(m.startswith(allowed) for m in ours), (path.name, sorted(ours))
    for path in (REPO / "pipeline").rglob("*.py"):
        if "synthetic" in path.relative_to(REPO / "pipeline").parts:
            continue
        upward = {m for m in imported_modules(path) if m.startswith("pipeline.synthetic")}
        assert not upward, (str(path.relative_to(REPO)), sorted(upward))
