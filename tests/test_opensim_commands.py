"""The OpenSim export's commands (python -m pipeline opensim-*): what they write, and bad
input as one line naming file and field, with nothing written. In process through
pipeline.cli.main (fast), one through the real command line."""
import contextlib
import io
import json
import subprocess
import sys
from pathlib import Path
from types import SimpleNamespace

import numpy as np
import pytest

from model.files import read_parameter_file
from pipeline.cli import main
from pipeline.export import opensim as export
from pipeline.readers.mot import read_mot
from tests.support.opensim_pose import SEED_PARAMS, pose_table
from tests.test_cli_errors import assert_one_line_error


S01 = Path(__file__).resolve().parents[1] / "raw" / "S01" / "subject.yaml"


def run(*args):
    """The command in this process: its exit status and what it printed on stderr."""
    stderr = io.StringIO()
    with contextlib.redirect_stderr(stderr):
        code = main([str(a) for a in args])
    return SimpleNamespace(returncode=code, stderr=stderr.getvalue())


def run_command_line(*args):
    return subprocess.run([sys.executable, "-m", "pipeline", *map(str, args)], capture_output=True, text=True)


@pytest.fixture
def simulation(tmp_path):
    """A simulation table of a known pose, its sidecar and the trial's events."""
    params = read_parameter_file(SEED_PARAMS)
    _, table = pose_table(params)
    table.to_csv(tmp_path / "drop01_wobbling.csv", index=False)
    (tmp_path / "drop01_wobbling.json").write_text(json.dumps({"ok": True, "flags": []}))
    (tmp_path / "events.json").write_text(json.dumps({"touchdown_s": 1.25}))
    return params, table, tmp_path


def coordinates_command(folder, out):
    return run("opensim-coordinates", "--params", SEED_PARAMS, "--simulation", folder / "drop01_wobbling.csv",
               "--flags", folder / "drop01_wobbling.json", "--events", folder / "events.json", "--out", out)


def test_coordinates_on_the_trials_clock(simulation, tmp_path):
    params, table, folder = simulation
    out = tmp_path / "opensim" / "drop01_wobbling_coordinates.mot"
    result = coordinates_command(folder, out)
    assert result.returncode == 0, result.stderr
    back = read_mot(out).analog
    time_s, knee = back["knee_angle"]
    assert time_s[0] == pytest.approx(1.25, abs=1e-8)                    # the recorded touchdown
    np.testing.assert_allclose(knee, export.coordinates(params, table)["knee_angle"], atol=1e-9)


def test_a_failed_simulation_is_written_up_to_its_first_bad_row(simulation, tmp_path):
    _, table, folder = simulation
    table.loc[30:, "angle_shank_rad"] = np.nan
    table.to_csv(folder / "drop01_wobbling.csv", index=False)
    (folder / "drop01_wobbling.json").write_text(json.dumps({"ok": False, "flags": ["integration failed"]}))
    out = tmp_path / "opensim" / "drop01_wobbling_coordinates.mot"
    result = coordinates_command(folder, out)
    assert result.returncode == 0, result.stderr
    assert "warning:" in result.stderr and "integration failed" in result.stderr and "30 of 40 rows" in result.stderr
    assert len(read_mot(out).analog["knee_angle"][0]) == 30


def test_coordinates_without_touchdown(simulation, tmp_path):
    _, _, folder = simulation
    (folder / "events.json").write_text(json.dumps({}))
    result = coordinates_command(folder, tmp_path / "out" / "x.mot")
    assert_one_line_error(result, "events.json", "touchdown_s")
    assert not (tmp_path / "out").exists()


def test_coordinates_of_a_table_without_the_bodies(simulation, tmp_path):
    _, table, folder = simulation
    table.drop(columns=["com_thigh_soft_x_m"]).to_csv(folder / "drop01_wobbling.csv", index=False)
    result = coordinates_command(folder, tmp_path / "out" / "x.mot")
    assert_one_line_error(result, "drop01_wobbling.csv", "com_thigh_soft_x_m")
    assert not (tmp_path / "out").exists()


def test_trial_without_the_sagittal_frame(tmp_path):
    (tmp_path / "landing_kinematics.json").write_text(json.dumps({"touchdown_s": 1.0}))
    missing = tmp_path / "not-read"
    result = run_command_line("opensim-trial", "--subject", S01, "--params", SEED_PARAMS, "--markers", missing, "--markers-meta", missing,
                 "--landing", tmp_path / "landing_kinematics.json", "--forces", missing, "--forces-meta", missing,
                 "--trc-out", tmp_path / "out" / "a.trc", "--grf-out", tmp_path / "out" / "a.mot",
                 "--loads-out", tmp_path / "out" / "a.xml")
    assert_one_line_error(result, "landing_kinematics.json", "sagittal_frame")
    assert not (tmp_path / "out").exists()


def test_model_needs_one_landing_file_of_each_kind(tmp_path):
    result = run("opensim-model", "--subject", S01, "--params", SEED_PARAMS,
                 "--markers", tmp_path / "a.csv", "--markers-meta", "--landing", "--out", tmp_path / "out" / "m.osim")
    assert_one_line_error(result, "subject.yaml", "trials")
    assert not (tmp_path / "out").exists()
