"""Round trip: the workflow measures what the generator made.

S01 (raw/S01, committed) and two subjects varied around it (suite-roundtrip:
C3D TYPE-4 plates, other couplings and pads, one with a concealed extension)
go through the real Snakefile, run from a copy of the code that holds no
specs and no answer keys, so the pipeline cannot have read the truth. Each
measured quantity is compared with its answer key; every tolerance is
computed below from the noise the generator put in (docs/synthetic.md):

- touchdown: the forces stage reports the first plate sample above 20 N; the
  truth is the model's first contact. The force reaches 20 N within 0.4 ms
  (pad law), the amplifier delays by its group delay sqrt(2) / (2 pi 500 Hz) =
  0.45 ms, the sample grid adds up to 1/1200 s: 0 <= measured - truth < 2 samples.
- peak force: against the truth after the amplifier and sampling (noise-free):
  4 SD of the Fz noise + half an ADC step + the drift since the baseline window.
- body mass: the plate's drift since the baseline (static: its offset too, the
  plate never unloads there) and the quiet-standing sway's bias.
- angles: against the lines between the noise-free markers (what the markers
  say, skin motion included): 4 SD of the angle noise sqrt(2) sigma / L of the
  marker pair (L the marker spacing), before the low-pass (which only lowers it).
- angular velocities: 4 standard errors of the quadratic flight fit's slope
  (its design matrix over the fit window, the same angle noise).
- landmark velocities: 4 standard errors of the linear / known-gravity fit.
- Table 4: magnitudes within the bone markers' own skin motion (their skin
  fraction over the array's, of the magnitude) + 1 mm (noise raises a peak by
  about one noise SD); peak frequencies within one bin of the window (1/T).
"""
from __future__ import annotations

import json
import math
import os
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
import yaml

from pipeline import settings
from pipeline.kinematics import COM_MODEL
from pipeline.synthetic.plate import Amplifier, PlateNoise
from pipeline.synthetic.realism import MarkerRealism

REPO = Path(__file__).resolve().parents[1]
SPECS = REPO / "pipeline" / "synthetic" / "specs"
SUBJECTS = ("S01", "R01", "R02")
PLATE_HZ = 1200.0
MARKER_HZ = 240.0
NOISE = PlateNoise()
MARKERS = MarkerRealism()
SEGMENTS = ("foot", "shank", "thigh", "trunk")


def _copy_code(target: Path) -> None:
    """The code the workflow runs, without the generator's specs and answer keys."""
    ignore = shutil.ignore_patterns("specs", "*.answer.yaml", "__pycache__")
    for name in ("pipeline", "model", "workflow"):
        shutil.copytree(REPO / name, target / name, ignore=ignore)
    # the numba cache is keyed on the model's sources (model/_kernel_cache.py): reuse it
    for cache in (REPO / "model").rglob("__pycache__"):
        shutil.copytree(cache, target / cache.relative_to(REPO), dirs_exist_ok=True)
    shutil.copy(REPO / "Snakefile", target / "Snakefile")


