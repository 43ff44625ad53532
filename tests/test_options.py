"""Every stage option reaches every stage that uses it, from one home (the config schema), with a
subject's own ``options:`` over the config; a misspelt option is one line naming the file, the key
and the known ones; no error names a placeholder instead of the file the value came from."""
from __future__ import annotations

import dataclasses
import json
import shlex
import shutil
import subprocess
import sys

import pytest
import yaml

from model import parameter_value, updated
from model.files import read_parameter_file
from pipeline import settings
from pipeline.cli import build_parser
from pipeline.fit.stage import FitOptions
from pipeline.fit.staged import StagedOptions, coupling_parameters, torque_parameters
from tests.support.fit_inputs import SEED_FILE, write_fit_inputs
from tests.support.workflow import REPO, snakemake

# Every stage option -> the (command, argument) pairs that must carry it. A new option in
# workflow/schemas/config.schema.yaml fails test_every_schema_option_has_a_path until it is listed.
DIAGNOSIS_JOBS = ("diagnose-rank", "diagnose-refit", "diagnose-pair")
STAGED = ("fit", *DIAGNOSIS_JOBS)
PATHS = {
    "forces.contact_threshold_n": [("forces", "contact_threshold_n")],
    "forces.cop_threshold_n": [("ingest-forces", "cop_threshold_n"), ("forces", "cop_threshold_n"),
                               ("opensim-trial", "cop_threshold_n")],
    "forces.min_flight_s": [("forces", "min_flight_s")],
    "forces.body_mass_tolerance_fraction": [("body-mass", "tolerance_fraction")],
    "forces.gravity_m_per_s2": [("body-mass", "gravity"), ("kinematics", "gravity_m_per_s2"),
                                ("subject-model", "gravity_m_per_s2")],
    "markers.max_gap_s": [("markers", "max_gap_s")],
    "markers.cutoff_search_hz": [("markers", "cutoff_search_hz")],
    "kinematics.after_touchdown_s": [("kinematics", "after_touchdown_s")],
    "kinematics.flight_window_s": [("kinematics", "flight_window_s")],
    "kinematics.flight_angle_window_s": [("kinematics", "flight_angle_window_s")],
    "kinematics.first_contact_window_s": [("kinematics", "first_contact_window_s")],
    "softtissue.window_s": [("softtissue", "window_s")],
    "softtissue.spectrum_window_s": [("softtissue", "spectrum_window_s")],
    "softtissue.peak_prominence_fraction": [("softtissue", "prominence_fraction")],
    "simulate.variants": [("simulate", "variant")],
    "simulate.duration_s": [("simulate", "duration_s")],
    "simulate.output_rate_hz": [("simulate", "rate_hz")],
    "fit.fit_trial": [("fit", "fit_trial")],
    "fit.grf_windows": [(c, "grf_windows") for c in STAGED],
    "fit.grf_unit_fraction": [(c, "grf_unit_fraction") for c in STAGED],
    "fit.angle_tolerance_deg": [(c, "angle_tolerance_deg") for c in STAGED],
    "fit.angle_track_landings": [(c, "angle_track_landings") for c in STAGED],
    "fit.angle_track_tolerance_deg": [(c, "angle_track_tolerance_deg") for c in STAGED],
    "fit.own_pad_landings": [(c, "own_pad_landings") for c in STAGED],
    "fit.activation_landings": [(c, "activation_landings") for c in STAGED],
    "fit.torque_bound_factor": [(c, "torque_bound_factor") for c in STAGED],
    "fit.coupling_bound_factor": [(c, "coupling_bound_factor") for c in STAGED],
    "fit.pad_bound_factor": [(c, "pad_bound_factor") for c in STAGED],
    "fit.max_rounds": [(c, "max_rounds") for c in STAGED],
    "fit.max_evaluations": [(c, "max_evaluations") for c in STAGED],
    "fit.bootstrap_replicates": [("fit", "replicates")],
    "fit.random_seed": [("fit", "seed")],
    "fit.morris_trajectories": [("fit", "morris_trajectories")],
    "diagnosis.span_s": [(c, "span_s") for c in DIAGNOSIS_JOBS],
}
# a value other than the default for each option, as subject.yaml's options: would set it
CHANGED = {
    "forces": {"contact_threshold_n": 31.5, "cop_threshold_n": 12.5, "min_flight_s": 0.07,
               "body_mass_tolerance_fraction": 0.08, "gravity_m_per_s2": 9.80665},
    "markers": {"max_gap_s": 0.03, "cutoff_search_hz": [3.0, 25.0]},
    "kinematics": {"after_touchdown_s": 0.035, "flight_window_s": 0.05, "flight_angle_window_s": 0.09,
                   "first_contact_window_s": 0.012},
    "softtissue": {"window_s": [0.0, 0.04], "spectrum_window_s": [0.0, 0.4], "peak_prominence_fraction": 0.05},
    "simulate": {"variants": ["wobbling", "rigid"], "duration_s": 0.12, "output_rate_hz": 1000.0},
    "fit": {"fit_trial": {"S01": "drop02"}, "grf_windows": [[0.0, 0.04, 3.0], [0.04, 0.1, 1.0]],
            "grf_unit_fraction": 0.02, "angle_tolerance_deg": 1.5, "angle_track_landings": "always",
            "angle_track_tolerance_deg": 3.0, "own_pad_landings": "always", "activation_landings": "always",
            "torque_bound_factor": 20.0,
            "coupling_bound_factor": 15.0, "pad_bound_factor": 30.0, "max_rounds": 2, "max_evaluations": 30,
            "bootstrap_replicates": 200, "random_seed": 7, "morris_trajectories": 4},
    "diagnosis": {"span_s": 0.18},
}
# a third value for every fit.* option, as config/config.yaml would set it for the whole run
CONFIG_FIT = {"fit_trial": {"S02": "drop02"}, "grf_windows": [[0.0, 0.03, 4.0], [0.03, 0.12, 1.0]],
              "grf_unit_fraction": 0.015, "angle_tolerance_deg": 2.0, "angle_track_landings": "never",
              "angle_track_tolerance_deg": 2.5, "own_pad_landings": "forefoot", "activation_landings": "forefoot",
              "torque_bound_factor": 40.0,
              "coupling_bound_factor": 12.0, "pad_bound_factor": 8.0, "max_rounds": 4, "max_evaluations": 25,
              "bootstrap_replicates": 300, "random_seed": 11, "morris_trajectories": 6}


