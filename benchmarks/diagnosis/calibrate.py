"""Derive the diagnosis thresholds from the calibration suite (null subjects,
their own seeds: suite.yaml ``calibration``; model-made with nuisance and
generator-made) and write them, with their provenance, to their one home,
pipeline/diagnosis/calibration.yaml.

    python -m benchmarks.diagnosis --subset calibration --recalibrate --out DIR
    python -m benchmarks.diagnosis.calibrate DIR [DIR ...] [--write]

Statistics per null subject (docs/diagnosis.md, "Thresholds"):
* D*: the largest held-out reduction a candidate could be accepted with:
  max(best single's D, pair's D - best single's D) (a pair must beat the best
  single by the threshold again), over every refitted candidate;
* S: the base's held-out RMS error over the span [% of peak].
A false positive needs D* > reduction threshold or S > structure threshold,
so each threshold at the 95 % quantile of its null distribution bounds the
false-positive rate by 5 % + 5 % = 10 % (union bound). With n nulls the
threshold is the k-th smallest value, k = ceil(0.95 (n + 1)) (at most n):
a new null exceeds it with probability (n + 1 - k) / (n + 1) <= 5 %, free of
any distributional assumption (with 59 nulls: the 57th smallest, exactly 5 %;
with 20 it is the largest value seen, 1/21). Each threshold is computed for
each kind of null and the larger kept (:func:`calibrate`).
"""
from __future__ import annotations

import argparse
import json
import math
from pathlib import Path

import numpy as np
import yaml


ROOT = Path(__file__).resolve().parents[2]
HOME = ROOT / "pipeline" / "diagnosis" / "calibration.yaml"
QUANTILE = 0.95


def null_statistics(record: dict) -> dict:
    """D* and S of one null case's stored run (run.py)."""
    base = record["ranking"]["base"]
    singles = [s for s in record["singles"] if "skipped" not in s]
    best = max((s["reduction"] for s in singles), default=0.0)
    pair = record["pair"]
    pair_excess = (pair["reduction"] - best) if "skipped" not in pair else 0.0
    return {"name": record["spec"]["name"], "seed": record["spec"]["seed"], "d_star": max(best, pair_excess, 0.0),
            "best_single": best, "pair_excess": pair_excess, "structure": base["rms_percent"]}


def order_statistic(values, quantile: float = QUANTILE) -> tuple:
    """(threshold, k, exceedance probability of a new null): the k-th smallest of ``values``."""
    values = np.sort(np.asarray(values, float))
    n = values.size
    k = min(n, int(math.ceil(quantile * (n + 1))))
    return float(values[k - 1]), k, (n + 1 - k) / (n + 1)


def per_extension(records: list, *, quantile: float = QUANTILE, landing: str = "heel") -> dict:
    """Thresholds per extension (and for a pair's excess over the best single): tau_X = c s_X.

    s_X, the extension's own null scale: the 75 % quantile of its null reductions max(D_X, 0) (0
    where it was not refitted), floored at the median |D| of every null refit (an extension the nulls never move gets the suite's typical spread);
    c: the distribution-free 95 % order statistic of the studentised maximum max_X D_X / s_X over
    the nulls, so that the rule with every tau_X keeps a new null below all of them with
    probability >= 95 %. One threshold per candidate of the ``landing`` (model.library.CANDIDATES)."""
    from model.library import candidates

    names = list(candidates(landing)) + ["pair"]
    table, every = [], []
    for record in records:
        row = dict.fromkeys(names, 0.0)
        best = 0.0
        for s in record["singles"]:
            if "skipped" in s:
                continue
            every.append(abs(s["reduction"]))
            row[s["names"][0]] = max(s["reduction"], 0.0)
            best = max(best, s["reduction"])
        pair = record["pair"]
        if "skipped" not in pair:
            every.append(abs(pair["reduction"] - best))
            row["pair"] = max(pair["reduction"] - best, 0.0)
        table.append(row)
    floor = float(np.median(every))
    scale = {n: max(floor, float(np.quantile([row[n] for row in table], 0.75))) for n in names}
    studentised = [max(row[n] / scale[n] for n in names) for row in table]
    c, k, p = order_statistic(studentised, quantile)
    return {"thresholds": {n: c * scale[n] for n in names}, "c": c, "scale": scale, "floor": floor,
            "order_statistic": f"the {k}-th smallest of {len(table)}: exceeded by a new null with probability {p:.3f}"}


KINDS = {"null": "model-made (the model's own output with nuisance, cases.py)",
         "generator_null": "generator-made (pipeline.synthetic's files through the workflow's adapters, generated.py)"}


