"""The plausibility gates' two tiers, each bound tested on both sides: a value that
cannot be physical stops with one line naming the field and the expectation; an
unusual but physical one is returned as a warning text, never refused."""
from __future__ import annotations

import numpy as np
import pytest

from pipeline import plausibility
from pipeline.errors import InputError

LOW, HIGH = plausibility.LANDING_PEAK_RANGE_BW
UNUSUAL = plausibility.LANDING_PEAK_UNUSUAL_BW


@pytest.mark.parametrize("peak_bw", [LOW, 0.5, HIGH * 1.001, 250.0, float("nan"), float("inf")])
def test_an_impossible_landing_peak_stops_with_one_line(peak_bw):
    with pytest.raises(InputError) as error:
        plausibility.check_landing_peak(peak_bw, field="peak vertical force of DJ1")
    message = str(error.value)
    assert "peak vertical force of DJ1: expected a peak vertical force of 1-100 body weights" in message
    assert "\n" not in message


@pytest.mark.parametrize("peak_bw", [LOW * 1.001, 4.08, 4.33, UNUSUAL])
def test_a_usual_landing_peak_passes_silently(peak_bw):
    assert plausibility.check_landing_peak(peak_bw, field="peak") is None


@pytest.mark.parametrize("peak_bw", [UNUSUAL * 1.001, 21.4, 40.5, HIGH])
def test_an_unusual_landing_peak_is_a_warning_not_a_refusal(peak_bw):
    # 21.4 BW: a held-out heel-first landing with heel-pad bottoming; 40.5 BW: the seed's rigid model
    text = plausibility.check_landing_peak(peak_bw, field="peak")
    assert text is not None and "above the 12 BW" in text and "kept" in text


def test_the_bounds_are_ordered_as_physics_requires():
    # a landing must remove downward momentum: the peak exceeds 1 BW; the warning tier sits inside the stop tier
    assert LOW == 1.0 and LOW < UNUSUAL < HIGH


def _plates(vertical_n, rate_hz=1000.0, up=2):
    from pipeline.recording import ForcePlate, ForcePlates

    n = len(vertical_n)
    force = np.zeros((n, 3))
    force[:, up] = vertical_n
    plate = ForcePlate(name="P1", force_n=force, moment_nm=np.zeros((n, 3)), cop_m=np.zeros((n, 3)),
                       free_moment_nm=np.zeros(n))
    return ForcePlates(time_s=np.arange(n) / rate_hz, plates=(plate,), vertical_axis=up)


def _landing(n=1000, peak_n=3000.0, at=400, rise=20):
    """A smooth impact peak on 700 N of standing, zero before ``at`` (1 kHz samples)."""
    t = np.arange(n, dtype=float)
    return np.where(t >= at, peak_n * np.exp(-0.5 * ((t - at - rise) / (rise / 2.0)) ** 2) + 700.0, 0.0)


def test_a_flat_top_of_5_ms_stops_and_4_ms_passes():
    force = _landing()
    top = int(np.argmax(force))
    held_5 = force.copy()
    held_5[top:top + 6] = force[top]          # 6 equal samples at 1 kHz: held for 5 ms
    with pytest.raises(InputError, match="P1 fz: expected a force that never holds its extreme value for 5 ms"):
        plausibility.check_saturation(_plates(held_5), min_load_n=50.0)
    held_4 = force.copy()
    held_4[top:top + 4] = force[top]          # held for 3 ms
    plausibility.check_saturation(_plates(held_4), min_load_n=50.0)


def test_a_landing_rise_of_150_ms_passes_and_a_slower_one_stops():
    rate = 1000.0
    time_s = np.arange(1000) / rate
    for rise_ms, stops in ((150, False), (151, True)):
        vertical = np.zeros(1000)
        vertical[100:] = np.minimum(1.0, (np.arange(900)) / (2 * rise_ms)) * 2000.0
        peak = int(np.argmax(vertical))
        if stops:
            with pytest.raises(InputError, match="vertical force: expected a landing's rise"):
                plausibility.check_landing_rise(vertical, time_s, touchdown_index=100, peak_index=peak)
        else:
            assert plausibility.check_landing_rise(vertical, time_s, touchdown_index=100, peak_index=peak) \
                == pytest.approx(rise_ms / 1e3)


@pytest.mark.parametrize("offset_s, outcome", [
    (None, "pass"), (0.0, "pass"), (0.020, "pass"), (-0.020, "pass"),
    (0.021, "warn"), (-0.050, "warn"), (0.050, "warn"), (0.051, "stop"), (-0.1, "stop")])
