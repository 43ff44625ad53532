"""The diagnosis benchmark in one command: the workflow (benchmarks/diagnosis/Snakefile, one job per
case and arm, run in parallel), then the score. Progress: k/N jobs done, the time so far and an
estimate of the time left (the mean time per finished job times the jobs left, over the cores).

    python -m benchmarks.diagnosis [--quick | --subset NAME] [--ranges development,final] [--cores N]
                                   [--out DIR] [--profile profiles/slurm] [--publish] [--recalibrate]
                                   [--dry-run]

--quick: suite.yaml's quick subset on the development seeds (10 minutes on 2 idle cores; checks the
instrument, not the method). --publish: write results.md, results.json and power.png beside this file
(default: into DIR). The full log of the workflow: DIR/snakemake.log.
"""
from __future__ import annotations

import argparse
import re
import subprocess
import sys
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[1]
PROGRESS = re.compile(r"(\d+) of (\d+) steps \((\d+)%\) done")


def _clock(seconds: float) -> str:
    seconds = int(round(seconds))
    return f"{seconds // 3600:d}:{seconds // 60 % 60:02d}:{seconds % 60:02d}"


def progress_line(done: int, total: int, elapsed_s: float) -> str:
    """'k/N jobs done, h:mm:ss elapsed, about h:mm:ss left' (the left time from the mean pace so far)."""
    left = "unknown" if done == 0 else f"about {_clock(elapsed_s / done * (total - done))}"
    return f"[{done}/{total}] jobs done, {_clock(elapsed_s)} elapsed, {left} left"


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--out", default="/tmp/diagnosis-benchmark")
    parser.add_argument("--quick", action="store_true")
    parser.add_argument("--subset", help="a subset of suite.yaml (subsets)")
    parser.add_argument("--ranges", help="development, final or both (default: both; --quick: development)")
    parser.add_argument("--cores", default="2")
    parser.add_argument("--profile", help="a Snakemake profile (e.g. profiles/slurm) instead of local cores")
    parser.add_argument("--publish", action="store_true", help="write the results beside this file")
    parser.add_argument("--recalibrate", action="store_true",
                        help="also the calibration nulls' method arm (for python -m benchmarks.diagnosis.calibrate)")
    parser.add_argument("--dry-run", action="store_true")
    args = parser.parse_args(argv)
    subset = "quick" if args.quick else args.subset
    ranges = args.ranges or ("development" if args.quick else "development,final")
    results = HERE if args.publish else Path(args.out)
    command = [sys.executable, "-m", "snakemake", "-s", str(HERE / "Snakefile"), "--keep-going",
               "--config", f"out={args.out}", f"subset={subset or ''}", f"ranges={ranges}",
               f"recalibrate={int(args.recalibrate)}"]
    command += ["--profile", args.profile] if args.profile else ["--cores", args.cores]
    # the score is made here, below; --forcerun score puts every record it needs in the plan, so a
    # wider subset or another range run into a folder already scored runs its new jobs (without it
    # Snakemake finds results.json present and plans nothing)
    command += ["--forcerun", "score", "--until", "arm"]
    if args.dry_run:
        return subprocess.call(command + ["-n", "--quiet", "rules"], cwd=ROOT)
    Path(args.out).mkdir(parents=True, exist_ok=True)
    started = time.perf_counter()
    with open(Path(args.out) / "snakemake.log", "w") as log:
        process = subprocess.Popen(command, cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                                   bufsize=1)
        for line in process.stdout:
            log.write(line)
            match = PROGRESS.search(line)
            if match:
                print(progress_line(int(match[1]), int(match[2]), time.perf_counter() - started), flush=True)
            elif "Error in rule" in line or "Nothing to be done" in line:
                print(line.rstrip(), flush=True)
        status = process.wait()
    if status:
        print(f"the workflow ended with status {status} (log: {Path(args.out) / 'snakemake.log'}); scoring what ran",
              flush=True)
    from benchmarks.diagnosis import score
    from pipeline.adapters import files
    # what ran, for the scorer's header (results.md says which subset and which command)
    files.write_json(Path(args.out) / "run.json", {
        "subset": subset, "ranges": ranges.split(","), "status": status,
        "command": "python -m benchmarks.diagnosis " + " ".join(argv if argv is not None else sys.argv[1:]),
        "cores": None if args.profile else int(args.cores), "profile": args.profile,
        "workflow_seconds": time.perf_counter() - started})
    score.main([args.out, "--results", str(results)])
    print(f"{_clock(time.perf_counter() - started)} in all")
    return status


if __name__ == "__main__":
    raise SystemExit(main())
