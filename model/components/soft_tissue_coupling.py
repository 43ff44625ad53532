"""Soft-tissue coupling: a rider (the wobbling mass) hangs on its bone by two
nonlinear translational spring-dampers (Pain & Challis 2006, Methods, after
Pain & Challis 2001), with the law of docs/model-parameters.md:

For each attachment offset a along the rider's axis from its COM, the rider
point P_s = C_s + a e_s and the bone anchor P_b = C_b + r_al e_b + r_tr n_b +
a e_b, with r = the rider's ``rest_in_bone_m``; d = P_s - P_b resolved in the
bone frame (d_ax = d.e_b, d_tr = d.n_b), so d = 0 at rest. Per direction
f = k1 d + k3 d^3 + c d', where d' is the time derivative of the bone-frame
component. The rider gets F = -(f_ax e_b + f_tr n_b) at P_s; the bone gets -F
at P_b and the couple that makes the pair's net moment zero. This force system
is exactly -dV/dq for V = sum(1/2 k1 d^2 + 1/4 k3 d^4) plus dampers
dissipating c d'^2.
"""
from __future__ import annotations

from dataclasses import dataclass

from numba import njit

from model.components.packing import Component, PackedComponent
from model.errors import ParameterError
from model.validation import mapping, number, only_keys

KIND = 2
_LAW_KEYS = ("k1_n_per_m", "k3_n_per_m3", "c_n_s_per_m")


@dataclass(frozen=True)
class SpringDamperLaw:
    """f = k1 d + k3 d^3 + c d' [N]."""

    k1_n_per_m: float
    k3_n_per_m3: float
    c_n_s_per_m: float

    @classmethod
    def from_mapping(cls, value, path: str) -> "SpringDamperLaw":
        value = mapping(value, path)
        only_keys(value, path, _LAW_KEYS, required=("k1_n_per_m",))
        return cls(number(value["k1_n_per_m"], f"{path}.k1_n_per_m", sign="non-negative"),
                   number(value.get("k3_n_per_m3", 0.0), f"{path}.k3_n_per_m3", sign="non-negative"),
                   number(value.get("c_n_s_per_m", 0.0), f"{path}.c_n_s_per_m", sign="non-negative"))

    def to_mapping(self) -> dict:
        return {k: getattr(self, k) for k in _LAW_KEYS}


@dataclass(frozen=True)
class SoftTissueCoupling(Component):
    label: str
    body: str                                   # the rider it holds on its bone
    axial: SpringDamperLaw
    transverse: SpringDamperLaw
    attachments_along_m: tuple | None = None    # None: the bone's upper and lower end offsets
    type_name = "soft_tissue_coupling"

    @classmethod
    def from_mapping(cls, value, path: str, *, label: str, plan) -> "SoftTissueCoupling":
        value = mapping(value, path)
        only_keys(value, path, ("type", "body", "attachments_along_m", "axial", "transverse"),
                  required=("body", "axial", "transverse"))
        if value["body"] not in plan.riders:
            raise ParameterError(f"{path}.body", f"a rider (a body with rides_on), one of {list(plan.riders)}",
                                 repr(value["body"]))
        attachments = value.get("attachments_along_m")
        if attachments is not None:
            if not isinstance(attachments, (list, tuple)) or len(attachments) != 2:
                raise ParameterError(f"{path}.attachments_along_m", "null or a list of two offsets [m]",
                                     repr(attachments))
            attachments = tuple(number(a, f"{path}.attachments_along_m[{i}]")
                                for i, a in enumerate(attachments))
            if attachments[0] == attachments[1]:
                raise ParameterError(f"{path}.attachments_along_m", "two different offsets", attachments)
        return cls(label=label, body=value["body"],
                   axial=SpringDamperLaw.from_mapping(value["axial"], f"{path}.axial"),
                   transverse=SpringDamperLaw.from_mapping(value["transverse"], f"{path}.transverse"),
                   attachments_along_m=attachments)

    def to_mapping(self) -> dict:
        return {"type": self.type_name, "body": self.body,
                "attachments_along_m": None if self.attachments_along_m is None else list(self.attachments_along_m),
                "axial": self.axial.to_mapping(), "transverse": self.transverse.to_mapping()}

    def pack(self, assembly) -> PackedComponent | None:
        rider = assembly.params.bodies[self.body]
        if rider.rides_on in assembly.welded:
            return None                         # welded in this variant
        bone = assembly.params.bodies[rider.rides_on]
        along = self.attachments_along_m or (bone.upper_end_along_m, bone.lower_end_along_m)
        return PackedComponent(
            kind=KIND, label=self.label,
            params=(float(assembly.locate(bone.name)[0]), float(assembly.locate(self.body)[0]), along[0], along[1],
                    *rider.rest_in_bone_m,
                    self.axial.k1_n_per_m, self.axial.k3_n_per_m3, self.axial.c_n_s_per_m,
                    self.transverse.k1_n_per_m, self.transverse.k3_n_per_m3, self.transverse.c_n_s_per_m),
            couples=(bone.name, self.body))


