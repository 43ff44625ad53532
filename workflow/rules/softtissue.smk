# Soft-tissue marker-array motion in the shank and thigh impact tests (seed Table 4).


rule softtissue:
    input:
        subject=subject_yaml,
        markers=lambda w: [trial_out(w.subject, t, "markers_raw.csv")
                           for t in trials(w.subject, SOFT_TISSUE_ROLES[w.segment], needs="forces")],
        events=lambda w: [trial_out(w.subject, t, "events.json")
                          for t in trials(w.subject, SOFT_TISSUE_ROLES[w.segment], needs="forces")],
    output:
        summary=OUT / "{subject}/softtissue/{segment}.json",
        spectrum=OUT / "{subject}/softtissue/{segment}_spectrum.csv",
        figure=OUT / "{subject}/softtissue/{segment}_spectrum.png",
    params:
        options=lambda w: options(w.subject)["softtissue"],
        trials=lambda w: trials(w.subject, SOFT_TISSUE_ROLES[w.segment], needs="forces"),
    log:
        OUT / "{subject}/logs/softtissue/{segment}.log",
    shell:
        "{PY} softtissue --subject {input.subject} --segment {wildcards.segment}"
        " --trials {params.trials} --markers {input.markers} --events {input.events}"
        " --window-s {params.options[window_s][0]} {params.options[window_s][1]}"
        " --spectrum-window-s {params.options[spectrum_window_s][0]} {params.options[spectrum_window_s][1]}"
        " --prominence-fraction {params.options[peak_prominence_fraction]}"
        " --summary {output.summary} --spectrum {output.spectrum} --figure {output.figure}"
        " 2>&1 | tee {log}"
