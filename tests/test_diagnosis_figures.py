"""The before/after figure's residual panel carries what the locate step found, truth known:
a residual whose mean steps at 50 ms and 150 ms (0-200 ms at the plate rate) has its two change
points drawn where they are, its segment means drawn at the step heights, and the locate
windows shaded and named."""
from __future__ import annotations

import numpy as np
import pytest
from matplotlib.collections import PolyCollection

from pipeline.diagnosis.figures import before_after_figure
from pipeline.diagnosis.locate import WINDOWS_S, locate

RATE_HZ = 1200.0
TIME = np.arange(0, int(0.2 * RATE_HZ) + 1) / RATE_HZ
WEIGHT_N = 700.0
STEPS_S, LEVELS_BW = (0.050, 0.150), (0.0, 0.3, -0.2)


def _case():
    rng = np.random.default_rng(4)
    mean = np.select([TIME < STEPS_S[0], TIME < STEPS_S[1]], LEVELS_BW[:2], LEVELS_BW[2])
    residual_bw = mean + rng.normal(0.0, 0.02, TIME.size)
    location = locate(TIME, residual_bw, noise_sd=0.02, scale=2.0)
    grf = 2.0 * WEIGHT_N * np.exp(-((TIME - 0.03) / 0.02) ** 2)
    before = {"series": {"drop02": {"time_s": TIME.tolist(), "residual_n": (residual_bw * WEIGHT_N).tolist()}}}
    return before, {"drop02": (TIME, grf)}, {"drop02": location}


def _residual_axes(figure):
    return figure.axes[1]          # one trial: top (GRF), bottom (residuals)


def test_change_points_and_segment_means_are_drawn_where_the_residual_steps():
    before, recorded, locations = _case()
    figure = before_after_figure(before, None, recorded, body_weight_n=WEIGHT_N, label="", verdict="unexplained",
                                 locations=locations)
    axes = _residual_axes(figure)
    drawn = sorted(line.get_xdata()[0] for line in axes.lines if line.get_linestyle() == ":")
    assert drawn == pytest.approx([1000 * s for s in STEPS_S], abs=1000 * 2 / RATE_HZ)   # within 2 samples
    stairs = [p for p in axes.patches if type(p).__name__ == "StepPatch"]
    assert len(stairs) == 1
    values, edges = stairs[0].get_data()[:2]
    assert values == pytest.approx(LEVELS_BW, abs=0.01)
    assert edges[0] == pytest.approx(0.0) and edges[-1] == pytest.approx(200.0, abs=1.0)
    names = {text.get_text() for text in axes.texts}
    assert names == {f"{name} ms" for name in WINDOWS_S}
    shaded = [c for c in axes.collections if isinstance(c, PolyCollection)] + \
        [p for p in axes.patches if type(p).__name__ in ("Polygon", "Rectangle")]
    assert len(shaded) == len(WINDOWS_S)


def test_without_locations_the_panel_has_no_change_points():
    before, recorded, _ = _case()
    figure = before_after_figure(before, None, recorded, body_weight_n=WEIGHT_N, label="", verdict="unexplained")
    axes = _residual_axes(figure)
    assert not [line for line in axes.lines if line.get_linestyle() == ":"] and not axes.texts


def test_many_change_points_become_ticks_on_the_bottom_edge():
    """A smooth residual gives a staircase of change points (30 on a real drop jump): drawn
    across the panel they would hide the residual, so each is a short tick at the bottom."""
    before, recorded, locations = _case()
    points = [0.01 * k for k in range(1, 13)]
    location = {**locations["drop02"], "change_points_s": points}
    figure = before_after_figure(before, None, recorded, body_weight_n=WEIGHT_N, label="", verdict="unexplained",
                                 locations={"drop02": location})
    at = {1000.0 * p for p in points}
    ticks = [line for line in _residual_axes(figure).lines if line.get_xdata()[0] in at]
    assert sorted(line.get_xdata()[0] for line in ticks) == pytest.approx([1000 * p for p in points])
    assert all(line.get_ydata()[0] == 0 and line.get_ydata()[1] < 0.1 for line in ticks)
