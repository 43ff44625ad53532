"""Subject-model stage pieces with known answers: couplings from a free decay, the
Table-1 override, estimates for a subject without full anthropometry, touchdown
states, provenance, and one-line errors for bad input."""
import math
from pathlib import Path

import numpy as np
import pytest
import yaml

from model import parse_parameters
from pipeline import inertia
from pipeline.adapters.subject import load_subject
from pipeline.cli import main as pipeline_main
from pipeline.errors import InputError
from pipeline.softtissue import damped_modes
from pipeline.subject_model import (coupling_constants, lowest_contact_first, mean_touchdown, seed_values,
                                    trial_touchdown, unit_of)

REPO = Path(__file__).resolve().parents[1]
PARAMS = REPO / "model" / "params"


def free_decay_trial(*, natural_frequency_hz, damping_ratio, seed, noise_m=2e-4, rate_hz=240.0, duration_s=0.5):
    """A 28-marker array after an impact: each marker component is the free response of one
    damped mode, x = A e^(-zeta w_n t) sin(w_d t) (the bone-held oscillator struck at rest),
    with its own gain, plus 0.2 mm marker noise (the synthetic subject's level)."""
    rng = np.random.default_rng(seed)
    t = np.arange(0.0, duration_s, 1.0 / rate_hz)
    w_n = 2 * math.pi * natural_frequency_hz
    sigma, w_d = damping_ratio * w_n, w_n * math.sqrt(1 - damping_ratio ** 2)
    shape = 0.006 * np.exp(-sigma * t) * np.sin(w_d * t)
    gains = rng.uniform(0.3, 1.5, (28, 3))
    return t, shape[:, None, None] * gains[None] + rng.normal(0.0, noise_m, (len(t), 28, 3))


@pytest.mark.parametrize("natural_frequency_hz, damping_ratio", [(14.0, 0.25), (14.0, 0.05), (5.0, 0.3)])
def test_coupling_from_a_free_decay_with_known_frequency_and_damping(natural_frequency_hz, damping_ratio):
    # six trials as in the seed's tests, started 10 % off the true frequency (a coarse spectrum peak)
    trials = [free_decay_trial(natural_frequency_hz=natural_frequency_hz, damping_ratio=damping_ratio, seed=k)
              for k in range(6)]
    mode = damped_modes(trials, start_frequencies_hz=[1.1 * natural_frequency_hz]).dominant_mode
    mass = 5.56
    got = coupling_constants(mass_kg=mass, natural_frequency_hz=mode.natural_frequency_hz,
                             damping_ratio=mode.damping_ratio)
    w_n = 2 * math.pi * natural_frequency_hz
    # truth: the two attachments of m x'' + 2 c x' + 2 k1 x = 0 with this w_n and zeta
    k1, c = 0.5 * mass * w_n ** 2, damping_ratio * w_n * mass
    # Tolerance: 504 series of 120 samples at 0.2 mm noise against a 6 mm swing pin the
    # frequency to 0.07 % and zeta to 0.5 % (largest errors over five sets of seeds, these three
    # cases), so k1 (twice the frequency error) within 1 % and c within 3 % leave a margin of
    # several times, and are far inside what the fit stage moves (the seed varied them tenfold).
    assert got.k1_n_per_m == pytest.approx(k1, rel=0.01)
    assert got.c_n_s_per_m == pytest.approx(c, rel=0.03)


