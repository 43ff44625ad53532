"""The hand-off to OpenSim: its frame, the subject's planar model, loads, coordinates.

**Frame.** OpenSim's ground is Y up, X forward, Z = X x Y (to the subject's
right when they face +X). A recording goes there by the lab -> sagittal
rotation the kinematics stage found (``landing_kinematics.json``
``sagittal_frame``: model x forward and y up as lab unit vectors), lab origin
kept, so markers and centres of pressure stay together.

**Bodies.** Every body of the parameter file is an OpenSim body with its mass
and moment of inertia, the riders (wobbling masses) included as bodies of their
own. A body's frame is aligned with the ground's when the body is in its
neutral orientation, ``NEUTRAL_ANGLE_RAD`` (bones hanging straight, the foot
flat with its toe forward), so all coordinates 0 is upright standing, as in
OpenSim's own models. Its origin is its joint centre to the parent (OpenSim's
habit: the femur's origin is the hip), the root's its lower joint centre (the
hip), a rider's its centre of mass. The 2-D model has one moment of inertia,
about the axis normal to the sagittal plane (Izz); Ixx and Iyy do not enter a
planar motion and are set equal to it (OpenSim checks the triangle inequality
of the principal moments).

**Joints and coordinates.** The root hangs from the ground by a PlanarJoint
(``<root>_tilt``, ``<root>_tx``, ``<root>_ty``: rotation about Z and the
position of its origin, as ``pelvis_tilt``, ``pelvis_tx``, ``pelvis_ty`` in
OpenSim's planar gait models); each joint of the chain is a PinJoint about Z
named after OpenSim's gait models where they have one (``hip_flexion``,
``knee_angle``, ``ankle_angle``; else ``<joint>_angle``); each rider hangs from
its bone by a PlanarJoint at its rest position (``<rider>_rz``, ``_tx``,
``_ty``: its rotation and COM displacement in the bone's frame). A rotation is
counter-clockwise about Z seen from the subject's right, so it is minus the
model's clockwise angles (docs/model-parameters.md): hip flexion positive, knee
flexion negative, ankle dorsiflexion positive, OpenSim's signs.

**Markers.** One marker per landmark of the model (each joint centre, on its
distal body, and each named point), named as in the simulation tables; and
each recorded landmark marker (``landmarks:`` of subject.yaml), named as
recorded, or ``<landmark>_mean`` for a landmark that is the mean of several
recorded markers (left and right lumped; the .trc carries that mean too), at
its landmark's place: the recorded ``toe`` landmark is the model's
forefoot contact (``metatarsal_heads``, pipeline/subject_model/geometry.py),
every other one the model point of its own name. Its lateral (Z) position is
where the lab recorded it, its mean over the landings, which a planar model
cannot move.

**Loads.** Per plate: the force on the subject, the centre of pressure as the
point and the free moment as the torque about the vertical, in OpenSim's
frame. Where the centre of pressure is undefined (the plate's vertical force
below ``cop_threshold_n``) all three are written as zero: OpenSim reads no
gaps, and a load below the threshold has no point to act at.
"""
from __future__ import annotations

import math
from collections.abc import Mapping

import numpy as np

from pipeline.errors import InputError
from pipeline.writers.opensim_xml import Body, ExternalForce, Joint, Marker

NEUTRAL_ANGLE_RAD = {"foot": -math.pi / 2}        # by segment; every other body: pi (hanging straight)
HANGING_RAD = math.pi
COORDINATE_NAMES = {"hip": "hip_flexion", "knee": "knee_angle", "ankle": "ankle_angle"}   # OpenSim gait models
RECORDED_POINT = {"toe": "metatarsal_heads"}      # recorded landmark -> the model point it is


