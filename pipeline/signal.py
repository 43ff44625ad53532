"""Shared signal helpers: zero-lag Butterworth, NaN-aware runs, resampling.

Everything works along axis 0 (time) and returns new arrays.
"""
from __future__ import annotations

from fractions import Fraction

import numpy as np
from scipy.interpolate import CubicSpline

from pipeline.errors import InputError

# Winter (2009, Biomechanics and Motor Control of Human Movement, 4th ed., §3.4.4)
# and Robertson & Dowling (2003, J Electromyogr Kinesiol 13:569-573): running a
# 2nd-order Butterworth forward and back squares its magnitude response, so the
# -3 dB point of the cascade falls *below* the single-pass design cutoff by
# C = (2**(1/n_passes) - 1)**(1/4) = 0.802 for two passes.  To obtain a desired
# cutoff the single pass must be designed *higher*: design = desired / C.
TWO_PASS_CORRECTION = (2.0 ** (1.0 / 2.0) - 1.0) ** 0.25

# scipy.signal.filtfilt's default odd-extension length for a 2nd-order filter
# is 3 * max(len(a), len(b)) = 9 samples; a segment must be longer than that.
MIN_FILTER_SAMPLES = 10


def check_time(time_s, /, *, field: str = "time_s") -> np.ndarray:
    """A 1-D, finite, strictly increasing time vector [s] (or InputError)."""
    time_s = np.asarray(time_s, dtype=float)
    if time_s.ndim != 1 or len(time_s) < 2:
        raise InputError(None, field, "a 1-D time vector of at least 2 samples",
                         got=f"shape {time_s.shape}")
    if not np.all(np.isfinite(time_s)) or np.any(np.diff(time_s) <= 0):
        raise InputError(None, field, "finite, strictly increasing times [s]")
    return time_s


def nonfinite_where(values, time_s, /) -> str | None:
    """None if every sample of ``values`` (n,) is finite, else how many are NaN or
    inf and where: "12 NaN/inf samples, 1.4900-1.4955 s (rows 2981-2992)"."""
    bad = ~np.isfinite(np.asarray(values, dtype=float))
    if not bad.any():
        return None
    rows = np.flatnonzero(bad)
    time_s = np.asarray(time_s, dtype=float)
    return (f"{bad.sum()} NaN/inf sample{'s' if bad.sum() > 1 else ''}, "
            f"{time_s[rows[0]]:.4f}-{time_s[rows[-1]]:.4f} s (rows {rows[0] + 1}-{rows[-1] + 1})")


def design_cutoff_hz(desired_hz: float, /, *, rate_hz: float) -> float:
    """Single-pass design cutoff [Hz] whose forward-backward cascade has its
    -3 dB point at ``desired_hz``.

    Winter's correction applied to the pre-warped digital frequency
    (tan(pi f / fs) / C), which reduces to desired / 0.802 for f << fs and
    never exceeds the Nyquist frequency.
    """
    if not 0.0 < desired_hz < rate_hz / 2.0:
        raise InputError(None, "cutoff_hz", f"a cutoff between 0 and the Nyquist "
                         f"frequency {rate_hz / 2.0:g} Hz", got=desired_hz)
    warped = np.tan(np.pi * desired_hz / rate_hz) / TWO_PASS_CORRECTION
    return float(rate_hz / np.pi * np.arctan(warped))


def lowpass_zero_lag(values, /, *, rate_hz: float, cutoff_hz: float) -> np.ndarray:
    """Zero-lag 4th-order Butterworth low-pass (2nd order, forward and back).

    values: (n, ...) finite samples along axis 0; rate_hz [Hz]; cutoff_hz [Hz]
    is the -3 dB frequency of the *whole* two-pass filter (corrected design).
    """
    values = np.asarray(values, dtype=float)
    if len(values) < MIN_FILTER_SAMPLES:
        raise InputError(None, "signal", f"at least {MIN_FILTER_SAMPLES} samples to "
                         "filter", got=len(values))
    if not np.all(np.isfinite(values)):
        raise InputError(None, "signal", "finite samples (filter gaps separately)")
    wn = design_cutoff_hz(cutoff_hz, rate_hz=rate_hz) / (rate_hz / 2.0)
    # imported here: scipy.signal takes about 1 s to import (scipy.stats with it), and most commands
    # reach this module without filtering anything (the fit, the diagnosis, the OpenSim export)
    from scipy.signal import butter, filtfilt
    b, a = butter(2, wn, btype="low")
    return filtfilt(b, a, values, axis=0)


