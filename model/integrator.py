"""Adaptive Dormand-Prince 5(4) integrator in numba, with output at fixed times.

Steps are accepted when the RMS of the local error estimate, scaled by
atol + rtol*|y|, is <= 1 (Dormand & Prince 1980; step control as in Hairer,
Norsett & Wanner 1993, Sec. II.4). Between accepted steps the state at the
requested output times is the cubic Hermite interpolant of the step's end
values and slopes (the step end slope is the FSAL stage, so it is free).
After each accepted step the components settle their own discrete states
(model.dynamics.settle_states: a contact in the air takes its touch point
along, and one that touched down during the step gets it where it crossed
the ground), so every touchdown anchors afresh.

Status codes: 0 ok, 1 step size underflow, 2 too many steps, 3 non-finite
state, 4 mass matrix not positive definite.
"""
from __future__ import annotations

import math

import numpy as np
from numba import njit

from model.dynamics import derivatives, make_workspace, settle_states
from model.observables import observe

STATUS_MESSAGES = {1: "integration failed: step size underflow",
                   2: "integration failed: too many steps",
                   3: "integration failed: non-finite state (NaN/inf)",
                   4: "integration failed: mass matrix not positive definite"}

# Dormand-Prince 5(4) tableau
C2, C3, C4, C5 = 1 / 5, 3 / 10, 4 / 5, 8 / 9
A21 = 1 / 5
A31, A32 = 3 / 40, 9 / 40
A41, A42, A43 = 44 / 45, -56 / 15, 32 / 9
A51, A52, A53, A54 = 19372 / 6561, -25360 / 2187, 64448 / 6561, -212 / 729
A61, A62, A63, A64, A65 = 9017 / 3168, -355 / 33, 46732 / 5247, 49 / 176, -5103 / 18656
B1, B3, B4, B5, B6 = 35 / 384, 500 / 1113, 125 / 192, -2187 / 6784, 11 / 84
E1, E3, E4, E5, E6, E7 = 71 / 57600, -71 / 16695, 71 / 1920, -17253 / 339200, 22 / 525, -1 / 40


@njit(cache=True, nogil=True)
def integrate(model, y0, t_out, rtol, atol, max_step_s, max_steps):
    """Integrate from t_out[0]; returns (y_out (n_out, n), status, n_steps,
    output_max): output_max is the largest value of each component output
    slot over all accepted step ends, so a brief peak between output samples
    (e.g. pad over-compression) is still seen."""
    n = y0.shape[0]
    n_out = t_out.shape[0]
    work = make_workspace(model)
    k1, k2, k3, k4 = np.empty(n), np.empty(n), np.empty(n), np.empty(n)
    k5, k6, k7 = np.empty(n), np.empty(n), np.empty(n)
    stage = np.empty(n)
    y_new = np.empty(n)
    y = y0.copy()
    y_out = np.full((n_out, n), np.nan)
    t = t_out[0]
    t_end = t_out[n_out - 1]
    output_max = np.full(work[7].shape[0], -np.inf)
    if not derivatives(t, y, model, work, k1):
        return y_out, 4, 0, output_max
    output_max[:] = work[7]
    pos0, vel0 = work[0].copy(), work[1].copy()        # body states at the step start
    y_out[0] = y
    next_out = 1
    h = min(1e-5, max_step_s)
    h_min = 1e-13
    steps = 0
    status = 0
    while next_out < n_out:
        if steps >= max_steps:
            status = 2
            break
        steps += 1
        h = min(h, max_step_s, t_end - t)
        for i in range(n):
            stage[i] = y[i] + h * A21 * k1[i]
        derivatives(t + C2 * h, stage, model, work, k2)
        for i in range(n):
            stage[i] = y[i] + h * (A31 * k1[i] + A32 * k2[i])
        derivatives(t + C3 * h, stage, model, work, k3)
        for i in range(n):
            stage[i] = y[i] + h * (A41 * k1[i] + A42 * k2[i] + A43 * k3[i])
        derivatives(t + C4 * h, stage, model, work, k4)
        for i in range(n):
            stage[i] = y[i] + h * (A51 * k1[i] + A52 * k2[i] + A53 * k3[i] + A54 * k4[i])
        derivatives(t + C5 * h, stage, model, work, k5)
        for i in range(n):
            stage[i] = y[i] + h * (A61 * k1[i] + A62 * k2[i] + A63 * k3[i] + A64 * k4[i] + A65 * k5[i])
        derivatives(t + h, stage, model, work, k6)
        for i in range(n):
            y_new[i] = y[i] + h * (B1 * k1[i] + B3 * k3[i] + B4 * k4[i] + B5 * k5[i] + B6 * k6[i])
        spd = derivatives(t + h, y_new, model, work, k7)
        total = 0.0
        for i in range(n):
            scale = atol + rtol * max(abs(y[i]), abs(y_new[i]))
            e = h * (E1 * k1[i] + E3 * k3[i] + E4 * k4[i] + E5 * k5[i] + E6 * k6[i] + E7 * k7[i]) / scale
            total += e * e
        error = math.sqrt(total / n)
        if not math.isfinite(error) or not spd:
            h *= 0.25                              # retry smaller; persistent trouble ends below
            if h < h_min:
                status = 3 if spd else 4
                break
            continue
        if error <= 1.0:
            t_new = t + h
            while next_out < n_out and t_out[next_out] <= t_new + 1e-12 * h:
                theta = (t_out[next_out] - t) / h
                h00 = (1.0 + 2.0 * theta) * (1.0 - theta) ** 2
                h10 = theta * (1.0 - theta) ** 2
                h01 = theta * theta * (3.0 - 2.0 * theta)
                h11 = theta * theta * (theta - 1.0)
                for i in range(n):
                    y_out[next_out, i] = (h00 * y[i] + h10 * h * k1[i]
                                          + h01 * y_new[i] + h11 * h * k7[i])
                next_out += 1
            t = t_new
            for i in range(n):
                y[i] = y_new[i]
                k1[i] = k7[i]
            outputs = work[7]                          # written by the k7 call at (t_new, y_new)
            for i in range(outputs.shape[0]):
                output_max[i] = max(output_max[i], outputs[i])
            # work holds the kinematics of y_new (the k7 call); a touch point set
            # at touchdown changes the forces, so the end slope is recomputed
            if settle_states(model, work, pos0, vel0, h, y):
                derivatives(t, y, model, work, k1)
            pos0[:, :] = work[0]
            vel0[:, :] = work[1]
            factor = 5.0 if error == 0.0 else min(5.0, max(0.2, 0.9 * error ** -0.2))
            h *= factor
        else:
            h *= max(0.2, 0.9 * error ** -0.2)
            if h < h_min:
                status = 1
                break
    return y_out, status, steps, output_max


