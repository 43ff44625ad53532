"""Real and hostile input. Each case, through the command line
(in-process), so the test sees exactly the one line a user sees."""
from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
import yaml

from pipeline.cli import main
from pipeline.errors import InputError
from tests.support.synthetic_subject import add_opensim_landing, edit_subject, landing_trial, write_forces_mot, write_subject

DATA = Path(__file__).parent / "data"


# ---------------------------------------------------------------- helpers

@pytest.fixture
def subject(tmp_path):
    """The synthetic subject; its landing also as OpenSim TRC + MOT (``land02``:
    a plate without corners), so each test can rewrite one file with one thing wrong."""
    write_subject(tmp_path / "raw", name="s01")
    folder = tmp_path / "raw" / "s01"
    add_opensim_landing(folder, "land02")
    return folder


def rewrite_qtm_force(path, change, *, to=None):
    """Apply ``change(fields)`` to every data row of a QTM force TSV (fields as
    strings: SAMPLE, TIME, Force_X..Z, Moment_X..Z, COP_X..Z); write to ``to``."""
    lines = path.read_text().splitlines()
    start = next(i for i, line in enumerate(lines) if line.startswith("SAMPLE")) + 1
    rows = []
    for line in lines[start:]:
        fields = line.rstrip("\t").split("\t")
        change(fields)
        rows.append("\t".join(fields) + "\t")
    (to or path).write_bytes(("\r\n".join(lines[:start] + rows) + "\r\n").encode())


def scaled(first, stop, factor):
    def change(fields):
        fields[first:stop] = [f"{factor * float(v):.6f}" for v in fields[first:stop]]
    return change


def cli(capsys, *args):
    status = main([str(a) for a in args])
    out, err = capsys.readouterr()
    return status, out, err


def one_line_error(capsys, *args):
    status, _, err = cli(capsys, *args)
    lines = [line for line in err.strip().splitlines() if not line.startswith("note: ")]
    assert status == 2 and len(lines) == 1 and lines[0].startswith("error: "), err
    return lines[0]


def ingest_forces(capsys, folder, trial, out, *, expect_error=True):
    args = ("ingest-forces", "--subject", folder / "subject.yaml", "--trial", trial,
            "--out", out / f"{trial}_forces_raw.csv", "--meta", out / f"{trial}_forces_raw.json")
    return one_line_error(capsys, *args) if expect_error else cli(capsys, *args)


def ingest_markers(capsys, folder, trial, out, *, expect_error=True):
    args = ("ingest-markers", "--subject", folder / "subject.yaml", "--trial", trial,
            "--out", out / f"{trial}_markers_raw.csv", "--meta", out / f"{trial}_markers_raw.json")
    return one_line_error(capsys, *args) if expect_error else cli(capsys, *args)


def rewrite_mot(path, change):
    """Apply ``change(table)`` to the numbers of an OpenSim force MOT (header kept)."""
    lines = path.read_text().splitlines()
    end = next(i for i, line in enumerate(lines) if line.strip() == "endheader") + 1
    columns = lines[end].split("\t")
    table = pd.DataFrame([[float(v) for v in line.split("\t")] for line in lines[end + 1:]], columns=columns)
    change(table)
    body = ["\t".join(f"{v:.8g}" for v in row) for row in table.to_numpy()]
    path.write_text("\n".join(lines[:end + 1] + body) + "\n")


def build_forces(capsys, folder, trial, out):
    """ingest-forces then forces for one trial; returns (forces.csv, events.json)."""
    status, _, err = ingest_forces(capsys, folder, trial, out, expect_error=False)
    assert status == 0, err
    table, events = out / trial / "forces.csv", out / trial / "events.json"
    status, _, err = cli(capsys, "forces", "--table", out / f"{trial}_forces_raw.csv",
                         "--meta", out / f"{trial}_forces_raw.json", "--out", table, "--events", events,
                         *(["--no-touchdown"] if trial.startswith("stand") else []))
    assert status == 0, err
    return table, events


def body_mass(capsys, folder, built, out):
    forces = [str(table) for table, _ in built]
    events = [str(event) for _, event in built]
    return cli(capsys, "body-mass", "--subject", folder / "subject.yaml", "--forces", *forces,
               "--events", *events, "--out", out / "body_mass.json")


