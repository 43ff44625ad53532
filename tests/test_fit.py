"""The fit stage's engine and staged identification, with truth known.

A round trip: a landing simulated from known parameters (perturbed from the
seed's), sampled like a 1200 Hz plate whose first sample above threshold
falls 0.4 ms after the true contact, with white noise; fitted from the
seed's values by the seed's staged procedure."""
import math
from dataclasses import replace

import numpy as np
import pandas as pd
import pytest

import pipeline.fit.engine as engine
from model import parameter_value, simulate, simulate_batch, updated
from model.files import read_parameter_file
from pipeline.fit.engine import fit
from pipeline.fit.loads import table5, variant_results
from pipeline.fit.metrics import grf_metrics
from pipeline.fit.problem import LINEAR, FreeParameter, Objective, TrialData, time_shift_parameters
from pipeline.errors import InputError
from pipeline.fit.residuals import PENALTY, segment_angles_deg, track_residuals
from pipeline.fit.sensitivity import late_peak_finding, one_at_a_time, sensitivity_items
from pipeline.fit.staged import StagedOptions, angles_after, coupling_parameters, own_pads, staged_fit, track_fields
from pipeline.fit.uncertainty import bootstrap, correlation_length
from pathlib import Path

SEED_PARAMETERS = Path(__file__).resolve().parents[1] / "model" / "params" / "pain_challis_2006.yaml"

RATE_HZ = 1200.0
TRUE_SHIFT_S = 0.0004          # true contact 0.4 ms before the plate's first sample above threshold
NOISE_N = 20.0                 # plate noise and ringing, SD [N]: 0.15 % of the 13.7 kN peak
TRUTH = {                      # perturbed from the seed's file (couplings, pad, torque generators)
    "heel.normal.a": 1.3 * 9.23e9, "metatarsal_heads.normal.a": 1.3 * 9.23e9,
    "trunk_coupling.axial.k1_n_per_m": 1.5 * 2.6e4, "trunk_coupling.transverse.k1_n_per_m": 1.5 * 2.6e4,
    "thigh_coupling.axial.c_n_s_per_m": 0.6 * 316.0, "thigh_coupling.transverse.c_n_s_per_m": 0.6 * 316.0,
    "ankle_torque.initial_torque_n_m": 200.0, "hip_torque.stiffness_n_m_per_deg": 20.0,
}


@pytest.fixture(scope="module")
def seed():
    return read_parameter_file(SEED_PARAMETERS)


def recorded_trial(truth, params, *, seed_value=1, name="t1"):
    fine = simulate(truth, duration_s=0.12, output_rate_hz=24000.0).table
    t = np.arange(0.0, 0.11, 1.0 / RATE_HZ)
    clean = np.interp(t + TRUE_SHIFT_S, fine["time_from_touchdown_s"], fine["grf_y_n"])
    assert clean[0] > 20.0          # the plate's first sample above its 20 N threshold is t = 0
    noisy = clean + np.random.default_rng(seed_value).normal(0.0, NOISE_N, len(t))
    angles = {seg: v for (seg, kind), v in segment_angles_deg(fine, truth, 0.040 + TRUE_SHIFT_S).items()
              if kind == "bone"}
    return TrialData(name, params.initial.to_mapping(), t, noisy, angles, sample_interval_s=1.0 / RATE_HZ)


@pytest.fixture(scope="module")
def round_trip(seed):
    truth = updated(seed, values=TRUTH)
    trial = recorded_trial(truth, seed)
    staged = staged_fit(seed, fit_trial=trial)
    uncertainty = bootstrap(staged.final, priors=staged.priors)
    base, oat = one_at_a_time(staged.params, sensitivity_items(staged.params, staged.final.free))
    return truth, trial, staged, uncertainty, oat


