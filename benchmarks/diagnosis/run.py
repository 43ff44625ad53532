"""One job of the diagnosis benchmark: a case's base, or one arm on it (benchmarks/diagnosis/Snakefile
runs one job per case and arm). Every record is threshold-free: score.py applies the calibrated
thresholds afterwards. Answer keys ride in the records, for the scorer only.

    python -m benchmarks.diagnosis.run base   --case dev-sweep-viscera-z3-r1 --out DIR/cases/<case>/base.json
    python -m benchmarks.diagnosis.run method --case ... --base DIR/cases/<case>/base.json --out .../method.json
    python -m benchmarks.diagnosis.run oracle --case ... --base ... --out .../oracle.json
    python -m benchmarks.diagnosis.run oracle-viscera --case cal-null-r01 --base ... --out ...

* base: the case built from its seed (cases.py; a generator null: generated.py, the synthetic
  subject's files read back through the workflow's adapters in a temporary folder), fitted as the fit stage fits
  (pipeline.fit.staged.staged_fit), refitted over the diagnosis span (pipeline.diagnosis.stage.prepare);
* method: today's diagnosis on that base (rank, the three refits, the pair: the workflow's functions);
* oracle: the truth's structure handed over, two ways: (a) fitted from the a-priori model as a subject
  is fitted (staged fit, then the span refit, the extension held at its true values), (b) refitted
  from the fitted base by the stage's own candidate refit (pipeline.diagnosis.select.refit, started at
  the true values, 20 evaluations). Its held-out gain 1 - RMS_oracle / RMS_base says whether the effect
  can be seen through these channels and this nuisance at all;
* oracle-<extension> on a calibration null: the same two searches with that extension at its library
  defaults, on a subject with nothing missing: the oracle's null distribution.
"""
from __future__ import annotations

import argparse
import hashlib
import time
from pathlib import Path

import numpy as np

from pipeline.adapters import files

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[1]


# what a record depends on: the model, the pipeline, and the benchmark's case building and jobs (not
# its scoring, not suite.yaml's bookkeeping, not the calibrated thresholds, which score.py applies)
FINGERPRINTED = ("model", "pipeline", "config", "workflow/schemas", "benchmarks/diagnosis/cases.py",
                 "benchmarks/diagnosis/generated.py", "benchmarks/diagnosis/run.py", "benchmarks/diagnosis/suite.py")
CONFIG = ROOT / "config" / "config.yaml"        # the run's options, as the workflow reads them


def code_fingerprint() -> str:
    """A hash of the code a record depends on (FINGERPRINTED): the workflow passes it as a rule
    parameter, so a record made by other code is run again, and score.py refuses a mix."""
    digest = hashlib.sha256()
    for entry in FINGERPRINTED:
        path = ROOT / entry
        for item in sorted(path.rglob("*")) if path.is_dir() else [path]:
            if item.suffix in (".py", ".yaml") and item.name != "calibration.yaml":
                digest.update(str(item.relative_to(ROOT)).encode() + b"\0" + item.read_bytes())
    return digest.hexdigest()[:16]


def _spec(name: str) -> dict:
    from benchmarks.diagnosis.suite import every_case

    cases = every_case()
    if name not in cases:
        raise SystemExit(f"benchmarks/diagnosis/suite.yaml: case {name!r}: expected one of the suite's case names")
    return cases[name]


def _options():
    """The fit.* options and the diagnosis span of config/config.yaml (defaults filled in), as the
    workflow passes them to the fit and diagnosis stages."""
    from pipeline.adapters.fit import staged_options_from_config
    from pipeline.adapters.subject import load_config

    config = load_config(CONFIG)
    return staged_options_from_config(config["fit"]), config["diagnosis"]["span_s"]


def _prepared(case, params, *, max_evaluations: int | None = None):
    from pipeline.diagnosis import stage

    options, span_s = _options()
    return stage.prepare(case.model, params, case.trials, fit_trials=[case.trials[0].name],
                         quiet_n=case.flight_noise_n, options=options, span_s=span_s,
                         max_evaluations=options.max_evaluations if max_evaluations is None else max_evaluations)


def build(spec: dict):
    """The case of ``spec``: a generator null from pipeline.synthetic's files through the workflow's
    adapters (generated.py), any other from the model (cases.py)."""
    if spec["kind"] == "generator_null":
        from benchmarks.diagnosis.generated import build_generator_null
        from pipeline.adapters.subject import load_config
        return build_generator_null(spec, config=load_config(CONFIG))
    from benchmarks.diagnosis.cases import build_case
    return build_case(spec)


def base_job(spec: dict) -> dict:
    """The case's base as the fit stage and the diagnosis's span refit leave it."""
    from pipeline.fit.staged import staged_fit

    started = time.perf_counter()
    case = build(spec)
    staged = staged_fit(case.model, fit_trial=case.trials[0], options=_options()[0])
    context = _prepared(case, staged.params)
    return {"spec": spec, "answer": case.answer, "base": context.base.to_mapping(),
            "seconds": time.perf_counter() - started}


