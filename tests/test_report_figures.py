"""The report's figures and the PDF outline, each on a case whose truth the test chose:
the bookmarks a viewer lists (read back by pypdf, a second implementation), the
horizontal GRF and COP travel along the subject's forward direction, the joint loads
over time per variant and the Morris mu*-sigma plane. Fast: no workflow run."""
from __future__ import annotations

import io

import matplotlib
import numpy as np
import pandas as pd
import pytest
from pypdf import PdfReader

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from pipeline.adapters.files import write_pdf  # noqa: E402
from pipeline.report.data import JOINTS, VARIANTS  # noqa: E402
from pipeline.report.grf import horizontal_axes, measured_cop_travel_m  # noqa: E402
from pipeline.report.loads import time_series_axes  # noqa: E402
from pipeline.report.outline import add_outline  # noqa: E402
from pipeline.report.sensitivity import MORRIS_LABELS, morris_axes  # noqa: E402


def _pages(n):
    pages = []
    for k in range(n):
        figure = plt.figure(figsize=(3, 2))
        figure.text(0.5, 0.5, f"page {k + 1}")
        pages.append(figure)
    return pages


def test_outline_bookmarks_open_their_pages_and_the_pdf_stays_byte_identical(tmp_path):
    items = [("1. Provenance", 0), ("2. Data quality — ±20 %", 2), ("A. Every model value", 3)]
    written = []
    for name in ("a.pdf", "b.pdf"):
        write_pdf(tmp_path / name, _pages(4), metadata={"Title": "t"}, outline=items)
        written.append((tmp_path / name).read_bytes())
    assert written[0] == written[1]
    reader = PdfReader(io.BytesIO(written[0]), strict=True)
    assert len(reader.pages) == 4
    assert [(item.title, reader.get_destination_page_number(item)) for item in reader.outline] == items
    assert reader.page_mode == "/UseOutlines"
    assert reader.metadata.get("/CreationDate") is None
    assert [page.extract_text().strip() for page in reader.pages] == [f"page {k}" for k in range(1, 5)]


def test_outline_refuses_a_page_the_pdf_does_not_have(tmp_path):
    write_pdf(tmp_path / "a.pdf", _pages(2))
    pdf = (tmp_path / "a.pdf").read_bytes()
    assert add_outline(pdf, []) == pdf
    with pytest.raises(ValueError, match="page 3 of a 2-page PDF"):
        add_outline(pdf, [("3. Late", 2)])


def _landing(forward_lab, up_lab):
    """0-100 ms at 1 kHz: the COP moves 4 cm forward and 3 cm sideways at constant speed,
    the horizontal force is a 0.3 BW braking (backward) pulse; COP undefined before 2 ms."""
    t = np.arange(-0.005, 0.1005, 0.001)
    forward, up = np.asarray(forward_lab, float), np.asarray(up_lab, float)
    side = np.cross(up, forward)
    s = np.clip(t, 0.0, None) / 0.1
    cop = np.array([0.4, 0.2, 0.0]) + np.outer(0.04 * s, forward) + np.outer(0.03 * s, side)
    cop[t < 0.002] = np.nan
    horizontal = -0.3 * np.sin(np.pi * s)
    table = pd.DataFrame({"time_from_touchdown_s": t, "cop_x_m": cop[:, 0], "cop_y_m": cop[:, 1],
                          "cop_z_m": cop[:, 2], "horizontal_bw": horizontal})
    return table, 100.0 * 0.04 * s


def test_cop_travel_is_the_forward_part_of_the_motion_from_its_first_defined_sample():
    forward, up = np.array([0.0, 1.0, 0.0]), np.array([0.0, 0.0, 1.0])
    table, travel_cm = _landing(forward, up)
    travel = measured_cop_travel_m(table, forward)
    defined = table["time_from_touchdown_s"].to_numpy() >= 0.002 - 1e-12
    assert np.isnan(travel[~defined]).all()
    # from its first defined sample (2 ms): the 4 cm forward less what it had moved by then
    assert 100.0 * travel[defined] == pytest.approx(travel_cm[defined] - travel_cm[defined][0], abs=1e-9)