def test_round_trip_grf_reaches_the_noise(round_trip):
    _, trial, staged, _, _ = round_trip
    shift = staged.final.values["time_shift_s.t1"]
    table = simulate(staged.params, duration_s=0.105, output_rate_hz=4800.0).table
    metrics = grf_metrics(table["time_from_touchdown_s"], table["grf_y_n"], trial.time_s, trial.grf_y_n,
                          shift_s=shift)
    noise_percent = 100.0 * NOISE_N / trial.peak_grf_n
    # The noise alone gives RMS = noise_percent. The fit may not beat it (it would be fitting the
    # noise), and stays within 1.5 x of it: the priors hold the rest (the truth itself is 0.3 to
    # 1.0 prior sd from the seed's values, which the regularisation charges for).
    for window in ("0-15", "0-40", "0-100"):
        assert metrics["rms_error_percent"][window] <= 1.6 * noise_percent, window
    assert metrics["rms_error_percent"]["0-100"] >= 0.8 * noise_percent
    assert abs(metrics["peak_grf_error_percent"]) <= 3 * noise_percent


def test_round_trip_parameters_that_matter_come_back_within_uncertainty(round_trip, seed):
    truth, _, staged, uncertainty, oat = round_trip
    effect = oat.set_index("address")[[c for c in oat.columns if "change_percent" in c]].abs().max(axis=1)
    fitted = oat.set_index("address")["kind"] == "fitted"
    matter = [a for a in effect.index if fitted[a] and effect[a] >= 2.0]   # >= 2 % on peak or late GRF, +-20 %
    assert len(matter) >= 5
    by_address = {p.address: p for p in staged.final.free}
    for address in matter:
        p = by_address[address]
        true_value = parameter_value(truth, address)
        z = (p.natural(staged.final.values[address]) - p.natural(true_value)) / uncertainty["sd_natural"][address]
        assert abs(z) <= 2.0, (address, z)


def test_time_shift_comes_back_within_one_sample(round_trip):
    _, _, staged, uncertainty, _ = round_trip
    shift = staged.final.values["time_shift_s.t1"]
    assert 0.0 <= shift <= 1.0 / RATE_HZ
    assert abs(shift - TRUE_SHIFT_S) <= 2.0 * uncertainty["sd_natural"]["time_shift_s.t1"]


def test_angles_at_40_ms_within_1_deg_after_the_torque_phase(round_trip):
    _, trial, staged, _, _ = round_trip
    after_torque = angles_after(staged.rounds[0]["torque"].params, trial)
    assert set(after_torque) == {"foot_bone", "shank_bone", "shank_soft", "thigh_bone", "thigh_soft",
                                 "trunk_bone", "trunk_soft"}
    assert max(abs(v) for v in after_torque.values()) <= 1.0
    final = angles_after(staged.params, trial, shift_s=staged.final.values["time_shift_s.t1"])
    assert max(abs(v) for v in final.values()) <= 1.0


def test_fit_stays_in_bounds_and_is_deterministic(seed):
    truth = updated(seed, values={"heel.normal.a": 2.0e10, "metatarsal_heads.normal.a": 2.0e10})
    trial = recorded_trial(truth, seed)
    free = [FreeParameter("heel.normal.a", 5e9, 1.5e10, stage="heel_pad", tied=("metatarsal_heads.normal.a",))]
    objective = Objective(grf_windows=((0.0, 0.05, 1.0),))
    first = fit(seed, free=free, trials=[trial], objective=objective)
    again = fit(seed, free=free, trials=[trial], objective=objective)
    assert first.values == again.values
    # the truth (2e10) lies above the upper bound: the fit ends on it, not past it
    assert first.values["heel.normal.a"] == pytest.approx(1.5e10, rel=1e-4)
    assert parameter_value(first.params, "metatarsal_heads.normal.a") == pytest.approx(1.5e10, rel=1e-4)


def test_a_failing_integration_is_penalised_not_a_crash(seed, monkeypatch):
    # Candidates with a stiffer pad than 1.2e10 get a real integration failure (the
    # integrator's step budget cut to 20 steps); the start integrates.
    calls = {"failed": 0}

    def simulate_some_failing(sets, **options):
        results = []
        for params in sets:
            stiff = parameter_value(params, "heel.normal.a") > 1.2e10
            calls["failed"] += stiff
            results += simulate_batch([params], **options, max_steps=20 if stiff else 200_000)
        return results

    monkeypatch.setattr(engine, "simulate_batch", simulate_some_failing)
    truth = updated(seed, values={"heel.normal.a": 1.4e10, "metatarsal_heads.normal.a": 1.4e10})
    trial = recorded_trial(truth, seed)
    free = [FreeParameter("heel.normal.a", 5e9, 5e10, tied=("metatarsal_heads.normal.a",))]
    result = fit(seed, free=free, trials=[trial], objective=Objective(grf_windows=((0.0, 0.05, 1.0),)),
                 max_evaluations=15)
    assert calls["failed"] > 0 and result.failures > 0
    assert result.values["heel.normal.a"] <= 1.2e10 + 1e-3           # the optimum it can reach
    assert np.all(np.isfinite(result.residual_vector))
    assert result.cost < result.cost_start


