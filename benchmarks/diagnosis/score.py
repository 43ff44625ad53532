"""Score the stored scored-suite runs (run.py) with the calibrated thresholds:
the verdict of each case (pipeline.diagnosis.stage.conclude, the workflow's
own function), against its answer key (read here only). Writes results.md
and results.json into DIR (or --results), and beside this file (the committed
ones) only with --write.

    python -m benchmarks.diagnosis.score DIR [--write]
"""
from __future__ import annotations

import argparse
import json
import math
import platform
from collections import Counter, defaultdict
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[1]


def truth_label(answer: dict) -> str:
    if answer.get("extension"):
        return " + ".join(answer["extension"])
    if answer.get("out_of_library"):
        return f"out-of-library: {answer['out_of_library']}"
    return "null"


def predicted_label(diagnosis: dict) -> str:
    if diagnosis["verdict"] == "extension_found":
        e = diagnosis["extension"]
        return e if isinstance(e, str) else " + ".join(e)
    return diagnosis["verdict"]


def recovery(diagnosis: dict, answer: dict) -> dict:
    """parameter -> {true, fitted, error_percent} of an accepted extension that is the true one."""
    true = (answer.get("extension") or {})
    values = (diagnosis["details"].get("extension_values") or {})
    out = {}
    for name, params in values.items():
        for key, fitted in params.items():
            if name in true and key in true[name] and true[name][key]:
                t = true[name][key]
                out[f"{name}.{key}"] = {"true": t, "fitted": fitted, "error_percent": 100.0 * (fitted - t) / abs(t)}
    return out


def score(folder, *, thresholds: dict) -> dict:
    from pipeline.diagnosis.stage import conclude

    cases = []
    for path in sorted((Path(folder) / "scored").glob("*.json")):
        record = json.loads(path.read_text())
        diagnosis = conclude(record["ranking"], record["singles"], record["pair"], thresholds=thresholds)
        answer = record["answer"]
        truth, predicted = truth_label(answer), predicted_label(diagnosis)
        kind = "in_library" if answer.get("extension") else "out_of_library" if answer.get("out_of_library") else "null"
        correct = {"in_library": predicted == truth, "null": predicted == "nothing_missing",
                   "out_of_library": predicted == "unexplained"}[kind]
        ranked = [r["name"] for r in record["ranking"]["ranked"]]
        true_rank = (ranked.index(truth) + 1) if truth in ranked else None
        cases.append({"name": record["spec"]["name"], "kind": kind, "truth": truth, "size": record["spec"].get("size"),
                      "noise_n": answer["noise_n"], "predicted": predicted, "correct": correct,
                      "probe_rank_of_truth": true_rank, "finding": diagnosis["finding"],
                      "before_rms_percent": diagnosis["before"]["rms_error_percent_span"],
                      "after_rms_percent": (diagnosis["after"] or {}).get("rms_error_percent_span"),
                      "recovery": recovery(diagnosis, answer) if correct and kind == "in_library" else {},
                      "seconds": record["seconds"]})
    by_kind = defaultdict(list)
    for c in cases:
        by_kind[c["kind"]].append(c)
    inlib, nulls, ool = by_kind["in_library"], by_kind["null"], by_kind["out_of_library"]
    confusion = Counter((c["truth"], c["predicted"]) for c in cases)
    correct_detections = [c for c in inlib if c["correct"]]
    seconds = [c["seconds"]["base_fit"] + c["seconds"]["diagnosis"] for c in cases]
    diag_seconds = [c["seconds"]["diagnosis"] for c in cases]
    return {
        "top1_accuracy": sum(c["correct"] for c in inlib) / len(inlib) if inlib else None,
        "null_false_positive_rate": sum(not c["correct"] for c in nulls) / len(nulls) if nulls else None,
        "out_of_library_unexplained_rate": sum(c["correct"] for c in ool) / len(ool) if ool else None,
        "held_out_error_reduced_on_every_correct_detection": all(
            c["after_rms_percent"] is not None and c["after_rms_percent"] < c["before_rms_percent"]
            for c in correct_detections) if correct_detections else None,
        "probe_top1_rate": sum(c["probe_rank_of_truth"] == 1 for c in inlib) / len(inlib) if inlib else None,
        "probe_top3_rate": sum((c["probe_rank_of_truth"] or 99) <= 3 for c in inlib) / len(inlib) if inlib else None,
        "counts": {"in_library": len(inlib), "null": len(nulls), "out_of_library": len(ool), "all": len(cases)},
        "thresholds": thresholds,
        "confusion": [{"truth": t, "predicted": p, "n": n} for (t, p), n in sorted(confusion.items())],
        "seconds_per_case": {"mean": float(np.mean(seconds)), "max": float(np.max(seconds)),
                             "diagnosis_mean": float(np.mean(diag_seconds)), "diagnosis_max": float(np.max(diag_seconds))}
        if cases else {},
        "machine": f"{platform.machine()}, {platform.python_version()}",
        "cases": cases,
    }


