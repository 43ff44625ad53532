"""Spectral peaks judged against the noise floor as well as the largest peak:
a shank test whose modes share one damping ratio keeps its 28 Hz
mode, and pure noise shows no peak at the stated false-peak rate."""
import numpy as np
import pytest
from scipy import stats

from pipeline.softtissue import (
    array_displacements,
    array_in_bone_frame,
    bone_frame,
    displacement_spectrum,
    noise_floor,
    spectral_peaks,
    spectrum_noise_floor,
    spectrum_peaks,
)
from tests.support.synthetic_video import BONE_LABELS, bone_with_array, damped_oscillation

RATE_HZ = 240.0
TIME_S = np.arange(-0.1, 0.6, 1 / RATE_HZ)
ARRAY = tuple(f"A{i + 1:02d}" for i in range(28))
SHANK_HZ = (14.0, 28.0, 50.0)          # Pain & Challis 2006, Table 4, shank test
SPECTRUM_WINDOW_S = (0.0, 0.5)         # the configured window (config/config.yaml)


def _shared_damping_trial(seed, *, zeta=0.06, amplitudes_m=(0.008, 0.003, 0.003), oscillating=True):
    """28 markers, modes at 14/28/50 Hz with ONE damping ratio (decay time
    1 / (zeta 2 pi f): the higher modes die faster, so their spectral peaks are
    low and broad), per-marker gains, 0.2 mm lab noise, bone frame from three
    noisy markers."""
    rng = np.random.default_rng(seed)
    relative = np.zeros((len(TIME_S), 28, 3))
    if oscillating:
        for marker in range(28):
            for axis, weight in ((0, 0.4), (1, 1.0), (2, 0.2)):
                gains = weight * np.asarray(amplitudes_m) * rng.uniform(0.8, 1.2, 3)
                for f, a, phase in zip(SHANK_HZ, gains, rng.uniform(0, 2 * np.pi, 3)):
                    relative[:, marker, axis] += damped_oscillation(
                        TIME_S, amplitudes_m=[a], frequencies_hz=[f], phases_rad=[phase],
                        decay_s=1.0 / (zeta * 2 * np.pi * f))
    markers = bone_with_array(TIME_S, relative_m=relative, noise_m=2e-4, seed=seed)
    frame = bone_frame(markers, bone_labels=BONE_LABELS)
    in_bone = array_in_bone_frame(markers, frame, array_labels=ARRAY)
    return array_displacements(in_bone, time_s=TIME_S, impact_s=0.0, window_s=SPECTRUM_WINDOW_S).displacement_m


def test_floor_keeps_the_28_hz_mode_the_ten_percent_rule_dropped():
    spectrum = displacement_spectrum([_shared_damping_trial(seed) for seed in range(6)], rate_hz=RATE_HZ)
    old = spectral_peaks(spectrum.frequency_hz, spectrum.amplitude_m, prominence_fraction=0.1,
                         min_hz=spectrum.resolution_hz)
    assert np.allclose(old["frequency_hz"], [14.0], atol=1.0)          # the old rule: 28 Hz lost
    new = spectrum_peaks(spectrum)
    assert np.allclose(new["frequency_hz"], [14.0, 28.0], atol=1.0)
    mode = new.iloc[1]
    # well above the floor, yet less prominent than 10 % of the 14 Hz peak
    assert mode["floor_ratio"] > 2.0
    assert mode["prominence"] < 0.1 * spectrum.amplitude_m.max()
    # 50 Hz decays in 1 / (0.06 2 pi 50) = 53 ms: its broad hump is no peak of its own here,
    # and nothing is invented above it
    assert new["frequency_hz"].max() < 40.0


def test_pure_noise_gives_no_peak_at_the_stated_rate():
    # 10 spectra of six noise-only trials each; family-wise false-peak rate 5 % per
    # spectrum (the default), so 0.5 false peaks expected; three or more would happen
    # with probability 1.4 % (Poisson), so two are allowed.
    found = 0
    for replicate in range(10):
        trials = [_shared_damping_trial(100 * replicate + s, oscillating=False) for s in range(6)]
        spectrum = displacement_spectrum(trials, rate_hz=RATE_HZ)
        found += len(spectrum_peaks(spectrum))
        floor = spectrum_noise_floor(spectrum)
        assert floor.n_floor > 0.9 * floor.n_tested         # noise: almost every point is floor
    assert found <= 2


def test_floor_threshold_is_the_chi_squared_quantile():
    # An exactly flat spectrum: the floor is its level divided by the chi^2 median
    # factor, and the threshold the Bonferroni quantile over the points tested.
    nu, points, rate = 36, 200, 0.01
    floor = noise_floor(np.full(points, 4.0), nominal_degrees_of_freedom=nu, false_peak_rate=rate)
    assert floor.power_m2 == pytest.approx(4.0 / (stats.chi2.median(nu) / nu))
    assert floor.threshold_power_m2 / floor.power_m2 == pytest.approx(stats.chi2.ppf(1 - rate / points, nu) / nu)
    # chi^2 draws of the stated law: the share above the threshold is about the rate / points
    rng = np.random.default_rng(3)
    draws = 4.0 * rng.chisquare(nu, size=(2000, points)) / nu
    exceed = np.mean([np.any(row > noise_floor(row, nominal_degrees_of_freedom=nu,
                                                false_peak_rate=rate).threshold_power_m2) for row in draws])
    assert exceed < 3 * rate       # family-wise rate near 1 % (clipping makes the floor a little low)


def test_spectrum_degrees_of_freedom_count_trials():
    series = np.zeros((60, 5, 3))
    series[:, :, 0] = np.random.default_rng(0).normal(size=(60, 5))
    spectrum = displacement_spectrum([series, series], rate_hz=RATE_HZ)
    assert spectrum.degrees_of_freedom == 2 * 3 * 2
    assert spectrum.power_m2.shape == spectrum.amplitude_m.shape
