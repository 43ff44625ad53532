# A subject's model (parameters with provenance), each landing's touchdown state, and the
# simulations of every landing in every variant (docs/model-parameters.md, docs/data.md).

DEFAULTS = project_file("model", "params", "defaults.yaml")
SEED_PARAMS = project_file("model", "params", "pain_challis_2006.yaml")


wildcard_constraints:
    variant="|".join(sorted({v for s in SUBJECTS for v in options(s)["simulate"]["variants"]})),


def landing_trials(subject):
    """Landing trials with markers and forces: those with a touchdown state."""
    return [t for t in trials(subject, "landing", needs="markers") if "forces" in SUBJECTS[subject]["trials"][t]]


def model_outputs(subject):
    """The model and simulate stages' outputs, relative to processed/<subject>/."""
    if not has_inertia_inputs(subject):
        return []
    targets = [f"model/{name}" for name in ("parameters.yaml", "provenance.json", "provenance.csv")]
    for trial in landing_trials(subject):
        targets.append(f"model/touchdown/{trial}.yaml")
        variants = options(subject)["simulate"]["variants"]
        targets += [f"simulation/{trial}_{v}.{ext}" for v in variants for ext in ("csv", "json")]
        if "wobbling" in variants:
            targets += [f"simulation/{trial}_wobbling.{ext}" for ext in ("mp4", "png")]
    return targets


rule subject_model:
    input:
        subject=subject_yaml,
        body_mass=OUT / "{subject}/body_mass.json",
        table=OUT / "{subject}/inertia/table1.csv",
        segments=OUT / "{subject}/inertia/segments.yaml",
        checks=OUT / "{subject}/inertia/checks.json",
        defaults=DEFAULTS,
        seed=SEED_PARAMS,
        landing=lambda w: [trial_out(w.subject, t, "landing_kinematics.json") for t in landing_trials(w.subject)],
        angles=lambda w: [trial_out(w.subject, t, "angles.csv") for t in landing_trials(w.subject)],
        softtissue=lambda w: [OUT / w.subject / "softtissue" / f"{s}.json" for s in soft_tissue_segments(w.subject)],
    output:
        params=OUT / "{subject}/model/parameters.yaml",
        provenance=OUT / "{subject}/model/provenance.json",
        provenance_csv=OUT / "{subject}/model/provenance.csv",
    params:
        trials=lambda w: landing_trials(w.subject),
        gravity=lambda w: options(w.subject)["forces"]["gravity_m_per_s2"],
    log:
        OUT / "{subject}/logs/subject_model.log",
    shell:
        "{PY} subject-model --subject {input.subject} --body-mass {input.body_mass}"
        " --table {input.table} --segments {input.segments} --checks {input.checks} --defaults {input.defaults}"
        " --trials {params.trials} --landing {input.landing} --angles {input.angles}"
        " --softtissue {input.softtissue} --gravity-m-per-s2 {params.gravity}"
        " --params {output.params} --provenance {output.provenance} --provenance-csv {output.provenance_csv}"
        " 2>&1 | tee {log}"


rule touchdown_state:
    input:
        subject=subject_yaml,
        landing=OUT / "{subject}/trials/{trial}/landing_kinematics.json",
        params=OUT / "{subject}/model/parameters.yaml",
        defaults=DEFAULTS,
    output:
        OUT / "{subject}/model/touchdown/{trial}.yaml",
    log:
        OUT / "{subject}/logs/touchdown_state/{trial}.log",
    shell:
        "{PY} touchdown-state --subject {input.subject} --trial {wildcards.trial} --landing {input.landing}"
        " --params {input.params} --defaults {input.defaults} --out {output}"
        " 2>&1 | tee {log}"


rule simulate:
    input:
        params=OUT / "{subject}/model/parameters.yaml",
        initial=OUT / "{subject}/model/touchdown/{trial}.yaml",
    output:
        table=OUT / "{subject}/simulation/{trial}_{variant}.csv",
        flags=OUT / "{subject}/simulation/{trial}_{variant}.json",
    params:
        options=lambda w: options(w.subject)["simulate"],
    log:
        OUT / "{subject}/logs/simulate/{trial}_{variant}.log",
    shell:
        "{PY} simulate --params {input.params} --initial {input.initial} --variant {wildcards.variant}"
        " --duration-s {params.options[duration_s]} --rate-hz {params.options[output_rate_hz]}"
        " --out {output.table} --flags {output.flags}"
        " 2>&1 | tee {log}"


rule animate_simulation:
    input:
        table=OUT / "{subject}/simulation/{trial}_wobbling.csv",
        params=OUT / "{subject}/model/parameters.yaml",
    output:
        mp4=OUT / "{subject}/simulation/{trial}_wobbling.mp4",
        filmstrip=OUT / "{subject}/simulation/{trial}_wobbling.png",
    log:
        OUT / "{subject}/logs/animate/{trial}.log",
    shell:
        "{PY} animate {input.table} --params {input.params} --mp4 {output.mp4} --filmstrip {output.filmstrip}"
        " 2>&1 | tee {log}"