def landmark_markers(landmarks: Mapping, /) -> dict:
    """{marker: (landmark, labels)} of subject.yaml's ``landmarks:`` ({landmark: a label or
    a list}): a landmark of one recorded marker is that marker, named as recorded; a landmark
    that is the mean of several (both legs lumped into the planar model's one) is a marker
    ``<landmark>_mean`` at that mean, the point the model tracks."""
    out = {}
    for landmark, labels in landmarks.items():
        labels = [labels] if isinstance(labels, str) else list(labels)
        out[labels[0] if len(labels) == 1 else f"{landmark}_mean"] = (landmark, labels)
    return out


def with_landmark_markers(markers, landmarks: Mapping, /):
    """(labels, positions_m (n, m, 3)): the recorded markers followed by each
    ``<landmark>_mean`` of :func:`landmark_markers` whose labels were all recorded
    (NaN where one of them is missing)."""
    labels, columns = list(markers.labels), [markers.positions_m]
    for name, (_, members) in landmark_markers(landmarks).items():
        if len(members) > 1 and all(label in markers.labels for label in members):
            labels.append(name)
            columns.append(np.mean([markers.position(label) for label in members], axis=0)[:, None, :])
    return labels, np.concatenate(columns, axis=1)


def opensim_rotation(sagittal_frame: Mapping, /) -> np.ndarray:
    """Lab -> OpenSim ground (3, 3): rows forward (X), up (Y), forward x up (Z)."""
    try:
        forward = np.asarray(sagittal_frame["forward_lab"], dtype=float)
        up = np.asarray(sagittal_frame["up_lab"], dtype=float)
    except (KeyError, TypeError):
        raise InputError(None, "sagittal_frame", "forward_lab and up_lab (lab unit vectors)",
                         sorted(sagittal_frame) if isinstance(sagittal_frame, Mapping) else sagittal_frame) from None
    if forward.shape != (3,) or up.shape != (3,) or abs(np.linalg.norm(forward) - 1) > 1e-6 \
            or abs(np.linalg.norm(up) - 1) > 1e-6 or abs(forward @ up) > 1e-6:
        raise InputError(None, "sagittal_frame", "orthogonal unit vectors forward_lab and up_lab",
                         f"{forward.tolist()}, {up.tolist()}")
    return np.vstack([forward, up, np.cross(forward, up)])


def to_opensim(positions_lab, rotation, /) -> np.ndarray:
    """Lab vectors (..., 3) in OpenSim's ground frame (lab origin kept)."""
    return np.asarray(positions_lab, dtype=float) @ np.asarray(rotation).T


def plate_loads(plates, /, *, vertical_axis: int, rotation) -> list:
    """(column prefix, force_n, point_m, torque_nm), each (n, 3) in OpenSim's
    frame, per plate of ``plates`` (ForcePlate, lab frame, COP already gated:
    NaN where undefined). A plate is prefixed by its name where that is a plain
    identifier, else by its number ("1_")."""
    up = np.eye(3)[vertical_axis]
    out, used = [], set()
    for k, plate in enumerate(plates, start=1):
        prefix = f"{plate.name}_" if str(plate.name).isidentifier() or str(plate.name).isalnum() else f"{k}_"
        if prefix in used:
            prefix = f"{k}_"
        used.add(prefix)
        cop = np.asarray(plate.cop_m, dtype=float)
        free = np.asarray(plate.free_moment_nm, dtype=float)
        defined = np.isfinite(cop).all(axis=1) & np.isfinite(free)
        force = np.where(defined[:, None], to_opensim(plate.force_n, rotation), 0.0)
        point = np.where(defined[:, None], to_opensim(np.nan_to_num(cop), rotation), 0.0)
        torque = np.where(defined[:, None], to_opensim(np.nan_to_num(free)[:, None] * up, rotation), 0.0)
        out.append((prefix, force, point, torque))
    return out


def external_forces(plates_prefixes, /, *, body: str) -> list:
    """One ExternalForce per plate prefix, applied to ``body``."""
    return [ExternalForce(name=prefix.rstrip("_") or "ground", body=body, prefix=prefix) for prefix in plates_prefixes]