def _schema_options():
    properties = settings.config_schema()["properties"]
    return {f"{section}.{key}": entry["default"] for section, sub in properties.items()
            if sub.get("type") == "object" for key, entry in sub.get("properties", {}).items()}


def _as_command_value(key, value, subject):
    """What the command's parsed argument holds for a config value."""
    if key == "fit.grf_windows":
        return [float(v) for window in value for v in window]
    if key == "fit.fit_trial":
        return value.get(subject)
    if key == "simulate.variants":
        return sorted(value)
    return [float(v) for v in value] if isinstance(value, list) else value


def test_every_schema_option_has_a_path():
    assert sorted(PATHS) == sorted(_schema_options())
    assert sorted(f"{s}.{k}" for s, keys in CHANGED.items() for k in keys) == sorted(PATHS)
    assert sorted(f"fit.{k}" for k in CONFIG_FIT) == sorted(k for k in PATHS if k.startswith("fit."))
    for key, value in CONFIG_FIT.items():       # a third value: neither the default nor the subject's
        assert value not in (settings.config_schema()["properties"]["fit"]["properties"][key]["default"],
                             CHANGED["fit"][key]), key


def test_the_fit_functions_default_to_the_schema():
    """One home: the staged fit's and the fit stage's own defaults are the schema's."""
    staged, fit = StagedOptions(), FitOptions()
    for field in ("grf_unit_fraction", "angle_tolerance_deg", "torque_bound_factor", "coupling_bound_factor",
                  "pad_bound_factor", "max_rounds", "max_evaluations", "angle_track_landings",
                  "angle_track_tolerance_deg", "own_pad_landings", "activation_landings"):
        assert getattr(staged, field) == settings.default("fit", field), field
    assert [list(w) for w in staged.grf_windows] == [list(w) for w in settings.default("fit", "grf_windows")]
    assert (fit.replicates, fit.seed, fit.morris_trajectories) == (
        settings.default("fit", "bootstrap_replicates"), settings.default("fit", "random_seed"),
        settings.default("fit", "morris_trajectories"))


