"""Scale benchmark of the synthetic-subject generator: a suite of 50
subjects (pipeline/synthetic/specs/suite-benchmark.yaml) written to a temporary
folder, each with 2 landings (C3D), a static trial and 6 + 6 impact tests (QTM).

    .venv/bin/python benchmarks/synthetic_suite.py [--subjects N]

Prints the total and per-subject wall time (after a warm-up subject, which
also compiles or loads the model's kernels) and ends with one JSON line.
Target: 50 subjects in under 120 s on this 2-core machine.
"""
from __future__ import annotations

import argparse
import json
import tempfile
import time
from pathlib import Path

import yaml

REPO = Path(__file__).resolve().parents[1]
SUITE = REPO / "pipeline" / "synthetic" / "specs" / "suite-benchmark.yaml"


def main() -> None:
    from pipeline.synthetic.suite import write_suite

    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--subjects", type=int, default=None, help="override the suite's 50")
    args = parser.parse_args()
    suite = yaml.safe_load(SUITE.read_text())
    if args.subjects:
        suite["subjects"] = args.subjects
    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        warm = dict(suite, subjects=1, name="warm{index}")
        (tmp / "warm.yaml").write_text(yaml.safe_dump({**warm, "template": str(SUITE.with_name(suite["template"]))}))
        start = time.perf_counter()
        write_suite(tmp / "warm.yaml", out=tmp / "warm")
        warm_s = time.perf_counter() - start
        path = tmp / "suite.yaml"
        path.write_text(yaml.safe_dump({**suite, "template": str(SUITE.with_name(suite["template"]))}))
        start = time.perf_counter()
        names = write_suite(path, out=tmp / "out")
        total_s = time.perf_counter() - start
        size = sum(p.stat().st_size for p in (tmp / "out" / "raw").rglob("*") if p.is_file())
        with_effect = sum(1 for n in names if yaml.safe_load((tmp / "out" / "answers" / f"{n}.answer.yaml")
                                                              .read_text())["extensions"])
    print(f"warm-up subject (kernels loaded or compiled): {warm_s:.1f} s")
    print(f"{len(names)} subjects in {total_s:.1f} s ({total_s / len(names):.2f} s each), "
          f"{size / 1e6:.0f} MB, {with_effect} with an extension")
    print(json.dumps({"subjects": len(names), "total_s": round(total_s, 2), "per_subject_s": round(total_s / len(names), 3),
                      "warmup_s": round(warm_s, 2), "size_mb": round(size / 1e6, 1), "with_extension": with_effect}))


if __name__ == "__main__":
    main()
