"""End to end through the command the workflow's jobs share (python -m pipeline diagnose: the
adapter, every job in order) on a subject's files in the fit stage's layout, with a concealed
effect known: heel-pad bottoming at 4e9 N/m^2 in the truth, two landings (one fitted, one held out),
2 N plate noise, no nuisance. The base is fitted by the fit stage's own staged fit."""
from __future__ import annotations

import json
import re
import subprocess
import sys
from pathlib import Path

import pandas as pd
import pytest
import yaml

from benchmarks.diagnosis.cases import build_case
from pipeline.adapters import files
from pipeline.fit.staged import staged_fit

REPO = Path(__file__).resolve().parents[1]


def _write_subject(folder: Path, case, fitted):
    files.write_yaml(folder / "model" / "parameters.yaml", case.model.to_mapping())
    files.write_yaml(folder / "fit" / "parameters.yaml", fitted.to_mapping())
    files.write_json(folder / "fit" / "fit.json", {"fit_trial": case.trials[0].name})
    rows = []
    for trial in case.trials:
        files.write_yaml(folder / "model" / "touchdown" / f"{trial.name}.yaml", {"initial": dict(trial.initial)})
        files.write_json(folder / "trials" / trial.name / "landing_kinematics.json",
                         {"angles_after_deg": trial.angles_deg, "after_touchdown_s": trial.angle_time_s})
        flight = pd.DataFrame({"trial": trial.name, "time_from_touchdown_s": -0.2 + pd.RangeIndex(200) / 1200.0,
                               "vertical_n": case.flight_noise_n[:200]})
        rows += [flight, pd.DataFrame({"trial": trial.name, "time_from_touchdown_s": trial.time_s,
                                       "vertical_n": trial.grf_y_n})]
    files.write_csv(folder / "landing_grf.csv", pd.concat(rows, ignore_index=True))


@pytest.fixture(scope="module")
def diagnosed(tmp_path_factory):
    """The diagnose command run once on the case (about 40 s): (folder, diagnosis.json, stderr)."""
    tmp_path = tmp_path_factory.mktemp("diagnose")
    case = build_case({"name": "W1", "seed": 21, "nuisance": False, "noise_n": 2.0,
                       "extension": {"heel_pad_bottoming": {"stiffness_n_per_m2": 4e9}}}, trials=2)
    fitted = staged_fit(case.model, fit_trial=case.trials[0]).params
    _write_subject(tmp_path, case, fitted)
    names = [t.name for t in case.trials]
    command = [sys.executable, "-m", "pipeline", "diagnose", "--apriori", str(tmp_path / "model/parameters.yaml"),
               "--fitted", str(tmp_path / "fit/parameters.yaml"), "--fit-json", str(tmp_path / "fit/fit.json"),
               "--trials", *names, "--touchdown", *[str(tmp_path / f"model/touchdown/{n}.yaml") for n in names],
               "--landing", *[str(tmp_path / f"trials/{n}/landing_kinematics.json") for n in names],
               "--grf", str(tmp_path / "landing_grf.csv"),
               "--calibration", str(REPO / "pipeline/diagnosis/calibration.yaml"),
               "--out", str(tmp_path / "diagnosis.json"), "--figure", str(tmp_path / "diagnosis/before_after.png")]
    result = subprocess.run(command, capture_output=True, text=True, cwd=REPO)
    assert result.returncode == 0, result.stderr[-3000:]
    return tmp_path, json.loads((tmp_path / "diagnosis.json").read_text()), result.stderr