# --- the workflow: each option in each command, for the subject that set it only --------------

def _copy_subject(raw, name):
    shutil.copytree(REPO / "raw" / "S01", raw / name)
    path = raw / name / "subject.yaml"
    document = yaml.safe_load(path.read_text())
    document["subject"] = name
    return path, document


@pytest.fixture(scope="module")
def planned(tmp_path_factory):
    """A dry run of two copies of S01: the config file sets every fit.* option (CONFIG_FIT), S01 sets
    every stage option in its subject.yaml (CHANGED), S02 none (the config's fit, defaults elsewhere).
    Returns {subject: {command: [parsed arguments, ...]}} and the printed commands."""
    work = tmp_path_factory.mktemp("options")
    for name, options in (("S01", CHANGED), ("S02", None)):
        path, document = _copy_subject(work / "raw", name)
        if options:
            document["options"] = options
        path.write_text(yaml.safe_dump(document, sort_keys=False))
    (work / "config").mkdir()
    (work / "config" / "config.yaml").write_text(yaml.safe_dump({"subjects": ["S01", "S02"], "fit": CONFIG_FIT}))
    result = snakemake(work, "-n", "-p")
    assert result.returncode == 0, result.stderr[-3000:]
    parser, commands = build_parser(), {"S01": {}, "S02": {}}
    lines = [line for line in result.stdout.splitlines() if " -m pipeline " in line]
    for line in lines:
        words = shlex.split(line.split(" -m pipeline ", 1)[1].split(" 2>&1 ")[0])
        subject = "S01" if "processed/S01/" in line else "S02"
        commands[subject].setdefault(words[0], []).append(parser.parse_args(words))
    return commands, lines


@pytest.mark.parametrize("key", sorted(PATHS))
def test_each_option_reaches_every_command_that_uses_it_for_its_subject_alone(planned, key):
    commands, _ = planned
    section, name = key.split(".")
    run_value = CONFIG_FIT[name] if section == "fit" else _schema_options()[key]
    for command, argument in PATHS[key]:
        for subject, value in (("S01", CHANGED[section][name]), ("S02", run_value)):
            runs = commands[subject].get(command)
            assert runs, f"{subject}: no {command} job planned"
            given = sorted({getattr(r, argument) for r in runs}) if key == "simulate.variants" else None
            expected = _as_command_value(key, value, subject)
            if given is not None:
                assert given == expected, (subject, command)
            else:
                assert all(getattr(r, argument) == expected for r in runs), (subject, command, argument)


@pytest.mark.parametrize("subject, pad_factor", [("S01", 30.0), ("S02", 8.0)])
def test_the_fit_and_the_diagnosis_fit_the_same_parameters_within_the_same_bounds(planned, subject, pad_factor):
    """Changed fit options reach the diagnosis, from subject.yaml (S01) or the config file (S02): its
    rebuilt free parameters are the fit's, and the pad's bounds are the start x/÷ the factor that
    subject runs with, not the default (3)."""
    from pipeline.adapters.fit import STAGED_OPTION_NAMES, staged_options

    commands, _ = planned
    seed = read_parameter_file(SEED_FILE)
    built = {}
    for command in STAGED:
        options = staged_options(**{n: getattr(commands[subject][command][0], n) for n in STAGED_OPTION_NAMES})
        free = torque_parameters(seed, options)[0] + coupling_parameters(seed, [], options)[0]
        built[command] = ({f.address: (f.lower, f.upper) for f in free}, dataclasses.asdict(options))
    for command in DIAGNOSIS_JOBS:
        assert built[command] == built["fit"], command
    start = float(parameter_value(seed, "heel.normal.a"))
    lower, upper = built["fit"][0]["heel.normal.a"]
    assert (lower, upper) == pytest.approx((start / pad_factor, start * pad_factor))


