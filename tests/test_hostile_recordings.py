"""Wrong plates, wrong clocks, wrong orientations and hand-written YAML that still
read: each either stops with one line naming the file, the field and what was
expected (nothing half-written in processed/, nothing under raw/ changed), or,
when unusual but physical, is kept with a ``warning:`` line. The real OpenCap
drop jumps pass every check unwarned, so no check refuses a real landing.

Most cases are a copy of the real OpenCap subject with one thing changed."""
from __future__ import annotations

import errno
import json
import os
import shutil
from pathlib import Path

import numpy as np
import pytest
import yaml

from pipeline.adapters import files
from pipeline.errors import InputError
from tests.support.workflow import tree_digest
from tests.test_robustness import cli

REPO = Path(__file__).resolve().parents[1]
# the realdata set beside the project (a worktree sits one folder deeper)
REALDATA = next((p / "shared" / "realdata" for p in Path(__file__).resolve().parents[2:4]
                 if (p / "shared" / "realdata").is_dir()), Path(__file__).parents[2] / "shared" / "realdata")


@pytest.fixture
def opencap(tmp_path):
    """raw/opencap-s5 copied into a fresh project (its two real drop jumps)."""
    folder = tmp_path / "raw" / "opencap-s5"
    shutil.copytree(REPO / "raw" / "opencap-s5", folder)
    return folder


def edit_yaml(path, change):
    document = yaml.safe_load(path.read_text())
    change(document)
    path.write_text(yaml.safe_dump(document, sort_keys=False))


def run_forces(capsys, folder, trial, out, *, expect_error=True):
    """ingest-forces, then forces, for one trial; (status, stderr) of the step that
    stopped (or of forces), and the processed folder's file names afterwards."""
    raw_before = tree_digest(folder)
    meta, table = out / trial / "forces_raw.json", out / trial / "forces_raw.csv"
    status, _, err = cli(capsys, "ingest-forces", "--subject", folder / "subject.yaml", "--trial", trial,
                         "--out", table, "--meta", meta)
    if status == 0:
        status, _, err = cli(capsys, "forces", "--table", table, "--meta", meta,
                             "--out", out / trial / "forces.csv", "--events", out / trial / "events.json")
    assert tree_digest(folder) == raw_before, "a stage changed raw/"
    if expect_error:
        lines = [line for line in err.strip().splitlines() if not line.startswith("note: ")]
        assert status == 2 and len(lines) == 1 and lines[0].startswith("error: "), err
        assert not (out / trial / "forces.csv").exists() and not (out / trial / "events.json").exists()
        assert not list(out.rglob(".*.tmp")), "a temporary file was left behind"
        return lines[0]
    assert status == 0, err
    return err


def mot_columns(table, plate, axis):
    return f"{plate}_ground_force_v{axis}"


def rewrite_mot(path, change):
    """Apply ``change(table)`` to the numbers of an OpenCap force MOT (header kept)."""
    import pandas as pd

    lines = path.read_text().splitlines()
    end = next(i for i, line in enumerate(lines) if line.strip() == "endheader") + 1
    columns = lines[end].strip().split("\t")
    table = pd.DataFrame([[float(v) for v in line.split()] for line in lines[end + 1:]], columns=columns)
    change(table)
    body = ["\t".join(f"{v:.8f}" for v in row) for row in table.to_numpy()]
    path.write_text("\n".join(lines[:end + 1] + body) + "\n")


# ---------------------------------------------------------------- the real recordings pass

@pytest.mark.parametrize("trial", ["DJ1", "DJ2"])
def test_the_real_opencap_drop_jumps_pass_every_force_check_unwarned(opencap, tmp_path, capsys, trial):
    shared = REALDATA / "opencap-dropjump"
    if shared.is_dir():          # the shared copy, as published (raw/opencap-s5 holds the same files unmodified)
        for name in (f"{trial}.trc", f"{trial}_forces.mot"):
            shutil.copy(shared / name, opencap / name)
    err = run_forces(capsys, opencap, trial, tmp_path / "processed", expect_error=False)
    assert "warning" not in err


