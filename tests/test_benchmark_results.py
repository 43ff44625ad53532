"""A benchmark run never writes a committed file: its output goes to the ignored benchmarks/out/ (or
its --out), the committed result only with --write; the committed paper reproduction regenerates
byte for byte in the reference environment (word for word elsewhere); the diagnosis benchmark fits
with the run's fit.* and diagnosis.* options."""
import re
import subprocess
import sys

import pytest
import yaml

from tests.support.reference_env import in_reference_environment
from tests.support.workflow import REPO

COMMITTED = REPO / "benchmarks" / "results" / "paper_reproduction.md"
NUMBER = re.compile(r"[+-]?\d+(\.\d+)?")


def _git(*args):
    return subprocess.run(["git", "-C", str(REPO), *args], capture_output=True, text=True)


def test_the_benchmarks_default_output_folder_is_ignored_by_git():
    if _git("rev-parse", "HEAD").returncode != 0:
        pytest.skip("not a git checkout")
    for name in ("paper_reproduction.md", "s01-against-seed.png"):
        assert _git("check-ignore", "-q", f"benchmarks/out/{name}").returncode == 0, name


def test_the_paper_reproduction_regenerates_the_committed_result_and_leaves_it_alone(tmp_path):
    before = COMMITTED.stat()
    out = tmp_path / "paper_reproduction.md"
    result = subprocess.run([sys.executable, "benchmarks/paper_reproduction.py", "--out", str(out)],
                            capture_output=True, text=True, cwd=REPO)
    assert result.returncode == 0, result.stderr[-2000:]
    after = COMMITTED.stat()
    assert (after.st_mtime_ns, after.st_size) == (before.st_mtime_ns, before.st_size)
    mine, theirs = out.read_text(), COMMITTED.read_text()
    # every word and table cell the same; elsewhere round-off may move a printed digit
    assert NUMBER.sub("#", mine).splitlines() == NUMBER.sub("#", theirs).splitlines()
    if in_reference_environment():
        assert out.read_bytes() == COMMITTED.read_bytes(), (
            "benchmarks/results/paper_reproduction.md is stale: regenerate it with "
            "benchmarks/paper_reproduction.py --write in the reference environment")


def test_the_diagnosis_benchmark_fits_with_the_runs_options(tmp_path, monkeypatch):
    """The benchmark's base fit and diagnosis take config/config.yaml's fit.* and diagnosis.* options,
    as the workflow's fit and diagnosis jobs do (a stand-in config widens the pad's bounds)."""
    from benchmarks.diagnosis import run
    from pipeline.diagnosis import stage
    from pipeline.fit import staged

    config = tmp_path / "config.yaml"
    config.write_text(yaml.safe_dump({"subjects": ["S01"], "fit": {"pad_bound_factor": 30.0, "max_evaluations": 7},
                                      "diagnosis": {"span_s": 0.15}}))
    monkeypatch.setattr(run, "CONFIG", config)
    seen = {}

    class Stop(Exception):
        pass

    def fake_fit(params, /, *, fit_trial, options):
        seen["fit"] = options
        return staged.StagedFit(params=params)

    def fake_prepare(*args, options, span_s, max_evaluations, **kwargs):
        seen["diagnosis"] = (options, span_s, max_evaluations)
        raise Stop

    monkeypatch.setattr(staged, "staged_fit", fake_fit)
    monkeypatch.setattr(stage, "prepare", fake_prepare)
    with pytest.raises(Stop):
        run.run_case(run.suite_cases("calibration", quick=True)[0])
    assert seen["fit"].pad_bound_factor == 30.0 and seen["fit"].max_evaluations == 7
    assert seen["diagnosis"] == (seen["fit"], 0.15, 7)
