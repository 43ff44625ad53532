"""The benchmark's statistics, pure: binomial intervals, the oracle's detectability rule, power
curves and the minimum detectable size, and the extension-balanced accuracy.

* Clopper-Pearson: the exact binomial interval from beta quantiles (Clopper & Pearson 1934,
  Biometrika 26:404); the two-sided 95 % interval, and the one-sided 95 % upper bound that a
  false-positive rate is quoted with (0 of n: 1 - 0.05^(1/n), the "rule of three" 3/n for large n).
* Detectable: an oracle gain above the distribution-free 95 % order statistic of the same search's
  gains on null subjects (calibrate.order_statistic: the k-th smallest of n, k = ceil(0.95 (n + 1)),
  at most n; with fewer than 19 nulls that is the largest, exceeded by a new null with probability
  1 / (n + 1) > 5 %, and the record says so).
* Power curve: per size, the share detected; made non-decreasing in size by pooling adjacent
  violators (the maximum-likelihood monotone estimate, weights the case counts), then interpolated
  linearly in log size. The size at a power is reported only inside the sizes tested: below the
  smallest it is "at most the smallest", above the largest "beyond the largest", never extrapolated.
"""
from __future__ import annotations

import math

import numpy as np
from scipy.stats import beta

from benchmarks.diagnosis.calibrate import order_statistic


def clopper_pearson(k: int, n: int, level: float = 0.95) -> tuple:
    """The two-sided exact interval (lo, hi) for k successes in n trials."""
    if n <= 0 or not 0 <= k <= n:
        raise ValueError(f"clopper_pearson: expected 0 <= k <= n, n >= 1, got k={k}, n={n}")
    alpha = 1.0 - level
    lo = 0.0 if k == 0 else float(beta.ppf(alpha / 2, k, n - k + 1))
    hi = 1.0 if k == n else float(beta.ppf(1 - alpha / 2, k + 1, n - k))
    return lo, hi


def upper_bound(k: int, n: int, level: float = 0.95) -> float:
    """The one-sided exact upper confidence bound for k successes in n trials."""
    if n <= 0 or not 0 <= k <= n:
        raise ValueError(f"upper_bound: expected 0 <= k <= n, n >= 1, got k={k}, n={n}")
    return 1.0 if k == n else float(beta.ppf(level, k + 1, n - k))


def rate(k: int, n: int) -> dict:
    """{k, n, rate, interval95 (two-sided), upper95 (one-sided)}; rate None when n = 0."""
    if n == 0:
        return {"k": 0, "n": 0, "rate": None, "interval95": None, "upper95": None}
    return {"k": int(k), "n": int(n), "rate": k / n, "interval95": list(clopper_pearson(k, n)),
            "upper95": upper_bound(k, n)}


def detection_threshold(null_gains) -> dict:
    """The oracle gain a new null exceeds with probability <= 5 % (when n >= 19; see module)."""
    values = [float(v) for v in null_gains]
    if not values:
        return {"threshold": None, "n": 0, "exceedance": None}
    threshold, k, p = order_statistic(values)
    return {"threshold": threshold, "n": len(values), "k": k, "exceedance": p}


def detectable(gain: float, threshold: dict) -> bool | None:
    """Whether an oracle gain exceeds the null threshold (None when there is no null distribution)."""
    if threshold is None or threshold.get("threshold") is None:
        return None
    return bool(gain > threshold["threshold"])


def monotone(rates, weights) -> np.ndarray:
    """The non-decreasing sequence closest to ``rates`` in weighted least squares (pool adjacent
    violators): the maximum-likelihood estimate of binomial rates known to rise with size."""
    blocks = []                                      # [mean, weight, count]
    for r, w in zip(rates, weights):
        blocks.append([float(r), float(w), 1])
        while len(blocks) > 1 and blocks[-2][0] > blocks[-1][0]:
            m2, w2, c2 = blocks.pop()
            m1, w1, c1 = blocks.pop()
            blocks.append([(m1 * w1 + m2 * w2) / (w1 + w2), w1 + w2, c1 + c2])
    return np.array([m for m, _, c in blocks for _ in range(c)])


def size_at_power(sizes, detected, counts, power: float) -> dict:
    """The smallest size at which the monotone power curve reaches ``power``, interpolated linearly in
    log size: {"size": float or None, "bound": "interpolated" | "at_most_smallest" | "beyond_largest"}."""
    order = np.argsort(np.asarray(sizes, float))
    sizes = np.asarray(sizes, float)[order]
    counts = np.asarray(counts, float)[order]
    rates = np.asarray(detected, float)[order] / counts
    curve = monotone(rates, counts)
    if curve[0] >= power:
        return {"size": float(sizes[0]), "bound": "at_most_smallest"}
    above = np.flatnonzero(curve >= power)
    if above.size == 0:
        return {"size": None, "bound": "beyond_largest"}
    j = int(above[0])
    x0, x1 = math.log(sizes[j - 1]), math.log(sizes[j])
    y0, y1 = curve[j - 1], curve[j]
    return {"size": float(math.exp(x0 + (power - y0) / (y1 - y0) * (x1 - x0))), "bound": "interpolated"}


def interpolate_log(x, xs, ys) -> float | None:
    """ys at x, linear in log x and log |y| between the tabulated points (None outside them)."""
    xs, ys = np.asarray(xs, float), np.asarray(ys, float)
    if x is None or x < xs.min() - 1e-15 or x > xs.max() * (1 + 1e-12) or np.any(ys <= 0):
        return None
    return float(np.exp(np.interp(math.log(x), np.log(xs), np.log(ys))))


def balanced_accuracy(groups: dict) -> dict:
    """{"rate", "by_group": {g: rate(k, n)}} with each group weighted equally (groups with n = 0 left
    out); groups: name -> (correct, n)."""
    by_group = {g: rate(k, n) for g, (k, n) in groups.items() if n}
    if not by_group:
        return {"rate": None, "by_group": {}, "groups": 0}
    return {"rate": float(np.mean([r["rate"] for r in by_group.values()])), "by_group": by_group,
            "groups": len(by_group)}
