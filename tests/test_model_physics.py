"""Physics of the simulated landing checked against closed forms and
independent computations (energy, momentum, Newton on single bodies, static sag)."""
import math
from pathlib import Path

import numpy as np
import pytest
import yaml

from model.parameters import parse_parameters
from model.simulation import simulate

SEED = Path(__file__).resolve().parents[1] / "model" / "params" / "pain_challis_2006.yaml"
VARIANTS = ("wobbling", "rigid", "rigid_legs")
TIGHT = {"rtol": 1e-10, "atol": 1e-12}


def seed_mapping():
    return yaml.safe_load(SEED.read_text())


def components(mapping, type_name):
    return [c for c in mapping["components"].values() if c["type"] == type_name]


def total_energy(table):
    return (table.energy_kinetic_j + table.energy_potential_j + table.energy_elastic_j
            + table.energy_dissipated_j).to_numpy()


@pytest.mark.parametrize("variant", VARIANTS)
def test_energy_balance_over_a_landing(variant):
    """KE + PE + elastic + dissipated is constant (all dampers, clamps, friction on)."""
    table = simulate(parse_parameters(seed_mapping()), variant=variant, **TIGHT).table
    energy = total_energy(table)
    assert table.energy_dissipated_j.iloc[-1] > 0.5 * table.energy_kinetic_j.iloc[0]   # a real landing
    assert np.max(np.abs(energy - energy[0])) < 1e-6 * table.energy_kinetic_j.iloc[0]


def test_energy_conserved_without_damping():
    """No dampers, no active torque, frictionless purely elastic contact: nothing
    is dissipated and mechanical energy stays constant."""
    mapping = seed_mapping()
    for c in components(mapping, "soft_tissue_coupling"):
        c["axial"]["c_n_s_per_m"] = c["transverse"]["c_n_s_per_m"] = 0.0
    for c in components(mapping, "torque_generator"):
        c["damping_n_m_s_per_deg"] = 0.0
        c["initial_torque_n_m"] = 0.0
    for c in components(mapping, "contact"):
        c["normal"]["c"] = 0.0
        c["friction"]["mu"] = 0.0
    table = simulate(parse_parameters(mapping), **TIGHT).table
    mechanical = (table.energy_kinetic_j + table.energy_potential_j + table.energy_elastic_j).to_numpy()
    scale = table.energy_kinetic_j.iloc[0]
    assert np.max(np.abs(table.energy_dissipated_j)) < 1e-8 * scale
    assert np.max(np.abs(mechanical - mechanical[0])) < 1e-7 * scale
    assert table.energy_elastic_j.max() > 0.1 * scale          # energy really went into springs


def test_free_flight_com_is_a_parabola():
    """Without contact, internal torques (tau0 != 0) and wobbling do not move the
    whole-body COM off its ballistic path."""
    mapping = seed_mapping()
    mapping["components"] = {k: c for k, c in mapping["components"].items() if c["type"] != "contact"}
    for c, tau0 in zip(components(mapping, "torque_generator"), (40.0, -60.0, 80.0)):
        c["initial_torque_n_m"] = tau0
    result = simulate(parse_parameters(mapping), duration_s=0.1, **TIGHT)
    table = result.table
    t = table.time_from_touchdown_s.to_numpy()
    v0 = -math.sqrt(2 * 9.81 * 0.43)
    expected_y = table.com_body_y_m.iloc[0] + v0 * t - 0.5 * 9.81 * t ** 2
    assert np.max(np.abs(table.com_body_y_m - expected_y)) < 1e-9
    assert np.max(np.abs(table.com_body_x_m - table.com_body_x_m.iloc[0])) < 1e-9
    assert np.ptp(table.joint_angle_hip_rad) > 0.01          # the body did move internally


@pytest.mark.parametrize("variant", VARIANTS)
def test_grf_impulse_equals_momentum_change(variant):
    """integral(GRF) - M g T = M (v_com(T) - v_com(0)), in x and y."""
    params = parse_parameters(seed_mapping())
    result = simulate(params, variant=variant, output_rate_hz=40000.0, **TIGHT)
    table = result.table
    mass = sum(b.mass_kg for b in result.packed.assembly.bodies)
    t = table.time_from_touchdown_s.to_numpy()
    impulse_x = np.trapezoid(table.grf_x_n, t)
    impulse_y = np.trapezoid(table.grf_y_n, t) - mass * 9.81 * t[-1]
    dp_x = mass * (table.com_body_vx_m_per_s.iloc[-1] - table.com_body_vx_m_per_s.iloc[0])
    dp_y = mass * (table.com_body_vy_m_per_s.iloc[-1] - table.com_body_vy_m_per_s.iloc[0])
    scale = mass * math.sqrt(2 * 9.81 * 0.43)
    assert abs(impulse_y - dp_y) < 1e-4 * scale
    assert abs(impulse_x - dp_x) < 1e-4 * scale
    assert abs(dp_y) > 0.3 * scale


def _acceleration(table, column):
    t = table.time_from_touchdown_s.to_numpy()
    return np.gradient(np.gradient(table[column].to_numpy(), t), t)


