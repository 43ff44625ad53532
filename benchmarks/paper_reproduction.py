"""Reproduce Pain & Challis (2006) with the seed parameter file.

Runs the wobbling, rigid and rigid-legs variants of
model/params/pain_challis_2006.yaml for 100 ms and sets the results beside the
paper's: peak vertical GRF [BW], Table 5 peak joint torques and vertical joint
forces, bone angles at 40 ms (Table 2 and the paper's model). Adds a
one-at-a-time sensitivity of peak GRF (elasticity d ln peak / d ln parameter,
+-10 %) and a list of places where the seed's own numbers look implausible.
Writes benchmarks/out/paper_reproduction.md (an ignored folder) and ends with one JSON line;
--write writes the committed benchmarks/results/paper_reproduction.md instead (in the reference
environment, constraints.txt: ``make check-results`` checks that it regenerates identically).

    .venv/bin/python benchmarks/paper_reproduction.py          # report
    .venv/bin/python benchmarks/paper_reproduction.py --write  # update the committed result
    .venv/bin/python benchmarks/paper_reproduction.py --fit    # redo the fit, print the values

The fit (--fit) is how the FITTED values in the yaml were obtained: initial
joint torques (least squares on the four bone angles at 40 ms, Table 2) and
the heel/forefoot pad constant ``a`` (root of wobbling peak GRF = 16.2 BW),
alternated twice.
"""
from __future__ import annotations

import argparse
import json
import math
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from model.addresses import parameter_value, updated  # noqa: E402
from model.files import read_parameter_file  # noqa: E402
from model.simulation import simulate  # noqa: E402
from pipeline import softtissue  # noqa: E402

SEED = ROOT / "model" / "params" / "pain_challis_2006.yaml"
RESULTS = ROOT / "benchmarks" / "results" / "paper_reproduction.md"     # committed: written with --write only
SCRATCH = ROOT / "benchmarks" / "out" / "paper_reproduction.md"         # ignored by git
VARIANTS = ("wobbling", "rigid", "rigid_legs")
JOINTS = ("ankle", "knee", "hip")
BODIES = ("foot", "shank", "thigh", "trunk")
# Pain & Challis 2006: Results text (peak GRF), Table 5 (torque [N m], vertical force [N]),
# Table 2 (subject angles at 40 ms) and Results text (model angles at 40 ms) [deg].
PAPER_PEAK_GRF_BW = {"wobbling": 16.2, "rigid": 40.5, "rigid_legs": 31.4}
PAPER_TORQUE = {"wobbling": {"ankle": -228, "knee": 267, "hip": -240},
                "rigid": {"ankle": -370, "knee": 500, "hip": -460}}
PAPER_FORCE = {"wobbling": {"ankle": 11080, "knee": 7720, "hip": 5100},
               "rigid": {"ankle": 17140, "knee": 13280, "hip": 7700}}
SUBJECT_ANGLES_40MS = {"foot": -88, "shank": -172, "thigh": 147, "trunk": -149}
PAPER_MODEL_ANGLES_40MS = {"foot": -91, "shank": -171, "thigh": 150, "trunk": -151}
# Results text: max bone - soft-tissue orientation difference in the landing [deg];
# Table 4: the model's soft-tissue COM motion in the separate shank/thigh impact tests [cm].
PAPER_WOBBLE_ANGLE_DEG = {"shank": 1.0, "thigh": 4.5}
PAPER_TABLE4_MODEL_CM = {"shank": 1.4, "thigh": 2.8}


def wrap_deg(angle):
    return (angle + 180.0) % 360.0 - 180.0


def angles_at(table, time_s):
    row = table.iloc[int(np.argmin(np.abs(table.time_from_touchdown_s.to_numpy() - time_s)))]
    return {b: wrap_deg(math.degrees(row[f"angle_{b}_rad"])) for b in BODIES}


def run(params) -> dict:
    out = {}
    for variant in VARIANTS:
        result = simulate(params, variant=variant)
        out[variant] = {"result": result, "summary": result.summary(),
                        "angles_40ms": angles_at(result.table, 0.040)}
    return out


