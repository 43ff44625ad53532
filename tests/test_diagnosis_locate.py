"""Diagnosis pieces on plain arrays, truth known: windows, change points, spectrum, whiteness,
feature correlation, noise estimates, the score test's algebra, signature match, the decision."""
from __future__ import annotations

from pathlib import Path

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


def _candidate(names, reduction, after, chi2, k=2):
    return {"names": names, "reduction": reduction, "structure_after": after, "bic": {"chi2": chi2}, "k_added": k}


def _base(structure, *, residual=None):
    """A base record: its training chi2 100 over 241 samples, a held-out residual (white by default:
    n_eff = n)."""
    residual = np.random.default_rng(3).normal(0, 1, 241) if residual is None else residual
    return {"structure": structure, "bic": {"chi2": 100.0, "n": 241}, "series": {"drop02": {"residual_n": residual}}}


BASE = _base(1.0)
LIMITS = {"reduction_threshold": 0.3, "structure_threshold": 2.0, "whiteness_p": 1e-9}


def test_decision_nothing_missing_on_a_null():
    singles = [_candidate(["viscera"], 0.05, 0.95, 90.0), _candidate(["arm_mass"], -0.1, 1.1, 80.0)]
    out = decision.decide(BASE, singles, None, **LIMITS)
    assert out["verdict"] == "nothing_missing" and out["chosen"] is None


def test_decision_extension_found_needs_the_reduction_beyond_its_threshold():
    base = _base(4.0)
    good = _candidate(["heel_pad_bottoming"], 0.6, 1.6, 50.0)
    assert decision.decide(base, [good], None, **LIMITS)["chosen"] is good
    short = _candidate(["heel_pad_bottoming"], 0.29, 1.6, 50.0)
    assert decision.decide(base, [short], None, **LIMITS)["verdict"] == "unexplained"


def test_the_correlation_time_of_an_ar1_series_is_its_closed_form():
    """AR(1) x_t = phi x_(t-1) + e_t: rho_k = phi^k, tau = 1 + 2 sum phi^k = (1 + phi) / (1 - phi)
    (9 at phi = 0.8); 20 000 samples estimate it to a few per cent (the truncation at the first
    non-positive lag drops a tail of order phi^k at k ~ 40)."""
    rng = np.random.default_rng(11)
    phi, e = 0.8, rng.normal(0, 1, 20000)
    x = np.empty_like(e)
    x[0] = e[0]
    for t in range(1, e.size):
        x[t] = phi * x[t - 1] + e[t]
    assert decision.correlation_time(x) == pytest.approx((1 + phi) / (1 - phi), rel=0.12)
    assert decision.correlation_time(rng.normal(0, 1, 20000)) == pytest.approx(1.0, abs=0.1)


def test_a_correlated_misfit_counts_as_its_effective_samples():
    """The same 20 % drop of the training RSS with three added parameters: against a white misfit of
    241 samples the information criterion calls it better (241 ln 0.8 + 3 ln 241 < 0); against a
    smooth one (20 and 7 Hz sampled at 1200 Hz: a correlation time of tens of samples, n_eff a
    handful) worse."""
    candidate = _candidate(["viscera"], 0.5, 1.0, 80.0, k=3)
    white = _base(4.0)
    smooth = _base(4.0, residual=np.sin(2 * np.pi * 20 * np.arange(241) / 1200)
                   + 0.5 * np.sin(2 * np.pi * 7 * np.arange(241) / 1200))
    assert decision.effective_samples(white) > 150 and decision.effective_samples(smooth) < 20
    assert decision.delta_ic(candidate, white) < 0 < decision.delta_ic(candidate, smooth)


def test_an_accepted_extension_that_leaves_structure_is_named_with_what_it_leaves():
    base = _base(5.0)
    partial = _candidate(["arm_mass"], 0.35, 3.2, 60.0)
    out = decision.decide(base, [partial], None, **LIMITS)
    assert out["verdict"] == "extension_found" and out["chosen"] is partial and out["remaining_structure"]
    assert decision.decide(base, [], None, **LIMITS)["verdict"] == "unexplained"
    # ... but a white residual of that size is noise, not missing physics
    assert decision.decide(base, [], None, **{**LIMITS, "whiteness_p": 0.5})["verdict"] == "nothing_missing"


