# The PDF validation report per subject and the summary across subjects (docs/data.md, "reports/").
import json
import subprocess

REPORTS = Path(config["reports_dir"])


# What the stages read from the checkout: an edit elsewhere (benchmarks/, docs/, tests/, a benchmark's
# results) changes no output, so it neither marks the reports "with uncommitted changes" nor, through
# that printed string, makes Snakemake rebuild them.
STAGE_SOURCES = ("Snakefile", "workflow", "pipeline", "model", "config", "raw", "pyproject.toml", "constraints.txt")


def _code_commit():
    """The commit of the code this workflow runs (the Snakefile's checkout), printed in the report."""
    def git(*args):
        return subprocess.run(["git", "-C", workflow.basedir, *args], capture_output=True, text=True, timeout=20)

    try:
        head = git("rev-parse", "HEAD")
        if head.returncode != 0:
            return "not a git checkout"
        changed = git("status", "--porcelain", "--untracked-files=no", "--", *STAGE_SOURCES).stdout.strip()
    except (OSError, subprocess.SubprocessError):
        return "not a git checkout"
    return head.stdout.strip() + (" with uncommitted changes" if changed else "")


CODE_COMMIT = _code_commit()


def report_config(subject=None):
    """The options a report prints: the subject's effective ones (its subject.yaml options: over the
    config), or the run's for the summary. The subject list is left out so that adding a subject does
    not rebuild every other report."""
    chosen = options(subject) if subject else config
    return json.dumps({key: value for key, value in chosen.items() if key != "subjects"}, sort_keys=True)


def report_sources(subject):
    """Where each option the report prints came from (subject.yaml options:, the config file, the default)."""
    return json.dumps(option_sources(subject), sort_keys=True)


rule report:
    input:
        subject=subject_yaml,
        processed=lambda w: subject_outputs(w.subject),
    output:
        REPORTS / "{subject}/validation.pdf",
    params:
        config=lambda w: report_config(w.subject),
        sources=lambda w: report_sources(w.subject),
        commit=CODE_COMMIT,
    log:
        OUT / "{subject}/logs/report.log",
    shell:
        "{PY} report --subject {input.subject} --processed-dir {OUT}/{wildcards.subject}"
        " --inputs {input.processed} --config-json {params.config:q}"
        " --config-sources-json {params.sources:q} --git-commit {params.commit:q}"
        " --out {output} 2>&1 | tee {log}"


rule report_summary:
    input:
        subjects=[RAW / s / "subject.yaml" for s in SUBJECTS],
        processed=[path for s in SUBJECTS for path in subject_outputs(s)],
    output:
        REPORTS / "summary.pdf",
    params:
        folders=[OUT / s for s in SUBJECTS],
        config=report_config(),
        commit=CODE_COMMIT,
    log:
        OUT / "logs/report_summary.log",
    shell:
        "{PY} report-summary --subjects {input.subjects} --processed-dirs {params.folders}"
        " --inputs {input.processed} --config-json {params.config:q} --git-commit {params.commit:q}"
        " --out {output} 2>&1 | tee {log}"