# Physiological directions in this model's sign convention (tau clockwise on the
# distal body): plantarflexor ankle >= 0, extensor knee <= 0, extensor hip >= 0.
TORQUE_BOUNDS = ([0.0, -np.inf, 0.0], [np.inf, 0.0, np.inf])


def fit(params, *, constrained: bool = True) -> dict:
    """Initial torques to the 40 ms angles, then pad ``a`` to 16.2 BW; twice.
    ``constrained`` keeps the initial torques in their physiological direction."""
    from scipy.optimize import brentq, least_squares

    def with_values(a_scale, torques):
        values = {f"{pad}.normal.a": parameter_value(params, f"{pad}.normal.a") * a_scale
                  for pad in ("heel", "metatarsal_heads")}
        values.update({f"{joint}_torque.initial_torque_n_m": float(t) for joint, t in zip(JOINTS, torques)})
        return updated(params, values=values)

    def angle_errors(candidate):
        angles = angles_at(simulate(candidate).table, 0.040)
        return np.array([wrap_deg(angles[b] - SUBJECT_ANGLES_40MS[b]) for b in BODIES])

    a_scale = 1.0
    torques = np.array([10.0, -10.0, 10.0])
    bounds = TORQUE_BOUNDS if constrained else (-np.inf, np.inf)
    for _ in range(2):
        torques = least_squares(lambda x: angle_errors(with_values(a_scale, x)), torques, bounds=bounds,
                                diff_step=1e-3, x_scale=50.0).x
        log_scale = brentq(lambda s: simulate(with_values(math.exp(s), torques)).summary()["peak_grf_bw"]
                           - PAPER_PEAK_GRF_BW["wobbling"], math.log(0.05), math.log(20.0), xtol=1e-5)
        a_scale = math.exp(log_scale)
    fitted = with_values(a_scale, torques)
    wobbling = simulate(fitted)
    return {"contact_a": {c.label: float(f"{c.a:.3g}") for c in fitted.components if c.type_name == "contact"},
            "initial_torque_n_m": dict(zip(JOINTS, np.round(torques, 1).tolist())),
            "angle_errors_deg_at_40ms": dict(zip(BODIES, np.round(angle_errors(fitted), 2).tolist())),
            "energy_dissipated_j_at_100ms": round(float(wobbling.table.energy_dissipated_j.iloc[-1]), 1),
            "kinetic_energy_j_at_touchdown": round(float(wobbling.table.energy_kinetic_j.iloc[0]), 1)}


# parameter -> the addresses (model.addresses) scaled together
SENSITIVITY = {
    "heel pad a": ["heel.normal.a"],
    "heel pad c": ["heel.normal.c"],
    "forefoot pad a": ["metatarsal_heads.normal.a"],
    **{f"{seg} coupling k1": [f"{seg}_coupling.{d}.k1_n_per_m" for d in ("axial", "transverse")]
       for seg in ("shank", "thigh", "trunk")},
    "all coupling c": [f"{seg}_coupling.{d}.c_n_s_per_m" for seg in ("shank", "thigh", "trunk")
                       for d in ("axial", "transverse")],
    "joint stiffness": [f"{j}_torque.stiffness_n_m_per_deg" for j in JOINTS],
    "initial torques": [f"{j}_torque.initial_torque_n_m" for j in JOINTS],
}


def sensitivity(params) -> dict:
    """Elasticity of peak GRF: ln(peak(1.1 p) / peak(p / 1.1)) / (2 ln 1.1)."""
    table = {}
    for name, addresses in SENSITIVITY.items():
        row = {}
        for variant in VARIANTS:
            peaks = [simulate(updated(params, values={a: parameter_value(params, a) * f for a in addresses}),
                              variant=variant).summary()["peak_grf_bw"] for f in (1.1, 1 / 1.1)]
            row[variant] = math.log(peaks[0] / peaks[1]) / (2 * math.log(1.1))
        table[name] = row
    return table