@njit(cache=True, error_model="numpy", inline="always")
def kernel(p, t, pos, vel, xs, wrench, dxs, out):
    bone = int(p[0])
    soft = int(p[1])
    rest_ax, rest_tr = p[4], p[5]
    ebx, eby = pos[bone, 3], pos[bone, 4]          # sin, cos of the angles (kernel_tools)
    nbx, nby = eby, -ebx
    esx, esy = pos[soft, 3], pos[soft, 4]
    nsx, nsy = esy, -esx
    wb, ws = vel[bone, 2], vel[soft, 2]
    energy = 0.0
    power = 0.0
    for k in range(2):
        a = p[2 + k]
        # the bone anchor in the bone frame: (rest_ax + a, rest_tr) from the bone COM
        anchor_ax = rest_ax + a
        dx = pos[soft, 0] + a * esx - pos[bone, 0] - anchor_ax * ebx - rest_tr * nbx
        dy = pos[soft, 1] + a * esy - pos[bone, 1] - anchor_ax * eby - rest_tr * nby
        # relative velocity of the attachment points (de/dtheta = n, dn/dtheta = -e)
        ux = vel[soft, 0] + ws * a * nsx - vel[bone, 0] - wb * anchor_ax * nbx + wb * rest_tr * ebx
        uy = vel[soft, 1] + ws * a * nsy - vel[bone, 1] - wb * anchor_ax * nby + wb * rest_tr * eby
        d_ax = dx * ebx + dy * eby
        d_tr = dx * nbx + dy * nby
        rate_ax = ux * ebx + uy * eby + wb * d_tr
        rate_tr = ux * nbx + uy * nby - wb * d_ax
        f_ax = p[6] * d_ax + p[7] * d_ax ** 3 + p[8] * rate_ax
        f_tr = p[9] * d_tr + p[10] * d_tr ** 3 + p[11] * rate_tr
        fx = -(f_ax * ebx + f_tr * nbx)
        fy = -(f_ax * eby + f_tr * nby)
        # rider: F at P_s (moment arm derivative a n_s)
        wrench[soft, 0] += fx
        wrench[soft, 1] += fy
        wrench[soft, 2] += a * (fx * nsx + fy * nsy)
        # bone: -F at P_b (moment arm derivative anchor_ax n_b - rest_tr e_b) plus the
        # couple -(F_x d_y - F_y d_x) that makes the pair's net moment zero
        wrench[bone, 0] -= fx
        wrench[bone, 1] -= fy
        wrench[bone, 2] += (-anchor_ax * (fx * nbx + fy * nby) + rest_tr * (fx * ebx + fy * eby)
                            - (fx * dy - fy * dx))
        energy += (0.5 * p[6] * d_ax ** 2 + 0.25 * p[7] * d_ax ** 4
                   + 0.5 * p[9] * d_tr ** 2 + 0.25 * p[10] * d_tr ** 4)
        power -= p[8] * rate_ax ** 2 + p[11] * rate_tr ** 2
    return energy, power
