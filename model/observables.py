"""Evaluate everything the result table reports at the output samples (compiled).

For each stored state: body positions and velocities, the component outputs
(GRF parts, torques), the energy stored per component, kinetic energy, and the
joint reaction forces from Newton-Euler on the solved accelerations.
``observe_forces`` gives the first three alone (what the fit's residuals read: the GRF and
the body angles), without solving the equations of motion at each sample; the same numbers.
"""
from __future__ import annotations

import numpy as np
from numba import njit

from model.dynamics import derivatives, forces, joint_reactions, kinetic_energy, make_workspace


@njit(cache=True, error_model="numpy", nogil=True)
def observe(model, t_out, y_out):
    n_samples, n = y_out.shape
    work = make_workspace(model)
    nc = model[0].shape[0]
    nb = nc + model[3].shape[0]
    nq = 2 + nc + 3 * model[3].shape[0]
    ncomp = model[5].shape[0]
    n_out = work[7].shape[0]
    positions = np.full((n_samples, nb, 3), np.nan)
    velocities = np.full((n_samples, nb, 3), np.nan)
    outputs = np.full((n_samples, n_out), np.nan)
    energies = np.full((n_samples, ncomp), np.nan)
    kinetic = np.full(n_samples, np.nan)
    reactions = np.full((n_samples, 2 * (nc - 1)), np.nan)
    top_residual = np.full((n_samples, 2), np.nan)
    dy = np.empty(n)
    joint = np.empty(2 * (nc - 1))
    for s in range(n_samples):
        y = y_out[s]
        if not np.all(np.isfinite(y)):
            continue
        derivatives(t_out[s], y, model, work, dy)
        top = joint_reactions(model, work, dy[nq:nq + 2 + nc], joint)
        positions[s] = work[0][:, :3]
        velocities[s] = work[1]
        outputs[s] = work[7]
        energies[s] = work[8]
        kinetic[s] = kinetic_energy(model, work, y)
        reactions[s] = joint
        top_residual[s, 0], top_residual[s, 1] = top
    return positions, velocities, outputs, energies, kinetic, reactions, top_residual


@njit(cache=True, error_model="numpy", nogil=True)
def observe_forces(model, t_out, y_out):
    """(positions, velocities, outputs) of ``observe``, from the components alone."""
    n_samples, n = y_out.shape
    work = make_workspace(model)
    nb = model[0].shape[0] + model[3].shape[0]
    positions = np.full((n_samples, nb, 3), np.nan)
    velocities = np.full((n_samples, nb, 3), np.nan)
    outputs = np.full((n_samples, work[7].shape[0]), np.nan)
    dy = np.empty(n)
    for s in range(n_samples):
        y = y_out[s]
        if not np.all(np.isfinite(y)):
            continue
        forces(t_out[s], y, model, work, dy)
        positions[s] = work[0][:, :3]
        velocities[s] = work[1]
        outputs[s] = work[7]
    return positions, velocities, outputs
