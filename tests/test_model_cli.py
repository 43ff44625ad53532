"""``python -m model simulate``: works on the seed file; bad input is one line, exit 2."""
import subprocess
import sys
from pathlib import Path

import pandas as pd
import pytest

from tests.support.cli import run_model

ROOT = Path(__file__).resolve().parents[1]
SEED = ROOT / "model" / "params" / "pain_challis_2006.yaml"


# in this process (tests/support/cli.py); the exit status a shell sees: test_a_shell_sees_exit_status_2
run = run_model


def test_a_shell_sees_exit_status_2(tmp_path):
    completed = subprocess.run([sys.executable, "-m", "model", "simulate", str(tmp_path / "absent.yaml"),
                                "--out", str(tmp_path / "x.csv")], cwd=ROOT, capture_output=True, text=True)
    _one_line(completed, "file: expected a readable parameter file")


def test_cli_writes_the_table(tmp_path):
    out = tmp_path / "nested" / "rigid.csv"
    completed = run("simulate", SEED, "--variant", "rigid", "--duration-ms", "20", "--rate-hz", "2400",
                    "--out", out)
    assert completed.returncode == 0, completed.stderr
    table = pd.read_csv(out)
    assert len(table) == 49 and table.time_from_touchdown_s.iloc[-1] == pytest.approx(0.02)
    assert table.grf_y_n.max() > 1000.0
    assert [p.name for p in out.parent.iterdir()] == ["rigid.csv"]     # no temp file left


@pytest.mark.parametrize("content, fragment", [
    ("gravity_m_per_s2: 9.81\nbody_mass_kg: 85\n", "bodies: expected a value"),
    ("segments: {}\ncomponents: []\n", "segments: expected the layout of docs/model-parameters.md"),
    ("bodies:\n  foot: {mass_kg: 1.0}\n  foot: {mass_kg: 2.0}\n", "line 3: key 'foot' given twice"),
    ('{"bodies": {}, "bodies": {}}', "key 'bodies' given twice"),
    ("a: [1,\n", "file: expected valid YAML/JSON"),
    (None, "file: expected a readable parameter file"),
])
def test_cli_bad_file_is_one_line(tmp_path, content, fragment):
    path = tmp_path / ("bad.json" if content and content.startswith("{") else "bad.yaml")
    if content is not None:
        path.write_text(content)
    completed = run("simulate", path, "--out", tmp_path / "x.csv")
    assert completed.returncode == 2
    lines = completed.stderr.strip().splitlines()
    assert len(lines) == 1, completed.stderr
    assert str(path) in lines[0] and fragment in lines[0]
    assert not (tmp_path / "x.csv").exists()


def test_cli_bad_parameter_names_it(tmp_path):
    text = SEED.read_text().replace("mass_kg: 13.42", "mass_kg: -13.42")
    path = tmp_path / "negative.yaml"
    path.write_text(text)
    completed = run("simulate", path, "--out", tmp_path / "x.csv")
    assert completed.returncode == 2
    assert completed.stderr.strip() == (f"error: {path}: bodies.thigh_soft.mass_kg: "
                                        "expected a positive number, got -13.42")


def test_cli_takes_a_touchdown_state_from_its_own_file(tmp_path):
    """--initial: a file holding an initial: mapping replaces the parameter file's."""
    initial = tmp_path / "trial_03_touchdown.yaml"
    initial.write_text("initial:\n  angles_deg: {foot: -92, shank: -175, thigh: 165, trunk: -165}\n"
                       "  com_velocity_m_per_s: [0.4, -2.5]\n  first_contact: heel\n")
    out = tmp_path / "trial.csv"
    completed = run("simulate", SEED, "--initial", initial, "--duration-ms", "5", "--out", out)
    assert completed.returncode == 0, completed.stderr
    first = pd.read_csv(out).iloc[0]
    assert (first.com_body_vx_m_per_s, first.com_body_vy_m_per_s) == pytest.approx((0.4, -2.5), abs=1e-9)
    initial.write_text("initial:\n  angles_deg: {foot: -92}\n  drop_height_m: 0.4\n  first_contact: heel\n")
    completed = run("simulate", SEED, "--initial", initial, "--out", out)
    assert completed.returncode == 2
    assert completed.stderr.strip() == (f"error: {initial}: initial.angles_deg.trunk: expected a value, "
                                        "got nothing (missing)")


# --- bad input: one line instead of a traceback, checked before simulating ---------

def _one_line(completed, *fragments):
    assert completed.returncode == 2, completed.stderr
    lines = completed.stderr.strip().splitlines()
    assert len(lines) == 1, completed.stderr
    for fragment in fragments:
        assert fragment in lines[0], lines[0]


