"""The project's plate maths against ezc3d's own (``extract_forceplat_data=True``)
on every real C3D that has plates: the realdata set beside the project when it is
there, else the copies in tests/data. Also: `inspect` reads every real C3D or
gives one line."""
from pathlib import Path

import numpy as np
import pytest

from pipeline.cli import main
from pipeline.readers.c3d import read_c3d

HERE = Path(__file__).parent
REALDATA = HERE.parent.parent / "shared" / "realdata"
ROOT = REALDATA if REALDATA.is_dir() else HERE / "data"
C3D_FILES = sorted(p for p in ROOT.rglob("*") if p.suffix.lower() == ".c3d")
LENGTH_TO_M = {"mm": 1e-3, "m": 1.0}


def _with_plates():
    import ezc3d

    found = []
    for path in C3D_FILES:
        try:
            header = ezc3d.c3d(str(path))["parameters"]["FORCE_PLATFORM"]
        except Exception:
            continue
        if int(np.atleast_1d(header["USED"]["value"])[0] or 0):
            found.append(path)
    return found


PLATE_FILES = _with_plates()


def test_the_real_set_has_plate_types_2_3_and_4():
    """Guards the parametrisation below: without plate files it would test nothing."""
    import ezc3d

    types = {int(t) for p in PLATE_FILES
             for t in np.atleast_1d(ezc3d.c3d(str(p))["parameters"]["FORCE_PLATFORM"]["TYPE"]["value"])}
    assert {2, 4} <= types
    if REALDATA.is_dir():
        assert 3 in types


@pytest.mark.parametrize("path", PLATE_FILES, ids=lambda p: p.name)
def test_plate_forces_moments_and_cop_agree_with_ezc3d(path):
    import ezc3d

    theirs = ezc3d.c3d(str(path), extract_forceplat_data=True)["data"]["platform"]
    ours = read_c3d(path).forces.plates
    assert len(ours) == len(theirs)
    signs = set()
    for mine, other in zip(ours, theirs):
        length = LENGTH_TO_M[other["unit_position"].strip().lower()]
        force = other["force"].T
        up = int(np.argmax(np.abs(np.ptp(force, axis=0))) if np.ptp(force[:, 2]) == 0 else 2)
        peak = np.max(np.abs(force[:, up]))
        sign = float(np.sign(np.dot(mine.force_n[:, up], force[:, up])))
        signs.add(sign)
        assert np.allclose(mine.force_n, sign * force, atol=1e-6 * max(peak, 1.0))
        moment_scale = 1e-3 if other["unit_moment"].strip().lower().endswith("mm") else 1.0
        assert np.allclose(mine.moment_nm, sign * other["moment"].T * moment_scale,
                           atol=1e-6 * max(np.max(np.abs(other["moment"])) * moment_scale, 1.0))
        # COP is defined only where the plate is loaded; compare where both say so
        loaded = np.abs(force[:, up]) > 0.05 * peak
        loaded &= np.all(np.isfinite(mine.cop_m), axis=1)
        if peak > 100.0:
            assert loaded.sum() > 10
        assert np.allclose(mine.cop_m[loaded], other["center_of_pressure"].T[loaded] * length, atol=1e-6)
    assert len(signs) <= 1, "one force sign per file"


@pytest.mark.parametrize("path", C3D_FILES, ids=lambda p: p.name)
def test_inspect_reads_every_real_c3d_or_gives_one_line(path, capsys):
    status = main(["inspect", str(path)])
    out, err = capsys.readouterr()
    if status == 0:
        assert "format: c3d" in out and "Traceback" not in err
    else:
        assert status == 2 and len(err.strip().splitlines()) == 1 and path.name in err


# Kistler 9281E (serial numbers up to 616901): the COP correction coefficients Kistler
# gives for it (BioWare), as collected in the BMClab notebook "KistlerForcePlateCalculation"
# and quoted in ezc3d's issue 253 where ezc3d's port was made; COP in mm.
KISTLER_9281E_PX = [1.1604e-14, -8.39091e-10, -1.44293e-6, -2.85927e-10, 2.05575e-5, -0.113525]
KISTLER_9281E_PY = [1.27251e-14, -3.13238e-10, -3.33888e-6, -6.49641e-10, 1.53937e-5, 1.12624e-1]
SENSORS_MM = (120.0, 200.0, -45.0)        # ORIGIN (a, b, az0): sensor offsets and the surface 45 mm above them