def test_failed_simulation_residuals_are_the_penalty(seed):
    trial = recorded_trial(seed, seed)
    failed = simulate(seed, duration_s=0.1, output_rate_hz=4800.0, max_steps=20)
    assert not np.all(np.isfinite(failed.states))
    from pipeline.fit.residuals import grf_residuals
    values = grf_residuals(failed.table, trial, shift_s=0.0, windows=((0.0, 0.1, 1.0),))
    late = trial.time_s[(trial.time_s <= 0.1 + 1e-9)] > failed.time_from_touchdown_s[
        np.all(np.isfinite(failed.states), axis=1)][-1] + 1e-9
    assert np.all(values[late] == PENALTY)


def test_table5_reduction_from_one_parameter_set(seed):
    results = variant_results(seed)
    assert set(results) == {"wobbling", "rigid", "rigid_legs"}
    mappings = [r.params.to_mapping() for r in results.values()]
    assert all(m == mappings[0] for m in mappings)          # the same parameters and touchdown in every variant
    table = table5(results)
    wobbling = table[table.variant == "wobbling"].set_index("joint")
    rigid = table[table.variant == "rigid"].set_index("joint")
    for joint in ("ankle", "knee", "hip"):
        expected = 100 * (abs(rigid.loc[joint, "peak_torque_n_m"]) - abs(wobbling.loc[joint, "peak_torque_n_m"])) \
            / abs(rigid.loc[joint, "peak_torque_n_m"])
        assert wobbling.loc[joint, "torque_reduction_percent"] == pytest.approx(expected)
    # the seed's finding, from physics: welding the wobbling masses raises the peak GRF
    assert rigid["peak_grf_bw"].iloc[0] > wobbling["peak_grf_bw"].iloc[0]


def test_grf_metrics_by_hand():
    t = np.arange(0.0, 0.1 + 1e-9, 1.0 / 1200.0)
    recorded = 1000.0 * np.sin(np.pi * t / 0.1) + 10.0
    metrics = grf_metrics(t, 1.1 * recorded, t, recorded)
    assert metrics["peak_grf_error_percent"] == pytest.approx(10.0)
    window = t <= 0.015 + 1e-9
    assert metrics["rms_error_percent"]["0-15"] == pytest.approx(
        10.0 * np.sqrt(np.mean(recorded[window] ** 2)) / recorded.max())
    # the plate's clock starts one sample after the model's contact: recorded(tau) = model(tau + dt)
    dt = 1.0 / 1200.0
    tau = t[:-1]
    shifted = grf_metrics(t, recorded, tau, np.interp(tau + dt, t, recorded), shift_s=dt)
    assert shifted["rms_error_percent"]["0-100"] < 1e-9


class _LinearFit:
    """A FitResult-shaped linear problem: J, residuals, one log and one linear parameter."""

    def __init__(self, rng):
        self.free = [FreeParameter("a", 0.1, 10.0), FreeParameter("b", -5.0, 5.0, scale=LINEAR)]
        self.values = {"a": 1.0, "b": 0.0}
        self.jacobian = np.vstack([rng.normal(size=(200, 2)), np.diag([2.0, 0.5])])
        self.labels = [("t", "angles", k) for k in range(200)] + [("priors", "a", 0), ("priors", "b", 0)]
        self.residual_vector = np.concatenate([rng.normal(0.0, 0.3, 200), [0.0, 0.0]])