def implausibilities(params, results) -> list[str]:
    notes = []
    total = sum(body.mass_kg for body in params.bodies.values())
    notes.append(f"Table 1 masses sum to {total:.2f} kg for an {params.body_mass_kg:.0f} kg subject "
                 f"({100 * (total / params.body_mass_kg - 1):+.1f} %); body weight here uses 85 kg.")
    bone = params.bodies["shank"]
    rod = bone.mass_kg * bone.length_m ** 2 / 12
    notes.append(f"Shank bone I = {bone.moment_of_inertia_kg_m2:.2e} kg m^2 but a uniform rod of "
                 f"{bone.mass_kg} kg over {bone.length_m} m has m L^2/12 = {rod:.2e} kg m^2 "
                 f"({rod / bone.moment_of_inertia_kg_m2:.0f}x); kept as published.")
    impact = {"foot": -92, "shank": -175, "thigh": 165, "trunk": -165}
    at40 = {"foot": -88, "shank": -172, "thigh": 147, "trunk": -149}
    pairs = {"ankle": ("shank", "foot"), "knee": ("thigh", "shank"), "hip": ("trunk", "thigh")}
    stiffness = {c.joint: c.stiffness_n_m_per_rad * math.pi / 180 for c in params.components
                 if c.type_name == "torque_generator"}
    for joint, (p, d) in pairs.items():
        change = wrap_deg((at40[d] - at40[p]) - (impact[d] - impact[p]))
        implied = stiffness[joint] * abs(change)
        table5 = abs(PAPER_TORQUE["wobbling"][joint])
        notes.append(f"{joint}: Table 2 joint-angle change by 40 ms {change:+.0f} deg x Table 3 "
                     f"{stiffness[joint]:.0f} N m/deg = {implied:.0f} N m spring torque "
                     f"({'above' if implied > table5 else 'below'} the Table 5 peak {table5} N m).")
    grf_n = PAPER_PEAK_GRF_BW["rigid"] * params.body_weight_n
    gap = grf_n - PAPER_FORCE["rigid"]["ankle"]
    notes.append(f"Rigid model: peak GRF {PAPER_PEAK_GRF_BW['rigid']} BW = {grf_n:.0f} N but peak vertical "
                 f"ankle force {PAPER_FORCE['rigid']['ankle']} N; the {params.bodies['foot'].mass_kg} kg foot would "
                 f"need {gap / params.bodies['foot'].mass_kg:.0f} m/s^2 to carry the {gap:.0f} N difference "
                 f"if the peaks coincide (in this model the rigid peak ankle force is "
                 f"{abs(results['rigid']['summary']['peak_vertical_jrf_n']['ankle']) / (results['rigid']['summary']['peak_grf_bw'] * params.body_weight_n):.2f} x its peak GRF).")
    free = fit(params, constrained=False)
    notes.append("The initial torques were fitted with physiological signs (the paper gives none). Fitting "
                 f"them freely to the Table-2 angles at 40 ms gives {free['initial_torque_n_m']} N m, angle "
                 f"errors {free['angle_errors_deg_at_40ms']} deg: a hip *flexor* torque that pitches the trunk "
                 f"forward and injects energy (energy dissipated by 100 ms {free['energy_dissipated_j_at_100ms']} J "
                 f"of {free['kinetic_energy_j_at_touchdown']} J touchdown kinetic energy). The subject's trunk "
                 "was probably already rotating at touchdown; the initial conditions (no rotation) leave this "
                 "out, so the thigh and trunk angles at 40 ms are not reached with a passive landing.")
    notes.append("Table 5 signs: the paper's torques have the opposite sign to this model's convention "
                 "(tau clockwise on the distal body, docs/model-parameters.md) and its vertical forces are "
                 "magnitudes, so the force columns above compare |value|.")
    return notes