def _kistler_offset(x, y, px, py):
    """What the plate's raw COP is off by (Kistler's polynomial; mm in, mm out)."""
    dx = (px[0] * y ** 4 + px[1] * y ** 2 + px[2]) * x ** 3 + (px[3] * y ** 4 + px[4] * y ** 2 + px[5]) * x
    dy = (py[0] * x ** 4 + py[1] * x ** 2 + py[2]) * y ** 3 + (py[3] * x ** 4 + py[4] * x ** 2 + py[5]) * y
    return dx, dy


def _kistler_channels(force, true_mm, raw_mm, tz_nmm):
    """The eight TYPE-3 channels [N] of a load on the plate (plate frame, N) at ``true_mm`` (plate
    frame, from the surface centre) with free moment ``tz_nmm``, for sensors at SENSORS_MM, whose
    vertical sensors place it at ``raw_mm`` (the error the polynomial corrects lies in how the
    vertical load is shared, so M_x, M_y follow the raw COP; M_z, from the shear sensors, the true)."""
    a, b, az0 = SENSORS_MM
    fx, fy, fz = force
    (x, y), (xr, yr) = true_mm, raw_mm
    # moment about the sensor plane's centre: about the surface centre plus o x F, o = (0, 0, az0)
    mx, my, mz = yr * fz - az0 * fy, -xr * fz + az0 * fx, x * fy - y * fx + tz_nmm
    split = np.linalg.solve(np.array([[1, 1, 1, 1], [b, b, -b, -b], [-a, a, a, -a], [1, -1, 1, -1]], float),
                            np.vstack([fz, mx, my, np.zeros_like(fz)]))
    fx12, fx34 = (fx - mz / b) / 2, (fx + mz / b) / 2
    return np.vstack([fx12, fx34, fy / 2, fy / 2, *split])


def test_kistler_cop_correction_recovers_the_true_cop_as_ezc3d_does(tmp_path):
    """A TYPE-3 plate whose raw COP carries Kistler's calibrated error: the reader's corrected
    COP is the true one and ezc3d's; the free moment is the true one. Tolerance 1 um: the
    channels are stored as float32 (about 1e-7 relative), worth 1e-5 mm of COP at these loads."""
    import ezc3d

    from pipeline.readers.plates import plate_rotation
    from tests.support.synthetic_c3d import CORNERS_MM, write_c3d

    n = 200
    s = np.linspace(0.0, 1.0, n)
    true_x, true_y = -150.0 + 350.0 * s, 60.0 * np.sin(2 * np.pi * s)          # mm, plate frame
    force = (40.0 + 20.0 * s, -30.0 + 0.0 * s, 800.0 + 700.0 * np.sin(np.pi * s))    # N on the plate
    tz = 1500.0                                                                # N mm about plate z
    raw_x, raw_y = true_x.copy(), true_y.copy()
    for _ in range(60):                       # the raw COP r solves r - offset(r) = truth
        dx, dy = _kistler_offset(raw_x, raw_y, KISTLER_9281E_PX, KISTLER_9281E_PY)
        raw_x, raw_y = true_x + dx, true_y + dy
    assert np.max(np.hypot(raw_x - true_x, raw_y - true_y)) > 10.0    # the correction matters (mm)
    path = write_c3d(tmp_path / "kistler.c3d", analogs=_kistler_channels(force, (true_x, true_y), (raw_x, raw_y), tz),
                     analog_units=["N"] * 8, plate_types=[3], channels=[list(range(1, 9))],
                     origin_mm=list(SENSORS_MM),
                     plate_parameters={"FPCOPPOLY": np.array(KISTLER_9281E_PX + KISTLER_9281E_PY)[:, None]})
    recording = read_c3d(path)
    plate = recording.forces.plates[0]
    assert any("FPCOPPOLY applied" in note for note in recording.provenance.notes)
    rotation = plate_rotation(CORNERS_MM * 1e-3)
    truth = CORNERS_MM.mean(axis=0) * 1e-3 + np.column_stack([true_x, true_y, 0 * s]) * 1e-3 @ rotation.T
    assert np.allclose(plate.cop_m, truth, atol=1e-6)
    # free moment on the subject about lab up: the plate's Tz about its z (down), reversed twice
    assert np.allclose(plate.free_moment_nm, tz * 1e-3, atol=1e-6)
    theirs = ezc3d.c3d(str(path), extract_forceplat_data=True)["data"]["platform"][0]
    assert np.allclose(plate.cop_m, theirs["center_of_pressure"].T * 1e-3, atol=1e-6)
    assert np.allclose(-plate.force_n, theirs["force"].T, atol=1e-3)
