"""Helpers shared by the readers: file bytes, units, time-column checks.

Everything here either touches a file (``file_bytes``, ``file_text``) or is a
pure check that raises :class:`InputError` with ``file=None`` so the calling
reader can re-attribute it with ``.with_file(path)``.
"""
from __future__ import annotations

import hashlib
import math
import os
import stat
from collections import Counter
from pathlib import Path

import numpy as np

from pipeline.errors import InputError

# Length units seen in C3D POINT:UNITS, TRC Units, Vicon/QTM headers -> metres.
# "mete" is "meters" cut to C3D's 4-character strings (seen in public C3D samples).
LENGTH_TO_M = {"mm": 1e-3, "cm": 1e-2, "m": 1.0, "millimeters": 1e-3, "millimetres": 1e-3,
               "meters": 1.0, "metres": 1.0, "meter": 1.0, "metre": 1.0, "mete": 1.0}
# Force units (C3D ANALOG:UNITS, Vicon units row) -> N. "nt" is the AMTI/c3d.org
# sample files' spelling; "Newtons" a Vicon one.
FORCE_TO_N = {"n": 1.0, "nt": 1.0, "newton": 1.0, "newtons": 1.0, "kn": 1e3}
# Moment units (Vicon units row "N.mm", C3D ANALOG:UNITS "Nmm", c3d.org AMTI
# samples "ntmm", others "N-M") -> N m.
MOMENT_TO_NM = {"nmm": 1e-3, "n.mm": 1e-3, "n*mm": 1e-3, "n-mm": 1e-3, "ntmm": 1e-3,
                "ncm": 1e-2, "nm": 1.0, "n.m": 1.0, "n*m": 1.0, "n-m": 1.0, "ntm": 1.0}


def _kind(mode) -> str:
    """What a non-regular file is, in words."""
    for test, words in ((stat.S_ISDIR, "a folder"), (stat.S_ISFIFO, "a named pipe (FIFO)"),
                        (stat.S_ISCHR, "a character device"), (stat.S_ISBLK, "a block device"),
                        (stat.S_ISSOCK, "a socket")):
        if test(mode):
            return words
    return "not a regular file"


def file_bytes(path) -> bytes:
    """All bytes of ``path``; a missing, empty or non-regular file (a folder, a
    pipe or a device, which are never read: a pipe would wait, /dev/zero never
    ends) is an input error that says which."""
    path = Path(path)
    try:
        mode = path.stat().st_mode
    except FileNotFoundError:
        got = f"a link to {os.readlink(path)}, which does not exist" if path.is_symlink() else "no such file"
        raise InputError(path, "file", "an existing file", got) from None
    except OSError as error:
        raise InputError(path, "file", "a readable file", error.strerror) from None
    if not stat.S_ISREG(mode):
        link = f", through a link to {path.resolve()}" if path.is_symlink() else ""
        raise InputError(path, "file", "a regular file of recorded data", f"{_kind(mode)}{link}")
    data = path.read_bytes()
    if len(data) == 0:
        raise InputError(path, "file", "a non-empty file", "0 bytes")
    return data


def sha256_hex(data: bytes) -> str:
    return hashlib.sha256(data).hexdigest()


def decode_text(data: bytes, path) -> str:
    """Text of a vendor export (UTF-8, optional BOM; Latin-1 as a fallback)."""
    try:
        return data.decode("utf-8-sig")
    except UnicodeDecodeError:
        return data.decode("latin-1")


def length_scale(unit: str, /, *, field: str) -> float:
    """Factor from ``unit`` to metres; unknown units are an input error."""
    key = unit.strip().lower()
    if key not in LENGTH_TO_M:
        raise InputError(None, field, "a length unit (mm, cm or m)", repr(unit))
    return LENGTH_TO_M[key]


def force_scale(unit: str, /, *, field: str) -> float:
    """Factor from a force unit (N, Nt, Newtons, kN) to N."""
    key = unit.strip().lower()
    if key not in FORCE_TO_N:
        raise InputError(None, field, "a force unit (N or kN)", repr(unit))
    return FORCE_TO_N[key]


