"""Score the benchmark's stored records (run.py; one folder per case, one file per arm) with the
calibrated thresholds (pipeline/diagnosis/calibration.yaml): each case's verdict through the
workflow's own pipeline.diagnosis.stage.conclude, against its answer key (read here only). Reads
whatever records exist, so a partial run scores as partial: every rate carries its n and its
Clopper-Pearson interval. Writes results.json, results.md and power.png.

    python -m benchmarks.diagnosis.score DIR [--results OUTDIR]      (default OUTDIR: beside this file)

The measures (docs/diagnosis.md, "Benchmark"), per seed range (development; final under "final"):
* detection_power: per extension and size, the share of cases whose verdict is not
  ``nothing_missing`` (the diagnosis saw that something is missing);
* detectable: the oracle arm (run.py) lowers the held-out error by more than the same search does on
  95 % of the calibration nulls (stats.detection_threshold, per extension);
* identification_accuracy_detectable: among detectable single-extension cases, the share named right,
  each extension weighted equally;
* named_and_improves_detectable: the same, but a case counts only when the method's named refit also
  delivers at least RECOVERY (half) of the oracle's held-out gain; by_extension: every count per
  extension (detectable, detected, named, among detectable and not) with its interval;
* misnamed_rate: among every case with an effect (in the library or out of it), the share given a
  library name that is not the truth;
* null_false_positive_rate: the share of scored nulls not read ``nothing_missing``, with its
  one-sided 95 % Clopper-Pearson upper bound; by_null_kind splits it (model: cases.py's nulls;
  generator: nulls made by pipeline.synthetic and read back through the workflow's adapters,
  generated.py; the row's kind is the spec's, generator_null);
* out_of_library_unexplained_rate, each out-of-library case with its oracle gain;
* top1_accuracy: right name over every in-library case, detectable or not (the earlier headline,
  kept for comparison);
* cases with two effects at once, listed.
"""
from __future__ import annotations

import argparse
import json
import platform
from collections import defaultdict
from pathlib import Path

import numpy as np

from benchmarks.diagnosis import stats
from benchmarks.diagnosis.calibrate import HOME

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[1]
RANGES = ("development", "final")
# named_and_improves: the share of the oracle's held-out gain the method's named refit must deliver
RECOVERY = 0.5


def load_records(folder) -> dict:
    """case name -> {arm: record}; refuses records made by different code (a stale folder)."""
    out = defaultdict(dict)
    for path in sorted((Path(folder) / "cases").glob("*/*.json")):
        out[path.parent.name][path.stem] = json.loads(path.read_text())
    codes = {r.get("code") for arms in out.values() for r in arms.values()}
    if len(codes) > 1:
        raise SystemExit(f"{folder}: records made by {len(codes)} versions of the code ({', '.join(map(str, codes))}): "
                         "run the workflow again into this folder (it reruns the stale jobs) or use a new folder")
    return dict(out)


def truth_label(answer: dict) -> str:
    """The truth's name; two effects as their names sorted and joined with " + " (as predicted_label)."""
    if answer.get("extension"):
        return " + ".join(sorted(answer["extension"]))
    if answer.get("out_of_library"):
        return f"out-of-library: {answer['out_of_library']}"
    return "null"


def expected(truth: str) -> str:
    """The right verdict label for a truth label: the name; ``nothing_missing`` on a null;
    ``unexplained`` out of the library."""
    return "nothing_missing" if truth == "null" else ("unexplained" if truth.startswith("out-of-library") else truth)


def predicted_label(diagnosis: dict) -> str:
    if diagnosis["verdict"] == "extension_found":
        e = diagnosis["extension"]
        return e if isinstance(e, str) else " + ".join(sorted(e))
    return diagnosis["verdict"]


def oracle_thresholds(records: dict) -> dict:
    """extension -> the detection threshold from the calibration nulls' oracle-<extension> records
    (every heel-first candidate, and any other entry the records have oracle nulls for)."""
    from model.library import ENTRIES, EXTENSIONS

    gains = defaultdict(list)
    for name, arms in records.items():
        for arm, record in arms.items():
            if name.startswith("cal-") and arm.startswith("oracle-"):
                gains[arm.removeprefix("oracle-")].append(record["gain"])
    return {e: {**stats.detection_threshold(gains[e]), "null_gains": sorted(gains[e])} for e in ENTRIES
            if e in EXTENSIONS or gains[e]}


