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
from model.observables import observe, observe_forces

STATUS_MESSAGES = {1: "integration failed: step size underflow",
                   2: "integration failed: too many steps",
                   3: "integration failed: non-finite state (NaN/inf)",
                   4: "integration failed: mass matrix not positive definite"}

# A replayed step whose error estimate exceeds this many tolerances ends the replay (the set is
# integrated with steps of its own instead): see REPLAY_ERROR_LIMIT's measurement in docs/fit.md.
REPLAY_ERROR_LIMIT = 10.0

# Dormand-Prince 5(4) tableau
C2, C3, C4, C5 = 1 / 5, 3 / 10, 4 / 5, 8 / 9
A21 = 1 / 5
A31, A32 = 3 / 40, 9 / 40
A41, A42, A43 = 44 / 45, -56 / 15, 32 / 9
A51, A52, A53, A54 = 19372 / 6561, -25360 / 2187, 64448 / 6561, -212 / 729
A61, A62, A63, A64, A65 = 9017 / 3168, -355 / 33, 46732 / 5247, 49 / 176, -5103 / 18656
B1, B3, B4, B5, B6 = 35 / 384, 500 / 1113, 125 / 192, -2187 / 6784, 11 / 84
E1, E3, E4, E5, E6, E7 = 71 / 57600, -71 / 16695, 71 / 1920, -17253 / 339200, 22 / 525, -1 / 40


@njit(cache=True, error_model="numpy", inline="always")
def _start(model, y0, t_out):
    """Workspace, the stage slopes k1..k7 (k1 at the start), the stage and end states of a
    step, the state, the outputs (the first row filled when ok), the outputs' maxima and the body
    states at the start; ok is False if the mass matrix at y0 is not positive definite."""
    n = y0.shape[0]
    work = make_workspace(model)
    k1, k2, k3, k4, k5, k6, k7 = np.empty(n), np.empty(n), np.empty(n), np.empty(n), np.empty(n), \
        np.empty(n), np.empty(n)
    y = y0.copy()
    y_out = np.full((t_out.shape[0], n), np.nan)
    ok = derivatives(t_out[0], y, model, work, k1)
    output_max = work[7].copy() if ok else np.full(work[7].shape[0], -np.inf)
    if ok:
        y_out[0] = y
    return (work, k1, k2, k3, k4, k5, k6, k7, np.empty(n), np.empty(n), y, y_out, output_max,
            work[0].copy(), work[1].copy(), ok)


@njit(cache=True, error_model="numpy", inline="always")
def _step(t, h, y, k1, k2, k3, k4, k5, k6, k7, stage, y_new, model, work):
    """One Dormand-Prince step of h from (t, y) with slope k1: y_new and its slope k7 (FSAL).
    Returns False if the mass matrix at y_new is not positive definite."""
    n = y.shape[0]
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
    return derivatives(t + h, y_new, model, work, k7)


@njit(cache=True, error_model="numpy", inline="always")
def _error_norm(h, y, y_new, k1, k3, k4, k5, k6, k7, rtol, atol):
    """RMS of the step's local error estimate (5th minus 4th order), scaled by atol + rtol |y|."""
    n = y.shape[0]
    total = 0.0
    for i in range(n):
        scale = atol + rtol * max(abs(y[i]), abs(y_new[i]))
        e = h * (E1 * k1[i] + E3 * k3[i] + E4 * k4[i] + E5 * k5[i] + E6 * k6[i] + E7 * k7[i]) / scale
        total += e * e
    return math.sqrt(total / n)


@njit(cache=True, error_model="numpy", inline="always")
def _accept(t, h, y, y_new, k1, k7, t_out, y_out, next_out, output_max, model, work, pos0, vel0):
    """Take the step (t, y) -> (t + h, y_new): the output samples it spans (cubic Hermite),
    the outputs' running maxima, the components' own states. Returns the next output index."""
    n = y.shape[0]
    n_out = t_out.shape[0]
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
    for i in range(n):
        y[i] = y_new[i]
        k1[i] = k7[i]
    outputs = work[7]                          # written by the k7 call at (t_new, y_new)
    for i in range(outputs.shape[0]):
        output_max[i] = max(output_max[i], outputs[i])
    # work holds the kinematics of y_new (the k7 call); a touch point set
    # at touchdown changes the forces, so the end slope is recomputed
    if settle_states(model, work, pos0, vel0, h, y):
        derivatives(t_new, y, model, work, k1)
    pos0[:, :] = work[0]
    vel0[:, :] = work[1]
    return next_out


