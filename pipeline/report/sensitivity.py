"""Section 8, sensitivity and uncertainty: a tornado chart of the one-at-a-time
±20 % changes, the Morris mu*-sigma plane (how much each item matters, and how
much of it through interactions or nonlinearity), each fitted parameter with its
uncertainty, the correlations between fitted parameters and the pairs that trade
off, what the data cannot pin down."""
from __future__ import annotations

import numpy as np

from pipeline.report import fmt
from pipeline.report.data import SubjectData
from pipeline.report.layout import TEXT_WIDTH_IN

TITLE = "Sensitivity and uncertainty"
TORNADO_ROWS = 12
MORRIS_LABELS = 6          # items named on the mu*-sigma plane: the largest mu*
# sigma / mu* guide lines (Garcia Sanchez et al. 2014, Energy and Buildings 68: below 0.1 almost
# linear, 0.1-0.5 monotonic, 0.5-1 almost monotonic, above 1 non-linear or interacting)
MORRIS_RATIOS = (0.1, 0.5, 1.0)
NAME_HEADROOM = 1.9        # the sigma axis runs to this times the largest sigma, room for the names


def tornado_axes(axes, sensitivity, *, prefix: str, label: str) -> None:
    minus, plus = f"{prefix}_change_percent_minus20", f"{prefix}_change_percent_plus20"
    table = sensitivity.assign(_size=np.maximum(sensitivity[minus].abs(), sensitivity[plus].abs()))
    table = table.sort_values(["_size", "address"], ascending=[False, True]).head(TORNADO_ROWS).iloc[::-1]
    y = np.arange(len(table))
    axes.barh(y, table[minus], color="C0")
    axes.barh(y, table[plus], color="C4")
    names = [f"{a}{' (a priori)' if k == 'a_priori' else ''}" for a, k in zip(table["address"], table["kind"])]
    axes.set_yticks(y, names, fontsize=5.5)
    axes.axvline(0.0, color="0.3", lw=0.6)
    axes.set_xlabel(label)
    axes.grid(axis="y", alpha=0)


def morris_axes(axes, sensitivity, *, output: str, label: str) -> list:
    """The Morris plane of one output: sigma against mu* per item [% of the unperturbed output],
    the sigma / mu* guide lines, the MORRIS_LABELS largest mu* named. Returns the named items."""
    mu, sigma = f"morris_mu_star_{output}", f"morris_sigma_{output}"
    table = sensitivity[np.isfinite(sensitivity[mu]) & np.isfinite(sensitivity[sigma])]
    fitted = table["kind"] != "a_priori"
    axes.scatter(table[mu][fitted], table[sigma][fitted], s=14, color="C0", label="fitted", zorder=3)
    axes.scatter(table[mu][~fitted], table[sigma][~fitted], s=14, facecolor="none", edgecolor="C1",
                 label="a priori", zorder=3)
    right = max(float(table[mu].max()), 1e-12) * 1.08 if len(table) else 1.0
    # headroom above the highest sigma for the column of names
    top = max(float(table[sigma].max()), 1e-12) * NAME_HEADROOM if len(table) else 1.0
    for ratio, style in zip(MORRIS_RATIOS, (":", "-.", "--")):
        axes.plot([0.0, right], [0.0, ratio * right], color="0.55", lw=0.6, ls=style, label=f"σ/μ* = {ratio:g}")
    named = table.sort_values([mu, "address"], ascending=[False, True]).head(MORRIS_LABELS)
    # each named point carries its rank by mu*; the names stand in a column in the headroom, so
    # that points close to one another keep legible names
    for k, row in enumerate(named.itertuples(index=False), start=1):
        axes.annotate(str(k), (getattr(row, mu), getattr(row, sigma)), xytext=(2, 2), textcoords="offset points",
                      fontsize=6.0, fontweight="bold", color="0.15")
        axes.text(0.97, 0.96 - 0.065 * (k - 1), f"{k}  {row.address}", transform=axes.transAxes, ha="right",
                  va="top", fontsize=5.5, color="0.2")
    axes.set_xlim(0.0, right)
    axes.set_ylim(0.0, top)
    axes.set_xlabel(f"Morris μ*, {label} (%)")
    axes.set_ylabel(f"Morris σ, {label} (%)")
    return list(named["address"])


def parameter_rows(parameters) -> list:
    rows = []
    for p in parameters.itertuples(index=False):
        at_bound = bool(getattr(p, "at_bound", False))
        rows.append((p.address, p.unit, p.stage, fmt.sig(p.start, 3), fmt.sig(p.fitted, 3) + (" (at bound)" if at_bound
                                                                                               else ""),
                     f"{fmt.sig(p.lower, 3)} to {fmt.sig(p.upper, 3)}", fmt.sig(p.sd, 2),
                     fmt.num(100 * p.relative_sd, 1), fmt.yes_no(bool(p.identifiable))))
    return rows


