"""The synthetic-subject generator: its truth is the model, its flight rigid, its
impact tests the model's own components; S01 regenerates to the same bytes and
hides its effect; no pipeline code reads an answer key."""
from __future__ import annotations

import math
import re
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import yaml

from model import parse_parameters, simulate, updated
from model.impact_test import impact_test_parameters
from pipeline.synthetic.cli import base_of, load_spec
from pipeline.synthetic.geometry import RestGeometry, marker_point, simulated_markers
from pipeline.synthetic.subject import _rng, _touchdown
from pipeline.synthetic.truth import truth_parameters
from pipeline.synthetic import trials
from tests.support.reference_env import in_reference_environment, same_c3d, same_text_table, same_tree

REPO = Path(__file__).resolve().parents[1]
SPEC_PATH = REPO / "pipeline" / "synthetic" / "specs" / "S01.yaml"
SPEC = load_spec(SPEC_PATH)
BASE = base_of(SPEC, spec_path=SPEC_PATH)
TRUTH = truth_parameters(BASE, values=SPEC["truth"]["values"], extensions=SPEC["truth"]["extensions"])
WITHOUT = truth_parameters(BASE, values=SPEC["truth"]["values"])
ANSWER = yaml.safe_load((SPEC_PATH.with_name("S01.answer.yaml")).read_text())


def _points(params):
    return {k: marker_point(params, {f: v for f, v in e.items() if f != "landmark"}, field=k)
            for k, e in SPEC["markers"].items()}


# S01's truth without the ankle's torque at touchdown: then only gravity and the joint dampers (the
# joints turn at touchdown) act at t = 0 (contact force, coupling and joint deflections start at
# zero), so one fine step into the simulation the markers still move at their touchdown velocities
# to a few mm/s (gravity alone: g h = 0.8 mm/s between the backward and the forward difference)
PASSIVE = updated(parse_parameters(TRUTH), values={"ankle_torque.initial_torque_n_m": 0.0}).to_mapping()


@pytest.fixture(scope="module")
def landing():
    touchdown = _touchdown(SPEC["landings"], _rng(SPEC["seed"], "landing", 0)[0], gravity=9.81, drop_height_m=0.43)
    params = parse_parameters(PASSIVE)
    return trials.landing(PASSIVE, touchdown=touchdown, points=_points(params), samples_before=1200,
                          contact_s=0.1, standing_s=0.0), touchdown


def test_flight_meets_the_simulation_at_touchdown(landing):
    made, touchdown = landing
    params = parse_parameters(PASSIVE).with_initial(touchdown)
    points = _points(params)
    # the rigid flight at t = 0 is the simulation's first pose ...
    flight = trials._rigid_approach(params, made.result, points, [0.0], gravity_m_per_s2=params.gravity_m_per_s2)
    first = simulated_markers(made.result, points, rows=slice(0, 2))
    for label in points:
        assert flight[label][0] == pytest.approx(first[label][0], abs=1e-12), label
        # ... and its velocity there the model's
        after = (first[label][1] - first[label][0]) * trials.FINE_HZ
        assert made.touchdown_velocity[label] == pytest.approx(after, abs=0.005), label


def test_flight_bodies_are_rigid_and_the_com_falls_freely(landing):
    made, touchdown = landing
    params = parse_parameters(PASSIVE).with_initial(touchdown)
    tau = made.trial.marker_time_s[made.trial.marker_time_s < 0]
    markers = {k: xy[:len(tau)] for k, xy in made.trial.markers_m.items()}
    # two markers on the foot keep their distance through the flight
    d = np.linalg.norm(markers["RMT2"] - markers["RHEE"], axis=1)
    assert np.ptp(d) < 1e-12
    # the whole-body COM of the rest geometry follows g exactly in flight
    angles = {b: params.initial.angles_rad[b] + params.initial.angular_velocities_rad_per_s[b] * tau
              for b in params.plan.skeleton}
    relative, whole = RestGeometry.of(params).positions(angles, {"heel": ("foot", 0.1385, 0.03)})
    com = markers["RHEE"] - relative["heel"] + whole
    dt = np.median(np.diff(tau))
    assert np.diff(com[:, 1], 2) / dt ** 2 == pytest.approx(-params.gravity_m_per_s2, abs=1e-6)
    assert np.abs(np.diff(com[:, 0], 2)).max() < 1e-12