def test_the_report_prints_the_subjects_options_and_where_each_came_from(planned):
    _, lines = planned
    for subject, source, factor in (("S01", "raw/S01/subject.yaml options:", 30.0),
                                    ("S02", "config/config.yaml", 8.0)):
        words = shlex.split(next(line for line in lines if " -m pipeline report " in line
                                 and f"processed/{subject}/" in line).split(" 2>&1 ")[0])
        config = json.loads(words[words.index("--config-json") + 1])
        sources = json.loads(words[words.index("--config-sources-json") + 1])
        assert config["fit"]["pad_bound_factor"] == factor
        assert sources["fit.pad_bound_factor"] == source
        assert sources["diagnosis.span_s"] == ("raw/S01/subject.yaml options:" if subject == "S01"
                                               else "default (workflow/schemas/config.schema.yaml)")


@pytest.mark.parametrize("where, expected", [
    ("subject", "subject.yaml: options.fit.pad_bound_factr: expected one of the known keys (activation_landings,"),
    ("subject_section", "subject.yaml: options.fitt: expected one of the known keys (diagnosis, fit, forces,"),
    ("config", "config.yaml: fit.pad_bound_factr: expected one of the known keys (activation_landings,"),
])
def test_a_misspelt_option_is_one_line_naming_the_file_the_key_and_the_known_ones(tmp_path, where, expected):
    path, document = _copy_subject(tmp_path / "raw", "S01")
    config = {"subjects": ["S01"]}
    if where == "subject":
        document["options"] = {"fit": {"pad_bound_factr": 30}}
    elif where == "subject_section":
        document["options"] = {"fitt": {"pad_bound_factor": 30}}
    else:
        config["fit"] = {"pad_bound_factr": 30}
    path.write_text(yaml.safe_dump(document, sort_keys=False))
    (tmp_path / "config").mkdir()
    (tmp_path / "config" / "config.yaml").write_text(yaml.safe_dump(config))
    result = snakemake(tmp_path, "-n")
    assert result.returncode != 0
    assert result.stderr.strip().splitlines() == [result.stderr.strip()]
    assert expected in result.stderr and "got an unknown key" in result.stderr
    assert "<input>" not in result.stderr


# --- the diagnosis with the fit's widened bounds: a real stage call ----------------------------

@pytest.fixture(scope="module")
def widened(tmp_path_factory):
    """A subject's fit outputs where the fit ran with pad_bound_factor 30 and left the heel pad's
    a at 5x its start (outside the default x3 bounds, inside x30)."""
    folder = tmp_path_factory.mktemp("widened")
    inputs = write_fit_inputs(folder, noise_n=2.0)
    seed = read_parameter_file(SEED_FILE)
    fitted = updated(seed, values={"heel.normal.a": 5.0 * float(parameter_value(seed, "heel.normal.a"))})
    (folder / "fit").mkdir()
    (folder / "fit" / "parameters.yaml").write_text(yaml.safe_dump(fitted.to_mapping(), sort_keys=False))
    (folder / "fit" / "fit.json").write_text(json.dumps({"fit_trial": "drop01"}))
    command = [sys.executable, "-m", "pipeline", "diagnose-rank", "--apriori", inputs["params"],
               "--fitted", str(folder / "fit" / "parameters.yaml"), "--fit-json", str(folder / "fit" / "fit.json"),
               "--trials", *inputs["trials"], "--touchdown", *inputs["touchdown"], "--landing", *inputs["landing"],
               "--grf", inputs["grf"], "--span-s", "0.1", "--out", str(folder / "ranking.json"),
               "--base", str(folder / "base.yaml")]
    return folder, command


