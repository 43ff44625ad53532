"""Writers: read(write(recording)) is the recording, within the format's resolution.

Resolutions (what the tolerances below are built from):
- C3D stores every value as a 32-bit float: rounding moves a value by at most
  half a unit in the last place, 2**-24 of its magnitude. Markers are mm, plate
  channels N and N mm (TYPE 2) or volts (TYPE 4, then loads = CAL . volts).
  ADC counts are integers below 2**15 and SCALE, CAL_MATRIX, CORNERS and ORIGIN
  are held on float32 values by PlateSpec, so a quantised plate is stored
  exactly; what remains is double-precision arithmetic order.
- QTM TSV prints markers with 3 decimals of mm and plate data with 6 decimals
  (N, N m, mm): half a printed step per printed number.
Derived quantities (COP, free moment) get the channel bounds propagated to
first order through the reader's formulas, doubled to cover second order.
"""
from __future__ import annotations

import hashlib
from dataclasses import replace

import numpy as np
import pytest

from pipeline.adapters.lab_files import write_c3d, write_qtm_trial
from pipeline.errors import InputError
from pipeline.readers import read
from pipeline.synthetic.lab import LabFrame
from pipeline.synthetic.plate import PlateAcquisition, bridge_plate, calibrated_plate
from pipeline.synthetic.realism import LabSetup, lab_recording
from pipeline.writers.c3d import plate_loads
from tests.support import lab_trial

F32 = 2.0 ** -24            # half an ulp, relative
EPS = np.finfo(float).eps
STAMP = "2006-05-04, 10:00:00"
FRAME = LabFrame(yaw_rad=np.radians(97.0), origin_m=(1.2, 0.6, 0.0))


def spec_for(plate_type):
    # centred under the landing on a whole mm, as a surveyed lab has it: with
    # whole-mm sides the corners are exact in C3D's float32 mm and in QTM's
    # 3-decimal mm, so the tests below see only the data's resolution
    centre = np.round(FRAME.to_lab(np.array([[0.06, 0.0]]))[0], 3)
    make = calibrated_plate if plate_type == 2 else bridge_plate
    return make(centre_m=centre, x_axis=(0.0, 1.0, 0.0))


def recording(plate_type, *, quantise=True, seed=7):
    spec = spec_for(plate_type)
    setup = LabSetup(frame=FRAME, plate=spec, lateral_offset_m=lab_trial.LATERAL_M,
                     forces=PlateAcquisition(quantise=quantise))
    trial = lab_trial.landing(standing_s=0.5)
    return lab_recording(trial, setup=setup, rng=np.random.default_rng(seed)).recording, spec


def stored_load_bounds(loads, spec, plate_type):
    """(n, 6) bounds [N, N m] on each load after float32 storage of its channel."""
    if plate_type == 2:
        return F32 * np.abs(loads)
    volts = loads @ np.linalg.inv(spec.load_per_volt).T
    return (F32 * np.abs(volts)) @ np.abs(spec.load_per_volt).T


def derived_bounds(loads, e, spec):
    """Bounds on |force|, |moment about the centre|, |COP| and free moment
    for channel bounds ``e`` (first order, doubled)."""
    F, M, o = loads[:, :3], loads[:, 3:], spec.origin_m
    ex, ey, ez, emx, emy, emz = e.T
    with np.errstate(divide="ignore", invalid="ignore"):
        px = (o[2] * F[:, 0] - M[:, 1]) / F[:, 2]
        py = (M[:, 0] + o[2] * F[:, 1]) / F[:, 2]
        dpx = (abs(o[2]) * ex + emy + np.abs(px) * ez) / np.abs(F[:, 2])
        dpy = (emx + abs(o[2]) * ey + np.abs(py) * ez) / np.abs(F[:, 2])
    force = np.linalg.norm(e[:, :3], axis=1)
    moment = np.linalg.norm(e[:, 3:], axis=1) + np.linalg.norm(o) * force
    free = emz + np.abs(F[:, 1]) * dpx + np.abs(px) * ey + np.abs(F[:, 0]) * dpy + np.abs(py) * ex
    return 2 * force, 2 * moment, 2 * np.hypot(dpx, dpy), 2 * free


def assert_markers_equal(ours, theirs, *, tolerance_m):
    assert theirs.labels == ours.labels
    assert np.allclose(theirs.time_s, ours.time_s, rtol=0, atol=1e-12)
    assert np.array_equal(np.isnan(theirs.positions_m), np.isnan(ours.positions_m))
    ok = ~np.isnan(ours.positions_m)
    assert np.all(np.abs(theirs.positions_m[ok] - ours.positions_m[ok]) <= tolerance_m(ours.positions_m[ok]))


