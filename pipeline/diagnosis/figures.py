"""Before/after figures for the report's "What is missing" section: per
held-out trial (the fitted one, said so, when none is held out), the recorded
vertical GRF against the base model and the base plus the finding (top), and
both residuals (bottom), in body weights.
The residual panel carries what the locate step found on the base residual:
the analysis windows (shaded, named), the change points of its mean (dotted
lines, or ticks on the bottom edge when there are many) and the segment means
between them (a step line)."""
from __future__ import annotations

import numpy as np

from pipeline.diagnosis.locate import WINDOWS_S

MANY_CHANGE_POINTS = 8              # more than this: drawn as ticks on the bottom edge, not lines across
WINDOW_SHADES = ("0.93", "1.0")     # alternate windows shaded, so each one's extent reads at a glance


def draw_location(axes, location: dict, /, *, span_ms) -> None:
    """The windows, change points and segment means of one locate() record on ``axes``
    (time in ms, residual in BW as the record carries it)."""
    transform = axes.get_xaxis_transform()
    for k, (name, (start, end)) in enumerate(WINDOWS_S.items()):
        a, b = 1000.0 * start, min(1000.0 * end, span_ms[1])
        if a >= span_ms[1]:
            continue
        axes.axvspan(a, b, color=WINDOW_SHADES[k % 2], zorder=0, lw=0)
        # names staggered in height: the first windows are narrow (15 and 25 ms)
        axes.text(0.5 * (a + b), 0.98 - 0.07 * (k % 2), f"{name} ms", transform=transform, ha="center", va="top",
                  fontsize=7, color="0.35")
    points = location.get("change_points_s") or []
    # a few change points as lines across the panel; many (a smooth residual drifts through a staircase
    # of them) as ticks along the bottom edge, which the segment means' steps already make readable
    height = 1.0 if len(points) <= MANY_CHANGE_POINTS else 0.04
    for k, point in enumerate(points):
        axes.axvline(1000.0 * point, ymax=height, color="0.25", ls=":" if height == 1.0 else "-", lw=0.9,
                     label="change point of the mean" if k == 0 else None)
    segments = location.get("segments") or []
    if segments:
        edges = [1000.0 * s["start_s"] for s in segments] + [1000.0 * segments[-1]["end_s"]]
        means = [s["mean"] for s in segments]
        axes.stairs(means, edges, color="tab:green", lw=1.6, baseline=None, zorder=4, label="segment mean (base)")


def before_after_figure(diagnosis_before: dict, diagnosis_after: dict | None, recorded: dict, /, *,
                        body_weight_n: float, label: str, verdict: str, locations: dict | None = None,
                        role: str = "held out"):
    """A matplotlib Figure. ``diagnosis_before`` / ``_after``: {"series": {trial: {time_s,
    residual_n}}} (the held-out residuals, recorded minus model [N]); ``recorded``: trial ->
    (time_s, grf_n) as recorded; ``label``: the finding's extension name (or the verdict);
    ``locations``: the ranking's locate() record per trial (windows, change points, segments of
    the base residual in BW), drawn on the residual panel where given; ``role``: what the trials
    are, in each panel's title ("fitted, in sample" when no landing was held out)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    trials = list(diagnosis_before["series"])
    figure, axes = plt.subplots(2, len(trials), figsize=(5.2 * len(trials), 6.4), sharex=True, squeeze=False)
    for k, trial in enumerate(trials):
        top, bottom = axes[0][k], axes[1][k]
        before = diagnosis_before["series"][trial]
        t = 1000.0 * np.asarray(before["time_s"])
        time_rec, grf_rec = recorded[trial]
        grf = np.interp(before["time_s"], time_rec, grf_rec)
        r0 = np.asarray(before["residual_n"])
        top.plot(t, grf / body_weight_n, color="black", lw=1.6, label="recorded")
        top.plot(t, (grf - r0) / body_weight_n, color="tab:blue", lw=1.1, label="base model")
        location = (locations or {}).get(trial)
        if location is not None:
            draw_location(bottom, location, span_ms=(float(t[0]), float(t[-1])))
        bottom.plot(t, r0 / body_weight_n, color="tab:blue", lw=1.1, label="base model")
        if diagnosis_after is not None:
            r1 = np.asarray(diagnosis_after["series"][trial]["residual_n"])
            top.plot(t, (grf - r1) / body_weight_n, color="tab:red", lw=1.1, ls="--", label=f"base + {label}")
            bottom.plot(t, r1 / body_weight_n, color="tab:red", lw=1.1, ls="--", label=f"base + {label}")
        bottom.axhline(0.0, color="grey", lw=0.6)
        top.set_title(f"{trial} ({role})")
        top.set_ylabel("vertical GRF [BW]")
        bottom.set_ylabel("recorded - model [BW]")
        bottom.set_xlabel("time after touchdown [ms]")
        bottom.set_xlim(float(t[0]), float(t[-1]))
        top.legend(fontsize=8)
        bottom.legend(fontsize=7, loc="upper center", bbox_to_anchor=(0.5, -0.2), ncol=2)   # below: the panel is full
    figure.suptitle(f"Diagnosis: {verdict}" + (f" ({label})" if diagnosis_after is not None else ""))
    figure.tight_layout()
    return figure
