"""Section 2, data quality: marker gaps and how they were filled, the residual
analysis behind each filter cutoff, force baseline and noise, the body-weight check."""
from __future__ import annotations

import numpy as np

from pipeline.report import fmt
from pipeline.report.data import SubjectData

TITLE = "Data quality"
MAX_GAP_ROWS = 16


def landmark_labels(document: dict) -> list:
    """Marker labels that subject.yaml maps onto the model's landmarks, in landmark order."""
    labels = []
    for value in document.get("landmarks", {}).values():
        labels += [value] if isinstance(value, str) else list(value)
    return list(dict.fromkeys(labels))


def _gap_summary(quality: dict) -> tuple:
    gaps = quality.get("gaps", [])
    filled = [g for g in gaps if g.get("status") == "filled"]
    left = [g for g in gaps if g.get("status") != "filled"]
    return len(filled), 1e3 * sum(g.get("duration_s", 0.0) for g in filled), len(left)


def marker_rows(subject: SubjectData) -> list:
    rows = []
    labels = landmark_labels(subject.document)
    for trial in subject.trials.values():
        q = trial.quality
        if not q:
            continue
        n_filled, filled_ms, n_left = _gap_summary(q)
        cutoffs = [q["cutoffs_hz"][k] for k in labels if k in q.get("cutoffs_hz", {})] or list(
            q.get("cutoffs_hz", {}).values())
        cutoffs = [c for c in cutoffs if fmt.ok(c)]
        rows.append((trial.name, fmt.num(q.get("rate_hz"), 0), str(len(q.get("cutoffs_hz", {}))),
                     str(n_filled), fmt.num(filled_ms, 1), str(n_left),
                     f"{fmt.num(min(cutoffs), 1)}-{fmt.num(max(cutoffs), 1)}" if cutoffs else fmt.MISSING,
                     "-".join(fmt.num(v, 1) for v in q.get("cutoff_search_hz", [])),
                     fmt.num(1e3 * q.get("max_gap_s", float("nan")), 0)))
    return rows


def gap_rows(subject: SubjectData) -> list:
    rows = []
    for trial in subject.trials.values():
        for gap in (trial.quality or {}).get("gaps", []):
            rows.append((trial.name, gap["label"], fmt.num(gap["start_s"], 3), fmt.num(1e3 * gap["duration_s"], 1),
                         gap["status"]))
    return rows


def residual_axes(axes, trial, labels) -> bool:
    """Residual curves R(fc) [mm] of the landmark markers' deciding axis, the noise
    line fitted to their upper range, and the chosen cutoff. False if there are none."""
    q, curves = trial.quality or {}, trial.residuals
    if curves is None or "cutoff_hz" not in curves:
        return False
    analysis = q.get("residual_analysis", {})
    intercepts, slopes = analysis.get("noise_residual_m", {}), analysis.get("noise_slope_m_per_hz", {})
    per_axis = q.get("cutoffs_per_axis_hz", {})
    f = curves["cutoff_hz"].to_numpy()
    drawn = 0
    for label in labels:
        cut = per_axis.get(label)
        if not cut or not any(fmt.ok(c) for c in cut):
            continue
        axis = int(np.nanargmax(np.array(cut, dtype=float)))
        column = f"{label}_{'xyz'[axis]}_residual_m"
        if column not in curves:
            continue
        line, = axes.plot(f, 1e3 * curves[column].to_numpy(), label=f"{label} ({'xyz'[axis]})")
        if label in intercepts and label in slopes:
            a, b = intercepts[label][axis], slopes[label][axis]
            axes.plot(f, 1e3 * (a + b * f), ls=":", lw=0.8, color=line.get_color())
            chosen = cut[axis]
            axes.plot([chosen], [1e3 * a], "o", ms=3.5, color=line.get_color())
        drawn += 1
    if not drawn:
        return False
    axes.set_xlabel("Candidate cutoff frequency (Hz)")
    axes.set_ylabel("Residual RMS (mm)")
    axes.set_title(f"{trial.name}: residual analysis (Winter)")
    axes.set_yscale("log")
    axes.legend(ncol=2, fontsize=5.5)
    return True


def force_rows(subject: SubjectData) -> list:
    rows = []
    for trial in subject.trials.values():
        e = trial.events
        if not e:
            continue
        baseline = e.get("baseline", {})
        offsets = baseline.get("force_offset_n") or {}
        axis = e.get("vertical_axis")
        vertical = (sum(v[axis] for v in offsets.values()) if offsets and axis is not None else None)
        window = baseline.get("window_s")
        coarse = not e.get("rate_check", {}).get("resolves_impact", True)
        rows.append((trial.name, trial.role, fmt.num(e.get("rate_hz"), 0) + (" (coarse)" if coarse else ""),
                     str(len(e.get("plates", []))),
                     f"{fmt.num(window[0], 3)}-{fmt.num(window[1], 3)}" if window else "none (as recorded)",
                     fmt.num(vertical, 1), fmt.num(baseline.get("noise_sd_n"), 2),
                     fmt.num(e.get("contact_threshold_n"), 0), fmt.num(e.get("touchdown_s"), 4)))
    return rows


def rate_notices(subject: SubjectData) -> list:
    """One notice per landing trial whose force rate cannot resolve the impact
    (the forces stage's ``rate_check``): which results it makes unreliable."""
    notices = []
    for trial in subject.trials.values():
        check = (trial.events or {}).get("rate_check") or {}
        if trial.role == "landing" and check and not check.get("resolves_impact", True):
            notices.append(f"{trial.name}: {check['message']}. Rates marked (coarse) above; landings.csv marks "
                           "the trial impact_resolved = False and the summary marks its peak (coarse).")
    return notices


