"""Turn a parameter set and a variant into the bodies, generalized coordinates
and touchdown state the equations of motion work on.

Bodies of the equations: the skeleton chain, base first (the base is the
chain's far end from the root: the foot, where the ground acts), each merged
with the riders welded to it in this variant, then one free planar body per
rider that is not welded. Generalized coordinates q = [base COM x, y, chain
angles (base first), then x, y, angle of each free rider] (15 for the seed's
wobbling variant). Angles from the vertical, clockwise positive (contract in
docs/model-parameters.md).

Welding: a bone and its riders become one composite body that carries the
bone's name: mass sum, COM at the mass-weighted position (shifted from the
bone COM by sum(m_s r_s) / M in the bone frame, r_s the riders' rest offsets),
moment of inertia by the parallel-axis theorem. ``locate`` re-expresses any
point of the bone or its riders about that COM. With every r_s = 0 the
composite COM is the bone COM and I = I_bone + sum(I_s).

Touchdown: the angles imposed, the lowest of the ``first_contact`` points at
the origin, every other contact point at or above the ground; the skeleton
turns at the given angular velocities and the base moves so that the
whole-body COM (riders included) has the given velocity; riders rest on their
bones (d = 0, d' = 0).
"""
from __future__ import annotations

import math
import threading
from collections import OrderedDict
from dataclasses import dataclass

import numpy as np

from model.errors import ParameterError
from model.parameters import ModelParameters

# a contact point this far below the ground at touchdown is rounding, not a mistake
_GROUND_TOLERANCE_M = 1e-9
# assemblies kept for reuse (``assembly_of``): a fit's trials and variants, and a diagnosis's few body plans
_CACHED_ASSEMBLIES = 32


@dataclass(frozen=True)
class Body:
    """A body of the equations of motion (a composite, a lone skeleton body or a free rider)."""

    name: str
    mass_kg: float
    moment_of_inertia_kg_m2: float


def unit_axis(angle_rad: float) -> np.ndarray:
    """e(theta) = (sin, cos): upper end -> lower end."""
    return np.array([math.sin(angle_rad), math.cos(angle_rad)])


def unit_transverse(angle_rad: float) -> np.ndarray:
    """n(theta) = e(theta + 90 deg) = (cos, -sin)."""
    return np.array([math.cos(angle_rad), -math.sin(angle_rad)])


def _lower_end_to_joint(body) -> tuple[float, float]:
    """From a chain body's lower end (its child's joint) to its joint to the parent, in its frame [m]."""
    if body.joint_in_body_m is None:
        return (-body.length_m, 0.0)            # the upper end, one length up the axis
    return (body.joint_in_body_m[0] - body.lower_end_along_m, body.joint_in_body_m[1])


