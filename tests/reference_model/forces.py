"""Force laws of the contract, as generalized forces on maximal coordinates.

Each body has coordinates (x, y, θ). A force F acting at a body point P(q)
contributes ``F·∂P/∂q`` to the generalized forces: (F_x, F_y, F·∂P/∂θ), where
``∂P/∂θ = along·n − transverse·e``. A couple M (clockwise positive, like θ)
adds M to the θ entry. Writing every load this way, instead of summing moments
with cross products, keeps the signs of the clockwise convention automatic.
"""
from __future__ import annotations

import math

import numpy as np

from .assembly import System, axis, transverse


def wrap_angle(angle_rad: float) -> float:
    """Angle wrapped to (−π, π] [rad]."""
    wrapped = math.fmod(angle_rad + math.pi, 2.0 * math.pi)
    if wrapped <= 0.0:
        wrapped += 2.0 * math.pi
    return wrapped - math.pi


def point_kinematics(q, v, body: int, point) -> tuple:
    """Lab position P, velocity Ṗ and ∂P/∂θ of a body-frame point.

    Written with scalar floats: this is the innermost function of every
    right-hand side, and tiny numpy arrays would make it several times slower.
    """
    i = 3 * body
    sin, cos = math.sin(q[i + 2]), math.cos(q[i + 2])
    along, across = point
    # e = (sin, cos), n = (cos, −sin); ∂P/∂θ = along·n − across·e
    dpx, dpy = along * cos - across * sin, -along * sin - across * cos
    position = np.array([q[i] + along * sin + across * cos, q[i + 1] + along * cos - across * sin])
    velocity = np.array([v[i] + v[i + 2] * dpx, v[i + 1] + v[i + 2] * dpy])
    return position, velocity, np.array([dpx, dpy])


def _apply(Q, body, force, dp_dtheta) -> None:
    i = 3 * body
    Q[i] += force[0]
    Q[i + 1] += force[1]
    Q[i + 2] += force[0] * dp_dtheta[0] + force[1] * dp_dtheta[1]


def coupling_state(q, v, coupling, along_m) -> tuple:
    """Bone-frame offset (d_ax, d_tr) [m] of the rider point from its bone anchor
    (the rider's rest point plus the attachment offset along the bone), its
    rate [m/s], and the kinematics needed to apply the force."""
    anchor = (coupling.rest[0] + along_m, coupling.rest[1])
    p_b, v_b, dp_b = point_kinematics(q, v, coupling.bone, anchor)
    p_s, v_s, dp_s = point_kinematics(q, v, coupling.rider, (along_m, 0.0))
    theta_b, omega_b = q[3 * coupling.bone + 2], v[3 * coupling.bone + 2]
    e_b, n_b = axis(theta_b), transverse(theta_b)
    d, d_dot = p_s - p_b, v_s - v_b
    # de/dθ = n and dn/dθ = −e, so the frame's rotation enters the rates
    offset = np.array([d @ e_b, d @ n_b])
    rate = np.array([d_dot @ e_b + omega_b * (d @ n_b), d_dot @ n_b - omega_b * (d @ e_b)])
    return offset, rate, (e_b, n_b, d, dp_b, dp_s)


def add_couplings(Q, system: System, q, v) -> None:
    for c in system.couplings:
        for along in c.attachments_along_m:
            offset, rate, (e_b, n_b, d, dp_b, dp_s) = coupling_state(q, v, c, along)
            f = [k1 * x + k3 * x ** 3 + damp * xd
                 for (k1, k3, damp), x, xd in zip((c.axial, c.transverse), offset, rate)]
            force_on_soft = -(f[0] * e_b + f[1] * n_b)
            _apply(Q, c.rider, force_on_soft, dp_s)
            _apply(Q, c.bone, -force_on_soft, dp_b)
            # the pair's net moment must vanish: the bone takes the moment of F
            # about P_b reversed, i.e. −cw(d × F), with cw(r × F) = r_y F_x − r_x F_y
            Q[3 * c.bone + 2] -= d[1] * force_on_soft[0] - d[0] * force_on_soft[1]


def joint_angle_and_rate(q, v, tg) -> tuple:
    angle = q[3 * tg.distal + 2] - q[3 * tg.proximal + 2]
    return angle, v[3 * tg.distal + 2] - v[3 * tg.proximal + 2]


def add_torques(Q, system: System, t, q, v, reference_angles) -> None:
    for tg, ref in zip(system.torques, reference_angles):
        if t < tg.onset_s:
            continue
        angle, rate = joint_angle_and_rate(q, v, tg)
        torque = (tg.initial_torque_n_m - tg.stiffness_n_m_per_rad * wrap_angle(angle - ref)
                  - tg.damping_n_m_s_per_rad * rate)
        if t < tg.activation_ramp_s:
            s = t / tg.activation_ramp_s
            torque *= tg.activation_at_touchdown + (1.0 - tg.activation_at_touchdown) * (3 * s * s - 2 * s ** 3)
        Q[3 * tg.distal + 2] += torque
        Q[3 * tg.proximal + 2] -= torque


def contact_force(contact, position, velocity, anchor_x) -> np.ndarray:
    """Ground force (tangential, normal) on the foot at one contact point [N].

    ``anchor_x`` is where the point touched down last [m] (None: in the air).
    """
    depth = -(position[1] + contact.gap_m)
    if depth <= 0.0 or anchor_x is None:
        return np.zeros(2)
    a, b, c, d = contact.normal
    k_b, p_b, onset = contact.bottoming
    h, v_h = contact.hysteresis
    rate = -velocity[1]
    elastic = a * depth ** b + (k_b * (depth - onset) ** p_b if depth > onset else 0.0)
    elastic *= 1.0 - h * 0.5 * (1.0 - math.tanh(rate / v_h))
    normal = contact.share * max(0.0, elastic + c * depth ** d * rate)
    limit = contact.mu * normal
    tangential = contact.share * (-contact.stiffness_n_per_m * (position[0] - anchor_x)
                                  - contact.damping_n_s_per_m * velocity[0])
    return np.array([min(limit, max(-limit, tangential)), normal])


def add_contacts(Q, system: System, q, v, anchors) -> np.ndarray:
    """Adds the ground forces; returns the total ground reaction force (x, y) [N]."""
    total = np.zeros(2)
    for contact, anchor in zip(system.contacts, anchors):
        position, velocity, dp = point_kinematics(q, v, contact.body, contact.point)
        force = contact_force(contact, position, velocity, anchor)
        _apply(Q, contact.body, force, dp)
        total += force
    return total


def add_gravity(Q, system: System) -> None:
    for i, body in enumerate(system.bodies):
        Q[3 * i + 1] -= body.mass_kg * system.gravity_m_per_s2
