"""Numerical behaviour: convergence, the rigid limit, contact law limits,
flags for bad results, initial conditions, batch = single runs."""
import math
from pathlib import Path

import numpy as np
import pytest
import yaml

from model.errors import ParameterError
from model.parameters import parse_parameters
from model.simulation import DEFAULT_ATOL, DEFAULT_RTOL, simulate, simulate_batch

SEED = Path(__file__).resolve().parents[1] / "model" / "params" / "pain_challis_2006.yaml"


def seed_mapping():
    return yaml.safe_load(SEED.read_text())


def components(mapping, type_name):
    return [c for c in mapping["components"].values() if c["type"] == type_name]


@pytest.mark.parametrize("variant", ("wobbling", "rigid", "rigid_legs"))
def test_tightening_tolerance_tenfold_changes_peak_grf_below_0_1_percent(variant):
    params = parse_parameters(seed_mapping())
    default = simulate(params, variant=variant)
    tighter = simulate(params, variant=variant, rtol=DEFAULT_RTOL / 10, atol=DEFAULT_ATOL / 10)
    change = abs(default.summary()["peak_grf_bw"] / tighter.summary()["peak_grf_bw"] - 1.0)
    assert change < 1e-3


def test_wobbling_tends_to_rigid_as_coupling_stiffens():
    """Scale every coupling stiffness by s (damping by sqrt(s): same damping
    ratio); the peak-GRF gap to the rigid variant shrinks monotonically."""
    rigid = simulate(parse_parameters(seed_mapping()), variant="rigid", duration_s=0.03).summary()["peak_grf_bw"]
    gaps = []
    for scale in (1.0, 10.0, 100.0, 1000.0):
        mapping = seed_mapping()
        for c in components(mapping, "soft_tissue_coupling"):
            for direction in ("axial", "transverse"):
                c[direction]["k1_n_per_m"] *= scale
                c[direction]["c_n_s_per_m"] *= math.sqrt(scale)
        peak = simulate(parse_parameters(mapping), duration_s=0.03).summary()["peak_grf_bw"]
        gaps.append(abs(peak - rigid))
    assert all(later < earlier for earlier, later in zip(gaps, gaps[1:])), gaps
    assert gaps[-1] < 0.1 * gaps[0]


def test_contact_never_pulls_and_friction_stays_in_the_cone():
    """A low mu makes friction saturate (the clamp itself: test_model_components). F_n >= 0 and |F_t| <= mu F_n at every sample."""
    mapping = seed_mapping()
    mu = 0.05
    for c in components(mapping, "contact"):
        c["normal"]["c"] *= 20.0
        c["friction"]["mu"] = mu
    table = simulate(parse_parameters(mapping), output_rate_hz=10000.0).table
    for point in ("heel", "metatarsal_heads"):
        fy = table[f"contact_{point}_fy_n"].to_numpy()
        fx = table[f"contact_{point}_fx_n"].to_numpy()
        assert fy.min() >= 0.0
        assert np.all(np.abs(fx) <= mu * fy + 1e-9)
    heel = table.contact_heel_fx_n.abs() / table.contact_heel_fy_n.where(table.contact_heel_fy_n > 0)
    assert heel.max() == pytest.approx(mu, rel=1e-9)      # it did saturate


def test_over_compression_is_flagged():
    mapping = seed_mapping()
    for c in components(mapping, "contact"):
        c["normal"]["a"] /= 1000.0                         # a far too soft pad bottoms out
    result = simulate(parse_parameters(mapping))
    assert not result.ok
    assert any("compression beyond pad thickness" in f and "heel" in f for f in result.flags)


