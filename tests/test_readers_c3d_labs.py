"""C3D files real labs write and hostile C3D headers."""
from __future__ import annotations

import struct
from pathlib import Path

import numpy as np
import pytest

from pipeline.errors import InputError
from pipeline.readers import read, read_markers_only
from pipeline.readers.c3d import read_c3d
from tests.support.synthetic_c3d import write_c3d

DATA = Path(__file__).parent / "data"
GAIT = DATA / "btk" / "Gait.c3d"
KISTLER = DATA / "btk" / "ADemo1_rewrite_c3d_pc_integer.c3d"
REALDATA = Path(__file__).parents[2] / "shared" / "realdata"
N = 200


def _six(fx, fy, fz, a, b, c):
    return np.vstack([np.full(N, v, dtype=float) for v in (fx, fy, fz, a, b, c)])


def test_empty_point_units_is_read_as_mm_with_a_note(tmp_path):
    # 4 public sample files have POINT:UNITS = [] (an IndexError before)
    path = write_c3d(tmp_path / "nounits.c3d", analogs=np.zeros((1, N)), analog_units=["V"], point_units=())
    rec = read(path)
    assert rec.markers.positions_m[0, 0, 0] == pytest.approx(0.5)       # 500 "mm"
    assert any("POINT:UNITS empty: mm assumed" in note for note in rec.provenance.notes)


def test_type1_plate_force_cop_and_free_moment(tmp_path):
    # TYPE-1: Fx Fy Fz (on the plate, plate frame), COP x y [mm] from the centre, Tz [N mm]
    path = write_c3d(tmp_path / "type1.c3d", analogs=_six(30.0, -20.0, 700.0, 100.0, -50.0, 5000.0),
                     analog_units=["N", "N", "N", "mm", "mm", "Nmm"], plate_types=[1],
                     channels=[[1, 2, 3, 4, 5, 6]])
    plate = read(path).forces.plates[0]
    assert np.allclose(plate.force_n, [20.0, -30.0, 700.0])          # on the subject, lab frame
    assert np.allclose(plate.cop_m, [0.95, 0.60, 0.0])
    assert np.allclose(plate.free_moment_nm, 5.0)


def test_type3_kistler_plate_matches_its_eight_channels():
    rec = read(KISTLER)
    plate = rec.forces.plates[0]
    import ezc3d
    c3d = ezc3d.c3d(str(KISTLER))
    channels = c3d["parameters"]["FORCE_PLATFORM"]["CHANNEL"]["value"][:, 0].astype(int) - 1
    fz = c3d["data"]["analogs"][0][channels[4:8]].sum(axis=0)
    # plate z points down: the vertical on the subject is minus the plate's Fz sum, up to the file's sign
    assert np.allclose(np.abs(plate.force_n[:, 2]), np.abs(fz))
    assert plate.force_n[:, 2].max() > 600.0 and plate.force_n[:, 2].min() > -30.0
    loaded = plate.force_n[:, 2] > 200.0
    lo, hi = plate.corners_m.min(axis=0), plate.corners_m.max(axis=0)
    assert np.all((plate.cop_m[loaded, :2] >= lo[:2]) & (plate.cop_m[loaded, :2] <= hi[:2]))
    assert any("TYPE 3 (Kistler)" in note for note in rec.provenance.notes)


@pytest.mark.parametrize("force_unit, moment_unit", [("nt", "ntmm"), ("Newtons", "N-M"), ("N", "Nmm"), ("V", "V"),
                                                     ("mV", "mV")])
def test_unit_spellings_real_files_use(tmp_path, force_unit, moment_unit):
    moment = 10.0 if moment_unit.lower() in ("n-m",) else 10_000.0      # 10 N m either way (V: N x mm)
    path = write_c3d(tmp_path / "units.c3d", analogs=_six(0.0, 0.0, 700.0, moment, 0.0, 0.0),
                     analog_units=[force_unit] * 3 + [moment_unit] * 3, plate_types=[2],
                     channels=[[1, 2, 3, 4, 5, 6]], origin_mm=[0.0, 0.0, -40.0])
    plate = read(path).forces.plates[0]
    assert np.allclose(plate.force_n[:, 2], 700.0)
    # M_x = 10 N m about the transducer; lab y = plate x, so the moment shows on lab y
    assert np.allclose(np.abs(plate.moment_nm[:, 1]), 10.0)


def test_metres_spelled_mete(tmp_path):
    path = write_c3d(tmp_path / "mete.c3d", analogs=np.zeros((1, N)), analog_units=["V"], point_units=("mete",))
    assert read(path).markers.positions_m[0, 0, 0] == pytest.approx(500.0)


def test_unknown_force_unit_is_refused(tmp_path):
    path = write_c3d(tmp_path / "lbf.c3d", analogs=_six(0.0, 0.0, 700.0, 0.0, 0.0, 0.0),
                     analog_units=["lbf"] * 3 + ["Nmm"] * 3, plate_types=[2], channels=[[1, 2, 3, 4, 5, 6]])
    with pytest.raises(InputError, match=r"ANALOG:UNITS\[1\]: expected a force unit .* got 'lbf'"):
        read(path)


