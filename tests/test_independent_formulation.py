"""Cross-check of model.simulate against an independent formulation.

tests/reference_model writes the same contract (docs/model-parameters.md) in
maximal coordinates with Lagrange multipliers. First the reference itself is held
to physics with known answers (energy, momentum, a closed-form oscillator, weld
versus merge); then the production model must match it within 0.5 % of each
signal's peak, pointwise over 0-100 ms, on two different parameter sets.
"""
from __future__ import annotations

import copy
import math
from pathlib import Path

import numpy as np
import pytest
import yaml
from scipy.integrate import simpson

from reference_model import build_system, integrate, simulate_reference, touchdown_state
from reference_model.assembly import Body, Coupling, System
from reference_model.forces import coupling_state, point_kinematics
from reference_model.examples import (conservative_parameters, of_type, perturbed_parameters, table_parameters,
                                      with_arms, with_touchdown_motion, with_viscera, without_damping)

SEED_FILE = Path(__file__).resolve().parents[1] / "model" / "params" / "pain_challis_2006.yaml"
SIGNALS = ["grf_x_n", "grf_y_n"] + [f"jrf_{j}_{a}_n" for j in ("ankle", "knee", "hip") for a in "xy"]


def _without_contact(params):
    p = copy.deepcopy(params)
    p["components"] = {k: c for k, c in p["components"].items() if c["type"] != "contact"}
    return p


def _with_offset_riders(params):
    return with_arms(with_viscera(params))


# ---- the reference model against physics --------------------------------------------

@pytest.mark.parametrize("params", [conservative_parameters(),
                                    without_damping(with_touchdown_motion(_with_offset_riders(perturbed_parameters())))],
                         ids=["perturbed", "offset riders, moving touchdown"])
def test_energy_is_conserved_without_dissipation_while_the_heel_is_down(params):
    """No damping anywhere and unsaturated friction: kinetic + gravitational +
    elastic energy (couplings with k3 and rest offsets, torque springs with τ0,
    heel pad, friction spring) must stay constant. A wrong sign in any force law
    or in the coupling's reaction couple breaks this."""
    out = simulate_reference(params, variant="wobbling", times_s=np.linspace(0, 0.018, 37))
    assert out["grf_y_n"].iloc[1:].min() > 0.0          # the heel stayed down in this window
    assert out["grf_y_n"].max() > 1000.0                # and the window is not trivial
    assert np.ptp(out["energy_j"]) < 1e-7 * out["energy_j"].iloc[0]


def test_free_flight_conserves_momentum_about_the_centre_of_mass():
    """Without contact only gravity is external: linear momentum changes by −M g t
    and angular momentum about the system COM is constant, even though τ0 and the
    couplings (with k3 and rest offsets) drive internal motion."""
    params = _without_contact(_with_offset_riders(perturbed_parameters()))
    system = build_system(params, variant="wobbling")
    out = simulate_reference(params, variant="wobbling", times_s=np.linspace(0, 0.05, 6))
    names, mass = [b.name for b in system.bodies], np.array([b.mass_kg for b in system.bodies])
    col = lambda suffix: out[[f"{n}_{suffix}" for n in names]].to_numpy()
    x, y, vx, vy = col("x_m"), col("y_m"), col("vx_m_per_s"), col("vy_m_per_s")
    omega, inertia = col("omega_rad_per_s"), np.array([b.inertia_kg_m2 for b in system.bodies])
    g, total = params["gravity_m_per_s2"], mass.sum()
    px, py = vx @ mass, vy @ mass
    np.testing.assert_allclose(px, 0.0, atol=1e-8)
    np.testing.assert_allclose(py, py[0] - total * g * out["time_from_touchdown_s"], rtol=1e-9)
    xc, yc = (x @ mass) / total, (y @ mass) / total
    vxc, vyc = px / total, py / total
    # counter-clockwise angular momentum; θ and ω are clockwise positive
    spin = (((x - xc[:, None]) * (vy - vyc[:, None]) - (y - yc[:, None]) * (vx - vxc[:, None])) @ mass
            - omega @ inertia)
    assert np.max(np.abs(np.diff(omega, axis=0))) > 0.1     # the segments really rotated
    np.testing.assert_allclose(spin, spin[0], atol=1e-8)


