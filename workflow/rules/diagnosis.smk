# Diagnosis of missing physics (docs/diagnosis.md; outputs in docs/data.md, "diagnosis"). Static jobs:
# rank (locate, noise, score test), one refit per ranked slot (TOP_K of them, each its own job, so
# --cores N or a cluster runs them in parallel; a slot beyond what the score test ranks exits at
# once with a "not ranked high enough" record, or with one landing a "no held-out trial" record), one
# pair slot, conclude. Static slots rather than a checkpoint: `snakemake -n` plans every job before
# anything runs.

DIAGNOSIS_SLOTS = 3         # pipeline.diagnosis.stage.TOP_K
CALIBRATION = project_file("pipeline", "diagnosis", "calibration.yaml")


def _has_rule(name):
    try:
        getattr(rules, name)
        return True
    except Exception:        # Snakemake raises its WorkflowError for an undefined rule
        return False


def diagnosis_outputs(subject):
    """The diagnosis stage's outputs (relative to processed/<subject>/): wherever the fit stage runs
    (workflow/rules/fit.smk). With one landing nothing is held out: the rank job still locates the
    residual and runs the score test, the slots exit at once and the verdict is insufficient_data,
    which tells a new user what the data lack instead of leaving the report's section empty."""
    if not _has_rule("fit") or not fit_trials(subject):
        return []
    return ["diagnosis.json", "diagnosis/before_after.png", "diagnosis/ranking.json", "diagnosis/base.yaml"] + [
        f"diagnosis/refit_{k}.{ext}" for k in range(1, DIAGNOSIS_SLOTS + 1) for ext in ("json", "yaml")] + [
        "diagnosis/pair.json", "diagnosis/pair.yaml", "diagnosis/plates.json", "diagnosis/plates.yaml"]


def diagnosis_inputs(w):
    return {"apriori": OUT / w.subject / "model" / "parameters.yaml",
            "fitted": OUT / w.subject / "fit" / "parameters.yaml",
            "fit_json": OUT / w.subject / "fit" / "fit.json",
            "touchdown": [OUT / w.subject / "model" / "touchdown" / f"{t}.yaml" for t in fit_trials(w.subject)],
            "landing": [trial_out(w.subject, t, "landing_kinematics.json") for t in fit_trials(w.subject)],
            "grf": OUT / w.subject / "landing_grf.csv"}


DIAGNOSIS_ARGS = ("--apriori {input.apriori} --fitted {input.fitted} --fit-json {input.fit_json}"
                  " --trials {params.trials} --touchdown {input.touchdown} --landing {input.landing}"
                  " --grf {input.grf} --span-s {params.span} {params.staged}")


rule diagnosis_rank:
    input:
        unpack(diagnosis_inputs),
    output:
        ranking=OUT / "{subject}/diagnosis/ranking.json",
        base=OUT / "{subject}/diagnosis/base.yaml",
    params:
        trials=lambda w: fit_trials(w.subject),
        span=lambda w: options(w.subject)["diagnosis"]["span_s"],
        staged=lambda w: staged_fit_args(w.subject),
    log:
        OUT / "{subject}/logs/diagnosis_rank.log",
    shell:
        "{PY} diagnose-rank " + DIAGNOSIS_ARGS + " --out {output.ranking} --base {output.base} 2>&1 | tee {log}"


rule diagnosis_refit:
    input:
        unpack(diagnosis_inputs),
        base=OUT / "{subject}/diagnosis/base.yaml",
        ranking=OUT / "{subject}/diagnosis/ranking.json",
    output:
        record=OUT / "{subject}/diagnosis/refit_{slot}.json",
        params=OUT / "{subject}/diagnosis/refit_{slot}.yaml",
    wildcard_constraints:
        slot="[1-9]",
    params:
        trials=lambda w: fit_trials(w.subject),
        span=lambda w: options(w.subject)["diagnosis"]["span_s"],
        staged=lambda w: staged_fit_args(w.subject),
        index=lambda w: int(w.slot) - 1,
    log:
        OUT / "{subject}/logs/diagnosis_refit_{slot}.log",
    shell:
        "{PY} diagnose-refit " + DIAGNOSIS_ARGS + " --base {input.base} --ranking {input.ranking}"
        " --slot {params.index} --out {output.record} --params-out {output.params} 2>&1 | tee {log}"


rule diagnosis_plates:
    """Two feet, each against its own plate (a measurement beside the verdict, no threshold: the
    library's two_feet has none); a 'skipped' record at once where no trial has a foot on each of
    two plates."""
    input:
        unpack(diagnosis_inputs),
        base=OUT / "{subject}/diagnosis/base.yaml",
        ranking=OUT / "{subject}/diagnosis/ranking.json",
    output:
        record=OUT / "{subject}/diagnosis/plates.json",
        params=OUT / "{subject}/diagnosis/plates.yaml",
    params:
        trials=lambda w: fit_trials(w.subject),
        span=lambda w: options(w.subject)["diagnosis"]["span_s"],
        staged=lambda w: staged_fit_args(w.subject),
    log:
        OUT / "{subject}/logs/diagnosis_plates.log",
    shell:
        "{PY} diagnose-entry " + DIAGNOSIS_ARGS + " --base {input.base} --ranking {input.ranking}"
        " --entry two_feet --plate-weight 1 --only-with-plates --out {output.record}"
        " --params-out {output.params} 2>&1 | tee {log}"


rule diagnosis_pair:
    input:
        unpack(diagnosis_inputs),
        base=OUT / "{subject}/diagnosis/base.yaml",
        ranking=OUT / "{subject}/diagnosis/ranking.json",
        singles=lambda w: [OUT / w.subject / "diagnosis" / f"refit_{k}.json" for k in range(1, DIAGNOSIS_SLOTS + 1)],
        calibration=CALIBRATION,
    output:
        record=OUT / "{subject}/diagnosis/pair.json",
        params=OUT / "{subject}/diagnosis/pair.yaml",
    params:
        trials=lambda w: fit_trials(w.subject),
        span=lambda w: options(w.subject)["diagnosis"]["span_s"],
        staged=lambda w: staged_fit_args(w.subject),
    log:
        OUT / "{subject}/logs/diagnosis_pair.log",
    shell:
        "{PY} diagnose-pair " + DIAGNOSIS_ARGS + " --base {input.base} --ranking {input.ranking}"
        " --singles {input.singles} --calibration {input.calibration} --out {output.record}"
        " --params-out {output.params} 2>&1 | tee {log}"


rule diagnosis_conclude:
    input:
        ranking=OUT / "{subject}/diagnosis/ranking.json",
        singles=lambda w: [OUT / w.subject / "diagnosis" / f"refit_{k}.json" for k in range(1, DIAGNOSIS_SLOTS + 1)],
        pair=OUT / "{subject}/diagnosis/pair.json",
        calibration=CALIBRATION,
        grf=OUT / "{subject}/landing_grf.csv",
        fitted=OUT / "{subject}/fit/parameters.yaml",
    output:
        diagnosis=OUT / "{subject}/diagnosis.json",
        figure=OUT / "{subject}/diagnosis/before_after.png",
    log:
        OUT / "{subject}/logs/diagnosis_conclude.log",
    shell:
        "{PY} diagnose-conclude --ranking {input.ranking} --singles {input.singles} --pair {input.pair}"
        " --calibration {input.calibration} --grf {input.grf} --fitted {input.fitted}"
        " --out {output.diagnosis} --figure {output.figure} 2>&1 | tee {log}"