# ---------------------------------------------------------------- plates

def drift(newtons_per_s, *, from_s=0.0, plate="R"):
    """A linear drift of one plate's vertical channel from ``from_s`` on."""
    def change(table):
        ramp = newtons_per_s * np.clip(table["time"] - from_s, 0.0, None)
        table[f"{plate}_ground_force_vy"] = table[f"{plate}_ground_force_vy"] + ramp
    return change


def test_a_plate_zero_drifting_up_through_the_contact_threshold_stops_at_the_slow_touchdown(opencap, tmp_path, capsys):
    # the zero starts drifting at 1.0 s: above 20 N at 1.07 s, before the true touchdown at 1.49 s
    rewrite_mot(opencap / "DJ1_forces.mot", drift(300.0, from_s=1.0))
    line = run_forces(capsys, opencap, "DJ1", tmp_path / "processed")
    assert "DJ1_forces.mot: vertical force: expected a landing's rise from touchdown to half its peak within 150 ms" in line
    assert "the plate zero drifting" in line and "found at 1.067 s" in line


@pytest.mark.parametrize("rate", [52.0, -52.0])
def test_a_plate_zero_drifting_across_the_record_stops(opencap, tmp_path, capsys, rate):
    # 150 N over the 2.9 s record: the baseline window's level is only right at one instant
    rewrite_mot(opencap / "DJ1_forces.mot", drift(rate))
    line = run_forces(capsys, opencap, "DJ1", tmp_path / "processed")
    assert "DJ1_forces.mot: vertical force: expected a" in line and "drift" in line


def test_a_small_drift_is_kept_with_a_warning(opencap, tmp_path, capsys):
    # 16 N over the record: below the contact threshold, the zero still moves by more than 10 N
    rewrite_mot(opencap / "DJ1_forces.mot",
                lambda t: t.__setitem__("R_ground_force_vy", t["R_ground_force_vy"] + 16.0 * t["time"] / t["time"].max()))
    err = run_forces(capsys, opencap, "DJ1", tmp_path / "processed", expect_error=False)
    warnings = [line for line in err.splitlines() if line.startswith("warning: ")]
    assert len(warnings) == 1 and "DJ1_forces.mot: vertical force: the plate zero moves by " in warnings[0]
    # the zero is taken in the baseline window; at the record's start the ramp is that far below it
    events = files.read_json(tmp_path / "processed" / "DJ1" / "events.json")
    window_mid_s = np.mean(events["baseline"]["window_s"])
    end_s = float(files.read_csv(tmp_path / "processed" / "DJ1" / "forces.csv")["time_s"].iloc[-1])
    moved = float(warnings[0].split("moves by ")[1].split(" N")[0])
    assert moved == pytest.approx(-16.0 * window_mid_s / end_s, abs=0.5)


def test_a_saturated_plate_stops_with_its_flat_top(opencap, tmp_path, capsys):
    def clip(table):
        for plate in ("R", "L"):
            table[mot_columns(table, plate, "y")] = table[mot_columns(table, plate, "y")].clip(upper=1000.0)
    rewrite_mot(opencap / "DJ1_forces.mot", clip)
    line = run_forces(capsys, opencap, "DJ1", tmp_path / "processed")
    assert "DJ1_forces.mot: R fy: expected a force that never holds its extreme value for 5 ms" in line
    assert "got 1000 N held for" in line


def test_a_wrong_vertical_axis_names_the_axis_that_carries_the_weight(opencap, tmp_path, capsys):
    edit_yaml(opencap / "subject.yaml", lambda d: d["lab"].update(vertical_axis="z"))
    line = run_forces(capsys, opencap, "DJ1", tmp_path / "processed")
    assert "DJ1_forces.mot: vertical axis: expected the lab axis that carries the weight and the impact ('z'" in line
    assert "along y" in line


# ---------------------------------------------------------------- hand-written YAML

