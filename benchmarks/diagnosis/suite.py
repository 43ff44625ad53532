"""The benchmark's case specs from suite.yaml: one mapping per case, deterministic in its seed.

A spec is what cases.build_case reads (name, seed, extension, out_of_library, nuisance, noise_n)
plus what the scorer groups by: range (calibration | development | final), kind (null | sweep |
pair | out_of_library | generator_null: a null made by pipeline.synthetic and read back through
the workflow's adapters, generated.py), and for a sweep case its extension, size index
and size in the extension's own unit. The oracle arm runs on every case with an effect, and on the
first ``oracle_nulls`` calibration nulls (one job per null and extension: the oracle's null
distribution).

Names: ``<range>-<kind>-...`` (dev-sweep-viscera-z3-r1, fin-null-r07, dev-gnull-r01, cal-null-r12, cal-gnull-r03): none collides with a subject's name.
A subset with ``landing: forefoot`` makes every case of it land forefoot first (cases.py) and names
it ``<range>-ff-<kind>-...`` (dev-ff-null-r01), so its records never mix with the heel-first ones.
"""
from __future__ import annotations

from pathlib import Path

import yaml

HERE = Path(__file__).resolve().parent
PREFIX = {"calibration": "cal", "development": "dev", "final": "fin"}
# seeds within a range: calibration nulls from its start; the scored kinds each in their own block
BLOCK = {"sweep": 0, "pair": 5000, "out_of_library": 6000, "null": 7000, "generator_null": 8000}


def load(path=HERE / "suite.yaml") -> dict:
    return yaml.safe_load(Path(path).read_text())


def _sweep(suite: dict, extensions: dict, seeds_per_size: int, prefix: str, start: int) -> list:
    out = []
    for e_index, (name, sweep) in enumerate(suite["sweep"]["extensions"].items()):
        if name not in extensions:
            continue
        for z, size in enumerate(sweep["sizes"]):
            if size not in extensions[name]:
                continue
            for r in range(seeds_per_size):
                seed = start + BLOCK["sweep"] + 100 * e_index + 10 * z + r
                out.append({"name": f"{prefix}-sweep-{name}-z{z + 1}-r{r + 1}", "seed": seed, "kind": "sweep",
                            "extension": {name: {**sweep["fixed"], sweep["size"]: size}},
                            "sweep": {"extension": name, "size_index": z, "size": size, "parameter": sweep["size"],
                                      "unit": sweep["unit"]}, "nuisance": True})
    return out


def full_subset(suite: dict) -> dict:
    """The whole suite in the form of a subset (suite.yaml ``subsets``): heel-first landings, so the
    entries swept on them (a sweep's ``landings``, default heel)."""
    return {"extensions": {n: s["sizes"] for n, s in suite["sweep"]["extensions"].items()
                           if "heel" in s.get("landings", ["heel"])},
            "seeds_per_size": suite["sweep"]["seeds_per_size"], "model_nulls": suite["nulls"]["model"],
            "generator_nulls": suite["nulls"]["generator"],
            "calibration_nulls": suite["calibration"]["nulls"],
            "calibration_generator_nulls": suite["calibration"]["generator_nulls"],
            "oracle_nulls": suite["calibration"]["oracle_nulls"], "out_of_library": suite["out_of_library"]["kinds"],
            "pairs": len(suite["pairs"])}


def subset_of(suite: dict, name: str | None) -> dict:
    """A named subset (suite.yaml ``subsets``: quick, ...) over the full suite; None: everything. A
    subset's cases are the full suite's cases of the same names and seeds."""
    full = full_subset(suite)
    if name is None:
        return full
    if name not in suite["subsets"]:
        raise SystemExit(f"benchmarks/diagnosis/suite.yaml: subsets.{name}: expected one of "
                         f"{', '.join(suite['subsets'])}")
    return {**full, **suite["subsets"][name]}