def loaded_body(params, /) -> str:
    """The body the ground touches: the one body of the components with ground points (the foot)."""
    bodies = sorted({c.body for c in params.components if getattr(c, "ground_points", ())})
    if len(bodies) != 1:
        raise InputError(None, "components", "ground contacts on exactly one body (the foot)", bodies)
    return bodies[0]


# ---- the planar model -------------------------------------------------------------------------

def _e(theta):
    return np.array([math.sin(theta), math.cos(theta)])


def _n(theta):
    return np.array([math.cos(theta), -math.sin(theta)])


class _Frames:
    """Each body's OpenSim frame: neutral angle, origin, points in it."""

    def __init__(self, plan):
        self.plan = plan

    def neutral(self, name) -> float:
        body = self.plan.bodies[name]
        bone = self.plan.bodies[body.rides_on] if body.is_rider else body
        return NEUTRAL_ANGLE_RAD.get(bone.segment, HANGING_RAD)

    def _from_com(self, name, point) -> np.ndarray:
        """A plan point [along, transverse] from the COM, as x, y of the body's OpenSim axes [m]."""
        theta = self.neutral(name)
        return float(point[0]) * _e(theta) + float(point[1]) * _n(theta)

    def origin(self, name) -> np.ndarray:
        body = self.plan.bodies[name]
        if body.is_rider:
            return np.zeros(2)
        if body.parent is None:
            return self._from_com(name, (body.lower_end_along_m, 0.0))
        return self._from_com(name, body.joint_point_m)

    def point(self, name, point) -> np.ndarray:
        """A plan point in the body's OpenSim frame (from its origin) [m]."""
        return self._from_com(name, point) - self.origin(name)

    def mass_center(self, name) -> np.ndarray:
        return -self.origin(name)


def coordinate_name(joint: str) -> str:
    return COORDINATE_NAMES.get(joint, f"{joint}_angle")


def _xyz(xy, z=0.0) -> tuple:
    return (float(xy[0]), float(xy[1]), float(z))


def model_landmarks(plan, /) -> dict:
    """{landmark: (body, [along, transverse])}: each joint centre on its distal body and
    each named point, as the simulation table's ``<landmark>_x_m`` columns are made."""
    landmarks = {joint: (distal, plan.bodies[distal].joint_point_m) for joint, (_, distal) in plan.joints.items()}
    for body in plan.bodies.values():
        landmarks.update({name: (body.name, point) for name, point in body.points.items()})
    return landmarks


def planar_model(params, /, *, recorded_markers: Mapping) -> dict:
    """The OpenSim description of ``params`` (model.ModelParameters):
    {"bodies", "joints", "markers"} for :func:`pipeline.writers.opensim_xml.model_xml`.

    recorded_markers: {label: (landmark, z_m)}, the recorded landmark markers
    and their lateral position in OpenSim's frame [m]; a landmark the model
    has no point for is an InputError.
    """
    plan = params.plan
    frames = _Frames(plan)
    bodies = [Body(name=name, mass_kg=body.mass_kg, mass_center_m=_xyz(frames.mass_center(name)),
                   inertia_kg_m2=(body.moment_of_inertia_kg_m2,) * 3)
              for name, body in plan.bodies.items()]
    root = plan.skeleton[0]
    joints = [Joint(name=f"ground_{root}", kind="planar", parent="ground", child=root, in_parent_m=(0.0, 0.0, 0.0),
                    in_child_m=(0.0, 0.0, 0.0), coordinates=(f"{root}_tilt", f"{root}_tx", f"{root}_ty"))]
    for joint, (proximal, distal) in plan.joints.items():
        centre = frames.point(proximal, (plan.bodies[proximal].lower_end_along_m, 0.0))
        joints.append(Joint(name=joint, kind="pin", parent=proximal, child=distal, in_parent_m=_xyz(centre),
                            in_child_m=(0.0, 0.0, 0.0), coordinates=(coordinate_name(joint),)))
    for rider in plan.riders:
        bone = plan.bodies[rider].rides_on
        rest = frames.point(bone, plan.bodies[rider].rest_in_bone_m)
        joints.append(Joint(name=f"{rider}_joint", kind="planar", parent=bone, child=rider, in_parent_m=_xyz(rest),
                            in_child_m=(0.0, 0.0, 0.0),
                            coordinates=(f"{rider}_rz", f"{rider}_tx", f"{rider}_ty")))
    landmarks = model_landmarks(plan)
    markers = []
    for label, (landmark, z_m) in recorded_markers.items():
        point = RECORDED_POINT.get(landmark, landmark)
        if point not in landmarks:
            raise InputError(None, f"landmarks.{landmark}", f"a model point '{point}' for the recorded "
                             f"marker {label}", sorted(landmarks))
        body, where = landmarks[point]
        markers.append(Marker(name=label, body=body, location_m=_xyz(frames.point(body, where), z_m)))
    markers += [Marker(name=name, body=body, location_m=_xyz(frames.point(body, where)))
                for name, (body, where) in landmarks.items() if name not in recorded_markers]
    return {"bodies": bodies, "joints": joints, "markers": markers}


