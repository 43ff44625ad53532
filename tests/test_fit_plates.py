"""Each foot against its own plate: a two-footed model's feet add up to its summed GRF, the
per-plate residual vanishes on the model's own feet and not on the feet swapped, the plates are
paired with the feet by who lands first, and forces.csv carries each loaded plate's force."""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from model import parse_parameters, simulate
from model.files import read_parameter_file
from model.library import ENTRIES
from pipeline.fit.problem import Objective, TrialData
from pipeline.fit.residuals import fit_columns, plate_residuals, trial_residuals
from pipeline.fit.stage import first_foot_first, landing_trial

REPO = Path(__file__).resolve().parents[1]
SEED = REPO / "model" / "params" / "pain_challis_2006.yaml"
WINDOWS = ((0.0, 0.05, 2.0), (0.05, 0.1, 1.0))


@pytest.fixture(scope="module")
def two_footed():
    base = read_parameter_file(SEED)
    params = parse_parameters(ENTRIES["two_feet"].apply(base.to_mapping(), heel_gap_m=0.004,
                                                        forefoot_gap_fraction=0.5, first_foot_share=0.6))
    result = simulate(params, duration_s=0.11, output_rate_hz=4800.0)
    return base, params, fit_columns(result)


def _trial(columns, plates, *, rate_hz=1200.0):
    time_s = np.arange(0.0, 0.1 + 1e-9, 1.0 / rate_hz)
    summed = np.interp(time_s, columns["time_from_touchdown_s"], columns["grf_y_n"])
    return TrialData("drop", {}, time_s, summed, sample_interval_s=1.0 / rate_hz,
                     plate_grf_y_n={name: np.interp(time_s, columns["time_from_touchdown_s"], force)
                                    for name, force in plates.items()})


def test_the_two_feet_add_up_to_the_summed_ground_force(two_footed):
    """Newton's third law at the contacts: the feet's forces are the contact sum's parts, sample by
    sample; the second foot, 4 mm higher at the heel and 2 mm at the forefoot, carries nothing at
    first, and the first foot carries its share (0.6) of the lumped law until then."""
    base, _, columns = two_footed
    first, second = columns["foot_grf_y_n"]
    assert np.allclose(first + second, columns["grf_y_n"], rtol=1e-12, atol=1e-9)
    time = columns["time_from_touchdown_s"]
    early = (time > 0) & (time < 1e-3)            # about 1 m/s: 2 mm is 2 ms
    assert np.all(second[early] == 0.0) and np.all(first[early] > 0.0)
    assert second.max() > 0.2 * first.max()       # and it lands
    assert "foot_grf_y_n" not in fit_columns(simulate(base, duration_s=0.02, output_rate_hz=4800.0))


def test_the_plate_residual_vanishes_on_the_models_own_feet_only(two_footed):
    base, params, columns = two_footed
    first, second = columns["foot_grf_y_n"]
    trial = _trial(columns, {"R": first, "L": second})
    own = plate_residuals(columns, trial, shift_s=0.0, windows=WINDOWS)
    assert own.size == 2 * trial.time_s.size + 2          # both feet in each window (50 ms is in both)
    assert np.max(np.abs(own)) < 1e-9
    swapped = TrialData("drop", {}, trial.time_s, trial.grf_y_n, sample_interval_s=trial.sample_interval_s,
                        plate_grf_y_n={"L": trial.plate_grf_y_n["L"], "R": trial.plate_grf_y_n["R"]})
    wrong = plate_residuals(columns, swapped, shift_s=0.0, windows=WINDOWS)
    # the feet differ by their share (0.6 / 0.4) and the second foot's later strike: percent of the peak
    assert np.sqrt(np.sum(wrong ** 2)) > 5.0
    # a one-footed model, or a trial with one plate, has no such channel
    lumped = fit_columns(simulate(base, duration_s=0.11, output_rate_hz=4800.0))
    assert plate_residuals(lumped, trial, shift_s=0.0, windows=WINDOWS).size == 0
    one = TrialData("drop", {}, trial.time_s, trial.grf_y_n, sample_interval_s=trial.sample_interval_s)
    assert plate_residuals(columns, one, shift_s=0.0, windows=WINDOWS).size == 0
    # in an objective only when asked for, weighted as asked
    assert trial_residuals(columns, params, trial, shift_s=0.0, objective=Objective(grf_windows=WINDOWS))[
        "plates"].size == 0
    weighted = trial_residuals(columns, params, swapped, shift_s=0.0,
                               objective=Objective(grf_windows=WINDOWS, plate_weight=0.5))["plates"]
    assert np.allclose(weighted, 0.5 * wrong)