def test_bootstrap_spread_matches_linear_theory():
    fake = _LinearFit(np.random.default_rng(4))
    result = bootstrap(fake, replicates=4000)
    J, r = fake.jacobian, fake.residual_vector
    inverse = np.linalg.inv(J.T @ J)
    data, prior = J[:200], J[200:]
    theory = inverse @ (data.T @ np.diag(r[:200] ** 2) @ data + prior.T @ prior) @ inverse
    for k, address in enumerate(("a", "b")):
        # 4000 replicates: the sd's Monte Carlo error is about 1 / sqrt(2 x 4000) = 1.1 %
        assert result["sd_natural"][address] == pytest.approx(math.sqrt(theory[k, k]), rel=0.05)


def test_correlation_length_of_white_and_smooth_series():
    rng = np.random.default_rng(0)
    assert correlation_length(rng.normal(size=2000)) == 1
    smooth = np.convolve(rng.normal(size=2000), np.ones(20) / 20, mode="same")
    assert 8 <= correlation_length(smooth) <= 20      # a 20-sample moving average: correlation 1 - lag / 20


def test_late_peak_finding_in_words():
    table = pd.DataFrame({"address": ["trunk_coupling.axial.k1_n_per_m", "trunk_soft.mass_kg", "heel.normal.a"],
                          "grf_80ms_change_percent_minus20": [-12.0, 6.0, 1.0],
                          "grf_80ms_change_percent_plus20": [10.0, -5.0, -2.0]})
    finding = late_peak_finding(table)
    assert finding["agrees_with_seed"] and finding["trunk_share_of_late_effect"] == pytest.approx(18 / 20)
    assert "agrees" in finding["finding"] and "90 %" in finding["finding"]
    table.loc[2, "grf_80ms_change_percent_plus20"] = -30.0
    assert not late_peak_finding(table)["agrees_with_seed"]


def test_a_second_rider_on_a_bone_is_not_taken_for_its_soft_tissue(seed):
    """The viscera (8 kg) ride on the trunk beside the trunk's soft tissue (the heaviest rider): the
    segment's soft-tissue angle is the soft tissue's, never the viscera's (which once overwrote it,
    holding the viscera to the trunk's measured angle in every fit)."""
    from model.library import EXTENSIONS
    from model import parse_parameters

    with_viscera = parse_parameters(EXTENSIONS["viscera"].apply(seed.to_mapping(), mass_kg=8.0, frequency_hz=6.0))
    table = simulate(with_viscera, duration_s=0.06, output_rate_hz=4800.0).table
    angles = segment_angles_deg(table, with_viscera, 0.040)
    soft = float(np.degrees(np.interp(0.040, table["time_from_touchdown_s"], table["angle_trunk_soft_rad"])))
    viscera = float(np.degrees(np.interp(0.040, table["time_from_touchdown_s"], table["angle_viscera_rad"])))
    assert angles[("trunk", "soft")] == pytest.approx(((soft + 180.0) % 360.0) - 180.0, abs=1e-9)
    assert abs(((viscera - soft + 180.0) % 360.0) - 180.0) > 1.0        # the two differ: the test can tell
    assert sorted(angles) == sorted(segment_angles_deg(table, seed, 0.040))   # no extra (segment, kind)


def test_a_time_shift_starts_where_a_previous_fit_left_it():
    """The shift is no model address, so a fit that follows another is told where to start it;
    outside [0, one sample] it is clipped to the bound."""
    from pipeline.fit.problem import time_shift_parameters

    trials = [TrialData(name, {}, np.arange(3.0), np.ones(3), sample_interval_s=1.0 / RATE_HZ) for name in ("a", "b")]
    started = time_shift_parameters(trials, starts={"a": 0.0005, "b": 0.01})
    assert [p.start for p in started] == [0.0005, pytest.approx(1.0 / RATE_HZ)]
    assert [p.start for p in time_shift_parameters(trials)] == [None, None]


# --- angle trajectories: the fit channel of landings that are not heel-first ----------------------

def _forefoot_first(seed):
    """The seed subject landing forefoot first: the foot 20 deg short of flat and still rotating onto
    the heel (300 deg/s, about OpenCap's drop jumps), the ankle softer than the seed's."""
    initial = seed.initial.to_mapping()
    initial.update(first_contact="metatarsal_heads", angles_deg={**initial["angles_deg"], "foot": -70.0},
                   angular_velocities_deg_per_s={**initial["angular_velocities_deg_per_s"], "foot": 300.0})
    start = seed.with_initial(initial)
    truth = updated(start, values={"ankle_torque.stiffness_n_m_per_deg": 2.0, "ankle_torque.initial_torque_n_m": 0.0})
    return start, truth, initial


