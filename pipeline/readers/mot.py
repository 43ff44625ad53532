"""OpenSim .mot / .sto files: ground reaction forces or joint coordinates.

Header: free lines up to a line ``endheader``; recognised inside it are
``nRows=``/``nColumns=`` (OpenSim 4) or ``datarows N``/``datacolumns N`` (SIMM,
OpenCap force files), ``inDegrees=yes|no`` and ``range t0 t1``. Then a column
line starting with ``time`` and the numeric rows; tab, comma or runs of
spaces separate fields (trailing separators ignored).

Force columns form plates (OpenSim ExternalLoads naming: force on the body,
its point of application and the torque applied with it, all in the ground
frame, Y up). Each plate is a key, and every naming in use is read
(:data:`NAMINGS`; docs/formats.md lists them with where each comes from):

* ``<key>ground_force_v{x,y,z}``, ``<key>ground_force_p{x,y,z}``,
  ``<key>ground_torque_{x,y,z}`` with ``<key>`` empty, ``1_``, ``R_`` ... ;
* ``ground_force_<key>_v{x,y,z}``, ``ground_force_<key>_p{x,y,z}``, and the
  torque as ``ground_force_<key>_m{x,y,z}`` or ``ground_torque_<key>_{x,y,z}``
  (``ground_force1_vx`` without the underscore too; the key may hold
  underscores, as AddBiomechanics' body names ``ground_force_calcn_r_vx``);
* ``force<N>_v{x,y,z}``, ``force<N>_p{x,y,z}``, ``torque<N>_{x,y,z}``.

A plate needs its three force columns; its point and its torque are optional
(three columns or none: no point leaves the COP unknown, no torque is a zero
torque, as OpenSim applies it). ``plates=`` (from an ExternalLoads file or a
subject's ``plates:`` mapping) names the columns of each plate instead, and no
naming is guessed. Any other column goes
to ``Recording.analog``; angles become radians when ``inDegrees=yes`` except
translational coordinates (names ending in ``_tx``, ``_ty``, ``_tz``, OpenSim's
convention for translations, or containing ``trans`` as in pyomeca's
``box_transX``), which stay metres.
"""
from __future__ import annotations

import re
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from pipeline.errors import InputError
from pipeline.recording import ForcePlates, Provenance, Recording
from pipeline.readers._common import (decimals_of, decode_text, file_bytes, parse_float,
                                      reattribute, sha256_hex, uniform_time)
from pipeline.readers.plates import COP_MIN_FORCE_N, plate_from_cop

AXES = "xyz"
# Every GRF column naming in use: (pattern, what it reads). A match gives the
# plate's key, the quantity (v force, p point, m torque; torque patterns have
# none) and the axis.
NAMINGS = (
    (re.compile(r"^(?P<key>.*?)_?ground_force_(?P<q>[vpm])(?P<axis>[xyz])$", re.I),
     "<key>ground_force_v/p/m{x,y,z}: OpenSim's examples (ground_force_vx, 1_ground_force_vx), OpenCap (R_)"),
    (re.compile(r"^(?P<key>.*?)_?ground_torque_(?P<axis>[xyz])$", re.I),
     "<key>ground_torque_{x,y,z}"),
    (re.compile(r"^ground_force_?(?P<key>[a-z0-9]+(?:_[a-z0-9]+)*?)_(?P<q>[vpm])(?P<axis>[xyz])$", re.I),
     "ground_force_<key>_v/p/m{x,y,z}: OpenSim's C3D export scripts, Moco (ground_force_r_vx), "
     "AddBiomechanics (ground_force_calcn_r_vx, a key of several words), ground_force1_vx"),
    (re.compile(r"^ground_(?:torque|moment)_?(?P<key>[a-z0-9]+(?:_[a-z0-9]+)*?)_(?P<axis>[xyz])$", re.I),
     "ground_torque_<key>_{x,y,z}, ground_moment_<key>_{x,y,z}"),
    (re.compile(r"^force(?P<key>[0-9]+)_(?P<q>[vpm])(?P<axis>[xyz])$", re.I),
     "force<N>_v/p{x,y,z}: GaitDynamics"),
    (re.compile(r"^torque(?P<key>[0-9]+)_(?P<axis>[xyz])$", re.I),
     "torque<N>_{x,y,z}"),
)
# Names that look like forces: listed when they form no plate, so a user sees
# what to declare (an ExternalLoads file or a plates: mapping).
FORCE_LIKE = re.compile(r"force|torque|moment|grf|cop|^[fmt]_?[xyz][0-9]*$|^[fmt][0-9]+_?[xyz]$", re.I)
QUANTITY = {"v": "force", "p": "point", "m": "torque"}
TRANSLATION = re.compile(r"(_t[xyz]$)|trans", re.IGNORECASE)
Y_UP = 1


