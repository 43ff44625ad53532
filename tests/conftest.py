"""Shared fixtures: one run of the real Snakefile on a synthetic subject, the real
OpenCap subject and the seed subject, used by the workflow and report tests."""
import shutil

import pytest
import yaml

from tests.support.synthetic_subject import write_subject
from tests.support.workflow import REDUCED_FIT, REPO, snakemake, tree_digest


@pytest.fixture(scope="session")
def workflow_run(tmp_path_factory):
    """(workdir, landing truth, digest of raw/ before, the first run's CompletedProcess)."""
    work = tmp_path_factory.mktemp("workflow")
    truth = write_subject(work / "raw", name="synthetic-01")
    for name in ("opencap-s5", "pain-challis-2006"):
        shutil.copytree(REPO / "raw" / name, work / "raw" / name)
    (work / "config").mkdir()
    config = yaml.safe_load((REPO / "config" / "config.yaml").read_text())
    config["subjects"] = ["synthetic-01", "opencap-s5", "pain-challis-2006"]
    config["softtissue"] = {"spectrum_window_s": [0.0, 1.0]}   # the synthetic thigh rings for ~1 s
    config["fit"] = dict(REDUCED_FIT)
    (work / "config" / "config.yaml").write_text(yaml.safe_dump(config))
    raw_before = tree_digest(work / "raw")
    first = snakemake(work)
    return work, truth, raw_before, first