class Assembly:
    """Bodies, coordinates and touchdown state of one variant (read-only after build)."""

    def __init__(self, params: ModelParameters, variant: str):
        if variant not in params.variants:
            raise ParameterError("variant", f"one of {list(params.variants)}", repr(variant))
        self.params = params
        self.variant = variant
        self.welded = frozenset(params.variants[variant])
        plan = params.plan
        self.chain_names = plan.skeleton[::-1]          # base first
        # every body of the parameter set -> (index of the body of the equations that
        # carries it, its COM in that body's frame [along, transverse] [m])
        self.placement = {}
        self.chain = [self._composite(name, index) for index, name in enumerate(self.chain_names)]
        self.free = []
        for bone in self.chain_names:
            if bone not in self.welded:
                for name in plan.riders_of(bone):
                    rider = plan.bodies[name]
                    self.placement[name] = (len(self.chain) + len(self.free), 0.0, 0.0)
                    self.free.append(Body(name, rider.mass_kg, rider.moment_of_inertia_kg_m2))
        self.bodies = self.chain + self.free
        self.body_names = tuple(b.name for b in self.bodies)
        self.n_chain = len(self.chain)
        self.n_coordinates = 2 + self.n_chain + 3 * len(self.free)
        base = self.chain_names[0]
        self.coordinate_names = ((f"{base}_x_m", f"{base}_y_m")
                                 + tuple(f"angle_{b.name}_rad" for b in self.chain)
                                 + tuple(f"{b.name}_{c}" for b in self.free for c in ("x_m", "y_m", "angle_rad")))
        # joint between chain bodies k and k + 1 (the joint reactions come in this order)
        self.joint_names = tuple(plan.bodies[name].joint for name in self.chain_names[:-1])
        self.chain_vectors = self._chain_vectors()
        self._vectors = self.chain_vectors.tolist()
        self.q0, self.qd0 = self._initial_state()
        self._initial_coms = self.chain_positions(self.q0)

    def _composite(self, name: str, index: int) -> Body:
        plan = self.params.plan
        bone = plan.bodies[name]
        riders = [plan.bodies[r] for r in plan.riders_of(name)] if name in self.welded else []
        mass = bone.mass_kg
        for rider in riders:
            mass += rider.mass_kg
        shift = [sum(r.mass_kg * r.rest_in_bone_m[k] for r in riders) / mass for k in (0, 1)]
        inertia = bone.moment_of_inertia_kg_m2 + bone.mass_kg * (shift[0] ** 2 + shift[1] ** 2)
        for rider in riders:      # parallel axes: each part about the composite COM
            offset = (rider.rest_in_bone_m[0] - shift[0], rider.rest_in_bone_m[1] - shift[1])
            inertia += rider.moment_of_inertia_kg_m2 + rider.mass_kg * (offset[0] ** 2 + offset[1] ** 2)
            self.placement[rider.name] = (index, *offset)
        self.placement[name] = (index, -shift[0], -shift[1])
        return Body(name, mass, inertia)

    def locate(self, body: str, along_m: float = 0.0, transverse_m: float = 0.0) -> tuple:
        """(index, along, transverse): a point of a parameter-set body, given in
        that body's frame, in the frame of the body of the equations carrying it."""
        index, com_along, com_transverse = self.placement[body]
        return index, along_m + com_along, transverse_m + com_transverse

    def _chain_vectors(self) -> np.ndarray:
        """vec[i, j] = [along, transverse] in chain body j's frame; the COM of
        chain body i is C_base + sum_j vec[i, j] expressed with body j's axes."""
        n = self.n_chain
        bodies = [self.params.bodies[name] for name in self.chain_names]
        vec = np.zeros((n, n, 2))
        for i in range(1, n):
            vec[i, 0] = self.locate(self.chain_names[0], *bodies[0].joint_point_m)[1:]   # base COM -> joint
            for j in range(1, i):
                vec[i, j] = _lower_end_to_joint(bodies[j])
            _, along, transverse = self.locate(self.chain_names[i], bodies[i].lower_end_along_m, 0.0)
            vec[i, i] = (-along, -transverse)                                            # joint -> COM
        return vec

    def chain_positions(self, q) -> np.ndarray:
        """COM positions of the chain bodies for coordinates q [m] (n_chain, 2)."""
        return np.array([self._chain_com(q, i) for i in range(self.n_chain)]).reshape(self.n_chain, 2)

    def _chain_com(self, q, index: int) -> tuple[float, float]:
        """COM x, y of chain body ``index`` for coordinates q [m] (scalar arithmetic: the touchdown
        state asks for a handful of points, where small numpy arrays cost more than the sums)."""
        x, y = float(q[0]), float(q[1])
        for j in range(index + 1):
            along, transverse = self._vectors[index][j]
            s, c = math.sin(q[2 + j]), math.cos(q[2 + j])
            x += along * s + transverse * c          # along*e + transverse*n
            y += along * c - transverse * s
        return x, y

    def _resting_point(self, body: str, along_m: float, transverse_m: float) -> tuple:
        """A point of a parameter-set body as a point of a chain body, with every free
        rider at rest on its bone (same angle, COM at rest_in_bone_m)."""
        if self.placement[body][0] >= self.n_chain:
            rider = self.params.bodies[body]
            body, along_m, transverse_m = (rider.rides_on, along_m + rider.rest_in_bone_m[0],
                                           transverse_m + rider.rest_in_bone_m[1])
        return self.locate(body, along_m, transverse_m)

    def _lab_point(self, q, index: int, along_m: float, transverse_m: float) -> np.ndarray:
        theta = q[2 + index]
        s, c = math.sin(theta), math.cos(theta)
        x, y = self._chain_com(q, index)
        return np.array([x + along_m * s + transverse_m * c, y + along_m * c - transverse_m * s])

    def _chain_point_velocity(self, q, qd, index: int, along_m: float, transverse_m: float) -> np.ndarray:
        """Lab velocity of a point of chain body ``index`` (in its frame) for rates qd [m/s]."""
        vx, vy = float(qd[0]), float(qd[1])
        arms = [tuple(self._vectors[index][j]) for j in range(index)] + [
            (self._vectors[index][index][0] + along_m, self._vectors[index][index][1] + transverse_m)]
        for j, (along, transverse) in enumerate(arms):
            # d(along e + transverse n)/d theta = along n - transverse e, e = (sin, cos), n = (cos, -sin)
            s, c = math.sin(q[2 + j]), math.cos(q[2 + j])
            vx += qd[2 + j] * (along * c - transverse * s)
            vy += qd[2 + j] * (along * -s - transverse * c)
        return np.array([vx, vy])

    def _initial_state(self):
        p = self.params
        plan = p.plan
        n = self.n_chain
        q = np.zeros(self.n_coordinates)
        qd = np.zeros(self.n_coordinates)
        q[2:2 + n] = [p.initial.angles_rad[name] for name in self.chain_names]

        def height_and_position(point):
            body, (along, transverse) = plan.point(point)
            position = self._lab_point(q, *self._resting_point(body, along, transverse))
            return position[1], position

        first = min(p.initial.first_contact, key=lambda point: height_and_position(point)[0])
        q[0:2] -= height_and_position(first)[1]
        for point in dict.fromkeys(point for c in p.components for point in c.ground_points):
            height = height_and_position(point)[0]
            if height < -_GROUND_TOLERANCE_M:
                raise ParameterError("initial.first_contact", f"every other contact point at or above the ground "
                                     f"when {first} touches", f"{point} {-1000 * height:.1f} mm below")
        qd[2:2 + n] = [p.initial.angular_velocities_rad_per_s[name] for name in self.chain_names]
        rider_rest = [self._resting_point(b.name, 0.0, 0.0) for b in self.free]
        # momentum with the base at rest, then the base velocity that gives the COM its velocity
        momentum = np.zeros(2)
        for i, body in enumerate(self.chain):
            momentum += body.mass_kg * self._chain_point_velocity(q, qd, i, 0.0, 0.0)
        for body, rest in zip(self.free, rider_rest):
            momentum += body.mass_kg * self._chain_point_velocity(q, qd, *rest)
        total_mass = sum(b.mass_kg for b in self.bodies)
        qd[0:2] = np.array(p.initial.com_velocity(p.gravity_m_per_s2)) - momentum / total_mass
        for k, rest in enumerate(rider_rest):
            start = 2 + n + 3 * k
            q[start:start + 2] = self._lab_point(q, *rest)
            q[start + 2] = q[2 + rest[0]]
            qd[start:start + 2] = self._chain_point_velocity(q, qd, *rest)
            qd[start + 2] = qd[2 + rest[0]]
        return q, qd

    def initial_point(self, body: str, along_m: float, transverse_m: float) -> np.ndarray:
        """Lab position at touchdown of a point of a parameter-set body, in its frame [m]."""
        index, along, transverse = self.locate(body, along_m, transverse_m)
        if index < self.n_chain:
            com, theta = self._initial_coms[index], self.q0[2 + index]
        else:
            start = 2 + self.n_chain + 3 * (index - self.n_chain)
            com, theta = self.q0[start:start + 2], self.q0[start + 2]
        return com + along * unit_axis(theta) + transverse * unit_transverse(theta)


