"""End to end: the real Snakefile on a synthetic subject (known answers), the real
OpenCap subject and the seed subject; then a second run must have nothing to do,
raw/ must be untouched, and a typo in subject.yaml must stop the run with one line."""
import math
import os

import pandas as pd
import pytest
import yaml

from tests.support.workflow import REPO, snakemake, tree_digest
from tests.support.synthetic_subject import write_subject


def test_full_run_succeeds_and_leaves_raw_untouched(workflow_run):
    work, _, raw_before, first = workflow_run
    assert first.returncode == 0, first.stderr[-4000:]
    assert tree_digest(work / "raw") == raw_before


def test_second_run_has_nothing_to_do(workflow_run):
    work, *_ = workflow_run
    again = snakemake(work, "-n")
    assert again.returncode == 0, again.stderr[-2000:]
    assert "Nothing to be done" in again.stdout + again.stderr


def test_body_mass_comes_from_landings_not_impact_tests(workflow_run):
    work, *_ = workflow_run
    mass = yaml.safe_load((work / "processed" / "synthetic-01" / "body_mass.json").read_text())
    # quiet standing and the settled landing weigh 70 kg; the stamping tests (one leg, thigh supported) do not count
    assert {e["trial"] for e in mass["estimates"]} == {"land01", "stand01"}
    assert all(e["method"] == "quiet standing" for e in mass["estimates"])
    assert mass["from_force_kg"] == pytest.approx(70.0, rel=0.02) and not mass["flagged"]


def test_synthetic_landing_recovers_the_known_angles(workflow_run):
    work, truth, *_ = workflow_run
    row = pd.read_csv(work / "processed" / "synthetic-01" / "landings.csv").iloc[0]
    assert row["touchdown_s"] == pytest.approx(0.30, abs=1.5 / 1200)
    for segment, impact, later in zip(("foot", "shank", "thigh", "trunk"),
                                      truth["angles_at_impact_rad"], truth["angles_at_40ms_rad"]):
        # the synthetic figure bends with a kink at touchdown; low-pass filtering rounds it, so 1.5 deg
        assert row[f"angle_{segment}_touchdown_deg"] == pytest.approx(math.degrees(impact), abs=1.5)
        assert row[f"angle_{segment}_40ms_deg"] == pytest.approx(math.degrees(later), abs=1.5)


def test_synthetic_landing_touchdown_velocities_and_first_contact(workflow_run):
    import json

    work, truth, *_ = workflow_run
    landing = json.loads((work / "processed" / "synthetic-01" / "trials" / "land01" / "landing_kinematics.json")
                         .read_text())
    # straight down at 2.9 m/s, no rotation in flight, heel first (tests/test_touchdown.py justifies
    # the tolerances against the 0.5 mm marker noise: 2 % of the speed, 10 deg/s)
    com_x, com_y = landing["com_velocity_touchdown_m_per_s"]
    assert com_y == pytest.approx(truth["com_velocity_touchdown_m_per_s"][1], rel=0.02)
    assert com_x == pytest.approx(0.0, abs=0.02 * 2.9)
    for name, rate in landing["angular_velocity_touchdown_deg_per_s"].items():
        assert rate == pytest.approx(0.0, abs=10.0), name
    assert landing["first_contact"] == "heel"
    assert landing["first_contact_evidence"]["cop_fraction_heel_to_toe"] == pytest.approx(0.2, abs=0.02)


def test_landing_grf_in_body_weights_settles_on_one(workflow_run):
    work, *_ = workflow_run
    grf = pd.read_csv(work / "processed" / "synthetic-01" / "landing_grf.csv")
    settled = grf[(grf["trial"] == "land01") & (grf["time_from_touchdown_s"] > 0.8)]
    # the synthetic landing decays onto body weight; it has no horizontal force
    assert settled["vertical_bw"].mean() == pytest.approx(1.0, abs=0.01)
    assert settled["horizontal_bw"].abs().max() < 0.01


