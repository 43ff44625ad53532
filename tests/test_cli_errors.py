"""Bad input through the command line: one line naming file and field, exit 2,
no traceback, and nothing half-written in the output folder. The commands run in this
process through the same entry (tests/support/cli.py); one case also through a real
interpreter, so the exit status a shell sees is checked too."""
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from tests.support.cli import run_pipeline
from tests.support.synthetic_subject import (add_opensim_landing, edit_subject, landing_trial, write_forces_mot,
                                             write_subject, write_trc)


run = run_pipeline


def run_interpreter(*args):
    return subprocess.run([sys.executable, "-m", "pipeline", *map(str, args)], capture_output=True, text=True)


def assert_one_line_error(result, *fragments):
    assert result.returncode == 2, result.stderr
    # "note:" lines carry what does not fit on the error line (a file's full label list)
    lines = [line for line in result.stderr.strip().splitlines() if not line.startswith("note: ")]
    assert len(lines) == 1, result.stderr          # one line, so no traceback
    assert lines[0].startswith("error: ")
    for fragment in fragments:
        assert fragment in lines[0], lines[0]


def assert_nothing_written(folder):
    assert not any(Path(folder).rglob("*")), list(Path(folder).rglob("*"))


@pytest.fixture
def subject(tmp_path):
    """The synthetic subject with its landing as OpenSim TRC + MOT files, so each
    test can rewrite them with one thing wrong."""
    write_subject(tmp_path / "raw", name="s01")
    folder = tmp_path / "raw" / "s01"
    add_opensim_landing(folder, "land01")
    return folder


def ingest_markers(folder, trial, out):
    return run("ingest-markers", "--subject", folder / "subject.yaml", "--trial", trial,
               "--out", out / "markers_raw.csv", "--meta", out / "markers_raw.json")


@pytest.mark.parametrize("name, content, field", [
    ("empty.trc", "", "file"),
    ("truncated.trc", "PathFileType\t4\t(X/Y/Z)\tx.trc\nDataRate\tCameraRate\tNumFrames\n", ""),
    ("data.xyz", "1 2 3\n", "format"),
])
def test_inspect_rejects_bad_files(tmp_path, name, content, field):
    path = tmp_path / name
    path.write_text(content)
    assert_one_line_error(run("inspect", path), name, field)


def test_a_shell_sees_exit_status_2_and_one_line(tmp_path):
    path = tmp_path / "empty.trc"
    path.write_text("")
    assert_one_line_error(run_interpreter("inspect", path), "empty.trc", "file")


def test_marker_named_in_subject_but_missing_from_file(subject, tmp_path):
    edit_subject(subject, lambda d: d["landmarks"].update(knee="R_KNEE_MISSING"))
    out = tmp_path / "out"
    assert_one_line_error(ingest_markers(subject, "land01", out), "land01.trc", "landmarks.knee", "R_KNEE_MISSING")
    assert_nothing_written(out) if out.exists() else None


def test_all_nan_marker(subject, tmp_path):
    truth = landing_trial()
    positions = truth["positions_m"].copy()
    positions[:, truth["labels"].index("KNEE"), :] = np.nan
    write_trc(subject / "land01.trc", truth["time_s"], truth["labels"], positions)
    out = tmp_path / "out"
    assert_one_line_error(ingest_markers(subject, "land01", out), "land01.trc", "landmarks.knee", "KNEE", "not a gap")
    assert not (out / "markers_raw.csv").exists()


def test_non_monotonic_time(subject, tmp_path):
    truth = landing_trial()
    path = write_trc(subject / "land01.trc", truth["time_s"], truth["labels"], truth["positions_m"])
    lines = path.read_text().splitlines()
    first = lines.index("") + 1                                     # the first data row
    lines[first + 10], lines[first + 11] = lines[first + 11], lines[first + 10]   # frames 11 and 12 swapped
    path.write_text("\n".join(lines) + "\n")
    result = ingest_markers(subject, "land01", tmp_path / "out")
    assert_one_line_error(result, "land01.trc", "ime")


