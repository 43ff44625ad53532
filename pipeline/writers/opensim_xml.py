"""OpenSim 4 XML documents (pure: a description in, the file's text out).

Two documents, in the layout OpenSim 4 itself writes (``OpenSimDocument
Version="40000"``, the version of the 4.x file format):

* a model (``.osim``) of rigid bodies, joints with their coordinates, and
  markers (:func:`model_xml`): each joint's frames are ``PhysicalOffsetFrame``
  children of the joint (``<joint>_parent_offset`` on the parent,
  ``<joint>_child_offset`` on the child), the joint's sockets name them, and
  every frame and marker names its body by its path (``/ground``,
  ``/bodyset/<body>``);
* ExternalLoads (:func:`external_loads_xml`): one ``ExternalForce`` per force
  plate, each naming the columns of a .mot file by their identifiers
  (``<prefix>ground_force_v``, ``<prefix>ground_force_p``,
  ``<prefix>ground_torque_``) and the body the load acts on, force and point
  expressed in the ground frame (OpenSim's "Applying external loads" page).

Numbers are written with ``repr`` precision (17 significant digits), so the
same description always gives the same bytes.
"""
from __future__ import annotations

import xml.etree.ElementTree as ET
from dataclasses import dataclass

from pipeline.errors import InputError

VERSION = "40000"
JOINT_TYPES = {"planar": ("PlanarJoint", ("rotation", "translation", "translation")),
               "pin": ("PinJoint", ("rotation",))}
ROTATION_RANGE_RAD = (-6.283185307179586, 6.283185307179586)     # two turns: a continuous angle stays in range
TRANSLATION_RANGE_M = (-10.0, 10.0)


@dataclass(frozen=True)
class Body:
    name: str
    mass_kg: float
    mass_center_m: tuple              # (x, y, z) in the body frame [m]
    inertia_kg_m2: tuple              # (Ixx, Iyy, Izz) about the COM, body axes [kg m^2]


@dataclass(frozen=True)
class Joint:
    name: str
    kind: str                         # "planar" (rz, tx, ty: rotation about z, translation in the parent's x, y) or "pin" (rz)
    parent: str                       # a body name, or "ground"
    child: str
    in_parent_m: tuple                # the joint's parent frame: origin in the parent body's frame [m], axes the body's
    in_child_m: tuple                 # its child frame, likewise in the child body [m]
    coordinates: tuple                # names, in the joint's order


@dataclass(frozen=True)
class Marker:
    name: str
    body: str                         # a body name, or "ground"
    location_m: tuple                 # (x, y, z) in that body's frame [m]


def _number(value) -> str:
    return repr(float(value))


def _vector(values) -> str:
    return " ".join(_number(v) for v in values)


def _text(parent, tag, text):
    element = ET.SubElement(parent, tag)
    element.text = text
    return element


def _frame_path(name: str) -> str:
    return "/ground" if name == "ground" else f"/bodyset/{name}"


def _document(build) -> str:
    root = ET.Element("OpenSimDocument", Version=VERSION)
    build(root)
    ET.indent(root, space="\t")
    return '<?xml version="1.0" encoding="UTF-8" ?>\n' + ET.tostring(root, encoding="unicode") + "\n"


def _unique(names, field):
    names = list(names)
    seen = set()
    for name in names:
        if not name or any(c.isspace() or c == "/" for c in name):
            raise InputError(None, field, "names without whitespace or '/'", repr(name))
        if name in seen:
            raise InputError(None, field, "each name once", name)
        seen.add(name)