def correlation_axes(axes, correlation: dict) -> None:
    names = list(correlation)
    matrix = np.array([[correlation[a].get(b, np.nan) for b in names] for a in names], dtype=float)
    image = axes.imshow(matrix, vmin=-1, vmax=1, cmap="RdBu_r")
    axes.set_xticks(range(len(names)), names, rotation=90, fontsize=5)
    axes.set_yticks(range(len(names)), names, fontsize=5)
    axes.grid(False)
    bar = axes.figure.colorbar(image, ax=axes, fraction=0.04, pad=0.02)
    bar.set_label("correlation r (-)")


def sensitivity_notes(document: dict) -> list:
    """Readable lines from sensitivity.json: the method, the late-peak finding (in the fit
    stage's own generated words) and the ranking changes between the two methods."""
    lines = []
    if document.get("method"):
        lines.append(f"Method: {document['method']}.")
    morris = document.get("morris")
    if isinstance(morris, dict) and morris:
        lines.append("Morris: " + ", ".join(f"{k} {v}" for k, v in sorted(morris.items())) + ".")
    late = document.get("late_peak", document.get("late_peak_finding"))
    if isinstance(late, dict):
        text = late.get("finding", "")
        if late.get("agrees_with_seed") is not None:
            text += (" This agrees with the seed (the trunk soft tissue alone drives the late peak)."
                     if late["agrees_with_seed"] else " This does not agree with the seed's finding that the trunk "
                     "soft tissue alone drives the late peak.")
        if fmt.ok(late.get("trunk_share_of_late_effect")):
            text += f" Trunk share of the late effect: {fmt.num(100 * late['trunk_share_of_late_effect'], 0)} %."
        lines.append(f"Late peak (near 80 ms): {text.strip()}")
    elif isinstance(late, str):
        lines.append(f"Late peak (near 80 ms): {late}")
    changes = document.get("ranking_changes") or []
    if changes:
        described = [f"{c.get('address')} {c.get('rank_oat')} -> {c.get('rank_morris')}" if isinstance(c, dict)
                     else str(c) for c in changes]
        lines.append("Ranking changes, one-at-a-time -> Morris: " + "; ".join(described) + ".")
    return lines


