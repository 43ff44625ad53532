# Raw recordings (C3D, Qualisys TSV, OpenSim TRC/MOT, Vicon CSV, video) to tidy SI tables.


rule ingest_markers:
    input:
        subject=subject_yaml,
        files=lambda w: raw_files(w, "markers") + raw_files(w, "video"),
    output:
        table=OUT / "{subject}/trials/{trial}/markers_raw.csv",
        meta=OUT / "{subject}/trials/{trial}/markers_raw.json",
    log:
        OUT / "{subject}/logs/ingest_markers/{trial}.log",
    shell:
        "{PY} ingest-markers --subject {input.subject} --trial {wildcards.trial}"
        " --out {output.table} --meta {output.meta}"
        " 2>&1 | tee {log}"


rule ingest_forces:
    input:
        subject=subject_yaml,
        files=lambda w: raw_files(w, "forces"),
    output:
        table=OUT / "{subject}/trials/{trial}/forces_raw.csv",
        meta=OUT / "{subject}/trials/{trial}/forces_raw.json",
    params:
        cop_threshold_n=lambda w: options(w.subject)["forces"]["cop_threshold_n"],
    log:
        OUT / "{subject}/logs/ingest_forces/{trial}.log",
    shell:
        "{PY} ingest-forces --subject {input.subject} --trial {wildcards.trial}"
        " --cop-threshold-n {params.cop_threshold_n}"
        " --out {output.table} --meta {output.meta}"
        " 2>&1 | tee {log}"