def test_parameter_file_that_is_not_text(tmp_path):
    path = tmp_path / "params.yaml"
    path.write_bytes(b"\x89PNG\r\n\x1a\n\x00\x00\xff\xfe binary")
    _one_line(run("simulate", path, "--out", tmp_path / "x.csv"), str(path), "file: expected a YAML or JSON text file")


def test_output_that_is_a_directory_is_refused_before_simulating(tmp_path):
    (tmp_path / "out.csv").mkdir()
    completed = run("simulate", SEED, "--duration-ms", "5", "--out", tmp_path / "out.csv")
    _one_line(completed, "out.csv: --out: expected a file to write the table to, got a directory")


def test_output_in_a_place_that_cannot_be_written(tmp_path):
    # /proc refuses new files even for root (tests run as root, so chmod would not do)
    completed = run("simulate", SEED, "--duration-ms", "5", "--out", "/proc/wobbling/out.csv")
    _one_line(completed, "/proc/wobbling/out.csv: --out: expected a writable location")


def test_output_check_comes_before_the_simulation(tmp_path, monkeypatch):
    from model import cli, simulation

    def never(*args, **kwargs):
        raise AssertionError("simulated although the output cannot be written")
    monkeypatch.setattr(simulation, "simulate", never)
    (tmp_path / "d").mkdir()
    assert cli.main(["simulate", str(SEED), "--out", str(tmp_path / "d")]) == 2


@pytest.mark.parametrize("duration, rate, fragment", [
    ("1e9", "1200", "--duration-ms: expected a duration above 0 and at most 10000 ms, got 1e+09 ms"),
    ("-5", "1200", "--duration-ms: expected a duration above 0"),
    ("nan", "1200", "--duration-ms: expected"),
    ("5000", "1e9", "--rate-hz: expected at most 2 GiB of output"),
])
def test_duration_and_rate_are_bounded_and_named_as_typed(tmp_path, duration, rate, fragment):
    completed = run("simulate", SEED, "--duration-ms", duration, "--rate-hz", rate, "--out", tmp_path / "x.csv")
    _one_line(completed, fragment)
    assert "duration_s" not in completed.stderr
    assert not (tmp_path / "x.csv").exists()


def test_cli_prints_the_library_page_section():
    """The generated section of docs/physics-library.md (its content is checked in test_physics_library)."""
    completed = run("library", "--markdown")
    assert completed.returncode == 0, completed.stderr
    assert completed.stdout.startswith("<!-- generated by: python -m model library --markdown")
    assert "### `plate_dynamics`" in completed.stdout


# --- a touchdown state or run that cannot be a landing: one line, before simulating ---------

def test_an_upward_touchdown_velocity_is_refused(tmp_path):
    initial = tmp_path / "up.yaml"
    initial.write_text("initial:\n  angles_deg: {foot: -92, shank: -175, thigh: 165, trunk: -165}\n"
                       "  com_velocity_m_per_s: [0.4, 2.5]\n  first_contact: heel\n")
    completed = run("simulate", SEED, "--initial", initial, "--out", tmp_path / "x.csv")
    assert completed.returncode == 2 and not (tmp_path / "x.csv").exists()
    assert completed.stderr.strip() == (f"error: {initial}: initial.com_velocity_m_per_s: expected a downward "
                                        "vertical velocity at touchdown (y < 0: a landing moves down), got [0.4, 2.5]")


@pytest.mark.parametrize("mass, refused", [("1", True), ("70", True), ("71", False), ("85", False)])
def test_a_body_mass_below_its_own_segments_is_refused(tmp_path, mass, refused):
    # the seed's bodies add up to 87.76 kg: a body mass under 87.76 / 1.25 = 70.2 kg cannot hold them
    path = tmp_path / "light.yaml"
    path.write_text(SEED.read_text().replace("body_mass_kg: 85", f"body_mass_kg: {mass}", 1))
    from model.files import read_parameter_file
    if refused:
        with pytest.raises(Exception) as error:
            read_parameter_file(path)
        assert f"body_mass_kg: expected at least the bodies' 87.76 kg / 1.25 (the parts cannot outweigh the whole), " \
               f"got {mass}" in str(error.value)
    else:
        assert read_parameter_file(path).body_mass_kg == float(mass)


@pytest.mark.parametrize("rate", ["1", "99"])
def test_an_output_rate_that_cannot_show_the_impact_is_refused(tmp_path, rate):
    completed = run("simulate", SEED, "--rate-hz", rate, "--out", tmp_path / "x.csv")
    assert completed.returncode == 2 and not (tmp_path / "x.csv").exists()
    assert completed.stderr.strip() == (f"error: command line: --rate-hz: expected an output rate of at least 100 Hz "
                                        f"(a sample every 10 ms: the impact peak comes 5-40 ms after touchdown), "
                                        f"got {rate} Hz")