def model_xml(*, name: str, gravity_m_per_s2: float, bodies, joints, markers, credits: str = "",
              publications: str = "") -> str:
    """The text of an .osim model: ``bodies`` (Body), ``joints`` (Joint, each
    child a body, each body a child once: a tree on the ground) and ``markers``
    (Marker); gravity along -y of the ground (OpenSim's Y up)."""
    bodies, joints, markers = tuple(bodies), tuple(joints), tuple(markers)
    _unique([b.name for b in bodies] + ["ground"], "bodies")
    _unique([j.name for j in joints], "joints")
    _unique([m.name for m in markers], "markers")
    _unique([c for j in joints for c in j.coordinates], "coordinates")
    known = {b.name for b in bodies} | {"ground"}
    children = [j.child for j in joints]
    for joint in joints:
        if joint.kind not in JOINT_TYPES:
            raise InputError(None, f"joints.{joint.name}.kind", f"one of {sorted(JOINT_TYPES)}", joint.kind)
        if len(joint.coordinates) != len(JOINT_TYPES[joint.kind][1]):
            raise InputError(None, f"joints.{joint.name}.coordinates",
                             f"{len(JOINT_TYPES[joint.kind][1])} names for a {joint.kind} joint", joint.coordinates)
        for end in (joint.parent, joint.child):
            if end not in known:
                raise InputError(None, f"joints.{joint.name}", "parent and child among the bodies or 'ground'", end)
    if sorted(children) != sorted(b.name for b in bodies):
        raise InputError(None, "joints", "every body the child of exactly one joint", sorted(children))
    for marker in markers:
        if marker.body not in known:
            raise InputError(None, f"markers.{marker.name}.body", "one of the bodies or 'ground'", marker.body)

    def build(root):
        model = ET.SubElement(root, "Model", name=name)
        _text(model, "credits", credits)
        _text(model, "publications", publications)
        _text(model, "length_units", "meters")
        _text(model, "force_units", "N")
        _text(model, "gravity", _vector((0.0, -gravity_m_per_s2, 0.0)))
        ET.SubElement(model, "Ground", name="ground")
        objects = ET.SubElement(ET.SubElement(model, "BodySet", name="bodyset"), "objects")
        for body in bodies:
            element = ET.SubElement(objects, "Body", name=body.name)
            _text(element, "mass", _number(body.mass_kg))
            _text(element, "mass_center", _vector(body.mass_center_m))
            _text(element, "inertia", _vector((*body.inertia_kg_m2, 0.0, 0.0, 0.0)))
        objects = ET.SubElement(ET.SubElement(model, "JointSet", name="jointset"), "objects")
        for joint in joints:
            tag, kinds = JOINT_TYPES[joint.kind]
            element = ET.SubElement(objects, tag, name=joint.name)
            _text(element, "socket_parent_frame", f"{joint.name}_parent_offset")
            _text(element, "socket_child_frame", f"{joint.name}_child_offset")
            coordinates = ET.SubElement(element, "coordinates")
            for coordinate, kind in zip(joint.coordinates, kinds):
                c = ET.SubElement(coordinates, "Coordinate", name=coordinate)
                _text(c, "default_value", "0")
                _text(c, "default_speed_value", "0")
                _text(c, "range", _vector(ROTATION_RANGE_RAD if kind == "rotation" else TRANSLATION_RANGE_M))
                _text(c, "clamped", "false")
                _text(c, "locked", "false")
            frames = ET.SubElement(element, "frames")
            for end, body, location in (("parent", joint.parent, joint.in_parent_m),
                                        ("child", joint.child, joint.in_child_m)):
                frame = ET.SubElement(frames, "PhysicalOffsetFrame", name=f"{joint.name}_{end}_offset")
                _text(frame, "socket_parent", _frame_path(body))
                _text(frame, "translation", _vector(location))
                _text(frame, "orientation", "0 0 0")
        objects = ET.SubElement(ET.SubElement(model, "MarkerSet", name="markerset"), "objects")
        for marker in markers:
            element = ET.SubElement(objects, "Marker", name=marker.name)
            _text(element, "socket_parent_frame", _frame_path(marker.body))
            _text(element, "location", _vector(marker.location_m))
            _text(element, "fixed", "false")

    return _document(build)


@dataclass(frozen=True)
class ExternalForce:
    name: str
    body: str                         # the body the load is applied to
    prefix: str                       # the plate's column prefix in the .mot ("1_", "R_", "")


def external_loads_xml(*, name: str, data_file: str, forces) -> str:
    """The text of an ExternalLoads file applying ``data_file`` (a .mot in
    ExternalLoads naming, beside this file) through ``forces`` (ExternalForce):
    force and point expressed in the ground frame, the torque with them."""
    forces = tuple(forces)
    _unique([f.name for f in forces], "forces")

    def build(root):
        loads = ET.SubElement(root, "ExternalLoads", name=name)
        objects = ET.SubElement(loads, "objects")
        for force in forces:
            element = ET.SubElement(objects, "ExternalForce", name=force.name)
            _text(element, "appliesForce", "true")
            _text(element, "applied_to_body", force.body)
            _text(element, "force_expressed_in_body", "ground")
            _text(element, "point_expressed_in_body", "ground")
            _text(element, "force_identifier", f"{force.prefix}ground_force_v")
            _text(element, "point_identifier", f"{force.prefix}ground_force_p")
            _text(element, "torque_identifier", f"{force.prefix}ground_torque_")
            _text(element, "data_source_name", "Unassigned")
        ET.SubElement(loads, "groups")
        _text(loads, "datafile", data_file)

    return _document(build)
