"""The body plan: every rigid body by name, the skeleton chain and its joints,
the riders (wobbling masses) on their bones, and the variants that weld riders.

Layout and rules: docs/model-parameters.md. The skeleton is a single chain
hanging from one root (a tree is not needed yet); a joint joins a body to its
parent at the parent's lower end. A rider (``rides_on``) is a free body whose
COM rests at ``rest_in_bone_m`` from its bone's COM, in the bone frame. Names
of bodies, joints and points become result-column names, so each is used once.
"""
from __future__ import annotations

import re
from collections.abc import Mapping
from dataclasses import dataclass, field

from model.errors import ParameterError
from model.validation import identifier, mapping, named_entries, number, only_keys, pair

_INERTIA_KEYS = ("mass_kg", "moment_of_inertia_kg_m2", "length_m")
_SKELETON_KEYS = _INERTIA_KEYS + ("com_above_midpoint_m", "segment", "parent", "joint", "joint_in_body_m",
                                  "points")
_RIDER_KEYS = _INERTIA_KEYS + ("rides_on", "rest_in_bone_m", "points")
# "body" would collide with the whole-body columns com_body_x_m, ... of the result table
_RESERVED_NAMES = ("body",)
# joint and point positions are the columns <name>_x_m, beside cop_x_m, com_<body>_x_m, contact_<label>_x_m
_TAKEN_POSITION_COLUMNS = re.compile(r"cop\Z|com_|contact_")


@dataclass(frozen=True)
class BodyParameters:
    """One rigid body: a skeleton body (a bone, the foot) or a rider on a bone."""

    name: str
    mass_kg: float
    moment_of_inertia_kg_m2: float      # about the body's own COM [kg m^2]
    length_m: float
    com_above_midpoint_m: float = 0.0   # toward the upper end [m]; riders: 0 (placed by rest_in_bone_m)
    points: Mapping[str, tuple] = field(default_factory=dict)   # name -> [along, transverse] from the COM [m]
    segment: str | None = None          # the recorded segment whose angle this body carries
    parent: str | None = None
    joint: str | None = None            # the joint to the parent
    joint_in_body_m: tuple | None = None    # joint centre in this body's frame; None: the upper end
    rides_on: str | None = None         # a rider's bone
    rest_in_bone_m: tuple = (0.0, 0.0)  # a rider's COM at rest, bone frame, from the bone COM [m]

    @property
    def is_rider(self) -> bool:
        return self.rides_on is not None

    @property
    def upper_end_along_m(self) -> float:
        """Upper end U = C + along*e with this along offset [m] (negative)."""
        return -(0.5 * self.length_m - self.com_above_midpoint_m)

    @property
    def lower_end_along_m(self) -> float:
        """Lower end D = C + along*e [m]."""
        return 0.5 * self.length_m + self.com_above_midpoint_m

    @property
    def joint_point_m(self) -> tuple[float, float]:
        """The centre of the joint to the parent, in this body's frame [m]."""
        return self.joint_in_body_m if self.joint_in_body_m is not None else (self.upper_end_along_m, 0.0)

    def to_mapping(self) -> dict:
        out = {"mass_kg": self.mass_kg, "moment_of_inertia_kg_m2": self.moment_of_inertia_kg_m2,
               "length_m": self.length_m}
        if self.is_rider:
            out.update(rides_on=self.rides_on, rest_in_bone_m=list(self.rest_in_bone_m))
        else:
            out["com_above_midpoint_m"] = self.com_above_midpoint_m
            if self.segment is not None:
                out["segment"] = self.segment
            if self.parent is not None:
                out.update(parent=self.parent, joint=self.joint,
                           joint_in_body_m=None if self.joint_in_body_m is None else list(self.joint_in_body_m))
        out["points"] = {name: list(point) for name, point in self.points.items()}
        return out