def test_decay_separates_the_seed_shank_modes():
    # 14 Hz (zeta 0.25) carries the coupling; 28 and 50 Hz ring beside it (seed Table 4)
    rng = np.random.default_rng(5)
    t = np.arange(0.0, 0.5, 1 / 240.0)
    trials = []
    for _ in range(6):
        series = np.zeros((len(t), 28, 3))
        for f, a, zeta in ((14.0, 0.006, 0.25), (28.0, 0.003, 0.1), (50.0, 0.002, 0.1)):
            w = 2 * math.pi * f
            wave = a * np.exp(-zeta * w * t) * np.sin(w * math.sqrt(1 - zeta ** 2) * t + rng.uniform(0, 1))
            series += wave[:, None, None] * rng.uniform(0.5, 1.5, (28, 3))[None]
        trials.append((t, series + rng.normal(0, 2e-4, series.shape)))
    fit = damped_modes(trials, start_frequencies_hz=[14, 28, 50])
    assert fit.dominant_mode.natural_frequency_hz == pytest.approx(14.0, rel=0.01)
    assert fit.dominant_mode.damping_ratio == pytest.approx(0.25, rel=0.03)
    assert [round(m.natural_frequency_hz) for m in fit.modes] == [14, 28, 50]


def test_coupling_constants_refuse_nonsense():
    with pytest.raises(InputError, match="damping_ratio"):
        coupling_constants(mass_kg=5.0, natural_frequency_hz=14.0, damping_ratio=1.2)
    with pytest.raises(InputError, match="mass_kg"):
        coupling_constants(mass_kg=-5.0, natural_frequency_hz=14.0, damping_ratio=0.2)


def _seed():
    defaults = yaml.safe_load((PARAMS / "defaults.yaml").read_text())
    seed = parse_parameters(yaml.safe_load((PARAMS / defaults["seed_file"]).read_text()))
    return defaults, seed


def test_defaults_take_the_seed_constants_by_address_and_the_seed_couplings_derive_from_the_defaults():
    defaults, seed = _seed()
    values = seed_values(seed, defaults)
    assert values["ankle_torque.stiffness_n_m_per_deg"][0] == 70      # Table 3, one copy: the seed file's
    assert "Table 3" in values["ankle_torque.stiffness_n_m_per_deg"][1].source
    for label, coupling in defaults["couplings"].items():
        if not isinstance(coupling, dict):
            continue
        spec = seed.to_mapping()["components"][label]
        mass = seed.bodies[spec["body"]].mass_kg
        derived = coupling_constants(mass_kg=mass, natural_frequency_hz=coupling["natural_frequency_hz"],
                                     damping_ratio=defaults["couplings"]["damping_ratio"])
        # the seed file rounds to 2-3 figures (trunk 2.64e4 -> 2.6e4)
        assert spec["axial"]["k1_n_per_m"] == pytest.approx(derived.k1_n_per_m, rel=0.02), label
        assert spec["axial"]["c_n_s_per_m"] == pytest.approx(derived.c_n_s_per_m, rel=0.02), label


def test_table1_override_replaces_the_estimate_with_the_subject_yaml_values_in_si():
    document = load_subject(REPO / "raw" / "pain-challis-2006" / "subject.yaml")
    anthropometry, estimated = inertia.complete_anthropometry({**document["anthropometry"]})
    assert estimated == {}                       # the seed subject gives everything
    result = inertia.subject_inertia(inertia.anthropometry_from_mapping(anthropometry),
                                     measured=inertia.measured_rows(document["segment_inertia"]))
    table = result.table.set_index(["segment", "type"])
    for segment, types in document["segment_inertia"]["segments"].items():
        for kind, row in types.items():
            got = table.loc[(segment, kind.replace("_", " "))]
            assert got.mass_kg == row["mass_kg"]
            assert got.moment_of_inertia_kg_m2 == row["moment_of_inertia_kg_m2"]
            assert got.length_m == row["length_cm"] / 100.0
            assert got.com_above_midpoint_m == row["com_above_midpoint_cm"] / 100.0
            assert got.kind == "measured" and got.source == "Pain & Challis 2006, Table 1"
    # the plausibility flags judge the published numbers: the shank bone's 3.8e-3 kg m^2 is flagged
    failed = {(f.segment, f.quantity) for f in result.flags if not f.passed}
    assert ("shank", "k_over_length_bone") in failed and ("all", "total_mass_kg") in failed
    assert result.fragment["segments"]["shank"]["bone"]["moment_of_inertia_kg_m2"] == 3.80e-3


