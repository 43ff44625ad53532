"""The generic residual model: what any smooth function of the model's own
state could take up of the base residual, out of sample. It measures
"unexplained" against something: a residual that a linear model in the base
simulation's state features (pipeline/diagnosis/features.py: heel-pad
compression and its powers and rate, the wobbling masses' displacements and
their cubes, the joint angular velocities, the forefoot's height, time since
touchdown) predicts on a landing it was not fitted to is structure the
model's physics lacks; one it cannot predict is misfit or noise.

Fit (SINDy-style, a ridge regression rather than a sparse one: a handful of
correlated features, a few hundred correlated samples): the fit trials'
residual on their standardised features plus an intercept, the ridge
parameter by generalised cross-validation over a log grid (Golub, Heath &
Wahba 1979). Test: each held-out trial's residual against the prediction
from its own features with the fit trials' coefficients and scaling,

    gain G = 1 - RMS(residual - prediction) / RMS(residual),

averaged over the held-out trials: the same statistic as a candidate's
held-out reduction, so the two compare directly. The features the model
leans on (the largest standardised coefficients) are the modeller's clue.
"""
from __future__ import annotations

import numpy as np

RIDGE_GRID = np.logspace(-4, 3, 29)          # x n: from nearly least squares to nearly the mean alone
CLUES = 5


def _matrix(features: dict, names: list) -> np.ndarray:
    return np.column_stack([np.asarray(features[n], float) for n in names])


def fit_ridge(x: np.ndarray, y: np.ndarray, /) -> tuple:
    """(coefficients, intercept, ridge) of y on standardised x, ridge by GCV."""
    n = y.size
    mean_y = float(y.mean())
    u, s, vt = np.linalg.svd(x, full_matrices=False)
    uty = u.T @ (y - mean_y)
    best = None
    for alpha in RIDGE_GRID:
        lam = alpha * n
        shrink = s ** 2 / (s ** 2 + lam)
        fitted = u @ (shrink * uty)
        rss = float(np.sum((y - mean_y - fitted) ** 2))
        df = float(shrink.sum()) + 1.0
        gcv = n * rss / max(n - df, 1.0) ** 2
        if best is None or gcv < best[0]:
            best = (gcv, lam, shrink)
    _, lam, shrink = best
    beta = vt.T @ (shrink / np.where(s > 0, s, 1.0) * uty)
    return beta, mean_y, lam / n


def generic_gain(fitted: list, held_out: list, /) -> dict:
    """{"gain", "per_trial", "clues", "ridge", "features"}.

    fitted, held_out: [(trial name, features {name: array}, residual array)] on one clock per trial
    (features.state_features of the base simulation, the base residual recorded - model). Features
    that are constant on the fit trials carry nothing and are left out."""
    names = sorted(set.intersection(*(set(f) for _, f, _ in fitted + held_out)))
    x = np.vstack([_matrix(f, names) for _, f, _ in fitted])
    y = np.concatenate([np.asarray(r, float) for _, _, r in fitted])
    centre, spread = x.mean(axis=0), x.std(axis=0)
    keep = spread > 1e-12 * np.maximum(1.0, np.abs(centre))
    names = [n for n, k in zip(names, keep) if k]
    centre, spread = centre[keep], spread[keep]
    z = (x[:, keep] - centre) / spread
    beta, intercept, ridge = fit_ridge(z, y)
    per_trial = {}
    for name, features, residual in held_out:
        r = np.asarray(residual, float)
        prediction = intercept + ((_matrix(features, names) - centre) / spread) @ beta
        rms = float(np.sqrt(np.mean(r ** 2)))
        per_trial[name] = 1.0 - float(np.sqrt(np.mean((r - prediction) ** 2))) / rms if rms > 0 else 0.0
    order = np.argsort(-np.abs(beta))[:CLUES]
    return {"gain": float(np.mean(list(per_trial.values()))) if per_trial else None, "per_trial": per_trial,
            "clues": [{"feature": names[i], "coefficient_per_sd": float(beta[i])} for i in order],
            "ridge": float(ridge), "features": names}