def test_over_compression_between_output_samples_is_flagged():
    """At 50 Hz output no sample lands near the ~5 ms impact peak; the step-level
    check still sees it."""
    mapping = seed_mapping()
    heel = mapping["components"]["heel"]
    deepest = simulate(parse_parameters(mapping), output_rate_hz=20000.0).table.contact_heel_penetration_m.max()
    heel["pad_thickness_m"] = 0.9 * deepest
    coarse = simulate(parse_parameters(mapping), output_rate_hz=50.0)
    assert coarse.table.contact_heel_penetration_m.max() < heel["pad_thickness_m"]   # samples miss it
    assert not coarse.ok and any("heel" in f for f in coarse.flags)


def test_integration_failure_is_flagged_not_a_short_curve():
    result = simulate(parse_parameters(seed_mapping()), max_steps=20)
    assert not result.ok
    assert any("integration failed" in f for f in result.flags)
    assert result.table.grf_y_n.isna().iloc[-1]
    assert len(result.table) == 121


def test_seed_landing_is_clean():
    result = simulate(parse_parameters(seed_mapping()))
    assert result.ok and result.flags == ()
    assert len(result.table) == 121 and result.table.time_from_touchdown_s.iloc[-1] == pytest.approx(0.1)


def test_initial_conditions():
    """Heel at the origin, just touching; everything falls at sqrt(2 g h); the
    soft tissue sits on its bone; Table-2 angles; torques at tau0."""
    mapping = seed_mapping()
    taus = (12.0, -7.0, 30.0)
    for c, tau0 in zip(components(mapping, "torque_generator"), taus):
        c["initial_torque_n_m"] = tau0
    first = simulate(parse_parameters(mapping), duration_s=0.01).table.iloc[0]
    assert first.heel_x_m == pytest.approx(0.0, abs=1e-12)
    assert first.heel_y_m == pytest.approx(0.0, abs=1e-12)
    assert first.grf_y_n == 0.0
    assert first.com_body_vy_m_per_s == pytest.approx(-math.sqrt(2 * 9.81 * 0.43))
    assert first.com_body_vx_m_per_s == pytest.approx(0.0, abs=1e-12)
    for seg in ("shank", "thigh", "trunk"):
        assert first[f"wobble_{seg}_soft_axial_m"] == pytest.approx(0.0, abs=1e-12)
        assert first[f"angle_{seg}_soft_rad"] == pytest.approx(first[f"angle_{seg}_rad"])
    for name, deg in (("foot", -92), ("shank", -175), ("thigh", 165), ("trunk", -165)):
        assert first[f"angle_{name}_rad"] == pytest.approx(math.radians(deg))
    assert first.joint_angle_knee_rad == pytest.approx(math.radians(20.0))     # -175 - 165 wrapped
    for joint, tau0 in zip(("ankle", "knee", "hip"), taus):
        assert first[f"torque_{joint}_n_m"] == pytest.approx(tau0)


def test_torque_is_zero_before_onset():
    mapping = seed_mapping()
    knee = mapping["components"]["knee_torque"]
    knee["initial_torque_n_m"] = 50.0
    knee["onset_s"] = 0.02
    table = simulate(parse_parameters(mapping), duration_s=0.04).table
    before = table[table.time_from_touchdown_s < 0.02 - 1e-9]
    assert (before.torque_knee_n_m == 0.0).all()
    assert (table[table.time_from_touchdown_s > 0.02 + 1e-9].torque_knee_n_m != 0.0).all()


def test_batch_matches_single_runs():
    mappings = []
    for scale in (0.5, 1.0, 2.0):
        mapping = seed_mapping()
        for c in components(mapping, "contact"):
            c["normal"]["a"] *= scale
        mappings.append(mapping)
    params = [parse_parameters(m) for m in mappings]
    batch = simulate_batch(params, variant="rigid_legs", duration_s=0.05)
    for p, result in zip(params, batch):
        single = simulate(p, variant="rigid_legs", duration_s=0.05)
        assert result.ok and result.variant == "rigid_legs"
        np.testing.assert_allclose(result.table.grf_y_n, single.table.grf_y_n, rtol=1e-12, atol=1e-9)
    peaks = [r.summary()["peak_grf_bw"] for r in batch]
    assert peaks[0] < peaks[1] < peaks[2]                 # a stiffer pad, a higher peak