def load(tmp_path, text):
    path = tmp_path / "subject.yaml"
    path.write_text(text)
    with pytest.raises(InputError) as error:
        files.read_yaml(path)
    message = str(error.value)
    assert message.startswith(f"{path}: ") and "\n" not in message
    return message


def test_a_key_given_twice_stops_naming_both_lines(tmp_path):
    message = load(tmp_path, "anthropometry:\n  body_mass_kg: 85\n  height_m: 1.8\n  body_mass_kg: 58\n")
    assert "body_mass_kg (line 4): expected each key once in its mapping" in message
    assert "the first at line 2" in message


def test_a_trial_named_twice_stops(tmp_path):
    message = load(tmp_path, "trials:\n  DJ1: {markers: a.trc}\n  DJ1: {markers: b.trc}\n")
    assert "DJ1 (line 3): expected each key once" in message


def test_a_base_60_number_stays_text_and_the_schema_asks_for_a_number(opencap):
    text = (opencap / "subject.yaml").read_text()
    document = yaml.safe_load(text)
    document.setdefault("anthropometry", {})["body_mass_kg"] = "__MASS__"
    (opencap / "subject.yaml").write_text(yaml.safe_dump(document, sort_keys=False).replace("__MASS__", "1:22"))
    assert files.read_yaml(opencap / "subject.yaml")["anthropometry"]["body_mass_kg"] == "1:22"
    from pipeline.adapters.subject import load_subject
    with pytest.raises(InputError) as error:
        load_subject(opencap / "subject.yaml")
    assert 'anthropometry.body_mass_kg: expected a number, got "1:22"' in str(error.value)


def test_a_quoted_number_is_shown_in_its_quotes(opencap):
    edit_yaml(opencap / "subject.yaml", lambda d: d.setdefault("anthropometry", {}).update(body_mass_kg="82"))
    from pipeline.adapters.subject import load_subject
    with pytest.raises(InputError) as error:
        load_subject(opencap / "subject.yaml")
    assert 'anthropometry.body_mass_kg: expected a number, got "82"' in str(error.value)


def test_an_alias_bomb_stops_at_once(tmp_path):
    # nine levels of nine aliases: 9**9 strings if expanded, about 1 KB of text
    lines = ['a0: &a0 "lol"']
    for level in range(1, 10):
        lines.append(f"a{level}: &a{level} [" + ", ".join([f"*a{level - 1}"] * 9) + "]")
    message = load(tmp_path, "description:\n" + "\n".join("  " + line for line in lines) + "\n")
    assert "expected no YAML aliases (write each value out), got the alias *a0" in message


def test_a_periodic_subject_or_trial_name_is_refused_before_snakemake_sees_it(tmp_path):
    from pipeline.adapters.subject import check_name
    check_name("S01", file="config.yaml", field="subjects.0")
    check_name("a" * 19, file="config.yaml", field="subjects.0")           # 19 repeats: Snakemake accepts it
    with pytest.raises(InputError) as error:
        check_name("s" + "ab" * 20, file="config.yaml", field="subjects.0")
    assert "config.yaml: subjects.0: expected a name that does not end in one run" in str(error.value)
    from snakemake.io import PeriodicityDetector
    assert PeriodicityDetector().is_periodic("s" + "ab" * 20) and not PeriodicityDetector().is_periodic("a" * 19)


# ---------------------------------------------------------------- where results are written

def test_output_folders_at_or_inside_raw_are_refused():
    from pipeline.adapters.subject import check_workflow_config
    base = {"raw_dir": "raw", "processed_dir": "processed", "reports_dir": "reports", "subjects": []}
    check_workflow_config(base, file="c.yaml")
    check_workflow_config({**base, "processed_dir": "raw-derived"}, file="c.yaml")   # a sibling is fine
    for key, value, relation in (("processed_dir", "raw", "which is it"),
                                 ("processed_dir", "raw/processed", "which lies inside it"),
                                 ("reports_dir", ".", "which contains it")):
        with pytest.raises(InputError) as error:
            check_workflow_config({**base, key: value}, file="c.yaml")
        assert str(error.value).startswith(f"c.yaml: {key}: expected a folder apart from raw_dir 'raw'")
        assert relation in str(error.value)


