"""Diagnosis pieces on plain arrays, truth known: windows, change points, spectrum, whiteness,
feature correlation, noise estimates, the score test's algebra, signature match, the decision."""
from __future__ import annotations

import numpy as np
import pytest

from pipeline.diagnosis import decide as decision
from pipeline.diagnosis.locate import (change_points, feature_correlations, ljung_box, locate, spectrum,
                                       window_errors)
from pipeline.diagnosis.noise import difference_noise_sd, quiet_noise_sd, trial_spread

RATE_HZ = 1200.0
TIME = np.arange(0, int(0.2 * RATE_HZ) + 1) / RATE_HZ     # 0-200 ms at the seed's plate rate


def test_a_bump_is_located_in_its_window_and_bins():
    residual = np.where((TIME >= 0.050) & (TIME < 0.080), 0.5, 0.0)
    out = window_errors(TIME, residual)
    assert out["windows"]["40-100"]["mean"] == pytest.approx(0.5 * 30 / 60, abs=0.5 / 60 * 1.01)   # 30 of 60 ms
    assert out["windows"]["0-15"]["rms"] == 0.0 and out["windows"]["100-200"]["rms"] == 0.0
    hot = [b for b in out["bins"] if b["rms"] > 0]
    assert [(round(b["start_s"], 3), round(b["end_s"], 3)) for b in hot] == [(0.05, 0.06), (0.06, 0.07), (0.07, 0.08)]


def test_change_points_of_a_piecewise_mean_within_two_samples():
    rng = np.random.default_rng(1)
    truth = [60, 150]
    mean = np.zeros(TIME.size)
    mean[60:150] = 1.0
    mean[150:] = -0.5
    noise_sd = 0.1       # steps of 10 and 15 noise SDs: the segmentation must find both, and only them
    points = change_points(mean + rng.normal(0, noise_sd, TIME.size), noise_sd=noise_sd)
    assert len(points) == 2
    assert all(abs(p - t) <= 2 for p, t in zip(points, truth))


def test_pure_noise_has_no_change_point():
    rng = np.random.default_rng(2)
    assert change_points(rng.normal(0, 1.0, TIME.size), noise_sd=1.0) == []


def test_dominant_frequency_of_a_residual_within_half_the_resolution():
    for f in (25.0, 60.0, 110.0):
        out = spectrum(TIME, 0.3 * np.sin(2 * np.pi * f * TIME))
        assert out["dominant_hz"] == pytest.approx(f, abs=out["resolution_hz"] / 2)


def test_white_noise_passes_ljung_box_at_its_nominal_rate():
    # 400 white records: the rejection rate at p < 0.05 is 5 %; the binomial 99.9 % band for n = 400 is 1.5-9.5 %
    rng = np.random.default_rng(3)
    rejected = np.mean([ljung_box(rng.normal(0, 1, TIME.size))["p_value"] < 0.05 for _ in range(400)])
    assert 0.015 <= rejected <= 0.095


def test_a_correlated_residual_fails_ljung_box():
    rng = np.random.default_rng(4)
    e = rng.normal(0, 1, TIME.size)
    ar = np.zeros_like(e)
    for k in range(1, e.size):
        ar[k] = 0.6 * ar[k - 1] + e[k]
    assert ljung_box(ar)["p_value"] < 1e-6


def test_feature_correlation_finds_the_feature_and_its_lag():
    rng = np.random.default_rng(5)
    features = {name: np.cumsum(rng.normal(0, 1, TIME.size)) for name in ("a", "b", "c")}
    lag = 3           # samples: the residual follows feature b 2.5 ms later
    residual = np.concatenate([np.zeros(lag), 0.3 * features["b"][:-lag]]) + rng.normal(0, 0.05, TIME.size)
    top = feature_correlations(TIME, residual, features)[0]
    assert top["feature"] == "b" and top["r"] > 0.95
    assert top["lag_s"] == pytest.approx(lag / RATE_HZ)


def test_locate_reports_window_frequency_and_whiteness_together():
    rng = np.random.default_rng(6)
    bump = np.where(TIME > 0.06, np.exp(-(TIME - 0.06) / 0.05) * np.sin(2 * np.pi * 40 * (TIME - 0.06)), 0.0)
    out = locate(TIME, bump + rng.normal(0, 0.01, TIME.size), noise_sd=0.01, scale=1.0)
    assert out["signature"]["window_start_s"] == pytest.approx(0.06, abs=0.004)
    assert out["dominant_hz"] == pytest.approx(40.0, abs=out["resolution_hz"] / 2)
    assert out["signature"]["frequency_hz"] == pytest.approx(40.0, rel=0.1)
    assert out["whiteness"]["p_value"] < 1e-6


def test_noise_from_the_record_itself():
    rng = np.random.default_rng(7)
    smooth = 10000.0 * np.sin(np.pi * TIME / 0.4) ** 2                 # a landing-like force [N]
    record = np.tile(smooth, 10) + rng.normal(0, 2.0, TIME.size * 10)
    # MAD of n second differences: relative SE about 1.1 / sqrt(n) ~ 2 % here; 10 % allows for the signal's curvature
    assert difference_noise_sd(record) == pytest.approx(2.0, rel=0.10)
    quiet = 5.0 + 0.3 * np.arange(2400) / 1200 + rng.normal(0, 2.0, 2400)    # offset and drift are not noise
    assert quiet_noise_sd(quiet) == pytest.approx(2.0, rel=0.05)


