"""Ground contact at a named body point (the heel pad; the metatarsal heads are
the same component at another point), docs/model-parameters.md:

penetration x = max(0, -(P_y + g)), rate x' = -P'_y, g the gap (``gap_m``, 0 by
default: a sole g above the point, e.g. a second foot higher than the first,
library entry two_feet). Every force below is times the contact's share s
(``force_share``, 1 by default: one foot of two carries its share of the
lumped pad's law, whose constants stay the lumped pad's). Normal force
F_n = max(0, a x^b + c x^d x') while x > 0, else 0: it never pulls. This is the
nonlinear spring-damper form used for heel pads (e.g. F = a x^b + c x^d x' as
in the heel-pad models cited in model/params/pain_challis_2006.yaml).
Tangential: a viscoelastic spring-damper on the horizontal displacement of the
point since it touched, saturated at mu F_n (Coulomb). The touch point is an
extra state: in contact (x > 0, even while F_n is clamped to 0) it stays; in
the air it follows the point (dx/dt = the point's x velocity) and ``settle``,
after every accepted integrator step, sets it onto the point while in the air
and, in the step that touches down, onto where the point crossed the ground
(located on the step's interpolant). Without the reset in the air the state would keep, through the flight, the offset the point
slid during the last contact, and the next touchdown would start with a
stretched friction spring instead of a fresh touch point (the contract).

Two optional terms, zero by default (the candidate physics of model/library/):
* bottoming: the pad stiffens sharply once the calcaneus approaches the ground,
  an extra conservative k_b (x - x_b)^p for x > x_b (``bottoming``: stiffness
  k_b [N/m^p], exponent p, onset x_b [m]); p > 1 keeps the force's slope
  continuous at the onset, so the integrator sees no kink;
* hysteresis: unloading softer than loading, the elastic part scaled by
  (1 - h u(x')) with u(x') = (1 - tanh(x'/v)) / 2 a smooth step of the
  compression rate (about 0 while compressing faster than v, 1 while
  unloading faster than v); smooth, so the right-hand side stays smooth.

Energy: a x^(b+1)/(b+1) + k_b (x - x_b)^(p+1)/(p+1) is stored; the normal
damping, the hysteresis, the clamp and friction are non-conservative. It declares its force as a share of the ground reaction
force, and compression beyond ``pad_thickness_m`` as a limit: the simulation
flags it (the law has left its valid range), never silently accepts it.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

from numba import njit

from model.components.kernel_tools import add_point_force, body_point
from model.components.packing import Component, PackedComponent
from model.errors import ParameterError
from model.validation import mapping, number, only_keys

KIND = 3


@dataclass(frozen=True)
class Contact(Component):
    label: str
    body: str
    point: str
    a: float            # [N / m^b]
    b: float            # [-]
    c: float            # [N s / m^(d+1)]
    d: float            # [-]
    friction_coefficient: float
    friction_stiffness_n_per_m: float
    friction_damping_n_s_per_m: float
    pad_thickness_m: float
    bottoming_stiffness: float = 0.0            # k_b [N / m^p]
    bottoming_exponent: float = 2.0             # p [-]
    bottoming_onset_m: float = 0.0              # x_b [m]
    hysteresis_fraction: float = 0.0            # h [-], 0 <= h < 1
    hysteresis_rate_scale_m_per_s: float = 0.05     # v [m/s]
    gap_m: float = 0.0                          # g [m]: the sole this far above the point
    force_share: float = 1.0                    # s [-]: the share of the law's forces this contact carries
    type_name = "contact"

    @property
    def ground_points(self) -> tuple:
        return (self.point,)

    @classmethod
    def from_mapping(cls, value, path: str, *, label: str, plan) -> "Contact":
        value = mapping(value, path)
        only_keys(value, path, ("type", "body", "point", "normal", "friction", "pad_thickness_m", "bottoming",
                                "hysteresis", "gap_m", "force_share"),
                  required=("body", "point", "normal", "friction", "pad_thickness_m"))
        body, point = value["body"], value["point"]
        if body not in plan.bodies:
            raise ParameterError(f"{path}.body", f"a body, one of {list(plan.bodies)}", repr(body))
        if point not in plan.bodies[body].points:
            raise ParameterError(f"{path}.point", f"a key of bodies.{body}.points {sorted(plan.bodies[body].points)}",
                                 repr(point))
        normal = mapping(value["normal"], f"{path}.normal")
        only_keys(normal, f"{path}.normal", ("a", "b", "c", "d"), required=("a", "b", "c", "d"))
        friction = mapping(value["friction"], f"{path}.friction")
        only_keys(friction, f"{path}.friction", ("mu", "stiffness_n_per_m", "damping_n_s_per_m"),
                  required=("mu", "stiffness_n_per_m", "damping_n_s_per_m"))
        bottoming = mapping({} if value.get("bottoming") is None else value["bottoming"], f"{path}.bottoming")
        only_keys(bottoming, f"{path}.bottoming", ("stiffness", "exponent", "onset_m"))
        hysteresis = mapping({} if value.get("hysteresis") is None else value["hysteresis"], f"{path}.hysteresis")
        only_keys(hysteresis, f"{path}.hysteresis", ("fraction", "rate_scale_m_per_s"))
        fraction = number(hysteresis.get("fraction", 0.0), f"{path}.hysteresis.fraction", sign="non-negative")
        if not fraction < 1.0:
            # h = 1 would leave no elastic force while unloading; beyond it the pad would pull
            raise ParameterError(f"{path}.hysteresis.fraction", "a fraction below 1", fraction)
        exponent = number(bottoming.get("exponent", 2.0), f"{path}.bottoming.exponent", sign="positive")
        if not exponent > 1.0:
            raise ParameterError(f"{path}.bottoming.exponent", "an exponent above 1 (a force with a continuous "
                                 "slope at the onset)", exponent)
        share = number(value.get("force_share", 1.0), f"{path}.force_share", sign="positive")
        if not share <= 1.0:
            raise ParameterError(f"{path}.force_share", "a share of the pad's law from 0 to 1", share)
        return cls(
            label=label, body=body, point=point,
            a=number(normal["a"], f"{path}.normal.a", sign="non-negative"),
            b=number(normal["b"], f"{path}.normal.b", sign="positive"),
            c=number(normal["c"], f"{path}.normal.c", sign="non-negative"),
            # d > 0 keeps the damping force zero at first touch (no jump)
            d=number(normal["d"], f"{path}.normal.d", sign="positive"),
            friction_coefficient=number(friction["mu"], f"{path}.friction.mu", sign="non-negative"),
            friction_stiffness_n_per_m=number(friction["stiffness_n_per_m"],
                                              f"{path}.friction.stiffness_n_per_m", sign="non-negative"),
            friction_damping_n_s_per_m=number(friction["damping_n_s_per_m"],
                                              f"{path}.friction.damping_n_s_per_m", sign="non-negative"),
            pad_thickness_m=number(value["pad_thickness_m"], f"{path}.pad_thickness_m", sign="positive"),
            bottoming_stiffness=number(bottoming.get("stiffness", 0.0), f"{path}.bottoming.stiffness",
                                       sign="non-negative"),
            bottoming_exponent=exponent,
            bottoming_onset_m=number(bottoming.get("onset_m", 0.0), f"{path}.bottoming.onset_m",
                                     sign="non-negative"),
            hysteresis_fraction=fraction,
            hysteresis_rate_scale_m_per_s=number(hysteresis.get("rate_scale_m_per_s", 0.05),
                                                 f"{path}.hysteresis.rate_scale_m_per_s", sign="positive"),
            gap_m=number(value.get("gap_m", 0.0), f"{path}.gap_m", sign="non-negative"),
            force_share=share,
        )

    def to_mapping(self) -> dict:
        return {"type": self.type_name, "body": self.body, "point": self.point,
                "normal": {"a": self.a, "b": self.b, "c": self.c, "d": self.d},
                "friction": {"mu": self.friction_coefficient,
                             "stiffness_n_per_m": self.friction_stiffness_n_per_m,
                             "damping_n_s_per_m": self.friction_damping_n_s_per_m},
                "pad_thickness_m": self.pad_thickness_m,
                "bottoming": {"stiffness": self.bottoming_stiffness, "exponent": self.bottoming_exponent,
                              "onset_m": self.bottoming_onset_m},
                "hysteresis": {"fraction": self.hysteresis_fraction,
                               "rate_scale_m_per_s": self.hysteresis_rate_scale_m_per_s},
                "gap_m": self.gap_m, "force_share": self.force_share}

    def pack(self, assembly) -> PackedComponent:
        point = assembly.params.bodies[self.body].points[self.point]
        body, along, transverse = assembly.locate(self.body, *point)
        touch_x = assembly.initial_point(self.body, *point)[0]
        prefix = f"contact_{self.label}"
        return PackedComponent(
            kind=KIND, label=self.label,
            params=(float(body), along, transverse, self.a, self.b, self.c, self.d, self.friction_coefficient,
                    self.friction_stiffness_n_per_m, self.friction_damping_n_s_per_m, self.pad_thickness_m,
                    self.bottoming_stiffness, self.bottoming_exponent, self.bottoming_onset_m,
                    self.hysteresis_fraction, self.hysteresis_rate_scale_m_per_s, self.gap_m, self.force_share),
            initial_states=(touch_x,),
            outputs=(f"{prefix}_fx_n", f"{prefix}_fy_n", f"{prefix}_x_m", f"{prefix}_penetration_m"),
            ground_force=(f"{prefix}_fx_n", f"{prefix}_fy_n", f"{prefix}_x_m"),
            limits=((f"{prefix}_penetration_m", self.pad_thickness_m,
                     f"compression beyond pad thickness: contact {self.label}"),))


@njit(cache=True, error_model="numpy", inline="always")
def kernel(p, t, pos, vel, xs, wrench, dxs, out):
    body = int(p[0])
    px, py, vx, vy, wx, wy = body_point(pos, vel, body, p[1], p[2])
    a, b, c, d, mu, kt, ct = p[3], p[4], p[5], p[6], p[7], p[8], p[9]
    k_bottom, p_bottom, onset, h = p[11], p[12], p[13], p[14]
    penetration = -(py + p[16])
    fn = 0.0
    ft = 0.0
    elastic = 0.0
    energy = 0.0
    if penetration > 0.0:
        power_b = penetration ** b                      # pow() is the kernel's main cost: reuse
        power_d = penetration if d == 1.0 else penetration ** d
        elastic = a * power_b
        energy = elastic * penetration / (b + 1.0)      # a x^(b+1) / (b+1)
        if k_bottom > 0.0 and penetration > onset:      # skipped when off: the base pays nothing
            beyond = (penetration - onset) ** p_bottom
            elastic += k_bottom * beyond
            energy += k_bottom * beyond * (penetration - onset) / (p_bottom + 1.0)
        loaded = elastic
        if h > 0.0:
            loaded = elastic * (1.0 - h * 0.5 * (1.0 - math.tanh(-vy / p[15])))
        share = p[17]                           # 1 but for one foot of two (two_feet)
        elastic *= share
        energy *= share
        fn = share * (loaded + c * power_d * (-vy))
        if fn < 0.0:
            fn = 0.0                            # the ground never pulls
        ft = -share * (kt * (px - xs[0]) + ct * vx)
        limit = mu * fn
        if ft > limit:
            ft = limit
        elif ft < -limit:
            ft = -limit
        dxs[0] = 0.0                            # the touch point stays
    else:
        dxs[0] = vx                             # airborne: the touch point follows
    add_point_force(wrench, body, ft, fn, wx, wy)
    out[0] = ft
    out[1] = fn
    out[2] = px
    out[3] = penetration if penetration > 0.0 else 0.0
    # actual power minus the conservative power (-dV/dt = elastic * vy)
    return energy, ft * vx + (fn - elastic) * vy


@njit(cache=True, error_model="numpy")
def _hermite(z0, dz0, z1, dz1, h, f):
    """Cubic Hermite interpolant at fraction f of a step of h [s]."""
    return ((1.0 + 2.0 * f) * (1.0 - f) ** 2 * z0 + f * (1.0 - f) ** 2 * h * dz0
            + f * f * (3.0 - 2.0 * f) * z1 + f * f * (f - 1.0) * h * dz1)


@njit(cache=True, error_model="numpy")
def _point_along_step(p, pos0, vel0, pos1, vel1, h, f):
    """The contact point (x, y) [m] at fraction f of the step, from the cubic
    Hermite of its body's COM and angle (values and rates at both ends)."""
    body = int(p[0])
    x = _hermite(pos0[body, 0], vel0[body, 0], pos1[body, 0], vel1[body, 0], h, f)
    y = _hermite(pos0[body, 1], vel0[body, 1], pos1[body, 1], vel1[body, 1], h, f)
    angle = _hermite(pos0[body, 2], vel0[body, 2], pos1[body, 2], vel1[body, 2], h, f)
    s, c = math.sin(angle), math.cos(angle)
    return x + p[1] * s + p[2] * c, y + p[1] * c - p[2] * s