def test_coupling_damping_dissipates_c_times_rate_squared():
    """Free flight, only the couplings damped: the energy lost equals
    ∫ Σ c ḋ² dt, with the bone-frame offsets d rebuilt here from body positions
    and differentiated numerically (so the frame-rotation part of ḋ is checked)."""
    params = _without_contact(_with_offset_riders(perturbed_parameters()))
    for comp in of_type(params, "torque_generator"):
        comp["damping_n_m_s_per_deg"] = 0.0
    system = build_system(params, variant="wobbling")
    q0, v0 = touchdown_state(system, params)
    # spin the whole body clockwise at 15 rad/s so the bone frames turn while the
    # soft tissue is flung outwards: ḋ then differs a lot from the lab-frame rate
    spin_rad_per_s, centre = 15.0, q0[0:2]
    for i in range(len(system.bodies)):
        r = q0[3 * i:3 * i + 2] - centre
        v0[3 * i:3 * i + 3] += (spin_rad_per_s * r[1], -spin_rad_per_s * r[0], spin_rad_per_s)
    times = np.linspace(0.0, 0.025, 1001)
    out = integrate(system, q0, v0, times_s=times)
    power = np.zeros_like(times)
    for c in system.couplings:
        bone, soft = system.bodies[c.bone].name, system.bodies[c.rider].name
        theta_b, theta_s = out[f"{bone}_angle_rad"].to_numpy(), out[f"{soft}_angle_rad"].to_numpy()
        e_b = np.stack([np.sin(theta_b), np.cos(theta_b)], axis=1)
        n_b = np.stack([np.cos(theta_b), -np.sin(theta_b)], axis=1)
        e_s = np.stack([np.sin(theta_s), np.cos(theta_s)], axis=1)
        centres = out[[f"{soft}_x_m", f"{soft}_y_m"]].to_numpy() - out[[f"{bone}_x_m", f"{bone}_y_m"]].to_numpy()
        for along in c.attachments_along_m:
            d = centres + along * (e_s - e_b) - c.rest[0] * e_b - c.rest[1] * n_b
            for direction, (_, _, damping) in zip((e_b, n_b), (c.axial, c.transverse)):
                rate = np.gradient(np.sum(d * direction, axis=1), times, edge_order=2)
                power += damping * rate ** 2
    lost = out["energy_j"].iloc[0] - out["energy_j"].to_numpy()
    dissipated = np.concatenate([[0.0], np.cumsum(0.5 * (power[1:] + power[:-1]) * np.diff(times))])
    assert lost[-1] > 0.1                                   # damping really acted
    np.testing.assert_allclose(lost, dissipated, atol=1e-3 * lost[-1])


def test_joint_reaction_forces_carry_each_body_momentum():
    """Impulse-momentum per rigid body with the reported forces: the foot feels
    ground and ankle force; each composite leg segment the joint forces at both
    ends (proximal on distal = +, the reaction = −). Integrated forces are
    independent of how the multipliers were turned into forces."""
    times = np.linspace(0.0, 0.03, 1201)
    params = perturbed_parameters()
    out = simulate_reference(params, variant="rigid", times_s=times)
    g = params["gravity_m_per_s2"]
    bodies = params["bodies"]
    mass = {"foot": bodies["foot"]["mass_kg"]}
    for seg in ("shank", "thigh", "trunk"):
        mass[seg] = bodies[seg]["mass_kg"] + bodies[f"{seg}_soft"]["mass_kg"]
    jrf = {j: out[[f"jrf_{j}_x_n", f"jrf_{j}_y_n"]].to_numpy() for j in ("ankle", "knee", "hip")}
    grf = out[["grf_x_n", "grf_y_n"]].to_numpy()
    net = {"foot": grf + jrf["ankle"], "shank": jrf["knee"] - jrf["ankle"],
           "thigh": jrf["hip"] - jrf["knee"], "trunk": -jrf["hip"]}
    for body, force in net.items():
        impulse = simpson(force, x=times, axis=0) - np.array([0.0, mass[body] * g * times[-1]])
        velocity = out[[f"{body}_vx_m_per_s", f"{body}_vy_m_per_s"]].to_numpy()
        change = mass[body] * (velocity[-1] - velocity[0])
        scale = simpson(np.abs(force), x=times, axis=0).max()
        np.testing.assert_allclose(impulse, change, atol=2e-4 * scale, err_msg=body)