def test_the_config_error_names_the_file_given_on_the_command_line(tmp_path):
    from tests.support.workflow import snakemake
    (tmp_path / "config").mkdir()
    (tmp_path / "config" / "config.yaml").write_text("subjects: [X01]\n")
    (tmp_path / "mine.yaml").write_text("processed_dir: raw\n")
    (tmp_path / "raw").mkdir()
    before = tree_digest(tmp_path / "raw")
    result = snakemake(tmp_path, "-n", "--configfile", tmp_path / "mine.yaml")
    assert result.returncode != 0
    errors = [line for line in result.stderr.splitlines() if line.startswith("error: ")]
    assert errors == [f"error: {tmp_path / 'mine.yaml'}: processed_dir: expected a folder apart from raw_dir 'raw' (recordings "
                      "are never written to), got 'raw', which is it"], result.stderr
    assert tree_digest(tmp_path / "raw") == before


def test_a_full_disk_is_one_line_and_no_partial_file(tmp_path, monkeypatch):
    import os
    real_replace = os.replace

    def full(src, dst):
        raise OSError(errno.ENOSPC, "No space left on device")
    monkeypatch.setattr(os, "replace", full)
    target = tmp_path / "out" / "table.csv"
    import pandas as pd
    with pytest.raises(InputError) as error:
        files.write_csv(target, pd.DataFrame({"a": [1.0, 2.0]}))
    monkeypatch.setattr(os, "replace", real_replace)
    assert str(error.value) == f"{target}: file: expected space to write it, got no space left on device"
    assert not target.exists() and not [p for p in target.parent.iterdir()]


# ---------------------------------------------------------------- one recording, two trials

@pytest.mark.parametrize("copy", [False, True])
def test_one_recording_named_by_two_trials_stops(opencap, copy):
    from pipeline.adapters.subject import load_subject
    if copy:
        shutil.copy(opencap / "DJ1_forces.mot", opencap / "DJ3_forces.mot")
    name = "DJ3_forces.mot" if copy else "DJ1_forces.mot"
    edit_yaml(opencap / "subject.yaml", lambda d: d["trials"]["DJ2"].update(forces=name))
    with pytest.raises(InputError) as error:
        load_subject(opencap / "subject.yaml")
    message = str(error.value)
    assert message.startswith(f"{opencap / 'subject.yaml'}: trials.DJ2.forces: expected a recording of its own")
    assert ("a byte-for-byte copy of 'DJ1_forces.mot'" if copy else "the same file") in message
    assert "of trial DJ1 (sha256 " in message


def test_a_trial_whose_markers_and_forces_share_one_file_is_not_a_duplicate(opencap):
    # one C3D per take carries both: the same file under two keys of one trial is fine
    from pipeline.adapters.subject import check_distinct_recordings
    check_distinct_recordings(opencap / "subject.yaml",
                              {"trials": {"T1": {"markers": "DJ1.trc", "forces": "DJ1.trc"},
                                          "T2": {"markers": "DJ2.trc", "forces": "DJ2.trc"}}})


# ---------------------------------------------------------------- clocks and orientation (markers with forces)