def test_a_batch_that_observes_the_forces_only_gives_the_same_numbers():
    """forces_only (what a fit reads): the GRF and every body's pose equal those of the full
    observation exactly, and the rest of the observation, made when first read, equals it too."""
    from model.library import ENTRIES, apply_all
    from model.results_table import ground_force_sums

    sets = [parse_parameters(seed_mapping()), parse_parameters(apply_all(seed_mapping(), {n: {} for n in ENTRIES}))]
    full = simulate_batch(sets, duration_s=0.04, output_rate_hz=4800.0)
    lean = simulate_batch(sets, duration_s=0.04, output_rate_hz=4800.0, forces_only=True)
    for params, a, b in zip(sets, full, lean):
        for mine, theirs in zip(ground_force_sums(b), ground_force_sums(a)):
            np.testing.assert_array_equal(mine, theirs)
        for body in params.bodies:
            np.testing.assert_array_equal(b.pose(body), a.pose(body))
        assert len(b._observed) == 3 and len(a._observed) == 7      # neither read made the rest
        for mine, theirs in zip(b.observed, a.observed):
            np.testing.assert_array_equal(mine, theirs)
        assert b.table.equals(a.table)

@pytest.mark.parametrize("variant", ("wobbling", "rigid"))
def test_joint_positions_keep_segment_lengths(variant):
    """Reported joint centres stay one bone length apart at every sample."""
    params = parse_parameters(seed_mapping())
    table = simulate(params, variant=variant).table

    def distance(a, b):
        return np.hypot(table[f"{a}_x_m"] - table[f"{b}_x_m"], table[f"{a}_y_m"] - table[f"{b}_y_m"])

    for a, b, segment in (("ankle", "knee", "shank"), ("knee", "hip", "thigh"), ("hip", "vertex", "trunk")):
        np.testing.assert_allclose(distance(a, b), params.bodies[segment].length_m, rtol=1e-9)
    np.testing.assert_allclose(distance("heel", "toe"), params.bodies["foot"].length_m, rtol=1e-9)
    trunk = params.bodies["trunk"].length_m
    np.testing.assert_allclose(distance("hip", "shoulder") + distance("shoulder", "vertex"), trunk, rtol=1e-9)


def test_batch_with_mixed_structures_keeps_order():
    """Sets with different components are integrated in separate groups; results
    come back in input order and equal single runs."""
    with_forefoot = seed_mapping()
    heel_only = seed_mapping()
    del heel_only["components"]["metatarsal_heads"]
    params = [parse_parameters(m) for m in (heel_only, with_forefoot, heel_only)]
    batch = simulate_batch(params, duration_s=0.04, threads=2)
    for p, result in zip(params, batch):
        np.testing.assert_allclose(result.table.grf_y_n, simulate(p, duration_s=0.04).table.grf_y_n,
                                   rtol=1e-12, atol=1e-9)
    assert "contact_metatarsal_heads_fy_n" not in batch[0].table
    assert "contact_metatarsal_heads_fy_n" in batch[1].table