def test_decision_pair_only_when_it_beats_the_single_by_the_threshold_again():
    base = _base(5.0)
    singles = [_candidate(["a"], 0.4, 3.0, 80.0), _candidate(["b"], 0.2, 4.0, 90.0)]
    pair = _candidate(["a", "b"], 0.75, 1.25, 40.0, k=4)
    assert decision.decide(base, singles, pair, **LIMITS)["chosen"] is pair
    small = _candidate(["a", "b"], 0.6, 2.0, 40.0, k=4)        # beats 0.4 by less than 0.3
    out = decision.decide(base, singles, small, **LIMITS)
    assert out["chosen"] is singles[0] and out["remaining_structure"]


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
    base = _base(4.0)
    flexible = _candidate(["plate_dynamics"], 0.45, 1.8, 50.0)     # below its own, higher threshold
    specific = _candidate(["heel_pad_bottoming"], 0.35, 1.9, 60.0)
    limits = {"reduction_threshold": {"plate_dynamics": 0.5, "heel_pad_bottoming": 0.2, "pair": 0.3},
              "structure_threshold": 2.0, "whiteness_p": 1e-9}
    out = decision.decide(base, [flexible, specific], None, **limits)
    assert out["chosen"] is specific
    # an entry without a threshold in the landing's thresholds (calibrated on other landings) cannot
    # be accepted, however much it removes
    reflex = _candidate(["stretch_reflex"], 0.9, 0.5, 80.0)
    assert decision.threshold_of(reflex, limits["reduction_threshold"]) == float("inf")
    assert decision.decide(base, [reflex], None, **limits)["chosen"] is None


def test_the_mismatch_window_is_the_run_of_bins_around_the_peak():
    from pipeline.diagnosis.stage import _hot_bins
    residual = np.where((TIME >= 0.060) & (TIME < 0.090), 0.4, 0.0) + np.where(TIME > 0.15, -0.1, 0.0)
    residual[int(0.075 * RATE_HZ)] = 0.5
    bins = window_errors(TIME, residual)["bins"]
    assert _hot_bins(bins, 0.075, +1) == pytest.approx((0.06, 0.09))


def test_base_parameters_at_their_bounds_are_named_with_the_bound():
    from pipeline.diagnosis.finding import bounds_sentence
    from pipeline.diagnosis.stage import base_at_bounds
    from pipeline.fit.problem import LINEAR, LOG, FreeParameter
    free = [FreeParameter("heel_pad.k_n_per_m", 1e4, 1e6, scale=LOG, stage="heel_pad"),
            FreeParameter("ankle.k_nm_per_rad", 10.0, 1000.0, scale=LOG, stage="torque"),
            FreeParameter("ankle.offset_rad", -0.2, 0.2, scale=LINEAR, stage="torque")]
    values = {"heel_pad.k_n_per_m": 1e6 * (1 - 1e-6), "ankle.k_nm_per_rad": 100.0, "ankle.offset_rad": -0.2}
    found = base_at_bounds(free, values)
    assert [(b["address"], b["bound"], b["limit"]) for b in found] == [
        ("heel_pad.k_n_per_m", "upper", 1e6), ("ankle.offset_rad", "lower", -0.2)]
    text = bounds_sentence(found)
    assert "2 parameters at a bound" in text and "heel_pad.k_n_per_m at the upper bound (1e+06)" in text
    assert bounds_sentence([]) == ""


