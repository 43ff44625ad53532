"""The per-subject landing figure: vertical GRF in body weights and segment angles."""
from __future__ import annotations

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

SEGMENTS = ("foot", "shank", "thigh", "trunk")


def _continuous_deg(angle_rad, t_ms):
    """Degrees in the convention of landings.csv (kinematics.on_touchdown_branch):
    touchdown value in (-180, 180], continuous from there."""
    from pipeline.kinematics import on_touchdown_branch

    return np.degrees(on_touchdown_branch(angle_rad, np.asarray(t_ms) / 1e3, touchdown_s=0.0))


def draw_grf(axes, curves: dict, /, *, span_ms, styles: dict | None = None, column: str = "vertical_bw"):
    """Vertical GRF [BW] against time from touchdown [ms] on ``axes``, one line per
    entry of ``curves`` (label -> table with time_from_touchdown_s and ``column``);
    ``styles``: label -> line keywords (default: the colour cycle)."""
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    for index, (label, table) in enumerate(curves.items()):
        t_ms = table["time_from_touchdown_s"].to_numpy() * 1e3
        keep = (t_ms >= span_ms[0]) & (t_ms <= span_ms[1])
        style = (styles or {}).get(label, {"color": colours[index % len(colours)]})
        axes.plot(t_ms[keep], table[column].to_numpy()[keep], label=label, **style)
    axes.set_ylabel("Vertical GRF (BW)")


def landing_figure(grf_by_trial: dict, angles_by_trial: dict, /, *, title: str, span_ms=(-50.0, 300.0),
                   after_touchdown_ms=40.0):
    """Figure of GRF [BW] (tables with time_from_touchdown_s, vertical_bw) and segment
    angles [deg] (tables with time_from_touchdown_s, angle_<segment>_rad) per trial."""
    figure, (force_axes, angle_axes) = plt.subplots(2, 1, figsize=(7.5, 7.0), sharex=True)
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    draw_grf(force_axes, grf_by_trial, span_ms=span_ms)
    force_axes.legend(title="trial", fontsize=8)
    styles = dict(zip(SEGMENTS, ("-", "--", "-.", ":")))
    for index, (trial, angles) in enumerate(angles_by_trial.items()):
        t_ms = angles["time_from_touchdown_s"].to_numpy() * 1e3
        keep = (t_ms >= span_ms[0]) & (t_ms <= span_ms[1])
        for segment in SEGMENTS:
            column = f"angle_{segment}_rad"
            if column in angles:
                degrees = _continuous_deg(angles[column].to_numpy()[keep], t_ms[keep])
                angle_axes.plot(t_ms[keep], degrees, styles[segment], color=colours[index % len(colours)],
                                label=f"{trial} {segment}" if index == 0 or len(angles_by_trial) == 1 else None)
    angle_axes.set_ylabel("Segment angle from vertical,\nclockwise + (deg)")
    angle_axes.set_xlabel("Time from touchdown (ms)")
    if angle_axes.get_legend_handles_labels()[0]:
        angle_axes.legend(fontsize=7, ncol=2)
    else:       # landings with forces but no marker kinematics: say so instead of an empty legend
        angle_axes.text(0.5, 0.5, "no marker kinematics for these landings", transform=angle_axes.transAxes,
                        ha="center", va="center", color="0.4")
    for axes in (force_axes, angle_axes):
        axes.axvline(0.0, color="0.5", lw=0.8)
        axes.axvline(after_touchdown_ms, color="0.5", lw=0.8, ls=":")
        axes.grid(alpha=0.3)
    force_axes.set_title(title)
    figure.tight_layout()
    return figure
