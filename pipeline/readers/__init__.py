"""Readers: every lab format in, one :class:`pipeline.recording.Recording` out.

``read(path)`` picks the reader from the extension and, where extensions
collide, from the content (docs/formats.md lists exactly what each accepts):

=========================  ==========================================
extension / first bytes    reader
=========================  ==========================================
``.c3d`` (byte 2 = 0x50)   :func:`pipeline.readers.c3d.read_c3d`
``.trc``, "PathFileType"   :func:`pipeline.readers.trc.read_trc`
``.mot``, ``.sto``         :func:`pipeline.readers.mot.read_mot` (force or kinematics by columns)
``.xml`` ``<ExternalLoads`` :func:`pipeline.readers.external_loads.read_external_loads` (its .mot, plates as declared)
``.csv`` "Devices"/...     :func:`pipeline.readers.vicon_csv.read_vicon_csv`
``.tsv`` NO_OF_FRAMES      :func:`pipeline.readers.qualisys.read_trial` (picks up ``_f_<n>.tsv``)
``.tsv`` NO_OF_SAMPLES     one QTM force export alone
``.anc``                   :func:`pipeline.readers.anc.read_anc` (analog only)
=========================  ==========================================
"""
from __future__ import annotations

import difflib
import inspect
from pathlib import Path

import numpy as np

from pipeline.errors import InputError
from pipeline.recording import ForcePlates, Markers, Provenance, Recording
from pipeline.readers import anc, c3d, external_loads, mot, qualisys, trc, vicon_csv
from pipeline.readers._common import file_bytes

__all__ = ["read", "read_markers_only", "read_forces", "detect_format", "require_markers", "read_trial"]

read_trial = qualisys.read_trial

FORMATS = ("c3d", "trc", "mot", "external-loads", "vicon-csv", "qualisys-tsv", "qualisys-force-tsv", "anc")


def _sniff(data: bytes) -> str | None:
    if len(data) >= 512 and data[1] == 0x50 and data[0] >= 2:
        return "c3d"
    head = data[:4096].decode("utf-8-sig", errors="replace").lstrip()
    first = head.split("\n", 1)[0]
    key = first.replace(",", "\t").split("\t")[0].strip()
    if key.startswith("PathFileType"):
        return "trc"
    if key in vicon_csv.SECTIONS:
        return "vicon-csv"
    if key in ("NO_OF_FRAMES", "FILE_VERSION"):
        return "qualisys-tsv"
    if key == "NO_OF_SAMPLES":
        return "qualisys-force-tsv"
    if any(line.replace(",", "").strip().lower() == "endheader" for line in head.splitlines()[:60]):
        return "mot"
    return None


def detect_format(path, /) -> str:
    """Format name for ``path`` from its extension, then its content."""
    path = Path(path)
    data = file_bytes(path)
    ext = path.suffix.lower()
    sniffed = _sniff(data)
    by_ext = {".c3d": "c3d", ".trc": "trc", ".mot": "mot", ".sto": "mot", ".anc": "anc"}.get(ext)
    if by_ext == "c3d":
        return "c3d"                     # a damaged C3D must reach ezc3d for its error
    if ext == ".xml":
        if external_loads.is_external_loads(data):
            return "external-loads"
        raise InputError(path, "format", "an OpenSim ExternalLoads .xml (an <ExternalLoads> element)",
                         "another XML document")
    if by_ext is not None and sniffed in (None, by_ext):
        return by_ext
    if sniffed is not None:
        return sniffed
    if ext in (".csv", ".tsv", ".txt"):
        # the extension is accepted; say what in the content did not match
        first = data[:200].decode("utf-8-sig", errors="replace").lstrip().split("\n", 1)[0].strip()
        raise InputError(path, "format", f"a {ext} whose first line starts with one of "
                         f"{', '.join(vicon_csv.SECTIONS)} (Vicon Nexus CSV), NO_OF_FRAMES or FILE_VERSION "
                         "(Qualisys TSV), PathFileType (TRC), or a header ending in 'endheader' (MOT)",
                         f"first line {first[:60]!r}")
    raise InputError(path, "format", "one of .c3d, .trc, .mot/.sto, .anc, ExternalLoads .xml, Vicon .csv, "
                     "Qualisys .tsv "
                     "(recognised by extension or content)", f"extension {ext or '(none)'!r}")


