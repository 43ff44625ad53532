"""Compiled equations of motion of the planar chain with free soft-tissue bodies.

State y = [q, q', component states, dissipated energy]. The skeleton is a
floating-base open chain, base first (model.assembly; the seed: foot, shank,
thigh, trunk): q_chain = [base COM x, y, the chain angles]. COM of chain body
i: C_i = C_base +
sum_j vec[i, j](theta_j) (model.assembly). Its velocity is J_i q' and its
acceleration J_i q'' + bias_i with bias_i = -sum_j vec[i, j] theta_j'^2 (the
second derivative of a rotating body-frame vector is minus itself). With body
wrenches W_i from the components, the chain obeys

    M q'' = sum_i J_i^T (W_i - m_i [bias_i, 0]),  M = sum_i J_i^T diag(m_i, m_i, I_i) J_i,

and each free soft body obeys m a = F, I alpha = tau. Joint reaction forces come
from Newton-Euler on the solved accelerations (``joint_reactions``).

``model`` is the tuple built by model.packed.pack (``PackedModel.arrays``):
(chain_mass, chain_inertia, chain_vec, free_mass, free_inertia, kinds, params,
state_start, state_count, out_start, out_count, locked).
``work`` is the tuple from ``make_workspace``: preallocated scratch arrays;
its first, the body positions handed to the components, carries each body's
sin and cos of its angle beside x, y and the angle (kernel_tools), computed
once per call instead of in every component that needs a body frame.
"""
from __future__ import annotations

import math

import numpy as np
from numba import njit

from model.components.registry import apply_component, apply_observer, is_observer, settle_component


@njit(cache=True, error_model="numpy")
def make_workspace(model):
    nc = model[0].shape[0]
    nb = nc + model[3].shape[0]
    nqc = 2 + nc
    ncomp = model[5].shape[0]
    n_out = 0
    for k in range(ncomp):
        n_out = max(n_out, model[9][k] + model[10][k])
    return (np.zeros((nb, 5)), np.zeros((nb, 3)), np.zeros((nc, 2)), np.zeros((nc, 2, nqc)),
            np.zeros((nb, 3)), np.zeros((nqc, nqc)), np.zeros(nqc), np.zeros(max(n_out, 1)),
            np.zeros(ncomp), np.zeros(2 * nc))


@njit(cache=True, error_model="numpy", inline="always")
def _kinematics(q, qd, chain_vec, nc, nf, pos, vel, bias, jac, trig):
    for j in range(nc):
        trig[2 * j] = math.sin(q[2 + j])
        trig[2 * j + 1] = math.cos(q[2 + j])
    for i in range(nc):
        px, py, vx, vy, ax, ay = q[0], q[1], qd[0], qd[1], 0.0, 0.0
        jac[i, :, :] = 0.0
        jac[i, 0, 0] = 1.0
        jac[i, 1, 1] = 1.0
        for j in range(i + 1):
            along = chain_vec[i, j, 0]
            transverse = chain_vec[i, j, 1]
            s = trig[2 * j]
            c = trig[2 * j + 1]
            w = qd[2 + j]
            rx = along * s + transverse * c
            ry = along * c - transverse * s
            wx = along * c - transverse * s          # d r / d theta = along*n - transverse*e
            wy = -along * s - transverse * c
            px += rx
            py += ry
            vx += wx * w
            vy += wy * w
            ax -= rx * w * w
            ay -= ry * w * w
            jac[i, 0, 2 + j] += wx
            jac[i, 1, 2 + j] += wy
        pos[i, 0], pos[i, 1], pos[i, 2] = px, py, q[2 + i]
        pos[i, 3], pos[i, 4] = trig[2 * i], trig[2 * i + 1]
        vel[i, 0], vel[i, 1], vel[i, 2] = vx, vy, qd[2 + i]
        bias[i, 0], bias[i, 1] = ax, ay
    for k in range(nf):
        start = 2 + nc + 3 * k
        for a in range(3):
            pos[nc + k, a] = q[start + a]
            vel[nc + k, a] = qd[start + a]
        pos[nc + k, 3] = math.sin(q[start + 2])
        pos[nc + k, 4] = math.cos(q[start + 2])