# ------------------------------------------- 1. silent wrong results: the gates

def test_force_columns_times_1000_stop_at_ingest(subject, tmp_path, capsys):
    rewrite_mot(subject / "land02_forces.mot", lambda t: t.update(t.filter(like="ground_force_v") * 1000))
    line = ingest_forces(capsys, subject, "land02", tmp_path)
    assert "land02_forces.mot: 1 fy: expected forces within +-20000 N" in line
    assert not list(tmp_path.glob("land02_forces_raw*"))


def test_force_of_1e30_stops_at_ingest(subject, tmp_path, capsys):
    def spike(table):
        table.loc[500, "1_ground_force_vy"] = 1e30
    rewrite_mot(subject / "land02_forces.mot", spike)
    line = ingest_forces(capsys, subject, "land02", tmp_path)
    assert "1 fy: expected forces within +-20000 N" in line and "got 1e+30 N" in line


def test_forces_scaled_by_five_pass_the_plate_but_not_the_body_mass(subject, tmp_path, capsys):
    # 5 x 70 kg = 350 kg: each sample is within a plate's range, the mass is not human
    rewrite_qtm_force(subject / "stand01_f_1.tsv", scaled(2, 8, 5.0))
    edit_subject(subject, lambda d: d["anthropometry"].pop("body_mass_kg"))
    built = [build_forces(capsys, subject, "stand01", tmp_path)]
    status, _, err = body_mass(capsys, subject, built, tmp_path)
    assert status == 2
    assert "stand01_f_1.tsv: body mass (quiet standing): expected a body mass of 20-300 kg" in err
    assert "got 351" in err and not (tmp_path / "body_mass.json").exists()


def test_a_marker_coordinate_of_1e30_stops_at_ingest(subject, tmp_path, capsys):
    lines = (subject / "land02.trc").read_text().splitlines()
    fields = lines[100].split("\t")
    labels = [s for s in lines[3].split("\t")[2:] if s.strip()]
    fields[2 + 3 * labels.index("KNEE")] = "1e30"
    lines[100] = "\t".join(fields)
    (subject / "land02.trc").write_text("\n".join(lines) + "\n")
    line = ingest_markers(capsys, subject, "land02", tmp_path)
    assert "land02.trc: marker KNEE: expected coordinates within 20 m of the lab origin, got 1e+27 m" in line


def test_a_marker_that_jumps_faster_than_any_body_point_stops_at_ingest(subject, tmp_path, capsys):
    lines = (subject / "land02.trc").read_text().splitlines()
    fields = lines[100].split("\t")
    labels = [s for s in lines[3].split("\t")[2:] if s.strip()]
    column = 2 + 3 * labels.index("HIP")
    fields[column] = f"{float(fields[column]) + 5000.0:.5f}"            # 5 m away for one frame
    lines[100] = "\t".join(fields)
    (subject / "land02.trc").write_text("\n".join(lines) + "\n")
    line = ingest_markers(capsys, subject, "land02", tmp_path)
    assert "marker HIP: expected speeds up to 100 m/s" in line


def test_cop_times_1000_on_a_plate_without_corners(subject, tmp_path, capsys):
    rewrite_mot(subject / "land02_forces.mot", lambda t: t.update(t.filter(like="ground_force_p") * 1000))
    line = ingest_forces(capsys, subject, "land02", tmp_path)
    assert "land02_forces.mot: 1 COP: expected a COP within 20 m of the lab origin" in line


def test_cop_times_1000_on_a_plate_with_corners(subject, tmp_path, capsys):
    rewrite_qtm_force(subject / "land01_f_1.tsv", scaled(8, 11, 1000.0))
    line = ingest_forces(capsys, subject, "land01", tmp_path)
    assert "land01_f_1.tsv: Force-plate 1 COP: expected a COP within 50 mm of the plate outline" in line


@pytest.mark.parametrize("mass, fragment", [(550, "expected a body mass of 20-300 kg, got 550 kg"),
                                            (".nan", "expected a finite number, got nan"),
                                            (".inf", "expected a finite number, got inf")])
