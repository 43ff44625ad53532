"""The diagnosis benchmark in one command: the calibration suite, the thresholds from it, the scored
suite (other seeds), the scored table (results.md, results.json).

    python -m benchmarks.diagnosis [--out DIR] [--quick] [--keep-thresholds] [--jobs N] [--write]

Everything goes to DIR (thresholds.yaml, results.md, results.json, the cases); --write also writes
the committed pipeline/diagnosis/calibration.yaml and benchmarks/diagnosis/results.md / results.json.
--quick: a few cases and calibration nulls (development; never written to the committed files).
"""
import argparse
import sys
from pathlib import Path

from benchmarks.diagnosis import calibrate, run, score

parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
parser.add_argument("--out", default="/tmp/diagnosis-benchmark")
parser.add_argument("--quick", action="store_true")
parser.add_argument("--keep-thresholds", action="store_true", help="score with the committed thresholds")
parser.add_argument("--jobs", default="1", help="cases run at once, one process each (default 1)")
parser.add_argument("--write", action="store_true", help="also write the committed thresholds and results")
args = parser.parse_args()
write = args.write and not args.quick
options = (["--quick"] if args.quick else []) + ["--jobs", args.jobs]
run.main(["calibration", "--out", args.out] + options)
scoring = []
if not (args.quick or args.keep_thresholds):        # the fresh thresholds (DIR/thresholds.yaml) score the suite
    calibrate.main([args.out] + (["--write"] if write else []))
    scoring = ["--thresholds", str(Path(args.out) / "thresholds.yaml")]
run.main(["scored", "--out", args.out] + options)
sys.exit(score.main([args.out] + scoring + (["--write"] if write else [])))
