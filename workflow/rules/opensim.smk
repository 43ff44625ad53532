# The hand-off to OpenSim (docs/opensim.md): each landing's filtered markers (.trc), plate
# loads (.mot) and the ExternalLoads applying them to the foot; the subject's planar model
# (model.osim); every simulated landing as the model's coordinates (.mot).


def opensim_outputs(subject):
    """The OpenSim files of a subject, relative to processed/<subject>/."""
    targets = [f"opensim/{trial}_{name}" for trial in landings_with_kinematics(subject)
               for name in ("markers.trc", "grf.mot", "external_loads.xml")]
    if model_outputs(subject):
        targets.append("opensim/model.osim")
        targets += [f"opensim/{trial}_{variant}_coordinates.mot" for trial in landing_trials(subject)
                    for variant in options(subject)["simulate"]["variants"]]
    return targets


def loaded_body_params(wildcards):
    """The parameter file naming the body the plates load: the subject's model, else the seed's
    (whose body plan every subject model takes)."""
    return OUT / wildcards.subject / "model/parameters.yaml" if model_outputs(wildcards.subject) else SEED_PARAMS


rule opensim_model:
    input:
        subject=subject_yaml,
        params=OUT / "{subject}/model/parameters.yaml",
        markers=lambda w: [trial_out(w.subject, t, "markers.csv") for t in landing_trials(w.subject)],
        meta=lambda w: [trial_out(w.subject, t, "markers_raw.json") for t in landing_trials(w.subject)],
        landing=lambda w: [trial_out(w.subject, t, "landing_kinematics.json") for t in landing_trials(w.subject)],
    output:
        OUT / "{subject}/opensim/model.osim",
    log:
        OUT / "{subject}/logs/opensim/model.log",
    shell:
        "{PY} opensim-model --subject {input.subject} --params {input.params} --markers {input.markers}"
        " --markers-meta {input.meta} --landing {input.landing} --out {output}"
        " 2>&1 | tee {log}"


rule opensim_trial:
    input:
        subject=subject_yaml,
        params=loaded_body_params,
        markers=OUT / "{subject}/trials/{trial}/markers.csv",
        meta=OUT / "{subject}/trials/{trial}/markers_raw.json",
        landing=OUT / "{subject}/trials/{trial}/landing_kinematics.json",
        forces=OUT / "{subject}/trials/{trial}/forces_raw.csv",
        forces_meta=OUT / "{subject}/trials/{trial}/forces_raw.json",
    output:
        trc=OUT / "{subject}/opensim/{trial}_markers.trc",
        grf=OUT / "{subject}/opensim/{trial}_grf.mot",
        loads=OUT / "{subject}/opensim/{trial}_external_loads.xml",
    params:
        cop_threshold_n=lambda w: options(w.subject)["forces"]["cop_threshold_n"],
    log:
        OUT / "{subject}/logs/opensim/{trial}.log",
    shell:
        "{PY} opensim-trial --subject {input.subject} --params {input.params} --markers {input.markers} --markers-meta {input.meta}"
        " --landing {input.landing} --forces {input.forces} --forces-meta {input.forces_meta}"
        " --cop-threshold-n {params.cop_threshold_n}"
        " --trc-out {output.trc} --grf-out {output.grf} --loads-out {output.loads}"
        " 2>&1 | tee {log}"


rule opensim_coordinates:
    input:
        params=OUT / "{subject}/model/parameters.yaml",
        simulation=OUT / "{subject}/simulation/{trial}_{variant}.csv",
        flags=OUT / "{subject}/simulation/{trial}_{variant}.json",
        events=OUT / "{subject}/trials/{trial}/events.json",
    output:
        OUT / "{subject}/opensim/{trial}_{variant}_coordinates.mot",
    log:
        OUT / "{subject}/logs/opensim/{trial}_{variant}.log",
    shell:
        "{PY} opensim-coordinates --params {input.params} --simulation {input.simulation} --flags {input.flags}"
        " --events {input.events} --out {output}"
        " 2>&1 | tee {log}"
