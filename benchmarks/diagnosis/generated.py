"""Generator nulls: null cases made the way users' data arrive. A synthetic subject with nothing
concealed (pipeline.synthetic, the demo subject S01's spec without its extension and without the
impact tests), its anthropometry, drop height and touchdown varied from the case's seed, recorded
with the generator's lab realism (plate hardware and noise, markers with noise and gaps, C3D and QTM
files), written to a temporary folder and read back by the workflow's own adapters in the workflow's
order (ingest, forces, markers, body mass, kinematics, landing summary, inertia, subject model,
touchdown states). A spec with ``landing: forefoot`` lands on the metatarsal heads as cases.py's
forefoot landings do (the foot at -70 deg +-2, turning onto the heel at 300 deg/s), the kinematics
stage then finding the first contact and the angles' trajectories itself. What comes out is a cases.Case like a model-level null's: the a-priori model the
subject-model stage builds, the landings as the fit and diagnosis adapters read them
(pipeline.adapters.fit._read_trial), and the unloaded plate before touchdown (the quiet window of
pipeline.adapters.diagnosis). Nothing is written under the repository; no network.

A model-level null (cases.py) is the model's own output with a nuisance drawn to be one the model
cannot absorb, and its a-priori model is the seed file's; a generator null's misfit is whatever lies
between the generator and the pipeline: the generator's body and tissue values against those the
inertia and subject-model stages estimate from the anthropometry, its skin-moving markers against
the touchdown states the kinematics stage measures, its plate hardware against the force stage's
corrections. The answer's ``generator`` entry also holds what the readers recovered (body mass, peak
GRF, touchdown speed) beside the generator's values.

    {name: dev-gnull-r01, seed: 28000, kind: generator_null}
"""
from __future__ import annotations

import copy
import tempfile
from pathlib import Path

import numpy as np

from benchmarks.diagnosis.cases import FOREFOOT_ANGLE_DEG, SPIN_DEG_PER_S, Case

ROOT = Path(__file__).resolve().parents[2]
TEMPLATE = ROOT / "pipeline" / "synthetic" / "specs" / "S01.yaml"
DEFAULTS = ROOT / "model" / "params" / "defaults.yaml"
LANDINGS = 3                        # drop01 fitted, drop02-03 held out (as every benchmark case)
TEMPLATE_MASS_KG = 85.0             # S01's truth masses sum to it (S01.yaml)
# the seeded variation (estimates of a plausible adult cohort and of a lab's drop-landing protocol)
MASS_KG = (65.0, 100.0)             # body mass, uniform; every mass, inertia and coupling scaled with it
DROP_HEIGHT_M = (0.30, 0.55)        # uniform (the seed's subject: 0.43 m)
ANGLE_SHIFT_DEG = 2.0               # each mean touchdown angle shifted uniform +-2 deg, but the foot's:
FOOT_SHIFT_DEG = (-2.0, 1.0)        # -94 to -91 deg, heel first with its trial spread (a foot nearer -90
                                    # puts the forefoot below the ground when the heel touches)
FORWARD_M_PER_S = (0.05, 0.15)      # mean forward speed at touchdown, uniform (S01: 0.10; near 0 the
                                    # simulated subject rocks back on its heels, toe 7 cm up)
HEEL_PAD_FACTOR = 1.25              # heel.normal.a log-uniform within x/1.25
PLATES = ("bertec", "bridge")       # C3D TYPE 2 or TYPE 4
# The plate centre from the first contact, forward [m]: the heel-first template's 0.1 m puts it
# under the foot's middle; a forefoot landing's first contact is the metatarsal heads, with the
# heel about 0.19 m behind them, so the plate goes behind it by as much (at +0.1 m the heel came
# down up to 8 cm off the bridge plate's 0.61 m length, and two subjects could not be made)
FOREFOOT_PLATE_CENTRE_AHEAD_M = -0.1
PLATE_NOISE_FZ_N = 1.0              # pipeline.synthetic.plate.PlateNoise's Fz white noise [N] (answer only)


