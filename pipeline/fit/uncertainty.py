"""Uncertainty and identifiability of fitted parameters (Pain & Challis 2004
warn that such models hide compensating errors).

Method: a linearised block wild bootstrap around the solution. Each
replicate draws new data y* = f(theta) + s * e, where e are the fit's own
residuals and s random signs (Rademacher), one sign per block of
consecutive GRF samples as long as the residual's correlation length (its
autocorrelation first falls below 1/e), one per angle residual; and new prior
pseudo-observations (each prior's centre + sd x N(0, 1)). The refit of each
replicate is the Gauss-Newton step of the Jacobian at the solution,
delta = (J'J)^-1 (J_data' s e + J_prior' eps), so a replicate costs no
simulation. Replicates are seeded: the same fit gives the same numbers.

What it says: the spread of the estimator under the fit's actual misfit
(model error as well as noise, with its time structure) and the priors'
own spread. What it does not: non-linearity beyond the Jacobian (a profile
would), and trial-to-trial variation (one fit trial; the validation trials
show that).

Criteria (stated in the output): a pair trades off when |r| >= 0.8; a
parameter with a prior is not identified by the data when its bootstrap sd
is more than 0.7 of the prior sd (the data remove less than half of the
prior's variance); one without a prior when its sd exceeds 0.5 in ln (a
factor 1.65) on a log scale or a quarter of its bound width on a linear
one. A parameter at a bound is flagged as such (the linearisation does not
hold there).
"""
from __future__ import annotations

import numpy as np

from pipeline.fit.problem import LOG

TRADEOFF_R = 0.8
PRIOR_SD_RATIO = 0.7
LOG_SD_LIMIT = 0.5
LINEAR_WIDTH_FRACTION = 0.25
DEFAULT_REPLICATES = 1000
DEFAULT_SEED = 20060119           # fixed: the seed paper's J Biomech issue date, nothing more


def correlation_length(series) -> int:
    """First lag at which the autocorrelation falls below 1/e (at least 1) [samples]."""
    series = np.asarray(series, dtype=float) - np.mean(series)
    if len(series) < 3 or not np.any(series):
        return 1
    full = np.correlate(series, series, mode="full")[len(series) - 1:]
    normalised = full / full[0]
    below = np.flatnonzero(normalised < np.exp(-1.0))
    return int(below[0]) if below.size else len(series)


def _blocks(labels):
    """Row indices of the data residuals grouped into sign blocks, and the prior rows."""
    groups, priors = {}, []
    for row, (trial, channel, _) in enumerate(labels):
        if trial == "priors":
            priors.append(row)
        else:
            groups.setdefault((trial, channel), []).append(row)
    return groups, priors


