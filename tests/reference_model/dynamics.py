"""Equations of motion in maximal coordinates with Lagrange multipliers.

Per right-hand-side call the KKT system

    [ M  −Jᵀ ] [ q̈ ]   [ Q                    ]
    [ J   0  ] [ λ  ] = [ −J̇q̇ − 2ω ġ − ω² g    ]

is solved with numpy (so M q̈ = Q + Jᵀλ). Joint constraints are written
g = P_proximal − P_distal, so the force the proximal body exerts on the distal
one, the joint reaction force, is −λ of that joint's two rows. The Baumgarte
terms (ω below) only correct drift; at rtol 1e-10 they are ~1e-10 m away from
doing anything.
"""
from __future__ import annotations

import math

import numpy as np
import pandas as pd
from scipy.integrate import solve_ivp

from .assembly import System, build_system, touchdown_state
from .forces import (add_contacts, add_couplings, add_gravity, add_torques, coupling_state,
                     joint_angle_and_rate, point_kinematics, wrap_angle)

BAUMGARTE_RAD_PER_S = 50.0


def mass_matrix(system: System) -> np.ndarray:
    return np.diag([m for b in system.bodies for m in (b.mass_kg, b.mass_kg, b.inertia_kg_m2)])


def constraints(system: System, q, v) -> tuple:
    """Constraint residual g, Jacobian J and the velocity-product term J̇q̇.
    Two rows per joint (the points coincide), a third per weld (equal angles)."""
    rows = sum(3 if joint.weld else 2 for joint in system.joints)
    g, J, jdot_v = np.zeros(rows), np.zeros((rows, q.size)), np.zeros(rows)
    r = 0
    for joint in system.joints:
        for body, point, sign in ((joint.proximal, joint.proximal_point, 1.0),
                                  (joint.distal, joint.distal_point, -1.0)):
            position, _, dp = point_kinematics(q, v, body, point)
            g[r:r + 2] += sign * position
            J[r, 3 * body] += sign
            J[r + 1, 3 * body + 1] += sign
            J[r:r + 2, 3 * body + 2] += sign * dp
            # d²P/dθ² = −(P − C): the centripetal term
            jdot_v[r:r + 2] -= sign * v[3 * body + 2] ** 2 * (position - q[3 * body:3 * body + 2])
        r += 2
        if joint.weld:
            g[r] = q[3 * joint.proximal + 2] - q[3 * joint.distal + 2]
            J[r, 3 * joint.proximal + 2], J[r, 3 * joint.distal + 2] = 1.0, -1.0
            r += 1
    return g, J, jdot_v


def generalized_forces(system: System, t, q, v, *, anchors, reference_angles) -> tuple:
    Q = np.zeros(q.size)
    add_gravity(Q, system)
    add_couplings(Q, system, q, v)
    add_torques(Q, system, t, q, v, reference_angles)
    grf = add_contacts(Q, system, q, v, anchors)
    return Q, grf


def solve_accelerations(system: System, t, q, v, *, anchors, reference_angles) -> tuple:
    """(q̈, λ, GRF) at one state."""
    M = mass_matrix(system)
    Q, grf = generalized_forces(system, t, q, v, anchors=anchors, reference_angles=reference_angles)
    g, J, jdot_v = constraints(system, q, v)
    w = BAUMGARTE_RAD_PER_S
    rhs = np.concatenate([Q, -jdot_v - 2.0 * w * (J @ v) - w * w * g])
    n, m = q.size, g.size
    kkt = np.zeros((n + m, n + m))
    kkt[:n, :n], kkt[:n, n:], kkt[n:, :n] = M, -J.T, J
    solution = np.linalg.solve(kkt, rhs)
    return solution[:n], solution[n:], grf


def _reference_angles(system: System, q0) -> list:
    out = []
    for tg in system.torques:
        angle, _ = joint_angle_and_rate(q0, np.zeros_like(q0), tg)
        out.append(wrap_angle(angle) if tg.reference_angle_rad is None else tg.reference_angle_rad)
    return out


def energy(system: System, q, v, *, anchors, reference_angles) -> float:
    """Kinetic + gravitational + elastic energy [J] (the friction spring counts
    while unsaturated; a torque generator's τ0 is a constant, conservative torque;
    conserved only without damping, hysteresis and activation ramps)."""
    masses = np.diag(mass_matrix(system))
    total = 0.5 * float(masses @ v ** 2)
    total += system.gravity_m_per_s2 * sum(b.mass_kg * q[3 * i + 1] for i, b in enumerate(system.bodies))
    for c in system.couplings:
        for along in c.attachments_along_m:
            offset, _, _ = coupling_state(q, v, c, along)
            for (k1, k3, _), x in zip((c.axial, c.transverse), offset):
                total += 0.5 * k1 * x ** 2 + 0.25 * k3 * x ** 4
    for tg, ref in zip(system.torques, reference_angles):
        angle, _ = joint_angle_and_rate(q, v, tg)
        delta = wrap_angle(angle - ref)
        total += 0.5 * tg.stiffness_n_m_per_rad * delta ** 2 - tg.initial_torque_n_m * delta
    for contact, anchor in zip(system.contacts, anchors):
        position, _, _ = point_kinematics(q, v, contact.body, contact.point)
        depth = max(0.0, -(position[1] + contact.gap_m))
        if anchor is not None and depth > 0.0:
            a, b, _, _ = contact.normal
            k_b, p_b, onset = contact.bottoming
            total += contact.share * (a * depth ** (b + 1) / (b + 1)
                                      + 0.5 * contact.stiffness_n_per_m * (position[0] - anchor) ** 2)
            if depth > onset:
                total += contact.share * k_b * (depth - onset) ** (p_b + 1) / (p_b + 1)
    return total