def test_opencap_landing_is_processed(workflow_run):
    work, *_ = workflow_run
    table = pd.read_csv(work / "processed" / "opencap-s5" / "landings.csv")
    assert list(table["trial"]) == ["DJ1", "DJ2"]
    grf = pd.read_csv(work / "processed" / "opencap-s5" / "landing_grf.csv")
    assert set(grf["trial"]) == {"DJ1", "DJ2"}
    assert (table["peak_vertical_bw"] > 2).all() and (table["peak_vertical_bw"] < 10).all()
    mass = yaml.safe_load((work / "processed" / "opencap-s5" / "body_mass.json").read_text())
    assert 45 < mass["body_mass_kg"] < 120 and mass["source"] == "force"
    assert (work / "processed" / "opencap-s5" / "landing.png").stat().st_size > 10_000
    import numpy as np

    # each foot on a plate of its own (R, L; the third plate unloaded): the right plate's share of
    # the summed peak, read straight from the export's columns, is what landings.csv reports
    for _, row in table.iterrows():
        raw = pd.read_csv(REPO / "raw" / "opencap-s5" / f"{row['trial']}_forces.mot", sep="\t", skiprows=5)
        raw.columns = [c.strip() for c in raw.columns]
        right, left = raw["R_ground_force_vy"].to_numpy(), raw["L_ground_force_vy"].to_numpy()
        near = np.abs(raw["time"].to_numpy() - (row["touchdown_s"] + 1e-3 * row["time_to_peak_ms"])) < 1e-4
        assert row["plates_loaded"] == 2 and row["largest_plate"] == "R"
        assert row["largest_plate_share"] == pytest.approx(float(right[near][0] / (right + left)[near][0]), abs=1e-6)


def test_opencap_lands_forefoot_first_from_a_free_fall(workflow_run):
    import json

    work, *_ = workflow_run
    for trial in ("DJ1", "DJ2"):
        landing = json.loads((work / "processed" / "opencap-s5" / "trials" / trial / "landing_kinematics.json")
                             .read_text())
        # the recordings land on the forefoot (raw/opencap-s5/subject.yaml): the COP of the first
        # 10 ms lies at the toe end of the heel -> toe line
        assert landing["first_contact"] == "forefoot", landing["first_contact_evidence"]
        # in flight the body is a projectile: the COM estimate's height follows g to within
        # a millimetre over the 60 ms fitted (7 samples at 100 Hz), so its velocity is a flight value
        fit = landing["touchdown_velocity_fits"]["com"]["y"]
        assert fit["n_samples"] == 7 and fit["residual_rms_m"] < 0.001
        # a drop-jump box of 0.2-0.6 m: sqrt(2 g h) = 2.0-3.4 m/s down
        assert -3.5 < landing["com_velocity_touchdown_m_per_s"][1] < -1.9


def test_seed_subject_gets_inertia(workflow_run):
    work, *_ = workflow_run
    table = pd.read_csv(work / "processed" / "pain-challis-2006" / "inertia" / "table1.csv")
    assert {"foot", "shank", "thigh", "trunk"} <= set(table["segment"])


def test_soft_tissue_frequencies_of_the_synthetic_tests(workflow_run):
    work, *_ = workflow_run
    import json
    shank = json.loads((work / "processed" / "synthetic-01" / "softtissue" / "shank.json").read_text())
    peaks = shank["peak_frequencies_hz"]
    # The shank's modes (14, 28, 50 Hz) decay in 0.12 s; the spectrum window is 1 s here (for the
    # thigh, which rings for ~1 s), and a Hann window opening at impact weights the first swings
    # least. Of two trials' spectra 14 and 28 Hz stand above the noise floor at the 5 % false-peak
    # rate (28 Hz: 1.86 x the floor, threshold 1.76 x), 50 Hz does not (1.5 x); the old 10 %-of-
    # the-largest rule also kept a 91.5 Hz noise bump (1.2 x the floor). Only true modes may appear.
    assert min(abs(p - 14.0) for p in peaks) <= 2.0 and min(abs(p - 28.0) for p in peaks) <= 2.0, peaks
    assert all(min(abs(p - f) for f in (14.0, 28.0, 50.0)) <= 2.0 for p in peaks), peaks
    thigh = json.loads((work / "processed" / "synthetic-01" / "softtissue" / "thigh.json").read_text())
    for expected in (14.0, 18.0):
        assert min(abs(p - expected) for p in thigh["peak_frequencies_hz"]) <= 1.0, thigh["peak_frequencies_hz"]


