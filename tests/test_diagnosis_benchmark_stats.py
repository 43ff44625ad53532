"""The diagnosis benchmark's statistics against closed forms: the Clopper-Pearson interval, the
oracle's detectability rule, the power curve's size at a given power on a known logistic."""
from __future__ import annotations

import math

import numpy as np
import pytest

from benchmarks.diagnosis.stats import (balanced_accuracy, clopper_pearson, detectable, detection_threshold,
                                        interpolate_log, monotone, size_at_power, upper_bound)


def test_clopper_pearson_at_the_ends_is_a_power_of_alpha():
    # k = 0: the upper limit solves (1 - p)^n = alpha/2; k = n: the lower limit solves p^n = alpha/2
    for n in (1, 9, 30, 59):
        assert clopper_pearson(0, n) == pytest.approx((0.0, 1 - 0.025 ** (1 / n)), rel=1e-10)
        assert clopper_pearson(n, n) == pytest.approx((0.025 ** (1 / n), 1.0), rel=1e-10)
        assert upper_bound(0, n) == pytest.approx(1 - 0.05 ** (1 / n), rel=1e-10)


def test_clopper_pearson_inverts_the_binomial_tails():
    # the defining property: P(X >= k | lo) = alpha/2 and P(X <= k | hi) = alpha/2
    from scipy.stats import binom
    for k, n in ((5, 16), (1, 30), (12, 20)):
        lo, hi = clopper_pearson(k, n)
        assert binom.sf(k - 1, n, lo) == pytest.approx(0.025, rel=1e-8)
        assert binom.cdf(k, n, hi) == pytest.approx(0.025, rel=1e-8)
    # the two figures of a committed benchmark read earlier: 5 of 16 about 11-59 %, 0 of 9 at most about 28 %
    lo, hi = clopper_pearson(5, 16)
    assert (round(lo, 2), round(hi, 2)) == (0.11, 0.59)
    assert round(upper_bound(0, 9), 2) == 0.28


def test_clopper_pearson_refuses_impossible_counts():
    with pytest.raises(ValueError, match="0 <= k <= n"):
        clopper_pearson(3, 2)
    with pytest.raises(ValueError, match="n >= 1"):
        upper_bound(0, 0)


def test_detectable_means_above_the_nulls_95_percent_order_statistic():
    nulls = np.linspace(0.0, 0.59, 60)[1:]           # 59 nulls: the 57th smallest is the threshold
    threshold = detection_threshold(nulls)
    assert threshold["k"] == 57 and threshold["threshold"] == pytest.approx(sorted(nulls)[56])
    assert threshold["exceedance"] == pytest.approx(3 / 60)
    assert detectable(threshold["threshold"] + 1e-9, threshold)
    assert not detectable(threshold["threshold"], threshold)
    few = detection_threshold([0.1, 0.3, 0.2])      # fewer than 19: the largest, exceeded with 1/(n+1)
    assert few["threshold"] == 0.3 and few["exceedance"] == pytest.approx(0.25)
    assert detectable(0.5, detection_threshold([])) is None


def test_monotone_pools_adjacent_violators_by_weight():
    assert monotone([0.0, 0.5, 0.25, 1.0], [2, 2, 2, 2]).tolist() == [0.0, 0.375, 0.375, 1.0]
    assert monotone([1.0, 0.0], [1, 3]).tolist() == [0.25, 0.25]
    assert monotone([0.1, 0.2], [1, 1]).tolist() == [0.1, 0.2]


def _logistic(x, x50, slope):
    return 1.0 / (1.0 + np.exp(-slope * (np.log(x) - math.log(x50))))


def test_size_at_power_recovers_a_known_logistic():
    # power = 1 / (1 + exp(-b (ln s - ln s50))): s at power p is s50 exp(logit(p) / b)
    x50, slope = 3.0e9, 2.5
    sizes = np.geomspace(1e8, 1e11, 61)
    counts = np.full(sizes.size, 10_000)
    detected = np.round(_logistic(sizes, x50, slope) * counts)
    for p in (0.5, 0.9):
        exact = x50 * math.exp(math.log(p / (1 - p)) / slope)
        # linear interpolation of a smooth curve on a grid of step ln(1000)/60: relative error << 1 %
        assert size_at_power(sizes, detected, counts, p)["size"] == pytest.approx(exact, rel=5e-3)


def test_size_at_power_from_sampled_detections():
    rng = np.random.default_rng(5)
    x50, slope = 8.0, 3.0
    sizes = np.geomspace(1.0, 64.0, 13)
    counts = np.full(sizes.size, 400)
    detected = rng.binomial(counts, _logistic(sizes, x50, slope))
    found = size_at_power(sizes, detected, counts, 0.5)
    # 400 draws a size: the rate's SD <= 0.025, the curve's slope in ln s at p = 0.5 is b/4 = 0.75,
    # so ln s50 is off by about 0.025 / 0.75 = 0.033: 10 % is three of those
    assert found["bound"] == "interpolated" and found["size"] == pytest.approx(x50, rel=0.10)


def test_size_at_power_never_extrapolates():
    sizes, counts = [1.0, 2.0, 4.0], [2, 2, 2]
    assert size_at_power(sizes, [0, 0, 1], counts, 0.9) == {"size": None, "bound": "beyond_largest"}
    assert size_at_power(sizes, [2, 2, 2], counts, 0.5) == {"size": 1.0, "bound": "at_most_smallest"}
    # 0 -> 1 between 2 and 4 (one of two at 4): 0.5 reached exactly at 4
    assert size_at_power(sizes, [0, 0, 1], counts, 0.5)["size"] == pytest.approx(4.0)
    assert size_at_power([4.0, 1.0, 2.0], [2, 0, 0], [2, 2, 2], 0.5)["size"] == pytest.approx(2 * math.sqrt(2))


def test_interpolate_log_is_exact_on_a_power_law():
    xs = [1.0, 10.0, 100.0]
    ys = [2.0 * x ** 1.5 for x in xs]
    assert interpolate_log(31.6, xs, ys) == pytest.approx(2.0 * 31.6 ** 1.5, rel=1e-9)
    assert interpolate_log(1000.0, xs, ys) is None and interpolate_log(None, xs, ys) is None


def test_balanced_accuracy_weights_each_group_equally():
    out = balanced_accuracy({"a": (9, 10), "b": (0, 2), "c": (0, 0)})
    assert out["rate"] == pytest.approx((0.9 + 0.0) / 2) and out["groups"] == 2
    assert balanced_accuracy({"a": (0, 0)})["rate"] is None