def run_kinematics(capsys, folder, trial, out, *, expect_error=True):
    """The force steps, then markers and kinematics, for one trial; as run_forces."""
    run_forces(capsys, folder, trial, out, expect_error=False)
    d = out / trial
    raw_before = tree_digest(folder)
    status, _, err = cli(capsys, "ingest-markers", "--subject", folder / "subject.yaml", "--trial", trial,
                         "--out", d / "markers_raw.csv", "--meta", d / "markers_raw.json")
    assert status == 0, err
    status, _, err = cli(capsys, "markers", "--table", d / "markers_raw.csv", "--meta", d / "markers_raw.json",
                         "--cutoff-search-hz", "2", "30", "--out", d / "markers.csv",
                         "--filled-out", d / "markers_filled.csv", "--quality", d / "quality.json",
                         "--residuals", d / "residuals.csv")
    assert status == 0, err
    status, _, err = cli(capsys, "kinematics", "--subject", folder / "subject.yaml", "--markers", d / "markers.csv",
                         "--filled-markers", d / "markers_filled.csv", "--meta", d / "markers_raw.json",
                         "--events", d / "events.json", "--forces", d / "forces.csv",
                         "--angles", d / "angles.csv", "--landing", d / "landing_kinematics.json")
    assert tree_digest(folder) == raw_before, "a stage changed raw/"
    if expect_error:
        lines = [line for line in err.strip().splitlines() if not line.startswith("note: ")]
        assert status == 2 and len(lines) == 1 and lines[0].startswith("error: "), err
        assert not (d / "angles.csv").exists() and not (d / "landing_kinematics.json").exists()
        return lines[0]
    assert status == 0, err
    return err


def test_the_real_drop_jump_passes_the_clock_and_orientation_checks_unwarned(opencap, tmp_path, capsys):
    err = run_kinematics(capsys, opencap, "DJ1", tmp_path / "processed", expect_error=False)
    assert "warning" not in err
    result = files.read_json(tmp_path / "processed" / "DJ1" / "landing_kinematics.json")
    assert result["angles_touchdown_deg"]["knee"] == pytest.approx(21.6, abs=0.5)   # the reference value


@pytest.mark.parametrize("force_shift_s, which", [(-0.1, "after"), (0.1, "before")])
def test_marker_and_force_clocks_100_ms_apart_stop(opencap, tmp_path, capsys, force_shift_s, which):
    # shifting the force clock by -100 ms is the markers running 100 ms late
    rewrite_mot(opencap / "DJ1_forces.mot", lambda t: t.__setitem__("time", t["time"] + force_shift_s))
    line = run_kinematics(capsys, opencap, "DJ1", tmp_path / "processed")
    assert "DJ1.trc: touchdown (plate " in line and "expected the foot reaching the ground within 50 ms" in line
    assert f"ms {which} it" in line


def test_clocks_30_ms_apart_are_kept_with_a_warning(opencap, tmp_path, capsys):
    rewrite_mot(opencap / "DJ1_forces.mot", lambda t: t.__setitem__("time", t["time"] - 0.03))
    err = run_kinematics(capsys, opencap, "DJ1", tmp_path / "processed", expect_error=False)
    warnings = [line for line in err.splitlines() if line.startswith("warning: ")]
    assert len(warnings) == 1 and "DJ1.trc: touchdown" in warnings[0] and "ms after the plate's touchdown" in warnings[0]


def test_toe_and_heel_labels_swapped_stop(opencap, tmp_path, capsys):
    def swap(d):
        d["landmarks"]["toe"], d["landmarks"]["heel"] = d["landmarks"]["heel"], d["landmarks"]["toe"]
    edit_yaml(opencap / "subject.yaml", swap)
    line = run_kinematics(capsys, opencap, "DJ1", tmp_path / "processed")
    assert "subject.yaml: landmarks.toe and landmarks.heel: expected the ankle over the rear half of the foot" in line


@pytest.mark.parametrize("axis, off", [("-x", "180 deg"), ("+z", "90 deg")])
def test_a_forward_axis_against_or_across_the_feet_stops(opencap, tmp_path, capsys, axis, off):
    # OpenCap's feet point along +x (y up)
    edit_yaml(opencap / "subject.yaml", lambda d: d["lab"].update(forward_axis=axis))
    line = run_kinematics(capsys, opencap, "DJ1", tmp_path / "processed")
    assert "subject.yaml: lab.forward_axis: expected the direction the feet point" in line
    assert f"got '{axis}', {off} from the feet" in line