def test_typo_in_subject_yaml_stops_the_run_with_one_line(tmp_path):
    write_subject(tmp_path / "raw", name="s02")
    path = tmp_path / "raw" / "s02" / "subject.yaml"
    document = yaml.safe_load(path.read_text())
    document["anthropometry"]["bodymass_kg"] = 70
    path.write_text(yaml.safe_dump(document))
    (tmp_path / "config").mkdir()
    (tmp_path / "config" / "config.yaml").write_text(yaml.safe_dump({"subjects": ["s02"]}))
    result = snakemake(tmp_path, "-n")
    assert result.returncode != 0
    assert result.stderr.strip().splitlines() == [result.stderr.strip()]
    assert "subject.yaml: anthropometry.bodymass_kg: expected one of the known keys" in result.stderr


def test_typo_in_config_names_the_key(tmp_path):
    write_subject(tmp_path / "raw", name="s03")
    (tmp_path / "config").mkdir()
    config = {"subjects": ["s03"], "forces": {"contact_treshold_n": 20.0}}
    (tmp_path / "config" / "config.yaml").write_text(yaml.safe_dump(config))
    result = snakemake(tmp_path, "-n")
    assert result.returncode != 0
    assert result.stderr.strip().splitlines() == [result.stderr.strip()]
    assert "forces.contact_treshold_n: expected one of the known keys" in result.stderr


# --- lost outputs and stale outputs under an already built subject ---------

def test_every_documented_output_is_rebuilt_when_missing(workflow_run):
    """After Ctrl-C Snakemake deletes the outputs of running jobs; intermediate files
    were then never rebuilt ("Nothing to be done"). The plan of a plain run rebuilds
    each, and its job rebuilds it byte for byte."""
    work, *_ = workflow_run
    processed = work / "processed"
    lost = ["opencap-s5/body_mass.json", "opencap-s5/trials/DJ1/forces.csv", "opencap-s5/trials/DJ1/events.json",
            "opencap-s5/trials/DJ2/angles.csv", "synthetic-01/trials/land01/markers_quality.json",
            "synthetic-01/trials/shank01/forces_raw.json", "pain-challis-2006/inertia/checks.json",
            "synthetic-01/softtissue/thigh_spectrum.png"]
    before = {name: (processed / name).read_bytes() for name in lost}
    times = {name: (processed / name).stat() for name in lost}
    for name in lost:
        (processed / name).unlink()
    try:
        # a plain run plans a job for every lost file (and reruns what depends on it)
        plan = snakemake(work, "-n")
        assert plan.returncode == 0, plan.stderr[-3000:]
        reasons = [line.split("reason:", 1)[1] for line in (plan.stdout + plan.stderr).splitlines()
                   if "reason:" in line]
        missing = {path.strip() for reason in reasons for part in reason.split(";")
                   if part.strip().startswith("Missing output files:") for path in part.split(":", 1)[1].split(",")}
        assert {f"processed/{name}" for name in lost} <= missing, sorted(missing)
        # those jobs, run alone, give the same bytes, so the jobs downstream find their inputs unchanged
        triggers = ("--rerun-triggers", "input", "params", "code", "software-env")
        rebuilt = snakemake(work, *[f"processed/{name}" for name in lost], *triggers)
        assert rebuilt.returncode == 0, rebuilt.stderr[-3000:]
        for name in lost:
            assert (processed / name).read_bytes() == before[name], name
        again = snakemake(work, "-n", *triggers)
        assert "Nothing to be done" in again.stdout + again.stderr
    finally:
        # the session's later tests read these files, and run Snakemake with its mtime trigger:
        # the files as they were, times included, so nothing downstream looks out of date
        for name in lost:
            if not (processed / name).exists():
                (processed / name).write_bytes(before[name])
            os.utime(processed / name, ns=(times[name].st_atime_ns, times[name].st_mtime_ns))


