"""The diagnosis benchmark's generator nulls: a synthetic subject with nothing concealed, written in
the lab's file formats to a temporary folder and read back by the workflow's own adapters, built
the same from the same seed; what the readers recover matches the generator's truth within what its
plate noise allows; the suite lists them in the quick and session subsets with a method arm only."""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from benchmarks.diagnosis.generated import build_generator_null, subject_spec
from benchmarks.diagnosis.suite import all_cases, jobs, load

ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="module")
def spec():
    return all_cases(subset="quick")["dev-gnull-r01"]


@pytest.fixture(scope="module")
def config():
    from pipeline.adapters.subject import load_config

    return load_config(ROOT / "config" / "config.yaml")


@pytest.fixture(scope="module")
def case(spec, config):
    return build_generator_null(spec, config=config)


def test_the_case_is_the_same_from_the_same_seed(spec, case, config):
    again = build_generator_null(spec, config=config)
    assert [t.name for t in again.trials] == [t.name for t in case.trials] == ["drop01", "drop02", "drop03"]
    for a, b in zip(again.trials, case.trials):
        assert np.array_equal(a.grf_y_n, b.grf_y_n) and a.initial == b.initial
    assert again.model.to_mapping() == case.model.to_mapping()
    # another seed is another subject (anthropometry, drop height, touchdown)
    template = {"truth": {"values": {"body_mass_kg": 85.0, "heel.normal.a": 2e10}}, "anthropometry": {},
                "drop_height_m": 0.43, "lab": {"plate": {}},
                "landings": {"touchdown": {"angles_deg": {"foot": -92.0}}}}
    one, _ = subject_spec(spec, template)
    other, _ = subject_spec({**spec, "seed": spec["seed"] + 1}, template)
    assert one["drop_height_m"] != other["drop_height_m"]
    assert one["anthropometry"]["body_mass_kg"] != other["anthropometry"]["body_mass_kg"]


def test_nothing_is_concealed(case):
    g = case.answer["generator"]
    assert g["extensions"] == {} and case.answer["extension"] is None and case.answer["out_of_library"] is None
    # the generator's truth has no body the subject's model lacks (no viscera, no extra rider)
    assert set(g["truth_bodies"]) == set(case.model.bodies)


def test_the_readers_recover_the_generators_truth(case):
    g = case.answer["generator"]
    # body mass from the plate's quiet standing: the Fz offset drifts 1 N/s (PlateNoise) over the
    # ~1.5 s between the flight baseline and the standing window, about 1.5 N or 0.15 kg, and the
    # wobbling masses still settle; 1 % (about 0.9 kg) bounds both, a fifth of the pipeline's own 5 % flag
    assert g["plate_body_mass_kg"] == pytest.approx(g["body_mass_kg"], rel=0.01)
    # the peak of the landing GRF the fit reads against the plate's noise-free record (amplifier and
    # sampling included): white noise 1 N SD on Fz, the drift's 0.3 s to the peak, the ADC's step;
    # 10 N is ten noise SDs, under 0.1 % of a 15 kN peak
    for trial, truth in g["peak_grf_recorded_n"].items():
        assert g["recovered_peak_grf_n"][trial] == pytest.approx(truth, abs=10.0)
    # the unloaded plate before touchdown carries the plate's noise, its offset removed
    assert case.flight_noise_n.size > 100
    assert abs(np.mean(case.flight_noise_n)) < 0.5 and 0.5 < np.std(case.flight_noise_n) < 2.0


def test_nothing_is_written_under_the_repository(case):
    assert not list(ROOT.glob(f"**/{case.answer['generator']['subject']}*"))


def test_quick_and_session_list_generator_nulls_with_a_method_arm_only():
    suite = load()
    for subset in ("quick", "session"):
        arms = {}
        for name, arm in jobs(subset=subset, ranges=("development",)):
            arms.setdefault(name, set()).add(arm)
        generated = {n: a for n, a in arms.items() if "-gnull-" in n}
        assert len(generated) == suite["subsets"][subset]["generator_nulls"] >= 1
        assert all(a == {"method"} for a in generated.values())
    # the calibration range has its own, seeds apart from the scored ranges'
    calibration = [n for n, _ in jobs(subset="calibration", recalibrate=True) if "-gnull-" in n]
    assert len(calibration) == suite["calibration"]["generator_nulls"]
    assert all(n.startswith("cal-gnull-") for n in calibration)
    specs = [c for c in all_cases().values() if c["kind"] == "generator_null"]
    assert len(specs) == 2 * suite["nulls"]["generator"] + suite["calibration"]["generator_nulls"]
    seeds = {c["range"]: [s["seed"] for s in specs if s["range"] == c["range"]] for c in specs}
    assert max(seeds["calibration"]) < min(seeds["development"]) < min(seeds["final"])