@pytest.fixture(scope="module")
def roundtrip(tmp_path_factory):
    from pipeline.synthetic.suite import write_suite

    work = tmp_path_factory.mktemp("roundtrip")
    code, run, suite = work / "code", work / "run", work / "suite"
    _copy_code(code)
    write_suite(SPECS / "suite-roundtrip.yaml", out=suite)
    shutil.copytree(REPO / "raw" / "S01", run / "raw" / "S01")
    for name in SUBJECTS[1:]:
        shutil.copytree(suite / "raw" / name, run / "raw" / name)
    config = yaml.safe_load((REPO / "config" / "config.yaml").read_text())
    config["subjects"] = list(SUBJECTS)
    (run / "config").mkdir()
    (run / "config" / "config.yaml").write_text(yaml.safe_dump(config))
    env = {**os.environ, "PYTHONPATH": str(code)}
    where = subprocess.run([sys.executable, "-c", "import pipeline; print(pipeline.__file__)"], env=env,
                           cwd=run, capture_output=True, text=True).stdout.strip()
    # the measured quantities below, and what they are made from: the fit, the diagnosis and the
    # report add nothing to them (the whole chain runs end to end in the session workflow fixture)
    targets = [f"processed/{name}/{path}" for name in SUBJECTS
               for path in ("landings.csv", "inertia/table1.csv", "softtissue/shank.json", "softtissue/thigh.json")]
    targets += s01_opensim_targets(config)
    result = subprocess.run([sys.executable, "-m", "snakemake", "--snakefile", str(code / "Snakefile"),
                             "--cores", "2", "--directory", str(run), *targets], env=env, capture_output=True,
                            text=True)
    answers = {"S01": yaml.safe_load((SPECS / "S01.answer.yaml").read_text())}
    for name in SUBJECTS[1:]:
        answers[name] = yaml.safe_load((suite / "answers" / f"{name}.answer.yaml").read_text())
    return {"run": run, "code": code, "where": where, "result": result, "answers": answers, "config": config}


def s01_opensim_targets(config) -> list[str]:
    """S01's hand-off to OpenSim (workflow/rules/opensim.smk): the model, and per landing its markers,
    plate loads and the simulated landing of every variant as coordinates."""
    trials = yaml.safe_load((REPO / "raw" / "S01" / "subject.yaml").read_text())["trials"]
    landings = [name for name, entry in trials.items() if entry["role"] == "landing"]
    variants = config.get("simulate", {}).get("variants") or settings.default("simulate", "variants")
    folder = "processed/S01/opensim"
    return [f"{folder}/model.osim"] + [f"{folder}/{trial}_{name}" for trial in landings
                                       for name in ("markers.trc", "grf.mot", "external_loads.xml")] \
        + [f"{folder}/{trial}_{variant}_coordinates.mot" for trial in landings for variant in variants]


def _processed(roundtrip, subject, *parts):
    return roundtrip["run"] / "processed" / subject / Path(*parts)


def _json(path):
    return json.loads(Path(path).read_text())


def test_the_workflow_ran_without_the_truth_in_reach(roundtrip):
    assert roundtrip["result"].returncode == 0, roundtrip["result"].stderr[-4000:]
    assert Path(roundtrip["where"]).is_relative_to(roundtrip["code"])
    assert not list(roundtrip["code"].rglob("*answer*")) and not list(roundtrip["code"].rglob("specs"))


@pytest.mark.parametrize("subject", SUBJECTS)
def test_touchdown_and_peak_force(roundtrip, subject):
    answer = roundtrip["answers"][subject]
    # Fz noise, half a count of the coarsest Fz step of the plates used (Bertec 4 kN/V, bridge 2.5 kN/V,
    # +-10 V over 16 bits), and the drift over the <= 0.3 s from the baseline window to the peak
    step_n = 4000.0 * 20.0 / 2 ** 16
    tolerance_n = 4 * NOISE.noise_sd_n_nm[2] + step_n / 2 + abs(NOISE.drift_n_nm_per_s[2]) * 0.3
    for trial, truth in answer["trials"].items():
        if truth["role"] == "static":
            continue
        events = _json(_processed(roundtrip, subject, "trials", trial, "events.json"))
        late = events["touchdown_s"] - truth["touchdown_s"]
        assert -1e-6 <= late < 2 / PLATE_HZ, (trial, late)
        assert events["peak_vertical_n"] == pytest.approx(truth["peak_grf_recorded_n"], abs=tolerance_n), trial