def _context(spec: dict, base: dict):
    """The case and its diagnosis context rebuilt from the stored base (one engine evaluation, as
    the workflow's refit jobs rebuild it)."""
    from model import parse_parameters

    case = build(spec)
    return case, _prepared(case, parse_parameters(base["base"]), max_evaluations=1)


def method_job(spec: dict, base: dict) -> dict:
    """Today's diagnosis on the case (every job of the workflow, the pair always refitted)."""
    from pipeline.diagnosis import stage

    started = time.perf_counter()
    case, context = _context(spec, base)
    ranking = stage.rank(context)
    singles = [stage.refit_slot(context, ranking, slot=k) for k in range(stage.TOP_K)]
    pair = stage.pair_slot(context, ranking, singles, thresholds=None)
    strip = lambda c: {k: v for k, v in c.items() if k != "params"}      # noqa: E731
    return {"spec": spec, "answer": case.answer, "ranking": ranking, "singles": [strip(s) for s in singles],
            "pair": strip(pair), "seconds": time.perf_counter() - started}


def _oracle_gains(case, context, *, names: list, values: dict, out_of_library=None) -> dict:
    """Held-out RMS [% peak] of the base, (a) the structure fitted from the a-priori model, (b) the
    candidate refit from the fitted base at ``values``; gains 1 - after / base."""
    from model import parse_parameters
    from model.library import ENTRIES
    from pipeline.diagnosis.noise import noise_estimates
    from pipeline.diagnosis.select import held_out_metrics, mean_rms, refit
    from pipeline.fit.staged import staged_fit

    held = lambda params, c=context: mean_rms(held_out_metrics(params, c.held_out, objective=c.objective,  # noqa: E731
                                                               rate_hz=c.rate_hz))
    base_rms = held(context.base)
    mapping = case.model.to_mapping()
    if out_of_library:
        from benchmarks.diagnosis.cases import add_out_of_library
        add_out_of_library(mapping, out_of_library)
    for name in names:
        mapping = ENTRIES[name].apply(mapping, **values[name])
    t0 = time.perf_counter()
    structure = parse_parameters(mapping)
    from_apriori = _prepared(case, staged_fit(structure, fit_trial=case.trials[0], options=_options()[0]).params)
    a_rms = held(from_apriori.base, from_apriori)
    out = {"base_rms_percent": base_rms, "apriori": {"rms_percent": a_rms, "gain": 1.0 - a_rms / base_rms,
                                                     "seconds": time.perf_counter() - t0}}
    if names and not out_of_library:
        t0 = time.perf_counter()
        noise = noise_estimates(context.fit_trials + context.held_out, quiet_n=context.quiet_n)["plate_noise_n"]
        result = refit(context.base, names, probes={n: {"values": values[n], "size_factor": 1.0} for n in names},
                       base_free=context.free, priors=context.priors, fit_trials=context.fit_trials,
                       held_out=context.held_out, objective=context.objective, rate_hz=context.rate_hz,
                       noise_n=noise, shifts=context.shifts)
        b_rms = mean_rms(result["held_out"])
        out["refit"] = {"rms_percent": b_rms, "gain": 1.0 - b_rms / base_rms, "values": result["values"],
                        "seconds": time.perf_counter() - t0}
    out["gain"] = max(v["gain"] for k, v in out.items() if isinstance(v, dict) and "gain" in v)
    return out


def oracle_job(spec: dict, base: dict, arm: str) -> dict:
    """The oracle arm: the truth's own structure (arm "oracle"), or on a null one library extension
    at its defaults (arm "oracle-<extension>")."""
    from model.library import ENTRIES

    started = time.perf_counter()
    case, context = _context(spec, base)
    if arm == "oracle":
        truth = case.answer.get("extension") or {}
        names, values = list(truth), truth
    else:
        name = arm.removeprefix("oracle-")
        if name not in ENTRIES:
            raise SystemExit(f"arm {arm!r}: expected oracle-<one of {', '.join(ENTRIES)}>")
        names, values = [name], {name: ENTRIES[name].values(case.model.to_mapping(), {})}
    gains = _oracle_gains(case, context, names=names, values=values,
                          out_of_library=case.answer.get("out_of_library") if arm == "oracle" else None)
    return {"spec": spec, "answer": case.answer, "arm": arm, "names": names, "values": values, **gains,
            "seconds": time.perf_counter() - started}


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("arm", help="base | method | oracle | oracle-<extension>")
    parser.add_argument("--case", required=True)
    parser.add_argument("--base", help="the case's base.json (every arm but base)")
    parser.add_argument("--out", required=True)
    args = parser.parse_args(argv)
    np.seterr(all="ignore")
    spec = _spec(args.case)
    if args.arm == "base":
        record = base_job(spec)
    else:
        if not args.base:
            parser.error(f"{args.arm}: --base (the case's base.json) is required")
        base = files.read_json(args.base)
        record = method_job(spec, base) if args.arm == "method" else oracle_job(spec, base, args.arm)
    record["code"] = code_fingerprint()
    files.write_json(args.out, record)
    print(f"{args.case} {args.arm}: {record['seconds']:.1f} s", flush=True)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
