"""The candidate physics library (model/library/): each extension at size zero
is the base model, keeps the energy balance at its default size, shows the
signature written in its module when re-measured by simulation, and refuses
bad values in one line naming the extension and the parameter."""
import copy
import math
from pathlib import Path

import numpy as np
import pytest
import yaml

from model import parameter_value
from model.errors import ParameterError
from model.library import (CANDIDATES, ENTRIES, EXTENSIONS, NOT_YET_CANDIDATES, apply_all, candidates, measure_extension,
                           measure_signature)
from model.library.report import markdown, page_section
from model.simulation import simulate

ROOT = Path(__file__).resolve().parents[1]
SEED = ROOT / "model" / "params" / "pain_challis_2006.yaml"
TIGHT = {"rtol": 1e-10, "atol": 1e-12}
ADDS_A_BODY = {"viscera": "viscera", "arm_mass": "arms"}


def seed_mapping():
    return yaml.safe_load(SEED.read_text())


def total_energy(table):
    return (table.energy_kinetic_j + table.energy_potential_j + table.energy_elastic_j
            + table.energy_dissipated_j).to_numpy()


@pytest.fixture(scope="module")
def base_tight():
    return simulate(seed_mapping(), **TIGHT).table


@pytest.fixture(scope="module")
def measured():
    """Every extension's signature records, measured once for the module."""
    return {name: measure_extension(extension, seed_mapping()) for name, extension in ENTRIES.items()}


@pytest.mark.parametrize("name", sorted(ENTRIES))
def test_size_zero_is_the_base_model(name, base_tight):
    """Every column of the base table, to round-off. The ideal plate keeps its
    (unmoving) observer states, which enter the integrator's error norm and so
    change its step sequence: there round-off is that of two step sequences at
    rtol 1e-10 through a landing with friction stick-slip, about 1e-8 of a peak."""
    extension = ENTRIES[name]
    table = simulate(extension.apply(seed_mapping(), **{extension.size: 0.0}), **TIGHT).table
    tolerance = 1e-6 if name == "plate_dynamics" else 1e-9
    for column in base_tight.columns:
        peak = np.abs(base_tight[column]).max()
        np.testing.assert_allclose(table[column], base_tight[column], rtol=0, atol=tolerance * max(peak, 1e-12),
                                   err_msg=column)


@pytest.mark.parametrize("name", sorted(ADDS_A_BODY))
def test_a_small_added_body_converges_to_the_base(name, base_tight):
    """Halving the mass tenfold shrinks the change tenfold (to first order), towards nothing."""
    changes = []
    for mass_kg in (0.5, 0.05):
        table = simulate(ENTRIES[name].apply(seed_mapping(), mass_kg=mass_kg), **TIGHT).table
        changes.append(np.abs(table.grf_y_n - base_tight.grf_y_n).max())
    assert changes[1] < 0.2 * changes[0]
    assert changes[1] < 1e-3 * base_tight.grf_y_n.max()


@pytest.mark.parametrize("name", sorted(ENTRIES))
def test_energy_balance_at_the_default_size(name):
    """Kinetic + potential + elastic + dissipated constant, as for the base model
    (tests/test_model_physics.py), with the extension at its defaults."""
    result = simulate(ENTRIES[name].apply(seed_mapping()), **TIGHT)
    table = result.table
    assert result.ok, result.flags
    energy = total_energy(table)
    assert table.energy_dissipated_j.iloc[-1] > 0.5 * table.energy_kinetic_j.iloc[0]
    assert np.max(np.abs(energy - energy[0])) < 1e-6 * table.energy_kinetic_j.iloc[0]