@dataclass(frozen=True)
class PlateColumns:
    """The columns of one plate: ``force``, ``point`` and ``torque`` are each three
    column names (x, y, z) or None (no point: COP unknown; no torque: zero).
    ``body`` is the body the load acts on when declared (ExternalLoads)."""
    name: str
    force: tuple
    point: tuple | None = None
    torque: tuple | None = None
    body: str | None = None

    @classmethod
    def from_identifiers(cls, name, *, force, point=None, torque=None, body=None):
        """OpenSim identifiers: a column name without its last letter x, y, z."""
        def three(identifier):
            return tuple(f"{identifier}{axis}" for axis in AXES) if identifier else None
        return cls(name=name, force=three(force), point=three(point), torque=three(torque), body=body)

    def describe(self) -> str:
        parts = [f"force {_braced(self.force)}",
                 f"point {_braced(self.point) if self.point else 'none (COP unknown)'}",
                 f"torque {_braced(self.torque) if self.torque else 'none (zero torque)'}"]
        return f"plate {self.name}{f' on {self.body}' if self.body else ''}: " + ", ".join(parts)


def _braced(columns) -> str:
    """``('a_vx', 'a_vy', 'a_vz')`` as ``a_v{x,y,z}``."""
    stems = {c[:-1] for c in columns}
    if len(stems) == 1 and [c[-1].lower() for c in columns] == list(AXES):
        return f"{stems.pop()}{{x,y,z}}"
    return ", ".join(columns)


def guess_plates(columns, /) -> tuple:
    """Plates from column names by :data:`NAMINGS` (first column's order), and
    the force-like columns that form none. A plate needs all three force
    columns; a point or torque with one or two of its three columns is an
    InputError naming the missing one."""
    groups, order, claimed = {}, [], {}
    for name in columns:
        for pattern, _ in NAMINGS:
            m = pattern.match(name)
            if m:
                key = m.group("key").strip("_")
                quantity = QUANTITY[m.group("q").lower()] if "q" in pattern.groupindex else "torque"
                slot = (key, quantity, m.group("axis").lower())
                if slot in claimed:
                    raise InputError(None, name, f"one column for plate {key or 'plate1'}'s {quantity} "
                                     f"{slot[2]}", f"also {claimed[slot]}")
                claimed[slot] = name
                if key not in groups:
                    groups[key] = {}
                    order.append(key)
                groups[key].setdefault(quantity, {})[slot[2]] = name
                break
    plates, loose = [], []
    for key in order:
        group = groups[key]
        if len(group.get("force", {})) < 3:
            loose += [c for found in group.values() for c in found.values()]
            continue
        parts = {}
        for quantity, found in group.items():
            if len(found) < 3:
                missing = next(a for a in AXES if a not in found)
                raise InputError(None, f"plate {key or 'plate1'}", f"all three {quantity} columns (x, y, z) or none",
                                 f"{', '.join(found.values())} without its {missing} column")
            parts[quantity] = tuple(found[a] for a in AXES)
        plates.append(PlateColumns(name=key or "plate1", force=parts["force"],
                                   point=parts.get("point"), torque=parts.get("torque")))
    used = {c for p in plates for c in _columns_of(p)}
    loose = [c for c in columns if c not in used and (c in loose or FORCE_LIKE.search(c))]
    return tuple(plates), tuple(loose)


def _columns_of(plate: PlateColumns):
    return [c for part in (plate.force, plate.point, plate.torque) if part for c in part]


def _split(line: str):
    if "\t" in line:
        fields = line.split("\t")
    elif "," in line:
        fields = line.split(",")
    else:
        fields = line.split()
    fields = [f.strip() for f in fields]
    while fields and fields[-1] == "":
        fields.pop()
    return fields


def _header(lines, path):
    info, end = {}, None
    for i, line in enumerate(lines):
        text = line.replace(",", " ").strip()
        if text.lower() == "endheader":
            end = i
            break
        m = re.match(r"^(\w+)\s*=\s*(\S+)", text) or re.match(r"^(datarows|datacolumns|range)\s+(.+)$", text, re.I)
        if m:
            info[m.group(1).lower()] = m.group(2).strip()
    if end is None:
        raise InputError(path, "endheader", "a header ending in a line 'endheader'", "none found")
    return info, end


def read_mot(path, /, *, cop_min_force_n=COP_MIN_FORCE_N, strict_length=True,
             plate_columns=None) -> Recording:
    """Read an OpenSim .mot/.sto into a Recording (forces and/or analog table).

    cop_min_force_n [N]: the COP is NaN while the vertical force is below it.
    strict_length: fewer rows than nRows/datarows is a truncated file
    (InputError); False accepts it with a note (pyomeca's test file).
    plate_columns: a sequence of :class:`PlateColumns` (an ExternalLoads file's
    declaration); None guesses the plates from the column names.
    """
    path = Path(path)
    data = file_bytes(path)
    try:
        return _parse(path, data, cop_min_force_n, strict_length, plate_columns)
    except InputError as err:
        raise reattribute(err, path) from None