def cases(which: str, *, subset: str | None = None, suite: dict | None = None) -> list[dict]:
    """Every case spec of range ``which`` (calibration | development | final) in ``subset``."""
    suite = suite or load()
    prefix, start = PREFIX[which], int(suite["ranges"][which]["seeds_from"])
    q = subset_of(suite, subset)
    landing = q.get("landing", "heel")
    if landing != "heel":
        prefix = f"{prefix}-ff"
    _check_candidates(suite, q["extensions"], landing, subset)
    if which == "calibration":
        n = max(q["calibration_nulls"], q["oracle_nulls"])
        out = [{"name": f"{prefix}-null-r{k + 1:02d}", "seed": start + k, "kind": "null", "nuisance": True,
                "range": which, "oracle_null": k < q["oracle_nulls"]} for k in range(n)]
        # generator-made nulls calibrate too: the thresholds must hold on recordings that went through
        # files and the workflow's adapters, not only on the model's own output
        out += [{"name": f"{prefix}-gnull-r{k + 1:02d}", "seed": start + BLOCK["generator_null"] + k,
                 "kind": "generator_null", "range": which, "oracle_null": False}
                for k in range(q["calibration_generator_nulls"])]
        return _landing(out, landing)
    out = _sweep(suite, q["extensions"], q["seeds_per_size"], prefix, start)
    for k, pair in enumerate(suite["pairs"][: q["pairs"]]):
        out.append({"name": f"{prefix}-pair-r{k + 1:02d}", "seed": start + BLOCK["pair"] + k, "kind": "pair",
                    "extension": pair, "nuisance": True})
    for kind in q["out_of_library"]:
        k = suite["out_of_library"]["kinds"].index(kind)
        out.append({"name": f"{prefix}-ool-{kind}", "seed": start + BLOCK["out_of_library"] + k,
                    "kind": "out_of_library", "out_of_library": kind, "nuisance": True})
    for k in range(q["model_nulls"]):
        out.append({"name": f"{prefix}-null-r{k + 1:02d}", "seed": start + BLOCK["null"] + k, "kind": "null",
                    "nuisance": True})
    for k in range(q["generator_nulls"]):
        out.append({"name": f"{prefix}-gnull-r{k + 1:02d}", "seed": start + BLOCK["generator_null"] + k,
                    "kind": "generator_null"})
    for spec in out:
        spec["range"] = which
    return _landing(out, landing)


def _check_candidates(suite: dict, extensions: dict, landing: str, subset: str | None) -> None:
    """A subset sweeps only entries the diagnosis tries on its landing, and only those whose sweep
    (suite.yaml ``sweep.extensions``) says it is made for that landing."""
    from model.library import candidates

    for name in extensions:
        sweep = suite["sweep"]["extensions"].get(name)
        if name not in candidates(landing) or sweep is None or landing not in sweep.get("landings", ["heel", landing]):
            raise SystemExit(f"benchmarks/diagnosis/suite.yaml: subsets.{subset}.extensions.{name}: expected an "
                             f"entry swept on {landing}-first landings, one of {list(candidates(landing))}")


def _landing(specs: list, landing: str) -> list:
    """The specs with their landing (cases.py ``landing``; heel-first specs keep their old form)."""
    if landing == "heel":
        return specs
    return [{**spec, "landing": landing} for spec in specs]


def all_cases(*, subset: str | None = None, ranges=("calibration", "development", "final")) -> dict:
    """name -> spec over ``ranges``."""
    suite = load()
    return {c["name"]: c for which in ranges for c in cases(which, subset=subset, suite=suite)}


def every_case() -> dict:
    """name -> spec of every case any run can have: the full suite's and those of the subsets with
    a landing of their own (their names are their own, suite.yaml ``landing``)."""
    suite = load()
    out = all_cases()
    for name, subset in suite["subsets"].items():
        if subset.get("landing", "heel") != "heel":
            out.update(all_cases(subset=name))
    return out


def oracle_extensions(specs) -> list:
    """The library extensions whose oracle null distribution the cases ``specs`` need: those they
    carry (a sweep's, a pair's), in the library's order."""
    from model.library import ENTRIES

    carried = {n for spec in specs for n in (spec.get("extension") or {})}
    return [e for e in ENTRIES if e in carried]


def jobs(*, subset: str | None = None, ranges=("development", "final"), recalibrate: bool = False) -> list[tuple]:
    """(case name, arm) of every job: the method arm on every case, the oracle arm on every case with
    an effect (arm "oracle") and on the oracle calibration nulls (one arm "oracle-<extension>" per
    library extension the scored cases carry: all seven in the full suite). The calibration nulls'
    method arm (what calibrate.py derives the thresholds from) only with ``recalibrate``."""
    specs = all_cases(subset=subset, ranges=("calibration",) + tuple(ranges))
    needed = oracle_extensions(specs.values())
    out = []
    for name, spec in specs.items():
        if spec["range"] != "calibration" or recalibrate:
            out.append((name, "method"))
        if spec.get("extension") or spec.get("out_of_library"):
            out.append((name, "oracle"))
        if spec.get("oracle_null"):
            out += [(name, f"oracle-{e}") for e in needed]
    return out
