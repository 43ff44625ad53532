"""Small fit-stage outputs in the fit stage's layout (docs/data.md, "Fit outputs"),
written beside a subject's processed files so the report's fit sections are tested on
a case whose numbers we chose.

The simulations are real: the seed's parameter file (body mass set to the subject's)
run in the three variants with the model's own simulator, so the simulation tables
have the model's layout and Table 5 is computed from them. The fit metrics,
sensitivities and uncertainties are made up (round numbers the tests look for).
"""
from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pandas as pd
import yaml

REPO = Path(__file__).resolve().parents[2]
SEED_PARAMETERS = REPO / "model" / "params" / "pain_challis_2006.yaml"
VARIANTS = ("wobbling", "rigid", "rigid_legs")
JOINTS = ("ankle", "knee", "hip")
FITTED = ("ankle_torque.stiffness_n_m_per_deg", "knee_torque.stiffness_n_m_per_deg",
          "shank_coupling.k1_n_per_m", "thigh_coupling.k1_n_per_m", "trunk_coupling.k1_n_per_m")
METRICS = {"peak_grf_error_percent": 1.1, "rms_error_percent": {"0-15": 4.5, "0-40": 9.5, "0-100": 14.25},
           "normalisation": "% of the recorded peak vertical GRF"}


def _table5(simulations, body_weight_n) -> pd.DataFrame:
    rows = []
    peaks = {}
    for variant, table in simulations.items():
        for joint in JOINTS:
            torque = table[f"torque_{joint}_n_m"].to_numpy()
            peaks[(variant, joint)] = (torque[np.argmax(np.abs(torque))], table[f"jrf_{joint}_y_n"].abs().max())
    for (variant, joint), (torque, jrf) in peaks.items():
        rigid_torque, rigid_jrf = peaks[("rigid", joint)]
        wob_torque, wob_jrf = peaks[("wobbling", joint)]
        wobbling = variant == "wobbling"     # the reductions sit on the wobbling rows
        rows.append({"variant": variant, "joint": joint, "peak_torque_n_m": torque, "peak_vertical_jrf_n": jrf,
                     "peak_grf_bw": simulations[variant]["grf_y_n"].max() / body_weight_n,
                     "torque_reduction_percent": (100 * (abs(rigid_torque) - abs(wob_torque)) / abs(rigid_torque)
                                                  if wobbling else np.nan),
                     "jrf_reduction_percent": 100 * (rigid_jrf - wob_jrf) / rigid_jrf if wobbling else np.nan})
    return pd.DataFrame(rows)