def undamped_seed():
    """No damper, no active torque, frictionless contacts: the base dissipates nothing."""
    mapping = seed_mapping()
    for c in mapping["components"].values():
        if c["type"] == "soft_tissue_coupling":
            c["axial"]["c_n_s_per_m"] = c["transverse"]["c_n_s_per_m"] = 0.0
        elif c["type"] == "torque_generator":
            c["damping_n_m_s_per_deg"] = c["initial_torque_n_m"] = 0.0
        elif c["type"] == "contact":
            c["normal"]["c"] = 0.0
            c["friction"]["mu"] = 0.0
    return mapping


def test_bottoming_stores_what_it_takes():
    """The bottoming term is conservative: in an undamped landing it dissipates
    nothing, yet it carries force (the pad compresses less)."""
    base = simulate(undamped_seed(), **TIGHT).table
    table = simulate(ENTRIES["heel_pad_bottoming"].apply(undamped_seed()), **TIGHT).table
    scale = table.energy_kinetic_j.iloc[0]
    assert np.max(np.abs(table.energy_dissipated_j)) < 1e-8 * scale
    mechanical = total_energy(table)
    assert np.max(np.abs(mechanical - mechanical[0])) < 1e-7 * scale
    assert table.contact_heel_penetration_m.max() < base.contact_heel_penetration_m.max() - 2e-5


def test_hysteresis_dissipates_in_an_otherwise_lossless_landing():
    """Unloading softer than loading loses energy even with every damper off, and the balance holds."""
    table = simulate(ENTRIES["heel_pad_hysteresis"].apply(undamped_seed()), **TIGHT).table
    energy = total_energy(table)
    assert table.energy_dissipated_j.iloc[-1] > 0.05 * table.energy_kinetic_j.iloc[0]
    assert np.max(np.abs(energy - energy[0])) < 1e-6 * table.energy_kinetic_j.iloc[0]


@pytest.mark.parametrize("name", sorted(ADDS_A_BODY))
def test_an_added_body_conserves_mass_and_the_upper_body_centre_of_mass(name):
    mapping = seed_mapping()
    extended = ENTRIES[name].apply(mapping)
    body = ADDS_A_BODY[name]

    def mass_and_moment(bodies):
        on_trunk = [b for b in bodies.values() if b.get("rides_on") == "trunk"]
        return (sum(b["mass_kg"] for b in bodies.values()),
                sum(b["mass_kg"] * np.array(b["rest_in_bone_m"], dtype=float) for b in on_trunk))

    (mass0, moment0), (mass1, moment1) = mass_and_moment(mapping["bodies"]), mass_and_moment(extended["bodies"])
    assert mass1 == pytest.approx(mass0, rel=1e-12)
    np.testing.assert_allclose(moment1, moment0, atol=1e-12)
    share = extended["bodies"][body]["mass_kg"] / mapping["bodies"]["trunk_soft"]["mass_kg"]
    assert extended["bodies"]["trunk_soft"]["moment_of_inertia_kg_m2"] == pytest.approx(
        (1 - share) * mapping["bodies"]["trunk_soft"]["moment_of_inertia_kg_m2"])


@pytest.mark.parametrize("name", sorted(ADDS_A_BODY))
def test_an_added_body_oscillates_at_its_frequency_and_sags_by_g_over_omega_squared(name):
    """On a trunk held still and vertical, the rider settles g / (2 pi f)^2 below
    its rest point (two springs of k1 = m (2 pi f)^2 / 2) and rings about it at the
    damped frequency f sqrt(1 - zeta^2), measured with the library's own
    signature function (its zero crossings)."""
    frequency_hz, zeta = 6.0, 0.05
    mapping = seed_mapping()
    mapping["initial"]["drop_height_m"] = 0.0
    mapping["initial"]["angles_deg"]["trunk"] = 180.0
    extended = ENTRIES[name].apply(mapping, frequency_hz=frequency_hz, damping_ratio=zeta)
    locked = ("foot_x_m", "foot_y_m", "angle_foot_rad", "angle_shank_rad", "angle_thigh_rad", "angle_trunk_rad")
    table = simulate(extended, duration_s=1.0, output_rate_hz=2000.0, locked_coordinates=locked, **TIGHT).table
    body = ADDS_A_BODY[name]
    sag = 9.81 / (2 * math.pi * frequency_hz) ** 2
    axial = table[f"wobble_{body}_axial_m"].to_numpy()
    assert axial.mean() == pytest.approx(sag, rel=0.02)
    record = measure_signature(table.time_from_touchdown_s, axial - sag)
    assert record["frequency_hz"] == pytest.approx(frequency_hz * math.sqrt(1 - zeta ** 2), rel=0.01)