@njit(cache=True, error_model="numpy")
def settle(p, pos0, vel0, pos1, vel1, h, xs):
    """After an accepted step of h [s] from body state (pos0, vel0) to (pos1, vel1):
    a point in the air takes its touch point along; a point that touched down
    during the step gets the touch point where its height crossed -gap (located
    on the step's interpolant: the in-air rate dx/dt = vx switches off inside
    the step, which the step's error estimate does not see). Returns True if
    the touch point changed while in contact (the forces changed)."""
    body = int(p[0])
    gap = p[16]
    px1, py1, _, _, _, _ = body_point(pos1, vel1, body, p[1], p[2])
    if py1 + gap >= 0.0:
        xs[0] = px1                              # in the air: nothing depends on it
        return False
    _, py0, _, _, _, _ = body_point(pos0, vel0, body, p[1], p[2])
    if py0 + gap < 0.0:
        return False                             # was already in contact: it stays
    lo, hi = 0.0, 1.0                            # y(lo) + gap >= 0 > y(hi) + gap
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        if _point_along_step(p, pos0, vel0, pos1, vel1, h, mid)[1] + gap >= 0.0:
            lo = mid
        else:
            hi = mid
    xs[0] = _point_along_step(p, pos0, vel0, pos1, vel1, h, hi)[0]
    return True