def test_the_diagnosis_without_the_fits_bounds_names_the_file_and_the_option(widened):
    folder, command = widened
    result = subprocess.run(command, capture_output=True, text=True, cwd=REPO)
    assert result.returncode == 2, result.stderr[-2000:]
    line = result.stderr.strip()
    assert line.splitlines() == [line] and "<input>" not in line
    assert line.startswith(f"error: {folder / 'fit' / 'parameters.yaml'}: free: expected starting values inside")
    assert "fit.pad_bound_factor 3" in line and "heel.normal.a" in line
    assert not (folder / "ranking.json").exists()


def test_the_diagnosis_with_the_fits_bounds_refits_beyond_the_default_ones(widened):
    folder, command = widened
    result = subprocess.run(command + ["--pad-bound-factor", "30", "--max-evaluations", "2"],
                            capture_output=True, text=True, cwd=REPO)
    assert result.returncode == 0, result.stderr[-2000:]
    base = yaml.safe_load((folder / "base.yaml").read_text())
    start = float(parameter_value(read_parameter_file(SEED_FILE), "heel.normal.a"))
    # the base is refitted from the fitted 5x, two evaluations: still beyond the default x3 bound
    assert base["components"]["heel"]["normal"]["a"] > 3.0 * start
    assert json.loads((folder / "ranking.json").read_text())["span_s"] == pytest.approx(0.1)


def test_the_config_reference_lists_every_option_and_the_subjects_options():
    text = (REPO / "docs" / "config.md").read_text()
    missing = [key for key in PATHS if f"`{key}`" not in text]
    assert not missing, missing
    assert "options:" in text and "subject.yaml" in text


def test_an_error_no_adapter_attributed_names_the_command_and_the_files_it_was_given(tmp_path, monkeypatch, capsys):
    """A pure function's error reaching the command line unattributed still names where its value
    came from: the command and the files given to it, never a placeholder."""
    import types

    from pipeline import cli
    from pipeline.errors import InputError

    def handler(**_):
        raise InputError(None, "heel.normal.b", "a positive exponent", -1.0)

    module = types.ModuleType("stand_in_adapter")
    module.handler = handler
    monkeypatch.setitem(sys.modules, "stand_in_adapter", module)
    monkeypatch.setitem(cli.ADAPTERS, "simulate", "stand_in_adapter:handler")
    params, initial = tmp_path / "parameters.yaml", tmp_path / "drop01.yaml"
    params.write_text("{}\n")
    initial.write_text("{}\n")
    status = cli.main(["simulate", "--params", str(params), "--initial", str(initial), "--variant", "rigid",
                       "--out", str(tmp_path / "out.csv"), "--flags", str(tmp_path / "out.json")])
    line = capsys.readouterr().err.strip()
    assert status == 2 and line.splitlines() == [line] and "<input>" not in line
    assert line.startswith("error: python -m pipeline simulate (one of ") and str(params) in line
    assert line.endswith("heel.normal.b: expected a positive exponent, got -1.0")


def test_the_diagnosis_scores_the_fits_grf_windows_over_its_span():
    """The fit's windows stretched to the diagnosis span (the defaults become 0-50 ms weighted 2 and
    50-200 ms weighted 1); windows that all start after the span are one line naming the option."""
    from pipeline.adapters.diagnosis import _attributed
    from pipeline.diagnosis.stage import span_windows
    from pipeline.errors import InputError

    assert span_windows(settings.FIT_GRF_WINDOWS, 0.2) == ((0.0, 0.05, 2.0), (0.05, 0.2, 1.0))
    assert span_windows(((0.0, 0.03, 4.0), (0.03, 0.12, 1.0), (0.12, 0.3, 0.5)), 0.1) == (
        (0.0, 0.03, 4.0), (0.03, 0.1, 1.0))
    with pytest.raises(InputError) as raised:
        span_windows(((0.25, 0.3, 1.0),), 0.2)
    error = _attributed(raised.value, paths={"fitted": "fit/parameters.yaml", "fit_json": "fit/fit.json",
                                             "grf": "landing_grf.csv"}, options=StagedOptions())
    assert str(error).startswith("command line: --grf-windows (config fit.grf_windows): expected a window "
                                 "starting before the diagnosis span ends (0.2 s)")