@pytest.mark.parametrize("key", ["markers", "forces"])
def test_a_mistyped_file_name_under_a_built_subject_stops_the_run(workflow_run, key):
    work, *_ = workflow_run
    path = work / "raw" / "opencap-s5" / "subject.yaml"
    original, stat = path.read_bytes(), path.stat()
    document = yaml.safe_load(original)
    document["trials"]["DJ1"][key] = "DJ1_typo.trc"
    try:
        path.write_text(yaml.safe_dump(document))
        result = snakemake(work, "-n")
    finally:
        path.write_bytes(original)
        import os
        os.utime(path, ns=(stat.st_atime_ns, stat.st_mtime_ns))
    assert result.returncode != 0
    assert result.stderr.strip().splitlines() == [result.stderr.strip()]
    assert f"subject.yaml: trials.DJ1.{key}: expected an existing file" in result.stderr
    assert "'DJ1_typo.trc', which does not exist" in result.stderr


def test_a_symlink_leading_out_of_the_subject_folder_is_refused(tmp_path):
    write_subject(tmp_path / "raw", name="s04")
    folder = tmp_path / "raw" / "s04"
    outside = tmp_path / "elsewhere.trc"
    document = yaml.safe_load((folder / "subject.yaml").read_text())
    trial = next(t for t, e in document["trials"].items() if "markers" in e)
    (folder / document["trials"][trial]["markers"]).rename(outside)
    (folder / "linked.trc").symlink_to(outside)
    document["trials"][trial]["markers"] = "linked.trc"
    (folder / "subject.yaml").write_text(yaml.safe_dump(document))
    (tmp_path / "config").mkdir()
    (tmp_path / "config" / "config.yaml").write_text(yaml.safe_dump({"subjects": ["s04"]}))
    result = snakemake(tmp_path, "-n")
    assert result.returncode != 0 and result.stderr.strip().splitlines() == [result.stderr.strip()]
    assert f"trials.{trial}.markers: expected a file inside" in result.stderr and "a link to" in result.stderr


def test_config_cop_threshold_reaches_the_reader(tmp_path):
    """One home per setting: forces.cop_threshold_n goes to ingest (the reader gates
    the COP with it) as well as to the forces stage."""
    write_subject(tmp_path / "raw", name="s05")
    (tmp_path / "config").mkdir()
    (tmp_path / "config" / "config.yaml").write_text(
        yaml.safe_dump({"subjects": ["s05"], "forces": {"cop_threshold_n": 7.5}}))
    result = snakemake(tmp_path, "-n", "-p")
    assert result.returncode == 0, result.stderr[-2000:]
    commands = [line for line in result.stdout.splitlines() if " -m pipeline ingest-forces " in line]
    assert commands and all("--cop-threshold-n 7.5" in line for line in commands)
    forces = [line for line in result.stdout.splitlines() if " -m pipeline forces " in line]
    assert forces and all("--cop-threshold-n 7.5" in line for line in forces)


def _provenance(work, subject):
    import json
    return json.loads((work / "processed" / subject / "model" / "provenance.json").read_text())["parameters"]