@pytest.mark.skipif(not (REALDATA / "btk" / "FunctionalWalk.c3d").is_file(), reason="realdata set not present")
def test_type2_plates_labelled_volts_are_read():
    rec = read(REALDATA / "btk" / "FunctionalWalk.c3d")
    assert len(rec.forces.plates) == 3
    total = sum(p.force_n[:, 2] for p in rec.forces.plates)
    assert 600.0 < total.max() < 1500.0                 # a walking adult, in newtons
    assert any("analog UNITS say 'V'" in note for note in rec.provenance.notes)


def test_one_force_sign_per_file_decided_by_the_loaded_plate(tmp_path):
    # plate 1 carries 700 N written as the load on the plate (plate z down: +700 in the file);
    # plate 2 is empty with a -30 N offset, which alone would look like "force on the subject"
    analogs = np.vstack([_six(0.0, 0.0, 700.0, 0.0, 0.0, 0.0), _six(0.0, 0.0, -30.0, 0.0, 0.0, 0.0)])
    path = write_c3d(tmp_path / "two.c3d", analogs=analogs, analog_units=["N"] * 3 + ["Nmm"] * 3 + ["N"] * 3 + ["Nmm"] * 3,
                     plate_types=[2, 2], channels=[[1, 2, 3, 4, 5, 6], [7, 8, 9, 10, 11, 12]])
    rec = read(path)
    loaded, empty = rec.forces.plates
    assert np.allclose(loaded.force_n[:, 2], 700.0)
    assert np.allclose(empty.force_n[:, 2], -30.0)       # same sign applied: the offset stays an offset
    notes = [n for n in rec.provenance.notes if n.startswith("force sign")]
    assert len(notes) == 1 and "once for the file" in notes[0]


def test_a_file_used_for_its_markers_is_not_refused_for_its_plates(tmp_path):
    path = write_c3d(tmp_path / "type7.c3d", analogs=_six(0, 0, 0, 0, 0, 0), analog_units=["N"] * 6,
                     plate_types=[7], channels=[[1, 2, 3, 4, 5, 6]])
    with pytest.raises(InputError, match=r"FORCE_PLATFORM:TYPE\[1\]: expected plate type 1, 2, 3 or 4"):
        read(path)
    rec = read_markers_only(path)
    assert rec.forces is None and rec.markers.labels == ("M1", "M2")


def test_inspect_shows_the_markers_of_a_file_whose_plates_are_unsupported(tmp_path, capsys):
    from pipeline.cli import main

    path = write_c3d(tmp_path / "type7.c3d", analogs=_six(0, 0, 0, 0, 0, 0), analog_units=["N"] * 6,
                     plate_types=[7], channels=[[1, 2, 3, 4, 5, 6]])
    assert main(["inspect", str(path)]) == 0
    out = capsys.readouterr().out
    assert "markers: 2 labels" in out
    assert "force plates: not read (FORCE_PLATFORM:TYPE[1]: expected plate type 1, 2, 3 or 4" in out


def _never_reach_ezc3d(monkeypatch):
    import ezc3d

    def refuse(*args, **kwargs):
        raise AssertionError("ezc3d was asked to read a file whose declared sizes are impossible")
    monkeypatch.setattr(ezc3d, "c3d", refuse)


def test_header_declaring_more_frames_than_the_file_holds_stops_before_ezc3d(tmp_path, monkeypatch):
    data = bytearray(GAIT.read_bytes())
    struct.pack_into("<H", data, 8, 60000)               # last frame: 60000 frames instead of 487
    path = tmp_path / "frames.c3d"
    path.write_bytes(bytes(data))
    _never_reach_ezc3d(monkeypatch)
    with pytest.raises(InputError, match=r"frames: expected 60000 frames of \d+ bytes .* holds 487"):
        read_c3d(path)


def test_header_declaring_many_points_stops_before_ezc3d(tmp_path, monkeypatch):
    data = bytearray(GAIT.read_bytes())
    struct.pack_into("<H", data, 2, 65000)               # 65000 points per frame
    path = tmp_path / "points.c3d"
    path.write_bytes(bytes(data))
    _never_reach_ezc3d(monkeypatch)
    with pytest.raises(InputError, match="frames: expected 487 frames"):
        read_c3d(path)


def test_parameter_with_impossible_dimensions_stops_before_ezc3d(tmp_path, monkeypatch):
    data = bytearray(GAIT.read_bytes())
    i = data.find(b"LABELS")
    while data[i - 2] != len(b"LABELS") or data[i - 1] > 127:
        i = data.find(b"LABELS", i + 1)
    data[i + 6 + 4] = data[i + 6 + 5] = 255              # dimensions 255 x 255 characters
    path = tmp_path / "dims.c3d"
    path.write_bytes(bytes(data))
    _never_reach_ezc3d(monkeypatch)
    with pytest.raises(InputError, match=r"parameter LABELS: expected a value inside the parameter section"):
        read_c3d(path)