@pytest.mark.parametrize("name", sorted(ENTRIES))
def test_the_written_signature_is_what_a_simulation_measures(name, measured):
    written = ENTRIES[name].signature
    record = measured[name][written.signal]
    assert record["sign"] == written.sign
    assert 1000 * record["peak_time_s"] == pytest.approx(written.peak_ms, abs=max(1.0, 0.1 * written.peak_ms))
    for got, wanted in zip((record["window_start_s"], record["window_end_s"]), written.window_ms):
        assert 1000 * got == pytest.approx(wanted, abs=max(1.0, 0.15 * wanted))
    if written.frequency_hz is None:
        assert record["frequency_hz"] is None
    else:
        assert record["frequency_hz"] == pytest.approx(written.frequency_hz, rel=0.15)


def test_the_library_page_holds_what_the_code_measures(measured):
    page = (ROOT / "docs" / "physics-library.md").read_text()
    assert page_section(page) == markdown(measured=measured), (
        "docs/physics-library.md is stale: paste the output of python -m model library --markdown")


def test_measure_signature_on_a_known_signal():
    """A 40 Hz decaying sine starting at 10 ms, negative first: window, peak,
    sign and frequency as constructed."""
    t = np.arange(0, 0.1, 1e-4)
    started = t >= 0.01
    r = np.where(started, -np.exp(-(t - 0.01) / 0.02) * np.sin(2 * np.pi * 40 * (t - 0.01)), 0.0)
    record = measure_signature(t, r, scale=2.0)
    assert record["sign"] == -1 and record["window_start_s"] == pytest.approx(0.0104, abs=2e-4)
    assert record["frequency_hz"] == pytest.approx(40.0, rel=0.01)
    assert record["relative_size"] == pytest.approx(np.abs(r).max() / 2.0)
    assert measure_signature(t, np.zeros_like(t))["sign"] == 0


@pytest.mark.parametrize("name", sorted(ENTRIES))
def test_apply_leaves_its_input_alone_and_names_what_it_added(name):
    mapping = seed_mapping()
    before = copy.deepcopy(mapping)
    extended = ENTRIES[name].apply(mapping)
    assert mapping == before
    addresses = ENTRIES[name].addresses(extended)
    assert addresses
    for address in addresses:
        parameter_value(simulate(extended, duration_s=0.001).params, address)      # each one exists


@pytest.mark.parametrize("name, values, message", [
    ("viscera", {"mass_kg": 20.0}, r"^viscera\.mass_kg: expected a value from 0 to 15 \(physical bounds: "),
    ("viscera", {"mass_kgs": 2.0}, r"^viscera\.mass_kgs: expected one of the parameters"),
    ("viscera", {"frequency_hz": "fast"}, r"^viscera\.frequency_hz: expected a finite number"),
    ("heel_pad_hysteresis", {"fraction": 0.95}, r"^heel_pad_hysteresis\.fraction: expected a value from 0 to 0\.9"),
    ("torque_onset", {"delay_s": -0.01}, r"^torque_onset\.delay_s: expected a value from 0 to 0\.1"),
    ("plate_dynamics", {"damping_ratio": 0.0}, r"^plate_dynamics\.damping_ratio: expected a value from 0\.01"),
    ("cubic_coupling", {"stiffening": float("nan")}, r"^cubic_coupling\.stiffening: expected a finite number"),
])
def test_a_bad_value_is_one_line_naming_extension_and_parameter(name, values, message):
    with pytest.raises(ParameterError, match=message) as caught:
        ENTRIES[name].apply(seed_mapping(), **values)
    assert "\n" not in str(caught.value)


