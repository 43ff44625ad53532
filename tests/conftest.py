"""Shared fixtures: one run of the real Snakefile on a synthetic subject, the real
OpenCap subject and the seed subject, used by the workflow and report tests."""
import shutil

import pytest
import yaml

from tests.support.synthetic_subject import write_subject
from tests.support.workflow import REDUCED_FIT, REPO, snakemake, tree_digest


WIDENED_FIT = {"pad_bound_factor": 30.0, "torque_bound_factor": 100.0}


# The modules whose tests share the session's workflow run (workflow_run below).
SESSION_WORKFLOW_MODULES = ("tests/test_report.py", "tests/test_workflow.py")


def _module(nodeid: str) -> str:
    return nodeid.split("::", 1)[0]


def pytest_collection_modifyitems(items):
    """The session workflow's modules run first (the longest unit of work, so no worker waits for it at
    the end); a test of another module that asks for workflow_run is a usage error, since under
    pytest-xdist it would build the run a second time on its worker."""
    stray = sorted({_module(i.nodeid) for i in items if "workflow_run" in i.fixturenames}
                   - set(SESSION_WORKFLOW_MODULES))
    if stray:
        raise pytest.UsageError(f"tests/conftest.py: SESSION_WORKFLOW_MODULES: add {', '.join(stray)} "
                                "(its tests use workflow_run)")
    items[:] = sorted(items, key=lambda item: _module(item.nodeid) not in SESSION_WORKFLOW_MODULES)


@pytest.hookimpl(optionalhook=True)
def pytest_xdist_make_scheduler(config, log):
    """With several workers (make test runs two, pytest-xdist), each module's tests stay on one worker,
    so a module-scoped workflow run is built once, and the session workflow's modules share one
    worker. (xdist's own --dist loadgroup does not group under pytest 9.)"""
    from xdist.scheduler import LoadScopeScheduling

    class SharedFixtureScheduling(LoadScopeScheduling):
        def _split_scope(self, nodeid):
            module = _module(nodeid)
            return "session workflow" if module in SESSION_WORKFLOW_MODULES else module

    config.option.loadscopereorder = False       # keep the collection's order: the longest unit first
    return SharedFixtureScheduling(config, log)


@pytest.fixture(scope="session")
def workflow_run(tmp_path_factory):
    """(workdir, landing truth, digest of raw/ before, the first run's CompletedProcess)."""
    work = tmp_path_factory.mktemp("workflow")
    truth = write_subject(work / "raw", name="synthetic-01")
    for name in ("opencap-s5", "pain-challis-2006"):
        shutil.copytree(REPO / "raw" / name, work / "raw" / name)
    # one subject's own options: the fit's bounds widened for OpenCap alone (its fit, diagnosis and
    # report take them; the others keep the run's), as a lab would for a subject with stiff heel pads
    opencap = work / "raw" / "opencap-s5" / "subject.yaml"
    document = yaml.safe_load(opencap.read_text())
    document["options"] = {"fit": WIDENED_FIT}
    opencap.write_text(yaml.safe_dump(document, sort_keys=False))
    (work / "config").mkdir()
    config = yaml.safe_load((REPO / "config" / "config.yaml").read_text())
    config["subjects"] = ["synthetic-01", "opencap-s5", "pain-challis-2006"]
    config["softtissue"] = {"spectrum_window_s": [0.0, 1.0]}   # the synthetic thigh rings for ~1 s
    config["fit"] = dict(REDUCED_FIT)
    (work / "config" / "config.yaml").write_text(yaml.safe_dump(config))
    raw_before = tree_digest(work / "raw")
    first = snakemake(work)
    return work, truth, raw_before, first