def test_trial_spread_of_identical_trials_is_their_noise():
    from types import SimpleNamespace
    rng = np.random.default_rng(8)
    trials = [SimpleNamespace(time_s=TIME, grf_y_n=np.sin(TIME * 30) + rng.normal(0, 1.0, TIME.size)) for _ in range(30)]
    assert trial_spread(trials, end_s=0.2) == pytest.approx(1.0, rel=0.05)


def _candidate(names, reduction, after, bic):
    return {"names": names, "reduction": reduction, "structure_after": after, "bic": {"bic": bic}}


BASE = {"structure": 1.0, "bic": {"bic": 100.0}}
LIMITS = {"reduction_threshold": 0.3, "structure_threshold": 2.0}


def test_decision_nothing_missing_on_a_null():
    singles = [_candidate(["viscera"], 0.05, 0.95, 90.0), _candidate(["arm_mass"], -0.1, 1.1, 80.0)]
    out = decision.decide(BASE, singles, None, whiteness_p=1e-9, **LIMITS)
    assert out["verdict"] == "nothing_missing" and out["chosen"] is None


def test_decision_extension_found_needs_reduction_and_bic():
    base = {"structure": 4.0, "bic": {"bic": 100.0}}
    good = _candidate(["heel_pad_bottoming"], 0.6, 1.6, 50.0)
    assert decision.decide(base, [good], None, whiteness_p=1e-9, **LIMITS)["chosen"] is good
    worse_bic = _candidate(["heel_pad_bottoming"], 0.6, 1.6, 150.0)
    assert decision.decide(base, [worse_bic], None, whiteness_p=1e-9, **LIMITS)["verdict"] == "unexplained"


def test_decision_unexplained_when_the_best_leaves_a_structured_residual():
    base = {"structure": 5.0, "bic": {"bic": 100.0}}
    partial = _candidate(["arm_mass"], 0.35, 3.2, 60.0)
    out = decision.decide(base, [partial], None, whiteness_p=1e-9, **LIMITS)
    assert out["verdict"] == "unexplained" and out["partial"] is partial
    # ... but a white residual of that size is noise, not missing physics
    assert decision.decide(base, [], None, whiteness_p=0.5, **LIMITS)["verdict"] == "nothing_missing"


def test_decision_pair_only_when_it_beats_the_single_by_the_threshold_again():
    base = {"structure": 5.0, "bic": {"bic": 100.0}}
    singles = [_candidate(["a"], 0.4, 3.0, 80.0), _candidate(["b"], 0.2, 4.0, 90.0)]
    pair = _candidate(["a", "b"], 0.75, 1.25, 40.0)
    assert decision.decide(base, singles, pair, whiteness_p=1e-9, **LIMITS)["chosen"] is pair
    small = _candidate(["a", "b"], 0.6, 2.0, 40.0)        # beats 0.4 by less than 0.3
    assert decision.decide(base, singles, small, whiteness_p=1e-9, **LIMITS)["verdict"] == "unexplained"


def test_a_flat_quiet_plate_falls_back_to_the_landing_and_never_to_zero():
    from types import SimpleNamespace
    from pipeline.diagnosis.noise import noise_estimates
    rng = np.random.default_rng(9)
    smooth = 10000.0 * np.sin(np.pi * TIME / 0.4) ** 2
    noisy = [SimpleNamespace(time_s=TIME, grf_y_n=smooth + rng.normal(0, 3.0, TIME.size)) for _ in range(2)]
    out = noise_estimates(noisy, quiet_n=np.zeros(200))        # an export whose unloaded plate reads 0 N
    assert "second differences" in out["source"] and out["plate_noise_n"] == pytest.approx(3.0, rel=0.3)
    clean = [SimpleNamespace(time_s=TIME, grf_y_n=np.round(smooth, -3)) for _ in range(2)]   # no noise at all
    assert noise_estimates(clean, quiet_n=np.zeros(200))["plate_noise_n"] > 0


def test_decision_with_a_threshold_per_extension():
    base = {"structure": 4.0, "bic": {"bic": 100.0}}
    flexible = _candidate(["plate_dynamics"], 0.45, 1.8, 50.0)     # below its own, higher threshold
    specific = _candidate(["heel_pad_bottoming"], 0.35, 1.9, 60.0)
    limits = {"reduction_threshold": {"plate_dynamics": 0.5, "heel_pad_bottoming": 0.2, "pair": 0.3},
              "structure_threshold": 2.0}
    out = decision.decide(base, [flexible, specific], None, whiteness_p=1e-9, **limits)
    assert out["chosen"] is specific


def test_the_mismatch_window_is_the_run_of_bins_around_the_peak():
    from pipeline.diagnosis.stage import _hot_bins
    residual = np.where((TIME >= 0.060) & (TIME < 0.090), 0.4, 0.0) + np.where(TIME > 0.15, -0.1, 0.0)
    residual[int(0.075 * RATE_HZ)] = 0.5
    bins = window_errors(TIME, residual)["bins"]
    assert _hot_bins(bins, 0.075, +1) == pytest.approx((0.06, 0.09))