def test_the_forward_axis_the_feet_point_along_passes(opencap, tmp_path, capsys):
    edit_yaml(opencap / "subject.yaml", lambda d: d["lab"].update(forward_axis="+x"))
    err = run_kinematics(capsys, opencap, "DJ1", tmp_path / "processed", expect_error=False)
    assert "warning" not in err


def run_body_mass(capsys, folder, out, trials=("DJ1", "DJ2")):
    d = [out / t for t in trials]
    return cli(capsys, "body-mass", "--subject", folder / "subject.yaml",
               "--forces", *[x / "forces.csv" for x in d], "--events", *[x / "events.json" for x in d],
               "--markers", *[x / "markers.csv" for x in d], "--out", out / "body_mass.json")


def turn_horizontal(turn):
    """Both plates' horizontal forces turned in the floor plane, as wrong plate corners do."""
    def change(table):
        for plate in ("R", "L"):
            vx, vz = table[f"{plate}_ground_force_vx"].copy(), table[f"{plate}_ground_force_vz"].copy()
            table[f"{plate}_ground_force_vx"], table[f"{plate}_ground_force_vz"] = turn(vx, vz)
    return change


@pytest.mark.parametrize("turn", [lambda x, z: (-x, -z), lambda x, z: (z, -x)], ids=["reversed", "quarter-turn"])
def test_plate_axes_turned_against_the_markers_stop_at_the_momentum_check(opencap, tmp_path, capsys, turn):
    rewrite_mot(opencap / "DJ1_forces.mot", turn_horizontal(turn))
    out = tmp_path / "processed"
    for trial in ("DJ1", "DJ2"):
        run_kinematics(capsys, opencap, trial, out, expect_error=False)
    status, _, err = run_body_mass(capsys, opencap, out)
    lines = err.strip().splitlines()
    assert status == 2 and len(lines) == 1, err
    assert "DJ1_forces.mot: horizontal force with the 82.3 kg body mass: expected a horizontal impulse per kg" in lines[0]
    assert not (out / "body_mass.json").exists()


def test_the_real_drop_jumps_pass_the_momentum_check(opencap, tmp_path, capsys):
    out = tmp_path / "processed"
    for trial in ("DJ1", "DJ2"):
        run_kinematics(capsys, opencap, trial, out, expect_error=False)
    status, _, err = run_body_mass(capsys, opencap, out)
    assert status == 0 and "warning" not in err, err
    assert files.read_json(out / "body_mass.json")["body_mass_kg"] == pytest.approx(82.3, abs=0.1)


def standing_until(until_s):
    """The subject's 807 N on the right plate from the record's start until ``until_s``."""
    def change(table):
        on = table["time"] < until_s
        table.loc[on, "R_ground_force_vy"] = table.loc[on, "R_ground_force_vy"] + 807.0
    return change


def test_a_subject_already_on_the_plate_gets_a_warning_naming_the_earlier_impact(opencap, tmp_path, capsys):
    # standing until the true touchdown: no flight before the first landing
    rewrite_mot(opencap / "DJ1_forces.mot", standing_until(1.49))
    err = run_forces(capsys, opencap, "DJ1", tmp_path / "processed", expect_error=False)
    warnings = [line for line in err.splitlines() if line.startswith("warning: ")]
    # the true landing (touchdown 1.49 s, lift-off 2.26 s) is the impact named
    assert any("DJ1_forces.mot: touchdown: the plate is loaded from 1.49" in w and "to 2.26" in w
               and "an impact with no flight" in w for w in warnings), err
    assert files.read_json(tmp_path / "processed" / "DJ1" / "events.json")["touchdown_s"] > 2.5


def test_quiet_standing_before_the_drop_is_no_warning(opencap, tmp_path, capsys):
    # the protocol that weighs the subject first: steady body weight, a flight, then the landing
    rewrite_mot(opencap / "DJ1_forces.mot", standing_until(0.8))
    err = run_forces(capsys, opencap, "DJ1", tmp_path / "processed", expect_error=False)
    # no earlier impact is reported: only the note that the record starts loaded (which
    # also reads a file trimmed inside a landing) and names the landing analysed
    assert ": touchdown:" not in err, err
    assert [line for line in err.splitlines() if line.startswith("warning: ")] == \
        [line for line in err.splitlines() if ": force start: the record starts loaded" in line], err
    assert files.read_json(tmp_path / "processed" / "DJ1" / "events.json")["touchdown_s"] == pytest.approx(1.49, abs=0.01)