def test_horizontal_panels_draw_measured_and_model_in_bw_and_cm():
    forward, up = np.array([1.0, 0.0, 0.0]), np.array([0.0, 1.0, 0.0])
    table, travel_cm = _landing(forward, up)
    weight = 700.0
    t_model = np.arange(0.0, 0.1005, 0.001)
    model = pd.DataFrame({"time_from_touchdown_s": t_model, "grf_x_n": -0.25 * weight * np.sin(np.pi * t_model / 0.1),
                          "cop_x_m": 0.1 + 0.05 * t_model / 0.1})
    figure, axes = plt.subplots(2, 1, sharex=True)
    said = horizontal_axes(axes, {"land01": table, "land02": table}, {"land01": (model, 0.0)},
                           {"land01": forward, "land02": None}, body_weight_n=weight, styles={})
    assert said == {"signed": ["land01"], "unsigned": ["land02"]}
    force = {line.get_label(): line for line in axes[0].lines}
    assert min(force["land01 model"].get_ydata()) == pytest.approx(-0.25, abs=1e-3)
    assert min(force["land01"].get_ydata()) == pytest.approx(-0.3, abs=1e-3)
    assert "land02 (magnitude: forward unknown)" in force
    cop = {line.get_label(): line for line in axes[1].lines}
    assert set(cop) - {"_child0", "_child1"} >= {"land01", "land01 model"} and "land02" not in cop
    assert np.nanmax(cop["land01 model"].get_ydata()) == pytest.approx(5.0, abs=1e-9)        # 5 cm
    assert np.nanmax(cop["land01"].get_ydata()) == pytest.approx(travel_cm[-1] - travel_cm[7], abs=1e-9)
    assert "(BW)" in axes[0].get_ylabel() and "(cm)" in axes[1].get_ylabel() and "(ms)" in axes[1].get_xlabel()


def test_joint_loads_over_time_one_line_per_variant_on_every_panel():
    t = np.arange(0.0, 0.1005, 0.001)
    simulations = {}
    for k, variant in enumerate(VARIANTS):
        columns = {"time_from_touchdown_s": t}
        for joint in JOINTS:
            columns[f"torque_{joint}_n_m"] = (k + 1) * 100.0 * np.sin(np.pi * t / 0.1)
            columns[f"jrf_{joint}_y_n"] = (k + 1) * 1000.0 * np.sin(np.pi * t / 0.1)
        simulations[variant] = pd.DataFrame(columns)
    figure, axes = plt.subplots(len(JOINTS), 2, sharex=True)
    axes = list(axes.ravel())
    assert time_series_axes(axes, simulations) == len(VARIANTS) * len(JOINTS) * 2
    for panel in axes:
        peaks = sorted(max(line.get_ydata()) for line in panel.lines if not line.get_label().startswith("_"))
        unit = 100.0 if "(N m)" in panel.get_ylabel() else 1000.0
        assert peaks == pytest.approx([unit, 2 * unit, 3 * unit], rel=1e-3)
        assert panel.get_ylabel().endswith("(N m)") or panel.get_ylabel().endswith("(N)")
    assert all("(ms)" in panel.get_xlabel() for panel in axes[-2:])
    # a variant without a simulation is left out, not drawn as zero
    figure, axes = plt.subplots(len(JOINTS), 2)
    assert time_series_axes(list(axes.ravel()), {"wobbling": simulations["wobbling"]}) == len(JOINTS) * 2


def test_morris_plane_places_each_item_at_its_mu_star_and_sigma():
    rows = [{"address": f"item{k}", "kind": "a_priori" if k % 3 == 0 else "fitted",
             "morris_mu_star_peak": 1.0 + k, "morris_sigma_peak": 0.5 * (k % 4)} for k in range(9)]
    rows.append({"address": "failed", "kind": "fitted", "morris_mu_star_peak": np.nan, "morris_sigma_peak": 1.0})
    table = pd.DataFrame(rows)
    figure, axes = plt.subplots()
    named = morris_axes(axes, table, output="peak", label="peak GRF")
    points = np.vstack([c.get_offsets() for c in axes.collections])
    expected = table.dropna()[["morris_mu_star_peak", "morris_sigma_peak"]].to_numpy()
    assert sorted(map(tuple, points)) == sorted(map(tuple, expected))
    assert named == [f"item{k}" for k in range(8, 8 - MORRIS_LABELS, -1)]
    texts = {t.get_text() for t in axes.texts}
    assert texts >= {f"{k}  {name}" for k, name in enumerate(named, start=1)}           # the column of names
    marks = {t.get_text(): t.xy for t in axes.texts if t.get_text().isdigit()}            # the numbered points
    assert marks == {str(k): (1.0 + j, 0.5 * (j % 4)) for k, j in enumerate(range(8, 8 - MORRIS_LABELS, -1), start=1)}
    assert axes.get_xlabel() == "Morris μ*, peak GRF (%)" and axes.get_ylabel() == "Morris σ, peak GRF (%)"