def pooled_only(thresholds: dict) -> dict:
    """The thresholds with the per-extension ones removed, every landing's section too (the pooled
    threshold's comparison)."""
    out = {k: v for k, v in thresholds.items() if k not in ("reduction_thresholds", "landings")}
    if thresholds.get("landings"):
        out["landings"] = {name: pooled_only(section) for name, section in thresholds["landings"].items()}
    return out


def case_rows(records: dict, *, thresholds: dict, detect: dict) -> list:
    from pipeline.diagnosis.stage import conclude

    rows = []
    for name, arms in sorted(records.items()):
        if name.startswith("cal-") or "method" not in arms:
            continue
        record = arms["method"]
        spec, answer = record["spec"], record["answer"]
        diagnosis = conclude(record["ranking"], record["singles"], record["pair"], thresholds=thresholds)
        pooled = conclude(record["ranking"], record["singles"], record["pair"], thresholds=pooled_only(thresholds))
        truth, predicted = truth_label(answer), predicted_label(diagnosis)
        ranked = [r["name"] for r in record["ranking"]["ranked"] if r["score"] > 0]
        names = list(answer.get("extension") or {})
        row = {"name": name, "range": spec["range"], "kind": spec["kind"], "truth": truth, "predicted": predicted,
               "pooled_predicted": predicted_label(pooled), "verdict": diagnosis["verdict"],
               "detected": diagnosis["verdict"] != "nothing_missing", "correct": predicted == expected(truth),
               "sweep": spec.get("sweep"), "noise_n": answer["noise_n"], "effect": answer.get("effect"),
               "probe_rank_of_truth": [ranked.index(n) + 1 if n in ranked else None for n in names],
               "before_rms_percent": diagnosis["before"]["rms_error_percent_span"],
               "after_rms_percent": (diagnosis["after"] or {}).get("rms_error_percent_span"),
               "method_gain": method_gain(diagnosis),
               "seconds": {"base": arms["base"]["seconds"] if "base" in arms else None,
                           "method": record["seconds"]}}
        oracle = arms.get("oracle")
        if oracle is not None:
            limits = [detect[n] for n in names]
            row["oracle"] = {"gain": oracle["gain"], "apriori_gain": oracle["apriori"]["gain"],
                             "refit_gain": (oracle.get("refit") or {}).get("gain"),
                             "base_rms_percent": oracle["base_rms_percent"], "seconds": oracle["seconds"]}
            # a pair: detectable when its gain exceeds the larger of its extensions' null thresholds
            row["detectable"] = (stats.detectable(oracle["gain"], max(limits, key=lambda t: t["threshold"] or 0))
                                 if limits and all(t["threshold"] is not None for t in limits) else None)
        rows.append(row)
    return rows


def method_gain(diagnosis: dict) -> float:
    """The held-out gain the method delivers, 1 - RMS_after / RMS_before over the span (the same
    statistic as the oracle's gain): 0 when it names nothing (its answer is then the base)."""
    before, after = diagnosis["before"]["rms_error_percent_span"], (diagnosis["after"] or {}).get("rms_error_percent_span")
    return 0.0 if after is None else 1.0 - after / before


def named_and_improves(row: dict, *, recovery: float = RECOVERY) -> bool:
    """The right name, and at least ``recovery`` of the oracle's held-out gain delivered: fails when the
    method misnames, names nothing, or names right but its refit takes up little of what the truth
    explains (acceptance alone only needs the extension's reduction threshold, not the oracle's gain)."""
    oracle = (row.get("oracle") or {}).get("gain")
    return bool(row["correct"] and oracle is not None and oracle > 0 and row["method_gain"] >= recovery * oracle)


def size_at_powers(cells: list, unit: str, *, counts) -> dict:
    """{unit, power_50, power_90, ...}: the sizes at which the power curve over ``cells`` (one a size;
    ``counts(cell)`` -> (k, n)) reaches 50 % and 90 %, with the effect on the GRF there (stats.size_at_power)."""
    sizes = [c["size"] for c in cells]
    k, n = zip(*(counts(c) for c in cells))
    entry = {"unit": unit, "sizes_tested": sizes, "cases": int(sum(n))}
    for p in (50, 90):
        found = stats.size_at_power(sizes, k, n, p / 100)
        entry[f"power_{p}"] = found["size"] if found["bound"] == "interpolated" else None
        entry[f"power_{p}_bound"] = found["bound"]
        if found["bound"] == "at_most_smallest":
            entry[f"power_{p}_at_most"] = found["size"]
        for key in ("peak_change_bw", "rms_change_bw"):
            ys = [c[key] for c in cells]
            entry[f"power_{p}_{key}"] = (stats.interpolate_log(found["size"], sizes, ys)
                                         if found["size"] is not None and None not in ys else None)
    return entry