def test_a_force_time_column_in_milliseconds_says_so(opencap, tmp_path, capsys):
    rewrite_mot(opencap / "DJ1_forces.mot", lambda t: t.__setitem__("time", t["time"] * 1e3))
    line = run_forces(capsys, opencap, "DJ1", tmp_path / "processed")
    assert "DJ1_forces.mot: time: expected a force plate sampling rate of at least 50 Hz with time in seconds" in line
    assert "read as milliseconds it would be 2000 Hz" in line and "a time column in ms?" in line


@pytest.mark.parametrize("rate_hz, stops", [(49.0, True), (50.0, False), (2000.0, False)])
def test_the_plate_rate_bound_on_both_sides(rate_hz, stops):
    from pipeline import plausibility
    from pipeline.recording import ForcePlates
    plates = ForcePlates(time_s=np.arange(100) / rate_hz, plates=(), vertical_axis=2)
    if stops:
        with pytest.raises(InputError, match="time: expected a force plate sampling rate of at least 50 Hz"):
            plausibility.check_plate_rate(plates)
    else:
        plausibility.check_plate_rate(plates)


# ---------------------------------------------------------------- inspect on what is not a recording

@pytest.mark.parametrize("make, got", [
    (lambda p: p.mkdir(), "got a folder"),
    (lambda p: os.mkfifo(p), "got a named pipe (FIFO)"),
    (lambda p: p.symlink_to("/dev/zero"), "got a character device, through a link to /dev/zero"),
    (lambda p: p.symlink_to(p.parent / "gone.trc"), "got a link to"),
    (lambda p: None, "got no such file"),
])
def test_inspect_names_what_the_path_is_instead_of_no_such_file(tmp_path, capsys, make, got):
    path = tmp_path / "DJ1.trc"
    make(path)
    status, _, err = cli(capsys, "inspect", path)
    lines = err.strip().splitlines()
    assert status == 2 and len(lines) == 1 and lines[0].startswith(f"error: {path}: file: "), err
    assert got in lines[0]


# ---------------------------------------------------------------- a force gain error with the body mass declared

def test_a_body_mass_disagreement_reaches_the_fit_and_the_diagnosis_as_a_suspected_calibration_error(tmp_path):
    from pipeline import bodymass
    from pipeline.adapters.diagnosis import _caution
    from pipeline.diagnosis.finding import with_caution
    # forces x1.3 with 82.3 kg declared: the plate weighs 107 kg
    chosen = bodymass.resolve_body_mass(from_force_kg=82.3 * 1.3, from_subject_kg=82.3, tolerance_fraction=0.05)
    assert chosen.flagged
    suspicion = bodymass.calibration_suspicion(chosen.note)
    assert suspicion.startswith("suspected force calibration (or body mass) error: force-plate mass 107.0 kg vs "
                                "subject 82.3 kg (+30.0%)")
    # the fit writes it among its warnings; the diagnosis finds it there and says it in the finding
    (tmp_path / "fit.json").write_text(json.dumps({"warnings": ["an unrelated warning", suspicion]}))
    caution = _caution(tmp_path / "fit.json")
    assert caution == suspicion
    finding = with_caution("The mismatch lies at 20-40 ms.", caution)
    assert finding.startswith("The mismatch lies at 20-40 ms. Caution: suspected force calibration")
    assert finding.endswith("the mismatch may lie in the recording, not in the physics.")