def test_the_truth_is_the_base_set_with_the_library_extension():
    from model import updated
    from model.library import EXTENSIONS

    expected = updated(parse_parameters(BASE), values=SPEC["truth"]["values"]).to_mapping()
    for name, values in SPEC["truth"]["extensions"].items():
        expected = EXTENSIONS[name].apply(expected, **values)
    assert TRUTH == parse_parameters(expected).to_mapping() == ANSWER["truth"]
    assert sum(b["mass_kg"] for b in TRUTH["bodies"].values()) == pytest.approx(ANSWER["body_mass_kg"])
    assert ANSWER["body_mass_kg"] == pytest.approx(SPEC["anthropometry"]["body_mass_kg"], abs=0.01)


def test_the_concealed_effect_shows_in_the_grf_beyond_noise_and_trial_spread():
    """S01's viscera change its landing GRF more than its two trials differ from each
    other (30-200 ms after touchdown, past the impact peak the angles govern) and
    far more than the plate's noise (1 N, 0.001 BW)."""
    weight = ANSWER["body_mass_kg"] * 9.81
    window = slice(int(0.03 * 1200), int(0.2 * 1200) + 1)
    with_, effect = [], []
    for trial in ("drop01", "drop02"):
        touchdown = ANSWER["trials"][trial]["touchdown"]
        a = simulate(TRUTH, duration_s=0.2, initial=touchdown).table["grf_y_n"].to_numpy() / weight
        b = simulate(WITHOUT, duration_s=0.2, initial=touchdown).table["grf_y_n"].to_numpy() / weight
        with_.append(a)
        effect.append(np.sqrt(np.mean((a - b)[window] ** 2)))
    spread = np.sqrt(np.mean((with_[0] - with_[1])[window] ** 2))
    assert min(effect) > 1.2 * spread and min(effect) > 20 * 0.001
    # and S01 still looks like the seed: peak near 16.4 BW
    assert max(np.max(c) for c in with_) == pytest.approx(16.4, rel=0.05)


def test_impact_test_is_one_leg_of_the_landing_set():
    test = impact_test_parameters(TRUTH, test="shank", speed_m_per_s=2.0)
    mapping = test.mapping
    assert set(mapping["bodies"]) == {"thigh", "shank", "foot", "thigh_soft", "shank_soft"}
    for name, body in mapping["bodies"].items():
        assert body["mass_kg"] == pytest.approx(TRUTH["bodies"][name]["mass_kg"] / 2)
    coupling = mapping["components"]["shank_coupling"]["axial"]
    original = TRUTH["components"]["shank_coupling"]["axial"]
    # per leg: half the mass on half the spring, the same frequency
    assert coupling["k1_n_per_m"] / mapping["bodies"]["shank_soft"]["mass_kg"] == pytest.approx(
        original["k1_n_per_m"] / TRUTH["bodies"]["shank_soft"]["mass_kg"])
    assert mapping["variants"]["wobbling"] == ["thigh"]            # the beam holds the thigh's tissue
    assert test.locked_coordinates == ("angle_thigh_rad", "foot_x_m")
    assert "viscera_coupling" not in mapping["components"]        # the support holds the trunk
    result = test.simulate(duration_s=0.05)
    assert result.ok and result.table["grf_y_n"].max() > 1000


def test_impact_test_refuses_what_it_cannot_split_per_leg():
    mapping = yaml.safe_load(yaml.safe_dump(TRUTH))
    with pytest.raises(ValueError, match="test: expected one of"):
        impact_test_parameters(mapping, test="trunk", speed_m_per_s=2.0)
    with pytest.raises(ValueError, match="speed_m_per_s"):
        impact_test_parameters(mapping, test="shank", speed_m_per_s=0.0)


def test_a_typo_in_the_spec_is_one_line_naming_it(tmp_path):
    spec = yaml.safe_load(SPEC_PATH.read_text())
    spec["landings"]["flight_ms"] = 250
    path = tmp_path / "S01.yaml"
    path.write_text(yaml.safe_dump(spec))
    result = subprocess.run([sys.executable, "-m", "pipeline.synthetic", "make", str(path), "--out",
                             str(tmp_path / "S01")], capture_output=True, text=True, cwd=REPO)
    assert result.returncode == 2
    assert result.stderr.strip().splitlines() == [result.stderr.strip()]
    assert "landings.flight_ms: expected one of the known keys" in result.stderr