def finite_runs(mask, /) -> list[tuple[int, int]]:
    """(start, stop) index pairs (stop exclusive) of the True runs of a 1-D mask."""
    mask = np.asarray(mask, dtype=bool)
    edges = np.diff(np.concatenate(([0], mask.astype(np.int8), [0])))
    return list(zip(np.flatnonzero(edges == 1), np.flatnonzero(edges == -1)))


def _as_2d(values: np.ndarray) -> tuple[np.ndarray, tuple]:
    return values.reshape(len(values), -1), values.shape[1:]


def resample(time_s, values, /, *, rate_hz: float) -> tuple[np.ndarray, np.ndarray]:
    """Resample ``values`` (n, ...) sampled at ``time_s`` [s] to ``rate_hz`` [Hz].

    Returns (new_time_s, new_values) on the grid t0 + k / rate_hz covering the
    original span.  Without gaps and with a rational ratio (denominator <= 1000)
    a polyphase FIR (scipy.signal.resample_poly, Kaiser window, cutoff at the
    lower Nyquist) is used; otherwise each finite run is low-passed below the
    new Nyquist (0.8 x, when down-sampling) and cubic-interpolated.  Samples of
    the new grid that fall in a gap stay NaN.  Never decimates by picking samples.
    """
    time_s = check_time(time_s)
    values = np.asarray(values, dtype=float)
    if len(values) != len(time_s):
        raise InputError(None, "values", f"{len(time_s)} samples to match time_s",
                         got=len(values))
    if not rate_hz > 0:
        raise InputError(None, "rate_hz", "a positive rate [Hz]", got=rate_hz)
    old_rate_hz = 1.0 / np.median(np.diff(time_s))
    n_new = int(np.floor((time_s[-1] - time_s[0]) * rate_hz + 1e-9)) + 1
    new_time_s = time_s[0] + np.arange(n_new) / rate_hz
    flat, tail = _as_2d(values)

    ratio = Fraction(rate_hz / old_rate_hz).limit_denominator(1000)
    uniform = np.allclose(np.diff(time_s), 1.0 / old_rate_hz, rtol=1e-3)
    exact = abs(float(ratio) - rate_hz / old_rate_hz) < 1e-9 * rate_hz / old_rate_hz
    if uniform and exact and np.all(np.isfinite(flat)):
        from scipy.signal import resample_poly       # here, not at the top: lowpass_zero_lag says why
        out = resample_poly(flat, ratio.numerator, ratio.denominator, axis=0,
                            padtype="line")
        out = out[:n_new] if len(out) >= n_new else np.vstack(
            [out, np.full((n_new - len(out), flat.shape[1]), np.nan)])
        return new_time_s, out.reshape((n_new,) + tail)

    out = np.full((n_new, flat.shape[1]), np.nan)
    anti_alias_hz = 0.8 * rate_hz / 2.0 if rate_hz < old_rate_hz else None
    for column in range(flat.shape[1]):
        for start, stop in finite_runs(np.isfinite(flat[:, column])):
            if stop - start < 4:
                continue                     # too short for a cubic; stays NaN
            segment = flat[start:stop, column]
            if anti_alias_hz is not None:
                if stop - start < MIN_FILTER_SAMPLES:
                    continue
                segment = lowpass_zero_lag(segment, rate_hz=old_rate_hz,
                                           cutoff_hz=anti_alias_hz)
            inside = (new_time_s >= time_s[start]) & (new_time_s <= time_s[stop - 1])
            spline = CubicSpline(time_s[start:stop], segment)
            out[inside, column] = spline(new_time_s[inside])
    return new_time_s, out.reshape((n_new,) + tail)


def moving_mean_std(values, /, *, window: int) -> tuple[np.ndarray, np.ndarray]:
    """Mean and standard deviation of every full window of ``window`` samples
    of a 1-D signal; element i describes values[i:i + window]."""
    values = np.asarray(values, dtype=float)
    kernel = np.ones(window) / window
    mean = np.convolve(values, kernel, mode="valid")
    mean_sq = np.convolve(values ** 2, kernel, mode="valid")
    return mean, np.sqrt(np.maximum(mean_sq - mean ** 2, 0.0))
