"""Run the diagnosis on every case of a suite, through the functions the workflow
uses (pipeline.fit.staged.staged_fit for the base fit, as the fit stage;
pipeline.diagnosis.stage for the rest), with the fit.* and diagnosis.* options of
config/config.yaml as the workflow passes them, and store per case what the decision
needs (threshold-free: the verdict is applied afterwards by score.py with the
calibrated thresholds). Answer keys are written beside, for the scorer only.

    python -m benchmarks.diagnosis.run calibration --out /tmp/diag [--quick]
    python -m benchmarks.diagnosis.run scored --out /tmp/diag [--quick] [--jobs 2]

A rerun into the same folder resumes: cases stored by the same code (its fingerprint, in each
record) are kept, cases stored by other code are run again.
"""
from __future__ import annotations

import argparse
import hashlib
import json
import time
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

import yaml

from pipeline.adapters import files

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[1]
CONFIG = ROOT / "config" / "config.yaml"        # the run's options, as the workflow reads them


def suite_cases(which: str, *, quick: bool = False) -> list[dict]:
    """The case specs of ``which`` (calibration | scored) from suite.yaml."""
    suite = yaml.safe_load((HERE / "suite.yaml").read_text())
    if which == "calibration":
        n = suite["quick"]["calibration_nulls"] if quick else suite["calibration"]["nulls"]
        start = suite["calibration"]["seeds_from"]
        return [{"name": f"C{k + 1:02d}", "seed": start + k, "nuisance": True} for k in range(n)]
    s = suite["scored"]
    seed = s["seeds_from"]
    cases, index = [], 0
    for name, sizes in s["effects"].items():
        for size in ("small", "large"):
            index += 1
            cases.append({"name": f"E{index:02d}", "seed": seed + index, "extension": {name: sizes[size]},
                          "size": size, "nuisance": True})
    sweep = s["noise_sweep"]
    for k, noise in enumerate(sweep["noise_n"]):
        cases.append({"name": f"S{k + 1:02d}", "seed": seed + 100 + k, "size": sweep["size"], "noise_n": noise,
                      "extension": {sweep["effect"]: s["effects"][sweep["effect"]][sweep["size"]]}, "nuisance": True})
    for k, kind in enumerate(s["out_of_library"]):
        cases.append({"name": f"O{k + 1:02d}", "seed": seed + 200 + k, "out_of_library": kind, "nuisance": True})
    for k in range(s["nulls"]):
        cases.append({"name": f"N{k + 1:02d}", "seed": seed + 300 + k, "nuisance": True})
    if quick:
        keep = set(suite["quick"]["cases"])
        cases = [c for c in cases if c["name"] in keep]
    return cases


def code_fingerprint() -> str:
    """A hash of the code a case's record depends on (the model, the pipeline, this benchmark and its
    suite): a stored record made by other code is run again, not resumed."""
    digest = hashlib.sha256()
    for folder in ("model", "pipeline", "benchmarks/diagnosis", "config", "workflow/schemas"):
        for path in sorted((ROOT / folder).rglob("*")):
            if path.suffix in (".py", ".yaml") and path.name != "calibration.yaml":
                digest.update(str(path.relative_to(ROOT)).encode() + b"\0" + path.read_bytes())
    return digest.hexdigest()[:16]


def _resumable(target: Path, fingerprint: str) -> bool:
    if not target.exists():
        return False
    try:
        return json.loads(target.read_text()).get("code") == fingerprint
    except ValueError:
        return False


def run_case(spec: dict) -> dict:
    """Build the case, fit its base as the fit stage does, run every diagnosis job; timings [s]."""
    from benchmarks.diagnosis.cases import build_case
    from pipeline.diagnosis import stage
    from pipeline.fit.staged import staged_fit

    from pipeline.adapters.fit import staged_options_from_config
    from pipeline.adapters.subject import load_config

    config = load_config(CONFIG)
    options = staged_options_from_config(config["fit"])
    case = build_case(spec)
    started = time.perf_counter()
    staged = staged_fit(case.model, fit_trial=case.trials[0], options=options)
    fitted = time.perf_counter()
    context = stage.prepare(case.model, staged.params, case.trials, fit_trials=[case.trials[0].name],
                            quiet_n=case.flight_noise_n, options=options, span_s=config["diagnosis"]["span_s"],
                            max_evaluations=options.max_evaluations)
    ranking = stage.rank(context)
    singles = [stage.refit_slot(context, ranking, slot=k) for k in range(stage.TOP_K)]
    pair = stage.pair_slot(context, ranking, singles, thresholds=None)
    done = time.perf_counter()
    strip = lambda c: {k: v for k, v in c.items() if k != "params"}      # noqa: E731
    return {"spec": spec, "answer": case.answer, "ranking": ranking, "singles": [strip(s) for s in singles],
            "pair": strip(pair), "seconds": {"base_fit": fitted - started, "diagnosis": done - fitted},
            "code": code_fingerprint()}


def _run_and_write(spec: dict, target: Path) -> str:
    record = run_case(spec)
    files.write_json(target, record)
    return (f"{spec['name']}: base fit {record['seconds']['base_fit']:.1f} s, diagnosis "
            f"{record['seconds']['diagnosis']:.1f} s")


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("suite", choices=("calibration", "scored"))
    parser.add_argument("--out", required=True, help="a scratch folder; cases/<name>.json are written there")
    parser.add_argument("--quick", action="store_true")
    parser.add_argument("--only", nargs="*", help="case names to run (default: all)")
    parser.add_argument("--jobs", type=int, default=1, help="cases run at once, one process each (default 1)")
    args = parser.parse_args(argv)
    if args.jobs < 1:
        parser.error(f"--jobs: expected a whole number of at least 1, got {args.jobs}")
    out = Path(args.out) / args.suite
    out.mkdir(parents=True, exist_ok=True)
    # a case already written by the same code is kept, so an interrupted run resumes where it stopped;
    # one written by other code (an earlier version in the same folder) is run again
    fingerprint = code_fingerprint()
    chosen = [(spec, out / f"{spec['name']}.json") for spec in suite_cases(args.suite, quick=args.quick)
              if not args.only or spec["name"] in args.only]
    pending = [(spec, target) for spec, target in chosen if not _resumable(target, fingerprint)]
    stale = sum(target.exists() for _, target in pending)
    if stale:
        print(f"{out}: {stale} stored case(s) made by other code are run again", flush=True)
    if args.jobs == 1:
        for spec, target in pending:
            print(_run_and_write(spec, target), flush=True)
        return 0
    specs, targets = [s for s, _ in pending], [t for _, t in pending]
    with ProcessPoolExecutor(max_workers=args.jobs) as pool:     # each case is seeded: order does not matter
        for line in pool.map(_run_and_write, specs, targets):
            print(line, flush=True)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