def add(doc, subject: SubjectData, run) -> list:
    doc.section(8, TITLE)
    fit = subject.fit
    if fit is None or (fit.sensitivity is None and fit.parameter_table is None):
        doc.notice("the fit stage has not run for this subject (fit/sensitivity.csv, fit/parameters.csv and "
                   "fit/uncertainty.json absent): no sensitivities, uncertainties or trade-offs to show.")
        return ["sensitivity and uncertainty: the fit stage has not run"]
    absent = []
    if fit.sensitivity is not None:
        axes = doc.figure(4.2, ncols=2, left_in=1.75, wspace_in=1.85, caption=(
            "Tornado charts: change in the peak vertical GRF (left) and in the GRF near 80 ms (right) when one "
            f"parameter at a time is lowered (blue) or raised (orange) by 20 %; the {TORNADO_ROWS} largest. Look for the "
            "few parameters that matter and whether the late (80 ms) force is driven by the trunk soft tissue alone, "
            "as the seed found."))
        tornado_axes(axes[0], fit.sensitivity, prefix="peak_grf", label="Change in peak GRF (%)")
        tornado_axes(axes[1], fit.sensitivity, prefix="grf_80ms", label="Change in GRF near 80 ms (%)")
        for ax, title in zip(axes, ("Peak vertical GRF", "Vertical GRF near 80 ms")):
            ax.set_title(f"{title}: blue -20 %, orange +20 %")
        if {"morris_sigma_peak", "morris_sigma_80ms"} <= set(fit.sensitivity.columns):
            axes = doc.figure(3.6, ncols=2, wspace_in=0.8, caption=(
                "Morris plane of the peak vertical GRF (left) and the GRF near 80 ms (right): each item's mean "
                "absolute elementary effect mu* against the standard deviation sigma of its elementary effects, both "
                f"in % of the unperturbed output, over the same ±20 % ranges; the {MORRIS_LABELS} largest mu* are "
                "numbered by mu* and named top right. Items far right matter most; items high above the sigma/mu* = 1 line act through "
                "interactions with other items or non-linearly, which one-at-a-time changes cannot show. Filled: "
                "fitted; open: set a priori; grey lines: constant sigma/mu*."))
            morris_axes(axes[0], fit.sensitivity, output="peak", label="peak GRF")
            morris_axes(axes[1], fit.sensitivity, output="80ms", label="GRF near 80 ms")
            for panel in axes:
                panel.legend(loc="upper left", fontsize=5.5)
        else:
            absent.append("Morris sigma (fit/sensitivity.csv written before sigma was kept)")
            doc.notice("fit/sensitivity.csv has no Morris sigma columns (written by an older fit stage): no "
                       "mu*-sigma plane. Rerun the fit stage to get it.")
        lines = sensitivity_notes(fit.sensitivity_notes or {})
        if lines:
            doc.bullets(lines, size_pt=7.5)
        table = fit.sensitivity.sort_values(["rank_oat", "address"]).head(15)
        doc.table(["parameter", "kind", "peak GRF -20 % (%)", "peak GRF +20 % (%)", "80 ms -20 % (%)",
                   "80 ms +20 % (%)", "Morris mu* peak (%)", "Morris mu* 80 ms (%)", "rank one-at-a-time",
                   "rank Morris"],
                  [(r.address, r.kind, fmt.num(r.peak_grf_change_percent_minus20, 1),
                    fmt.num(r.peak_grf_change_percent_plus20, 1), fmt.num(r.grf_80ms_change_percent_minus20, 1),
                    fmt.num(r.grf_80ms_change_percent_plus20, 1), fmt.sig(r.morris_mu_star_peak, 3),
                    fmt.sig(r.morris_mu_star_80ms, 3), str(r.rank_oat), str(r.rank_morris))
                   for r in table.itertuples(index=False)], size_pt=6.3,
                  title="Sensitivity ranking (15 highest one-at-a-time)",
                  note="Changes in % of the unperturbed value. Morris mu*: mean absolute elementary effect, in the "
                       "same unit as the changes; sigma, the spread of the elementary effects, is in the Morris "
                       "plane above and in fit/sensitivity.csv.")
    else:
        absent.append("sensitivity (fit/sensitivity.csv)")
        doc.notice("the fit stage wrote no sensitivity table (fit/sensitivity.csv absent).")
    if fit.parameter_table is not None:
        doc.table(["fitted parameter", "unit", "stage", "start", "fitted", "bounds", "SD", "relative SD (%)",
                   "identifiable"], parameter_rows(fit.parameter_table), size_pt=6.3,
                  title="Fitted parameters with their uncertainty",
                  note="Start, fitted, bounds and SD in the unit given.")
    uncertainty = fit.uncertainty
    if uncertainty is None:
        absent.append("uncertainty and trade-offs (fit/uncertainty.json)")
        doc.notice("the fit stage wrote no uncertainty analysis (fit/uncertainty.json absent).")
        return absent
    doc.paragraph("Uncertainty method: " + str(uncertainty.get("method", "not stated")) +
                  (f"; {uncertainty['replicates']} replicates." if uncertainty.get("replicates") else "."))
    threshold = uncertainty.get("threshold_r")
    pairs = uncertainty.get("tradeoff_pairs") or []
    if pairs:
        doc.table(["parameter a", "parameter b", "correlation r (-)"],
                  [(a, b, fmt.num(r, 2)) for a, b, r in pairs], size_pt=6.5,
                  title=f"Pairs that trade off (|r| above {fmt.num(threshold, 2)})",
                  note="A pair that trades off can move together along a valley of equal fit: the data fix their "
                       "combination, not each one (Pain & Challis 2004 warn of such compensating errors).")
    else:
        doc.paragraph(f"No pair of fitted parameters correlates beyond |r| = {fmt.num(threshold, 2)}.")
    hidden = uncertainty.get("not_identifiable") or []
    if uncertainty.get("criteria"):
        doc.paragraph(f"Criteria: {uncertainty['criteria']}")
    if uncertainty.get("at_bound"):
        doc.paragraph("Fitted to a bound (the data push past the allowed range): "
                      + ", ".join(map(str, uncertainty["at_bound"])) + ".")
    if hidden:
        doc.heading("What the data cannot pin down")
        doc.bullets([" ".join(str(v) for v in entry) if isinstance(entry, (list, tuple)) else
                     (f"{entry.get('address')}: {entry.get('reason')}" if isinstance(entry, dict) else str(entry))
                     for entry in hidden], size_pt=7.5)
    correlation = uncertainty.get("correlation") or {}
    if len(correlation) >= 2:
        side = min(5.5, 1.6 + 0.22 * len(correlation))
        axes, = doc.figure(side + 1.8, left_in=1.6, bottom_in=1.55, right_in=max(0.3, TEXT_WIDTH_IN - 1.6 - side), caption=(
            "Correlations between the fitted parameters' estimates (red positive, blue negative). Look for dark "
            "off-diagonal cells: those pairs trade off."))
        correlation_axes(axes, correlation)
    return absent