def test_rate_other_than_declared(subject, tmp_path):
    edit_subject(subject, lambda d: d["trials"]["land01"].update(marker_rate_hz=200.0))
    result = ingest_markers(subject, "land01", tmp_path / "out")
    assert_one_line_error(result, "land01.trc", "marker rate", "200")


def test_mm_and_m_confused(subject, tmp_path):
    truth = landing_trial()
    # the header says mm, but the numbers are metres: every segment comes out 1000x short
    write_trc(subject / "land01.trc", truth["time_s"], truth["labels"], truth["positions_m"] / 1000.0)
    result = ingest_markers(subject, "land01", tmp_path / "out")
    assert_one_line_error(result, "land01.trc", "length", "mm and m confused")


def test_declared_units_differ_from_file(subject, tmp_path):
    edit_subject(subject, lambda d: d["lab"].update(point_units="m"))
    result = ingest_markers(subject, "land01", tmp_path / "out")
    assert_one_line_error(result, "land01.trc", "point units", "mm")


def test_no_touchdown(subject, tmp_path):
    truth = landing_trial()
    flat = np.zeros_like(truth["force_n"])
    write_forces_mot(subject / "land01_forces.mot", truth["force_time_s"], flat, truth["cop_m"])
    out = tmp_path / "out"
    raw = out / "forces_raw.csv", out / "forces_raw.json"
    result = run("ingest-forces", "--subject", subject / "subject.yaml", "--trial", "land01",
                 "--out", raw[0], "--meta", raw[1])
    assert result.returncode == 0, result.stderr
    result = run("forces", "--table", raw[0], "--meta", raw[1], "--out", out / "forces.csv",
                 "--events", out / "events.json")
    assert_one_line_error(result, "land01_forces.mot", "vertical force", "rise above 20 N")
    assert not (out / "forces.csv").exists() and not (out / "events.json").exists()
    assert not list(out.glob(".*.tmp"))


def test_body_mass_missing_everywhere(subject, tmp_path):
    edit_subject(subject, lambda d: d["anthropometry"].pop("body_mass_kg"))
    result = run("body-mass", "--subject", subject / "subject.yaml", "--out", tmp_path / "mass.json")
    assert_one_line_error(result, "subject.yaml", "body mass")
    assert not (tmp_path / "mass.json").exists()


@pytest.mark.parametrize("mass", [0, -70])
def test_body_mass_not_positive(subject, tmp_path, mass):
    edit_subject(subject, lambda d: d["anthropometry"].update(body_mass_kg=mass))
    result = run("body-mass", "--subject", subject / "subject.yaml", "--out", tmp_path / "mass.json")
    assert_one_line_error(result, "subject.yaml", "anthropometry.body_mass_kg", "> 0")


def test_typo_in_subject_key_names_the_key(subject, tmp_path):
    edit_subject(subject, lambda d: d["anthropometry"].update(bodymass_kg=70))
    result = ingest_markers(subject, "land01", tmp_path / "out")
    assert_one_line_error(result, "subject.yaml", "anthropometry.bodymass_kg", "known keys")


def test_unsafe_file_name_is_refused(subject, tmp_path):
    edit_subject(subject, lambda d: d["trials"]["land01"].update(markers="../../etc/passwd"))
    result = ingest_markers(subject, "land01", tmp_path / "out")
    assert_one_line_error(result, "subject.yaml", "trials.land01.markers", "no '..'")


