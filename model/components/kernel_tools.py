"""Numba helpers shared by the component kernels.

Every component kernel has the signature

    kernel(p, t, pos, vel, xs, wrench, dxs, out) -> (energy_j, nonconservative_power_w)

p       float64[:]  the component's packed parameters (body indices stored as floats)
t       float       time since touchdown [s]
pos     (n_bodies, 5) COM x, y [m], angle [rad], sin(angle), cos(angle) of every body
        (the equations of motion compute the sines once per call; ``body_states``
        builds this layout from x, y, angle for a kernel called directly)
vel     (n_bodies, 3) COM velocity [m/s] and angular velocity [rad/s] (clockwise +)
xs      float64[:]  the component's own extra states (may be empty)
wrench  (n_bodies, 3) accumulate force x, y [N] and clockwise torque about the COM [N m]
dxs     float64[:]  write the time derivatives of xs
out     float64[:]  write the component's reported outputs (GRF, torque, ...)

It returns the energy stored in its conservative part V [J] and the power of its
non-conservative part [W] (actual force minus -dV/dq, times velocity), so that
kinetic + potential + elastic - integral(nonconservative power) is constant.

Kernels and these helpers are compiled with ``inline="always"``: the
equations of motion call every component every right-hand-side evaluation,
and a compiled call that passes eight arrays (each a struct of pointers,
shape and strides) costs more than most kernels' arithmetic
(benchmarks/README.md, "Profile").
"""
from __future__ import annotations

import numpy as np
from numba import njit


@njit(cache=True, error_model="numpy", inline="always")
def body_point(pos, vel, body, along, transverse):
    """Lab position and velocity of a body-frame point, and d(point - COM)/d(angle).

    Returns px, py, vx, vy, wx, wy; with e = (sin, cos), n = (cos, -sin) and
    r = along*e + transverse*n, dr/dtheta = along*n - transverse*e = (wx, wy).
    """
    s = pos[body, 3]                # sin, cos of the angle (pos's layout)
    c = pos[body, 4]
    rx = along * s + transverse * c
    ry = along * c - transverse * s
    wx = along * c - transverse * s
    wy = -along * s - transverse * c
    omega = vel[body, 2]
    return (pos[body, 0] + rx, pos[body, 1] + ry,
            vel[body, 0] + wx * omega, vel[body, 1] + wy * omega, wx, wy)


def body_states(pose) -> np.ndarray:
    """The kernels' ``pos`` layout from rows of COM x, y [m] and angle [rad]."""
    pose = np.asarray(pose, dtype=float).reshape(-1, 3)
    return np.column_stack([pose, np.sin(pose[:, 2]), np.cos(pose[:, 2])])


@njit(cache=True, error_model="numpy", inline="always")
def add_point_force(wrench, body, fx, fy, wx, wy):
    """Apply force (fx, fy) [N] at a point with d(point - COM)/d(angle) = (wx, wy);
    its clockwise moment about the COM is F . (wx, wy)."""
    wrench[body, 0] += fx
    wrench[body, 1] += fy
    wrench[body, 2] += fx * wx + fy * wy