def test_impossible_body_mass_in_subject_yaml(subject, tmp_path, capsys, mass, fragment):
    path = subject / "subject.yaml"
    path.write_text(path.read_text().replace("body_mass_kg: 70.0", f"body_mass_kg: {mass}"))
    built = [build_forces(capsys, subject, "stand01", tmp_path)] if mass == 550 else []
    status, _, err = body_mass(capsys, subject, built, tmp_path)
    assert status == 2 and len(err.strip().splitlines()) == 1
    assert "subject.yaml: anthropometry.body_mass_kg: " + fragment in err


def test_a_landing_peak_beyond_20_body_weights_stops_the_summary(subject, tmp_path, capsys):
    # 40 kg typed for a 70 kg subject: 9.8 kN is 25 BW of 40 kg
    edit_subject(subject, lambda d: d["anthropometry"].update(body_mass_kg=40.0))
    built = [build_forces(capsys, subject, "land01", tmp_path), build_forces(capsys, subject, "stand01", tmp_path)]
    status, _, err = body_mass(capsys, subject, built, tmp_path)
    assert status == 0 and err.startswith("warning: ")                 # the disagreement is seen
    (table, events), _ = built
    line = one_line_error(capsys, "landing-summary", "--trials", "land01", "--body-mass", tmp_path / "body_mass.json",
                          "--forces", table, "--events", events, "--table", tmp_path / "landings.csv",
                          "--grf", tmp_path / "grf.csv", "--figure", tmp_path / "landing.png")
    assert "land01_f_1.tsv: peak vertical force of land01 with the 40.0 kg body mass (subject): " \
           "expected a peak vertical force of 1-20 body weights (is the body mass too small" in line
    assert not (tmp_path / "landings.csv").exists()


def test_body_mass_disagreement_is_one_warning_line_during_the_run(subject, tmp_path, capsys):
    edit_subject(subject, lambda d: d["anthropometry"].update(body_mass_kg=80.0))
    built = [build_forces(capsys, subject, "stand01", tmp_path)]
    status, _, err = body_mass(capsys, subject, built, tmp_path)
    assert status == 0
    assert err.strip().splitlines() == [err.strip()]
    assert err.startswith(f"warning: {subject / 'subject.yaml'}: anthropometry.body_mass_kg: force-plate mass 70.")
    assert "DISAGREE beyond 5%" in err
    assert json.loads((tmp_path / "body_mass.json").read_text())["flagged"] is True


def test_trials_that_disagree_with_each_other_are_warned_and_flagged(subject, tmp_path, capsys):
    edit_subject(subject, lambda d: d["anthropometry"].pop("body_mass_kg"))
    first = build_forces(capsys, subject, "stand01", tmp_path)
    rewrite_qtm_force(subject / "stand01_f_1.tsv", scaled(4, 5, 1.2), to=subject / "stand02_f_1.tsv")
    edit_subject(subject, lambda d: d["trials"].update(stand02={"role": "static", "forces": "stand02_f_1.tsv"}))
    second = build_forces(capsys, subject, "stand02", tmp_path)
    status, _, err = body_mass(capsys, subject, [first, second], tmp_path)
    assert status == 0 and err.count("\n") == 1
    assert "body mass: force-plate estimates differ by 18% between trials (more than 5%): stand01 70.2 kg, " \
           "stand02 84.3 kg; using their median 77.2 kg" in err
    assert json.loads((tmp_path / "body_mass.json").read_text())["flagged"] is True


def test_nan_force_samples_during_contact_are_named_with_count_place_and_channel(subject, tmp_path, capsys):
    truth = landing_trial()
    touchdown = int(np.searchsorted(truth["force_time_s"], 0.30))

    def holes(table):
        table.loc[touchdown + 5:touchdown + 16, "1_ground_force_vy"] = np.nan
    rewrite_mot(subject / "land02_forces.mot", holes)
    line = ingest_forces(capsys, subject, "land02", tmp_path)
    assert "land02_forces.mot: 1 fy: expected a finite force in every sample [N], got 12 NaN/inf samples, 0.3" in line
    # inspect reads the file but names the bad samples instead of a touchdown they would move
    status, out, err = cli(capsys, "inspect", subject / "land02_forces.mot")
    assert status == 0 and not err
    assert "bad samples: 1 fy: 12 NaN/inf samples" in out and "touchdown: not sought" in out