def test_coupled_pair_oscillates_at_the_closed_form_frequency():
    """One bone and its soft tissue, alone, no gravity: an axial relative velocity
    u0 gives μ d̈ + 2c ḋ + 2k d = 0 (two attachments), so
    d(t) = u0/ω_d · exp(−c t/μ) · sin(ω_d t)."""
    k_n_per_m, c_n_s_per_m, u0_m_per_s, theta = 2.0e5, 150.0, 0.5, 0.3
    bone, soft = Body("bone", 2.68, 3.8e-3), Body("soft", 5.56, 0.0132)
    coupling = Coupling("shank", 0, 1, (0.0, 0.0), (-0.1775, 0.2325), (k_n_per_m, 0.0, c_n_s_per_m), (3.0e5, 0.0, 100.0))
    system = System((bone, soft), (), (coupling,), (), (), 0.0, {0: ("bone",), 1: ("soft",)}, {})
    axis = np.array([math.sin(theta), math.cos(theta)])
    q0 = np.array([0.0, 0.0, theta, 0.0, 0.0, theta])
    total_kg = bone.mass_kg + soft.mass_kg       # zero total momentum, relative speed u0
    v_bone, v_soft = -soft.mass_kg / total_kg * u0_m_per_s * axis, bone.mass_kg / total_kg * u0_m_per_s * axis
    v0 = np.array([*v_bone, 0.0, *v_soft, 0.0])
    times = np.linspace(0.0, 0.05, 51)
    out = integrate(system, q0, v0, times_s=times)
    d = (out[["soft_x_m", "soft_y_m"]].to_numpy() - out[["bone_x_m", "bone_y_m"]].to_numpy()) @ axis
    mu = bone.mass_kg * soft.mass_kg / (bone.mass_kg + soft.mass_kg)
    decay, omega_d = c_n_s_per_m / mu, math.sqrt(2 * k_n_per_m / mu - (c_n_s_per_m / mu) ** 2)
    expected = u0_m_per_s / omega_d * np.exp(-decay * times) * np.sin(omega_d * times)
    np.testing.assert_allclose(d, expected, atol=1e-9)
    np.testing.assert_allclose(out["bone_angle_rad"], theta, atol=1e-12)   # axial pull makes no moment


@pytest.mark.parametrize("variant", ["rigid", "rigid_legs"])
def test_rigid_by_weld_constraints_equals_rigid_by_merged_bodies(variant):
    """Riders resting off their bone's COM (viscera, arms) and a turning
    touchdown: the composite's COM shift and parallel-axis inertia must give
    what weld constraints on the separate bodies give."""
    times = np.linspace(0.0, 0.03, 31)
    params = with_touchdown_motion(_with_offset_riders(perturbed_parameters()))
    merged = simulate_reference(params, variant=variant, times_s=times)
    welded = simulate_reference(params, variant=variant, times_s=times, rigid_method="weld")
    for signal in SIGNALS:
        peak = merged[signal].abs().max()
        np.testing.assert_allclose(welded[signal], merged[signal], atol=1e-6 * peak, err_msg=signal)


def test_the_soft_tissue_lowers_the_impact_peak():
    """The seed's qualitative finding (Pain & Challis 2006, Table 5 and text): the
    rigid model has a higher vertical GRF peak than the wobbling one."""
    times = np.linspace(0.0, 0.012, 49)
    wobbling = simulate_reference(table_parameters(), variant="wobbling", times_s=times)
    rigid = simulate_reference(table_parameters(), variant="rigid", times_s=times)
    assert rigid["grf_y_n"].max() > 1.1 * wobbling["grf_y_n"].max()


def test_touchdown_state_has_the_asked_for_motion():
    """The reference's own touchdown: lowest first-contact point at the origin,
    the whole-body COM at the asked velocity, every rider at its rest point on
    its bone and moving with it (d = 0, d' = 0)."""
    params = with_touchdown_motion(_with_offset_riders(perturbed_parameters()))
    system = build_system(params, variant="wobbling")
    q, v = touchdown_state(system, params)
    masses = np.array([b.mass_kg for b in system.bodies])
    velocity = (masses @ v.reshape(-1, 3)[:, :2]) / masses.sum()
    np.testing.assert_allclose(velocity, params["initial"]["com_velocity_m_per_s"], atol=1e-12)
    heel = next(c for c in system.contacts if c.name == "heel")
    np.testing.assert_allclose(point_kinematics(q, v, heel.body, heel.point)[0], 0.0, atol=1e-12)
    for c in system.couplings:
        for along in c.attachments_along_m:
            offset, rate, _ = coupling_state(q, v, c, along)
            np.testing.assert_allclose(offset, 0.0, atol=1e-12)
            np.testing.assert_allclose(rate, 0.0, atol=1e-12)
    omega = {b.name: v[3 * i + 2] for i, b in enumerate(system.bodies)}
    assert omega["trunk"] == pytest.approx(math.radians(60.0)) and omega["viscera"] == omega["trunk"]