def _mean(values) -> float | None:
    return float(np.mean(values)) if values else None


def _rate(rows, test) -> dict:
    return stats.rate(sum(bool(test(r)) for r in rows), len(rows))


def summary(rows: list) -> dict:
    """The fixed measures over one seed range's rows (per library entry swept in them)."""
    from model.library import ENTRIES

    sweep = [r for r in rows if r["kind"] == "sweep"]
    in_library = [r for r in rows if r["kind"] in ("sweep", "pair")]
    ool = [r for r in rows if r["kind"] == "out_of_library"]
    nulls = {"model": [r for r in rows if r["kind"] == "null"],
             "generator": [r for r in rows if r["kind"] == "generator_null"]}
    every_null = nulls["model"] + nulls["generator"]
    power, mds, oracle_mds = {}, {}, {}
    for name in ENTRIES:
        mine = [r for r in sweep if r["sweep"]["extension"] == name]
        if not mine:
            continue
        unit = mine[0]["sweep"]["unit"]
        cells = []
        for size in sorted({r["sweep"]["size"] for r in mine}):
            at = [r for r in mine if r["sweep"]["size"] == size]
            effects = [r["effect"] for r in at if r.get("effect")]
            cells.append({"size": size, "unit": unit, **_rate(at, lambda r: r["detected"]),
                          "identified": sum(r["correct"] for r in at),
                          "oracle_detectable": sum(bool(r.get("detectable")) for r in at),
                          "oracle_run": sum(r.get("detectable") is not None for r in at),
                          "oracle": _rate([r for r in at if r.get("detectable") is not None],
                                          lambda r: r["detectable"]),
                          "oracle_gain_mean": _mean([r["oracle"]["gain"] for r in at if r.get("oracle")]),
                          "method_gain_mean": _mean([r["method_gain"] for r in at]),
                          "peak_change_bw": float(np.mean([abs(e["peak_change_bw"]) for e in effects])) if effects else None,
                          "rms_change_bw": float(np.mean([e["rms_change_bw"] for e in effects])) if effects else None})
        power[name] = cells
        mds[name] = size_at_powers(cells, unit, counts=lambda c: (c["k"], c["n"]))
        judged = [c for c in cells if c["oracle"]["n"]]
        if judged:
            oracle_mds[name] = size_at_powers(judged, unit, counts=lambda c: (c["oracle"]["k"], c["oracle"]["n"]))
    detectable = [r for r in sweep if r.get("detectable")]
    of = lambda rows, n: [r for r in rows if r["sweep"]["extension"] == n]          # noqa: E731
    identification = stats.balanced_accuracy({n: (sum(r["correct"] for r in of(detectable, n)),
                                                  len(of(detectable, n))) for n in ENTRIES})
    improves = stats.balanced_accuracy({n: (sum(named_and_improves(r) for r in of(detectable, n)),
                                            len(of(detectable, n))) for n in ENTRIES})
    by_extension = {}
    for name in ENTRIES:
        mine, seen = of(sweep, name), of(detectable, name)
        if not mine:
            continue
        judged = [r for r in mine if r.get("detectable") is not None]
        by_extension[name] = {
            "cases": len(mine),
            "oracle_detectable": _rate(judged, lambda r: r["detectable"]),
            "detected": _rate(mine, lambda r: r["detected"]),
            "named_right": _rate(mine, lambda r: r["correct"]),
            "detected_among_detectable": _rate(seen, lambda r: r["detected"]),
            "named_right_among_detectable": _rate(seen, lambda r: r["correct"]),
            "named_and_improves_among_detectable": _rate(seen, named_and_improves),
            "detected_among_not_detectable": _rate([r for r in judged if not r["detectable"]],
                                                   lambda r: r["detected"]),
            "median_gain_share_among_detectable": (float(np.median([r["method_gain"] / r["oracle"]["gain"]
                                                                    for r in seen])) if seen else None)}
    with_effect = in_library + ool
    misnamed = _rate(with_effect, lambda r: r["verdict"] == "extension_found" and r["predicted"] != r["truth"])
    fp = _rate(every_null, lambda r: r["verdict"] != "nothing_missing")
    by_kind = {}
    for kind, group in nulls.items():
        g = _rate(group, lambda r: r["verdict"] != "nothing_missing")
        by_kind[kind] = {"null_false_positive_rate": g["rate"], "null_false_positive_upper95": g["upper95"],
                         "n_scored_nulls": g["n"], "false_positives": g["k"]}
    unexplained = _rate(ool, lambda r: r["verdict"] == "unexplained")
    top1 = _rate(in_library, lambda r: r["correct"])
    pooled = {"top1": _rate(in_library, lambda r: r["pooled_predicted"] == r["truth"]),
              "false_positive": _rate(every_null, lambda r: r["pooled_predicted"] != "nothing_missing")}
    return {
        "identification_accuracy_detectable": identification["rate"],
        "named_and_improves_detectable": improves["rate"],
        "by_extension": by_extension,
        "detection_power": power,
        "minimum_detectable_size": mds,
        "oracle_minimum_detectable_size": oracle_mds,
        "null_false_positive_rate": fp["rate"],
        "null_false_positive_upper95": fp["upper95"],
        "n_scored_nulls": fp["n"],
        "by_null_kind": by_kind,
        "out_of_library_unexplained_rate": unexplained["rate"],
        "misnamed_rate": misnamed["rate"],
        "top1_accuracy": top1["rate"],
        "counts": {"sweep": len(sweep), "pairs": len(in_library) - len(sweep), "out_of_library": len(ool),
                   "model_nulls": len(nulls["model"]), "generator_nulls": len(nulls["generator"]),
                   "detectable_sweep": len(detectable),
                   "oracle_run_sweep": sum(r.get("detectable") is not None for r in sweep)},
        "intervals": {"identification_by_extension": identification["by_group"],
                      "named_and_improves_by_extension": improves["by_group"], "misnamed": misnamed,
                      "null_false_positive": fp, "out_of_library_unexplained": unexplained, "top1": top1},
        "pooled_threshold_rule": pooled,
        "out_of_library": [{"name": r["name"], "truth": r["truth"], "verdict": r["predicted"],
                            "oracle_gain": (r.get("oracle") or {}).get("gain"), "effect": r.get("effect")} for r in ool],
        "pairs": [{"name": r["name"], "truth": r["truth"], "verdict": r["predicted"], "detectable": r.get("detectable"),
                   "oracle_gain": (r.get("oracle") or {}).get("gain")} for r in in_library if r["kind"] == "pair"],
    }