@pytest.mark.parametrize("subject", SUBJECTS)
def test_body_mass(roundtrip, subject):
    answer = roundtrip["answers"][subject]
    mass = _json(_processed(roundtrip, subject, "body_mass.json"))
    g = settings.GRAVITY_M_PER_S2
    # quiet-standing sway: a 0.2 % sinusoid (pipeline.synthetic.trials.STANDING_SWAY_FRACTION) whose
    # mean over a short stretch is at most its amplitude
    sway_n = 0.002 * answer["body_mass_kg"] * g
    for estimate in mass["estimates"]:
        static = answer["trials"][estimate["trial"]]["role"] == "static"
        # a landing's baseline is its flight: the drift since then (< 2.5 s); a static trial keeps
        # the plate's offset (it never unloads) and all its drift
        drift_n = abs(NOISE.drift_n_nm_per_s[2]) * 2.5 + (abs(NOISE.offset_n_nm[2]) if static else 0.0)
        assert estimate["mass_kg"] == pytest.approx(answer["body_mass_kg"], abs=(drift_n + sway_n) / g), estimate


def _marker_spacing(answer, segment):
    """The marker pair's spacing [m] on each segment line, from the truth's body plan."""
    bodies = answer["truth"]["bodies"]
    points = bodies["foot"]["points"]
    lengths = {"foot": points["heel"][0] - points["metatarsal_heads"][0], "shank": bodies["shank"]["length_m"],
               "thigh": bodies["thigh"]["length_m"]}
    trunk = bodies["trunk"]
    lengths["trunk"] = trunk["length_m"] / 2 + trunk["com_above_midpoint_m"] - trunk["points"]["shoulder"][0]
    return lengths[segment]


def _slope_se(window_s, rate_hz, degree, sd):
    """Standard errors of the value and the slope at the window's end (extrapolated
    by up to one sample) of a least-squares polynomial through equally spaced samples."""
    tau = -np.arange(int(round(window_s * rate_hz)) + 1)[::-1] / rate_hz - 1 / rate_hz
    design = np.vander(tau, degree + 1, increasing=True)
    covariance = np.linalg.inv(design.T @ design) * sd ** 2
    return math.sqrt(covariance[0, 0]), math.sqrt(covariance[1, 1])


@pytest.mark.parametrize("subject", SUBJECTS)
def test_angles_and_rates_at_touchdown_and_40_ms(roundtrip, subject):
    answer = roundtrip["answers"][subject]
    table = pd.read_csv(_processed(roundtrip, subject, "landings.csv")).set_index("trial")
    for trial, truth in answer["trials"].items():
        if truth["role"] != "landing":
            continue
        row = table.loc[trial]
        for segment in SEGMENTS:
            sd = math.sqrt(2) * MARKERS.noise_sd_m / _marker_spacing(answer, segment)     # rad
            for instant, column in (("touchdown", "touchdown"), ("after", "40ms")):
                expected = truth["marker_angles_deg"][instant][segment]
                measured = row[f"angle_{segment}_{column}_deg"]
                error = (measured - expected + 180) % 360 - 180
                assert abs(error) <= math.degrees(4 * sd), (trial, segment, instant, measured, expected)
            _, rate_se = _slope_se(settings.FLIGHT_ANGLE_WINDOW_S, MARKER_HZ, 2, sd)
            assert row[f"angular_velocity_{segment}_touchdown_deg_per_s"] == pytest.approx(
                truth["touchdown"]["angular_velocities_deg_per_s"][segment], abs=math.degrees(4 * rate_se))