@dataclass(frozen=True)
class BodyPlan:
    bodies: Mapping[str, BodyParameters]        # file order
    skeleton: tuple                             # skeleton body names, root first, down the chain
    joints: Mapping[str, tuple]                 # joint -> (proximal = parent, distal = child), root first

    @property
    def riders(self) -> tuple:
        return tuple(name for name, body in self.bodies.items() if body.is_rider)

    def riders_of(self, bone: str) -> tuple:
        return tuple(name for name, body in self.bodies.items() if body.rides_on == bone)

    def soft_tissue_of(self, bone: str) -> str | None:
        """The bone's soft tissue: its heaviest rider (None without riders). Further riders
        (viscera, arms: model/library/) are bodies of their own, not the segment's tissue."""
        riders = self.riders_of(bone)
        return max(riders, key=lambda name: self.bodies[name].mass_kg) if riders else None

    def point(self, name: str) -> tuple[str, tuple]:
        """(body, [along, transverse]) of a named point (names are unique)."""
        for body in self.bodies.values():
            if name in body.points:
                return body.name, body.points[name]
        raise KeyError(name)

    def to_mapping(self) -> dict:
        return {name: body.to_mapping() for name, body in self.bodies.items()}


def _parse_body(name: str, value, path: str) -> BodyParameters:
    value = mapping(value, path)
    rider = value.get("rides_on") is not None
    if rider:
        for key in value:
            if key in _SKELETON_KEYS and key not in _RIDER_KEYS:
                raise ParameterError(f"{path}.{key}", f"no {key} on a rider (rides_on: it is no part of the "
                                     "chain, and its COM rests at rest_in_bone_m)", "one")
    present = {k: v for k, v in value.items() if v is not None}
    only_keys(present, path, _RIDER_KEYS if rider else _SKELETON_KEYS,
              required=_INERTIA_KEYS if rider else _INERTIA_KEYS + ("com_above_midpoint_m",))
    if not rider and "parent" not in present:
        for key in ("joint", "joint_in_body_m"):
            if key in present:
                raise ParameterError(f"{path}.{key}", "nothing on the skeleton root (a joint joins a body to "
                                     "its parent)", repr(present[key]))
    if "parent" in present and "joint" not in present:
        raise ParameterError(f"{path}.joint", "the name of the joint to the parent", "nothing (missing)")
    points = mapping(present.get("points", {}), f"{path}.points")
    return BodyParameters(
        name=name,
        mass_kg=number(present["mass_kg"], f"{path}.mass_kg", sign="positive"),
        moment_of_inertia_kg_m2=number(present["moment_of_inertia_kg_m2"], f"{path}.moment_of_inertia_kg_m2",
                                       sign="positive"),
        length_m=number(present["length_m"], f"{path}.length_m", sign="positive"),
        com_above_midpoint_m=number(present.get("com_above_midpoint_m", 0.0), f"{path}.com_above_midpoint_m"),
        points={identifier(k, f"{path}.points.{k}"): pair(v, f"{path}.points.{k}") for k, v in points.items()},
        segment=None if "segment" not in present else identifier(present["segment"], f"{path}.segment"),
        parent=present.get("parent"),
        joint=None if "joint" not in present else identifier(present["joint"], f"{path}.joint"),
        joint_in_body_m=(None if "joint_in_body_m" not in present
                         else pair(present["joint_in_body_m"], f"{path}.joint_in_body_m")),
        rides_on=present.get("rides_on"),
        rest_in_bone_m=pair(present.get("rest_in_bone_m", [0.0, 0.0]), f"{path}.rest_in_bone_m"),
    )


def _chain(bodies: Mapping[str, BodyParameters], path: str) -> tuple:
    """The skeleton names from the root down; every rule of a single chain checked."""
    skeleton = [name for name, body in bodies.items() if not body.is_rider]
    roots = [name for name in skeleton if bodies[name].parent is None]
    if len(roots) != 1:
        raise ParameterError(path, "exactly one skeleton root (a body with neither parent nor rides_on)", roots)
    child_of = {}
    for name in skeleton:
        parent = bodies[name].parent
        if parent is None:
            continue
        if parent not in skeleton or parent == name:
            raise ParameterError(f"{path}.{name}.parent", f"another skeleton body, one of {skeleton}", repr(parent))
        if parent in child_of:
            raise ParameterError(f"{path}.{name}.parent", "a body no other body has as parent (the skeleton is "
                                 "a single chain)", f"{parent!r}, already the parent of {child_of[parent]}")
        child_of[parent] = name
    order = [roots[0]]
    while order[-1] in child_of:
        order.append(child_of[order[-1]])
    if len(order) != len(skeleton):
        loose = next(name for name in skeleton if name not in order)
        raise ParameterError(f"{path}.{loose}.parent", f"a chain that hangs from the root {roots[0]}",
                             "a loop")
    return tuple(order)


