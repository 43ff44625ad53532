"""Model side of Table 4: the impact tests simulated with the couplings, through
the soft-tissue stage's own functions (needs model/impact_test.py)."""
import math
from pathlib import Path

import numpy as np
import pytest

from model.files import read_parameter_file
from pipeline.fit import impact_tests

SEED = Path(__file__).resolve().parents[1] / "model" / "params" / "pain_challis_2006.yaml"
SUMMARY = {"magnitude_mean_cm": 1.8, "magnitude_sd_cm": 0.2, "peak_frequencies_hz": [14.0, 28.0, 50.0],
           "rate_hz": 240.0, "window_s": [0.0, 0.05], "spectrum_window_s": [0.0, 0.5], "n_trials": 6}


def test_shank_test_rings_at_the_coupling_frequency_and_matches_the_peak_force():
    params = read_parameter_file(SEED)
    table, spectra, warnings = impact_tests.table4(params, {"shank": SUMMARY}, peak_force_n={"shank": 4615.0})
    assert not warnings
    model = table[table.source == "model"].iloc[0]
    # the seed file's shank coupling: two springs of k1 on 5.56 kg give sqrt(2 k1 / m) / 2 pi = 14 Hz;
    # a 0.5 s window at 240 Hz resolves 2 Hz, and the moving bone shifts the mode a little
    coupling = next(c for c in params.components if c.label == "shank_coupling")
    natural_hz = math.sqrt(2 * coupling.axial.k1_n_per_m / params.bodies["shank_soft"].mass_kg) / (2 * math.pi)
    strongest = float(model["peak_frequencies_hz"].split()[0])
    assert strongest == pytest.approx(natural_hz, abs=2.5)
    # the stamping speed reproduces the measured peak force (brentq to 1 mm/s)
    result = impact_tests.simulate_test(params, "shank", speed_m_per_s=model["speed_m_per_s"], duration_s=0.05,
                                        rate_hz=960.0)
    assert np.nanmax(result.table["grf_y_n"]) == pytest.approx(4615.0, rel=0.01)
    assert set(spectra) == {"shank"} and list(spectra["shank"].columns) == ["frequency_hz", "amplitude_m"]


def test_no_impact_tests_no_model_rows():
    params = read_parameter_file(SEED)
    table, spectra, warnings = impact_tests.table4(params, {})
    assert table.empty and not spectra and any("no impact tests" in w for w in warnings)


def test_the_model_row_finds_its_peaks_with_the_measured_sides_prominence(monkeypatch):
    """softtissue.peak_prominence_fraction reaches the model's Table-4 row through the measured
    summary (softtissue/<segment>.json), as its windows do: both rows pick peaks by the same rule."""
    from pipeline import softtissue as st

    used = []
    real = st.spectrum_peaks

    def recording(spectrum, /, **options):
        used.append(options.get("prominence_fraction"))
        return real(spectrum, **options)

    monkeypatch.setattr(st, "spectrum_peaks", recording)
    params = read_parameter_file(SEED)
    impact_tests.table4(params, {"shank": {**SUMMARY, "peak_prominence_fraction": 0.2}}, peak_force_n={"shank": 4615.0})
    assert used == [0.2]
