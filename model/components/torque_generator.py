"""Torque generator at a joint: a rotational spring-damper with an initial torque.

tau = A(t) [tau0 - k (theta - theta_ref) - c dtheta/dt], zero before ``onset_s``, with
theta the joint angle (distal minus proximal body angle, clockwise +; the
proximal body is the joint's parent in the body plan); tau acts clockwise on
the distal body and -tau on the proximal body
(docs/model-parameters.md). Stiffness and damping are read in the seed's
Table-3 units (N m/deg, N m s/deg; Pain & Challis 2006, Table 3) and kept in SI.

Activation A(t) = p + (1 - p) S(t / T) for t < T, else 1, with S(s) = 3 s^2 - 2 s^3
(a smooth step: its slope is zero at both ends, so the integrator meets no
kink): the torque reaches full strength only T = ``activation_ramp_s`` after
touchdown (electromechanical delay), starting from the fraction p =
``activation_at_touchdown`` (pre-activation). T = 0 (the default): A = 1.

Stretch reflex (off by default, model/library/stretch_reflex.py): a torque
-G z added from touchdown, z the joint's angular velocity delayed by
``reflex_delay_s`` D, the delay approximated by two first-order lags of D/2
each (z1' = (dtheta/dt - z1) / (D/2), z' = (z1 - z) / (D/2), both zero at
touchdown, so the reflex answers only the rotation after contact). Its two
states exist only when the gain G = ``reflex_gain_n_m_s_per_rad`` > 0, so the
base integrates exactly as before.

Energy: the spring part stores 1/2 k (theta - theta_ref)^2; tau0 (active torque),
the damper, the reflex and the torque missing while A < 1 are non-conservative.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

from numba import njit

from model.components.packing import Component, PackedComponent
from model.errors import ParameterError
from model.validation import mapping, number, only_keys, optional_number

KIND = 1
_KEYS = ("type", "joint", "stiffness_n_m_per_deg", "damping_n_m_s_per_deg", "initial_torque_n_m",
         "reference_angle_deg", "onset_s", "activation_ramp_s", "activation_at_touchdown",
         "reflex_gain_n_m_s_per_rad", "reflex_delay_s")


@dataclass(frozen=True)
class TorqueGenerator(Component):
    label: str
    joint: str
    stiffness_n_m_per_rad: float
    damping_n_m_s_per_rad: float
    initial_torque_n_m: float = 0.0
    reference_angle_rad: float | None = None    # None: the joint angle at touchdown
    onset_s: float = 0.0
    activation_ramp_s: float = 0.0              # T [s]; 0: full strength from touchdown
    activation_at_touchdown: float = 1.0        # p [-], the fraction of the torque present at touchdown
    reflex_gain_n_m_s_per_rad: float = 0.0      # G; 0: no reflex (and no states)
    reflex_delay_s: float = 0.03                # D
    type_name = "torque_generator"

    @classmethod
    def from_mapping(cls, value, path: str, *, label: str, plan) -> "TorqueGenerator":
        value = mapping(value, path)
        only_keys(value, path, _KEYS, required=("joint", "stiffness_n_m_per_deg", "damping_n_m_s_per_deg"))
        if value["joint"] not in plan.joints:
            raise ParameterError(f"{path}.joint", f"a joint of the body plan, one of {list(plan.joints)}",
                                 repr(value["joint"]))
        per_deg = 180.0 / math.pi
        reference = optional_number(value.get("reference_angle_deg"), f"{path}.reference_angle_deg")
        fraction = number(value.get("activation_at_touchdown", 1.0), f"{path}.activation_at_touchdown",
                          sign="non-negative")
        if fraction > 1.0:
            raise ParameterError(f"{path}.activation_at_touchdown", "a fraction from 0 to 1", fraction)
        return cls(
            label=label, joint=value["joint"],
            stiffness_n_m_per_rad=per_deg * number(value["stiffness_n_m_per_deg"],
                                                   f"{path}.stiffness_n_m_per_deg", sign="non-negative"),
            damping_n_m_s_per_rad=per_deg * number(value["damping_n_m_s_per_deg"],
                                                   f"{path}.damping_n_m_s_per_deg", sign="non-negative"),
            initial_torque_n_m=number(value.get("initial_torque_n_m", 0.0), f"{path}.initial_torque_n_m"),
            reference_angle_rad=None if reference is None else math.radians(reference),
            onset_s=number(value.get("onset_s", 0.0), f"{path}.onset_s", sign="non-negative"),
            activation_ramp_s=number(value.get("activation_ramp_s", 0.0), f"{path}.activation_ramp_s",
                                     sign="non-negative"),
            activation_at_touchdown=fraction,
            reflex_gain_n_m_s_per_rad=number(value.get("reflex_gain_n_m_s_per_rad", 0.0),
                                             f"{path}.reflex_gain_n_m_s_per_rad", sign="non-negative"),
            reflex_delay_s=number(value.get("reflex_delay_s", 0.03), f"{path}.reflex_delay_s", sign="positive"),
        )

    def to_mapping(self) -> dict:
        per_rad = math.pi / 180.0
        return {"type": self.type_name, "joint": self.joint,
                "stiffness_n_m_per_deg": self.stiffness_n_m_per_rad * per_rad,
                "damping_n_m_s_per_deg": self.damping_n_m_s_per_rad * per_rad,
                "initial_torque_n_m": self.initial_torque_n_m,
                "reference_angle_deg": (None if self.reference_angle_rad is None
                                        else math.degrees(self.reference_angle_rad)),
                "onset_s": self.onset_s, "activation_ramp_s": self.activation_ramp_s,
                "activation_at_touchdown": self.activation_at_touchdown,
                "reflex_gain_n_m_s_per_rad": self.reflex_gain_n_m_s_per_rad, "reflex_delay_s": self.reflex_delay_s}

    def pack(self, assembly) -> PackedComponent:
        proximal_body, distal_body = assembly.params.plan.joints[self.joint]
        proximal, distal = assembly.locate(proximal_body)[0], assembly.locate(distal_body)[0]
        if self.reference_angle_rad is None:
            angles = assembly.params.initial.angles_rad
            reference = angles[distal_body] - angles[proximal_body]
        else:
            reference = self.reference_angle_rad
        return PackedComponent(
            kind=KIND, label=self.label,
            params=(float(proximal), float(distal), self.stiffness_n_m_per_rad,
                    self.damping_n_m_s_per_rad, self.initial_torque_n_m, reference, self.onset_s,
                    self.activation_ramp_s, self.activation_at_touchdown, self.reflex_gain_n_m_s_per_rad,
                    self.reflex_delay_s),
            initial_states=(0.0, 0.0) if self.reflex_gain_n_m_s_per_rad > 0.0 else (),
            outputs=(f"torque_{self.joint}_n_m",))


@njit(cache=True, error_model="numpy", inline="always")
def wrap_angle(angle):
    """Wrap to (-pi, pi] [rad]."""
    return angle - 2.0 * math.pi * math.ceil((angle - math.pi) / (2.0 * math.pi))


@njit(cache=True, error_model="numpy", inline="always")
def kernel(p, t, pos, vel, xs, wrench, dxs, out):
    proximal = int(p[0])
    distal = int(p[1])
    stiffness, damping, tau0, reference, onset = p[2], p[3], p[4], p[5], p[6]
    deflection = wrap_angle(pos[distal, 2] - pos[proximal, 2] - reference)
    rate = vel[distal, 2] - vel[proximal, 2]
    tau = 0.0
    if t >= onset:
        tau = tau0 - stiffness * deflection - damping * rate
        ramp = p[7]
        if t < ramp:                            # never true when off (ramp 0): the base pays nothing
            s = t / ramp
            tau *= p[8] + (1.0 - p[8]) * s * s * (3.0 - 2.0 * s)
    gain = p[9]
    if gain > 0.0:                              # never true when off: no states, the base pays one test
        lag = 0.5 * p[10]
        dxs[0] = (rate - xs[0]) / lag
        dxs[1] = (xs[0] - xs[1]) / lag
        tau -= gain * xs[1]
    wrench[distal, 2] += tau
    wrench[proximal, 2] -= tau
    out[0] = tau
    energy = 0.5 * stiffness * deflection * deflection
    # actual power tau*rate minus the spring's conservative power -k*deflection*rate
    return energy, (tau + stiffness * deflection) * rate