def write_fit_outputs(subject_dir, *, trials, body_mass_kg, with_table4=True) -> dict:
    """Write ``fit/`` under ``subject_dir`` for landing ``trials`` (the first is the fitted
    one). Returns what the tests compare against (table5, metrics)."""
    from model import parse_parameters, simulate

    fit = Path(subject_dir) / "fit"
    (fit / "simulation").mkdir(parents=True, exist_ok=True)
    mapping = yaml.safe_load(SEED_PARAMETERS.read_text())
    # the seed's bodies scaled to the subject's mass (masses and moments of inertia alike), so the
    # parts keep the seed's share of the whole
    scale = float(body_mass_kg) / mapping["body_mass_kg"]
    for body in mapping["bodies"].values():
        body["mass_kg"] *= scale
        body["moment_of_inertia_kg_m2"] *= scale
    mapping["body_mass_kg"] = float(body_mass_kg)
    (fit / "parameters.yaml").write_text(yaml.safe_dump(mapping, sort_keys=False))
    params = parse_parameters(mapping)
    simulations = {v: simulate(params, variant=v, duration_s=0.1, output_rate_hz=1000.0).table for v in VARIANTS}
    for trial in trials:
        for variant, table in simulations.items():
            table.to_csv(fit / "simulation" / f"{trial}_{variant}.csv", index=False)
    table5 = _table5(simulations, params.body_weight_n)
    table5.to_csv(fit / "table5.csv", index=False)
    rows = []
    for k, address in enumerate(FITTED):
        start = 10.0 * (k + 1)
        rows.append({"address": address, "unit": "N m/deg" if "torque" in address else "N/m", "start": start,
                     "fitted": 1.5 * start, "lower": start / 10, "upper": start * 10, "sd": 0.1 * start,
                     "relative_sd": 0.1 / 1.5, "identifiable": k != 4,
                     "stage": "torque" if "torque" in address else "coupling"})
    pd.DataFrame(rows).to_csv(fit / "parameters.csv", index=False)
    metrics = {trial: METRICS if k == 0 else {**METRICS, "peak_grf_error_percent": -3.5}
               for k, trial in enumerate(trials)}
    (fit / "fit.json").write_text(json.dumps({
        "fit_trial": trials[0], "validation_trials": list(trials[1:]),
        "time_shift_s": {trial: 0.0004 for trial in trials},
        "stages": [{"stage": "torque", "round": 1, "iterations": 12, "evaluations": 140, "cost_start": 3.2,
                    "cost_end": 0.05, "failures": 0},
                   {"stage": "coupling", "round": 1, "iterations": 30, "evaluations": 400, "cost_start": 1.7,
                    "cost_end": 0.02, "failures": 2}],
        "stop_reason": "the combined cost stopped falling",
        "metrics": metrics, "seed_metrics": {"peak_grf_error_percent": 1.2, "source": "Pain & Challis 2006"},
        "coupling_start": {"shank": {"source": "impact tests", "values": {"k1_n_per_m": 2.0e4}}},
        "warnings": ["fixture warning: the heel pad sits on its upper bound"]}))
    correlation = {a: {b: (1.0 if a == b else (-0.93 if {a, b} == {FITTED[2], FITTED[3]} else 0.1)) for b in FITTED}
                   for a in FITTED}
    (fit / "uncertainty.json").write_text(json.dumps({
        "method": "bootstrap over trials and noise", "replicates": 40, "correlation": correlation,
        "tradeoff_pairs": [[FITTED[2], FITTED[3], -0.93]], "threshold_r": 0.9, "at_bound": [FITTED[4]],
        "criteria": "relative SD above 50 % or fitted to a bound",
        "not_identifiable": [{"address": FITTED[4], "reason": "relative SD above 50 %"}]}))
    table2 = []
    for trial in trials:
        for segment, (td, later) in {"foot": (-92.0, -88.0), "shank": (-175.0, -172.0), "thigh": (165.0, 147.0),
                                     "trunk": (-165.0, -149.0)}.items():
            table2.append({"trial": trial, "segment": segment, "measured_touchdown_deg": td,
                           "model_touchdown_deg": td, "measured_40ms_deg": later,
                           "model_bone_40ms_deg": later + (2.5 if segment == "thigh" else 0.5),
                           "model_soft_40ms_deg": later + 0.75})
    pd.DataFrame(table2).to_csv(fit / "table2.csv", index=False)
    if with_table4:
        pd.DataFrame([{"segment": s, "source": src, "magnitude_cm": m, "magnitude_sd_cm": sd,
                       "peak_frequencies_hz": f} for s, src, m, sd, f in (
            ("shank", "measured", 0.7, 0.05, "14 28 50"), ("shank", "model", 0.65, np.nan, "13 27"),
            ("thigh", "measured", 1.5, 0.1, "14 18"), ("thigh", "model", 1.35, np.nan, "15"))]
                     ).to_csv(fit / "table4.csv", index=False)
        f = np.linspace(0.0, 120.0, 241)
        for segment, peak in (("shank", 13.0), ("thigh", 15.0)):
            pd.DataFrame({"frequency_hz": f, "amplitude_m": 1e-4 / (1 + ((f - peak) / 2.0) ** 2)}).to_csv(
                fit / f"softtissue_{segment}_model_spectrum.csv", index=False)
    sensitivity = []
    for k, address in enumerate(FITTED + ("heel.normal.a",)):
        sensitivity.append({"address": address, "kind": "a_priori" if address.startswith("heel") else "fitted",
                            "peak_grf_change_percent_minus20": -2.0 * (k + 1), "peak_grf_change_percent_plus20": 1.5 * (k + 1),
                            "grf_80ms_change_percent_minus20": -1.0 * k, "grf_80ms_change_percent_plus20": 0.5 * k,
                            "morris_mu_star_peak": 1.25 * k, "morris_mu_star_80ms": 0.5 * k,
                            "morris_sigma_peak": 0.75 * k, "morris_sigma_80ms": 0.25 * k,
                            "rank_oat": 6 - k, "rank_morris": 6 - k})
    pd.DataFrame(sensitivity).to_csv(fit / "sensitivity.csv", index=False)
    (fit / "sensitivity.json").write_text(json.dumps({
        "method": "one at a time, +-20 %; Morris, 10 trajectories",
        "late_peak": {"finding": "The trunk soft tissue alone drives the GRF near 80 ms (fixture text).",
                      "trunk_share_of_late_effect": 0.8, "agrees_with_seed": True},
        "ranking_changes": [{"address": FITTED[1], "rank_oat": 5, "rank_morris": 4}]}))
    return {"table5": table5, "metrics": metrics, "parameters": pd.DataFrame(rows)}