def test_synthetic_subject_model_names_measured_estimated_and_default_values(workflow_run):
    import json

    from model.files import read_initial_file, read_parameter_file

    work, truth, *_ = workflow_run
    model_dir = work / "processed" / "synthetic-01" / "model"
    params = read_parameter_file(model_dir / "parameters.yaml")        # loadable by python -m model simulate
    prov = _provenance(work, "synthetic-01")
    assert set(prov) >= set(__import__("model").parameter_addresses(params))
    kind = {address: entry["kind"] for address, entry in prov.items()}
    # measured: the subject's own data
    assert kind["body_mass_kg"] == "measured" and params.body_mass_kg == pytest.approx(70.0, rel=0.02)
    assert kind["initial.angles_deg.foot"] == "measured" and kind["initial.com_velocity_m_per_s[1]"] == "measured"
    assert kind["shank_coupling.axial.k1_n_per_m"] == kind["thigh_coupling.axial.c_n_s_per_m"] == "measured"
    assert kind["foot.joint_in_body_m[0]"] == "measured" and kind["foot.length_m"] == "measured"
    # estimated: inertia from de Leva / Clarys, the trunk coupling from a literature frequency
    assert kind["shank_soft.mass_kg"] == "estimated" and kind["trunk_coupling.axial.k1_n_per_m"] == "estimated"
    # defaults: Table 3 and the seed's contact law
    assert kind["ankle_torque.stiffness_n_m_per_deg"] == "default" and "Table 3" in prov[
        "ankle_torque.stiffness_n_m_per_deg"]["source"]
    assert kind["heel.normal.b"] == "default"
    assert prov["shank.mass_kg"]["unit"] == "kg" and prov["initial.angles_deg.foot"]["unit"] == "deg"
    # the touchdown: Table-2 angles at impact, straight down at 2.9 m/s, heel first (the synthetic truth)
    initial = params.initial
    for segment, angle in zip(("foot", "shank", "thigh", "trunk"), truth["angles_at_impact_rad"]):
        assert initial.angles_rad[segment] == pytest.approx(angle, abs=math.radians(1.5))
    assert initial.com_velocity_m_per_s[1] == pytest.approx(-2.9, rel=0.02) and initial.first_contact == ("heel",)
    # the ankle landmark is 5 cm ahead of and 7 cm above the heel landmark (the generator's stick figure),
    # the heel-toe landmark distance 0.25 m: in the foot frame at -92 deg
    foot = params.bodies["foot"]
    heel_along = foot.points["heel"][0]
    e = (math.sin(math.radians(-92)), math.cos(math.radians(-92)))
    n = (e[1], -e[0])
    assert foot.joint_in_body_m[0] - heel_along == pytest.approx(0.05 * e[0] + 0.07 * e[1], abs=0.003)
    assert foot.joint_in_body_m[1] == pytest.approx(0.05 * n[0] + 0.07 * n[1], abs=0.003)
    assert heel_along - foot.points["metatarsal_heads"][0] == pytest.approx(0.25, abs=0.003)
    # couplings from the synthetic impact tests: decay exp(-t / 0.12 s) at 14 Hz (shank), 0.4 s (thigh)
    for label, rider, decay_s in (("shank_coupling", "shank_soft", 0.12), ("thigh_coupling", "thigh_soft", 0.4)):
        w_n = math.hypot(2 * math.pi * 14.0, 1 / decay_s)
        mass = params.bodies[rider].mass_kg
        spec = params.to_mapping()["components"][label]["axial"]
        # 2 %: the decay fit starts from the spectrum's peaks, and the shank's 50 Hz mode does not stand
        # above the noise floor in the 1 s window (test_soft_tissue_frequencies_of_the_synthetic_tests);
        # fitted with two modes, the unmodelled third pulls the 14 Hz mode down 1 % (k1 by 1.7-1.9 %)
        assert spec["k1_n_per_m"] == pytest.approx(0.5 * mass * w_n ** 2, rel=0.02), label
        assert spec["c_n_s_per_m"] == pytest.approx(mass / decay_s, rel=0.05), label    # c = zeta w_n m = m sigma
    tdown = read_initial_file(model_dir / "touchdown" / "land01.yaml", params)
    assert tdown.initial.first_contact == ("heel",)
    flags = json.loads((work / "processed" / "synthetic-01" / "simulation" / "land01_wobbling.json").read_text())
    assert set(flags) >= {"ok", "flags", "summary"}