def test_the_base_job_builds_it_with_the_runs_options(spec, tmp_path, monkeypatch):
    # the stages read the same config/config.yaml the run's fit and diagnosis take (run.CONFIG)
    import yaml

    from benchmarks.diagnosis import generated, run

    config = tmp_path / "config.yaml"
    config.write_text(yaml.safe_dump({"subjects": ["S01"], "forces": {"contact_threshold_n": 35.0}}))
    monkeypatch.setattr(run, "CONFIG", config)
    seen = {}
    monkeypatch.setattr(generated, "build_generator_null", lambda s, /, *, config: seen.update(config) or "case")
    assert run.build(spec) == "case" and seen["forces"]["contact_threshold_n"] == 35.0


def test_a_forefoot_generator_null_lands_forefoot_first_and_the_workflow_measures_it(config):
    spec = all_cases(subset="forefoot", ranges=("development",))["dev-ff-gnull-r01"]
    assert spec["landing"] == "forefoot" and spec["kind"] == "generator_null"
    case = build_generator_null(spec, config=config)
    assert case.answer["landing"] == "forefoot"
    drawn = case.answer["generator"]["varied"]["touchdown_angles_deg"]["foot"]
    assert -72.0 <= drawn <= -68.0                      # -70 deg +-2 (cases.py's forefoot landing)
    for trial in case.trials:
        # the kinematics stage finds the first contact from the centre of pressure, not from the spec
        assert trial.initial["first_contact"] == "metatarsal_heads"
        # the foot's measured angle: the drawn mean, the trial's 0.2 deg spread (cut at 1.5 SD) and
        # the low-passed markers' error (well under 1 deg at touchdown)
        assert trial.initial["angles_deg"]["foot"] == pytest.approx(drawn, abs=1.5)
        # turning onto the heel at about 300 deg/s (+-3 deg/s spread, the flight fit's error)
        assert 250.0 < trial.initial["angular_velocities_deg_per_s"]["foot"] < 350.0
        # the fit's trajectory channel for a landing that is not heel-first
        assert set(trial.angle_track_deg) == {"foot", "shank", "thigh", "trunk"}
        assert trial.angle_track_time_s.size > 40         # 240 Hz over the 0.3 s the kinematics keeps


def test_a_forefoot_subject_takes_the_same_draws_as_the_heel_first_one(spec):
    template = {"truth": {"values": {"body_mass_kg": 85.0, "heel.normal.a": 2e10}}, "anthropometry": {},
                "description": "", "drop_height_m": 0.43, "lab": {"plate": {}},
                "landings": {"touchdown": {"angles_deg": {"foot": -92.0, "shank": -175.0}}}}
    heel, heel_varied = subject_spec(spec, template)
    fore, fore_varied = subject_spec({**spec, "landing": "forefoot"}, template)
    for key in ("body_mass_kg", "drop_height_m", "plate", "heel_pad_a", "forward_m_per_s"):
        assert fore_varied[key] == heel_varied[key]
    assert fore_varied["touchdown_angles_deg"]["shank"] == heel_varied["touchdown_angles_deg"]["shank"]
    assert heel["landings"]["touchdown"].get("first_contact", "heel") == "heel"
    assert fore["landings"]["touchdown"]["first_contact"] == "metatarsal_heads"
    assert fore["landings"]["touchdown"]["angular_velocities_deg_per_s"]["foot"] == 300.0
    with pytest.raises(ValueError, match="heel or forefoot"):
        subject_spec({**spec, "landing": "toe"}, template)


@pytest.mark.parametrize("name", ["dev-ff-gnull-r07", "dev-ff-gnull-r08"])
def test_a_forefoot_landing_stays_on_the_plate(name, tmp_path):
    """The plate sits under the whole foot of a forefoot landing, first contact to heel: on the
    bridge plate (0.61 m along the runway) these two subjects' heels came down off it when the
    plate was placed for a heel-first landing, and the force stage refused them."""
    from benchmarks.diagnosis.generated import FOREFOOT_PLATE_CENTRE_AHEAD_M, TEMPLATE
    from pipeline.adapters import ingest
    from pipeline.adapters.lab_files import write_subject
    from pipeline.adapters.subject import validate
    from pipeline.synthetic.cli import base_of, load_spec
    from pipeline.synthetic.subject import build_subject

    template = load_spec(TEMPLATE)
    synthetic, varied = subject_spec(all_cases(subset="forefoot", ranges=("development",))[name], template)
    assert varied["plate"] == "bridge" and synthetic["lab"]["plate"]["centre_ahead_m"] == FOREFOOT_PLATE_CENTRE_AHEAD_M
    subject = build_subject(validate(synthetic, schema_name="synthetic-spec", file=TEMPLATE),
                            base=base_of(template, spec_path=TEMPLATE))
    folder = tmp_path / "raw" / subject.name
    write_subject(folder, subject, answer_path=tmp_path / "answer.yaml")
    for trial in ("drop01", "drop02", "drop03"):
        out, meta = tmp_path / f"{trial}.csv", tmp_path / f"{trial}.json"
        ingest.ingest_forces(subject=folder / "subject.yaml", trial=trial, out=out, meta=meta, cop_threshold_n=20.0)
        assert out.exists() and meta.exists()