def check_calibration_seeds(seeds, ranges: dict, *, where: str) -> None:
    """The rule of suite.yaml: thresholds come from the calibration range's seeds only. ``seeds``:
    "first-last" (calibration.yaml's provenance) or [first, last]; refuses any seed outside
    [calibration.seeds_from, the next range's seeds_from)."""
    first, last = (int(v) for v in (seeds.split("-") if isinstance(seeds, str) else seeds))
    start = int(ranges["calibration"]["seeds_from"])
    end = min(int(r["seeds_from"]) for name, r in ranges.items() if int(r["seeds_from"]) > start)
    if not start <= first <= last < end:
        raise SystemExit(f"{where}: seeds: expected calibration seeds only ({start}-{end - 1}, suite.yaml ranges), "
                         f"got {first}-{last}")


def score(folder) -> dict:
    from benchmarks.diagnosis.suite import load
    from pipeline.adapters.diagnosis import thresholds as read_thresholds

    suite = load()
    thresholds = read_thresholds(HOME)
    from pipeline.adapters import files
    document = files.read_yaml(HOME)
    check_calibration_seeds(document["provenance"]["seeds"], suite["ranges"],
                            where=f"{HOME.relative_to(ROOT)}: provenance")
    for name, section in (document.get("landings") or {}).items():
        check_calibration_seeds(section["provenance"]["seeds"], suite["ranges"],
                                where=f"{HOME.relative_to(ROOT)}: landings.{name}.provenance")
    records = load_records(folder)
    detect = oracle_thresholds(records)
    rows = case_rows(records, thresholds=thresholds, detect=detect)
    seeds = {name: arms[next(iter(arms))]["spec"]["seed"] for name, arms in records.items()}
    out = summary([r for r in rows if r["range"] == "development"])
    out["design_commit"] = suite["design_commit"]
    out["final"] = summary([r for r in rows if r["range"] == "final"])
    for part, which in ((out, "development"), (out["final"], "final")):
        mine = [seeds[r["name"]] for r in rows if r["range"] == which]
        part["seeds"] = [min(mine), max(mine)] if mine else None
    cal = sorted(seeds[n] for n, arms in records.items()
                 if n.startswith("cal-") and any(a.startswith("oracle-") for a in arms))
    if cal:
        check_calibration_seeds([cal[0], cal[-1]], suite["ranges"], where=f"{folder}: the oracle's null records")
    out["oracle_null_thresholds"] = detect
    out["oracle_null_seeds"] = [cal[0], cal[-1]] if cal else None
    out["thresholds"] = thresholds
    out["threshold_seeds"] = document["provenance"]["seeds"]
    jobs = [a["seconds"] for arms in records.values() for a in arms.values()]
    out["seconds_per_job"] = {"mean": float(np.mean(jobs)), "max": float(np.max(jobs)), "jobs": len(jobs)} if jobs else {}
    out["machine"] = f"{platform.machine()}, {platform.python_version()}"
    out["code"] = next((r.get("code") for arms in records.values() for r in arms.values()), None)
    run = Path(folder) / "run.json"
    out["run"] = json.loads(run.read_text()) if run.exists() else None
    out["cases"] = rows
    return out