def test_a_heel_that_lands_again_takes_a_fresh_touch_point():
    """Contract: the touch point is taken afresh at the next touchdown after the
    point has left the ground. In the seed's rigid landing the heel slides during
    its first contact, lifts off (~17 ms) and lands again (~29 ms); its touch
    point must then be where it crossed the ground (located here from the heel
    trajectory in the table), not shifted by the earlier slide."""
    mapping = seed_mapping()
    result = simulate(parse_parameters(mapping), variant="rigid", duration_s=0.035, output_rate_hz=40_000.0)
    table = result.table
    along, transverse = mapping["bodies"]["foot"]["points"]["heel"]
    angle = table["angle_foot_rad"].to_numpy()
    heel_x = table["com_foot_x_m"].to_numpy() + along * np.sin(angle) + transverse * np.cos(angle)
    heel_y = table["com_foot_y_m"].to_numpy() + along * np.cos(angle) - transverse * np.sin(angle)
    up = np.flatnonzero((heel_y[:-1] < 0.0) & (heel_y[1:] >= 0.0))
    down = np.flatnonzero((heel_y[:-1] >= 0.0) & (heel_y[1:] < 0.0))
    down = down[down > 0]                                     # not the touchdown at t = 0
    assert up.size == 1 and down.size == 1 and up[0] < down[0]          # one flight of the heel
    def crossing_x(i):
        f = heel_y[i] / (heel_y[i] - heel_y[i + 1])
        return heel_x[i] + f * (heel_x[i + 1] - heel_x[i])
    assert abs(crossing_x(up[0])) > 2e-3                      # it slid in the first contact (touched at x = 0)
    k = result.packed.labels.index("heel")
    state = 2 * result.packed.n_coordinates + int(result.packed.arrays[7][k])
    touch_point = result.states[-1, state]
    assert touch_point == pytest.approx(crossing_x(down[0]), abs=2e-5)


def _free_flight_with_motion():
    """No torques, no contact forces: only gravity and the couplings act, and at
    touchdown the couplings are slack (riders at rest), so the rates at t = 0
    are what the touchdown state set. The trunk's rider rests off its bone COM,
    so its velocity must be its rest point's, not the bone COM's."""
    mapping = seed_mapping()
    mapping["components"] = {k: c for k, c in mapping["components"].items() if c["type"] == "soft_tissue_coupling"}
    mapping["bodies"]["trunk_soft"]["rest_in_bone_m"] = [0.10, 0.05]
    mapping["components"]["trunk_coupling"]["attachments_along_m"] = [-0.3, 0.3]
    initial = {"angles_deg": {"foot": -92, "shank": -175, "thigh": 165, "trunk": -165},
               "angular_velocities_deg_per_s": {"foot": -40.0, "shank": 25.0, "thigh": -60.0, "trunk": 80.0},
               "com_velocity_m_per_s": [0.3, -2.9], "first_contact": "heel"}
    return mapping, initial


def test_touchdown_velocities_are_the_given_ones_and_riders_rest():
    mapping, initial = _free_flight_with_motion()
    dt = 5e-6
    table = simulate(mapping, initial=initial, duration_s=4 * dt, output_rate_hz=1 / dt, **{"rtol": 1e-11,
                                                                                            "atol": 1e-13}).table
    first = table.iloc[0]
    assert (first.com_body_vx_m_per_s, first.com_body_vy_m_per_s) == pytest.approx((0.3, -2.9), abs=1e-12)
    for body, deg_per_s in initial["angular_velocities_deg_per_s"].items():
        rate = (table[f"angle_{body}_rad"].iloc[1] - first[f"angle_{body}_rad"]) / dt
        assert rate == pytest.approx(math.radians(deg_per_s), abs=1e-4), body
    for rider in ("shank_soft", "thigh_soft", "trunk_soft"):
        for quantity in ("axial_m", "transverse_m", "angle_rad"):
            column = table[f"wobble_{rider}_{quantity}"]
            assert column.iloc[0] == pytest.approx(0.0, abs=1e-12)
            assert (column.iloc[1] - column.iloc[0]) / dt == pytest.approx(0.0, abs=1e-4), (rider, quantity)


def test_the_lowest_first_contact_point_sits_at_the_origin():
    """Foot at -88 deg (the sole tilted 2 deg toe-down from flat): of heel and
    metatarsal heads, the lower one, the forefoot, touches at the origin."""
    mapping = seed_mapping()
    mapping["initial"]["angles_deg"]["foot"] = -88.0
    mapping["initial"]["first_contact"] = ["heel", "metatarsal_heads"]
    first = simulate(mapping, duration_s=0.001).table.iloc[0]
    assert (first.metatarsal_heads_x_m, first.metatarsal_heads_y_m) == pytest.approx((0.0, 0.0), abs=1e-12)
    heel_above = (0.1385 + 0.055) * math.cos(math.radians(-88.0))     # their distance along the sole x sin 2 deg
    assert first.heel_y_m == pytest.approx(heel_above, rel=1e-9)