def test_simulations_share_time_and_angle_columns_with_the_recorded_angles(workflow_run):
    work, *_ = workflow_run
    recorded = pd.read_csv(work / "processed" / "synthetic-01" / "trials" / "land01" / "angles.csv")
    names = {c for c in recorded.columns if c == "time_from_touchdown_s" or c.startswith(("angle_", "joint_angle_"))}
    assert {"angle_foot_rad", "joint_angle_knee_rad"} <= names
    for variant in ("wobbling", "rigid", "rigid_legs"):
        simulated = pd.read_csv(work / "processed" / "synthetic-01" / "simulation" / f"land01_{variant}.csv")
        assert names <= set(simulated.columns), variant
        assert simulated["time_from_touchdown_s"].iloc[-1] == pytest.approx(0.1)
        # the simulation starts from the recorded touchdown angles
        at_touchdown = recorded.iloc[(recorded["time_from_touchdown_s"]).abs().argmin()]
        assert simulated["angle_shank_rad"].iloc[0] == pytest.approx(at_touchdown["angle_shank_rad"], abs=0.03)
    for ext in ("mp4", "png"):
        assert (work / "processed" / "synthetic-01" / "simulation" / f"land01_wobbling.{ext}").stat().st_size > 1000


def test_opencap_gets_a_model_with_its_estimates_marked(workflow_run):
    import json

    work, *_ = workflow_run
    checks = json.loads((work / "processed" / "opencap-s5" / "inertia" / "checks.json").read_text())["anthropometry"]
    for field in ("height_m", "sex", "body_fat_fraction", "segment_lengths_m.trunk"):
        assert checks[field]["kind"] == "estimated", field
    assert checks["segment_lengths_m.shank"]["kind"] == "measured"
    assert checks["height_m"]["value"] == pytest.approx((0.440 + 0.443) / 0.491)
    prov = _provenance(work, "opencap-s5")
    assert prov["thigh_soft.mass_kg"]["kind"] == "estimated"
    assert "height_m" in prov["thigh_soft.mass_kg"]["source"] and "averaged" in prov["thigh_soft.mass_kg"]["source"]
    assert prov["trunk.length_m"]["kind"] == "estimated" and prov["shank.length_m"]["kind"] == "measured"
    # no impact tests: every coupling from literature frequencies, and provenance says so
    for label in ("shank_coupling", "thigh_coupling", "trunk_coupling"):
        entry = prov[f"{label}.axial.k1_n_per_m"]
        assert entry["kind"] == "estimated" and "no " in entry["source"] and "literature" in entry["source"]
    assert prov["initial.first_contact"]["value"] == "metatarsal_heads"    # forefoot first
    for trial in ("DJ1", "DJ2"):
        for variant in ("wobbling", "rigid", "rigid_legs"):
            table = pd.read_csv(work / "processed" / "opencap-s5" / "simulation" / f"{trial}_{variant}.csv")
            assert len(table) > 100


def test_seed_subject_model_is_built_from_the_papers_table1(workflow_run):
    import yaml as yaml_module

    from model.files import read_parameter_file

    work, *_ = workflow_run
    params = read_parameter_file(work / "processed" / "pain-challis-2006" / "model" / "parameters.yaml")
    seed = read_parameter_file(REPO / "model" / "params" / "pain_challis_2006.yaml")
    prov = _provenance(work, "pain-challis-2006")
    for name, body in seed.bodies.items():
        for key in ("mass_kg", "moment_of_inertia_kg_m2", "length_m", "com_above_midpoint_m"):
            assert getattr(params.bodies[name], key) == getattr(body, key), (name, key)
        assert prov[f"{name}.mass_kg"]["kind"] == "measured"
        assert prov[f"{name}.mass_kg"]["source"] == "Pain & Challis 2006, Table 1"
    # no recorded landing: the seed's own touchdown state; the same torque generators and contacts
    assert params.initial == seed.initial
    mapping, seed_mapping = params.to_mapping()["components"], seed.to_mapping()["components"]
    for label in ("ankle_torque", "knee_torque", "hip_torque", "heel", "metatarsal_heads"):
        assert mapping[label] == seed_mapping[label], label
    for label in ("shank_coupling", "thigh_coupling", "trunk_coupling"):   # the seed file's are rounded
        assert mapping[label]["axial"]["k1_n_per_m"] == pytest.approx(seed_mapping[label]["axial"]["k1_n_per_m"],
                                                                      rel=0.02)
    checks = yaml_module.safe_load((work / "processed" / "pain-challis-2006" / "inertia" / "checks.json").read_text())
    assert any(f["quantity"] == "k_over_length_bone" and f["segment"] == "shank" for f in checks["failed"])