# ---- a simulation as coordinates --------------------------------------------------------------

def _rotate(angle, xy):
    """Rotate (2,) or (n, 2) vectors counter-clockwise by angle (n,) [rad]."""
    c, s = np.cos(angle), np.sin(angle)
    xy = np.broadcast_to(xy, (len(angle), 2))
    return np.column_stack([c * xy[:, 0] - s * xy[:, 1], s * xy[:, 0] + c * xy[:, 1]])


def _first_turn(angle):
    """The angle shifted by whole turns so that its first value is in (-pi, pi]."""
    return angle - 2 * math.pi * math.ceil((angle[0] - math.pi) / (2 * math.pi))


def coordinates(params, table, /) -> dict:
    """{coordinate: (n,) values} of ``table`` (a simulation table of
    ``params``, every row finite), in the model's joint order: rotations [rad],
    translations [m]. The ground frame is the model's (origin at the first
    contact point at touchdown)."""
    plan = params.plan
    frames = _Frames(plan)
    need = [f"angle_{b}_rad" for b in plan.bodies] + [f"com_{b}_{a}_m" for b in plan.bodies for a in "xy"]
    missing = [c for c in need if c not in table]
    if missing:
        raise InputError(None, missing[0], "a column of the simulation table (model/results_table.py)",
                         "no such column")
    phi = {b: frames.neutral(b) - table[f"angle_{b}_rad"].to_numpy(float) for b in plan.bodies}
    com = {b: table[[f"com_{b}_x_m", f"com_{b}_y_m"]].to_numpy(float) for b in plan.bodies}
    origin = {b: com[b] - _rotate(phi[b], frames.mass_center(b)) for b in plan.bodies}
    root = plan.skeleton[0]
    out = {f"{root}_tilt": _first_turn(phi[root]), f"{root}_tx": origin[root][:, 0], f"{root}_ty": origin[root][:, 1]}
    for joint, (proximal, distal) in plan.joints.items():
        out[coordinate_name(joint)] = _first_turn(phi[distal] - phi[proximal])
    for rider in plan.riders:
        bone = plan.bodies[rider].rides_on
        rest = origin[bone] + _rotate(phi[bone], frames.point(bone, plan.bodies[rider].rest_in_bone_m))
        offset = _rotate(-phi[bone], origin[rider] - rest)
        out[f"{rider}_rz"] = _first_turn(phi[rider] - phi[bone])
        out[f"{rider}_tx"], out[f"{rider}_ty"] = offset[:, 0], offset[:, 1]
    return out


def is_translation(coordinate: str) -> bool:
    return coordinate.endswith(("_tx", "_ty", "_tz"))


def in_file_units(columns: Mapping, /) -> dict:
    """Coordinates as OpenSim's motion files hold them: rotations in degrees, translations in metres."""
    return {name: values if is_translation(name) else np.degrees(values) for name, values in columns.items()}