def _track_trial(truth, initial, *, track_rate_hz=240.0):
    fine = simulate(truth, duration_s=0.12, output_rate_hz=24000.0).table
    t = np.arange(0.0, 0.11, 1.0 / RATE_HZ)
    grf = np.interp(t, fine["time_from_touchdown_s"], fine["grf_y_n"]) + np.random.default_rng(3).normal(0.0, NOISE_N, t.size)
    angles = {seg: v for (seg, kind), v in segment_angles_deg(fine, truth, 0.040).items() if kind == "bone"}
    track_t = np.arange(0.0, 0.105, 1.0 / track_rate_hz)
    track = {b: np.degrees(np.interp(track_t, fine["time_from_touchdown_s"], fine[f"angle_{b}_rad"]))
             for b in ("foot", "shank", "thigh", "trunk")}
    return fine, TrialData("ff", initial, t, grf, angles, sample_interval_s=1.0 / RATE_HZ,
                           angle_track_time_s=track_t, angle_track_deg=track)


def test_track_residuals_of_a_constant_offset_by_hand(seed):
    """A segment whose whole trajectory is off by d contributes d / tolerance / sqrt(n) per sample,
    so (d / tolerance)^2 to the sum of squares whatever the marker rate; a segment on target, 0."""
    start, truth, initial = _forefoot_first(seed)
    fine, trial = _track_trial(truth, initial)
    offset, tolerance = 3.0, 1.5
    shifted = replace(trial, angle_track_deg={**trial.angle_track_deg, "foot": trial.angle_track_deg["foot"] - offset})
    for rate in (100.0, 240.0):
        _, at_rate = _track_trial(truth, initial, track_rate_hz=rate)
        at_rate = replace(at_rate, angle_track_deg={**at_rate.angle_track_deg,
                                                    "foot": at_rate.angle_track_deg["foot"] - offset})
        values, labels = track_residuals(fine, truth, at_rate, shift_s=0.0, tolerance_deg=tolerance, end_s=0.1)
        foot = np.array([seg == "foot" for seg, _ in labels])
        assert np.sum(values[foot] ** 2) == pytest.approx((offset / tolerance) ** 2, rel=1e-6)
        assert np.max(np.abs(values[~foot])) < 1e-3            # the same simulation, interpolated
        assert max(t for _, t in labels) <= 0.1 + 1e-9
    # an angle 360 deg away is the same angle
    turned = replace(shifted, angle_track_deg={**shifted.angle_track_deg, "foot": shifted.angle_track_deg["foot"] + 360})
    a, _ = track_residuals(fine, truth, shifted, shift_s=0.0, tolerance_deg=tolerance, end_s=0.1)
    b, _ = track_residuals(fine, truth, turned, shift_s=0.0, tolerance_deg=tolerance, end_s=0.1)
    assert np.allclose(a, b)


def test_which_landings_fit_their_trajectories(seed):
    start, truth, initial = _forefoot_first(seed)
    _, forefoot = _track_trial(truth, initial)
    heel = replace(forefoot, initial={**initial, "first_contact": "heel"})
    both = replace(forefoot, initial={**initial, "first_contact": ["heel", "metatarsal_heads"]})
    without = replace(forefoot, angle_track_deg={})
    on = {"angle_track_tolerance_deg": 1.0, "angle_track_end_s": 0.1}
    assert track_fields([forefoot], StagedOptions(), end_s=0.1) == on
    assert track_fields([heel], StagedOptions(), end_s=0.1) == {}
    assert track_fields([both], StagedOptions(), end_s=0.1) == {}          # the heel lands at once
    assert track_fields([heel], StagedOptions(angle_track_landings="always"), end_s=0.1) == on
    assert track_fields([forefoot], StagedOptions(angle_track_landings="never"), end_s=0.1) == {}
    assert track_fields([without], StagedOptions(angle_track_landings="always"), end_s=0.1) == {}
    with pytest.raises(InputError, match="fit.angle_track_landings"):
        track_fields([forefoot], StagedOptions(angle_track_landings="sometimes"), end_s=0.1)