def test_diagnose_command_writes_every_job_record_without_wall_times(diagnosed):
    tmp_path, diagnosis, stderr = diagnosed
    for key in ("verdict", "extension", "mismatch", "before", "after", "finding"):
        assert key in diagnosis
    # bottoming is the best candidate and lowers the held-out error, whatever the verdict
    best = max((c for c in diagnosis["details"]["candidates"] if "skipped" not in c), key=lambda c: c["reduction"])
    assert best["names"] == ["heel_pad_bottoming"] and best["reduction"] > 0.3
    assert " BW " in diagnosis["finding"]
    # the residual is located on the fitted landing, and the finding names it
    assert diagnosis["finding"].startswith(f"On {diagnosis['mismatch']['trial']}, the fitted landing, ")
    assert diagnosis["mismatch"]["trial"] in diagnosis["details"]["fit_trials"]
    assert diagnosis["details"]["noise"]["plate_noise_n"] == pytest.approx(2.0, rel=0.2)
    # the default options, those the thresholds were calibrated with: nothing said of them
    assert diagnosis["details"]["options_changed"] == [] and "calibrated with" not in diagnosis["finding"]
    for k in (1, 2, 3):
        assert (tmp_path / "diagnosis" / f"refit_{k}.json").exists()
    assert (tmp_path / "diagnosis" / "before_after.png").stat().st_size > 10_000
    assert yaml.safe_load((tmp_path / "diagnosis" / "base.yaml").read_text())["bodies"]
    # wall times go to the log, never into a stored file (a rebuild gives the same bytes)
    assert re.search(r"refit \S+: \d+ evaluations in \d+\.\d s", stderr)
    for path in [tmp_path / "diagnosis.json", *(tmp_path / "diagnosis").glob("*.json")]:
        assert '"seconds"' not in path.read_text(), path.name


def test_every_refit_says_where_it_is_while_it_runs(diagnosed):
    """Progress lines on stderr (the rule's log) during each refit, not only its closing line:
    which slot, which start of how many, and every engine iteration with its cost."""
    _, diagnosis, stderr = diagnosed
    lines = stderr.splitlines()
    assert any(re.match(r"base over 0-[\d.]+ s: iteration 1: best cost \S+, \d+ evaluations, \d+\.\d s", line)
               for line in lines)
    refitted = [c for c in diagnosis["details"]["candidates"] if "skipped" not in c and c["slot"] != "pair"]
    assert refitted
    for candidate in refitted:
        name = candidate["names"][0]
        announced = lines.index(next(line for line in lines if re.match(rf"slot {candidate['slot'] + 1} of 3: "
                                                                        rf"{name} \(score ", line)))
        done = lines.index(next(line for line in lines if line.startswith(f"refit {name}: ")))
        during = lines[announced + 1:done]
        starts = [re.match(rf"refit {name}, start (\d+) of (\d+): at most \d+ evaluations", line) for line in during]
        starts = [m for m in starts if m]
        assert starts and int(starts[0].group(1)) == 1 and int(starts[-1].group(1)) == int(starts[-1].group(2))
        assert any(re.match(rf"refit {name}, start \d+ of \d+: iteration \d+: best cost", line) for line in during)


def test_diagnose_command_names_the_concealed_extension(diagnosed):
    _, diagnosis, _ = diagnosed
    assert diagnosis["verdict"] == "extension_found"
    assert diagnosis["extension"] == "heel_pad_bottoming"
    assert diagnosis["after"]["rms_error_percent_span"] < diagnosis["before"]["rms_error_percent_span"]
    # recovered within 25 % (two landings, 2 N noise; the benchmark's large-size cases come back within 10 %)
    values = diagnosis["details"]["extension_values"]["heel_pad_bottoming"]
    assert values["stiffness_n_per_m2"] == pytest.approx(4e9, rel=0.25)
    assert "heel_pad_bottoming" in diagnosis["finding"]
    # the finding's parameters with their interval: the same values, in their units, a positive
    # interval around each, the stiffness's wide enough to be honest about one fitted landing
    found = diagnosis["extension_parameters"]["heel_pad_bottoming"]
    stiffness = found["stiffness_n_per_m2"]
    assert stiffness["value"] == pytest.approx(values["stiffness_n_per_m2"]) and stiffness["unit"] == "N/m^2"
    assert 0 < stiffness["low"] < stiffness["value"] < stiffness["high"] and stiffness["refitted"]
    assert found["onset_fraction"]["unit"] == "1"


def test_options_other_than_the_calibrated_defaults_are_named():
    """A run whose fit or span options are not the defaults the thresholds were calibrated with is
    told so, by config key; the defaults themselves (the windows as the command's flat list) are not."""
    from pipeline import settings
    from pipeline.adapters.diagnosis import changed_options
    from pipeline.adapters.fit import STAGED_OPTION_NAMES
    from pipeline.diagnosis.finding import options_sentence

    defaults = {name: settings.default("fit", name) for name in STAGED_OPTION_NAMES}
    defaults["grf_windows"] = [v for window in defaults["grf_windows"] for v in window]
    span = settings.default("diagnosis", "span_s")
    assert changed_options(span_s=span, **defaults) == []
    changed = changed_options(span_s=0.18, **{**defaults, "own_pad_landings": "forefoot", "pad_bound_factor": 10.0})
    assert changed == ["diagnosis.span_s", "fit.own_pad_landings", "fit.pad_bound_factor"]
    sentence = options_sentence(changed)
    assert all(key in sentence for key in changed) and "false-positive rate may not hold" in sentence
    assert options_sentence([]) == ""