@njit(cache=True, inline="always")
def _one_set(models, s):
    """The ``model`` tuple of parameter set s from the stacked arrays of ``integrate_batch``."""
    return (models[0][s], models[1][s], models[2][s], models[3][s], models[4][s], models[5][s],
            models[6][s], models[7][s], models[8][s], models[9][s], models[10][s], models[11][s])


@njit(cache=True, nogil=True)
def integrate_batch(models, y0s, t_out, rtol, atol, max_step_s, max_steps):
    """``integrate`` then ``observe`` for a tuple of stacked model arrays
    (leading axis = parameter set). Runs without the GIL, so callers can
    spread chunks over threads (a numba prange would compile everything twice)."""
    n_sets = y0s.shape[0]
    n_out = t_out.shape[0]
    y_out = np.full((n_sets, n_out, y0s.shape[1]), np.nan)
    status = np.zeros(n_sets, dtype=np.int64)
    steps = np.zeros(n_sets, dtype=np.int64)
    shapes = observe(_one_set(models, 0), t_out[:1], y0s[:1])      # only for the output shapes
    positions = np.empty((n_sets, n_out) + shapes[0].shape[1:])
    velocities = np.empty((n_sets, n_out) + shapes[1].shape[1:])
    outputs = np.empty((n_sets, n_out, shapes[2].shape[1]))
    energies = np.empty((n_sets, n_out, shapes[3].shape[1]))
    kinetic = np.empty((n_sets, n_out))
    reactions = np.empty((n_sets, n_out, shapes[5].shape[1]))
    residual = np.empty((n_sets, n_out, 2))
    output_max = np.empty((n_sets, shapes[2].shape[1]))
    for s in range(n_sets):
        model = _one_set(models, s)
        result, code, count, highest = integrate(model, y0s[s], t_out, rtol, atol, max_step_s, max_steps)
        output_max[s] = highest
        y_out[s] = result
        status[s] = code
        steps[s] = count
        seen = observe(model, t_out, result)
        positions[s] = seen[0]
        velocities[s] = seen[1]
        outputs[s] = seen[2]
        energies[s] = seen[3]
        kinetic[s] = seen[4]
        reactions[s] = seen[5]
        residual[s] = seen[6]
    return (y_out, status, steps, (positions, velocities, outputs, energies, kinetic, reactions, residual),
            output_max)
