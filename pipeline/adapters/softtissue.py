"""Soft-tissue stage: the shank or thigh impact tests of one subject (seed Table 4)."""
from __future__ import annotations

from dataclasses import asdict
from pathlib import Path

import numpy as np
import pandas as pd

from pipeline import softtissue as st
from pipeline.adapters import files, tables
from pipeline.adapters.subject import load_subject
from pipeline.errors import InputError


def _trial_displacements(markers, entry, impact_s, *, window_s, spectrum_window_s):
    bone_labels = entry.get("bone_markers", [])
    array_labels = entry.get("array_markers") or [label for label in markers.labels if label not in bone_labels]
    frame = st.bone_frame(markers, bone_labels=bone_labels)
    in_bone = st.array_in_bone_frame(markers, frame, array_labels=array_labels)
    passive = st.array_displacements(in_bone, time_s=markers.time_s, impact_s=impact_s, window_s=tuple(window_s))
    longer = st.array_displacements(in_bone, time_s=markers.time_s, impact_s=impact_s,
                                    window_s=tuple(spectrum_window_s))
    return passive.displacement_m, longer, float(np.nanmax(frame.residual_m))


def softtissue(*, subject, segment, trials, markers, events, window_s, spectrum_window_s,
               prominence_fraction, summary, spectrum, figure):
    document = load_subject(subject)
    passive_trials, spectrum_trials, per_trial = [], [], []
    rate_hz = None
    for trial, marker_table, event_path in zip(trials, markers, events):
        info = files.read_json(Path(marker_table).with_suffix(".json"))
        recording = tables.markers_from_table(files.read_csv(marker_table), labels=info["labels"])
        impact_s = files.read_json(event_path)["touchdown_s"]
        try:
            passive, longer, residual = _trial_displacements(recording, document["trials"][trial], impact_s,
                                                             window_s=window_s, spectrum_window_s=spectrum_window_s)
        except InputError as error:
            raise error.with_file(info["provenance"]["path"]) from None
        if rate_hz is not None and abs(recording.rate_hz - rate_hz) > 1e-6 * rate_hz:
            # one spectrum averages all trials, so they must share a frequency grid
            raise InputError(info["provenance"]["path"], "marker rate",
                             f"{rate_hz:g} Hz like the other {segment} tests", f"{recording.rate_hz:g} Hz")
        rate_hz = recording.rate_hz
        passive_trials.append(passive)
        spectrum_trials.append(longer)
        per_trial.append({"trial": trial, "impact_s": impact_s, "bone_fit_residual_max_m": residual})
    magnitude = st.displacement_magnitude(passive_trials)
    spec = st.displacement_spectrum([longer.displacement_m for longer in spectrum_trials], rate_hz=rate_hz)
    peaks = st.spectrum_peaks(spec, prominence_fraction=prominence_fraction)
    floor = st.spectrum_noise_floor(spec)
    row = st.table4_row(magnitude, peaks, source="experimental", segment=segment)
    decay = st.damped_modes([(longer.time_s, longer.displacement_m) for longer in spectrum_trials],
                            start_frequencies_hz=row["peak_frequencies_hz"])
    for entry, value in zip(per_trial, magnitude.per_trial_m):
        entry["magnitude_m"] = float(value)
    files.write_json(summary, {
        **row, "peak_frequencies_hz": list(row["peak_frequencies_hz"]),
        "all_peaks": peaks.to_dict(orient="records"), "trials": per_trial,
        "noise_floor": {"rms_amplitude_m": float(np.sqrt(floor.power_m2)),
                        "threshold_ratio": floor.threshold_ratio, "degrees_of_freedom": floor.degrees_of_freedom,
                        "false_peak_rate": floor.false_peak_rate, "points_tested": floor.n_tested,
                        "rule": "a peak stands above the noise floor at this family-wise false-peak rate "
                                "(chi-squared, docs/softtissue.md) and its prominence is at least "
                                f"{prominence_fraction:g} of the largest amplitude"},
        "window_s": list(window_s), "spectrum_window_s": list(spectrum_window_s),
        "peak_prominence_fraction": prominence_fraction,      # the fit's model spectrum uses the same
        "rate_hz": rate_hz, "nyquist_hz": spec.nyquist_hz, "resolution_hz": spec.resolution_hz,
        "spectrum_method": f"{spec.window} window, {spec.detrend} detrend, {spec.n_samples} samples "
                           f"zero-padded to {spec.n_fft}, averaged over {spec.n_series} marker series",
        "magnitude_definition": "per marker the peak resultant displacement from its pre-impact position, "
                                "mean across markers per trial, then mean and sd across trials",
        "free_decay": {
            "modes": [asdict(mode) for mode in decay.modes],
            "dominant": asdict(decay.dominant_mode), "n_series": decay.n_series,
            "residual_rms_m": decay.residual_rms_m, "signal_rms_m": decay.signal_rms_m,
            "window_s": list(spectrum_window_s),
            "method": "damped modes shared by every array series, started at the Table-4 peaks, "
                      "fitted by least squares over the spectrum window (pipeline/softtissue/decay.py)"},
        "seed_table4": {"shank": "1.8 ± 0.2 cm; 14, 28, 50 Hz", "thigh": "3.2 ± 0.9 cm; 14, 18 Hz"}[segment],
    })
    files.write_csv(spectrum, pd.DataFrame({"frequency_hz": spec.frequency_hz,
                                            "amplitude_mm": spec.amplitude_m * 1e3}))
    label = f"{segment}, experimental"
    title = f"{document['subject']}: {segment} marker-array motion ({len(trials)} trials)"
    files.write_figure(figure, st.spectra_figure({label: spec}, peaks={label: peaks},
                                                 prominence_fraction=prominence_fraction, title=title))