def calibrate(records: list, *, quantile: float = QUANTILE, landing: str = "heel") -> dict:
    """The thresholds from the calibration nulls' method records, each the larger of the model-made
    and the generator-made nulls' own (when both kinds are there): a threshold that bounds each kind's
    false-positive rate, rather than one of a mixture in which the rarer kind could exceed it often."""
    by_kind = {kind: [r for r in records if r["spec"].get("kind", "null") == kind] for kind in KINDS}
    by_kind = {kind: group for kind, group in by_kind.items() if group}
    rows = [{**null_statistics(r), "kind": r["spec"].get("kind", "null")} for r in records]
    per_kind = {}
    for kind, group in by_kind.items():
        mine = [row for row in rows if row["kind"] == kind]
        d, k, p = order_statistic([r["d_star"] for r in mine], quantile)
        s, _, _ = order_statistic([r["structure"] for r in mine], quantile)
        per = per_extension(group, quantile=quantile, landing=landing)
        seeds = sorted(r["seed"] for r in mine)
        per_kind[kind] = {
            "what": KINDS[kind], "cases": len(mine), "seeds": f"{seeds[0]}-{seeds[-1]}",
            "order_statistic": f"the {k}-th smallest of {len(mine)}: a new null exceeds it with probability "
                               f"{p:.3f} (distribution-free), per statistic",
            "reduction_threshold": d, "structure_threshold_percent": s,
            "reduction_thresholds": per["thresholds"],
            "per_extension": {"c": per["c"], "scale": per["scale"], "floor": per["floor"],
                              "order_statistic": per["order_statistic"]}}
    kinds = list(per_kind.values())
    seeds = sorted(r["seed"] for r in rows)
    return {
        "reduction_threshold": max(k["reduction_threshold"] for k in kinds),
        "reduction_thresholds": {name: max(k["reduction_thresholds"][name] for k in kinds)
                                 for name in kinds[0]["reduction_thresholds"]},
        "structure_threshold_percent": max(k["structure_threshold_percent"] for k in kinds),
        "provenance": {
            "suite": "benchmarks/diagnosis/suite.yaml: calibration (null subjects: model-made with nuisance, "
                     "cases.py; generator-made, generated.py)",
            "seeds": f"{seeds[0]}-{seeds[-1]}", "cases": len(rows), "quantile": quantile,
            "why": "each threshold at the 95 % quantile of its null statistic, the larger of the two kinds': "
                   "false-positive rate <= 5 % + 5 % = 10 % (union bound) on each kind of null",
            "statistics": "reduction: max(best single's held-out RMS reduction, pair's reduction minus the best "
                          "single's) over every refitted candidate; structure: the base's held-out RMS error over the "
                          "span [% of peak]",
            "per_extension_method": per_extension.__doc__.split("\n\n", 1)[1].strip(),
            "kinds": per_kind,
            "decision_uses": "reduction_thresholds (per extension; reduction_threshold is the pooled one, kept "
                             "for comparison), structure_threshold_percent",
            "regenerate": "python -m benchmarks.diagnosis --subset calibration --recalibrate --out DIR && "
                          "python -m benchmarks.diagnosis.calibrate DIR --write",
            "null_values": rows,
        },
    }


def merged(document: dict, result: dict, *, landing: str) -> dict:
    """The thresholds file with ``result`` in the ``landing``'s place: heel-first at the top level,
    another landing under ``landings``; every other landing's section is kept as it was."""
    if landing == "heel":
        return {**result, **({"landings": document["landings"]} if document.get("landings") else {})}
    return {**document, "landings": {**(document.get("landings") or {}), landing: result}}


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("folders", nargs="+", metavar="folder",
                        help="the workflow's out folder(s) (reads cases/cal-null-*/ and cal-gnull-*/method.json)")
    parser.add_argument("--write", action="store_true", help=f"write {HOME.relative_to(ROOT)}")
    parser.add_argument("--landing", choices=("heel", "forefoot"), default="heel",
                        help="heel: the cal-null-*/cal-gnull-* records, written at the top of the file; forefoot: "
                             "the cal-ff-null-*/cal-ff-gnull-* records (suite.yaml subset forefoot_calibration), written under "
                             "landings.forefoot, the rest of the file kept")
    args = parser.parse_args(argv)
    patterns = ("cal-null-*", "cal-gnull-*") if args.landing == "heel" else ("cal-ff-null-*", "cal-ff-gnull-*")
    records = [json.loads(p.read_text()) for folder in args.folders for pattern in patterns
               for p in sorted((Path(folder) / "cases").glob(f"{pattern}/method.json"))]
    if not records:
        raise SystemExit(f"{', '.join(args.folders)}: no cases/cal-null-*/method.json (run python -m "
                         "benchmarks.diagnosis --subset calibration --recalibrate --out DIR first)")
    names = [r["spec"]["name"] for r in records]
    if len(set(names)) < len(names):
        raise SystemExit(f"{', '.join(args.folders)}: a calibration null is in more than one folder")
    result = calibrate(records, landing=args.landing)
    if args.landing != "heel":
        result["provenance"]["suite"] = ("benchmarks/diagnosis/suite.yaml: subset forefoot_calibration (null "
                                         "subjects landing forefoot first: model-made with nuisance, cases.py; "
                                         "generator-made, generated.py)")
        result["provenance"]["regenerate"] = (
            "python -m benchmarks.diagnosis --subset forefoot_calibration --recalibrate --ranges development "
            "--out DIR && python -m benchmarks.diagnosis.calibrate DIR --landing forefoot --write")
    result = merged(yaml.safe_load(HOME.read_text()) or {}, result, landing=args.landing)
    text = ("# Diagnosis thresholds, derived from simulation (never tuned to the scored cases):\n"
            "# written by python -m benchmarks.diagnosis.calibrate; docs/diagnosis.md, \"Thresholds\".\n"
            + yaml.safe_dump(result, sort_keys=False))
    print(text)
    (Path(args.folders[0]) / "thresholds.yaml").write_text(text)     # beside the records; HOME only with --write
    if args.write:
        HOME.write_text(text)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