@njit(cache=True, error_model="numpy", inline="always")
def _solve_spd(matrix, rhs):
    """Cholesky solve in place (matrix is overwritten; only its lower triangle is read);
    returns False if not SPD."""
    n = rhs.shape[0]
    for j in range(n):
        s = matrix[j, j]
        for k in range(j):
            s -= matrix[j, k] * matrix[j, k]
        if not s > 0.0:
            return False
        matrix[j, j] = math.sqrt(s)
        for i in range(j + 1, n):
            s = matrix[i, j]
            for k in range(j):
                s -= matrix[i, k] * matrix[j, k]
            matrix[i, j] = s / matrix[j, j]
    for i in range(n):
        s = rhs[i]
        for k in range(i):
            s -= matrix[i, k] * rhs[k]
        rhs[i] = s / matrix[i, i]
    for i in range(n - 1, -1, -1):
        s = rhs[i]
        for k in range(i + 1, n):
            s -= matrix[k, i] * rhs[k]
        rhs[i] = s / matrix[i, i]
    return True


@njit(cache=True, error_model="numpy", inline="always")
def _forces(t, y, model, work, dy):
    """The first half of ``derivatives``: the kinematics of y (work's positions, velocities,
    biases and Jacobians) and every component's wrench, outputs, energy and own state rates
    (with the dissipated energy's rate, dy's last entry)."""
    chain_mass, chain_vec, free_mass = model[0], model[2], model[3]
    kinds, params, state_start, state_count, out_start, out_count = (
        model[5], model[6], model[7], model[8], model[9], model[10])
    pos, vel, bias, jac, wrench, mass, gen, out, energy, trig = work
    nc = chain_mass.shape[0]
    nf = free_mass.shape[0]
    nq = 2 + nc + 3 * nf
    q = y[0:nq]
    qd = y[nq:2 * nq]
    _kinematics(q, qd, chain_vec, nc, nf, pos, vel, bias, jac, trig)
    wrench[:, :] = 0.0
    base = 2 * nq
    nonconservative_power = 0.0
    for k in range(kinds.shape[0]):
        s0, s1 = base + state_start[k], base + state_start[k] + state_count[k]
        own = out[out_start[k]:out_start[k] + out_count[k]]
        if is_observer(kinds[k]):           # packed after every force component: their outputs are written
            apply_observer(kinds[k], params[k], t, out, y[s0:s1], dy[s0:s1], own)
            energy[k] = 0.0
            continue
        e, pw = apply_component(kinds[k], params[k], t, pos, vel, y[s0:s1], wrench, dy[s0:s1], own)
        energy[k] = e
        nonconservative_power += pw
    dy[y.shape[0] - 1] = -nonconservative_power       # energy removed so far


@njit(cache=True, error_model="numpy")
def forces(t, y, model, work, dy):
    """``derivatives`` without the equations of motion: what the components write (their
    outputs, e.g. the GRF, and the body states in work), for an output sample whose
    accelerations are not needed. The same arithmetic as ``derivatives``, so the same numbers."""
    _forces(t, y, model, work, dy)


