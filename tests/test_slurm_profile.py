"""The Slurm profile (profiles/slurm/) parses, and a dry run with it plans the workflow's jobs
(snakemake-executor-plugin-slurm from the test extra; a dry run submits nothing)."""
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

REPO = Path(__file__).resolve().parents[1]
PROFILE = REPO / "profiles" / "slurm"


def test_profile_parses_and_names_the_slurm_executor():
    config = yaml.safe_load((PROFILE / "config.yaml").read_text())
    assert config["executor"] == "slurm"
    assert config["jobs"] >= 1
    assert {"runtime", "mem_mb", "cpus_per_task"} <= set(config["default-resources"])


def test_dry_run_with_the_profile_plans_the_jobs(tmp_path):
    shutil.copytree(REPO / "raw" / "opencap-s5", tmp_path / "raw" / "opencap-s5")
    (tmp_path / "config").mkdir()
    (tmp_path / "config" / "config.yaml").write_text(yaml.safe_dump({"subjects": ["opencap-s5"]}))
    result = subprocess.run([sys.executable, "-m", "snakemake", "--snakefile", str(REPO / "Snakefile"),
                             "--directory", str(tmp_path), "--profile", str(PROFILE), "-n"],
                            capture_output=True, text=True)
    out = result.stdout + result.stderr
    assert result.returncode == 0, out[-3000:]
    assert "Job stats" in out or "jobs" in out.lower()
    for rule in ("ingest_forces", "landing_summary", "subject_model"):
        assert rule in out
    if "rule fit" in (REPO / "workflow" / "rules" / "fit.smk").read_text() if (
            REPO / "workflow" / "rules" / "fit.smk").exists() else False:
        for rule in ("diagnosis_rank", "diagnosis_refit", "diagnosis_pair", "diagnosis_conclude"):
            assert rule in out