@njit(cache=True, error_model="numpy", nogil=True)
def integrate(model, y0, t_out, rtol, atol, max_step_s, max_steps):
    """Integrate from t_out[0]; returns (y_out (n_out, n), status, n_steps,
    output_max, step_sizes): output_max is the largest value of each component
    output slot over all accepted step ends, so a brief peak between output
    samples (e.g. pad over-compression) is still seen; step_sizes are the
    accepted steps [s], in order, for ``replay``."""
    n = y0.shape[0]
    n_out = t_out.shape[0]
    (work, k1, k2, k3, k4, k5, k6, k7, stage, y_new, y, y_out, output_max,
     pos0, vel0, ok) = _start(model, y0, t_out)        # pos0, vel0: body states at the step start
    accepted = np.empty(256)
    n_accepted = 0
    if not ok:
        return y_out, 4, 0, output_max, accepted[:0]
    t = t_out[0]
    t_end = t_out[n_out - 1]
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
        spd = _step(t, h, y, k1, k2, k3, k4, k5, k6, k7, stage, y_new, model, work)
        error = _error_norm(h, y, y_new, k1, k3, k4, k5, k6, k7, rtol, atol)
        if not math.isfinite(error) or not spd:
            h *= 0.25                              # retry smaller; persistent trouble ends below
            if h < h_min:
                status = 3 if spd else 4
                break
            continue
        if error <= 1.0:
            if n_accepted == accepted.shape[0]:
                longer = np.empty(2 * n_accepted)
                longer[:n_accepted] = accepted
                accepted = longer
            accepted[n_accepted] = h
            n_accepted += 1
            next_out = _accept(t, h, y, y_new, k1, k7, t_out, y_out, next_out, output_max, model, work, pos0, vel0)
            t += h
            factor = 5.0 if error == 0.0 else min(5.0, max(0.2, 0.9 * error ** -0.2))
            h *= factor
        else:
            h *= max(0.2, 0.9 * error ** -0.2)
            if h < h_min:
                status = 1
                break
    return y_out, status, steps, output_max, accepted[:n_accepted]


@njit(cache=True, error_model="numpy", nogil=True)
def replay(model, y0, t_out, step_sizes, rtol, atol, error_limit):
    """Integrate with the given step sizes, in order and without step control; the same
    outputs as ``integrate``. A parameter set replayed on another set's accepted steps
    moves with its parameters continuously, so finite differences across nearby sets
    see the parameters only, never a change of step sequence (internal numerical
    differentiation, Bock 1981); replayed on its own steps a set reproduces ``integrate``
    exactly. Each step's error estimate is still computed: one above ``error_limit``
    (in units of the tolerance, as ``integrate``'s acceptance test) means the steps do not
    suit this set and ends the replay with status 5. Status 3 (non-finite state) or 4
    (mass matrix) ends it too. Returns (y_out, status, steps, output_max, largest error)."""
    n = y0.shape[0]
    n_out = t_out.shape[0]
    (work, k1, k2, k3, k4, k5, k6, k7, stage, y_new, y, y_out, output_max,
     pos0, vel0, ok) = _start(model, y0, t_out)
    if not ok:
        return y_out, 4, 0, output_max, 0.0
    t = t_out[0]
    next_out = 1
    status = 0
    steps = 0
    largest = 0.0
    for h in step_sizes:
        steps += 1
        if not _step(t, h, y, k1, k2, k3, k4, k5, k6, k7, stage, y_new, model, work):
            status = 4
            break
        error = _error_norm(h, y, y_new, k1, k3, k4, k5, k6, k7, rtol, atol)
        if not math.isfinite(error):
            status = 3
            break
        largest = max(largest, error)
        if error > error_limit:
            status = 5
            break
        next_out = _accept(t, h, y, y_new, k1, k7, t_out, y_out, next_out, output_max, model, work, pos0, vel0)
        t += h
    if status == 0 and next_out < n_out:
        status = 2                                  # the steps end before the last output time
    return y_out, status, steps, output_max, largest


