"""Section 6, GRF fit: the seed's Figure 2 (vertical GRF in body weights against
time), every landing and the wobbling, rigid and rigid-legs models, with the fit
metrics beside the seed's (peak 1.2 %, RMS 5 % over 0-15 ms, 12 % over 0-40 ms);
then what the fit did not use: the horizontal GRF and the centre of pressure's
forward travel, measured against the model."""
from __future__ import annotations

import numpy as np

from pipeline.landing_plot import draw_grf
from pipeline.report import fmt
from pipeline.report.data import SEED, VARIANTS, SubjectData

TITLE = "Ground reaction force fit (Figure 2)"
SPAN_MS = (-5.0, 100.0)
WINDOWS = ("0-15", "0-40", "0-100")
VARIANT_STYLE = {"wobbling": {"ls": "-", "lw": 1.4}, "rigid": {"ls": "-.", "lw": 1.0},
                 "rigid_legs": {"ls": (0, (5, 2)), "lw": 1.0}}
LABEL = {"wobbling": "wobbling", "rigid": "rigid", "rigid_legs": "rigid legs"}
TRIAL_STYLES = (":", "--", (0, (1, 3)), (0, (3, 1, 1, 1)))


def measured_curves(subject: SubjectData) -> dict:
    grf = subject.landing_grf
    if grf is None:
        return {}
    return {trial: table for trial, table in grf.groupby("trial", sort=False)}


def time_shift_s(summary: dict, trial: str) -> float:
    """The fitted touchdown shift of ``trial`` [s]: the model's contact this long before
    the plate's threshold crossing (fit.json gives one per trial, or one for all)."""
    shift = summary.get("time_shift_s")
    if isinstance(shift, dict):
        shift = shift.get(trial)
    return float(shift) if fmt.ok(shift) else 0.0


def model_curve(simulation, body_weight_n, *, shift_s: float = 0.0):
    """A simulation's vertical GRF [BW] on the plate's clock (model contact at -shift_s)."""
    return simulation.assign(vertical_bw=simulation["grf_y_n"] / body_weight_n,
                             time_from_touchdown_s=simulation["time_from_touchdown_s"] - shift_s)


def forward_horizontal(kinematics: dict | None):
    """The subject's forward direction in the lab, made horizontal (unit 3-vector), from a trial's
    landing_kinematics.json ``sagittal_frame`` (forward_lab, up_lab); None without it."""
    frame = (kinematics or {}).get("sagittal_frame") or {}
    if frame.get("forward_lab") is None or frame.get("up_lab") is None:
        return None
    forward, up = np.asarray(frame["forward_lab"], float), np.asarray(frame["up_lab"], float)
    up = up / np.linalg.norm(up)
    forward = forward - (forward @ up) * up
    return forward / np.linalg.norm(forward)


def cop_travel_m(cop, /):
    """A centre of pressure's travel [m] from its first defined (finite) sample: ``cop`` is a
    signed position along one axis per sample, NaN where the COP is undefined."""
    cop = np.asarray(cop, float)
    defined = np.flatnonzero(np.isfinite(cop))
    return cop - cop[defined[0]] if defined.size else cop


def measured_cop_travel_m(table, forward) -> np.ndarray:
    """A landing's recorded COP travel forward [m] (landing_grf.csv's lab cop_x_m..cop_z_m along
    the horizontal ``forward``), from its first defined sample after touchdown; NaN before."""
    cop = table[["cop_x_m", "cop_y_m", "cop_z_m"]].to_numpy() @ forward
    after = table["time_from_touchdown_s"].to_numpy() >= 0.0
    return np.where(after, cop_travel_m(np.where(after, cop, np.nan)), np.nan)


