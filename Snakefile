# Drop-landing wobbling-mass pipeline: raw/<subject>/ -> processed/<subject>/ -> reports/.
# Read docs/architecture.md for how the stages fit together.
from snakemake.utils import min_version

min_version("9.0")


configfile: "config/config.yaml"


include: "workflow/rules/common.smk"      # config and subject.yaml validation, trials, paths
include: "workflow/rules/ingest.smk"      # raw files -> tidy SI tables with provenance
include: "workflow/rules/forces.smk"      # baseline, plates summed, COP, touchdown, body mass
include: "workflow/rules/kinematics.smk"  # gaps, residual-analysis filter, segment angles
include: "workflow/rules/inertia.smk"     # segment inertia, bone/soft-tissue partition
include: "workflow/rules/softtissue.smk"  # marker-array motion: magnitude and spectra
include: "workflow/rules/summary.smk"     # per-subject landing summary and plot
include: "workflow/rules/model.smk"       # subject model with provenance, touchdown states, simulations
include: "workflow/rules/fit.smk"         # model identification, validation, loads, sensitivity, uncertainty
include: "workflow/rules/diagnosis.smk"   # missing physics: locate, score test, refits, verdict
include: "workflow/rules/opensim.smk"     # hand-off to OpenSim: markers, loads, model, simulated coordinates
include: "workflow/rules/report.smk"      # PDF validation report per subject, summary across subjects


rule all:
    input:
        all_outputs(),