def test_a_contact_point_below_the_ground_at_touchdown_is_named():
    mapping = seed_mapping()
    mapping["initial"]["angles_deg"]["foot"] = -88.0                  # heel first, forefoot lower
    depth_mm = 1000 * (0.1385 + 0.055) * math.cos(math.radians(-88.0))
    with pytest.raises(ParameterError, match=rf"^initial\.first_contact: expected every other contact point at or "
                                             rf"above the ground when heel touches, got metatarsal_heads "
                                             rf"{depth_mm:.1f} mm below$"):
        simulate(mapping, duration_s=0.001)


def test_an_initial_state_given_to_simulate_replaces_the_files():
    mapping = seed_mapping()
    initial = {**mapping["initial"], "drop_height_m": 0.30}
    given = simulate(mapping, initial=initial, duration_s=0.02)
    mapping["initial"]["drop_height_m"] = 0.30
    edited = simulate(mapping, duration_s=0.02)
    np.testing.assert_array_equal(given.table.grf_y_n, edited.table.grf_y_n)
    assert given.table.com_body_vy_m_per_s.iloc[0] == pytest.approx(-math.sqrt(2 * 9.81 * 0.30))


@pytest.mark.parametrize("variant", ("wobbling", "rigid"))
def test_pose_and_point_trajectory_of_any_body(variant):
    """pose() is the table's COM and angle, angle() its angle; point_trajectory() of the heel is the
    heel column; a welded rider sits at its rest offset on its bone throughout."""
    mapping = seed_mapping()
    mapping["bodies"]["trunk_soft"]["rest_in_bone_m"] = [0.10, 0.05]
    mapping["components"]["trunk_coupling"]["attachments_along_m"] = [-0.3, 0.3]
    result = simulate(mapping, variant=variant, duration_s=0.03)
    table = result.table
    pose = result.pose("trunk_soft")
    np.testing.assert_array_equal(pose[:, 0], table.com_trunk_soft_x_m)
    np.testing.assert_array_equal(pose[:, 2], table.angle_trunk_soft_rad)
    for body in mapping["bodies"]:              # angle(): the pose's angle alone, welded riders too
        np.testing.assert_array_equal(result.angle(body), result.pose(body)[:, 2])
    heel = result.point_trajectory("foot", *mapping["bodies"]["foot"]["points"]["heel"])
    np.testing.assert_allclose(heel, table[["heel_x_m", "heel_y_m"]], atol=1e-15)
    bone = result.pose("trunk")
    e = np.column_stack([np.sin(bone[:, 2]), np.cos(bone[:, 2])])
    n = np.column_stack([np.cos(bone[:, 2]), -np.sin(bone[:, 2])])
    offset = pose[:, :2] - bone[:, :2]
    moved = np.hypot(np.sum(offset * e, axis=1) - 0.10, np.sum(offset * n, axis=1) - 0.05)
    if variant == "rigid":
        np.testing.assert_allclose(moved, 0.0, atol=1e-12)
        np.testing.assert_allclose(table.wobble_trunk_soft_axial_m, 0.0, atol=1e-12)
    else:
        assert moved.max() > 1e-3                                  # it wobbles