def bootstrap(result, /, *, replicates: int = DEFAULT_REPLICATES, seed: int = DEFAULT_SEED,
              priors=()) -> dict:
    """Uncertainty of a FitResult's free parameters (see the module docstring).

    priors: the objective's Prior list (for the identifiability criterion).
    Returns method, replicates, seed, block_length_samples, sd_natural
    {address: sd of ln value or value}, relative_sd {address}, sd {address:
    file units, linearised}, correlation {a: {b: r}}, tradeoff_pairs
    [[a, b, r]], threshold_r, not_identifiable [{address, reason}],
    at_bound [address].
    """
    J = np.asarray(result.jacobian, dtype=float)
    r = result.residual_vector
    labels = result.labels
    free = result.free
    addresses = [p.address for p in free]
    groups, prior_rows = _blocks(labels)
    rng = np.random.default_rng(seed)
    # columns scaled to unit norm first: natural units differ by orders of magnitude (seconds vs ln)
    norms = np.linalg.norm(J, axis=0)
    unseen = {addresses[j] for j in np.flatnonzero(norms == 0)}     # the residuals do not depend on it
    norms[norms == 0] = 1.0
    scaled = J / norms
    inverse = np.linalg.pinv(scaled.T @ scaled, rcond=1e-12, hermitian=True) / np.outer(norms, norms)
    lengths = {}
    signs_per_group = {}
    for key, rows in groups.items():
        length = correlation_length(r[rows]) if key[1] == "grf" else 1
        lengths[f"{key[0]}.{key[1]}"] = length
        n_blocks = -(-len(rows) // length)
        signs = rng.choice([-1.0, 1.0], size=(replicates, n_blocks))
        signs_per_group[key] = np.repeat(signs, length, axis=1)[:, :len(rows)]
    eps = rng.standard_normal((replicates, len(prior_rows)))
    pseudo = np.zeros((replicates, len(r)))
    for key, rows in groups.items():
        pseudo[:, rows] = signs_per_group[key] * r[rows]
    pseudo[:, prior_rows] = eps
    draws = pseudo @ J @ inverse.T
    sd_natural = draws.std(axis=0, ddof=1)
    with np.errstate(invalid="ignore", divide="ignore"):
        correlation = np.corrcoef(draws, rowvar=False) if len(addresses) > 1 else np.ones((1, 1))
    correlation = np.nan_to_num(correlation, nan=0.0)
    values = result.values
    relative, sd_file = {}, {}
    for p, sd in zip(free, sd_natural):
        value = values[p.address]
        if p.scale == LOG:
            relative[p.address], sd_file[p.address] = float(sd), float(abs(value) * sd)
        else:
            relative[p.address] = float(sd / abs(value)) if value else float("inf")
            sd_file[p.address] = float(sd)
    prior_sd = {prior.address: prior.sd for prior in priors}
    not_identifiable, at_bound = [], []
    for p, sd in zip(free, sd_natural):
        if p.bound_reached(values[p.address]):
            at_bound.append(p.address)
        if p.address in unseen:
            # its sd would read 0 (no draw moves it): a zero-width interval of a value the data never saw
            not_identifiable.append({"address": p.address, "reason": "the fitted residuals do not depend on it "
                                     "(a zero Jacobian column): the data say nothing of it"})
        elif p.address in prior_sd:
            ratio = sd / prior_sd[p.address]
            if ratio > PRIOR_SD_RATIO:
                not_identifiable.append({"address": p.address, "reason":
                                         f"bootstrap sd {ratio:.2f} of the prior sd (> {PRIOR_SD_RATIO}): "
                                         "the data add little to the prior"})
        elif p.scale == LOG and sd > LOG_SD_LIMIT:
            not_identifiable.append({"address": p.address, "reason":
                                     f"bootstrap sd {sd:.2f} in ln (> {LOG_SD_LIMIT}, a factor 1.65)"})
        elif p.scale != LOG and sd > LINEAR_WIDTH_FRACTION * (p.upper - p.lower):
            not_identifiable.append({"address": p.address, "reason":
                                     f"bootstrap sd {sd:.3g} > {LINEAR_WIDTH_FRACTION} of the bound width"})
    pairs = []
    for i in range(len(addresses)):
        for j in range(i + 1, len(addresses)):
            if abs(correlation[i, j]) >= TRADEOFF_R:
                pairs.append([addresses[i], addresses[j], float(correlation[i, j])])
    return {
        "method": ("linearised block wild bootstrap around the solution (Rademacher signs per block of the "
                   "GRF residual's correlation length, per angle residual; prior pseudo-observations redrawn "
                   "from N(centre, sd)); each replicate one Gauss-Newton step with the Jacobian at the solution"),
        "replicates": int(replicates), "seed": int(seed), "block_length_samples": lengths,
        "sd_natural": dict(zip(addresses, map(float, sd_natural))), "relative_sd": relative, "sd": sd_file,
        "correlation": {a: {b: float(correlation[i, j]) for j, b in enumerate(addresses)}
                        for i, a in enumerate(addresses)},
        "tradeoff_pairs": pairs, "threshold_r": TRADEOFF_R,
        "not_identifiable": not_identifiable, "at_bound": at_bound,
        "criteria": (f"trade-off: |r| >= {TRADEOFF_R}; not identifiable: the residuals do not depend on it, "
                     f"sd > {PRIOR_SD_RATIO} x prior sd "
                     f"(with a prior), sd > {LOG_SD_LIMIT} in ln (log scale, no prior), sd > "
                     f"{LINEAR_WIDTH_FRACTION} x bound width (linear, no prior)"),
    }