def gap_analysis(results, sens) -> list[str]:
    """Which parameter moves a rigid variant's peak relative to the (fitted) wobbling
    peak most: the ratio's elasticity is e_variant - e_wobbling; the factor that
    would close the gap (linearised; the pad a would be refitted to keep 16.2 BW)."""
    if not sens:
        return []
    lines = ["", "## What moves the rigid predictions relative to the fitted wobbling peak", ""]
    wobbling = results["wobbling"]["summary"]["peak_grf_bw"]
    for v in ("rigid", "rigid_legs"):
        gap = math.log((results[v]["summary"]["peak_grf_bw"] / wobbling)
                       / (PAPER_PEAK_GRF_BW[v] / PAPER_PEAK_GRF_BW["wobbling"]))
        ranked = sorted(sens, key=lambda name: -abs(sens[name][v] - sens[name]["wobbling"]))[:3]
        parts = []
        for name in ranked:
            slope = sens[name][v] - sens[name]["wobbling"]
            parts.append(f"{name} (ratio elasticity {slope:+.3f}; x{math.exp(-gap / slope):.2g} would close it)"
                         if slope else f"{name} (no effect)")
        lines.append(f"- {v}: {v}/wobbling peak ratio is {100 * (math.exp(gap) - 1):+.0f} % off the paper's; "
                     f"largest levers: " + "; ".join(parts) + ".")
    return lines