def body_weight_text(body_mass: dict, *, tolerance_fraction) -> tuple:
    """(paragraph, flagged) for the force-plate vs subject.yaml body-mass check."""
    force, declared = body_mass.get("from_force_kg"), body_mass.get("from_subject_kg")
    used = f"Body mass used: {fmt.num(body_mass.get('body_mass_kg'), 1)} kg (from the {body_mass.get('source')})."
    if fmt.ok(force) and fmt.ok(declared):
        difference = 100.0 * (force - declared) / declared
        verdict = ("DISAGREE: check the force plate and subject.yaml" if body_mass.get("flagged")
                   else "agree within the tolerance")
        return (f"{used} Force plate {fmt.num(force, 1)} kg, subject.yaml {fmt.num(declared, 1)} kg: the force "
                f"plate differs by {difference:+.1f} % (tolerance ±{100 * tolerance_fraction:.0f} %), they {verdict}.",
                bool(body_mass.get("flagged")))
    if fmt.ok(force):
        return (f"{used} subject.yaml gives no body mass, so the force-plate estimate of {fmt.num(force, 1)} kg "
                "cannot be checked against a declared value.", False)
    return (f"{used} No trial weighs the subject (no quiet standing and no landing with flight phases on both "
            f"sides), so the declared {fmt.num(declared, 1)} kg is not checked by a force plate.", False)


def add(doc, subject: SubjectData, run) -> list:
    absent = []
    doc.section(2, TITLE)
    doc.heading("Markers: gaps and filter cutoffs")
    rows = marker_rows(subject)
    if not rows:
        absent.append("marker quality: no landing trial with markers")
        doc.notice("no landing trial with marker recordings, so there are no marker gaps or filter cutoffs "
                   "to report.")
    else:
        doc.table(["trial", "rate (Hz)", "markers", "gaps filled", "filled (ms)", "gaps left", "landmark cutoffs (Hz)",
                   "search (Hz)", "max gap filled (ms)"], rows,
                  note="Gaps up to the longest fillable gap are filled by cubic spline through the visible samples; "
                       "longer, leading and trailing gaps are left missing. Each marker is low-passed (zero-lag "
                       "Butterworth) at the highest of its three axes' residual-analysis cutoffs.")
        gaps = gap_rows(subject)
        if gaps:
            shown = gaps[:MAX_GAP_ROWS]
            doc.table(["trial", "marker", "start (s, file clock)", "length (ms)", "what was done"], shown,
                      note=(f"First {MAX_GAP_ROWS} of {len(gaps)} gaps; all are in trials/<trial>/markers_quality.json."
                            if len(gaps) > MAX_GAP_ROWS else None))
        else:
            doc.paragraph("No marker gaps in any landing trial.")
        labels = landmark_labels(subject.document)
        trials = [t for t in subject.trials.values() if t.quality]
        for start in range(0, len(trials), 2):
            pair = trials[start:start + 2]
            axes = doc.figure(3.0, ncols=2, caption=(
                "Residual RMS between each landmark marker and its low-passed self against the cutoff, for the axis "
                "that set its cutoff (log scale). Dotted: the straight line fitted to the upper half of the range "
                "(noise only); dot: the chosen cutoff, where the curve meets that line's intercept. Look for curves "
                "that flatten onto their line: a curve still falling at the top of the range means signal there "
                "and a cutoff set by the search range."))
            for ax, trial in zip(axes, pair):
                if not residual_axes(ax, trial, labels):
                    ax.set_axis_off()
                    ax.text(0.5, 0.5, f"{trial.name}: residual curves not available\n(markers stage output "
                            "without markers_residuals.csv)", ha="center", va="center", transform=ax.transAxes)
            for ax in axes[len(pair):]:
                ax.set_axis_off()
    doc.heading("Force plates: baseline and noise")
    rows = force_rows(subject)
    if rows:
        doc.table(["trial", "role", "rate (Hz)", "plates", "baseline window (s)", "vertical offset removed (N)",
                   "noise SD in window (N)", "contact threshold (N)", "touchdown (s)"], rows,
                  note="Offset: the mean summed vertical force over the unloaded window, subtracted from the record. "
                       "Noise: the standard deviation of the summed vertical force in that window after removal.")
        for text in rate_notices(subject):
            doc.notice(text, label="Rate-limited")
    else:
        absent.append("force-plate baseline and noise: no force recordings")
        doc.notice("no trial has force-plate recordings.")
    doc.heading("Body-weight check")
    if subject.body_mass is None:
        absent.append("body-weight check: body_mass.json absent")
        doc.notice("the body-mass stage has not run for this subject.")
    else:
        tolerance = run.config.get("forces", {}).get("body_mass_tolerance_fraction", 0.05)
        text, flagged = body_weight_text(subject.body_mass, tolerance_fraction=tolerance)
        (doc.notice(text, label="Flagged") if flagged else doc.paragraph(text))
        estimates = subject.body_mass.get("estimates", [])
        if estimates:
            doc.table(["trial", "method", "mass (kg)"],
                      [(e.get("trial"), e.get("method"), fmt.num(e.get("mass_kg"), 2)) for e in estimates],
                      note=(f"Spread between trials: {fmt.num(100 * subject.body_mass['relative_spread_between_trials'], 1)} %"
                            " of the force-plate mass." if fmt.ok(subject.body_mass.get("relative_spread_between_trials"))
                            else None))
    return absent
