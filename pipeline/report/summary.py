"""reports/summary.pdf: the subjects side by side (body mass, peak GRF, fit metrics,
rigid/wobbling reductions, diagnosis verdict) and their measured GRF in one figure."""
from __future__ import annotations

import numpy as np

from pipeline.landing_plot import draw_grf
from pipeline.report import fmt
from pipeline.report.data import JOINTS, SEED
from pipeline.report.loads import reduction

SPAN_MS = (-10.0, 150.0)


def _peak_bw(subject):
    if subject.landings is None or "peak_vertical_bw" not in subject.landings:
        return fmt.MISSING
    peaks = subject.landings["peak_vertical_bw"].to_numpy(dtype=float)
    text = fmt.pm(np.mean(peaks), np.std(peaks, ddof=1) if len(peaks) > 1 else None, 2)
    # a force rate too coarse for the impact (landings.csv impact_resolved) makes the peak unreliable
    resolved = subject.landings.get("impact_resolved")
    return text + (" (coarse)" if resolved is not None and not resolved.astype(bool).all() else "")


def _metrics(subject):
    """(fitted trial's peak, RMS 0-15, 0-40, 0-100 [%], mean held-out peak error [%])."""
    summary = (subject.fit.summary or {}) if subject.fit is not None else {}
    metrics = summary.get("metrics") or {}
    fitted = metrics.get(summary.get("fit_trial"), {})
    rms = fitted.get("rms_error_percent", {})
    held = [m.get("peak_grf_error_percent") for t, m in metrics.items() if t != summary.get("fit_trial")]
    held = [abs(v) for v in held if fmt.ok(v)]
    return (fmt.num(fitted.get("peak_grf_error_percent"), 1), *(fmt.num(rms.get(w), 1) for w in ("0-15", "0-40", "0-100")),
            fmt.num(np.mean(held), 1) if held else fmt.MISSING)


def fit_rows(subjects) -> list:
    rows = []
    for s in subjects:
        mass = s.body_mass or {}
        rows.append((s.name, f"{fmt.num(mass.get('body_mass_kg'), 1)} ({mass.get('source', 'n/a')})",
                     str(len(s.landing_trials())), _peak_bw(s), *_metrics(s)))
    seed = SEED["fit_metrics_percent"]
    rows.append(("seed (Pain & Challis 2006)", "85.0 (subject)", "2", fmt.num(SEED["peak_grf_bw"]["subject"], 1),
                 fmt.num(seed["peak"], 1), fmt.num(seed["0-15"], 0), fmt.num(seed["0-40"], 0), "not given",
                 "not given"))
    return rows


INSUFFICIENT_NOTE = (" insufficient_data: the subject has one landing, so no extension can be tested out of sample; "
                     "its report says where the residual lies. Record at least two landings of the same task.")


def verdict_cell(diagnosis) -> str:
    """The diagnosis verdict in the summary's table; insufficient_data with its cause in short (the
    table's note says what it means), since it is about the data, not the physics."""
    if diagnosis is None:
        return "diagnosis not run"
    verdict = str(diagnosis.get("verdict", "diagnosis not run"))
    return f"{verdict} (one landing)" if verdict == "insufficient_data" else verdict


def load_rows(subjects) -> list:
    rows = []
    for s in subjects:
        table5 = s.fit.table5 if s.fit is not None else None
        by = table5.set_index(["variant", "joint"]) if table5 is not None else None
        reductions = []
        for column in ("torque_reduction_percent", "jrf_reduction_percent"):
            reductions.append(" / ".join(fmt.num(reduction(by, j, column), 0) if by is not None else fmt.MISSING
                                         for j in JOINTS))
        peaks = " / ".join(fmt.num(by.loc[(v, "ankle"), "peak_grf_bw"], 1) if by is not None and (v, "ankle") in by.index
                           and "peak_grf_bw" in by else fmt.MISSING for v in ("wobbling", "rigid", "rigid_legs"))
        rows.append((s.name, peaks, *reductions, verdict_cell(s.diagnosis)))
    seed = SEED["table5"]
    rows.append(("seed (Pain & Challis 2006)", "16.2 / 40.5 / 31.4",
                 " / ".join(fmt.num(100 * (abs(seed[j][2]) - abs(seed[j][0])) / abs(seed[j][2]), 0) for j in JOINTS),
                 " / ".join(fmt.num(100 * (seed[j][3] - seed[j][1]) / seed[j][3], 0) for j in JOINTS), "-"))
    return rows


def add(doc, subjects, run) -> None:
    doc.title("Validation summary across subjects",
              "Drop landing, wobbling-mass model (after Pain & Challis 2006): one row per configured subject")
    doc.paragraph("Each subject's own report (reports/<subject>/validation.pdf) gives the detail and says why a "
                  "value is n/a: a subject without landings has no GRF, one whose fit stage has not run has no fit "
                  f"metrics or loads. Code: {run.git_commit}.")
    doc.table(["subject", "body mass (kg, source)", "landing trials", "measured peak GRF (BW, mean ± SD)",
               "fit peak GRF error (%)", "RMS error 0-15 ms (%)", "RMS error 0-40 ms (%)", "RMS error 0-100 ms (%)",
               "held-out |peak error| (%, mean)"], fit_rows(subjects), title="Subjects and fit", size_pt=6.5,
              note="Fit metrics of the fitted trial, normalised as each subject's report states; held out: the other "
                   "landing trials simulated from their own touchdown state with the fitted parameters.")
    doc.table(["subject", "peak GRF wobbling / rigid / rigid legs (BW)", "torque reduction ankle / knee / hip (%)",
               "JRF reduction ankle / knee / hip (%)", "diagnosis verdict"], load_rows(subjects),
              title="Loads: rigid against wobbling, and the diagnosis", size_pt=6.5,
              note="Reduction: (rigid - wobbling) / rigid of the peak joint torque and peak vertical joint reaction "
                   "force, same parameters in both variants." + INSUFFICIENT_NOTE * any(
                       (s.diagnosis or {}).get("verdict") == "insufficient_data" for s in subjects))
    curves, styles = {}, {}
    for index, s in enumerate(subjects):
        if s.landing_grf is None:
            continue
        for k, (trial, table) in enumerate(s.landing_grf.groupby("trial", sort=False)):
            label = f"{s.name} {trial}"
            curves[label] = table
            styles[label] = {"color": f"C{index % 8}", "ls": ("-", "--", ":", "-.")[k % 4]}
    if curves:
        axes, = doc.figure(4.0, caption=(
            "Measured vertical GRF of every landing trial of every subject in body weights (each subject's body mass "
            "used), one colour per subject. Look at how the impact peak's height and timing differ between subjects "
            "and landing styles (heel-first or forefoot-first, drop height)."))
        draw_grf(axes, curves, span_ms=SPAN_MS, styles=styles)
        axes.set_xlabel("Time from touchdown (ms)")
        axes.legend(ncol=2)
    else:
        doc.notice("no subject has a landing with force recordings, so there are no GRF curves to overlay.")