# ---- production model against the reference --------------------------------------------

def _seed_parameters():
    return yaml.safe_load(SEED_FILE.read_text())


def _library(name, **values):
    """The seed with a library entry at its defaults (or ``values``): the mapping the library itself
    hands out."""
    from model.library import ENTRIES
    return lambda seed: ENTRIES[name].apply(seed, **values)


CASES = {"seed": lambda seed: seed, "perturbed": perturbed_parameters, "viscera": with_viscera, "arms": with_arms,
         "moving touchdown": with_touchdown_motion, "library viscera": _library("viscera"),
         "library arm_mass": _library("arm_mass"),
         "library viscera + arm_mass": lambda seed: _library("arm_mass")(_library("viscera")(seed)),
         "library pad, torque, springs": lambda seed: _library("cubic_coupling")(_library("torque_onset")(
             _library("heel_pad_hysteresis")(_library("heel_pad_bottoming")(seed)))),
         # two feet, the second 8 mm higher at the heel and 4 mm at the forefoot, carrying 40 %
         "library two_feet": _library("two_feet", heel_gap_m=0.008, forefoot_gap_fraction=0.5,
                                      first_foot_share=0.6)}


@pytest.mark.parametrize("which, variant", [("seed", "wobbling"), ("seed", "rigid"), ("seed", "rigid_legs"),
                                            ("perturbed", "wobbling"), ("perturbed", "rigid"),
                                            ("viscera", "wobbling"), ("viscera", "rigid"),
                                            ("arms", "wobbling"), ("arms", "rigid_legs"),
                                            ("moving touchdown", "wobbling"), ("moving touchdown", "rigid"),
                                            ("library viscera", "wobbling"), ("library viscera", "rigid"),
                                            ("library arm_mass", "wobbling"), ("library arm_mass", "rigid_legs"),
                                            ("library viscera + arm_mass", "wobbling"),
                                            ("library pad, torque, springs", "wobbling"),
                                            ("library pad, torque, springs", "rigid"),
                                            ("library two_feet", "wobbling")])
def test_production_model_matches_the_independent_formulation(which, variant):
    """The seed file (heel and toe contacts; the toe lands and its friction
    saturates); a perturbed copy (angles, drop height, joint laws with τ0 and
    an explicit θref, couplings with k3, heel-pad and friction laws); the seed
    with a viscera-like or an arms-like rider off the trunk's COM (wobbling, and
    welded into the trunk composite); the seed touching down turning and moving
    forward; the library's viscera and arm_mass extensions (riders off the
    trunk's COM with their own couplings, the trunk soft tissue's rest point
    moved to keep the upper body's COM), alone and together; and the library's
    contact bottoming and hysteresis, torque activation ramp and cubic springs
    together (the reference has them from the contract); and two feet, the
    second's contacts touching down at a gap and carrying their share."""
    from model.simulation import simulate     # a broken model package fails here, never skips
    params = CASES[which](_seed_parameters())
    table = simulate(copy.deepcopy(params), variant=variant, duration_s=0.1, output_rate_hz=2000.0).table
    times = table["time_from_touchdown_s"].to_numpy()
    assert times[0] == pytest.approx(0.0) and times[-1] == pytest.approx(0.1)
    reference = simulate_reference(params, variant=variant, times_s=times)
    for signal in SIGNALS:
        peak = reference[signal].abs().max()
        error = np.abs(table[signal].to_numpy() - reference[signal].to_numpy())
        worst = int(np.argmax(error))
        assert error[worst] <= 0.005 * peak, (
            f"{which}/{variant} {signal}: |production - reference| = {error[worst]:.1f} N at "
            f"t = {times[worst] * 1e3:.2f} ms, {100 * error[worst] / peak:.2f} % of the peak {peak:.0f} N")
