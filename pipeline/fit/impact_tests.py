"""Model side of the seed's Table 4: the shank and thigh impact tests simulated
with the fitted couplings, the wobbling mass's motion put through the
soft-tissue stage's own functions (magnitude, spectrum, peaks), beside the
measured values.

The tests' body plans are model/impact_test.py (the synthetic generator's
too: one copy). The stamping speed is not measured by the soft-tissue stage;
it is chosen so that the model's peak plate force equals the measured mean
peak of the subject's tests (``peak_force_n``), a root of a monotone
function of speed (brentq, 0.3-8 m/s).
"""
from __future__ import annotations

import math

import numpy as np
import pandas as pd
from scipy.optimize import brentq

from pipeline import settings

SPEED_RANGE_M_PER_S = (0.3, 8.0)
SEGMENTS = ("shank", "thigh")
EMPTY_SPECTRUM = pd.DataFrame({"frequency_hz": [], "amplitude_m": []})
COLUMNS = ["segment", "source", "magnitude_cm", "magnitude_sd_cm", "peak_frequencies_hz", "speed_m_per_s",
           "note"]


def _rider_of(params, segment):
    for name, body in params.bodies.items():
        if body.rides_on is not None and params.bodies[body.rides_on].segment == segment:
            return name
    return None


def _impact_builder():
    try:
        from model.impact_test import impact_test_parameters
    except ImportError:
        return None
    return impact_test_parameters


def simulate_test(params, segment, *, speed_m_per_s, duration_s, rate_hz):
    build = _impact_builder()
    test = build(params.to_mapping(), test=segment, speed_m_per_s=speed_m_per_s)
    return test.simulate(duration_s=duration_s, output_rate_hz=rate_hz)


def _speed_for_peak(params, segment, peak_force_n, rate_hz) -> float:
    def excess(speed):
        result = simulate_test(params, segment, speed_m_per_s=speed, duration_s=0.05, rate_hz=4 * rate_hz)
        return float(np.nanmax(result.table["grf_y_n"])) - peak_force_n
    low, high = SPEED_RANGE_M_PER_S
    if excess(low) > 0 or excess(high) < 0:
        return math.nan
    return float(brentq(excess, low, high, xtol=1e-3))


def measured_row(segment, summary) -> dict:
    return {"segment": segment, "source": "measured", "magnitude_cm": summary.get("magnitude_mean_cm"),
            "magnitude_sd_cm": summary.get("magnitude_sd_cm"),
            "peak_frequencies_hz": " ".join(f"{f:g}" for f in summary.get("peak_frequencies_hz", [])),
            "speed_m_per_s": math.nan, "note": f"{summary.get('n_trials', '?')} impact tests"}


def model_row(params, segment, summary, *, peak_force_n):
    """The model's Table-4 row and its spectrum (DataFrame frequency_hz, amplitude_m), or (None, None, why)."""
    # the soft-tissue stage (and scipy.signal, about 1 s to import) only where a subject has impact
    # tests: the diagnosis reaches this module through the fit's options and never needs it
    from pipeline import softtissue as st

    rider = _rider_of(params, segment)
    if rider is None:
        return None, None, f"{segment}: no wobbling mass on the {segment} in the fitted model"
    rate = float(summary.get("rate_hz") or 240.0)
    passive = tuple(summary.get("window_s", st.PASSIVE_WINDOW_S))
    window = tuple(summary.get("spectrum_window_s", st.SPECTRUM_WINDOW_S))
    if peak_force_n is None or not math.isfinite(peak_force_n):
        return None, None, f"{segment}: no measured peak force of the impact tests to set the stamping speed"
    speed = _speed_for_peak(params, segment, peak_force_n, rate)
    if not math.isfinite(speed):
        return None, None, (f"{segment}: no stamping speed in {SPEED_RANGE_M_PER_S} m/s gives the measured "
                            f"{peak_force_n:.0f} N peak")
    result = simulate_test(params, segment, speed_m_per_s=speed, duration_s=window[1] + 0.01, rate_hz=rate)
    if not result.ok:
        return None, None, f"{segment}: the impact-test simulation is flagged: " + "; ".join(result.flags)
    table = result.table
    magnitude = st.displacement_magnitude(
        [st.model_wobble_displacement(table, rider=rider, window_s=passive).displacement_m])
    spectrum = st.displacement_spectrum(
        [st.model_wobble_displacement(table, rider=rider, window_s=window).displacement_m], rate_hz=rate)
    # the measured side's prominence (config softtissue.peak_prominence_fraction), as its windows above
    prominence = float(summary.get("peak_prominence_fraction", settings.PEAK_PROMINENCE_FRACTION))
    peaks = st.spectrum_peaks(spectrum, prominence_fraction=prominence)
    strongest = np.sort(peaks.sort_values("amplitude", ascending=False).head(3)["frequency_hz"].to_numpy())
    row = {"segment": segment, "source": "model", "magnitude_cm": 100.0 * magnitude.mean_m,
           "magnitude_sd_cm": math.nan, "peak_frequencies_hz": " ".join(f"{f:g}" for f in strongest),
           "speed_m_per_s": speed,
           "note": f"relative motion of the {rider} COM and its bone, fitted couplings, stamping speed set to "
                   f"the measured peak force {peak_force_n:.0f} N"}
    return row, pd.DataFrame({"frequency_hz": spectrum.frequency_hz, "amplitude_m": spectrum.amplitude_m}), None


def table4(params, measured: dict, /, *, peak_force_n: dict | None = None):
    """(DataFrame in the COLUMNS layout, {segment: model spectrum}, [warnings]).

    measured: segment -> the soft-tissue stage's JSON summary; peak_force_n:
    segment -> mean measured peak plate force of its impact tests [N]."""
    rows, spectra, warnings = [], {}, []
    if not measured:
        warnings.append("no impact tests: Table 4 has no measured and no model rows")
    if measured and _impact_builder() is None:
        warnings.append("the impact-test body plans (model/impact_test.py) are not available: no model rows "
                        "in Table 4")
    for segment, summary in sorted(measured.items()):
        rows.append(measured_row(segment, summary))
        if _impact_builder() is None:
            continue
        row, spectrum, why = model_row(params, segment, summary, peak_force_n=(peak_force_n or {}).get(segment))
        if row is None:
            warnings.append(why)
            continue
        rows.append(row)
        spectra[segment] = spectrum
    return pd.DataFrame(rows, columns=COLUMNS), spectra, warnings
