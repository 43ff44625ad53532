"""A benchmark run never writes a committed file: its output goes to the ignored benchmarks/out/ (or
its --out), the committed result only with --write; the committed paper reproduction regenerates
byte for byte in the reference environment (word for word elsewhere); the diagnosis benchmark fits
with the run's fit.* and diagnosis.* options."""
import re
import shlex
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
    from benchmarks.paper_reproduction import RESULTS, SCRATCH
    assert RESULTS == COMMITTED
    for path in (SCRATCH, REPO / "benchmarks" / "out" / "s01-against-seed.png"):
        assert _git("check-ignore", "-q", str(path.relative_to(REPO))).returncode == 0, path
    assert _git("check-ignore", "-q", str(COMMITTED.relative_to(REPO))).returncode != 0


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
    from benchmarks.diagnosis import run, suite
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
        run.base_job(suite.cases("calibration", subset="quick")[0])
    assert seen["fit"].pad_bound_factor == 30.0 and seen["fit"].max_evaluations == 7
    assert seen["diagnosis"] == (seen["fit"], 0.15, 7)


# --- the commit a report prints: files no stage reads do not count -------------------------------

def _report_commit(work) -> str:
    """The --git-commit the workflow's dry run gives the seed subject's report job (a parameter of
    the job: when it changes, Snakemake rebuilds the report, "params have changed")."""
    from tests.support.workflow import snakemake

    result = snakemake(work, "-n", "-p", "--snakefile", str(work / "Snakefile"),
                       "reports/pain-challis-2006/validation.pdf")
    assert result.returncode == 0, result.stderr[-2000:]
    line = next(line for line in result.stdout.splitlines() if " -m pipeline report " in line)
    words = shlex.split(line.split(" 2>&1 ")[0])
    return words[words.index("--git-commit") + 1]


def test_a_benchmark_run_or_an_edit_no_stage_reads_leaves_the_reports_commit_clean(tmp_path):
    """In a committed copy of this checkout: a benchmark's output, then editing a
    committed benchmark result, a doc and a test, leave the commit the report prints (and so the
    report job's parameters) as they were; an edit to the pipeline's code marks it."""
    listed = _git("ls-files", "-z")
    if listed.returncode != 0:
        pytest.skip("not a git checkout")
    work = tmp_path / "checkout"
    for name in filter(None, listed.stdout.split("\0")):
        source = REPO / name
        if source.is_file():
            (work / name).parent.mkdir(parents=True, exist_ok=True)
            (work / name).write_bytes(source.read_bytes())
    (work / "config" / "config.yaml").write_text(yaml.safe_dump({"subjects": ["pain-challis-2006"]}))

    def git(*args):
        done = subprocess.run(["git", "-C", str(work), "-c", "user.name=test", "-c", "user.email=test@example.org",
                               *args], capture_output=True, text=True)
        assert done.returncode == 0, done.stderr
        return done.stdout.strip()

    git("init", "-q")
    git("add", "-A")
    git("commit", "-q", "-m", "copy")
    head = git("rev-parse", "HEAD")
    assert _report_commit(work) == head
    # what a benchmark run leaves: its report in its default place (running it here would recompile the
    # model's kernels for the copy; that it writes there and only there is the test above)
    from benchmarks.paper_reproduction import SCRATCH
    scratch = work / SCRATCH.relative_to(REPO)
    scratch.parent.mkdir(parents=True, exist_ok=True)
    scratch.write_text(COMMITTED.read_text() + "\nregenerated\n")
    assert git("status", "--porcelain") == ""                 # the ignored folder
    for name in ("benchmarks/results/paper_reproduction.md", "docs/fit.md", "tests/test_options.py"):
        with open(work / name, "a", encoding="utf-8") as handle:
            handle.write("\nedited\n")
    assert _report_commit(work) == head
    with open(work / "pipeline" / "settings.py", "a", encoding="utf-8") as handle:
        handle.write("\n# edited\n")
    assert _report_commit(work) == f"{head} with uncommitted changes"