def integrate(system: System, q0, v0, /, *, times_s, rtol=1e-10, atol=1e-12, method="DOP853") -> pd.DataFrame:
    """Integrates from times_s[0] and samples the outputs at ``times_s`` [s].

    The integration restarts when a contact point touches the ground (its
    friction anchor is set there), when it lifts off (the anchor is released, so
    a later touchdown takes a fresh one, as the contract says) and at
    torque-generator onsets, so no step straddles a discontinuity of the
    right-hand side.
    """
    times_s = np.asarray(times_s, dtype=float)
    n = q0.size
    refs = _reference_angles(system, q0)
    anchors = []
    for contact in system.contacts:
        position, _, _ = point_kinematics(q0, v0, contact.body, contact.point)
        anchors.append(float(position[0]) if position[1] + contact.gap_m <= 1e-12 else None)
    breaks = sorted({tg.onset_s for tg in system.torques if times_s[0] < tg.onset_s < times_s[-1]})
    rows, t, y = [], float(times_s[0]), np.concatenate([q0, v0])

    def record(t_k, y_k):
        q, v = y_k[:n], y_k[n:]
        qdd, lam, grf = solve_accelerations(system, t_k, q, v, anchors=anchors, reference_angles=refs)
        rows.append(_output_row(system, t_k, q, v, qdd, lam, grf,
                                energy(system, q, v, anchors=anchors, reference_angles=refs)))

    record(t, y)
    pending = list(times_s[1:])
    while pending:
        stop = min([b for b in breaks if b > t] + [float(times_s[-1])])
        # a free point can touch down (anchor set there); a touching point can lift
        # off (anchor released, so the next touchdown takes a fresh one)
        watched = [(i, anchors[i] is None) for i in range(len(anchors))]
        events = [_height_event(system, system.contacts[i], n, falling=free) for i, free in watched]

        def rhs(t_k, y_k):
            qdd, _, _ = solve_accelerations(system, t_k, y_k[:n], y_k[n:], anchors=anchors, reference_angles=refs)
            return np.concatenate([y_k[n:], qdd])

        t_eval = sorted({s for s in pending if s <= stop} | {stop})
        sol = solve_ivp(rhs, (t, stop), y, method=method, rtol=rtol, atol=atol,
                        t_eval=t_eval, events=events or None)
        if sol.status < 0:
            raise RuntimeError(f"reference integration failed at t={t}: {sol.message}")
        for t_k, y_k in zip(sol.t, sol.y.T):
            if pending and math.isclose(t_k, pending[0], rel_tol=0.0, abs_tol=1e-15):
                record(t_k, y_k)
                pending.pop(0)
        t, y = float(sol.t[-1]), sol.y[:, -1]
        if sol.status == 1:   # a contact touched or lifted: (re)anchor it and restart there
            hit = next(k for k, te in enumerate(sol.t_events) if te.size)
            t, y = float(sol.t_events[hit][0]), sol.y_events[hit][0]
            index, was_free = watched[hit]
            contact = system.contacts[index]
            touch_x = float(point_kinematics(y[:n], y[n:], contact.body, contact.point)[0][0])
            anchors[index] = touch_x if was_free else None
    return pd.DataFrame(rows)


def _height_event(system, contact, n, *, falling):
    """Terminal event when the contact point crosses the ground, downward if ``falling``."""
    def height(t, y):
        return point_kinematics(y[:n], y[n:], contact.body, contact.point)[0][1] + contact.gap_m
    height.terminal, height.direction = True, (-1.0 if falling else 1.0)
    return height


def _output_row(system, t, q, v, qdd, lam, grf, total_energy) -> dict:
    row = {"time_from_touchdown_s": float(t), "grf_x_n": float(grf[0]), "grf_y_n": float(grf[1])}
    for j, joint in enumerate(j for j in system.joints if not j.weld):   # revolute joints come first
        row[f"jrf_{joint.name}_x_n"] = float(-lam[2 * j])
        row[f"jrf_{joint.name}_y_n"] = float(-lam[2 * j + 1])
    names = (("x_m", "vx_m_per_s", "ax_m_per_s2"), ("y_m", "vy_m_per_s", "ay_m_per_s2"),
             ("angle_rad", "omega_rad_per_s", "alpha_rad_per_s2"))
    for i, body in enumerate(system.bodies):
        for k, (pos, vel, acc) in enumerate(names):
            row[f"{body.name}_{pos}"] = float(q[3 * i + k])
            row[f"{body.name}_{vel}"] = float(v[3 * i + k])
            row[f"{body.name}_{acc}"] = float(qdd[3 * i + k])
    g, _, _ = constraints(system, q, v)
    row["constraint_residual_m"] = float(np.max(np.abs(g))) if g.size else 0.0
    row["energy_j"] = float(total_energy)
    return row


def simulate_reference(params: dict, /, *, variant: str, times_s, rigid_method: str = "merge",
                       rtol: float = 1e-10) -> pd.DataFrame:
    """GRF and joint reaction forces [N] (lab frame) of one variant sampled at
    ``times_s`` [s] after touchdown, with body states, energy [J] and the
    constraint residual [m] for physics checks."""
    system = build_system(params, variant=variant, rigid_method=rigid_method)
    q0, v0 = touchdown_state(system, params)
    return integrate(system, q0, v0, times_s=times_s, rtol=rtol)