def test_the_plates_are_paired_with_the_feet_by_who_lands_first():
    time_s = np.arange(0.0, 0.1, 0.0005)
    ramp = np.clip(time_s, 0.0, None) * 2e4
    later = np.clip(time_s - 0.004, 0.0, None) * 3e4        # lands 4 ms later, then carries more
    assert list(first_foot_first(time_s, {"R": later, "L": ramp})) == ["L", "R"]
    assert list(first_foot_first(time_s, {"L": ramp, "R": later})) == ["L", "R"]
    # within a sample of each other: the one carrying more over the first 20 ms is the first foot
    assert list(first_foot_first(time_s, {"R": ramp, "L": 1.5 * ramp})) == ["L", "R"]
    time_s = np.arange(-0.01, 0.2, 0.0005)
    n = time_s.size
    trial = landing_trial("drop", initial={}, time_s=time_s, grf_n=np.zeros(n), angles_deg={}, angle_time_s=0.04,
                          plate_grf_n={"R": np.zeros(n), "L": np.zeros(n), "3": np.zeros(n)})
    assert trial.plate_grf_y_n == {}                         # three loaded plates: not a foot on each
    with pytest.raises(Exception, match=f"plate R vertical force: expected {n} samples"):
        landing_trial("drop", initial={}, time_s=time_s, grf_n=np.zeros(n), angles_deg={}, angle_time_s=0.04,
                      plate_grf_n={"R": np.zeros(5), "L": np.zeros(n)})


def test_a_foot_keeps_its_side_from_trial_to_trial():
    """The fitted landing's first plate stands for the model's first foot in every trial, even where
    the other plate lands first; trials with other or fewer plates are left as they are."""
    from pipeline.fit.stage import plates_ordered_as

    time_s = np.arange(0.0, 0.1, 0.0005)
    fitted = TrialData("DJ1", {}, time_s, time_s, plate_grf_y_n={"L": time_s, "R": 0.5 * time_s})
    other = TrialData("DJ2", {}, time_s, time_s, plate_grf_y_n={"R": time_s, "L": 0.5 * time_s})
    ordered = plates_ordered_as(other, fitted)
    assert list(ordered.plate_grf_y_n) == ["L", "R"] and ordered.plate_grf_y_n["R"] is other.plate_grf_y_n["R"]
    elsewhere = TrialData("DJ3", {}, time_s, time_s, plate_grf_y_n={"A": time_s, "B": time_s})
    assert plates_ordered_as(elsewhere, fitted) is elsewhere
    one = TrialData("DJ4", {}, time_s, time_s)
    assert plates_ordered_as(one, fitted) is one


def test_the_base_says_each_foot_carries_half(two_footed):
    """The one-footed base's per-plate error is its lumped force halved against each plate: exactly
    zero when the plates carry half each."""
    from pipeline.diagnosis.select import plate_rms_percent

    base, params, columns = two_footed
    lumped = fit_columns(simulate(base, duration_s=0.11, output_rate_hz=4800.0))
    half = 0.5 * lumped["grf_y_n"]
    trial = _trial(lumped, {"R": half, "L": half}, rate_hz=2400.0)
    trial = TrialData("drop", base.to_mapping()["initial"], trial.time_s, trial.grf_y_n,
                      sample_interval_s=trial.sample_interval_s, plate_grf_y_n=trial.plate_grf_y_n)
    errors = plate_rms_percent(base, trial, shift_s=0.0, rate_hz=4800.0, span_s=0.1)
    assert set(errors) == {"R", "L"} and max(errors.values()) < 1e-6
    feet = plate_rms_percent(params, trial, shift_s=0.0, rate_hz=4800.0, span_s=0.1)
    assert min(feet.values()) > 1.0                          # the two-footed model's feet are not halves
    assert plate_rms_percent(base, TrialData("drop", {}, trial.time_s, trial.grf_y_n), shift_s=0.0,
                             rate_hz=4800.0, span_s=0.1) is None