def test_the_forces_stage_names_bad_samples_too():
    from pipeline.forces import detect_contact

    force = np.r_[np.zeros(100), np.full(100, 700.0)]
    force[150:153] = np.inf
    with pytest.raises(InputError, match=r"vertical force: expected a finite force in every sample \[N\], "
                                         r"got 3 NaN/inf samples, 0.1500-0.1520 s \(rows 151-153\)"):
        detect_contact(force, time_s=np.arange(200) / 1000.0)


def test_a_trc_cut_inside_its_last_row(subject, tmp_path, capsys):
    text = (subject / "land02.trc").read_text()
    (subject / "land02.trc").write_text(text.rstrip("\n")[:-40])      # mid-row, no line end
    line = ingest_markers(capsys, subject, "land02", tmp_path)
    assert "land02.trc: row " in line and "truncated inside its last row" in line


def test_a_qualisys_export_cut_inside_its_last_row(subject, tmp_path, capsys):
    data = (subject / "land01.tsv").read_bytes()
    (subject / "land01.tsv").write_bytes(data.rstrip(b"\r\n")[:-30])
    line = ingest_markers(capsys, subject, "land01", tmp_path)
    assert "land01.tsv: row " in line and "truncated inside its last row" in line


def test_a_mot_cut_inside_its_last_row(subject, tmp_path, capsys):
    text = (subject / "land02_forces.mot").read_text()
    (subject / "land02_forces.mot").write_text(text.rstrip("\n")[:-30])
    line = ingest_forces(capsys, subject, "land02", tmp_path)
    assert "land02_forces.mot: row " in line and "truncated inside its last row" in line