def test_extension_intervals_propagate_the_refit_covariance_in_closed_form():
    """viscera on the seed model: f = sqrt(2 k1 / m) / (2 pi) and zeta = c / (m omega), so in ln
    coordinates sd(ln f) = sd(ln k1) / 2 and var(ln zeta) = sd_c^2 + sd_k1^2 / 4 - r sd_c sd_k1; the
    mass, an outer value the refit does not move, has no interval."""
    import math
    from types import SimpleNamespace

    import yaml

    from model import parameter_value, parse_parameters
    from model.library import EXTENSIONS
    from pipeline.diagnosis.candidates import Z95, free_parameters, parameter_intervals
    seed = yaml.safe_load((Path(__file__).resolve().parents[1] / "model" / "params" / "pain_challis_2006.yaml")
                          .read_text())
    params = parse_parameters(EXTENSIONS["viscera"].apply(seed, mass_kg=6.0, frequency_hz=5.0, damping_ratio=0.3))
    free = free_parameters("viscera", params)
    k1, c = (p.address for p in free)
    sd_k1, sd_c, r = 0.2, 0.1, 0.5
    uncertainty = {"sd_natural": {k1: sd_k1, c: sd_c}, "correlation": {k1: {k1: 1.0, c: r}, c: {k1: r, c: 1.0}},
                   "not_identifiable": [], "at_bound": [c]}
    fit = SimpleNamespace(params=params, free=free, values={p.address: float(parameter_value(params, p.address))
                                                              for p in free})
    out = parameter_intervals("viscera", fit, uncertainty)
    assert out["frequency_hz"]["value"] == pytest.approx(5.0, rel=1e-6) and out["frequency_hz"]["unit"] == "Hz"
    assert math.log(out["frequency_hz"]["high"] / 5.0) == pytest.approx(Z95 * sd_k1 / 2, rel=1e-3)
    sd_zeta = math.sqrt(sd_c ** 2 + sd_k1 ** 2 / 4 - r * sd_c * sd_k1)
    assert math.log(0.3 / out["damping_ratio"]["low"]) == pytest.approx(Z95 * sd_zeta, rel=1e-3)
    assert out["mass_kg"] == {"value": pytest.approx(6.0), "unit": "kg", "low": None, "high": None,
                              "refitted": False, "identifiable": None}
    assert out["frequency_hz"]["identifiable"] and not out["damping_ratio"]["identifiable"]   # c at its bound
    # a value the data do not fix: no interval of a million-fold, no overflow, said in words
    loose = {**uncertainty, "sd_natural": {k1: 400.0, c: sd_c}}
    frequency = parameter_intervals("viscera", fit, loose)["frequency_hz"]
    assert frequency["low"] is None and frequency["high"] is None and frequency["identifiable"] is False
    assert "more than a factor 1000" in frequency["note"]


def test_the_channels_a_verdict_rests_on_are_recorded_in_words():
    from pipeline.diagnosis.stage import channels
    from pipeline.fit.problem import Objective
    out = channels(Objective(grf_windows=((0.0, 0.05, 2.0), (0.05, 0.2, 1.0)), angle_tolerance_deg=2.0))
    assert out["decision"] == "held-out vertical GRF over 0-200 ms (RMS, % of each trial's peak)"
    assert out["refit"] == ["vertical GRF 0-50 ms after touchdown (weight 2)",
                            "vertical GRF 50-200 ms after touchdown (weight 1)",
                            "segment angles at the trial's angle time (tolerance 2 deg)"]
    assert len(channels(Objective(grf_windows=((0.0, 0.1, 1.0),)))["refit"]) == 1


def test_the_generic_model_predicts_a_residual_made_of_state_features_and_not_noise():
    """Two landings on one clock: a residual that is 0.3 x heel compression squared minus 0.1 x a
    joint velocity (plus small noise) is predicted on the held-out landing from the fit landing's
    coefficients (gain near 1, the two features its clues); pure noise is not (gain <= 0.05)."""
    from pipeline.diagnosis.generic import generic_gain
    rng = np.random.default_rng(5)
    t = np.linspace(0.0, 0.2, 241)

    def landing(phase):
        compression = np.clip(np.sin(np.pi * t / 0.06 + phase), 0, None) * 0.01
        return {"heel_compression_m2": compression ** 2 * 1e4, "knee_angular_velocity_rad_per_s":
                np.cos(2 * np.pi * 7 * t + phase), "time_since_touchdown_s": t}

    fit_f, held_f = landing(0.0), landing(0.3)
    shape = lambda f: 0.3 * f["heel_compression_m2"] - 0.1 * f["knee_angular_velocity_rad_per_s"]   # noqa: E731
    out = generic_gain([("a", fit_f, shape(fit_f) + rng.normal(0, 0.005, t.size))],
                       [("b", held_f, shape(held_f) + rng.normal(0, 0.005, t.size))])
    assert out["gain"] > 0.9
    assert {c["feature"] for c in out["clues"][:2]} == {"heel_compression_m2", "knee_angular_velocity_rad_per_s"}
    noise = generic_gain([("a", fit_f, rng.normal(0, 1, t.size))], [("b", held_f, rng.normal(0, 1, t.size))])
    assert noise["gain"] <= 0.05
