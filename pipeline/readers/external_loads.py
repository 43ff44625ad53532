"""OpenSim ExternalLoads ``.xml``: which columns of a ``.mot`` are one plate.

The file (OpenSim's ``ExternalLoads`` object, e.g. the Gait2354 example's
``subject01_walk1_grf.xml``) lists one ``ExternalForce`` per load::

    <OpenSimDocument Version="40000">
      <ExternalLoads name="grf">
        <objects>
          <ExternalForce name="right">
            <applied_to_body>calcn_r</applied_to_body>
            <force_expressed_in_body>ground</force_expressed_in_body>
            <point_expressed_in_body>ground</point_expressed_in_body>
            <force_identifier>ground_force_1_v</force_identifier>
            <point_identifier>ground_force_1_p</point_identifier>
            <torque_identifier>ground_force_1_m</torque_identifier>
          </ExternalForce>
        </objects>
        <datafile>DJ1_grf.mot</datafile>
      </ExternalLoads>
    </OpenSimDocument>

An identifier is a column name without its last letter ``x``, ``y``, ``z``.
An empty point identifier leaves the COP unknown, an empty torque identifier
is a zero torque (as OpenSim applies it). A force disabled with
``<isDisabled>true</isDisabled>`` (OpenSim 3) or ``<appliesForce>false</appliesForce>``
(OpenSim 4) is skipped. Forces and points must be expressed in ``ground``: the
pipeline has no model whose body frames it could move to the ground.

``<datafile>`` is read relative to the ``.xml`` (as OpenSim does); an absolute
path, usually the exporting machine's, is read as the file of that name beside
the ``.xml`` (noted), so a copied folder works.
"""
from __future__ import annotations

import re
import xml.etree.ElementTree as ElementTree
from dataclasses import replace
from pathlib import Path, PureWindowsPath

from pipeline.errors import InputError
from pipeline.readers import mot
from pipeline.readers._common import decode_text, file_bytes, reattribute, sha256_hex
from pipeline.readers.plates import COP_MIN_FORCE_N

GROUND = "ground"


def is_external_loads(data: bytes, /) -> bool:
    """The bytes of an XML file whose document holds an ``ExternalLoads`` element."""
    head = data[:4096].decode("utf-8-sig", errors="replace").lstrip()
    return head.startswith("<") and re.search(r"<ExternalLoads[\s>]", head) is not None


def _text(element, tag) -> str | None:
    child = element.find(tag)
    return None if child is None or child.text is None else child.text.strip()


def parse_external_loads(text: str, /) -> tuple:
    """The declared plates and the data file of an ExternalLoads document.

    Returns (plates, datafile, notes): a tuple of :class:`mot.PlateColumns`
    (named after each ``ExternalForce``, ``body`` its ``applied_to_body``), the
    ``<datafile>`` text, and notes on skipped forces. Raises InputError
    (``file=None``) naming the element at fault.
    """
    try:
        root = ElementTree.fromstring(text)
    except ElementTree.ParseError as error:
        raise InputError(None, "xml", "a well-formed XML document", str(error)) from None
    loads = root if root.tag == "ExternalLoads" else root.find("ExternalLoads")
    if loads is None:
        raise InputError(None, "ExternalLoads", "an <ExternalLoads> element", f"root <{root.tag}>")
    forces = loads.findall("objects/ExternalForce")
    if not forces:
        raise InputError(None, "ExternalLoads/objects", "at least one <ExternalForce>", "none")
    plates, notes, names = [], [], set()
    for index, force in enumerate(forces, start=1):
        name = force.get("name") or f"force{index}"
        field = f"ExternalForce {name}"
        if name in names:
            raise InputError(None, field, "a name no other ExternalForce has", "a duplicate")
        names.add(name)
        if (_text(force, "isDisabled") or "false").lower() == "true" or \
                (_text(force, "appliesForce") or "true").lower() == "false":
            notes.append(f"ExternalForce {name}: disabled in the file, not read")
            continue
        for key in ("force_expressed_in_body", "point_expressed_in_body"):
            frame = _text(force, key) or GROUND
            if frame != GROUND:
                raise InputError(None, f"{field}: {key}", "ground (no model here to move a body frame "
                                 "to the ground)", repr(frame))
        identifier = _text(force, "force_identifier")
        if not identifier:
            raise InputError(None, f"{field}: force_identifier",
                             "the force columns' name without x/y/z (e.g. ground_force_1_v)", "empty")
        plates.append(mot.PlateColumns.from_identifiers(
            name, force=identifier, point=_text(force, "point_identifier") or None,
            torque=_text(force, "torque_identifier") or None, body=_text(force, "applied_to_body") or None))
    if not plates:
        raise InputError(None, "ExternalLoads/objects", "at least one enabled <ExternalForce>", "all disabled")
    datafile = _text(loads, "datafile")
    if not datafile:
        raise InputError(None, "datafile", "a <datafile> naming the .mot/.sto of the forces", "none")
    return tuple(plates), datafile, tuple(notes)


def data_file_of(path, datafile: str, /) -> tuple:
    """(the data file's path, a note or None): ``datafile`` relative to the
    ``.xml``; an absolute one (any OS) by its name beside the ``.xml``."""
    path = Path(path)
    windows = PureWindowsPath(datafile)
    if Path(datafile).is_absolute() or windows.is_absolute() or windows.drive:
        name = windows.name                    # handles both separators
        return path.parent / name, f"datafile {datafile} read as {name} beside the ExternalLoads file"
    return path.parent / datafile, None


def declared_data_file(path, /) -> Path:
    """The data file an ExternalLoads ``.xml`` names (for the workflow's inputs)."""
    path = Path(path)
    try:
        _, datafile, _ = parse_external_loads(decode_text(file_bytes(path), path))
    except InputError as error:
        raise reattribute(error, path) from None
    return data_file_of(path, datafile)[0]


def read_external_loads(path, /, *, cop_min_force_n=COP_MIN_FORCE_N, strict_length=True):
    """The Recording of the ``.mot`` an ExternalLoads file names, with exactly
    the plates it declares (no naming guessed). Provenance: the ``.mot``, with a
    note naming the ``.xml`` and its sha256."""
    path = Path(path)
    data = file_bytes(path)
    try:
        plates, datafile, notes = parse_external_loads(decode_text(data, path))
    except InputError as error:
        raise reattribute(error, path) from None
    target, moved = data_file_of(path, datafile)
    if not target.is_file():
        raise InputError(path, "datafile", f"an existing file {target.name} beside the ExternalLoads file",
                         f"none ({datafile})")
    recording = mot.read_mot(target, cop_min_force_n=cop_min_force_n, strict_length=strict_length,
                             plate_columns=plates)
    extra = (f"plates declared by ExternalLoads file {path} (sha256 {sha256_hex(data)})",
             *notes, *((moved,) if moved else ()))
    provenance = replace(recording.provenance, notes=(*extra, *recording.provenance.notes))
    return replace(recording, provenance=provenance)