def markdown(result: dict) -> str:
    r = result
    pct = lambda v: "n/a" if v is None else f"{100 * v:.0f} %"        # noqa: E731
    lines = ["# Diagnosis benchmark: concealed effects", "",
             "Generated by `python -m benchmarks.diagnosis` (run.py, calibrate.py, score.py); the cases are built by "
             "`benchmarks/diagnosis/cases.py` (module docstring: the nuisance), the thresholds come from the "
             "calibration suite (other seeds) in `pipeline/diagnosis/calibration.yaml`.", "",
             "| measure | value | target |", "|---|---|---|",
             f"| top-1 accuracy, in-library effects ({r['counts']['in_library']} cases) | {pct(r['top1_accuracy'])} | >= 90 % |",
             f"| false-positive rate, nulls with nuisance ({r['counts']['null']}) | {pct(r['null_false_positive_rate'])} | <= 10 % |",
             f"| out-of-library reported unexplained ({r['counts']['out_of_library']}) | {pct(r['out_of_library_unexplained_rate'])} | all |",
             f"| held-out RMS error reduced on every correct detection | {r['held_out_error_reduced_on_every_correct_detection']} | yes |",
             f"| score test ranks the true extension first / in the top 3 | {pct(r['probe_top1_rate'])} / {pct(r['probe_top3_rate'])} | (diagnostic) |",
             "", "Thresholds (pipeline/diagnosis/calibration.yaml): held-out reduction > "
             + (", ".join(f"{k} {v:.3f}" for k, v in r["thresholds"]["reduction_thresholds"].items())
                if r["thresholds"].get("reduction_thresholds") else f"{r['thresholds']['reduction_threshold']:.3f}")
             + f"; structure (held-out RMS) <= {r['thresholds']['structure_threshold_percent']:.2f} % of peak.", ""]
    if r.get("pooled_threshold_rule"):
        p = r["pooled_threshold_rule"]
        lines += [f"For comparison, one pooled reduction threshold ({r['thresholds']['reduction_threshold']:.3f}) for "
                  f"every extension (the rule before the per-extension one): top-1 {pct(p['top1_accuracy'])}, "
                  f"false-positive rate {pct(p['null_false_positive_rate'])}, out-of-library unexplained "
                  f"{pct(p['out_of_library_unexplained_rate'])}.", ""]
    s = r.get("seconds_per_case", {})
    if s:
        lines += [f"Time per case (base fit + diagnosis, one process on the shared 2-core machine): mean "
                  f"{s['mean']:.0f} s, max {s['max']:.0f} s; diagnosis alone mean {s['diagnosis_mean']:.0f} s, max "
                  f"{s['diagnosis_max']:.0f} s.", ""]
    lines += ["## Confusion matrix (truth -> verdict)", "", "| truth | verdict | cases |", "|---|---|---|"]
    lines += [f"| {c['truth']} | {c['predicted']} | {c['n']} |" for c in r["confusion"]]
    lines += ["", "## Cases", "",
              "| case | truth | size | noise [N] | verdict | probe rank | held-out RMS before -> after [% peak] | recovery [% error] |",
              "|---|---|---|---|---|---|---|---|"]
    for c in r["cases"]:
        after = "-" if c["after_rms_percent"] is None else f"{c['after_rms_percent']:.2f}"
        rec = ", ".join(f"{k.split('.', 1)[1]} {v['error_percent']:+.0f}" for k, v in c["recovery"].items()) or "-"
        lines.append(f"| {c['name']} | {c['truth']} | {c['size'] or '-'} | {c['noise_n']:g} | {c['predicted']}"
                     f"{'' if c['correct'] else ' (wrong)'} | {c['probe_rank_of_truth'] or '-'} | "
                     f"{c['before_rms_percent']:.2f} -> {after} | {rec} |")
    lines += ["", "## Findings as written", ""] + [f"- **{c['name']}**: {c['finding']}" for c in r["cases"]]
    return "\n".join(lines) + "\n"


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("folder")
    parser.add_argument("--results", default=None, help="where results.md and results.json go (default: DIR)")
    parser.add_argument("--write", action="store_true", help=f"write them to {HERE.relative_to(ROOT)} (committed)")
    parser.add_argument("--thresholds", default=str(ROOT / "pipeline" / "diagnosis" / "calibration.yaml"),
                        help="the calibration to score with (default: the committed one)")
    args = parser.parse_args(argv)
    from pipeline.adapters.diagnosis import thresholds as read_thresholds
    thresholds = read_thresholds(args.thresholds)
    result = score(args.folder, thresholds=thresholds)
    if thresholds.get("reduction_thresholds"):        # the pooled rule, for comparison (docs/diagnosis.md)
        pooled = score(args.folder, thresholds={k: v for k, v in thresholds.items() if k != "reduction_thresholds"})
        result["pooled_threshold_rule"] = {k: pooled[k] for k in (
            "top1_accuracy", "null_false_positive_rate", "out_of_library_unexplained_rate",
            "held_out_error_reduced_on_every_correct_detection")}
        result["pooled_threshold_rule"]["verdicts"] = {c["name"]: c["predicted"] for c in pooled["cases"]}
    out = HERE if args.write else Path(args.results or args.folder)
    (out / "results.json").write_text(json.dumps(result, indent=1, default=lambda v: None if (
        isinstance(v, float) and math.isnan(v)) else str(v)))
    (out / "results.md").write_text(markdown(result))
    print(markdown(result))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