def test_opencap_anthropometry_is_estimated_in_the_open():
    document = load_subject(REPO / "raw" / "opencap-s5" / "subject.yaml")
    given = document["anthropometry"]
    anthropometry, estimated = inertia.complete_anthropometry({**given, "body_mass_kg": 80.0})
    assert set(estimated) == {"sex", "height_m", "body_fat_fraction", "segment_lengths_m.trunk"}
    lengths = given["segment_lengths_m"]
    assert anthropometry["height_m"] == pytest.approx((lengths["thigh"] + lengths["shank"]) / (0.530 - 0.039))
    assert anthropometry["sex"] == "unknown" and anthropometry["body_fat_fraction"] == 0.20
    # sex unknown: every de Leva fraction is the mean of the male and female columns
    result = inertia.subject_inertia(inertia.anthropometry_from_mapping(anthropometry))
    thigh = result.table[result.table.segment == "thigh"].mass_kg.sum()
    assert thigh == pytest.approx(2 * 80.0 * (0.1416 + 0.1478) / 2)
    assert all("averaged" in source for source in result.table.source[:5])


def test_inertia_needs_measured_leg_lengths():
    assert inertia.missing_inputs({"segment_lengths_m": {"foot": 0.25, "shank": 0.4}}) == ["segment_lengths_m.thigh"]
    with pytest.raises(InputError, match="segment_lengths_m.foot"):
        inertia.complete_anthropometry({"body_mass_kg": 70.0, "segment_lengths_m": {"shank": 0.4, "thigh": 0.4}})


KINEMATICS = {"angles_touchdown_deg": {"foot": -92.0, "shank": -175.0, "thigh": 165.0, "trunk": -165.0},
              "angular_velocity_touchdown_deg_per_s": {"foot": 10.0, "shank": -20.0, "thigh": 30.0, "trunk": 0.0},
              "com_velocity_touchdown_m_per_s": [0.1, -2.9], "first_contact": "heel"}
SEGMENTS = {"foot": "foot", "shank": "shank", "thigh": "thigh", "trunk": "trunk"}


def _state(kinematics, origin="land01.json"):
    _, seed = _seed()
    return trial_touchdown(kinematics, segments=SEGMENTS, default_initial=seed.initial.to_mapping(),
                           default_source="seed", origin=origin)


def test_trial_touchdown_takes_every_measured_value_and_says_where_from():
    initial, records = _state(KINEMATICS)
    assert initial["angles_deg"]["shank"] == -175.0
    assert initial["angular_velocities_deg_per_s"]["thigh"] == 30.0
    assert initial["com_velocity_m_per_s"] == [0.1, -2.9] and initial["first_contact"] == "heel"
    assert {r.kind for r in records.values()} == {"measured"}
    assert records["initial.angles_deg.foot"].origin == "land01.json: angles_touchdown_deg.foot"


def test_trial_without_flight_falls_back_to_the_default_visibly():
    no_flight = {**KINEMATICS, "angular_velocity_touchdown_deg_per_s": dict.fromkeys(SEGMENTS),
                 "com_velocity_touchdown_m_per_s": [None, None], "first_contact": None}
    initial, records = _state(no_flight)
    assert initial["drop_height_m"] == 0.43 and "com_velocity_m_per_s" not in initial
    assert records["initial.drop_height_m"].kind == "default"
    assert records["initial.angular_velocities_deg_per_s.foot"].kind == "default"
    assert records["initial.angles_deg.foot"].kind == "measured"


def test_mean_touchdown_averages_angles_across_plus_minus_180():
    other = {**KINEMATICS, "angles_touchdown_deg": {**KINEMATICS["angles_touchdown_deg"], "shank": 179.0},
             "first_contact": "forefoot"}
    mean, records = mean_touchdown([_state(KINEMATICS, "a.json"), _state(other, "b.json")])
    # -175 and 179 are 6 deg apart across the wrap: their mean is -178, not 2
    assert mean["angles_deg"]["shank"] == pytest.approx(-178.0)
    assert mean["first_contact"] == ["heel", "metatarsal_heads"]        # the trials disagree: both
    assert "a.json" in records["initial.angles_deg.shank"].origin and "b.json" in records["initial.angles_deg.shank"].origin