def subject_spec(spec: dict, template: dict) -> tuple[dict, dict]:
    """The synthetic subject's spec for case ``spec`` (its seed) from the S01 ``template``, and what
    was varied. Deterministic in the seed."""
    rng = np.random.default_rng(int(spec["seed"]))
    out = copy.deepcopy(template)
    out["subject"] = f"G{int(spec['seed'])}"
    out["seed"] = int(spec["seed"])
    out["description"] = f"Generator null of the diagnosis benchmark ({spec['name']}): nothing concealed."
    out.pop("impact_tests", None)       # the subject-model stage falls back on its coupling defaults
    truth = out["truth"]
    truth.pop("extensions", None)
    mass = float(rng.uniform(*MASS_KG))
    factor = mass / TEMPLATE_MASS_KG
    values = dict(truth["values"])
    for address in list(values):
        if address.endswith(("mass_kg", "moment_of_inertia_kg_m2", "k1_n_per_m", "c_n_s_per_m")) \
                and address != "body_mass_kg":
            values[address] = float(values[address]) * factor     # same frequencies and damping ratios
    values["body_mass_kg"] = mass
    values["heel.normal.a"] = float(values["heel.normal.a"]) * HEEL_PAD_FACTOR ** rng.uniform(-1, 1)
    truth["values"] = values
    out["anthropometry"] = {**out["anthropometry"], "body_mass_kg": round(mass, 1)}   # the lab's scale
    out["drop_height_m"] = round(float(rng.uniform(*DROP_HEIGHT_M)), 3)
    touchdown = out["landings"]["touchdown"]
    landing = spec.get("landing", "heel")
    if landing == "forefoot":       # as cases.py's forefoot landings: the same foot angle and spin
        touchdown["angles_deg"] = {**touchdown["angles_deg"], "foot": FOREFOOT_ANGLE_DEG}
        touchdown["angular_velocities_deg_per_s"] = dict(SPIN_DEG_PER_S["forefoot"])
        touchdown["first_contact"] = "metatarsal_heads"
        out["lab"] = {**out["lab"], "plate": {**out["lab"]["plate"], "centre_ahead_m": FOREFOOT_PLATE_CENTRE_AHEAD_M}}
        out["description"] += " Forefoot first."
    elif landing != "heel":
        raise ValueError(f"landing: expected heel or forefoot, got {landing!r}")
    # the same draws for either landing, so a heel-first subject is what it was before forefoot ones
    foot_shift = FOOT_SHIFT_DEG if landing == "heel" else (-ANGLE_SHIFT_DEG, ANGLE_SHIFT_DEG)
    touchdown["angles_deg"] = {k: float(v) + float(rng.uniform(*(foot_shift if k == "foot" else
                                                                 (-ANGLE_SHIFT_DEG, ANGLE_SHIFT_DEG))))
                               for k, v in touchdown["angles_deg"].items()}
    touchdown["forward_m_per_s"] = float(rng.uniform(*FORWARD_M_PER_S))
    out["landings"]["trials"] = LANDINGS
    plate = PLATES[int(rng.integers(len(PLATES)))]
    out["lab"] = {**out["lab"], "plate": {**out["lab"]["plate"], "kind": plate}}
    out["landings"]["plate_type"] = 4 if plate == "bridge" else 2
    varied = {"landing": landing, "body_mass_kg": mass, "drop_height_m": out["drop_height_m"], "plate": plate,
              "heel_pad_a": values["heel.normal.a"], "touchdown_angles_deg": touchdown["angles_deg"],
              "forward_m_per_s": touchdown["forward_m_per_s"]}
    return out, varied


