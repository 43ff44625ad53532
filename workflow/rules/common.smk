# Config and subjects, validated when the workflow is parsed; trials and paths.
import copy
import os
import sys
from pathlib import Path

from snakemake.utils import validate

from pipeline.adapters.subject import (check_workflow_config, config_origin, load_subject, trial_files,
                                       validate as validate_document)
from pipeline.errors import InputError
from pipeline.inertia.estimates import missing_inputs as missing_inertia_inputs
from pipeline import options as stage_options


def _stop(error):
    """One line, no traceback: the file, the key and what was expected."""
    print(f"error: {error}", file=sys.stderr)
    sys.exit(2)


def _config_error(error):
    """The error naming the config file (or --config) that set the offending key."""
    return error.with_file(config_origin(error.field, configfiles=workflow.configfiles,
                                         command_line_files=workflow.overwrite_configfiles or (),
                                         command_line_values=dict(workflow.config_settings.config)))


CONFIG_FILE = (workflow.configfiles or ["config"])[-1]
USER_CONFIG = copy.deepcopy(dict(config))      # what the run set, before the defaults are filled in
try:
    validate_document(config, schema_name="config", file="config")
    validate(config, "../schemas/config.schema.yaml")   # the same schema; fills in the defaults
    check_workflow_config(config, file="config")
except InputError as error:
    _stop(_config_error(error))

RAW = Path(config["raw_dir"])
OUT = Path(config["processed_dir"])
PY = f"{sys.executable} -m pipeline"
SAFE_NAME = "[A-Za-z0-9][A-Za-z0-9_-]*"


wildcard_constraints:
    subject=SAFE_NAME,
    trial=SAFE_NAME,
    segment="shank|thigh",


def _load_subjects():
    try:
        return {name: load_subject(RAW / name / "subject.yaml") for name in config["subjects"]}
    except InputError as error:
        _stop(error)


SUBJECTS = _load_subjects()


def options(subject):
    """The subject's stage options: config/config.yaml (defaults filled in) with the subject.yaml's
    ``options:`` over it (pipeline/options.py). Every rule reads its options here."""
    return stage_options.effective(config, SUBJECTS[subject].get("options"))


def option_sources(subject):
    """section.key -> the file (or the schema default) each effective option came from."""
    return stage_options.sources(USER_CONFIG, SUBJECTS[subject].get("options"), config_file=CONFIG_FILE,
                                 subject_file=str(RAW / subject / "subject.yaml"))
SOFT_TISSUE_ROLES = {"shank": "shank_test", "thigh": "thigh_test"}


def project_file(*parts):
    """A file of the code's own tree, relative to the working directory: Snakemake
    records each job's input paths, and an absolute one would make a copied or moved
    project rerun every job that reads it ("Set of input files has changed")."""
    return Path(os.path.relpath(Path(workflow.basedir, *parts)))


def subject_yaml(wildcards):
    return RAW / wildcards.subject / "subject.yaml"


def trial_entry(wildcards):
    return SUBJECTS[wildcards.subject]["trials"][wildcards.trial]


def trials(subject, *roles, needs=None):
    """Trial names of a subject with one of ``roles`` (all roles if none), having key ``needs``."""
    entries = SUBJECTS[subject]["trials"]
    return [name for name, entry in entries.items()
            if (not roles or entry["role"] in roles) and (needs is None or needs in entry)]


def raw_files(wildcards, key):
    # an ExternalLoads .xml under forces brings the .mot it names
    return trial_files(RAW / wildcards.subject, trial_entry(wildcards), key)


def trial_out(subject, trial, name):
    return OUT / subject / "trials" / trial / name


def has_inertia_inputs(subject):
    # height, sex, body fat and trunk length are estimated when missing (pipeline/inertia/estimates.py)
    return not missing_inertia_inputs(SUBJECTS[subject].get("anthropometry", {}))


def soft_tissue_segments(subject):
    return [segment for segment, role in SOFT_TISSUE_ROLES.items() if trials(subject, role, needs="forces")]


def per_trial(select, *names):
    """Outputs under trials/<trial>/ for each trial ``select(subject)`` returns."""
    return lambda subject: [f"trials/{trial}/{name}" for trial in select(subject) for name in names]


def per_subject(condition, *names):
    """Outputs of a subject for which ``condition(subject)`` holds."""
    return lambda subject: list(names) if condition(subject) else []


def landings_with_kinematics(subject):
    return [t for t in trials(subject, "landing", needs="markers") if t in trials(subject, needs="forces")]


def has_landings(subject):
    return bool(trials(subject, "landing", needs="forces"))


# Every output docs/data.md documents, so that `rule all` asks for each of them and a
# missing one (deleted, or removed by Snakemake after a killed run) is rebuilt, not
# only the final tables. A new stage adds one line here.
DOCUMENTED_OUTPUTS = [
    per_trial(lambda s: trials(s, needs="markers") + trials(s, needs="video"), "markers_raw.csv", "markers_raw.json"),
    per_trial(lambda s: trials(s, needs="forces"), "forces_raw.csv", "forces_raw.json", "forces.csv", "events.json"),
    per_trial(lambda s: trials(s, "landing", needs="markers"), "markers.csv", "markers_filled.csv", "markers_quality.json",
              "markers_residuals.csv"),
    per_trial(landings_with_kinematics, "angles.csv", "landing_kinematics.json"),
    per_subject(lambda s: has_landings(s) or has_inertia_inputs(s), "body_mass.json"),
    per_subject(has_landings, "landings.csv", "landing_grf.csv", "landing.png"),
    per_subject(has_inertia_inputs, "inertia/table1.csv", "inertia/segments.yaml", "inertia/checks.json"),
    lambda s: [f"softtissue/{segment}{suffix}" for segment in soft_tissue_segments(s)
               for suffix in (".json", "_spectrum.csv", "_spectrum.png")],
    lambda s: model_outputs(s),     # workflow/rules/model.smk
    lambda s: fit_outputs(s),       # workflow/rules/fit.smk
    lambda s: diagnosis_outputs(s),  # workflow/rules/diagnosis.smk (once the fit stage's rule exists)
    lambda s: opensim_outputs(s),    # workflow/rules/opensim.smk
]


def subject_outputs(subject):
    """Every documented processed output of one subject (what its report is made from)."""
    return list(dict.fromkeys(OUT / subject / path for outputs in DOCUMENTED_OUTPUTS for path in outputs(subject)))


def all_outputs():
    """Every documented output, then the reports (under config reports_dir, not processed_dir)."""
    reports = Path(config["reports_dir"])
    return ([path for subject in SUBJECTS for path in subject_outputs(subject)]
            + [reports / subject / "validation.pdf" for subject in SUBJECTS] + [reports / "summary.pdf"])