def test_fit_stage_runs_for_every_subject_with_landings(workflow_run):
    work, *_ = workflow_run
    import json

    from model.files import read_parameter_file
    for subject, landings, impact_tests in (("synthetic-01", ["land01"], True), ("opencap-s5", ["DJ1", "DJ2"], False)):
        fit_dir = work / "processed" / subject / "fit"
        read_parameter_file(fit_dir / "parameters.yaml")                 # loadable by python -m model simulate
        fit = json.loads((fit_dir / "fit.json").read_text())
        assert fit["fit_trial"] == landings[0] and fit["validation_trials"] == landings[1:]
        assert set(fit["metrics"]) == set(landings)
        for metrics in fit["metrics"].values():
            assert set(metrics["rms_error_percent"]) == {"0-15", "0-40", "0-100"}
        table4 = pd.read_csv(fit_dir / "table4.csv")
        assert (set(table4["segment"]) == {"shank", "thigh"}) == impact_tests
        assert impact_tests or any("no impact tests" in w for w in fit["warnings"])
        for landing in landings:
            for variant in ("wobbling", "rigid", "rigid_legs"):
                assert (fit_dir / "simulation" / f"{landing}_{variant}.csv").is_file()
    # OpenCap lands forefoot first: it fits anyway and says so
    opencap = json.loads((work / "processed" / "opencap-s5" / "fit" / "fit.json").read_text())
    assert any("not heel-first" in w for w in opencap["warnings"])
    assert not (work / "processed" / "pain-challis-2006" / "fit").exists()    # no recordings, no fit


def test_a_subject_with_one_landing_gets_an_insufficient_data_diagnosis_and_its_report(workflow_run):
    """The synthetic subject has one landing (land01): the diagnosis runs what it can (the residual
    located, the score test), skips every refit slot, and its verdict reaches the report and the
    summary with the reason, instead of 'has not run'."""
    import json

    from pipeline.diagnosis.stage import NO_HELD_OUT
    from tests.test_report import joined, pdf_text

    work, _, _, first = workflow_run
    assert first.returncode == 0, first.stderr[-3000:]
    processed = work / "processed" / "synthetic-01"
    diagnosis = json.loads((processed / "diagnosis.json").read_text())
    assert diagnosis["verdict"] == "insufficient_data" and diagnosis["extension"] is None
    assert diagnosis["before"] is None and diagnosis["after"] is None
    assert diagnosis["details"]["fit_trials"] == ["land01"] and diagnosis["details"]["held_out_trials"] == []
    assert diagnosis["mismatch"]["trial"] == "land01" and diagnosis["mismatch"]["held_out_rms_percent"] is None
    assert "record at least two landings" in diagnosis["finding"]
    for name in ("refit_1", "refit_2", "refit_3", "pair"):
        assert json.loads((processed / "diagnosis" / f"{name}.json").read_text())["skipped"] == NO_HELD_OUT
    assert (processed / "diagnosis" / "before_after.png").stat().st_size > 10_000
    text = joined(pdf_text(work / "reports" / "synthetic-01" / "validation.pdf")[0])
    section = text[text.rindex("10. What is missing"):]
    assert "Verdict: insufficient data to decide what is missing. Why: one landing" in section
    assert "the diagnosis stage has not run" not in section
    summary = joined(pdf_text(work / "reports" / "summary.pdf")[0])
    assert "insufficient_data (one landing)" in summary.replace("_ ", "_")