def assert_plates_within(ours, theirs, bounds):
    force, moment, cop, free = bounds
    loaded = np.isfinite(ours.cop_m[:, 0])
    assert np.array_equal(loaded, np.isfinite(theirs.cop_m[:, 0]))
    assert np.all(np.linalg.norm(theirs.force_n - ours.force_n, axis=1) <= force)
    assert np.all(np.linalg.norm(theirs.moment_nm - ours.moment_nm, axis=1) <= moment)
    assert np.all(np.linalg.norm(theirs.cop_m - ours.cop_m, axis=1)[loaded] <= cop[loaded])
    assert np.all(np.abs(theirs.free_moment_nm - ours.free_moment_nm)[loaded] <= free[loaded])
    assert np.all(theirs.free_moment_nm[~loaded] == 0.0)


@pytest.mark.parametrize("plate_type", [2, 4])
def test_c3d_quantised_plate_and_markers_come_back(tmp_path, plate_type):
    rec, spec = recording(plate_type)
    path = write_c3d(tmp_path / "land.c3d", rec, plates=[spec.calibration], plate_type=plate_type)
    back = read(path)
    assert_markers_equal(rec.markers, back.markers, tolerance_m=lambda x: F32 * np.abs(x) + 4 * EPS * np.abs(x))
    assert back.markers.vertical_axis == 2
    assert np.allclose(back.forces.time_s, rec.forces.time_s, rtol=0, atol=1e-12)
    assert back.forces.vertical_axis == 2
    ours, theirs = rec.forces.plates[0], back.forces.plates[0]
    # integer counts are stored exactly: only a few double roundings remain
    loads = plate_loads(ours, calibration=spec.calibration)
    e = 16 * EPS * np.max(np.abs(loads), axis=0) * np.ones_like(loads)
    assert_plates_within(ours, theirs, derived_bounds(loads, e, spec))


@pytest.mark.parametrize("plate_type", [2, 4])
def test_c3d_unquantised_plate_within_float32(tmp_path, plate_type):
    rec, spec = recording(plate_type, quantise=False)
    back = read(write_c3d(tmp_path / "land.c3d", rec, plates=[spec.calibration], plate_type=plate_type))
    ours = rec.forces.plates[0]
    loads = plate_loads(ours, calibration=spec.calibration)
    e = stored_load_bounds(loads, spec, plate_type) + 16 * EPS * np.max(np.abs(loads), axis=0)
    assert_plates_within(ours, back.forces.plates[0], derived_bounds(loads, e, spec))


@pytest.mark.parametrize("plate_type", [2, 4])
def test_c3d_plates_agree_with_ezc3d_plate_maths(tmp_path, plate_type):
    """ezc3d computes force, moment (about the surface centre), COP and Tz on
    its own from the same file: it sees the load on the plate, lab frame, mm.
    Both work in double precision from identical stored numbers."""
    import ezc3d
    rec, spec = recording(plate_type)
    path = write_c3d(tmp_path / "land.c3d", rec, plates=[spec.calibration], plate_type=plate_type)
    platform = ezc3d.c3d(str(path), extract_forceplat_data=True)["data"]["platform"][0]
    ours = read(path).forces.plates[0]
    scale = np.max(np.abs(ours.force_n))
    assert platform["unit_moment"] == "Nmm"
    assert np.allclose(-platform["force"].T, ours.force_n, rtol=0, atol=1e-9 * scale)
    assert np.allclose(-platform["moment"].T / 1000.0, ours.moment_nm, rtol=0, atol=1e-9 * scale)
    loaded = np.isfinite(ours.cop_m[:, 0])
    assert loaded.sum() > 100
    assert np.allclose(platform["center_of_pressure"].T[loaded] / 1000.0, ours.cop_m[loaded], rtol=0, atol=1e-9)
    # ezc3d's Tz is the on-plate moment about the COP as a lab vector; ours is about lab up, on the subject
    assert np.allclose(-platform["Tz"][2][loaded] / 1000.0, ours.free_moment_nm[loaded], rtol=0, atol=1e-9 * scale)


@pytest.mark.parametrize("frame", ["lab", "plate"])
def test_qtm_trial_comes_back_within_printed_digits(tmp_path, frame):
    rec, spec = recording(2)
    paths = write_qtm_trial(tmp_path / "land01.tsv", rec, time_stamp=STAMP, force_frame=frame, plates=[spec])
    assert [p.name for p in paths] == ["land01.tsv", "land01_f_1.tsv"]
    back = read(paths[0])
    assert_markers_equal(rec.markers, back.markers, tolerance_m=lambda x: 0.5e-6 + 4 * EPS * np.abs(x))
    assert back.markers.vertical_axis is None                  # QTM does not declare up
    ours, theirs = rec.forces.plates[0], back.forces.plates[0]
    assert theirs.name == ours.name
    assert np.allclose(back.forces.time_s, rec.forces.time_s, rtol=0, atol=1e-12)
    # each printed number within half a step (6 decimals); plate-frame vectors are
    # rotated into the lab, so a vector's error is at most sqrt(3) half-steps
    half = 0.5e-6 * np.sqrt(3)
    arm = np.linalg.norm(np.nan_to_num(ours.cop_m) - ours.moment_reference_m, axis=1)
    force_bound = np.full(len(ours.force_n), half)
    cop_bound = np.full(len(ours.force_n), half * 1e-3)
    free_bound = 2 * (half + cop_bound * np.linalg.norm(ours.force_n, axis=1) + arm * half)
    assert_plates_within(ours, theirs, (force_bound, force_bound, cop_bound, free_bound))