def _through_the_workflow(subject_yaml: Path, work: Path, *, trials: dict, config: dict) -> dict:
    """The subject's files through the workflow's adapters (workflow/rules/*.smk, same order and
    options); returns the paths the fit and diagnosis adapters read."""
    from pipeline.adapters import forces, ingest, inertia, kinematics, subject_model, summary

    f, m, k = config["forces"], config["markers"], config["kinematics"]
    t = lambda trial, name: work / "trials" / trial / name       # noqa: E731
    landings = [n for n, e in trials.items() if e["role"] == "landing"]
    weighed = [n for n, e in trials.items() if e["role"] in ("landing", "static")]
    for trial in weighed:
        ingest.ingest_forces(subject=subject_yaml, trial=trial, out=t(trial, "forces_raw.csv"),
                             meta=t(trial, "forces_raw.json"), cop_threshold_n=f["cop_threshold_n"])
        forces.process_forces(table=t(trial, "forces_raw.csv"), meta=t(trial, "forces_raw.json"),
                              contact_threshold_n=f["contact_threshold_n"], cop_threshold_n=f["cop_threshold_n"],
                              min_flight_s=f["min_flight_s"], find_touchdown=trials[trial]["role"] != "static",
                              out=t(trial, "forces.csv"), events=t(trial, "events.json"))
    for trial in landings:
        ingest.ingest_markers(subject=subject_yaml, trial=trial, out=t(trial, "markers_raw.csv"),
                              meta=t(trial, "markers_raw.json"))
        kinematics.process_markers(table=t(trial, "markers_raw.csv"), meta=t(trial, "markers_raw.json"),
                                   max_gap_s=m["max_gap_s"], cutoff_search_hz=m["cutoff_search_hz"],
                                   out=t(trial, "markers.csv"), filled_out=t(trial, "markers_filled.csv"),
                                   quality=t(trial, "markers_quality.json"),
                                   residuals=t(trial, "markers_residuals.csv"))
    body_mass = work / "body_mass.json"
    forces.body_mass(subject=subject_yaml, forces=[t(n, "forces.csv") for n in weighed],
                     events=[t(n, "events.json") for n in weighed], markers=[t(n, "markers.csv") for n in landings],
                     tolerance_fraction=f["body_mass_tolerance_fraction"], gravity=f["gravity_m_per_s2"],
                     out=body_mass)
    for trial in landings:
        kinematics.landing_kinematics(
            subject=subject_yaml, markers=t(trial, "markers.csv"), filled_markers=t(trial, "markers_filled.csv"),
            meta=t(trial, "markers_raw.json"), events=t(trial, "events.json"), forces=t(trial, "forces.csv"),
            after_touchdown_s=k["after_touchdown_s"], flight_window_s=k["flight_window_s"],
            flight_angle_window_s=k["flight_angle_window_s"], first_contact_window_s=k["first_contact_window_s"],
            gravity_m_per_s2=f["gravity_m_per_s2"], angles=t(trial, "angles.csv"),
            landing=t(trial, "landing_kinematics.json"))
    grf = work / "landing_grf.csv"
    summary.landing_summary(trials=landings, body_mass=body_mass, forces=[t(n, "forces.csv") for n in landings],
                            events=[t(n, "events.json") for n in landings],
                            landing=[t(n, "landing_kinematics.json") for n in landings],
                            table=work / "landings.csv", grf=grf, figure=work / "landing.png")
    inertia_dir = work / "inertia"
    inertia.inertia(subject=subject_yaml, body_mass=body_mass, table=inertia_dir / "table1.csv",
                    segments=inertia_dir / "segments.yaml", checks=inertia_dir / "checks.json")
    params = work / "model" / "parameters.yaml"
    subject_model.subject_model(
        subject=subject_yaml, body_mass=body_mass, table=inertia_dir / "table1.csv",
        segments=inertia_dir / "segments.yaml", checks=inertia_dir / "checks.json", defaults=DEFAULTS,
        trials=landings, landing=[t(n, "landing_kinematics.json") for n in landings],
        angles=[t(n, "angles.csv") for n in landings], softtissue=[], gravity_m_per_s2=f["gravity_m_per_s2"],
        params=params, provenance=work / "model" / "provenance.json",
        provenance_csv=work / "model" / "provenance.csv")
    touchdown = {}
    for trial in landings:
        touchdown[trial] = work / "model" / "touchdown" / f"{trial}.yaml"
        subject_model.touchdown_state(subject=subject_yaml, trial=trial, landing=t(trial, "landing_kinematics.json"),
                                      params=params, defaults=DEFAULTS, out=touchdown[trial])
    return {"params": params, "grf": grf, "body_mass": body_mass, "landings": landings, "touchdown": touchdown,
            "landing": {n: t(n, "landing_kinematics.json") for n in landings}}