def test_a_forefoot_landing_fits_its_rotation_onto_the_heel(seed):
    """Round trip: fitted from the seed's ankle, the forefoot-first landing's foot trajectory comes
    back within the 1 deg tolerance, and the heel comes down when it did in the truth (within a
    millisecond)."""
    start, truth, initial = _forefoot_first(seed)
    fine, trial = _track_trial(truth, initial)
    staged = staged_fit(start, fit_trial=trial)
    within = int(np.sum(trial.angle_track_time_s <= 0.1 + 1e-9))        # the GRF span, 0-100 ms
    assert staged.final.residuals["ff"]["track"].size == 4 * within
    fitted = simulate(staged.params.with_initial(initial), duration_s=0.105, output_rate_hz=24000.0).table
    foot = np.degrees(np.interp(trial.angle_track_time_s, fitted["time_from_touchdown_s"], fitted["angle_foot_rad"]))
    assert np.sqrt(np.mean((foot - trial.angle_track_deg["foot"]) ** 2)) < 1.0
    first_heel = lambda table: float(np.min(table["time_from_touchdown_s"][table["contact_heel_fy_n"] > 0]))  # noqa: E731
    assert first_heel(fitted) == pytest.approx(first_heel(fine), abs=1e-3)


def test_a_forefoot_landing_fits_each_pad_on_its_own(seed):
    """Round trip: a forefoot-first landing on a metatarsal pad half as stiff (a) and 0.7 as damped
    (c) as the heel's. Fitted with a pad each (fit.own_pad_landings forefoot),
    both metatarsal constants come back within two bootstrap standard deviations and the GRF within
    its noise; tied to the heel's, the best single pair leaves a misfit several times larger. The
    couplings and torques are held at the truth: this tests the pads' parameters, not the staging."""
    start, truth, initial = _forefoot_first(seed)
    truth = updated(truth, values={"metatarsal_heads.normal.a": 0.5 * 9.23e9,
                                   "metatarsal_heads.normal.c": 0.7 * 2.0e5})
    _, trial = _track_trial(truth, initial)
    start = updated(truth, values={"metatarsal_heads.normal.a": 9.23e9, "metatarsal_heads.normal.c": 2.0e5})
    forefoot = StagedOptions(own_pad_landings="forefoot")
    assert own_pads([trial], forefoot) and not own_pads([trial], StagedOptions())     # the default: never
    assert not own_pads([replace(trial, initial={**initial, "first_contact": "heel"})], forefoot)
    assert own_pads([replace(trial, initial={**initial, "first_contact": "heel"})],
                    StagedOptions(own_pad_landings="always"))
    with pytest.raises(InputError, match="fit.own_pad_landings"):
        own_pads([trial], StagedOptions(own_pad_landings="sometimes"))
    objective = Objective(grf_windows=((0.0, 0.1, 1.0),))
    results = {}
    for name, own in (("own", True), ("tied", False)):
        free = [p for p in coupling_parameters(start, [trial], StagedOptions(), own_pads=own)[0]
                if p.stage == "heel_pad"]
        assert len(free) == (4 if own else 2)
        results[name] = fit(start, free=free, trials=[trial], objective=objective, max_evaluations=60)
    own = results["own"]
    sd = bootstrap(own, replicates=200)["sd_natural"]
    for address in ("metatarsal_heads.normal.a", "metatarsal_heads.normal.c"):
        z = (math.log(own.values[address]) - math.log(parameter_value(truth, address))) / sd[address]
        assert abs(z) <= 2.0, (address, own.values[address], z)
    # the residuals are error / (1 % of the peak) / sqrt(n): their norm times the unit is the RMS error [N]
    rms_n = {name: float(np.linalg.norm(r.residuals["ff"]["grf"])) * 0.01 * trial.peak_grf_n
             for name, r in results.items()}
    assert rms_n["own"] < 1.5 * NOISE_N
    assert rms_n["tied"] > 3.0 * rms_n["own"], rms_n