def _entry_command(folder: Path, *extra):
    names = sorted(path.stem for path in (folder / "model" / "touchdown").glob("*.yaml"))
    return [sys.executable, "-m", "pipeline", "diagnose-entry", "--apriori", str(folder / "model/parameters.yaml"),
            "--fitted", str(folder / "fit/parameters.yaml"), "--fit-json", str(folder / "fit/fit.json"),
            "--trials", *names, "--touchdown", *[str(folder / f"model/touchdown/{n}.yaml") for n in names],
            "--landing", *[str(folder / f"trials/{n}/landing_kinematics.json") for n in names],
            "--grf", str(folder / "landing_grf.csv"), "--base", str(folder / "diagnosis/base.yaml"),
            "--ranking", str(folder / "diagnosis/ranking.json"), *extra]


def test_an_entry_refitted_by_hand_is_the_slot_refit_and_bad_values_are_one_line(diagnosed, tmp_path):
    """diagnose-entry on a ranked entry repeats its slot's refit (same start, budget and numbers); an
    entry that is no candidate is refitted from its defaults, with no verdict; a value outside the
    entry's bounds or an unknown entry is one line naming the option."""
    folder, diagnosis, _ = diagnosed
    slot = next(c for c in diagnosis["details"]["candidates"] if c.get("names") == ["heel_pad_bottoming"])
    out = tmp_path / "entry.json"
    result = subprocess.run(_entry_command(folder, "--entry", "heel_pad_bottoming", "--out", str(out),
                                           "--params-out", str(tmp_path / "entry.yaml")),
                            capture_output=True, text=True, cwd=REPO)
    assert result.returncode == 0, result.stderr[-2000:]
    record = json.loads(out.read_text())
    assert record["slot"] == "entry" and record["names"] == ["heel_pad_bottoming"]
    assert record["reduction"] == pytest.approx(slot["reduction"], abs=1e-9)
    assert "no calibrated threshold" in result.stdout
    result = subprocess.run(_entry_command(folder, "--entry", "two_feet", "--out", str(out),
                                           "--params-out", str(tmp_path / "entry.yaml")),
                            capture_output=True, text=True, cwd=REPO)
    assert result.returncode == 0, result.stderr[-2000:]
    record = json.loads(out.read_text())
    assert record["names"] == ["two_feet"] and set(record["extension_parameters"]["two_feet"]) == {
        "heel_gap_m", "forefoot_gap_fraction", "first_foot_share"}
    # the workflow's plates slot: a subject with one plate gets its skipped record at once
    result = subprocess.run(_entry_command(folder, "--entry", "two_feet", "--plate-weight", "1", "--only-with-plates",
                                           "--out", str(out), "--params-out", str(tmp_path / "entry.yaml")),
                            capture_output=True, text=True, cwd=REPO)
    assert result.returncode == 0, result.stderr[-2000:]
    assert json.loads(out.read_text()) == {"slot": "entry", "skipped": "no trial has a foot on each of two plates "
                                                                       "(landing_grf.csv: plate_<name>_vertical_n)"}
    for extra, message in ((("--entry", "two_feet", "--values", "heel_gap_m=0.5"),
                            r"^error: command line: --entry two_feet --values: two_feet\.heel_gap_m: expected a value "
                            r"from 0 to 0\.03"),
                           (("--entry", "two_feet", "--values", "heel_gap_m"),
                            r"^error: command line: --values: expected name=number pairs"),
                           (("--entry", "two_feet", "--plate-weight", "-1"),
                            r"^error: command line: --plate-weight: expected a positive number"),
                           (("--entry", "wings"), r"^error: command line: --entry: expected a library entry, one of \[")):
        result = subprocess.run(_entry_command(folder, *extra, "--out", str(tmp_path / "bad.json"),
                                               "--params-out", str(tmp_path / "bad.yaml")),
                                capture_output=True, text=True, cwd=REPO)
        assert result.returncode == 2 and re.match(message, result.stderr.strip().splitlines()[-1]), result.stderr
        assert not (tmp_path / "bad.json").exists()