def build_generator_null(spec: dict, /, *, config: dict, keep: Path | None = None) -> Case:
    """The generator null of case ``spec`` (module docstring); deterministic in ``spec['seed']``.
    ``config``: the run's options (config/config.yaml as pipeline.adapters.subject.load_config
    reads it: forces.*, markers.*, kinematics.*), as the workflow passes them to its stages.
    ``keep``: a folder to work in and leave behind (to look at); default a temporary one, removed."""
    from model.files import read_parameter_file
    from pipeline.adapters import files
    from pipeline.adapters.diagnosis import QUIET_WINDOW_S
    from pipeline.adapters.fit import _read_trial
    from pipeline.adapters.lab_files import write_subject
    from pipeline.adapters.subject import validate
    from pipeline.synthetic.cli import base_of, load_spec
    from pipeline.synthetic.subject import build_subject

    template = load_spec(TEMPLATE)
    synthetic, varied = subject_spec(spec, template)
    synthetic = validate(synthetic, schema_name="synthetic-spec", file=TEMPLATE)    # as a suite's subjects
    subject = build_subject(synthetic, base=base_of(template, spec_path=TEMPLATE))
    with tempfile.TemporaryDirectory(prefix="gnull-") as scratch:
        work = Path(keep) if keep is not None else Path(scratch)
        folder = work / "raw" / subject.name
        write_subject(folder, subject, answer_path=work / "answers" / f"{subject.name}.answer.yaml")
        paths = _through_the_workflow(folder / "subject.yaml", work / "processed" / subject.name,
                                      trials=subject.subject_yaml["trials"], config=config)
        model = read_parameter_file(paths["params"])
        table = files.read_csv(paths["grf"])
        trials = [_read_trial(n, paths["touchdown"][n], paths["landing"][n], table, model)[0]
                  for n in paths["landings"]]
        recovered = files.read_json(paths["body_mass"])
        kinematics = {n: files.read_json(p) for n, p in paths["landing"].items()}
    time = table["time_from_touchdown_s"].to_numpy()
    quiet = (time >= QUIET_WINDOW_S[0]) & (time <= QUIET_WINDOW_S[1])
    flight = np.concatenate([table["vertical_n"].to_numpy()[quiet & (table["trial"].astype(str) == n).to_numpy()]
                             for n in paths["landings"]])
    key = subject.answer_key
    answer = {"name": spec["name"], "landing": varied["landing"], "extension": None, "out_of_library": None, "noise_n": PLATE_NOISE_FZ_N,
              "nuisance": None, "generator": {
                  "subject": subject.name, "varied": varied, "extensions": key["extensions"],
                  "body_mass_kg": key["body_mass_kg"],
                  "truth_bodies": sorted(key["truth"]["bodies"]),
                  "recovered_body_mass_kg": recovered["body_mass_kg"], "body_mass_source": recovered["source"],
                  "plate_body_mass_kg": recovered["from_force_kg"],
                  "peak_grf_recorded_n": {n: key["trials"][n]["peak_grf_recorded_n"] for n in paths["landings"]},
                  "recovered_peak_grf_n": {t.name: float(np.max(t.grf_y_n)) for t in trials},
                  "touchdown_speed_m_per_s": {n: -key["trials"][n]["com_velocity_touchdown_m_per_s"][1]
                                              for n in paths["landings"]},
                  "recovered_touchdown_speed_m_per_s": {
                      n: -float(kinematics[n]["com_velocity_touchdown_m_per_s"][1]) for n in paths["landings"]}}}
    return Case(spec["name"], model, trials, answer, flight)