def _pct(v) -> str:
    return "n/a" if v is None else f"{100 * v:.0f} %"


def _interval(r: dict) -> str:
    if not r or not r.get("n"):
        return "n/a (no cases)"
    lo, hi = r["interval95"]
    return f"{_pct(r['rate'])} ({r['k']} of {r['n']}; 95 % CI {_pct(lo)}-{_pct(hi)})"


def _size(v, unit) -> str:
    if v is None:
        return "-"
    if unit == "s":
        return f"{1000 * v:.3g} ms"
    if unit == "1":
        return f"{v:.3g}"
    return f"{v:.3g} {unit.replace('^2', '²')}"


def _mds_cell(entry: dict, p: int) -> str:
    bound = entry[f"power_{p}_bound"]
    unit = entry["unit"]
    if bound == "beyond_largest":
        return f"> {_size(max(entry['sizes_tested']), unit)} (not reached)"
    if bound == "at_most_smallest":
        return f"<= {_size(entry[f'power_{p}_at_most'], unit)} (smallest tested)"
    peak, rms = entry[f"power_{p}_peak_change_bw"], entry[f"power_{p}_rms_change_bw"]
    effect = f"; peak {peak:.3g} BW, RMS {rms:.3g} BW" if peak is not None and rms is not None else ""
    return f"{_size(entry[f'power_{p}'], unit)}{effect}"