@pytest.fixture(scope="module")
def regenerated(tmp_path_factory):
    out = tmp_path_factory.mktemp("regen")
    result = subprocess.run([sys.executable, "-m", "pipeline.synthetic", "make", str(SPEC_PATH), "--out",
                             str(out / "S01"), "--answer", str(out / "S01.answer.yaml")],
                            capture_output=True, text=True, cwd=REPO)
    assert result.returncode == 0, result.stderr
    return out


def test_regenerating_s01_gives_the_committed_files(regenerated):
    """By value everywhere (round-off across numpy, scipy, BLAS and CPUs moves only last digits:
    answer-key numbers to 1e-9 relative, a million times below the 2 N plate noise on a 14 kN peak;
    text tables to one unit of the last printed decimal; C3D to its storage resolution); byte for
    byte in the reference environment (constraints.txt), where the committed files were made."""
    committed = sorted(p.name for p in (REPO / "raw" / "S01").iterdir())
    assert sorted(p.name for p in (regenerated / "S01").iterdir()) == committed
    answer = SPEC_PATH.with_name("S01.answer.yaml")
    assert same_tree(yaml.safe_load((regenerated / "S01.answer.yaml").read_text()),
                     yaml.safe_load(answer.read_text()), rel=1e-9) == []
    for name in committed:
        mine, theirs = regenerated / "S01" / name, REPO / "raw" / "S01" / name
        if name.endswith(".c3d"):
            assert same_c3d(mine, theirs) == [], name
        elif name.endswith(".yaml"):
            assert same_tree(yaml.safe_load(mine.read_text()), yaml.safe_load(theirs.read_text()), rel=1e-9) == []
        else:
            assert same_text_table(mine.read_text(), theirs.read_text()) == [], name
    if in_reference_environment():
        for name in committed:
            assert (regenerated / "S01" / name).read_bytes() == (REPO / "raw" / "S01" / name).read_bytes(), name
        assert (regenerated / "S01.answer.yaml").read_bytes() == answer.read_bytes()


def test_raw_s01_is_small():
    assert sum(p.stat().st_size for p in (REPO / "raw" / "S01").iterdir()) < 5e6


def test_nothing_under_raw_s01_names_the_concealed_effect():
    """No extension name, added body or component, extension parameter, or telling
    word in any file (headers, C3D parameters and all, read as bytes)."""
    names = set(ANSWER["extensions"])
    added_bodies = set(TRUTH["bodies"]) - set(WITHOUT["bodies"])
    added_components = set(TRUTH["components"]) - set(WITHOUT["components"])
    parameters = {key for settings in ANSWER["extensions"].values() for key in settings
                  if key not in ("mass_kg",)}            # mass_kg is also subject.yaml's body_mass_kg
    words = {"extension", "concealed", "answer", "truth", "coupling"}
    forbidden = names | added_bodies | added_components | parameters | words
    assert names and added_bodies and added_components
    for path in (REPO / "raw" / "S01").iterdir():
        text = path.read_bytes().lower()
        for word in forbidden:
            assert word.lower().encode() not in text, (path.name, word)


def test_no_pipeline_code_opens_an_answer_key():
    """Static check: outside the generator (pipeline/synthetic/ and its writer
    adapter), nothing in pipeline/ or workflow/ names answer keys or the specs
    folder; the generator writes answer keys and never reads one. (The round
    trip runs the workflow with neither in reach.)"""
    generator = REPO / "pipeline" / "synthetic"
    writers = {*generator.glob("*.py"), REPO / "pipeline" / "adapters" / "lab_files.py"}
    pattern = re.compile(r"answer[_ ]?key|\.answer\.|synthetic/specs|specs/", re.IGNORECASE)
    for folder in ("pipeline", "workflow"):
        for path in (REPO / folder).rglob("*"):
            if path.suffix not in (".py", ".smk") and path.name != "Snakefile" or path in writers:
                continue
            for number, line in enumerate(path.read_text().splitlines(), start=1):
                assert not pattern.search(line), f"{path.relative_to(REPO)}:{number}: {line.strip()}"
    for path in writers:
        source = path.read_text()
        assert not re.search(r"read_\w+\([^)]*answer", source), path.name