def test_soft_tissue_trials_at_different_rates_are_refused(subject, tmp_path):
    from tests.support.synthetic_subject import impact_test

    slow = impact_test(frequencies_hz=(14.0,), amplitudes_m=(0.005,), rate_hz=200.0)
    write_trc(subject / "shank02.trc", slow["time_s"], slow["labels"], slow["positions_m"])
    out = tmp_path / "out"
    tables, events = [], []
    for trial in ("shank01", "shank02"):
        folder = out / trial
        for command, name in (("ingest-markers", "markers_raw"), ("ingest-forces", "forces_raw")):
            result = run(command, "--subject", subject / "subject.yaml", "--trial", trial,
                         "--out", folder / f"{name}.csv", "--meta", folder / f"{name}.json")
            assert result.returncode == 0, result.stderr
        result = run("forces", "--table", folder / "forces_raw.csv", "--meta", folder / "forces_raw.json",
                     "--out", folder / "forces.csv", "--events", folder / "events.json")
        assert result.returncode == 0, result.stderr
        tables.append(folder / "markers_raw.csv")
        events.append(folder / "events.json")
    result = run("softtissue", "--subject", subject / "subject.yaml", "--segment", "shank",
                 "--trials", "shank01", "shank02", "--markers", *tables, "--events", *events,
                 "--window-s", "0", "0.05", "--spectrum-window-s", "0", "0.5",
                 "--summary", out / "shank.json", "--spectrum", out / "shank.csv", "--figure", out / "shank.png")
    assert_one_line_error(result, "shank02.trc", "marker rate", "240 Hz like the other shank tests")
    assert not (out / "shank.json").exists()


def landing_kinematics(subject, out, *, markers_from_s=None):
    """The landing's stages up to landing_kinematics.json through the command line; the
    markers optionally start only at ``markers_from_s`` (the plate's record stays whole)."""
    if markers_from_s is not None:
        truth = landing_trial()
        keep = truth["time_s"] >= markers_from_s
        write_trc(subject / "land01.trc", truth["time_s"][keep], truth["labels"], truth["positions_m"][keep])
    for command, name in (("ingest-markers", "markers_raw"), ("ingest-forces", "forces_raw")):
        result = run(command, "--subject", subject / "subject.yaml", "--trial", "land01",
                     "--out", out / f"{name}.csv", "--meta", out / f"{name}.json")
        assert result.returncode == 0, result.stderr
    for result in (run("forces", "--table", out / "forces_raw.csv", "--meta", out / "forces_raw.json",
                       "--out", out / "forces.csv", "--events", out / "events.json"),
                   run("markers", "--table", out / "markers_raw.csv", "--meta", out / "markers_raw.json",
                       "--cutoff-search-hz", "2", "30", "--out", out / "markers.csv",
                       "--filled-out", out / "markers_filled.csv", "--quality", out / "markers_quality.json",
                       "--residuals", out / "markers_residuals.csv")):
        assert result.returncode == 0, result.stderr
    return run("kinematics", "--subject", subject / "subject.yaml", "--markers", out / "markers.csv",
               "--filled-markers", out / "markers_filled.csv", "--meta", out / "markers_raw.json",
               "--events", out / "events.json", "--forces", out / "forces.csv",
               "--angles", out / "angles.csv", "--landing", out / "landing_kinematics.json")


def test_flight_too_short_for_the_touchdown_fit_is_refused(subject, tmp_path):
    # touchdown at 0.30 s; the markers start 3.5 samples (240 Hz) before it
    out = tmp_path / "out"
    result = landing_kinematics(subject, out, markers_from_s=0.30 - 3.5 / 240)
    assert_one_line_error(result, "land01.trc", "flight window of", "at least 5 visible marker samples")
    assert not (out / "landing_kinematics.json").exists() and not (out / "angles.csv").exists()


def test_markers_starting_at_touchdown_give_null_velocities_with_a_note(subject, tmp_path):
    import json

    out = tmp_path / "out"
    result = landing_kinematics(subject, out, markers_from_s=0.30 + 0.5 / 240)
    assert result.returncode == 0, result.stderr
    landing = json.loads((out / "landing_kinematics.json").read_text())
    assert landing["com_velocity_touchdown_m_per_s"] == [None, None]
    assert set(landing["angular_velocity_touchdown_deg_per_s"].values()) == {None}
    assert "no flight phase" in landing["touchdown_velocity_fits"]["note"]
    assert landing["first_contact"] == "heel"              # the plate still says how it landed