def horizontal_axes(axes, measured: dict, models: dict, forward: dict, /, *, body_weight_n: float,
                    styles: dict) -> dict:
    """Horizontal GRF [BW] (``axes[0]``) and COP travel forward [cm] (``axes[1]``) of each landing
    (``measured``: trial -> landing_grf rows) and its model (``models``: trial -> (simulation table,
    time shift [s])); ``forward``: trial -> the horizontal forward unit vector, or None (then the
    recorded horizontal force is its magnitude and there is no COP travel). Returns
    {"signed": trials with a forward direction, "unsigned": those without}."""
    said = {"signed": [], "unsigned": []}
    for k, (trial, table) in enumerate(measured.items()):
        t_ms = 1e3 * table["time_from_touchdown_s"].to_numpy()
        keep = (t_ms >= SPAN_MS[0]) & (t_ms <= SPAN_MS[1])
        style = styles.get(trial, {"color": "0.15"})
        signed = forward.get(trial) is not None
        said["signed" if signed else "unsigned"].append(trial)
        axes[0].plot(t_ms[keep], table["horizontal_bw"].to_numpy()[keep], label=trial if signed else
                     f"{trial} (magnitude: forward unknown)", **style)
        if signed:
            travel = measured_cop_travel_m(table, forward[trial])
            axes[1].plot(t_ms[keep], 100.0 * travel[keep], label=trial, **style)
        if trial in models:
            simulation, shift = models[trial]
            m_ms = 1e3 * (simulation["time_from_touchdown_s"].to_numpy() - shift)
            inside = (m_ms >= SPAN_MS[0]) & (m_ms <= SPAN_MS[1])
            colour = {"color": f"C{k % 8}", **VARIANT_STYLE["wobbling"]}
            axes[0].plot(m_ms[inside], simulation["grf_x_n"].to_numpy()[inside] / body_weight_n,
                         label=f"{trial} model", **colour)
            axes[1].plot(m_ms[inside], 100.0 * cop_travel_m(simulation["cop_x_m"].to_numpy())[inside],
                         label=f"{trial} model", **colour)
    for panel in axes:
        panel.axhline(0.0, color="0.5", lw=0.5)
    axes[0].set_ylabel("Horizontal GRF, forward (BW)")
    axes[1].set_ylabel("COP travel forward (cm)")
    axes[1].set_xlabel("Time from touchdown (ms)")
    axes[0].tick_params(labelbottom=False)          # one time axis, labelled below
    axes[0].legend(ncol=2)
    return said


def metric_rows(summary: dict) -> list:
    rows = []
    fit_trial = summary.get("fit_trial")
    for trial, metrics in (summary.get("metrics") or {}).items():
        role = "fitted" if trial == fit_trial else "validation"
        rms = metrics.get("rms_error_percent", {})
        track = metrics.get("angle_track_rms_deg") or {}
        rows.append((trial, role, fmt.num(metrics.get("peak_grf_error_percent"), 1),
                     *(fmt.num(rms.get(w), 1) for w in WINDOWS),
                     ", ".join(f"{segment} {fmt.num(value, 1)}" for segment, value in track.items()) or fmt.MISSING))
    seed = SEED["fit_metrics_percent"]
    rows.append(("seed (Pain & Challis 2006)", "fitted", fmt.num(seed["peak"], 1), fmt.num(seed["0-15"], 0),
                 fmt.num(seed["0-40"], 0), "not given", "not given"))
    return rows


def peak_rows(subject: SubjectData, measured: dict) -> list:
    fit = subject.fit
    weight = fit.body_weight_n() if fit is not None else None
    rows = []
    for trial, table in measured.items():
        t_ms = 1e3 * table["time_from_touchdown_s"]
        peak = table["vertical_bw"][(t_ms >= 0) & (t_ms <= 100)].max()
        row = [trial, fmt.num(peak, 2)]
        for variant in VARIANTS:
            simulation = fit.simulations.get((trial, variant)) if fit is not None else None
            row.append(fmt.num(simulation["grf_y_n"].max() / weight, 2) if simulation is not None and weight
                       else fmt.MISSING)
        rows.append(row)
    seed = SEED["peak_grf_bw"]
    rows.append(["seed (Pain & Challis 2006)", *(fmt.num(seed[k], 1) for k in ("subject", *VARIANTS))])
    return rows


def unusual_peak_notes(landings) -> list:
    """'<trial>: <warning>' for each landing the summary kept with a warning
    (landings.csv's ``warnings`` column; absent in tables written before it)."""
    if landings is None or "warnings" not in landings:
        return []
    return [f"{trial}: {text}" for trial, text in zip(landings["trial"], landings["warnings"])
            if isinstance(text, str) and text]


