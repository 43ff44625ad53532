"""The reference environment (constraints.txt) and comparisons that hold outside it.

Committed outputs are made in the reference environment. There a regeneration gives the same
bytes. Elsewhere (other numpy, scipy, BLAS or CPU) floating-point round-off may move the last
digits, so the same outputs are compared by value with stated tolerances instead.
"""
from __future__ import annotations

import math
import re
from importlib import metadata
from pathlib import Path

import numpy as np

CONSTRAINTS = Path(__file__).resolve().parents[2] / "constraints.txt"


def version_mismatches() -> list[str]:
    """'name: pinned X, installed Y' for every pin in constraints.txt this environment breaks."""
    out = []
    for line in CONSTRAINTS.read_text().splitlines():
        line = line.split("#", 1)[0].strip()
        if "==" not in line:
            continue
        name, pinned = (part.strip() for part in line.split("==", 1))
        try:
            installed = metadata.version(name)
        except metadata.PackageNotFoundError:
            installed = "not installed"
        if installed != pinned:
            out.append(f"{name}: pinned {pinned}, installed {installed}")
    return out


def in_reference_environment() -> bool:
    return not version_mismatches()


_NUMBER = re.compile(r"^[+-]?(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?$")


def same_tree(a, b, *, rel: float, path: str = "") -> list[str]:
    """Where two parsed YAML/JSON trees differ: structure and strings exactly, numbers to ``rel``."""
    if isinstance(a, dict) and isinstance(b, dict):
        if set(a) != set(b):
            return [f"{path}: keys {sorted(set(a) ^ set(b))} in one only"]
        return [d for k in a for d in same_tree(a[k], b[k], rel=rel, path=f"{path}.{k}")]
    if isinstance(a, list) and isinstance(b, list):
        if len(a) != len(b):
            return [f"{path}: {len(a)} against {len(b)} items"]
        return [d for i, (x, y) in enumerate(zip(a, b)) for d in same_tree(x, y, rel=rel, path=f"{path}[{i}]")]
    numbers = (int, float)
    if isinstance(a, numbers) and isinstance(b, numbers) and not isinstance(a, bool) and not isinstance(b, bool):
        return [] if math.isclose(a, b, rel_tol=rel, abs_tol=0.0) else [f"{path}: {a} against {b}"]
    return [] if a == b else [f"{path}: {a!r} against {b!r}"]


def same_text_table(a: str, b: str, *, last_digits: int = 1) -> list[str]:
    """Where two tab-separated text files differ: words exactly, a number by at most ``last_digits``
    units of its last printed decimal (round-off can tip a value across a rounding boundary)."""
    la, lb = a.splitlines(), b.splitlines()
    if len(la) != len(lb):
        return [f"{len(la)} against {len(lb)} lines"]
    out = []
    for n, (x, y) in enumerate(zip(la, lb), 1):
        wx, wy = x.split("\t"), y.split("\t")
        if len(wx) != len(wy):
            out.append(f"line {n}: {len(wx)} against {len(wy)} fields")
            continue
        for u, v in zip(wx, wy):
            if u == v:
                continue
            if not (_NUMBER.match(u) and _NUMBER.match(v)):
                out.append(f"line {n}: {u!r} against {v!r}")
                continue
            decimals = len(u.split(".")[1]) if "." in u and "e" not in u.lower() else 0
            unit = 10.0 ** -decimals if decimals else abs(float(u)) * 1e-12
            if abs(float(u) - float(v)) > last_digits * unit * (1 + 1e-9):
                out.append(f"line {n}: {u} against {v}")
    return out


def same_c3d(a: Path, b: Path) -> list[str]:
    """Where two C3D files differ in their data: markers (float storage, mm) to float32's resolution,
    analog channels by at most one ADC count (ANALOG:SCALE), labels exactly."""
    import ezc3d
    ca, cb = ezc3d.c3d(str(a)), ezc3d.c3d(str(b))
    out = []
    for group in ("POINT", "ANALOG"):
        la, lb = ca["parameters"][group]["LABELS"]["value"], cb["parameters"][group]["LABELS"]["value"]
        if list(la) != list(lb):
            out.append(f"{group}:LABELS {la} against {lb}")
    pa, pb = ca["data"]["points"][:3], cb["data"]["points"][:3]
    if pa.shape != pb.shape or not np.allclose(pa, pb, rtol=1e-6, atol=1e-3, equal_nan=True):
        out.append("markers differ beyond float32 resolution (1e-6 relative, 1e-3 mm)")
    aa, ab = ca["data"]["analogs"][0], cb["data"]["analogs"][0]
    count = np.abs(np.asarray(ca["parameters"]["ANALOG"]["SCALE"]["value"], float))[:, None]
    if aa.shape != ab.shape or np.any(np.abs(aa - ab) > 1.0001 * np.maximum(count, 1e-12)):
        out.append("analog channels differ by more than one ADC count")
    return out