_assemblies: OrderedDict = OrderedDict()
_assemblies_lock = threading.Lock()


def _initial_key(initial) -> tuple:
    return (tuple(initial.angles_rad.items()), tuple(initial.angular_velocities_rad_per_s.items()),
            initial.first_contact, initial.com_velocity_m_per_s, initial.drop_height_m)


def assembly_of(params: ModelParameters, variant: str) -> Assembly:
    """``Assembly(params, variant)``, reused for a set that differs from one built before only in
    its components' constants (a fit's and a diagnosis's candidate sets: model.addresses.updated
    keeps the body plan and variants of the set it starts from). What an assembly reads is the
    key: the body plan and variants (the same objects), gravity, the touchdown state (by value)
    and the components' ground points (the touchdown check). Saves about 0.15 ms a landing, half
    of ``pack``. The cache holds the plan it was built from, so an id cannot be reused while cached."""
    key = (id(params.plan), id(params.variants), variant, params.gravity_m_per_s2, _initial_key(params.initial),
           tuple(point for c in params.components for point in c.ground_points))
    with _assemblies_lock:
        hit = _assemblies.get(key)
        if hit is not None and hit[0] is params.plan and hit[1] is params.variants:
            _assemblies.move_to_end(key)
            return hit[2]
    built = Assembly(params, variant)
    with _assemblies_lock:
        _assemblies[key] = (params.plan, params.variants, built)
        while len(_assemblies) > _CACHED_ASSEMBLIES:
            _assemblies.popitem(last=False)
    return built
