"""The installed ``wobblingmass`` console command and ``--version``: the console command
runs the same commands as ``python -m pipeline``, and ``--version`` on the top-level
command and on every subcommand (both command lines) prints the version pyproject.toml
declares."""
import subprocess
import sys
import tomllib
from pathlib import Path

import pytest

from model.cli import _parser as model_parser
from pipeline.cli import build_parser

REPO = Path(__file__).resolve().parents[1]
DECLARED = tomllib.loads((REPO / "pyproject.toml").read_text())["project"]
CONSOLE = Path(sys.executable).with_name("wobblingmass")


def _subcommands(parser):
    action = next(a for a in parser._actions if a.dest == "command")
    return list(action.choices)


def test_the_console_command_is_declared_and_installed():
    assert DECLARED["scripts"]["wobblingmass"] == "pipeline.cli:main"
    assert CONSOLE.is_file(), f"{CONSOLE} missing: reinstall with `make install`"


def test_console_command_inspects_a_file_as_python_m_pipeline_does():
    landing = REPO / "raw" / "S01" / "drop01.c3d"
    console = subprocess.run([str(CONSOLE), "inspect", str(landing)], capture_output=True, text=True)
    module = subprocess.run([sys.executable, "-m", "pipeline", "inspect", str(landing)], capture_output=True,
                            text=True)
    assert console.returncode == 0 == module.returncode, console.stderr
    assert "format: c3d" in console.stdout and console.stdout == module.stdout
    usage = subprocess.run([str(CONSOLE), "inspect"], capture_output=True, text=True)
    assert usage.returncode == 2 and usage.stderr.startswith("usage: wobblingmass inspect")


@pytest.mark.parametrize("command", [[str(CONSOLE)], [sys.executable, "-m", "pipeline"],
                                     [sys.executable, "-m", "model"]])
def test_version_at_the_top(command):
    result = subprocess.run([*command, "--version"], capture_output=True, text=True)
    assert result.returncode == 0 and result.stdout.strip() == f"wobblingmass {DECLARED['version']}"


@pytest.mark.parametrize("parser", [build_parser, model_parser], ids=["pipeline", "model"])
def test_version_on_every_subcommand(parser, capsys):
    names = _subcommands(parser())
    assert len(names) >= 3
    for name in names:
        with pytest.raises(SystemExit) as stop:
            parser().parse_args([name, "--version"])       # before any required option is missing
        assert stop.value.code == 0, name
        assert capsys.readouterr().out.strip() == f"wobblingmass {DECLARED['version']}", name