def test_opensim_export_passes_opensims_checks(workflow_run, tmp_path):
    """The synthetic and the OpenCap subjects' processed/<s>/opensim/ in OpenSim itself
    (tests/support/opensim_checks.py, docs/opensim.md): the model builds with the subject's
    mass and its bones and wobbling masses as bodies, inverse kinematics on each landing's
    markers leaves an RMS marker error of 1 cm or less, each ExternalLoads loads the foot,
    and replaying each simulated landing puts the landmarks within 1 mm of the simulation's own.
    OpenCap's landmarks are means of left and right markers, which drift sideways where the
    planar model cannot follow (docs/opensim.md): its bound, 5 cm, only tells a marker on the
    wrong body (a segment's length, 25 cm or more) from the model's own limits."""
    from tests.support.opensim_checks import assert_export_passes

    work, *_ = workflow_run
    for subject, ik_bound_m in (("synthetic-01", 0.01), ("opencap-s5", 0.05)):
        assert_export_passes(work / "processed" / subject, tmp_path / subject, ik_bound_m=ik_bound_m)


def test_a_subjects_widened_fit_bounds_reach_its_fit_diagnosis_and_report_alone(workflow_run):
    """OpenCap's subject.yaml widens the fit's bounds (tests/conftest.py, WIDENED_FIT): its fit and
    its diagnosis fit within the same widened bounds, its report prints them with their source, and
    the synthetic subject keeps the run's bounds."""
    import json

    from model import parameter_value
    from model.files import read_parameter_file
    from tests.conftest import WIDENED_FIT
    from tests.test_report import joined, pdf_text

    work, _, _, first = workflow_run
    assert first.returncode == 0, first.stderr[-3000:]
    processed = work / "processed"
    for subject, factor in (("opencap-s5", WIDENED_FIT["pad_bound_factor"]), ("synthetic-01", 3.0)):
        apriori = read_parameter_file(processed / subject / "model" / "parameters.yaml")
        bounds = json.loads((processed / subject / "fit" / "fit.json").read_text())["objective"]["bounds"]
        pads = [a for a in bounds if a.endswith(".normal.a")]
        assert pads, sorted(bounds)
        for address in pads:
            start = float(parameter_value(apriori, address))
            assert bounds[address] == pytest.approx([start / factor, start * factor]), (subject, address)
    # the diagnosis (OpenCap has a held-out landing) refits within the fit's own bounds
    fit_bounds = json.loads((processed / "opencap-s5" / "fit" / "fit.json").read_text())["objective"]["bounds"]
    ranking = json.loads((processed / "opencap-s5" / "diagnosis" / "ranking.json").read_text())
    assert ranking["bounds"] and all(fit_bounds[a] == pytest.approx(b) for a, b in ranking["bounds"].items())
    # a forefoot-first subject: the score test tries the candidates of its landing, the reflex among them
    from model.library import CANDIDATES
    assert ranking["landing"] == "forefoot" and ranking["candidates"] == list(CANDIDATES["forefoot"])
    assert {r["name"] for r in ranking["ranked"]} == set(CANDIDATES["forefoot"])
    assert (processed / "opencap-s5" / "diagnosis.json").is_file()
    text = joined(pdf_text(work / "reports" / "opencap-s5" / "validation.pdf")[0])
    assert "fit.pad_bound_factor 30.0 raw/opencap-s5/subject.yaml options:" in text
    other = joined(pdf_text(work / "reports" / "synthetic-01" / "validation.pdf")[0])
    assert "fit.pad_bound_factor 3.0 default (workflow/schemas/config.schema.yaml)" in other
