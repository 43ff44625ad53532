"""The fit's GRF windows weighed by what the force rate resolves of the impact.

Truth: a heel-first landing's vertical GRF is a half-sine impact peak rising in
5 ms on a slow body-weight wave. Sampled at 1200 Hz the peak is in the record;
sampled at 100 Hz the samples can straddle it (a sample every 10 ms against a
10 ms impact), so the record cannot say whether a model's impact peak is
right, and a model that is exactly right can still miss the record at the
impact by the whole peak, depending only on where the samples fall.
"""
import numpy as np
import pytest

from pipeline.fit.problem import Objective, TrialData
from pipeline.fit.residuals import (rate_sample_weights, rate_weighted_windows, rate_weighting_text,
                                    trial_residuals)
from pipeline.forces import PEAK_SHORTFALL_LIMIT

WINDOWS = ((0.0, 0.05, 2.0), (0.05, 0.10, 1.0))
RISE_S = 0.005
IMPACT_N, BODY_WAVE_N = 3000.0, 1500.0


def true_grf(t):
    """Impact half-sine peaking at RISE_S on a 100 ms body wave [N]."""
    t = np.asarray(t, dtype=float)
    impact = np.where((t >= 0) & (t <= 2 * RISE_S), IMPACT_N * np.sin(np.pi * t / (2 * RISE_S)), 0.0)
    wave = np.where(t >= 0, BODY_WAVE_N * np.sin(np.pi * np.clip(t, 0, 0.2) / 0.2), 0.0)
    return impact + wave


def recorded(rate_hz, *, phase_s=0.0):
    """The truth sampled at ``rate_hz`` from touchdown, the samples ``phase_s`` late."""
    time_s = np.arange(0.0, 0.1 + 1e-9, 1.0 / rate_hz)
    return TrialData("drop", {}, time_s, true_grf(time_s + phase_s), sample_interval_s=1.0 / rate_hz)


def model_table(grf=true_grf):
    t = np.arange(-0.01, 0.13, 1e-5)
    return {"time_from_touchdown_s": t, "grf_y_n": grf(t)}


def cost(trial, *, shift_s, table=None, weighted=True):
    objective = Objective(grf_windows=WINDOWS)
    if not weighted:                       # the objective as it was, the impact window at full weight
        from pipeline.fit.residuals import grf_residuals
        r = grf_residuals(table or model_table(), trial, shift_s=shift_s, windows=WINDOWS)
    else:
        r = trial_residuals(table or model_table(), None, trial, shift_s=shift_s, objective=objective)["grf"]
    return 0.5 * float(r @ r)


def test_a_rate_that_resolves_the_impact_changes_nothing():
    assert rate_weighted_windows(WINDOWS, sample_interval_s=1 / 1200) == WINDOWS
    assert rate_weighting_text(WINDOWS, sample_interval_s=1 / 2000) is None
    trial = recorded(1200.0)
    assert cost(trial, shift_s=0.0) == cost(trial, shift_s=0.0, weighted=False)


def test_at_100_hz_the_impact_samples_are_split_off_and_weighed_down():
    windows = rate_weighted_windows(WINDOWS, sample_interval_s=0.01)
    # touchdown to 20 ms, plus half a sample (samples at 0, 10, 20 ms inside, 30 ms outside)
    assert [w[:2] for w in windows] == [(0.0, 0.025), (0.025, 0.05), (0.05, 0.10)]
    # 100 Hz can miss the whole peak (shortfall 1): its samples count as the accepted limit does
    assert windows[0][2] == pytest.approx(2.0 * PEAK_SHORTFALL_LIMIT * np.sqrt(0.5))
    assert windows[1][2] == pytest.approx(2.0 * np.sqrt(0.5)) and windows[2] == WINDOWS[1]
    text = rate_weighting_text(WINDOWS, sample_interval_s=0.01)
    assert "does not resolve the impact" in text and "0-25 ms" in text


