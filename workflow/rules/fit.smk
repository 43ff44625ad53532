# Model identification after Pain & Challis (2006): the staged fit on one landing, validation on the
# others, Table 2/4/5, sensitivity and uncertainty (docs/fit.md; outputs in docs/data.md, "fit/").

FIT_FILES = ("parameters.yaml", "parameters.csv", "fit.json", "uncertainty.json", "table2.csv", "table4.csv",
             "table5.csv", "sensitivity.csv", "sensitivity.json",
             "softtissue_shank_model_spectrum.csv", "softtissue_thigh_model_spectrum.csv")


def fit_trials(subject):
    """The landings the fit reads: those with a touchdown state (workflow/rules/model.smk)."""
    return landing_trials(subject) if model_outputs(subject) else []


def fit_outputs(subject):
    """The fit stage's outputs, relative to processed/<subject>/ (the simulation/ folder is one)."""
    return [f"fit/{name}" for name in FIT_FILES] + ["fit/simulation"] if fit_trials(subject) else []


def staged_fit_args(subject):
    """The staged fit's options (fit.*) as command-line arguments: the fit and every diagnosis job
    take the same ones, so the diagnosis rebuilds the fit's free parameters within the fit's bounds."""
    fit = options(subject)["fit"]
    windows = " ".join(str(v) for window in fit["grf_windows"] for v in window)
    return (f"--grf-windows {windows} --grf-unit-fraction {fit['grf_unit_fraction']}"
            f" --angle-tolerance-deg {fit['angle_tolerance_deg']} --torque-bound-factor {fit['torque_bound_factor']}"
            f" --angle-track-landings {fit['angle_track_landings']}"
            f" --angle-track-tolerance-deg {fit['angle_track_tolerance_deg']}"
            f" --own-pad-landings {fit['own_pad_landings']} --activation-landings {fit['activation_landings']}"
            f" --coupling-bound-factor {fit['coupling_bound_factor']} --pad-bound-factor {fit['pad_bound_factor']}"
            f" --max-rounds {fit['max_rounds']} --max-evaluations {fit['max_evaluations']}")


def impact_events(subject):
    return [f"{segment}={trial_out(subject, t, 'events.json')}" for segment in soft_tissue_segments(subject)
            for t in trials(subject, SOFT_TISSUE_ROLES[segment], needs="forces")]


rule fit:
    input:
        params=OUT / "{subject}/model/parameters.yaml",
        provenance=OUT / "{subject}/model/provenance.json",
        touchdown=lambda w: [OUT / w.subject / "model" / "touchdown" / f"{t}.yaml" for t in fit_trials(w.subject)],
        landing=lambda w: [trial_out(w.subject, t, "landing_kinematics.json") for t in fit_trials(w.subject)],
        grf=OUT / "{subject}/landing_grf.csv",
        softtissue=lambda w: [OUT / w.subject / "softtissue" / f"{s}.json" for s in soft_tissue_segments(w.subject)],
        events=lambda w: [e.split("=", 1)[1] for e in impact_events(w.subject)],
    output:
        [OUT / "{subject}" / "fit" / name for name in FIT_FILES],
        simulations=directory(OUT / "{subject}/fit/simulation"),
    params:
        options=lambda w: options(w.subject)["fit"],
        trials=lambda w: fit_trials(w.subject),
        events=lambda w: impact_events(w.subject),
        fit_trial=lambda w: (f"--fit-trial {options(w.subject)['fit']['fit_trial'][w.subject]}"
                             if w.subject in options(w.subject)["fit"]["fit_trial"] else ""),
        staged=lambda w: staged_fit_args(w.subject),
        out=lambda w: OUT / w.subject / "fit",
    log:
        OUT / "{subject}/logs/fit.log",
    shell:
        "{PY} fit --params {input.params} --provenance {input.provenance} --trials {params.trials}"
        " --touchdown {input.touchdown} --landing {input.landing} --grf {input.grf}"
        " --softtissue {input.softtissue} --impact-events {params.events} {params.fit_trial}"
        " {params.staged} --replicates {params.options[bootstrap_replicates]} --seed {params.options[random_seed]}"
        " --morris-trajectories {params.options[morris_trajectories]}"
        " --out {params.out} 2>&1 | tee {log}"