def range_markdown(r: dict, title: str) -> list:
    i = r["intervals"]
    c = r["counts"]
    fp = i["null_false_positive"]
    lines = [f"### {title}", ""]
    if not r.get("seeds"):
        return lines + ["Not run.", ""]
    lines += [f"Seeds {r['seeds'][0]}-{r['seeds'][1]} (not every seed in between: suite.yaml, suite.py); "
              f"{c['sweep']} sweep cases ({c['oracle_run_sweep']} with the oracle arm, {c['detectable_sweep']} "
              f"detectable), {c['pairs']} with two effects, {c['out_of_library']} out of the library, "
              f"{c['model_nulls']} model-level and {c['generator_nulls']} generator-made nulls.", "",
              "| measure | value |", "|---|---|",
              f"| identification accuracy among detectable cases, extensions weighted equally | "
              f"{_pct(r['identification_accuracy_detectable'])} (over "
              f"{len(i['identification_by_extension'])} extensions with a detectable case) |",
              f"| named right and at least {100 * RECOVERY:.0f} % of the oracle's held-out gain delivered, among detectable "
              f"cases, extensions weighted equally | {_pct(r['named_and_improves_detectable'])} |",
              f"| misnamed: a wrong library name, truth in the library or out of it | {_interval(i['misnamed'])} |",
              f"| null false-positive rate (one-sided 95 % upper bound) | {_interval(fp)}; upper bound "
              f"{_pct(fp.get('upper95'))} |"]
    for kind, g in r["by_null_kind"].items():
        if g["n_scored_nulls"]:
            lines.append(f"| ... {kind}-made nulls | {g['false_positives']} of {g['n_scored_nulls']}; upper bound "
                         f"{_pct(g['null_false_positive_upper95'])} |")
        else:
            lines.append(f"| ... {kind}-made nulls | not built yet (n = 0) |")
    lines += [f"| out-of-library read `unexplained` | {_interval(i['out_of_library_unexplained'])} |",
              f"| top-1 over every in-library case, detectable or not (comparison only) | {_interval(i['top1'])} |",
              f"| the pooled reduction threshold instead (comparison): top-1; false positives | "
              f"{_interval(r['pooled_threshold_rule']['top1'])}; {_interval(r['pooled_threshold_rule']['false_positive'])} |",
              ""]
    if r["by_extension"]:
        lines += ["Per extension (sweep cases; k of n, 95 % Clopper-Pearson interval). *Detectable*: the oracle "
                  "(the truth handed over) lowers the held-out error beyond the same search on 95 % of the "
                  "calibration nulls; *detected*: the method's verdict is not `nothing_missing`; *named*: the "
                  "verdict names the truth; *named and improves*: named, and the method's held-out gain at least "
                  f"{100 * RECOVERY:.0f} % of the oracle's.", "",
                  "| extension | cases | detectable (oracle) | detected | named right | named among detectable | "
                  "named and improves among detectable | detected among not detectable | median method/oracle gain "
                  "among detectable |", "|---|---|---|---|---|---|---|---|---|"]
        for name, e in r["by_extension"].items():
            share = e["median_gain_share_among_detectable"]
            lines.append(f"| {name} | {e['cases']} | {_interval(e['oracle_detectable'])} | {_interval(e['detected'])} | "
                         f"{_interval(e['named_right'])} | {_interval(e['named_right_among_detectable'])} | "
                         f"{_interval(e['named_and_improves_among_detectable'])} | "
                         f"{_interval(e['detected_among_not_detectable'])} | "
                         f"{'-' if share is None else format(share, '.2f')} |")
        lines.append("")
    lines += ["Detection power (verdict not `nothing_missing`) by size; the oracle column: cases whose truth, "
              "handed over, lowers the held-out error beyond the nulls' 95 % (detectable); the effect on the "
              "noise-free GRF of the first landing (|change of the peak|, RMS of the change over 0-200 ms, mean "
              "over the seeds).", "",
              "| extension | size | detected | named right | oracle: detectable | oracle gain (mean) | method gain (mean) "
              "| peak change [BW] | RMS change [BW] |",
              "|---|---|---|---|---|---|---|---|---|"]
    for name, cells in r["detection_power"].items():
        for cell in cells:
            lines.append(f"| {name} | {_size(cell['size'], cell['unit'])} | {cell['k']} of {cell['n']} | "
                         f"{cell['identified']} of {cell['n']} | {cell['oracle_detectable']} of {cell['oracle_run']} | "
                         f"{_pct(cell['oracle_gain_mean'])} | {_pct(cell['method_gain_mean'])} | "
                         f"{'-' if cell['peak_change_bw'] is None else format(cell['peak_change_bw'], '.3g')} | "
                         f"{'-' if cell['rms_change_bw'] is None else format(cell['rms_change_bw'], '.3g')} |")
    lines += ["", "Minimum detectable size (the monotone power curve interpolated in log size; never extrapolated "
              "beyond the sizes tested), by the method (its verdict not `nothing_missing`) and by the oracle (the "
              "truth handed over beats the nulls: what these channels and this nuisance let anyone see):", "",
              "| extension | method: 50 % power | method: 90 % power | oracle: 50 % | oracle: 90 % | cases |",
              "|---|---|---|---|---|---|"]
    for name, entry in r["minimum_detectable_size"].items():
        o = r.get("oracle_minimum_detectable_size", {}).get(name)
        lines.append(f"| {name} | {_mds_cell(entry, 50)} | {_mds_cell(entry, 90)} | "
                     f"{_mds_cell(o, 50) if o else '-'} | {_mds_cell(o, 90) if o else '-'} | {entry['cases']} |")
    if r["out_of_library"]:
        lines += ["", "Out of the library (oracle gain: the rider itself fitted from the a-priori model):", "",
                  "| case | verdict | oracle gain | peak change [BW] | RMS change [BW] |", "|---|---|---|---|---|"]
        for o in r["out_of_library"]:
            e = o["effect"] or {}
            lines.append(f"| {o['name']} | {o['verdict']} | {_pct(o['oracle_gain'])} | "
                         f"{e.get('peak_change_bw', float('nan')):.3g} | {e.get('rms_change_bw', float('nan')):.3g} |")
    if r["pairs"]:
        lines += ["", "Two effects at once:", "", "| case | truth | verdict | detectable | oracle gain |",
                  "|---|---|---|---|---|"]
        lines += [f"| {p['name']} | {p['truth']} | {p['verdict']} | {p['detectable']} | {_pct(p['oracle_gain'])} |"
                  for p in r["pairs"]]
    return lines + [""]