def _force_only(path, **options) -> Recording:
    time_s, plate, up, notes, digest = qualisys.read_qualisys_forces(path, **options)
    prov = Provenance(path=str(path), sha256=digest, format="qualisys-tsv",
                      original_units={"force": "N", "moment": "N m", "cop": "mm"}, notes=notes)
    return Recording(provenance=prov, forces=ForcePlates(time_s=time_s, plates=(plate,), vertical_axis=up))


READERS = {"c3d": c3d.read_c3d, "trc": trc.read_trc, "mot": mot.read_mot,
           "external-loads": external_loads.read_external_loads,
           "vicon-csv": vicon_csv.read_vicon_csv, "qualisys-tsv": qualisys.read_trial,
           "qualisys-force-tsv": _force_only, "anc": anc.read_anc}


def read(path, /, *, format=None, **options) -> Recording:
    """Read any supported recording into a :class:`Recording` (SI, lab frame).

    format: one of ``FORMATS`` to skip detection. options: keyword options of
    the chosen reader (e.g. ``force_convention``, ``vertical_axis``,
    ``strict_length``); an option the reader does not take is an InputError.
    """
    fmt = format or detect_format(path)
    if fmt not in READERS:
        raise InputError(path, "format", f"one of {', '.join(FORMATS)}", repr(fmt))
    reader = READERS[fmt]
    accepted = _options_of(fmt)
    unknown = sorted(set(options) - accepted)
    if unknown:
        raise InputError(path, "options", f"options of the {fmt} reader ({', '.join(sorted(accepted))})",
                         ", ".join(unknown))
    return reader(path, **options)


def read_markers_only(path, /, **options) -> Recording:
    """:func:`read` for a file used only for its markers: a reader that can skip
    force plates (C3D) does, so an unsupported plate never refuses the file."""
    fmt = options.pop("format", None) or detect_format(path)
    if "plates" in _options_of(fmt):
        options["plates"] = False
    return read(path, format=fmt, **options)


def read_forces(path, /, *, cop_min_force_n, plate_columns=None) -> Recording:
    """:func:`read` with the run's COP threshold [N] for every reader that gates
    the COP, so ``forces.cop_threshold_n`` reaches the reader too.
    ``plate_columns`` (a sequence of :class:`mot.PlateColumns`, a subject's
    ``plates:`` mapping) declares the plates of a .mot/.sto."""
    fmt = detect_format(path)
    options = {"cop_min_force_n": cop_min_force_n} if "cop_min_force_n" in _options_of(fmt) else {}
    if plate_columns is not None:
        if fmt != "mot":
            raise InputError(path, "plates", "plate names (a column mapping declares the plates of a "
                             ".mot/.sto only)", f"a mapping for a {fmt} file")
        options["plate_columns"] = tuple(plate_columns)
    return read(path, format=fmt, **options)


def _options_of(fmt) -> set:
    if fmt == "qualisys-tsv":
        return {"force_paths"} | _options_of("qualisys-force-tsv")
    if fmt == "qualisys-force-tsv":
        fn = qualisys.read_qualisys_forces
    else:
        fn = READERS[fmt]
    return {n for n, p in inspect.signature(fn).parameters.items() if p.kind is p.KEYWORD_ONLY}


def require_markers(markers: Markers | None, labels, /, *, file=None) -> None:
    """Raise InputError unless every label exists and has at least one sample.

    An all-NaN marker is allowed in a Recording; stages that need a marker
    call this first so the user sees which one is missing or empty.
    """
    if markers is None:
        raise InputError(file, "markers", "marker data", "none in the recording")
    for label in labels:
        if label not in markers.labels:
            closest = difflib.get_close_matches(label, markers.labels, n=3, cutoff=0.3)
            closest += [m for m in markers.labels if label.lower() in m.lower() and m not in closest][:3]
            hint = f"closest {', '.join(closest)}" if closest else "no similar label"
            raise InputError(file, f"marker {label}", "a marker with this label",
                             f"none in the file ({hint}; all {len(markers.labels)} labels in the log)",
                             detail=f"{file}: {len(markers.labels)} marker labels: {', '.join(markers.labels)}")
        if np.all(np.isnan(markers.position(label))):
            raise InputError(file, f"marker {label}", "at least one sample that is not a gap",
                             "all samples NaN")