def moment_scale(unit: str, /, *, field: str) -> float:
    """Factor from a moment unit (N.mm, Nmm, N.m, Nm) to N m."""
    key = unit.strip().lower().replace(" ", "")
    if key not in MOMENT_TO_NM:
        raise InputError(None, field, "a moment unit (N.mm or N.m)", repr(unit))
    return MOMENT_TO_NM[key]


def check_last_row(data: bytes, n_fields: int, expected_fields: int, /, *, row: int) -> None:
    """A file cut inside its last row: no line end after it and fewer fields than
    a full row. (A complete file ends with a line end, as every real export here
    does; a short row *with* one is a writer omitting trailing gaps.)"""
    if n_fields < expected_fields and not data.rstrip(b" \t").endswith((b"\n", b"\r")):
        raise InputError(None, f"row {row}", f"{expected_fields} fields, then a line end",
                         f"{n_fields} fields and the end of the file (truncated inside its last row)")


def parse_float(text: str) -> float:
    """A numeric field; empty, NaN and NULL become NaN."""
    text = text.strip()
    if text == "" or text.lower() in ("nan", "null", "-nan"):
        return math.nan
    return float(text)


def decimals_of(texts) -> int:
    """Most digits after the decimal point among the strings (printed precision)."""
    best = 0
    for t in texts:
        t = t.strip().lower()
        if "e" in t:
            return 12            # scientific notation: treat as exact
        if "." in t:
            best = max(best, len(t) - t.index(".") - 1)
    return best


def uniform_time(time_s, /, *, declared_rate_hz=None, resolution_s=0.0,
                 field="time", rate_field="rate") -> np.ndarray:
    """Check a time column and return the exact uniform grid it stands for.

    time_s: (n,) [s] as printed in the file; resolution_s [s] is the printing
    step (0.001 for three decimals), so rounding never counts as irregular.
    The column must be strictly increasing and lie on t0 + k*dt within half
    the printing step plus 1 % of dt; when ``declared_rate_hz`` [Hz] is given,
    dt must be its inverse. Returns t0 + k*dt [s] (rounded columns such as
    400 Hz printed to 1 ms would otherwise give a wrong median rate).
    """
    t = np.asarray(time_s, dtype=float)
    if t.size == 0:
        return t
    if not np.all(np.isfinite(t)):
        raise InputError(None, field, "a finite time value in every row",
                         f"{int(np.sum(~np.isfinite(t)))} non-numeric values")
    if t.size == 1:
        return t.copy()
    steps = np.diff(t)
    if np.any(steps <= 0):
        k = int(np.argmax(steps <= 0))
        raise InputError(None, field, "strictly increasing time values",
                         f"{t[k]:g} s followed by {t[k + 1]:g} s at row {k + 2}")
    k = np.arange(t.size)
    dt_fit = float(np.polyfit(k, t, 1)[0])
    tol = 0.5 * resolution_s + 0.01 * dt_fit + 1e-9
    grid_fit = t[0] + k * dt_fit
    # Judge regularity against the fitted step, then the rate against the header.
    worst = float(np.max(np.abs(t - grid_fit)))
    if worst > tol:
        raise InputError(None, field, "a regularly sampled time column",
                         f"deviation of {worst:.6g} s from a uniform grid "
                         f"(step {dt_fit:.6g} s)")
    if declared_rate_hz is None:
        return t[0] + k * dt_fit
    if not (declared_rate_hz > 0 and math.isfinite(declared_rate_hz)):
        raise InputError(None, rate_field, "a positive sampling rate", declared_rate_hz)
    dt = 1.0 / declared_rate_hz
    grid = t[0] + k * dt
    worst = float(np.max(np.abs(t - grid)))
    if worst > tol:
        raise InputError(None, rate_field,
                         f"{1.0 / dt_fit:.6g} Hz, the rate the time column shows",
                         f"{declared_rate_hz:g} Hz declared")
    return grid


def unique_labels(labels, /):
    """Labels made unique: the 2nd, 3rd ... copy of a name gets ``#2``, ``#3``."""
    seen = Counter()
    out = []
    for label in labels:
        seen[label] += 1
        out.append(label if seen[label] == 1 else f"{label}#{seen[label]}")
    return tuple(out), sum(n - 1 for n in seen.values())


def reattribute(error: InputError, path) -> InputError:
    """The same error naming ``path`` (for errors raised by pure helpers)."""
    return error.with_file(path) if error.file == "<input>" else error