@njit(cache=True, error_model="numpy")
def derivatives(t, y, model, work, dy):
    """Fill dy = dy/dt; returns False if the mass matrix is not positive definite."""
    chain_mass, chain_inertia, free_mass, free_inertia, locked = model[0], model[1], model[3], model[4], model[11]
    pos, vel, bias, jac, wrench, mass, gen, out, energy, trig = work
    nc = chain_mass.shape[0]
    nf = free_mass.shape[0]
    nq = 2 + nc + 3 * nf
    nqc = 2 + nc
    qd = y[nq:2 * nq]
    _forces(t, y, model, work, dy)
    # chain: M q'' = sum J^T (W - m bias)
    mass[:, :] = 0.0
    gen[:] = 0.0
    for i in range(nc):
        m = chain_mass[i]
        for a in range(nqc):
            j0a, j1a = jac[i, 0, a], jac[i, 1, a]
            if j0a == 0.0 and j1a == 0.0:
                continue
            gen[a] += j0a * (wrench[i, 0] - m * bias[i, 0]) + j1a * (wrench[i, 1] - m * bias[i, 1])
            for b in range(a + 1):               # the lower triangle: all _solve_spd reads
                mass[a, b] += m * (j0a * jac[i, 0, b] + j1a * jac[i, 1, b])
        mass[2 + i, 2 + i] += chain_inertia[i]
        gen[2 + i] += wrench[i, 2]
    for a in range(nqc):
        if locked[a]:
            mass[a, :] = 0.0
            mass[:, a] = 0.0
            mass[a, a] = 1.0
            gen[a] = 0.0
    ok = _solve_spd(mass, gen)
    for a in range(nq):
        dy[a] = qd[a]
    for a in range(nqc):
        dy[nq + a] = gen[a]
    for k in range(nf):
        b = nc + k
        start = nq + 2 + nc + 3 * k
        dy[start] = wrench[b, 0] / free_mass[k]
        dy[start + 1] = wrench[b, 1] / free_mass[k]
        dy[start + 2] = wrench[b, 2] / free_inertia[k]
        for a in range(3):
            if locked[2 + nc + 3 * k + a]:
                dy[start + a] = 0.0
    return ok


@njit(cache=True, error_model="numpy")
def settle_states(model, work, pos0, vel0, h, y):
    """Let components update their own states in y in place after an accepted
    step of h [s]; (pos0, vel0) are the body states at the step start and
    ``work`` holds the kinematics of y (the last ``derivatives`` call). Returns
    True if the forces at y changed (the caller re-evaluates the derivatives)."""
    kinds, params, state_start, state_count = model[5], model[6], model[7], model[8]
    base = 2 * (2 + model[0].shape[0] + 3 * model[3].shape[0])
    changed = False
    for k in range(kinds.shape[0]):
        s0 = base + state_start[k]
        if settle_component(kinds[k], params[k], pos0, vel0, work[0], work[1], h,
                            y[s0:s0 + state_count[k]]):
            changed = True
    return changed


@njit(cache=True, error_model="numpy")
def joint_reactions(model, work, qdd, reactions):
    """Force the proximal chain body exerts on the distal one at each joint [N]
    (lab frame): F_i = m_i a_i - W_i + F_(i-1), F_(-1) = 0, for i = 0..nc-2.
    Also returns the residual of the top body (should vanish: its upper end is free)."""
    chain_mass = model[0]
    pos, vel, bias, jac, wrench = work[0], work[1], work[2], work[3], work[4]
    nc = chain_mass.shape[0]
    nqc = 2 + nc
    below_x = 0.0
    below_y = 0.0
    for i in range(nc):
        ax, ay = bias[i, 0], bias[i, 1]
        for a in range(nqc):
            ax += jac[i, 0, a] * qdd[a]
            ay += jac[i, 1, a] * qdd[a]
        fx = chain_mass[i] * ax - wrench[i, 0] + below_x
        fy = chain_mass[i] * ay - wrench[i, 1] + below_y
        if i < nc - 1:
            reactions[2 * i] = fx
            reactions[2 * i + 1] = fy
        below_x, below_y = fx, fy
    return below_x, below_y


@njit(cache=True, error_model="numpy")
def kinetic_energy(model, work, y):
    """1/2 sum(m v^2 + I w^2) over all bodies, from the last kinematics pass [J]."""
    chain_mass, chain_inertia, free_mass, free_inertia = model[0], model[1], model[3], model[4]
    vel = work[1]
    nc = chain_mass.shape[0]
    total = 0.0
    for i in range(nc):
        total += chain_mass[i] * (vel[i, 0] ** 2 + vel[i, 1] ** 2) + chain_inertia[i] * vel[i, 2] ** 2
    for k in range(free_mass.shape[0]):
        b = nc + k
        total += free_mass[k] * (vel[b, 0] ** 2 + vel[b, 1] ** 2) + free_inertia[k] * vel[b, 2] ** 2
    return 0.5 * total