def test_an_agreeing_body_mass_leaves_the_finding_as_it_is(tmp_path):
    from pipeline import bodymass
    from pipeline.adapters.diagnosis import _caution
    from pipeline.diagnosis.finding import with_caution
    chosen = bodymass.resolve_body_mass(from_force_kg=83.0, from_subject_kg=82.3, tolerance_fraction=0.05)
    assert bodymass.calibration_suspicion(chosen.note) is None
    (tmp_path / "fit.json").write_text(json.dumps({"warnings": []}))
    assert _caution(tmp_path / "fit.json") is None
    assert with_caution("The finding.", None) == "The finding."


def test_the_subject_name_rule_is_said_as_it_is_applied():
    from pipeline.adapters.subject import validate
    with pytest.raises(InputError) as error:
        validate({"subjects": ["fz.base"]}, schema_name="config", file="config.yaml")
    message = str(error.value)
    assert "config.yaml: subjects.0: expected a name of letters, digits, '_' and '-' that starts with a letter or " \
           'digit, got "fz.base"' in message and "'.'" not in message


@pytest.mark.parametrize("trial", ["drop01", "drop02"])
def test_the_synthetic_c3d_landings_pass_every_check_unwarned(tmp_path, capsys, trial):
    # another reader (C3D with plate corners, z up, 240 Hz markers) through the same checks
    folder = tmp_path / "raw" / "S01"
    shutil.copytree(REPO / "raw" / "S01", folder)
    err = run_kinematics(capsys, folder, trial, tmp_path / "processed", expect_error=False)
    assert "warning" not in err, err


def test_a_project_records_the_code_files_it_reads_relative_to_itself(tmp_path):
    # a project holding the code (a clone, or a copy of one): the model defaults are recorded as
    # model/params/..., the same in every copy, so a copy reruns nothing ("Set of input files has changed")
    import subprocess
    import sys
    (tmp_path / "config").mkdir()
    (tmp_path / "config" / "config.yaml").write_text("subjects: [pain-challis-2006]\n")
    shutil.copytree(REPO / "raw" / "pain-challis-2006", tmp_path / "raw" / "pain-challis-2006")
    for name in ("Snakefile", "workflow", "model", "pipeline"):
        (tmp_path / name).symlink_to(REPO / name)
    result = subprocess.run([sys.executable, "-m", "snakemake", "--cores", "1", "-n",
                             "processed/pain-challis-2006/model/parameters.yaml"], cwd=tmp_path,
                            capture_output=True, text=True, env={**os.environ, "PYTHONPATH": str(REPO)})
    assert result.returncode == 0, result.stderr
    inputs = [line for line in (result.stdout + result.stderr).splitlines() if line.strip().startswith("input:")]
    recorded = [p.strip() for line in inputs for p in line.split(":", 1)[1].split(",")]
    assert "model/params/defaults.yaml" in recorded and "model/params/pain_challis_2006.yaml" in recorded
    assert not [p for p in recorded if p.startswith("/")], recorded


def test_a_config_with_an_alias_bomb_is_validated_in_linear_time():
    # Snakemake's own loader keeps aliases as shared objects: 30 levels of two references are 2**30 paths
    from pipeline.adapters.subject import validate
    nest = ["lol"]
    for _ in range(30):
        nest = [nest, nest]
    with pytest.raises(InputError) as error:
        validate({"subjects": ["S01"], "description": nest}, schema_name="config", file="config.yaml")
    assert str(error.value).startswith("config.yaml: ")     # the schema's complaint, reached at once


def test_a_periodic_subject_name_is_one_line_from_the_workflow_not_a_snakemake_error(tmp_path):
    from tests.support.workflow import snakemake
    name = "s" + "ab" * 20
    (tmp_path / "config").mkdir()
    (tmp_path / "config" / "config.yaml").write_text(f"subjects: [{name}]\n")
    result = snakemake(tmp_path, "-n")
    errors = [line for line in result.stderr.splitlines() if line.startswith("error: ")]
    assert result.returncode != 0 and "PeriodicWildcardError" not in result.stderr
    assert len(errors) == 1 and errors[0].startswith("error: config/config.yaml: subjects.0: expected a name that "
                                                     "does not end in one run"), result.stderr