def test_forces_csv_carries_each_loaded_plates_force():
    """Two loaded plates and an empty one: the loaded plates' vertical forces as columns that add to
    the summed vertical force; one loaded plate: none (the summed force is that plate's)."""
    from pipeline.adapters.forces import plate_columns, plate_series
    from pipeline.recording import ForcePlate, ForcePlates

    n = 200
    time_s = np.arange(n) * 0.0005

    def plate(name, vertical):
        force = np.zeros((n, 3))
        force[:, 2] = vertical
        return ForcePlate(name, force, np.zeros((n, 3)), np.full((n, 3), np.nan), np.zeros(n), None)

    right, left = np.linspace(0.0, 900.0, n), np.linspace(0.0, 500.0, n)
    plates = ForcePlates(time_s, (plate("R", right), plate("L", left), plate("3", np.zeros(n))), vertical_axis=2)
    landings = [{"plate": "R"}, {"plate": "L"}]
    columns = plate_columns(plates, landings)
    assert sorted(columns) == ["plate_L_vertical_n", "plate_R_vertical_n"]
    series = plate_series(pd.DataFrame(columns))
    assert np.allclose(series["R"] + series["L"], right + left)
    assert plate_columns(plates, landings[:1]) == {}
    assert plate_series(pd.DataFrame({"plate_R_vertical_n": [np.nan] * 3, "vertical_n": [1.0] * 3})) == {}


def test_the_feet_shares_move_opposed_so_that_the_pad_stays_whole(two_footed):
    """two_feet's refit frees the first foot's share of every pad, the second foot's moving the other
    way (FreeParameter.opposed): at any value the engine tries, each pad's two parts add up to the
    lumped pad's; the extension's first_foot_share reads back what was set, its interval's gradient
    taking the opposed parts along."""
    from model import updated
    from pipeline.diagnosis.candidates import _moved_with, free_parameters, read_back
    from pipeline.fit.engine import _Problem

    _, params, _ = two_footed
    share = next(p for p in free_parameters("two_feet", params) if p.address.endswith("force_share"))
    assert share.address == "heel.force_share" and (share.lower, share.upper) == (0.2, 0.8)
    assert share.tied == ("metatarsal_heads.force_share",)
    assert share.opposed == ("heel_2.force_share", "metatarsal_heads_2.force_share")
    trial = TrialData("drop", {}, np.linspace(0.0, 0.1, 121), np.zeros(121))
    problem = _Problem(params, [share], [trial], Objective(grf_windows=WINDOWS), diff_step=1e-3, threads=1,
                       progress=None)
    for unit in (0.0, 0.3, 1.0):
        values = problem.values([unit])
        for label in ("heel", "metatarsal_heads"):
            assert values[f"{label}.force_share"] + values[f"{label}_2.force_share"] == pytest.approx(1.0)
        moved = updated(params, values=values)
        assert read_back("two_feet", moved)["first_foot_share"] == pytest.approx(share.from_unit(unit))
    assert _moved_with(share, 0.65, params) == pytest.approx({
        "heel.force_share": 0.65, "metatarsal_heads.force_share": 0.65,
        "heel_2.force_share": 0.35, "metatarsal_heads_2.force_share": 0.35})
    with pytest.raises(Exception, match="opposed: expected a linear scale"):
        type(share)("heel.force_share", 0.3, 0.7, scale="log", opposed=("heel_2.force_share",))