def test_a_landing_reads_its_trajectories_and_refuses_a_ragged_one(seed):
    from pipeline.fit.stage import landing_trial

    t = np.arange(0.0, 0.11, 1.0 / RATE_HZ)
    common = dict(initial=seed.initial.to_mapping(), time_s=t, grf_n=1000.0 + 0 * t, angles_deg={}, angle_time_s=0.04)
    trial = landing_trial("a", **common, angle_track_deg={"time_from_touchdown_s": [0.0, 0.01], "foot": [-70.0, None]})
    assert trial.angle_track_time_s.tolist() == [0.0, 0.01]
    assert trial.angle_track_deg["foot"][0] == -70.0 and math.isnan(trial.angle_track_deg["foot"][1])
    assert landing_trial("b", **common).angle_track_deg == {}
    with pytest.raises(InputError, match=r"trial c: angles_track_deg\.foot: expected 2 angles"):
        landing_trial("c", **common, angle_track_deg={"time_from_touchdown_s": [0.0, 0.01], "foot": [-70.0]})


def test_a_forefoot_landing_without_trajectories_is_fitted_with_a_warning(seed):
    start, truth, initial = _forefoot_first(seed)
    _, trial = _track_trial(truth, initial)
    staged = staged_fit(start, fit_trial=replace(trial, angle_track_deg={}),
                        options=StagedOptions(max_rounds=1, max_evaluations=3, joint_refinement=False))
    assert staged.final.residuals["ff"]["track"].size == 0
    assert any("no angle trajectories to fit" in w and "rerun the kinematics stage" in w for w in staged.warnings)


def test_an_active_landings_activation_comes_back(seed):
    """fit.activation_landings: the torque generators' activation (one ramp, one pre-activated
    fraction, tied across joints) is fitted from the library's torque_onset start (40 ms, 0.5) and
    comes back from a landing whose truth has 25 ms and 0.3, the GRF noise at the plate's 20 N; the
    option frees it for the landings it names, and the diagnosis does not test torque_onset then."""
    from pipeline.diagnosis.stage import testable
    from pipeline.fit.staged import fits_activation, torque_parameters, with_activation_start

    start = with_activation_start(seed)
    labels = [c.label for c in start.components if c.type_name == "torque_generator"]
    assert all(c.activation_ramp_s == 0.04 and c.activation_at_touchdown == 0.5
               for c in start.components if c.type_name == "torque_generator")
    assert with_activation_start(start) is start                      # an activation it has is kept
    free, _ = torque_parameters(start, StagedOptions(), activation=True)
    activation = [p for p in free if "activation" in p.address]
    assert [p.address for p in activation] == [f"{labels[0]}.activation_ramp_s", f"{labels[0]}.activation_at_touchdown"]
    assert all(p.tied == tuple(f"{l}.{p.address.split('.', 1)[1]}" for l in labels[1:]) for p in activation)
    truth = updated(start, values={f"{l}.{k}": v for l in labels
                                   for k, v in (("activation_ramp_s", 0.025), ("activation_at_touchdown", 0.3))})
    trial = recorded_trial(truth, seed)
    result = fit(start, free=activation + time_shift_parameters([trial]), trials=[trial], max_evaluations=30,
                 objective=Objective(grf_windows=((0.0, 0.05, 2.0), (0.05, 0.1, 1.0))))
    # the bootstrap's sd over noise seeds 1-6: 0.1 ms and 0.002-0.004; about five of them
    assert result.values[activation[0].address] == pytest.approx(0.025, abs=0.0005)     # s
    assert result.values[activation[1].address] == pytest.approx(0.3, abs=0.015)
    heel, forefoot = ({"first_contact": "heel"}, {"first_contact": "metatarsal_heads"})
    on = StagedOptions(activation_landings="forefoot")
    assert [fits_activation([TrialData("t", i, np.zeros(2), np.zeros(2))], on) for i in (heel, forefoot)] == [
        False, True]
    assert not fits_activation([TrialData("t", forefoot, np.zeros(2), np.zeros(2))], StagedOptions())
    assert "torque_onset" in testable("forefoot", [])
    assert "torque_onset" not in testable("forefoot", activation)