def test_a_set_replayed_on_its_own_steps_is_the_same_landing():
    """Replay is the adaptive integration without the step control: on the accepted
    steps of a set it repeats every operation, single or in a batch."""
    seed = parse_parameters(seed_mapping())
    adaptive = simulate(seed)
    assert adaptive.step_sizes.size and abs(adaptive.step_sizes.sum() - 0.1) < 1e-12
    again = simulate(seed, replay_steps=adaptive.step_sizes)
    both = simulate_batch([seed, seed], replay_steps=[None, adaptive.step_sizes], threads=1)
    for result in (again, *both):
        assert result.ok
        np.testing.assert_array_equal(result.states, adaptive.states)
        np.testing.assert_array_equal(result.step_sizes, adaptive.step_sizes)
    assert again.steps == adaptive.step_sizes.size < adaptive.steps      # the rejected tries are not repeated


@pytest.mark.parametrize("address, field", (("heel", ("normal", "a")), ("heel", ("normal", "c")),
                                            ("knee_torque", ("stiffness_n_m_per_deg",)),
                                            ("ankle_torque", ("damping_n_m_s_per_deg",))))
def test_a_difference_quotient_on_the_base_steps_is_the_derivative(address, field):
    """d GRF / d parameter from a 0.1 % step, replayed on the base's steps, against a
    central difference at rtol 1e-10, atol 1e-12 (the derivative of the exact solution
    to about 1e-6). Replayed, the quotient differs from it by the discretisation at the
    default tolerances: measured 0.04-2.4 % of the derivative's peak, so 5 % is allowed.
    With adaptive steps of its own the perturbed set gets a step sequence of its own,
    and the quotient was 0.6-66 % off (the ankle damping's 66 %)."""
    from model.results_table import ground_force_sums

    def moved(factor):
        mapping = seed_mapping()
        block = mapping["components"][address]
        for key in field[:-1]:
            block = block[key]
        block[field[-1]] *= factor
        return parse_parameters(mapping)

    def grf(result):
        return ground_force_sums(result)[1]

    rel = 1e-3
    tight = {"rtol": 1e-10, "atol": 1e-12}
    exact = (grf(simulate(moved(1 + rel), **tight)) - grf(simulate(moved(1 - rel), **tight))) / (2 * rel)
    base = simulate(moved(1.0))
    replayed = (grf(simulate(moved(1 + rel), replay_steps=base.step_sizes)) - grf(base)) / rel
    scale = np.abs(exact).max()
    assert scale > 100.0                                  # N per unit relative change: a real effect
    assert np.abs(replayed - exact).max() < 0.05 * scale


def test_steps_that_do_not_suit_a_set_give_way_to_its_own():
    """A replayed step whose error estimate is more than REPLAY_ERROR_LIMIT tolerances ends
    the replay, and the set is integrated with adaptive steps of its own: 1 ms steps
    through the impact (the adaptive run takes 20-50 us there) come back as the adaptive
    landing, bit for bit, flagged by nothing."""
    import math

    from model.integrator import REPLAY_ERROR_LIMIT, replay
    from model.packed import pack
    from model.simulation import _output_times

    seed = parse_parameters(seed_mapping())
    coarse = np.full(100, 1e-3)
    packed = pack(seed)
    *_, largest = replay(packed.arrays, packed.y0, _output_times(0.1, 1200.0), coarse, DEFAULT_RTOL, DEFAULT_ATOL,
                         math.inf)
    assert largest > 10 * REPLAY_ERROR_LIMIT
    adaptive = simulate(seed)
    for result in (simulate(seed, replay_steps=coarse), simulate_batch([seed], replay_steps=[coarse])[0]):
        assert result.ok
        np.testing.assert_array_equal(result.states, adaptive.states)
        np.testing.assert_array_equal(result.step_sizes, adaptive.step_sizes)


def test_replay_steps_that_do_not_span_the_landing_are_refused():
    seed = parse_parameters(seed_mapping())
    with pytest.raises(ParameterError, match="replay_steps"):
        simulate(seed, replay_steps=np.full(10, 1e-3))           # 10 ms of a 100 ms landing
    with pytest.raises(ParameterError, match="replay_steps"):
        simulate_batch([seed], replay_steps=[np.array([0.2, -0.1])])