def test_splitting_alone_keeps_the_cost_of_an_even_error():
    """A model off by a constant 1 % of the peak costs weight^2 / 2 per window at any
    rate; at 100 Hz only the impact samples' share of the first window changes."""
    trial = recorded(100.0)
    offset = 0.01 * trial.peak_grf_n
    table = model_table(lambda t: true_grf(t) + offset)
    resolved_share = 0.5                                       # 30-50 ms of the 0-50 ms window
    expected = 0.5 * (2.0 ** 2 * (resolved_share + (1 - resolved_share) * PEAK_SHORTFALL_LIMIT ** 2) + 1.0 ** 2)
    assert cost(trial, shift_s=0.0, table=table) == pytest.approx(expected, rel=1e-9)
    assert cost(trial, shift_s=0.0, table=table, weighted=False) == pytest.approx(0.5 * (2.0 ** 2 + 1.0 ** 2))


def wave_only(t):
    """The same landing without its impact peak [N]."""
    t = np.asarray(t, dtype=float)
    return np.where(t >= 0, BODY_WAVE_N * np.sin(np.pi * np.clip(t, 0, 0.2) / 0.2), 0.0)


def test_at_1200_hz_a_model_without_the_impact_peak_is_far_off():
    trial = recorded(1200.0)
    assert cost(trial, shift_s=0.0, table=model_table(wave_only)) - cost(trial, shift_s=0.0) > 1e3


def test_at_100_hz_an_impact_peak_the_samples_straddle_counts_at_most_the_accepted_limit():
    """Samples at 0 and 10 ms straddle the 10 ms impact: the record holds no trace of the
    peak. Within the time-shift bound (one sample) the true model then meets its peak at a
    sample or not, by where the samples fall alone; a model with no impact peak at all fits
    the record exactly at shift 0."""
    trial = recorded(100.0)
    assert np.allclose(trial.grf_y_n, wave_only(trial.time_s))          # the record misses the impact
    shifts = np.linspace(0.0, 0.01, 21)

    def impact_cost(weighted):
        return np.array([cost(trial, shift_s=s, weighted=weighted)
                         - cost(trial, shift_s=s, table=model_table(wave_only), weighted=weighted) for s in shifts])
    # at full weight the unresolved peak decides the fit: ~ (2 x 200 units)^2 / 2 / 6 samples at a 5 ms shift
    assert np.abs(impact_cost(False)).max() > 1e3
    # weighed by what 100 Hz resolves, it costs at most what the accepted 5 % error costs over the
    # whole first window (weight 2): a real 100 Hz record cannot pull the model's impact peak around
    limit_cost = 0.5 * (2.0 * PEAK_SHORTFALL_LIMIT / 0.01) ** 2
    assert np.abs(impact_cost(True)).max() <= limit_cost


def test_the_diagnosis_weighs_each_impact_sample_as_the_fit_weighs_its_window():
    """Sample by sample (the diagnosis's held-out error and BIC): 1 at rates that resolve the
    impact; at 100 Hz the samples at 0, 10 and 20 ms weigh limit / shortfall, later ones 1.
    The fit's split window gives each impact sample the same factor where its samples share
    the window as its duration does (3 of 6 samples in 0-25 ms of 0-50 ms)."""
    time_1200 = np.arange(0.0, 0.2 + 1e-9, 1 / 1200)
    assert np.array_equal(rate_sample_weights(time_1200, sample_interval_s=1 / 1200), np.ones_like(time_1200))
    time = recorded(100.0).time_s
    weights = rate_sample_weights(time, sample_interval_s=0.01)
    impact = time < 0.025
    assert list(time[impact]) == pytest.approx([0.0, 0.01, 0.02])
    assert np.all(weights[impact] == PEAK_SHORTFALL_LIMIT) and np.all(weights[~impact] == 1.0)
    # the fit's impact part of window 1: per-sample weight 2 x limit x sqrt(0.5) / sqrt(3 samples),
    # against 2 / sqrt(6 samples) for the whole 0-50 ms window at full weight
    windows = rate_weighted_windows(WINDOWS, sample_interval_s=0.01)
    per_sample = (windows[0][2] / np.sqrt(3)) / (WINDOWS[0][2] / np.sqrt(6))
    assert per_sample == pytest.approx(PEAK_SHORTFALL_LIMIT)