def plate_notes(landings) -> list:
    """'<trial>: ...' for each landing whose load two or more plates took (landings.csv's plate
    columns; absent in tables written before them): each foot on a plate of its own, which the
    lumped 2-D model cannot show."""
    if landings is None or "plates_loaded" not in landings:
        return []
    out = []
    for _, row in landings.iterrows():
        if row["plates_loaded"] >= 2:
            out.append(f"{row['trial']}: {int(row['plates_loaded'])} plates, touchdowns "
                       f"{row['plate_touchdown_spread_ms']:.1f} ms apart, peaks {row['plate_peak_time_spread_ms']:.1f} ms "
                       f"apart, plate {row['largest_plate']} {100 * row['largest_plate_share']:.0f} % of the summed peak")
    return out


def add(doc, subject: SubjectData, run) -> list:
    absent = []
    doc.section(6, TITLE)
    measured = measured_curves(subject)
    if not measured:
        doc.notice("this subject has no landing trials with force-plate recordings, so there is no ground reaction "
                   "force to fit.")
        return ["GRF fit: no landing with force recordings"]
    notes = unusual_peak_notes(subject.landings)
    if notes:
        doc.notice("unusual landing peaks, kept: " + "; ".join(notes), label="Unusual")
    plates = plate_notes(subject.landings)
    if plates:
        doc.notice("the feet landed on plates of their own; the model lumps both legs into one foot and one GRF "
                   "(its fit is to the plates' sum): " + "; ".join(plates), label="Two feet")
    fit = subject.fit
    weight = fit.body_weight_n() if fit is not None else None
    has_models = fit is not None and weight and any(k[1] == "wobbling" for k in fit.simulations)
    styles = {trial: {"color": "0.15", "ls": TRIAL_STYLES[i % len(TRIAL_STYLES)], "lw": 1.1}
              for i, trial in enumerate(measured)}
    if not has_models:
        absent.append("model GRF and fit metrics (fit/): the fit stage has not run")
        doc.notice("the fit stage has not run for this subject (fit/fit.json and fit/simulation/ absent): no model "
                   "curves and no fit metrics. The measured vertical GRF follows.")
        axes, = doc.figure(3.4, caption=(
            "Measured vertical ground reaction force in body weights over the first 100 ms after touchdown, one "
            "line per landing trial. Look at the impact peak's height and timing and how alike the trials are."))
        draw_grf(axes, measured, span_ms=SPAN_MS, styles=styles)
        axes.set_xlabel("Time from touchdown (ms)")
        axes.legend()
        doc.table(["trial", "measured peak (BW)", "wobbling (BW)", "rigid (BW)", "rigid legs (BW)"],
                  peak_rows(subject, measured), title="Peak vertical GRF over 0-100 ms")
        return absent
    summary = fit.summary or {}
    fit_trial = summary.get("fit_trial") or next(iter(measured))
    wobbling = {f"{trial} model": model_curve(fit.simulations[(trial, "wobbling")], weight,
                                              shift_s=time_shift_s(summary, trial))
                for trial in measured if (trial, "wobbling") in fit.simulations}
    axes = doc.figure(6.4, nrows=2, caption=(
        f"Top: every landing (black, dotted and dashed as in the seed's Figure 2) and the fitted wobbling-mass model "
        f"from each trial's own touchdown state (colour, solid); {fit_trial} was fitted, the others are held out. "
        "Bottom: the fitted trial with the wobbling, rigid and rigid-legs models run with the same parameters. Look "
        "at the first 15 and 40 ms (the passive impact the fit weights), the peak, and the shoulder after it; the "
        "rigid variants' much higher peaks are the seed's finding. Model curves sit on the plate's clock: each "
        "starts at its fitted contact instant (table below)."), sharex=True)
    draw_grf(axes[0], measured, span_ms=SPAN_MS, styles=styles)
    draw_grf(axes[0], wobbling, span_ms=SPAN_MS)
    axes[0].legend(ncol=2)
    axes[0].set_title("Measured landings and the wobbling-mass model")
    variants = {trial: table for trial, table in measured.items() if trial == fit_trial}
    variants |= {f"{LABEL[variant]} model": model_curve(fit.simulations[(fit_trial, variant)], weight,
                                                        shift_s=time_shift_s(summary, fit_trial))
                 for variant in VARIANTS if (fit_trial, variant) in fit.simulations}
    draw_grf(axes[1], variants, span_ms=SPAN_MS, styles={fit_trial: styles.get(fit_trial, {}), **{
        f"{LABEL[v]} model": {"color": f"C{i}", **VARIANT_STYLE[v]} for i, v in enumerate(VARIANTS)}})
    axes[1].legend()
    axes[1].set_title(f"{fit_trial}: wobbling, rigid and rigid-legs models")
    axes[1].set_xlabel("Time from touchdown (ms)")
    normalisations = sorted({m.get("normalisation", "") for m in (summary.get("metrics") or {}).values()} - {""})
    shifts = ", ".join(f"{trial} {fmt.num(1e3 * time_shift_s(summary, trial), 2)} ms" for trial in measured)
    doc.table(["trial", "role", "peak GRF error (%)", "RMS error 0-15 ms (%)", "RMS error 0-40 ms (%)",
               "RMS error 0-100 ms (%)", "bone angle RMS error 0-100 ms (deg)"], metric_rows(summary),
              title="Fit metrics beside the seed's",
              note="Normalisation: " + ("; ".join(normalisations) if normalisations else "not stated by the fit stage")
                   + f". Fitted touchdown shift (model contact before the plate's threshold crossing): {shifts}."
                   + " Bone angles: model against the low-passed markers at each marker sample; fitted only where"
                     " the landing is not heel-first (fit.angle_track_landings), reported wherever measured.")
    doc.table(["trial", "measured peak (BW)", "wobbling (BW)", "rigid (BW)", "rigid legs (BW)"],
              peak_rows(subject, measured), title="Peak vertical GRF over 0-100 ms",
              note="Model peaks from each trial's own simulation, divided by the model's body weight.")
    stages = summary.get("stages") or []
    if isinstance(stages, dict):
        stages = [{"stage": name, **entry} for name, entry in stages.items()]
    if stages:
        doc.table(["fit stage", "round", "iterations", "evaluations", "failed simulations", "cost at start",
                   "cost at end"],
                  [(str(s.get("stage", "")), str(s.get("round", "-")), str(s.get("iterations", fmt.MISSING)),
                    str(s.get("evaluations", "-")), str(s.get("failures", "-")), fmt.sig(s.get("cost_start"), 3),
                    fmt.sig(s.get("cost_end"), 3)) for s in stages],
                  title="How the fit went", note="Cost: the fit stage's objective, half the sum of squared weighted "
                  "residuals (dimensionless)." + (f" Stopped: {summary['stop_reason']}." if summary.get("stop_reason")
                                                  else ""))
    forward = {trial: forward_horizontal(subject.trials[trial].kinematics if trial in subject.trials else None)
               for trial in measured}
    models = {trial: (fit.simulations[(trial, "wobbling")], time_shift_s(summary, trial)) for trial in measured
              if (trial, "wobbling") in fit.simulations and "grf_x_n" in fit.simulations[(trial, "wobbling")]}
    axes = doc.figure(5.6, nrows=2, sharex=True, caption=(
        "What the fit did not use. Top: horizontal ground reaction force along the subject's forward direction "
        "(positive forward, on the subject), each landing (black) and its wobbling-mass model (colour). Bottom: the "
        "centre of pressure's travel forward from its first defined sample after touchdown (the plate's COP is "
        "undefined below its force threshold; the model's from first contact). Look at the sign and size of the "
        "braking force in the first 40 ms and at whether the model's COP travels as far and as fast as the "
        "recorded one."))
    said = horizontal_axes(axes, measured, models, forward, body_weight_n=weight, styles=styles)
    if said["unsigned"]:
        absent.append("COP travel and signed horizontal GRF for " + ", ".join(said["unsigned"]) +
                      " (landing_kinematics.json: no forward direction)")
    warnings = summary.get("warnings") or []
    if warnings:
        doc.heading("Warnings from the fit stage")
        doc.bullets(warnings, size_pt=7.5)
    return absent