def markdown(result: dict, *, preamble: str = "") -> str:
    r = result
    t = r["thresholds"]
    lines = ["# Diagnosis benchmark: what today's diagnosis can see, and how often it names it", "",
             "Generated by `python -m benchmarks.diagnosis.score` from the records of the benchmark's workflow "
             "(`benchmarks/diagnosis/Snakefile`, one job per case and arm; `python -m benchmarks.diagnosis`). "
             "Cases: `benchmarks/diagnosis/cases.py` (the nuisance: its docstring), `suite.yaml`. Method thresholds "
             f"from the calibration nulls only (`pipeline/diagnosis/calibration.yaml`, seeds "
             f"{r.get('threshold_seeds', '?')}), none from the scored ranges. Oracle null distribution: the calibration nulls "
             + (f"(seeds {r['oracle_null_seeds'][0]}-{r['oracle_null_seeds'][1]})" if r["oracle_null_seeds"] else "(none run)")
             + f". Design commit (the method measured): `{r['design_commit']}`. Code fingerprint of the records: "
             f"`{r['code']}`.", ""]
    run = r.get("run")
    if run:
        what = (f"**The `{run['subset']}` subset** of suite.yaml (`subsets.{run['subset']}`), not the full suite"
                if run.get("subset") else "**The full suite**")
        lines += [f"{what}; seed ranges: {', '.join(run['ranges'])}. Command: `{run['command']}`"
                  + (f" ({run['cores']} core{'s' if run['cores'] != 1 else ''})" if run.get("cores") else "")
                  + f"; the workflow took {run['workflow_seconds'] / 60:.1f} min"
                  + (f", ended with status {run['status']} (a partial run)" if run.get("status") else "") + ".", ""]
    if preamble:
        lines += [preamble.strip(), ""]
    lines += ["## Measures", ""]
    lines += range_markdown(r, "Development seeds")
    lines += range_markdown(r["final"], "Final seeds")
    lines += ["## Detectability thresholds (the oracle's null distribution)", "",
              "Per extension: the same oracle search (the extension at its library defaults, (a) fitted from the "
              "a-priori model, (b) refitted from the fitted base; the larger gain) on calibration nulls; the "
              "threshold is the distribution-free 95 % order statistic (with fewer than 19 nulls the largest "
              "value, which a new null exceeds with probability 1/(n+1)).", "",
              "| extension | nulls | threshold (held-out gain) | exceeded by a new null with probability | null gains |",
              "|---|---|---|---|---|"]
    for name, d in r["oracle_null_thresholds"].items():
        gains = ", ".join(f"{g:.3f}" for g in d["null_gains"])
        lines.append(f"| {name} | {d['n']} | {'-' if d['threshold'] is None else format(d['threshold'], '.3f')} | "
                     f"{'-' if d['exceedance'] is None else format(d['exceedance'], '.3f')} | {gains or '-'} |")
    lines += [""]
    for where, section in [("heel-first landings", t)] + [(f"{name} landings", sec)
                                                            for name, sec in (t.get("landings") or {}).items()]:
        lines += [f"Method thresholds (calibration.yaml, {where}): held-out reduction > "
                  + ", ".join(f"{k} {v:.3f}" for k, v in (section.get("reduction_thresholds") or {}).items())
                  + f"; pooled {section['reduction_threshold']:.3f} (comparison); structure <= "
                  f"{section['structure_threshold_percent']:.2f} % of peak.", ""]
    s = r.get("seconds_per_job") or {}
    if s:
        lines += [f"Time per job (one process, nice 10, on the shared 2-core machine): mean {s['mean']:.0f} s, max "
                  f"{s['max']:.0f} s over {s['jobs']} jobs ({r['machine']}).", ""]
    lines += ["## Cases", "",
              "| case | truth | size | verdict | oracle gain (a-priori / refit) | detectable | probe rank | "
              "held-out RMS before -> after [% peak] |", "|---|---|---|---|---|---|---|---|"]
    for c in r["cases"]:
        o = c.get("oracle")
        gain = "-" if not o else f"{_pct(o['gain'])} ({_pct(o['apriori_gain'])} / {_pct(o['refit_gain'])})"
        size = "-" if not c["sweep"] else _size(c["sweep"]["size"], c["sweep"]["unit"])
        after = "-" if c["after_rms_percent"] is None else f"{c['after_rms_percent']:.2f}"
        lines.append(f"| {c['name']} | {c['truth']} | {size} | {c['predicted']}{'' if c['correct'] else ' (wrong)'} | "
                     f"{gain} | {c.get('detectable', '-')} | {c['probe_rank_of_truth'] or '-'} | "
                     f"{c['before_rms_percent']:.2f} -> {after} |")
    return "\n".join(lines) + "\n"