def test_a_byte_flipped_c3d_plate_sample_is_stopped_by_the_gate(tmp_path):
    """A flipped byte in the data section reads without error (ezc3d cannot tell);
    the plate gate stops the changed peak."""
    from pipeline.plausibility import check_plate_samples
    from pipeline.readers import read
    from pipeline.readers.c3d import check_declared_sizes

    data = bytearray((DATA / "btk" / "Gait.c3d").read_bytes())
    head = check_declared_sizes(bytes(data))
    word = 4 if head["float"] else 2
    points, analog_per_frame = head["points"], head["analog_per_frame"]
    n_channels = 28
    frame_bytes = (4 * points + analog_per_frame) * word
    original = read(DATA / "btk" / "Gait.c3d")
    check_plate_samples(original.forces)                                   # the real file passes
    peak = int(np.argmax(original.forces.plates[1].force_n[:, 2]))         # plate 2 Fz, channel 9
    frame, sub = divmod(peak, analog_per_frame // n_channels)
    offset = ((head["data_start"] - 1) * 512 + frame * frame_bytes + 4 * points * word
              + (sub * n_channels + 8) * word)
    data[offset + word - 1] ^= 0x40                                       # one bit of the high byte
    path = tmp_path / "flipped.c3d"
    path.write_bytes(bytes(data))
    flipped = read(path)
    assert not np.allclose(flipped.forces.plates[1].force_n, original.forces.plates[1].force_n)
    with pytest.raises(InputError, match="plate2 f[xyz]: expected forces within"):
        check_plate_samples(flipped.forces)


# ------------------------------------------- 2. tracebacks: subject.yaml that is not a file of text

@pytest.mark.parametrize("case, fragment", [
    ("directory", "subject.yaml: file: expected a YAML file, got a directory"),
    ("binary", "subject.yaml: file: expected UTF-8 text, got byte 0xff at offset 0"),
    ("empty", "subject.yaml: <top level>: expected a YAML mapping, got an empty file"),
])
def test_subject_yaml_that_cannot_be_read_is_one_line(tmp_path, capsys, case, fragment):
    folder = tmp_path / "raw" / "s09"
    folder.mkdir(parents=True)
    path = folder / "subject.yaml"
    if case == "directory":
        path.mkdir()
    elif case == "binary":
        path.write_bytes(b"\xff\xfe\x00s\x00u\x00b")
    else:
        path.write_text("# nothing yet\n")
    line = ingest_markers(capsys, folder, "land01", tmp_path)
    assert fragment in line


def test_unreadable_subject_yaml_is_one_line(subject, tmp_path, capsys, monkeypatch):
    # the tests run as root, whom chmod does not stop: make open() refuse instead
    import builtins

    real_open = builtins.open

    def refusing(file, *args, **kwargs):
        if str(file).endswith("subject.yaml"):
            raise PermissionError(13, "Permission denied", str(file))
        return real_open(file, *args, **kwargs)
    monkeypatch.setattr(builtins, "open", refusing)
    line = ingest_markers(capsys, subject, "land01", tmp_path)
    assert "subject.yaml: file: expected a readable file, got permission denied" in line


# ------------------------------------------- 5. messages that mislead or stop short

def test_a_missing_label_suggests_the_closest_and_logs_them_all(subject, tmp_path, capsys):
    edit_subject(subject, lambda d: d["landmarks"].update(knee="KNE"))
    status, _, err = ingest_markers(capsys, subject, "land02", tmp_path, expect_error=False)
    note, error = err.strip().splitlines()
    assert status == 2
    assert error.endswith("landmarks.knee: marker KNE: expected a marker with this label, got none in the "
                          "file (closest KNEE; all 6 labels in the log)") or "closest KNEE" in error
    assert note.startswith("note: ") and "6 marker labels: TOE, HEEL, ANK, KNEE, HIP, SHO" in note


def test_a_missing_landmark_says_what_to_add_to_subject_yaml():
    from pipeline.kinematics import segment_angles

    planar = pd.DataFrame({"time_s": [0.0, 0.01], "hip_x_m": [0.0, 0.0], "hip_y_m": [1.0, 1.0],
                           "ankle_x_m": [0.0, 0.0], "ankle_y_m": [0.1, 0.1]})
    with pytest.raises(InputError) as info:
        segment_angles(planar, segments=("thigh",))
    assert str(info.value) == ("<input>: landmarks.knee: expected a 'knee' landmark for the thigh angle (hip to "
                               "knee): add 'knee: <marker label>' (or a list of labels to average) under "
                               "landmarks in subject.yaml, got none")


def test_inspect_lists_every_label_and_when_markers_exist(capsys):
    status, out, _ = cli(capsys, "inspect", DATA / "btk" / "Gait.c3d")
    assert status == 0 and "--labels lists all" in out
    assert "markers present: 1.330-3.260 s (all of them: 1.370-3.220 s)" in out
    status, out, _ = cli(capsys, "inspect", DATA / "btk" / "Gait.c3d", "--labels")
    listed = [line for line in out.splitlines() if line.startswith("    ")]
    assert len(listed) == 33 and listed[0].startswith("    RSHO: 1.330-3.260 s, 40 %")


def test_inspect_prints_no_numpy_warnings(tmp_path):
    import subprocess
    import sys

    for path in (DATA / "vicon-csv" / "abridged_data.csv", DATA / "btk" / "Gait.c3d",
                 DATA / "btk" / "ADemo1_rewrite_c3d_pc_integer.c3d"):
        result = subprocess.run([sys.executable, "-W", "error::RuntimeWarning", "-m", "pipeline", "inspect", str(path)],
                                capture_output=True, text=True)
        assert result.returncode == 0 and result.stderr == "", result.stderr


def test_inspect_says_which_force_sign_it_chose(capsys):
    status, out, _ = cli(capsys, "inspect", DATA / "btk" / "Gait.c3d")
    assert "  force sign: auto, decided once for the file from its loaded plates" in out


def test_a_csv_that_is_not_vicon_says_what_in_the_content_failed(tmp_path, capsys):
    path = tmp_path / "export.csv"
    path.write_text("time,fx,fy,fz\n0,1,2,3\n")
    line = one_line_error(capsys, "inspect", path)
    assert "format: expected a .csv whose first line starts with one of Devices, Trajectories" in line
    assert "got first line 'time,fx,fy,fz'" in line and "extension" not in line


def test_data_rate_message_has_its_numbers_the_right_way_round(subject, tmp_path, capsys):
    text = (subject / "land02.trc").read_text().splitlines()
    rate = text[2].split("\t")[0]
    text[2] = text[2].replace(rate, "100.0", 1).replace(rate, "100.0", 1)
    (subject / "land02.trc").write_text("\n".join(text) + "\n")
    line = ingest_markers(capsys, subject, "land02", tmp_path)
    assert f"DataRate: expected {float(rate):g} Hz, the rate the time column shows, got 100 Hz declared" in line


def test_one_angle_convention_in_table_json_and_figure():
    """A foot at 170 deg turning 21 deg in the first 40 ms: 191 deg everywhere (the
    figure used to say 191, landings.csv -169)."""
    from pipeline import kinematics
    from pipeline.landing_plot import landing_figure

    time_s = np.arange(-0.1, 0.2, 0.001)
    foot = np.radians(170.0 + np.clip(time_s, 0, None) * 525.0)             # +21 deg at 40 ms
    angles = pd.DataFrame({"time_s": time_s, "foot_rad": kinematics.wrap_angle(foot)})
    result = kinematics.landing_angles(angles, touchdown_s=0.0, after_s=0.04)
    assert np.degrees(result.touchdown_rad["foot"]) == pytest.approx(170.0)
    assert np.degrees(result.after_rad["foot"]) == pytest.approx(191.0)
    table = angles.rename(columns={"foot_rad": "angle_foot_rad"}).assign(time_from_touchdown_s=time_s)
    grf = pd.DataFrame({"time_from_touchdown_s": time_s, "vertical_bw": 0.0 * time_s})
    figure = landing_figure({"t1": grf}, {"t1": table}, title="t")
    line = figure.axes[1].get_lines()[0]
    x, y = line.get_data()
    assert np.interp(40.0, x, y) == pytest.approx(191.0, abs=0.1)
    assert np.interp(0.0, x, y) == pytest.approx(170.0, abs=0.1)


# ------------------------------------------- 6. one home for each setting

def test_readers_gate_the_cop_at_the_configured_threshold(tmp_path):
    from pipeline.readers import read_forces

    time_s = np.arange(0.0, 0.2, 0.001)
    force = np.column_stack([0 * time_s, np.full_like(time_s, 10.0), 0 * time_s])   # 10 N, Y up
    cop = np.tile([0.2, 0.0, 0.1], (len(time_s), 1))
    write_forces_mot(tmp_path / "light.mot", time_s, force, cop)
    default = read_forces(tmp_path / "light.mot", cop_min_force_n=20.0).forces.plates[0]
    configured = read_forces(tmp_path / "light.mot", cop_min_force_n=5.0).forces.plates[0]
    assert np.isnan(default.cop_m).all()
    assert np.allclose(configured.cop_m, [0.2, 0.0, 0.1])


def test_every_default_comes_from_the_config_schema():
    from pipeline import forces, markers, settings, softtissue
    from pipeline.cli import build_parser
    from pipeline.readers.plates import COP_MIN_FORCE_N

    schema = yaml.safe_load(settings.CONFIG_SCHEMA.read_text())["properties"]
    assert softtissue.SPECTRUM_WINDOW_S == tuple(schema["softtissue"]["properties"]["spectrum_window_s"]["default"])
    assert COP_MIN_FORCE_N == schema["forces"]["properties"]["cop_threshold_n"]["default"]
    assert markers.DEFAULT_MAX_GAP_S == schema["markers"]["properties"]["max_gap_s"]["default"]
    assert forces.detect_contact.__kwdefaults__["threshold_n"] == settings.CONTACT_THRESHOLD_N
    parser = build_parser()
    commands = parser._subparsers._group_actions[0].choices
    defaults = {a.dest: a.default for a in commands["forces"]._actions}
    assert defaults["contact_threshold_n"] == schema["forces"]["properties"]["contact_threshold_n"]["default"]
    assert defaults["cop_threshold_n"] == schema["forces"]["properties"]["cop_threshold_n"]["default"]


def test_no_stage_threshold_is_a_literal_in_the_code():
    """The 20 N threshold was written out in about 15 places; it may now appear only
    in its home, the config schema."""
    root = Path(__file__).parents[1]
    import re

    # catches `threshold_n: float = 20.0`, `default=20.0` after --threshold-n, `COP_MIN_FORCE_N = 20.0`
    literal = re.compile(r"(threshold|_n\b)[^#]*=\s*20(\.0)?\b", re.IGNORECASE)
    offenders = [f"{path.relative_to(root)}:{n}" for path in (root / "pipeline").rglob("*.py")
                 for n, line in enumerate(path.read_text().splitlines(), 1) if literal.search(line)]
    assert offenders == []
    assert "20.0" not in (root / "config" / "config.yaml").read_text()