def test_marker_force_sync_bounds_on_both_sides(offset_s, outcome):
    if outcome == "stop":
        with pytest.raises(InputError, match="touchdown: expected the foot reaching the ground within 50 ms"):
            plausibility.check_marker_force_sync(offset_s, field="touchdown")
        return
    text = plausibility.check_marker_force_sync(offset_s, field="touchdown")
    assert (text is None) == (outcome == "pass")


def test_foot_arrival_is_found_from_a_falling_foot():
    # a foot falling at 3 m/s reaches its resting height 0.0 m at 1.000 s; touchdown on the plate at 0.990 s
    t = np.arange(0.0, 2.0, 0.01)
    height = np.where(t < 1.0, 3.0 * (1.0 - t), 0.0)
    offset = plausibility.foot_arrival_offset_s(height, t, touchdown_s=0.990, contact_end_s=2.0)
    # the foot passes 2 cm (the arrival height) 6.7 ms before it rests: 1.0 - 0.02 / 3 - 0.990
    assert offset == pytest.approx(1.0 - 0.02 / 3.0 - 0.990, abs=1e-9)


@pytest.mark.parametrize("ankle_x, stops", [(0.05, False), (0.125, False), (0.126, True), (0.20, True)])
def test_the_ankle_over_the_front_half_of_the_foot_stops(ankle_x, stops):
    heel, toe = np.zeros(5), np.full(5, 0.25)          # a 25 cm foot; the ankle's fraction is ankle_x / 0.25
    if stops:
        with pytest.raises(InputError, match="landmarks.toe and landmarks.heel: expected the ankle over the rear half"):
            plausibility.check_foot_labels(heel, toe, np.full(5, ankle_x))
    else:
        assert plausibility.check_foot_labels(heel, toe, np.full(5, ankle_x)) == pytest.approx(ankle_x / 0.25)


@pytest.mark.parametrize("impulse, stops", [
    ((-1.2, 0.0), False), ((-0.7, 0.0), False), ((-1.2 + 0.6, 0.0), False),   # within 0.6 m/s (half of 1.2)
    ((-0.59, 0.0), True), ((0.0, -1.2), True), ((1.2, 0.0), True)])
def test_horizontal_impulse_against_the_hip_bounds_on_both_sides(impulse, stops):
    change = (-1.2, 0.0)        # the hip's horizontal velocity change [m/s]
    if stops:
        with pytest.raises(InputError, match="horizontal force: expected a horizontal impulse per kg"):
            plausibility.check_horizontal_impulse(impulse, change, field="horizontal force", axes="x, z")
    else:
        plausibility.check_horizontal_impulse(impulse, change, field="horizontal force", axes="x, z")


def test_a_landing_without_horizontal_travel_allows_half_a_metre_per_second():
    plausibility.check_horizontal_impulse((0.5, 0.0), (0.0, 0.0), field="f", axes="x, z")
    with pytest.raises(InputError):
        plausibility.check_horizontal_impulse((0.51, 0.0), (0.0, 0.0), field="f", axes="x, z")


@pytest.mark.parametrize("peak_n, outcome", [(19_999.0, "pass"), (20_001.0, "warn"), (50_000.0, "warn"),
                                            (50_001.0, "stop")])
def test_a_plate_sample_bound_on_both_sides_of_each_tier(peak_n, outcome):
    force = _landing(peak_n=peak_n - 700.0)
    if outcome == "stop":
        with pytest.raises(InputError, match="P1 fz: expected forces within \\+-50000 N"):
            plausibility.check_plate_samples(_plates(force))
        return
    text = plausibility.check_plate_samples(_plates(force))
    assert (text is None) == (outcome == "pass")
    if text:
        assert "beyond the 20000 N range of common plates: kept" in text


@pytest.mark.parametrize("jump_n, stops", [(4_900.0, False), (5_100.0, True)])
def test_a_one_sample_spike_bound_on_both_sides(jump_n, stops):
    # at 1 kHz the bound is 5 MN/s x 1 ms = 5 kN away from both neighbours
    force = _landing()
    force[700] += jump_n
    if stops:
        with pytest.raises(InputError, match="P1 fz: expected a force that leaves its neighbouring samples"):
            plausibility.check_plate_samples(_plates(force))
    else:
        plausibility.check_plate_samples(_plates(force))


def test_the_report_carries_each_unusual_landing_peak():
    import pandas as pd
    from pipeline.report.grf import unusual_peak_notes
    text = plausibility.check_landing_peak(21.4, field="peak")
    # landings.csv as read back: an empty cell is NaN
    table = pd.DataFrame({"trial": ["DJ1", "DJ2"], "warnings": [text, float("nan")]})
    assert unusual_peak_notes(table) == [f"DJ1: {text}"]
    assert unusual_peak_notes(pd.DataFrame({"trial": ["DJ1"]})) == [] and unusual_peak_notes(None) == []