def markdown(params, results, sens, notes) -> str:
    lines = ["# Paper reproduction: Pain & Challis (2006)", "",
             "Generated by `benchmarks/paper_reproduction.py` from `model/params/pain_challis_2006.yaml` "
             "(100 ms, 1200 Hz output, default tolerances). The wobbling peak GRF is fitted (pad `a`); "
             "rigid and rigid-legs are predictions.", "",
             "## Peak vertical GRF [BW]", "", "| variant | model | paper | model - paper |", "|---|---|---|---|"]
    for v in VARIANTS:
        model_bw, paper_bw = results[v]["summary"]["peak_grf_bw"], PAPER_PEAK_GRF_BW[v]
        lines.append(f"| {v} | {model_bw:.1f} (at {1000 * results[v]['summary']['time_of_peak_s']:.1f} ms) "
                     f"| {paper_bw} | {100 * (model_bw / paper_bw - 1):+.1f} % |")
    lines += ["", "## Table 5: peak joint torque [N m] and vertical joint force |N|", "",
              "Model torques are signed in this model's convention (clockwise on the distal body); the "
              "paper's torques appear to use the opposite sign (see the notes below).", "",
              "| joint | variant | torque model | torque paper | force model | force paper |", "|---|---|---|---|---|---|"]
    for joint in JOINTS:
        for v in VARIANTS:
            s = results[v]["summary"]
            paper_t = PAPER_TORQUE.get(v, {}).get(joint)
            paper_f = PAPER_FORCE.get(v, {}).get(joint)
            lines.append(f"| {joint} | {v} | {s['peak_torque_n_m'][joint]:+.0f} | "
                         f"{'' if paper_t is None else paper_t} | {abs(s['peak_vertical_jrf_n'][joint]):.0f} | "
                         f"{'' if paper_f is None else paper_f} |")
    lines += ["", "## Bone angles at 40 ms [deg]", "",
              "| body | wobbling | rigid | rigid_legs | paper model | subject (Table 2) |", "|---|---|---|---|---|---|"]
    for b in BODIES:
        cells = " | ".join(f"{results[v]['angles_40ms'][b]:.1f}" for v in VARIANTS)
        lines.append(f"| {b} | {cells} | {PAPER_MODEL_ANGLES_40MS[b]} | {SUBJECT_ANGLES_40MS[b]} |")
    table = results["wobbling"]["result"].table
    lines += ["", "## Soft-tissue motion in the wobbling landing", "",
              "Magnitude and spectrum through the very functions the soft-tissue stage applies to the "
              "marker arrays (`pipeline.softtissue`): peak COM displacement from the bone over 0-50 ms; "
              "spectrum of 0-100 ms (Hann, linear detrend; 10 Hz resolution, so only the dominant peak "
              "is meaningful).", "",
              "| segment | magnitude 0-50 ms [cm] | dominant frequency [Hz] | max orientation difference [deg] | "
              "paper: orientation difference [deg] | paper Table 4 model, impact test [cm] |",
              "|---|---|---|---|---|---|"]
    for seg in ("shank", "thigh", "trunk"):
        passive = softtissue.model_wobble_displacement(table, rider=f"{seg}_soft", window_s=(0.0, 0.05))
        whole = softtissue.model_wobble_displacement(table, rider=f"{seg}_soft", window_s=(0.0, 0.1))
        magnitude_cm = 100 * softtissue.displacement_magnitude([passive.displacement_m]).mean_m
        spectrum = softtissue.displacement_spectrum([whole.displacement_m], rate_hz=1200.0)
        peaks = softtissue.spectrum_peaks(spectrum)
        dominant = (f"{peaks.sort_values('amplitude').iloc[-1]['frequency_hz']:.0f}" if len(peaks)
                    else f"none above {spectrum.resolution_hz:.0f} (one slow excursion)")
        angle = math.degrees(table[f"wobble_{seg}_soft_angle_rad"].abs().max())
        lines.append(f"| {seg} | {magnitude_cm:.2f} | {dominant} | {angle:.2f} | "
                     f"{PAPER_WOBBLE_ANGLE_DEG.get(seg, '')} | {PAPER_TABLE4_MODEL_CM.get(seg, '')} |")
    lines += ["", "(The seed's Table 4 model values come from simulated shank and thigh impact tests, not "
              "from the landing; they are listed for scale only.)"]
    lines += ["", "## Sensitivity of peak GRF (elasticity, +-10 % one at a time)", "",
              "| parameter | wobbling | rigid | rigid_legs |", "|---|---|---|---|"]
    for name, row in sens.items():
        lines.append(f"| {name} | " + " | ".join(f"{row[v]:+.3f}" for v in VARIANTS) + " |")
    lines += gap_analysis(results, sens)
    lines += ["", "## Where the seed's numbers look implausible", ""] + [f"- {n}" for n in notes]
    torques = {c.joint: c.initial_torque_n_m for c in params.components if c.type_name == "torque_generator"}
    pads = {c.label: c.a for c in params.components if c.type_name == "contact"}
    lines += ["", "## Fitted values in the yaml", "",
              f"- initial joint torques [N m]: {torques}", f"- pad constant a [N/m^b]: {pads}", ""]
    return "\n".join(lines)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--fit", action="store_true", help="redo the fit and print the fitted values")
    parser.add_argument("--unconstrained", action="store_true", help="with --fit: free torque signs")
    parser.add_argument("--no-sensitivity", action="store_true")
    parser.add_argument("--write", action="store_true", help=f"write {RESULTS.relative_to(ROOT)} (committed)")
    parser.add_argument("--out", type=Path, default=SCRATCH, help="where the report goes without --write")
    args = parser.parse_args()
    params = read_parameter_file(SEED)
    if args.fit:
        print(json.dumps(fit(params, constrained=not args.unconstrained)))
        return
    results = run(params)
    sens = {} if args.no_sensitivity else sensitivity(params)
    notes = implausibilities(params, results)
    text = markdown(params, results, sens, notes)
    target = RESULTS if args.write else args.out
    target.parent.mkdir(parents=True, exist_ok=True)
    target.write_text(text)
    print(text)
    flags = {v: list(results[v]["result"].flags) for v in VARIANTS}
    print(json.dumps({
        "peak_grf_bw": {v: round(results[v]["summary"]["peak_grf_bw"], 2) for v in VARIANTS},
        "paper_peak_grf_bw": PAPER_PEAK_GRF_BW,
        "peak_torque_n_m": {v: {j: round(x) for j, x in results[v]["summary"]["peak_torque_n_m"].items()}
                            for v in VARIANTS},
        "peak_vertical_jrf_abs_n": {v: {j: round(abs(x)) for j, x in
                                        results[v]["summary"]["peak_vertical_jrf_n"].items()} for v in VARIANTS},
        "bone_angles_40ms_deg": {v: {b: round(a, 1) for b, a in results[v]["angles_40ms"].items()}
                                 for v in VARIANTS},
        "flags": flags,
    }))


if __name__ == "__main__":
    main()