def _without(type_name):
    mapping = seed_mapping()
    mapping["components"] = {k: c for k, c in mapping["components"].items() if c["type"] != type_name}
    return mapping


@pytest.mark.parametrize("name, base, message", [
    ("viscera", lambda: {**_without("soft_tissue_coupling"),
                         "bodies": {k: b for k, b in seed_mapping()["bodies"].items() if "rides_on" not in b},
                         "variants": {"wobbling": []}},
     r"^bodies: expected a body riding on trunk \(viscera needs it\), got none in the base$"),
    ("torque_onset", lambda: _without("torque_generator"),
     r"^components: expected a torque generator \(torque_onset needs it\)"),
    ("heel_pad_bottoming", lambda: _without("contact"), r"^components: expected a contact"),
    ("viscera", lambda: ENTRIES["viscera"].apply(seed_mapping()), r"^viscera: expected a base without viscera"),
    ("plate_dynamics", lambda: ENTRIES["plate_dynamics"].apply(seed_mapping()),
     r"^force_plate: expected a base without force_plate"),
])
def test_what_the_base_lacks_is_one_line(name, base, message):
    with pytest.raises(ParameterError, match=message):
        ENTRIES[name].apply(base())


def test_an_added_body_heavier_than_the_trunk_soft_tissue_is_refused():
    mapping = seed_mapping()
    mapping["bodies"]["trunk_soft"]["mass_kg"] = 8.0
    with pytest.raises(ParameterError, match=r"^arm_mass\.mass_kg: expected less than the trunk soft tissue's 8 kg "
                                             r"\(bodies\.trunk_soft\.mass_kg\)"):
        ENTRIES["arm_mass"].apply(mapping, mass_kg=9.0)


def test_extensions_combine():
    mapping = seed_mapping()
    both = apply_all(mapping, {"viscera": {}, "arm_mass": {"mass_kg": 6.0}, "torque_onset": None})
    assert {"viscera", "arms"} <= set(both["bodies"])
    assert both["bodies"]["arms"]["mass_kg"] == 6.0
    total = sum(b["mass_kg"] for b in both["bodies"].values())
    assert total == pytest.approx(sum(b["mass_kg"] for b in mapping["bodies"].values()))
    assert simulate(both).ok
    with pytest.raises(ParameterError, match=r"^visceras: expected an extension, one of"):
        apply_all(mapping, {"visceras": {}})


def test_plate_dynamics_records_a_lagging_force_and_leaves_the_body_alone():
    """The recorded GRF differs from the true contact force; the true force, the
    motion and the energies are the base model's to within the integrator's tolerance."""
    base = simulate(seed_mapping(), **TIGHT).table
    table = simulate(ENTRIES["plate_dynamics"].apply(seed_mapping()), **TIGHT).table
    peak = base.grf_y_n.max()
    np.testing.assert_allclose(table.grf_contact_y_n, base.grf_y_n, atol=1e-6 * peak)
    np.testing.assert_allclose(table.angle_trunk_rad, base.angle_trunk_rad, atol=1e-9)
    assert np.abs(table.grf_y_n - table.grf_contact_y_n).max() > 0.05 * peak