@njit(cache=True, error_model="numpy", nogil=True)
def replay_or_integrate(model, y0, t_out, step_sizes, rtol, atol, max_step_s, max_steps):
    """``replay`` on ``step_sizes``; where those steps do not suit the set (status 5), or it
    fails on them, ``integrate`` with adaptive steps of its own. Returns what ``integrate`` does."""
    y_out, status, steps, output_max, _ = replay(model, y0, t_out, step_sizes, rtol, atol, REPLAY_ERROR_LIMIT)
    if status != 0:
        return integrate(model, y0, t_out, rtol, atol, max_step_s, max_steps)
    return y_out, status, steps, output_max, step_sizes.copy()


@njit(cache=True, error_model="numpy", inline="always")
def _one_set(models, s):
    """The ``model`` tuple of parameter set s from the stacked arrays of ``integrate_batch``."""
    return (models[0][s], models[1][s], models[2][s], models[3][s], models[4][s], models[5][s],
            models[6][s], models[7][s], models[8][s], models[9][s], models[10][s], models[11][s])


@njit(cache=True, error_model="numpy", nogil=True)
def integrate_batch(models, y0s, t_out, rtol, atol, max_step_s, max_steps, replay_steps, replay_counts,
                    forces_only):
    """``integrate`` (or ``replay_or_integrate`` on the first replay_counts[s] entries of
    replay_steps[s], where that count is positive) then ``observe`` for a tuple
    of stacked model arrays (leading axis = parameter set); replay_steps may
    have no rows when no set replays. ``forces_only``: ``observe_forces`` instead, and
    the arrays it does not fill have no sets. Returns the accepted steps of every set,
    padded with zeros, and their counts. Runs without the GIL, so callers can
    spread chunks over threads (a numba prange would compile everything twice)."""
    n_sets = y0s.shape[0]
    n_out = t_out.shape[0]
    y_out = np.full((n_sets, n_out, y0s.shape[1]), np.nan)
    status = np.zeros(n_sets, dtype=np.int64)
    steps = np.zeros(n_sets, dtype=np.int64)
    shapes = observe(_one_set(models, 0), t_out[:1], y0s[:1])      # only for the output shapes
    full = 0 if forces_only else n_sets
    positions = np.empty((n_sets, n_out) + shapes[0].shape[1:])
    velocities = np.empty((n_sets, n_out) + shapes[1].shape[1:])
    outputs = np.empty((n_sets, n_out, shapes[2].shape[1]))
    energies = np.empty((full, n_out, shapes[3].shape[1]))
    kinetic = np.empty((full, n_out))
    reactions = np.empty((full, n_out, shapes[5].shape[1]))
    residual = np.empty((full, n_out, 2))
    output_max = np.empty((n_sets, shapes[2].shape[1]))
    step_sizes = np.zeros((n_sets, 256))
    step_counts = np.zeros(n_sets, dtype=np.int64)
    for s in range(n_sets):
        model = _one_set(models, s)
        if replay_counts.shape[0] > 0 and replay_counts[s] > 0:
            result, code, count, highest, sizes = replay_or_integrate(
                model, y0s[s], t_out, replay_steps[s, :replay_counts[s]], rtol, atol, max_step_s, max_steps)
        else:
            result, code, count, highest, sizes = integrate(model, y0s[s], t_out, rtol, atol, max_step_s,
                                                            max_steps)
        if sizes.shape[0] > step_sizes.shape[1]:
            wider = np.zeros((n_sets, max(sizes.shape[0], 2 * step_sizes.shape[1])))
            wider[:, :step_sizes.shape[1]] = step_sizes
            step_sizes = wider
        step_counts[s] = sizes.shape[0]
        step_sizes[s, :sizes.shape[0]] = sizes
        output_max[s] = highest
        y_out[s] = result
        status[s] = code
        steps[s] = count
        if forces_only:
            seen_forces = observe_forces(model, t_out, result)
            positions[s] = seen_forces[0]
            velocities[s] = seen_forces[1]
            outputs[s] = seen_forces[2]
            continue
        seen = observe(model, t_out, result)
        positions[s] = seen[0]
        velocities[s] = seen[1]
        outputs[s] = seen[2]
        energies[s] = seen[3]
        kinetic[s] = seen[4]
        reactions[s] = seen[5]
        residual[s] = seen[6]
    return (y_out, status, steps, (positions, velocities, outputs, energies, kinetic, reactions, residual),
            output_max, step_sizes, step_counts)