@pytest.mark.parametrize("subject", SUBJECTS)
def test_landmark_and_com_velocities_at_touchdown(roundtrip, subject):
    answer = roundtrip["answers"][subject]
    window = settings.FLIGHT_WINDOW_S
    _, se = _slope_se(window, MARKER_HZ, 1, MARKERS.noise_sd_m)
    for trial, truth in answer["trials"].items():
        if truth["role"] != "landing":
            continue
        landing = _json(_processed(roundtrip, subject, "trials", trial, "landing_kinematics.json"))
        velocities = truth["landmark_velocity_touchdown_m_per_s"]
        for name, expected in velocities.items():
            assert landing["landmark_velocity_touchdown_m_per_s"][name] == pytest.approx(expected, abs=4 * se), name
        # the COM estimate is the COM_MODEL mix of the landmarks: its velocity that mix of the true ones
        estimate = sum(m * ((1 - f) * np.array(velocities[a]) + f * np.array(velocities[b]))
                       for m, a, b, f in COM_MODEL.values())
        assert landing["com_velocity_touchdown_m_per_s"] == pytest.approx(estimate, abs=4 * se)
        # and the touchdown speed is the model's within 2 %: the estimate's fractions are not
        # this subject's, which shows in the horizontal velocity (docs/synthetic.md)
        assert landing["com_velocity_touchdown_m_per_s"][1] == pytest.approx(
            truth["com_velocity_touchdown_m_per_s"][1], rel=0.02)


@pytest.mark.parametrize("subject", SUBJECTS)
@pytest.mark.parametrize("segment", ("shank", "thigh"))
def test_table4_magnitude_and_peak_frequencies(roundtrip, subject, segment):
    answer = roundtrip["answers"][subject]
    truth = answer["softtissue"][segment]
    spec = yaml.safe_load((SPECS / "S01.yaml").read_text())["impact_tests"][segment]
    bone_fraction = max(m["skin"]["fraction"] for m in spec["bone_markers"].values())
    measured = _json(_processed(roundtrip, subject, "softtissue", f"{segment}.json"))
    tolerance = truth["magnitude_m"] * bone_fraction / spec["array"]["skin_fraction"] + 0.001
    assert measured["magnitude_mean_cm"] / 100 == pytest.approx(truth["magnitude_m"], abs=tolerance)
    window = settings.SPECTRUM_WINDOW_S
    resolution = 1.0 / (window[1] - window[0])
    for frequency in truth["peak_frequencies_hz"]:
        assert min(abs(f - frequency) for f in measured["peak_frequencies_hz"]) <= resolution, measured


@pytest.mark.parametrize("subject", SUBJECTS[1:])
def test_table1_where_the_subject_gives_its_inertia(roundtrip, subject):
    """The varied subjects give their inertia (subject.yaml segment_inertia, the truth's
    bodies before extensions): the inertia stage's Table 1 holds it as given, to the
    9 significant digits processed tables keep."""
    truth = roundtrip["answers"][subject]["truth"]["bodies"]
    table = pd.read_csv(_processed(roundtrip, subject, "inertia", "table1.csv")).set_index(["segment", "type"])
    riders = {b["rides_on"]: name for name, b in truth.items() if b.get("rides_on") and name.endswith("_soft")}
    for bone in ("shank", "thigh", "trunk"):
        for kind, name in (("bone", bone), ("soft tissue", riders[bone])):
            row = table.loc[(bone, kind)]
            expected = truth[name]
            if name == "trunk_soft" and "viscera" in truth:      # measured tissue holds the viscera too
                expected = {**expected, "mass_kg": expected["mass_kg"] + truth["viscera"]["mass_kg"]}
            assert row["mass_kg"] == pytest.approx(expected["mass_kg"], rel=1e-8), (bone, kind)
            if name == bone:
                assert row["moment_of_inertia_kg_m2"] == pytest.approx(expected["moment_of_inertia_kg_m2"], rel=1e-8)
                assert row["length_m"] == pytest.approx(expected["length_m"], rel=1e-8)


def test_s01_export_passes_opensims_checks(roundtrip, tmp_path):
    """The demo subject's processed/S01/opensim/ in OpenSim itself (tests/support/opensim_checks.py,
    docs/opensim.md), inverse kinematics on its exported markers within 1 cm RMS."""
    from tests.support.opensim_checks import assert_export_passes

    assert roundtrip["result"].returncode == 0, roundtrip["result"].stderr[-4000:]
    found = assert_export_passes(_processed(roundtrip, "S01"), tmp_path, ik_bound_m=0.01)
    assert sorted(found["ik_rms_m"]) == ["drop01", "drop02"]