def test_writers_give_identical_bytes_on_rerun(tmp_path):
    rec, spec = recording(4)
    again, _ = recording(4)                    # the realism layer: same seed, same recording
    assert np.array_equal(rec.forces.plates[0].force_n, again.forces.plates[0].force_n)
    assert np.array_equal(rec.markers.positions_m, again.markers.positions_m, equal_nan=True)
    digests = []
    for run in ("a", "b"):
        c3d = write_c3d(tmp_path / run / "t.c3d", again if run == "b" else rec, plates=[spec.calibration], plate_type=4)
        qtm = write_qtm_trial(tmp_path / run / "t.tsv", rec, time_stamp=STAMP)
        digests.append([hashlib.sha256(p.read_bytes()).hexdigest() for p in (c3d, *qtm)])
    assert digests[0] == digests[1]
    assert not list(tmp_path.rglob(".*.tmp*"))                 # no temporary files left


def test_c3d_layout_follows_the_standard(tmp_path):
    """The parameters a C3D reader relies on, as BTK's real files lay them out."""
    import ezc3d
    rec, spec = recording(4)
    params = ezc3d.c3d(str(write_c3d(tmp_path / "t.c3d", rec, plates=[spec.calibration], plate_type=4)))["parameters"]
    fp, analog = params["FORCE_PLATFORM"], params["ANALOG"]
    assert params["POINT"]["UNITS"]["value"] == ["mm"] and params["POINT"]["SCALE"]["value"][0] < 0
    assert params["POINT"]["RATE"]["value"][0] == 240.0 and analog["RATE"]["value"][0] == 1200.0
    assert fp["TYPE"]["value"].tolist() == [4] and fp["TYPE"]["type"] == 2       # INT, as real files
    assert fp["CAL_MATRIX"]["value"].shape == (6, 6, 1)
    assert fp["ORIGIN"]["value"][2, 0] < 0                  # transducer below the surface
    assert fp["ZERO"]["value"].tolist() == [1, 10]           # flight: the plate is empty there
    assert analog["UNITS"]["value"] == ["V"] * 6
    assert analog["SCALE"]["value"] == pytest.approx([spec.volts_per_count] * 6)
    assert analog["GEN_SCALE"]["value"][0] == 1.0 and analog["OFFSET"]["value"].tolist() == [0] * 6
    # stored counts are integers within the ADC's range
    counts = ezc3d.c3d(str(tmp_path / "t.c3d"))["data"]["analogs"][0] / spec.volts_per_count
    assert np.array_equal(counts, np.rint(counts)) and np.max(np.abs(counts)) < 2 ** 15


@pytest.mark.parametrize("call, field", [
    (lambda p, r, s: write_c3d(p / "t.c3d", r, plates=[s.calibration], plate_type=3), "plate_type"),
    (lambda p, r, s: write_c3d(p / "t.c3d", r, plates=[], plate_type=2), "plates"),
    (lambda p, r, s: write_c3d(p / "t.c3d", r, plates=[replace(s.calibration, corners_m=s.corners_m + 0.1)]),
     "plate1 corners_m"),
    (lambda p, r, s: write_c3d(p / "t.c3d", r, plates=[s.calibration], point_residual_mm=-1), "point_residual_mm"),
    (lambda p, r, s: write_c3d(p / "t.trc", r, plates=[s.calibration]), "path"),
    (lambda p, r, s: write_qtm_trial(p / "t.tsv", r, time_stamp="today"), "time_stamp"),
    (lambda p, r, s: write_qtm_trial(p / "t.tsv", r, time_stamp=STAMP, force_frame="world"), "force_frame"),
])
def test_bad_writer_options_are_one_line_naming_the_option(tmp_path, call, field):
    rec, spec = recording(2)
    with pytest.raises(InputError) as error:
        call(tmp_path, rec, spec)
    assert error.value.field == field
    assert "\n" not in str(error.value)
    assert not list(tmp_path.iterdir())                       # nothing half-written


def test_c3d_keeps_a_clock_that_starts_after_frame_zero(tmp_path):
    """A trial cut from a longer capture starts at frame k: the header's first
    frame carries it, and the reader's time is (k + j) / rate again."""
    rec, spec = recording(2)
    shift_s = 12 / 240.0
    markers = replace(rec.markers, time_s=rec.markers.time_s + shift_s)
    forces = replace(rec.forces, time_s=rec.forces.time_s + shift_s)
    back = read(write_c3d(tmp_path / "t.c3d", replace(rec, markers=markers, forces=forces), plates=[spec.calibration]))
    assert np.allclose(back.markers.time_s, markers.time_s, rtol=0, atol=1e-12)
    assert np.allclose(back.forces.time_s, forces.time_s, rtol=0, atol=1e-12)