def power_figure(result: dict, path) -> None:
    """Detection power against size per extension, development and final seeds, with 95 % intervals."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import matplotlib.ticker

    names = sorted(set(result["detection_power"]) | set(result["final"]["detection_power"]))
    columns = max(1, min(4, len(names)))
    rows = max(1, -(-len(names) // columns))
    fig, axes = plt.subplots(rows, columns, figsize=(max(3.6 * columns, 5.0), 3.0 * rows + 0.4), squeeze=False)
    for ax in axes.flat[len(names):]:
        ax.set_visible(False)
    for ax, name in zip(axes.flat, names):
        for part, label, marker in ((result, "development", "o"), (result["final"], "final", "s")):
            cells = part["detection_power"].get(name)
            if not cells:
                continue
            scale = 1000.0 if cells[0]["unit"] == "s" else 1.0
            x = np.array([c["size"] for c in cells]) * scale
            y = np.array([c["rate"] for c in cells]) * 100
            lo = y - np.array([c["interval95"][0] for c in cells]) * 100
            hi = np.array([c["interval95"][1] for c in cells]) * 100 - y
            ax.errorbar(x, y, yerr=[lo, hi], marker=marker, capsize=3, label=f"detected ({label})")
            ident = np.array([c["identified"] / c["n"] for c in cells]) * 100
            ax.plot(x, ident, marker=marker, linestyle=":", label=f"named right ({label})")
            judged = [(xi, c["oracle"]["rate"] * 100) for xi, c in zip(x, cells) if c["oracle"]["n"]]
            if judged:
                ax.plot(*zip(*judged), marker=marker, linestyle="--", color="0.4", label=f"detectable, oracle ({label})")
        unit = (result["detection_power"].get(name) or result["final"]["detection_power"][name])[0]["unit"]
        shown = {"s": "ms", "1": "dimensionless", "N/m^2": "N/m²"}.get(unit, unit)
        ax.set_xscale("log")
        # the tested sizes as the ticks: log axes' minor labels overlap over a decade or less
        sizes = sorted({line_x for line in ax.get_lines() for line_x in line.get_xdata()})
        ax.set_xticks(sizes, [f"{v:g}" for v in sizes])
        ax.xaxis.set_minor_formatter(matplotlib.ticker.NullFormatter())
        ax.set_ylim(-5, 105)
        ax.set_title(name, fontsize=9)
        ax.set_xlabel(f"size [{shown}]", fontsize=8)
        ax.set_ylabel("share of cases [%]", fontsize=8)
        ax.tick_params(labelsize=7)
        ax.grid(alpha=0.3)
    handles, labels = axes.flat[0].get_legend_handles_labels()
    fig.legend(handles, labels, fontsize=7, loc="lower center", ncol=3)  # below the panels, covering none
    fig.suptitle("Diagnosis benchmark: detection power against effect size\n(95 % Clopper-Pearson intervals; "
                 "dashed: detectable with the truth handed over)", fontsize=8)
    fig.tight_layout(rect=(0, 0.09, 1, 1))
    fig.savefig(path, dpi=110, metadata={"Software": None})
    plt.close(fig)


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("folder", help="the workflow's out folder (cases/<case>/<arm>.json)")
    parser.add_argument("--results", default=str(HERE), help="where results.json, results.md and power.png go")
    parser.add_argument("--preamble", help="a markdown file put at the top of results.md (what ran, why)")
    args = parser.parse_args(argv)
    from pipeline.adapters import files

    result = score(args.folder)
    out = Path(args.results)
    preamble = Path(args.preamble).read_text() if args.preamble else ""
    files.write_json(out / "results.json", result)
    (out / "results.md").write_text(markdown(result, preamble=preamble))
    power_figure(result, out / "power.png")
    print(f"{out / 'results.md'}: {len(result['cases'])} scored cases")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
