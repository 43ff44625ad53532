"""Bodies, joints, force elements and touchdown state built from a parameter set.

Written only from docs/model-parameters.md (the model contract), independently of
the production model in ``model/``. Everything here is plain data; the dynamics
live in :mod:`reference_model.dynamics`.

Body-frame points are ``(along_m, transverse_m)`` from the body's centre of mass:
``P = C + along·e(θ) + transverse·n(θ)`` with ``e = (sin θ, cos θ)`` (upper end to
lower end) and ``n = (cos θ, −sin θ)``, θ clockwise from the vertical [rad].
A body of the system is one body of the parameter set, or (merged rigid
variant) a bone with its riders; ``System.parts`` says which.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class Body:
    name: str
    mass_kg: float
    inertia_kg_m2: float


@dataclass(frozen=True)
class Joint:
    """Point ``proximal_point`` of body ``proximal`` coincides with point
    ``distal_point`` of body ``distal``. A revolute joint, or (with ``weld``)
    a rider glued to its bone at rest, which also keeps their angles equal."""
    name: str
    proximal: int
    proximal_point: tuple
    distal: int
    distal_point: tuple
    weld: bool = False


@dataclass(frozen=True)
class Coupling:
    name: str
    bone: int
    rider: int
    rest: tuple           # the rider's COM at rest in the bone frame, from the bone COM [m]
    attachments_along_m: tuple
    axial: tuple          # (k1 [N/m], k3 [N/m^3], c [N s/m])
    transverse: tuple


@dataclass(frozen=True)
class TorqueGenerator:
    joint: str
    proximal: int
    distal: int
    stiffness_n_m_per_rad: float
    damping_n_m_s_per_rad: float
    initial_torque_n_m: float
    reference_angle_rad: float | None   # None: the joint angle at touchdown
    onset_s: float
    activation_ramp_s: float = 0.0      # A(t) = p + (1 - p) S(t / T) while t < T, S(s) = 3 s^2 - 2 s^3
    activation_at_touchdown: float = 1.0


@dataclass(frozen=True)
class Contact:
    name: str
    body: int
    point: tuple
    normal: tuple         # (a, b, c, d) of F = a x^b + c x^d xdot
    mu: float
    stiffness_n_per_m: float
    damping_n_s_per_m: float
    bottoming: tuple = (0.0, 2.0, 0.0)      # (k_b [N/m^p], p, x_b [m]): + k_b (x - x_b)^p beyond x_b
    hysteresis: tuple = (0.0, 0.05)         # (h, v [m/s]): elastic part x (1 - h (1 - tanh(xdot / v)) / 2)
    gap_m: float = 0.0                      # the sole this far above the point: it touches at height -gap
    share: float = 1.0                      # every force of the law times this (one foot of two)


@dataclass(frozen=True)
class System:
    bodies: tuple
    joints: tuple         # revolute joints first (their multipliers are the joint forces), then welds
    couplings: tuple
    torques: tuple
    contacts: tuple
    gravity_m_per_s2: float
    parts: dict           # system body index -> the parameter-set bodies it is made of
    frame: dict           # parameter-set body -> (system body, its COM in that body's frame)


def upper_end(spec) -> tuple:
    return (-(spec["length_m"] / 2 - spec["com_above_midpoint_m"]), 0.0)


def lower_end(spec) -> tuple:
    return (spec["length_m"] / 2 + spec["com_above_midpoint_m"], 0.0)


def _law(spec) -> tuple:
    return (float(spec["k1_n_per_m"]), float(spec.get("k3_n_per_m3", 0.0)), float(spec["c_n_s_per_m"]))


def _welded_bones(params, variant, skeleton) -> list:
    if "variants" in params:
        return list(params["variants"][variant])
    # the contract's defaults: rigid welds every rider, rigid_legs all but the root's
    root = next(b for b in skeleton if "parent" not in params["bodies"][b])
    return {"wobbling": [], "rigid": list(skeleton), "rigid_legs": [b for b in skeleton if b != root]}[variant]


def build_system(params: dict, /, *, variant: str, rigid_method: str = "merge") -> System:
    """The bodies and force elements of one variant.

    ``rigid_method`` says how a welded rider is made: ``"merge"`` (the bone and
    its riders one composite body, as the contract states) or ``"weld"`` (kept
    as separate bodies held together by weld constraints: an independent check
    of the merge).
    """
    specs = params["bodies"]
    skeleton = [name for name, s in specs.items() if "rides_on" not in s]
    riders_of = {b: [r for r, s in specs.items() if s.get("rides_on") == b] for b in skeleton}
    welded = _welded_bones(params, variant, skeleton)
    bodies, parts, frame, welds = [], {}, {}, []
    for bone in skeleton:
        group = [bone] + riders_of[bone] if bone in welded and rigid_method == "merge" else [bone]
        # the composite COM, in the bone frame from the bone COM: mass-weighted rest positions
        rests = {name: np.array(specs[name].get("rest_in_bone_m", (0.0, 0.0)), dtype=float) for name in group}
        mass = sum(specs[name]["mass_kg"] for name in group)
        centre = sum(specs[name]["mass_kg"] * rests[name] for name in group) / mass
        inertia = sum(specs[name]["moment_of_inertia_kg_m2"] + specs[name]["mass_kg"] * float(
            (rests[name] - centre) @ (rests[name] - centre)) for name in group)
        index = len(bodies)
        bodies.append(Body(bone, mass, inertia))
        parts[index] = tuple(group)
        frame.update({name: (index, tuple(rests[name] - centre)) for name in group})
        for rider in riders_of[bone]:
            if rider not in group:
                frame[rider] = (len(bodies), (0.0, 0.0))
                parts[len(bodies)] = (rider,)
                bodies.append(Body(rider, specs[rider]["mass_kg"], specs[rider]["moment_of_inertia_kg_m2"]))
                if bone in welded:
                    welds.append((bone, rider))

    def at(name, point) -> tuple:
        """(system body, the point in its frame) of a point of a parameter-set body."""
        index, offset = frame[name]
        return index, (point[0] + offset[0], point[1] + offset[1])

    joints = []
    for child in skeleton:
        spec = specs[child]
        if "parent" in spec:
            distal = at(child, tuple(spec["joint_in_body_m"]) if spec.get("joint_in_body_m") else upper_end(spec))
            joints.append(Joint(spec["joint"], *at(spec["parent"], lower_end(specs[spec["parent"]])), *distal))
    for bone, rider in welds:
        joints.append(Joint(f"weld_{rider}", *at(bone, tuple(specs[rider].get("rest_in_bone_m", (0.0, 0.0)))),
                            *at(rider, (0.0, 0.0)), weld=True))

    couplings, torques, contacts = [], [], []
    deg = 180.0 / math.pi   # per-degree -> per-radian
    joint_bodies = {specs[c]["joint"]: (specs[c]["parent"], c) for c in skeleton if "parent" in specs[c]}
    for label, comp in params["components"].items():
        kind = comp["type"]
        if kind == "soft_tissue_coupling":
            rider = comp["body"]
            bone = specs[rider]["rides_on"]
            if bone in welded:
                continue
            along = comp.get("attachments_along_m")
            along = (upper_end(specs[bone])[0], lower_end(specs[bone])[0]) if along is None else tuple(along)
            couplings.append(Coupling(label, frame[bone][0], frame[rider][0],
                                      tuple(float(r) for r in specs[rider].get("rest_in_bone_m", (0.0, 0.0))),
                                      tuple(float(a) for a in along), _law(comp["axial"]), _law(comp["transverse"])))
        elif kind == "torque_generator":
            proximal, distal = joint_bodies[comp["joint"]]
            ref = comp.get("reference_angle_deg")
            torques.append(TorqueGenerator(
                comp["joint"], frame[proximal][0], frame[distal][0],
                float(comp["stiffness_n_m_per_deg"]) * deg, float(comp["damping_n_m_s_per_deg"]) * deg,
                float(comp.get("initial_torque_n_m", 0.0)),
                None if ref is None else math.radians(float(ref)), float(comp.get("onset_s", 0.0)),
                float(comp.get("activation_ramp_s", 0.0)), float(comp.get("activation_at_touchdown", 1.0))))
        elif kind == "contact":
            n, fr = comp["normal"], comp["friction"]
            bottom, hyst = comp.get("bottoming") or {}, comp.get("hysteresis") or {}
            contacts.append(Contact(label, *at(comp["body"], tuple(specs[comp["body"]]["points"][comp["point"]])),
                                    (float(n["a"]), float(n["b"]), float(n["c"]), float(n["d"])),
                                    float(fr["mu"]), float(fr["stiffness_n_per_m"]), float(fr["damping_n_s_per_m"]),
                                    (float(bottom.get("stiffness", 0.0)), float(bottom.get("exponent", 2.0)),
                                     float(bottom.get("onset_m", 0.0))),
                                    (float(hyst.get("fraction", 0.0)), float(hyst.get("rate_scale_m_per_s", 0.05))),
                                    float(comp.get("gap_m", 0.0)), float(comp.get("force_share", 1.0))))
        else:
            raise ValueError(f"unknown component type {kind!r}")
    return System(tuple(bodies), tuple(joints), tuple(couplings), tuple(torques), tuple(contacts),
                  float(params["gravity_m_per_s2"]), parts, frame)


def axis(theta: float) -> np.ndarray:
    return np.array([math.sin(theta), math.cos(theta)])


def transverse(theta: float) -> np.ndarray:
    return np.array([math.cos(theta), -math.sin(theta)])


def local_to_lab(centre, theta, point) -> np.ndarray:
    return np.asarray(centre) + point[0] * axis(theta) + point[1] * transverse(theta)


def spin(omega: float, r) -> np.ndarray:
    """Velocity of a point at lab offset r on a body turning clockwise at omega: de/dθ = n."""
    return omega * np.array([r[1], -r[0]])


def touchdown_state(system: System, params: dict, /) -> tuple:
    """Positions q0 = (x, y, θ) per system body and velocities v0 at touchdown.

    Every parameter-set body is placed first: the root at the origin, the
    chain down through the joints at the given angles, riders at their rest
    point on their bone with its angle. Then all is shifted so that the lowest
    ``first_contact`` point is at the origin. Velocities: the given angular
    velocities, each body's COM moving with the chain (riders with their rest
    point), plus one common velocity that gives the whole-body COM the asked
    velocity. A system body takes the mass-weighted COM and velocity of its parts.
    """
    initial, specs = params["initial"], params["bodies"]
    angles = {k: math.radians(float(v)) for k, v in initial["angles_deg"].items()}
    omega = {k: math.radians(float(v)) for k, v in initial.get("angular_velocities_deg_per_s", {}).items()}
    centre, velocity, theta, rate = {}, {}, {}, {}
    chain = [name for name, s in specs.items() if "rides_on" not in s and "parent" not in s]
    while True:
        children = [n for n, s in specs.items() if s.get("parent") == chain[-1]]
        if not children:
            break
        chain += children
    for name in chain:
        spec = specs[name]
        theta[name], rate[name] = angles[name], omega.get(name, 0.0)
        if "parent" not in spec:
            centre[name], velocity[name] = np.zeros(2), np.zeros(2)
            continue
        parent = spec["parent"]
        joint = local_to_lab(centre[parent], theta[parent], lower_end(specs[parent]))
        joint_velocity = velocity[parent] + spin(rate[parent], joint - centre[parent])
        in_child = tuple(spec["joint_in_body_m"]) if spec.get("joint_in_body_m") else upper_end(spec)
        centre[name] = joint - (local_to_lab(np.zeros(2), theta[name], in_child))
        velocity[name] = joint_velocity + spin(rate[name], centre[name] - joint)
    for name, spec in specs.items():
        if "rides_on" in spec:
            bone = spec["rides_on"]
            theta[name], rate[name] = theta[bone], rate[bone]
            centre[name] = local_to_lab(centre[bone], theta[bone], spec.get("rest_in_bone_m", (0.0, 0.0)))
            velocity[name] = velocity[bone] + spin(rate[bone], centre[name] - centre[bone])
    first = initial["first_contact"]
    first = [first] if isinstance(first, str) else first
    owner = {point: name for name, s in specs.items() for point in s.get("points", {})}
    lowest = min((local_to_lab(centre[owner[p]], theta[owner[p]], specs[owner[p]]["points"][p]) for p in first),
                 key=lambda position: position[1])
    total = sum(s["mass_kg"] for s in specs.values())
    momentum = sum(specs[name]["mass_kg"] * velocity[name] for name in specs)
    if "com_velocity_m_per_s" in initial:
        wanted = np.array(initial["com_velocity_m_per_s"], dtype=float)
    else:
        wanted = np.array([0.0, -math.sqrt(2.0 * system.gravity_m_per_s2 * float(initial["drop_height_m"]))])
    common = wanted - momentum / total
    n = len(system.bodies)
    q, v = np.zeros(3 * n), np.zeros(3 * n)
    for index, names in system.parts.items():
        masses = np.array([specs[name]["mass_kg"] for name in names])
        q[3 * index:3 * index + 2] = masses @ np.array([centre[name] - lowest for name in names]) / masses.sum()
        v[3 * index:3 * index + 2] = masses @ np.array([velocity[name] + common for name in names]) / masses.sum()
        q[3 * index + 2], v[3 * index + 2] = theta[names[0]], rate[names[0]]
    return q, v
