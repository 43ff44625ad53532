# Force-plate processing per trial, then body mass per subject.


rule forces:
    input:
        table=OUT / "{subject}/trials/{trial}/forces_raw.csv",
        meta=OUT / "{subject}/trials/{trial}/forces_raw.json",
    output:
        table=OUT / "{subject}/trials/{trial}/forces.csv",
        events=OUT / "{subject}/trials/{trial}/events.json",
    params:
        options=lambda w: options(w.subject)["forces"],
        # quiet standing has no landing to find
        touchdown=lambda w: "--no-touchdown" if trial_entry(w)["role"] == "static" else "",
    log:
        OUT / "{subject}/logs/forces/{trial}.log",
    shell:
        "{PY} forces --table {input.table} --meta {input.meta} {params.touchdown}"
        " --contact-threshold-n {params.options[contact_threshold_n]}"
        " --cop-threshold-n {params.options[cop_threshold_n]}"
        " --min-flight-s {params.options[min_flight_s]}"
        " --out {output.table} --events {output.events}"
        " 2>&1 | tee {log}"


rule body_mass:
    input:
        subject=subject_yaml,
        # impact tests load one supported leg: only landings and static trials carry body weight
        forces=lambda w: [trial_out(w.subject, t, "forces.csv") for t in trials(w.subject, "landing", "static", needs="forces")],
        events=lambda w: [trial_out(w.subject, t, "events.json") for t in trials(w.subject, "landing", "static", needs="forces")],
        markers=lambda w: [trial_out(w.subject, t, "markers.csv") for t in trials(w.subject, "landing", needs="markers")],
    output:
        OUT / "{subject}/body_mass.json",
    params:
        options=lambda w: options(w.subject)["forces"],
    log:
        OUT / "{subject}/logs/body_mass.log",
    shell:
        "{PY} body-mass --subject {input.subject} --forces {input.forces} --events {input.events}"
        " --markers {input.markers}"
        " --tolerance-fraction {params.options[body_mass_tolerance_fraction]}"
        " --gravity {params.options[gravity_m_per_s2]} --out {output}"
        " 2>&1 | tee {log}"