def test_joint_reaction_forces_obey_newton_on_single_bodies():
    """Ankle: shank-on-foot force = m_f a_f - GRF - m_f g. Hip: the thigh pushes
    the trunk with -jrf_hip, so jrf_hip = -(sum m a)_trunk - M_trunk g. Accelerations
    here come from finite differences of the COM paths, not from the solver."""
    params = parse_parameters(seed_mapping())
    table = simulate(params, output_rate_hz=40000.0, **TIGHT).table
    inner = slice(400, -400)                                  # away from the difference edges
    m_foot = params.bodies["foot"].mass_kg
    for axis, g in (("x", 0.0), ("y", -9.81)):
        ankle = m_foot * _acceleration(table, f"com_foot_{axis}_m") - table[f"grf_{axis}_n"] - m_foot * g
        trunk, soft = params.bodies["trunk"], params.bodies["trunk_soft"]
        hip = -(trunk.mass_kg * _acceleration(table, f"com_trunk_{axis}_m")
                + soft.mass_kg * _acceleration(table, f"com_trunk_soft_{axis}_m")) \
            + (trunk.mass_kg + soft.mass_kg) * g
        for expected, column in ((ankle, "jrf_ankle"), (hip, "jrf_hip")):
            error = np.abs(expected[inner] - table[f"{column}_{axis}_n"].to_numpy()[inner])
            assert error.max() < 2e-3 * np.abs(table[f"{column}_y_n"]).max()


def _sag_setup(angle_deg, k1, k3=0.0, attachments=None, rest_in_bone_m=(0.0, 0.0)):
    """Chain held still with the shank at angle_deg; heavily damped soft tissue settles."""
    mapping = seed_mapping()
    mapping["initial"]["drop_height_m"] = 0.0
    mapping["initial"]["angles_deg"]["shank"] = angle_deg
    mapping["bodies"]["shank_soft"]["rest_in_bone_m"] = list(rest_in_bone_m)
    mapping["components"] = {k: c for k, c in mapping["components"].items() if c["type"] == "soft_tissue_coupling"}
    shank = mapping["components"]["shank_coupling"]
    mass = mapping["bodies"]["shank_soft"]["mass_kg"]
    damping = 2.0 * math.sqrt(2 * k1 * mass)                    # overdamped: settles fast
    for direction in ("axial", "transverse"):
        shank[direction] = {"k1_n_per_m": k1, "k3_n_per_m3": k3, "c_n_s_per_m": damping}
    shank["attachments_along_m"] = attachments
    locked = ("foot_x_m", "foot_y_m", "angle_foot_rad", "angle_shank_rad", "angle_thigh_rad", "angle_trunk_rad")
    # the equilibria below are asserted to 1e-9 m and rad: the integrator's absolute tolerance
    # (the model's default 3e-5 is set for landings) well below that
    result = simulate(parse_parameters(mapping), duration_s=1.0, output_rate_hz=100.0,
                      locked_coordinates=locked, rtol=1e-8, atol=1e-11)
    return result, mass


def test_static_sag_along_a_vertical_bone_is_mg_over_k():
    """Vertical shank (180 deg, axis pointing down): two axial springs hold the
    soft tissue, 2 k1 d = m g."""
    k1 = 2.0e4
    result, mass = _sag_setup(180.0, k1)
    table = result.table
    assert result.ok
    assert table.wobble_shank_soft_axial_m.iloc[-1] == pytest.approx(mass * 9.81 / (2 * k1), rel=1e-6)
    assert abs(table.wobble_shank_soft_transverse_m.iloc[-1]) < 1e-9
    assert abs(table.com_shank_y_m.iloc[-1] - table.com_shank_y_m.iloc[0]) < 1e-12


def test_static_sag_with_cubic_spring():
    """2 (k1 d + k3 d^3) = m g, solved independently by bisection."""
    k1, k3 = 1.0e4, 5.0e7
    result, mass = _sag_setup(180.0, k1, k3)
    lo, hi = 0.0, mass * 9.81 / (2 * k1)
    for _ in range(100):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if 2 * (k1 * mid + k3 * mid ** 3) < mass * 9.81 else (lo, mid)
    assert result.table.wobble_shank_soft_axial_m.iloc[-1] == pytest.approx(lo, rel=1e-6)


def test_static_sag_across_a_horizontal_bone():
    """Horizontal shank (90 deg): gravity is transverse (n = (0, -1)); symmetric
    attachments give 2 k1 d = m g and no rotation."""
    k1 = 3.0e4
    result, mass = _sag_setup(90.0, k1, attachments=[-0.15, 0.15])
    table = result.table
    assert table.wobble_shank_soft_transverse_m.iloc[-1] == pytest.approx(mass * 9.81 / (2 * k1), rel=1e-6)
    assert abs(table.wobble_shank_soft_angle_rad.iloc[-1]) < 1e-9
    assert abs(table.wobble_shank_soft_axial_m.iloc[-1]) < 1e-9


def test_static_sag_is_measured_from_a_rest_offset():
    """A rider resting off the bone axis (like viscera or arms): the springs hold
    it at its rest position, so on a vertical bone it sags 2 k1 d = m g below
    that rest position, not below the bone COM."""
    k1, rest = 2.0e4, (0.06, -0.04)
    result, mass = _sag_setup(180.0, k1, attachments=[-0.1, 0.1], rest_in_bone_m=rest)
    table = result.table
    assert result.ok
    assert table.wobble_shank_soft_axial_m.iloc[-1] == pytest.approx(mass * 9.81 / (2 * k1), rel=1e-6)
    assert abs(table.wobble_shank_soft_transverse_m.iloc[-1]) < 1e-9
    # the rider's COM in the bone frame: its rest offset plus the sag along the (downward) axis
    e, n = np.array([0.0, -1.0]), np.array([-1.0, 0.0])          # e(180 deg), n(180 deg)
    offset = table[["com_shank_soft_x_m", "com_shank_soft_y_m"]].iloc[-1].to_numpy() \
        - table[["com_shank_x_m", "com_shank_y_m"]].iloc[-1].to_numpy()
    assert offset @ e == pytest.approx(rest[0] + mass * 9.81 / (2 * k1), rel=1e-6)
    assert offset @ n == pytest.approx(rest[1], abs=1e-9)