def _check_names_used_once(plan: BodyPlan, path: str) -> None:
    """Joint and point names become result columns (<name>_x_m): each is used once."""
    named = [(f"{path}.{child}.joint", plan.bodies[child].joint) for child in plan.skeleton[1:]]
    named += [(f"{path}.{body.name}.points.{point}", point) for body in plan.bodies.values() for point in body.points]
    for where, name in named:
        if _TAKEN_POSITION_COLUMNS.match(name):
            raise ParameterError(where, "a name whose position columns no other quantity uses (not cop, "
                                 "not starting com_ or contact_)", repr(name))
    seen = {}
    for child in plan.skeleton[1:]:
        joint = plan.bodies[child].joint
        if joint in seen:
            raise ParameterError(f"{path}.{child}.joint", "a joint name used once", f"{joint!r} (also {seen[joint]})")
        seen[joint] = f"{path}.{child}.joint"
    for name, body in plan.bodies.items():
        for point in body.points:
            if point in seen:
                raise ParameterError(f"{path}.{name}.points.{point}", "a point name used once (point and joint "
                                     "names become result columns)", f"also {seen[point]}")
            seen[point] = f"{path}.{name}.points.{point}"
    segments = {}
    for name, body in plan.bodies.items():
        if body.segment is not None:
            if body.segment in segments:
                raise ParameterError(f"{path}.{name}.segment", "a recorded segment no other body carries",
                                     f"{body.segment!r} (also {segments[body.segment]})")
            segments[body.segment] = name


def parse_body_plan(value, path: str = "bodies") -> BodyPlan:
    bodies = {}
    for name, spec in named_entries(value, path, "body").items():
        if name in _RESERVED_NAMES:
            raise ParameterError(f"{path}.{name}", f"a body name other than {list(_RESERVED_NAMES)} "
                                 "(reserved for whole-body result columns)", repr(name))
        bodies[name] = _parse_body(name, spec, f"{path}.{name}")
    skeleton = _chain(bodies, path)
    for name, body in bodies.items():
        if body.is_rider and body.rides_on not in skeleton:
            raise ParameterError(f"{path}.{name}.rides_on", f"a skeleton body, one of {list(skeleton)}",
                                 repr(body.rides_on))
    joints = {bodies[child].joint: (bodies[child].parent, child) for child in skeleton[1:]}
    plan = BodyPlan(bodies=bodies, skeleton=skeleton, joints=joints)
    _check_names_used_once(plan, path)
    return plan


def default_variants(plan: BodyPlan) -> dict:
    """wobbling welds nothing, rigid every rider, rigid_legs every rider but the root's."""
    bones = tuple(bone for bone in plan.skeleton if plan.riders_of(bone))
    return {"wobbling": (), "rigid": bones, "rigid_legs": tuple(b for b in bones if b != plan.skeleton[0])}


def parse_variants(value, path: str, plan: BodyPlan) -> dict:
    """variant -> the skeleton bodies whose riders are welded to them."""
    if value is None:
        return default_variants(plan)
    variants = {}
    for name, welded in named_entries(value, path, "variant").items():
        if not isinstance(welded, (list, tuple)):
            raise ParameterError(f"{path}.{name}", "a list of skeleton bodies whose riders are welded",
                                 repr(welded))
        for i, bone in enumerate(welded):
            if bone not in plan.skeleton:
                raise ParameterError(f"{path}.{name}[{i}]", f"a skeleton body, one of {list(plan.skeleton)}",
                                     repr(bone))
        if len(set(welded)) != len(welded):
            raise ParameterError(f"{path}.{name}", "each body once", list(welded))
        variants[name] = tuple(welded)
    return variants
