"""The cheap sensitivity probe: a linearised one-parameter fit (a score test)
of each library extension against the base fit's residual, with what the
base fit can absorb projected out.

For an extension at a small size s0 around the fitted base, d is the change
of the fit engine's residual vector (same trials, channels, weights, time
shifts and prior rows: pipeline.fit.residuals) and r the residual at the
base solution (model minus recorded, engine units). J, the base fit's
Jacobian, spans what the base parameters can do; P = I - J J+ removes it.
The linearised fit r + a P d = 0 gives a = -(r . Pd) / |Pd|^2 (in units of
s0) and explains the share

    score = (r . Pd)^2 / (|Pd|^2 |r|^2)        in [0, 1]

of the residual's sum of squares. A negative a (the extension would have
to be negative) scores 0. ``absorbed`` = 1 - |Pd|^2 / |d|^2: the part of the
extension's effect the base fit would take up on its own (no evidence).
"""
from __future__ import annotations

import numpy as np

from model import simulate_batch
from model.library import ENTRIES, EXTENSIONS, measure_signature
from pipeline.diagnosis.candidates import probe_shapes
from pipeline.fit.residuals import fit_columns, trial_residuals


def residual_vector(table_sets, trials, *, shifts, objective, n_priors: int) -> np.ndarray:
    """The engine's residual vector (trial by trial, each channel in the engine's order; then zero prior rows) of one
    parameter set's simulations [(columns, ModelParameters) per trial]."""
    parts = []
    for (columns, params), trial in zip(table_sets, trials):
        channels = trial_residuals(columns, params, trial, shift_s=shifts.get(trial.name, 0.0), objective=objective)
        parts += list(channels.values())
    return np.concatenate(parts + [np.zeros(n_priors)])


# Directions of the Jacobian below this share of its largest singular value are not resolved; a
# response whose unabsorbed part is below the same share of its length is inside the span (what is
# left is round-off, and the score, being scale-free, would read that round-off as evidence).
RCOND = 1e-8


def projector(jacobian: np.ndarray, rcond: float = RCOND):
    """x -> x minus its least-squares projection on the columns of ``jacobian``."""
    u, s, _ = np.linalg.svd(np.asarray(jacobian, float), full_matrices=False)
    basis = u[:, s > rcond * (s[0] if s.size else 1.0)]
    return lambda x: x - basis @ (basis.T @ x)


def score(residual, response, project) -> dict:
    """{score, size_factor, absorbed} of one response (module docstring)."""
    d_perp = project(response)
    dd, rr = float(d_perp @ d_perp), float(residual @ residual)
    total = float(response @ response)
    if dd <= RCOND ** 2 * total or rr <= 0:
        return {"score": 0.0, "size_factor": 0.0, "absorbed": 1.0}
    rd = float(residual @ d_perp)
    a = -rd / dd
    return {"score": (rd * rd) / (dd * rr) if a > 0 else 0.0, "size_factor": a,
            "absorbed": 1.0 - dd / total if total > 0 else 1.0}


def simulate_sets(param_sets, trials, *, duration_s: float, rate_hz: float, variant: str = "wobbling") -> list:
    """[(fit columns, ModelParameters) per trial] for every parameter set (one batch)."""
    sets = [p.with_initial(t.initial) for p in param_sets for t in trials]
    results = simulate_batch(sets, variant=variant, duration_s=duration_s, output_rate_hz=rate_hz, forces_only=True)
    cells = [(fit_columns(r), s) for r, s in zip(results, sets)]
    return [cells[i * len(trials):(i + 1) * len(trials)] for i in range(len(param_sets))]


def signature_match(measured: dict, reference: dict) -> float:
    """0-1 agreement of two signature records (model.library.measure_signature): overlap of their
    windows (intersection over union) x 1 if the signs agree else 0.5, x 1 if both oscillate at
    frequencies within a factor 1.5 or neither oscillates, else 0.5."""
    if not measured.get("sign") or not reference.get("sign"):
        return 0.0
    a0, a1 = measured["window_start_s"], measured["window_end_s"]
    b0, b1 = reference["window_start_s"], reference["window_end_s"]
    union = max(a1, b1) - min(a0, b0)
    overlap = max(0.0, min(a1, b1) - max(a0, b0)) / union if union > 0 else 0.0
    sign = 1.0 if measured["sign"] == reference["sign"] else 0.5
    fa, fb = measured.get("frequency_hz"), reference.get("frequency_hz")
    frequency = 1.0 if (fa is None and fb is None) or (fa and fb and max(fa, fb) / min(fa, fb) <= 1.5) else 0.5
    return overlap * sign * frequency


def probe(params, trials, /, *, base_residual, jacobian, shifts, objective, n_priors: int,
          grf_residual_bw: dict, extensions=None, duration_s: float, rate_hz: float) -> list:
    """One record per extension, best first: name, score, size_factor (x the probe size), absorbed,
    values (the best probe shape), signature (of the response's vertical GRF on the first trial,
    in the direction the linearised fit gives it) and its match with the residual's.

    params: the fitted base; trials: the fit trials; base_residual, jacobian: the base fit's
    (engine units); grf_residual_bw: {"time_s", "residual", "scale"} of the first trial's residual
    for the signature comparison."""
    names = list(extensions or EXTENSIONS)
    mapping = params.to_mapping()
    shapes, owners = [], []
    for name in names:
        for values in probe_shapes(ENTRIES[name], mapping):
            shapes.append(ENTRIES[name].apply(mapping, **values))
            owners.append((name, values))
    from model import parse_parameters
    sims = simulate_sets([params] + [parse_parameters(s) for s in shapes], trials, duration_s=duration_s,
                         rate_hz=rate_hz, variant=objective.variant)
    base_vector = residual_vector(sims[0], trials, shifts=shifts, objective=objective, n_priors=n_priors)
    offset = np.asarray(base_residual, float) - base_vector      # zero but for round-off: the same residual path
    project = projector(jacobian)
    measured = measure_signature(grf_residual_bw["time_s"], grf_residual_bw["residual"],
                                 scale=grf_residual_bw["scale"])
    best = {}
    for (name, values), cells in zip(owners, sims[1:]):
        response = residual_vector(cells, trials, shifts=shifts, objective=objective, n_priors=n_priors) - base_vector
        record = score(np.asarray(base_residual, float), response, project)
        if name not in best or record["score"] > best[name]["score"]:
            columns = cells[0][0]
            base_columns = sims[0][0][0]
            # what the residual (recorded - base) would be if the recording held this extension
            change = np.asarray(columns["grf_y_n"]) - np.asarray(base_columns["grf_y_n"])
            change *= np.sign(record["size_factor"]) or 1.0
            time = np.asarray(columns["time_from_touchdown_s"])
            keep = time <= objective.end_s + 1e-9
            response_signature = measure_signature(time[keep], change[keep],
                                                   scale=float(np.ptp(base_columns["grf_y_n"])))
            best[name] = {"name": name, **record, "values": dict(values),
                          "response_signature": response_signature,
                          "signature_match": signature_match(measured, response_signature),
                          "round_off": float(np.max(np.abs(offset))) if offset.size else 0.0}
    return sorted(best.values(), key=lambda r: (-r["score"], -r["signature_match"]))