def test_the_diagnosis_tries_on_each_landing_exactly_the_entries_calibrated_on_it():
    assert CANDIDATES["heel"] == tuple(EXTENSIONS)
    assert set(CANDIDATES["heel"]) | set(NOT_YET_CANDIDATES) == set(ENTRIES)
    assert not set(CANDIDATES["heel"]) & set(NOT_YET_CANDIDATES)
    assert set(CANDIDATES["forefoot"]) == set(ENTRIES) - {"two_feet"}      # not a candidate on any landing yet
    calibration = yaml.safe_load((ROOT / "pipeline" / "diagnosis" / "calibration.yaml").read_text())
    assert set(calibration["reduction_thresholds"]) - {"pair"} == set(candidates("heel"))
    for landing, section in calibration["landings"].items():
        assert set(section["reduction_thresholds"]) - {"pair"} == set(candidates(landing))
    with pytest.raises(ParameterError, match=r"^landing: expected one of \['forefoot', 'heel'\]"):
        candidates("toe")


def test_the_reflex_resists_the_rotation_after_its_delay():
    """stretch_reflex: nothing changes before the delay has let the stretch through (two lags of D/2:
    under 1 % of the reflex's effect in the first D/4), and afterwards the knee flexes less."""
    base = simulate(seed_mapping(), **TIGHT).table
    extended = simulate(ENTRIES["stretch_reflex"].apply(seed_mapping(), gain_n_m_s_per_rad=50.0, delay_s=0.04),
                        **TIGHT).table
    change = (extended.joint_angle_knee_rad - base.joint_angle_knee_rad).to_numpy()
    t = base.time_from_touchdown_s.to_numpy()
    assert np.max(np.abs(change[t <= 0.01])) < 0.01 * np.max(np.abs(change))
    assert change[-1] < 0 and np.argmax(np.abs(change)) > np.searchsorted(t, 0.04)


def test_a_batch_mixing_sets_with_and_without_the_reflex_states_integrates_each_as_alone():
    from model import simulate_batch

    sets = [seed_mapping(), ENTRIES["stretch_reflex"].apply(seed_mapping()), seed_mapping()]
    batch = simulate_batch(sets, duration_s=0.05, output_rate_hz=2000.0, threads=2)
    for mapping, result in zip(sets, batch):
        alone = simulate(mapping, duration_s=0.05, output_rate_hz=2000.0)
        assert np.array_equal(result.table.grf_y_n.to_numpy(), alone.table.grf_y_n.to_numpy())


def test_two_feet_landing_together_are_the_lumped_foot_and_the_second_heel_strikes_a_gap_later(base_tight):
    """Each contact split in two at the same point, carrying 0.4 and 0.6 of the law with no gap: the
    lumped foot's forces (to integrator accuracy). With a heel gap g, the second heel is compressed by
    what the heel point is below -g, and first pushes no sooner than g / v0 (v0 the touchdown speed,
    heel first from 0.43 m; the first heel brakes it)."""
    split = seed_mapping()
    for label, contact in list(split["components"].items()):
        if contact["type"] == "contact":
            split["components"][label + "_2"] = {**copy.deepcopy(contact), "force_share": 0.4}
            contact["force_share"] = 0.6
    table = simulate(split, **TIGHT).table
    peak = base_tight.grf_y_n.max()
    np.testing.assert_allclose(table.grf_y_n, base_tight.grf_y_n, atol=1e-6 * peak)
    gap = 0.005
    feet = simulate(ENTRIES["two_feet"].apply(seed_mapping(), heel_gap_m=gap), **TIGHT).table
    v0 = math.sqrt(2 * 9.81 * 0.43)
    np.testing.assert_allclose(feet.contact_heel_2_penetration_m, np.maximum(0.0, -(feet.heel_y_m + gap)),
                               atol=1e-15)
    np.testing.assert_allclose(feet.contact_heel_penetration_m, np.maximum(0.0, -feet.heel_y_m), atol=1e-15)
    pushing = (feet.contact_heel_2_fy_n > 0).to_numpy()
    assert gap / v0 <= feet.time_from_touchdown_s[pushing].iloc[0] < 0.010
    assert feet.contact_metatarsal_heads_2_fy_n.max() > 0          # forefoot gap 0 by default: lands with the first
    assert feet.contact_heel_fy_n.max() > feet.contact_heel_2_fy_n.max()