def test_first_contact_follows_the_lowest_point():
    points = {"heel": [0.14, 0.0], "metatarsal_heads": [-0.05, 0.0]}
    toe_down = {"angles_deg": {"foot": -80.0}, "first_contact": "heel"}     # forefoot 3 cm below the heel
    fixed, records = lowest_contact_first(toe_down, {}, foot_points=points)
    assert fixed["first_contact"] == ["heel", "metatarsal_heads"] and records["initial.first_contact"].kind == "estimated"
    heel_down = {"angles_deg": {"foot": -95.0}, "first_contact": "heel"}
    assert lowest_contact_first(heel_down, {}, foot_points=points)[0]["first_contact"] == "heel"


def test_units_come_from_the_address():
    assert unit_of("heel.normal.a") == "N/m^b"
    assert unit_of("initial.angles_deg.foot") == "deg"
    assert unit_of("foot.points.heel[0]") == "m"
    assert unit_of("trunk_coupling.axial.c_n_s_per_m") == "N s/m"
    assert unit_of("ankle_torque.stiffness_n_m_per_deg") == "N m/deg"


class _NoAliases(yaml.SafeDumper):
    def ignore_aliases(self, data):
        return True


def _subject_with(tmp_path, change):
    folder = tmp_path / "raw" / "pain-challis-2006"
    folder.mkdir(parents=True)
    document = yaml.safe_load((REPO / "raw" / "pain-challis-2006" / "subject.yaml").read_text())
    change(document)
    # a hand-written file has no aliases (the loader refuses them): each value written out
    (folder / "subject.yaml").write_text(yaml.dump(document, Dumper=_NoAliases))
    return folder / "subject.yaml"


@pytest.mark.parametrize("change, field, expected", [
    (lambda d: d["segment_inertia"]["segments"]["shank"]["bone"].update(mass_kg=-2.68),
     "segment_inertia.segments.shank.bone.mass_kg", "expected a number > 0"),
    (lambda d: d["segment_inertia"]["segments"].update(shin=d["segment_inertia"]["segments"]["shank"]),
     "segment_inertia.segments.shin", "expected one of the known keys"),
    (lambda d: d["segment_inertia"]["segments"]["trunk"].pop("soft_tissue"),
     "segment_inertia.segments.trunk.soft_tissue", "expected this required key"),
])
def test_bad_table1_is_one_line_naming_file_and_field(tmp_path, change, field, expected):
    path = _subject_with(tmp_path, change)
    with pytest.raises(InputError) as error:
        load_subject(path)
    message = str(error.value)
    assert message.startswith(str(path)) and f": {field}: {expected}" in message and "\n" not in message


def test_missing_landing_trial_is_one_line(tmp_path, capsys):
    path = _subject_with(tmp_path, lambda d: None)
    out = tmp_path / "out"
    code = pipeline_main(["subject-model", "--subject", str(path), "--body-mass", "x.json", "--table", "t.csv",
                          "--segments", "s.yaml", "--checks", "c.json", "--defaults", str(PARAMS / "defaults.yaml"),
                          "--trials", "drop03", "--landing", str(tmp_path / "drop03.json"),
                          "--angles", str(tmp_path / "drop03.csv"),
                          "--params", str(out / "p.yaml"), "--provenance", str(out / "p.json"),
                          "--provenance-csv", str(out / "p.csv")])
    err = capsys.readouterr().err.strip()
    assert code == 2 and err.count("\n") == 0
    assert f"{path}: trials.drop03: expected a landing trial of this subject, got no such trial" in err
    assert not out.exists()                       # nothing half-written