def _parse(path, data, cop_min_force_n, strict_length, plate_columns):
    lines = decode_text(data, path).splitlines()
    info, end = _header(lines, path)
    body = [ln for ln in lines[end + 1:] if ln.replace(",", "").strip()]
    if not body:
        raise InputError(path, "columns", "a column line after endheader", "nothing")
    columns = _split(body[0])
    if not columns or columns[0].lower() != "time":
        raise InputError(path, "columns", "a first column named 'time'", repr(columns[:1]))
    rows = []
    for i, line in enumerate(body[1:]):
        fields = _split(line)
        if len(fields) != len(columns):
            cut = i == len(body) - 2 and not data.rstrip(b" \t").endswith((b"\n", b"\r"))
            raise InputError(path, f"row {i + 1}", f"{len(columns)} fields",
                             f"{len(fields)}{' and the end of the file (truncated inside its last row)' if cut else ''}")
        try:
            rows.append([parse_float(v) for v in fields])
        except ValueError:
            raise InputError(path, f"row {i + 1}", "numeric fields", line.strip()[:60]) from None
    notes = ["OpenSim ground frame, Y up"]
    declared_rows = info.get("nrows", info.get("datarows"))
    if declared_rows is not None and int(declared_rows) > len(rows):
        if strict_length:
            raise InputError(path, "nRows" if "nrows" in info else "datarows",
                             f"{declared_rows} data rows",
                             f"{len(rows)} (truncated file; strict_length=False accepts it)")
        notes.append(f"header promises {declared_rows} rows, {len(rows)} present (accepted)")
    declared_cols = info.get("ncolumns", info.get("datacolumns"))
    if declared_cols is not None and int(declared_cols) != len(columns):
        raise InputError(path, "nColumns" if "ncolumns" in info else "datacolumns",
                         f"{declared_cols} columns", len(columns))
    table = np.array(rows, dtype=float).reshape(len(rows), len(columns))
    time_texts = [_split(line)[0] for line in body[1:]]
    time_s = uniform_time(table[:, 0], resolution_s=10.0 ** -decimals_of(time_texts), field="time")
    in_degrees = info.get("indegrees", "no").lower() == "yes"
    plates, used = _plates(columns, table, notes, cop_min_force_n, plate_columns)
    analog = {}
    for j, name in enumerate(columns[1:], start=1):
        if j in used:
            continue
        values = table[:, j].copy()
        if in_degrees and not TRANSLATION.search(name):
            values = np.deg2rad(values)
        analog[name] = (time_s, values)
    if in_degrees and analog:
        notes.append("inDegrees=yes: rotational columns converted to radians; "
                     "translations (_tx/_ty/_tz, *trans*) kept in metres")
    forces = ForcePlates(time_s=time_s, plates=tuple(plates), vertical_axis=Y_UP) if plates else None
    units = {"force": "N", "cop": "m", "torque": "N m"} if plates else {}
    if analog:
        units["analog"] = "deg" if in_degrees else "as in file (rad or m)"
    prov = Provenance(path=str(path), sha256=sha256_hex(data), format="mot",
                      original_units=units, notes=tuple(notes))
    return Recording(provenance=prov, forces=forces, analog=analog or None)


def _plates(columns, table, notes, cop_min_force_n, plate_columns):
    """ForcePlates from declared ``plate_columns`` or from the naming guess, and
    the indices of the columns they use."""
    if plate_columns is None:
        declared, loose = guess_plates(columns[1:])
        if loose:
            notes.append(f"columns that look like forces but form no plate: {', '.join(loose)}")
    else:
        declared = tuple(plate_columns)
    index = {name: j for j, name in enumerate(columns)}
    plates, used = [], set()
    for spec in declared:
        for column in _columns_of(spec):
            if column not in index:
                raise InputError(None, f"plate {spec.name}", f"a column {column} in the file",
                                 f"none (columns: {', '.join(columns[1:])})")
        F = table[:, [index[c] for c in spec.force]]
        p = table[:, [index[c] for c in spec.point]] if spec.point else np.full_like(F, np.nan)
        T = table[:, [index[c] for c in spec.torque]] if spec.torque else np.zeros_like(F)
        used.update(index[c] for c in _columns_of(spec))
        # Torque is applied at p, so the moment about the ground origin is p x F + T
        # (unknown without a point).
        moment = np.cross(p, F) + T
        plates.append(plate_from_cop(spec.name, F, p, moment, reference_m=np.zeros(3) if spec.point else None,
                                     vertical_axis=Y_UP, sign=1.0, cop_min_force_n=cop_min_force_n))
        notes.append(spec.describe())
    if plates:
        notes.append("forces are OpenSim external loads on the subject; moment about the ground origin")
    return plates, used
