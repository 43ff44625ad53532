"""Parameter parsing: the body plan's rules, bad values named by their path,
units converted at the edge, parameters read and set by address."""
import copy
import math
from pathlib import Path

import pytest
import yaml

from model import parameter_addresses, parameter_value, updated   # the package exports them
from model.errors import ParameterError
from model.parameters import parse_parameters
from model.simulation import simulate

SEED = Path(__file__).resolve().parents[1] / "model" / "params" / "pain_challis_2006.yaml"


def seed_mapping():
    return yaml.safe_load(SEED.read_text())


def bone(parent, joint, **extra):
    return {"parent": parent, "joint": joint, "mass_kg": 0.5, "moment_of_inertia_kg_m2": 1e-3, "length_m": 0.1,
            "com_above_midpoint_m": 0.0, **extra}


@pytest.mark.parametrize("edit, path", [
    (lambda m: m["bodies"]["shank"].update(mass_kg=-1), "bodies.shank.mass_kg"),
    (lambda m: m["bodies"]["thigh_soft"].update(moment_of_inertia_kg_m2=0.0),
     "bodies.thigh_soft.moment_of_inertia_kg_m2"),
    (lambda m: m["bodies"]["foot"].update(length_m=float("nan")), "bodies.foot.length_m"),
    (lambda m: m["bodies"]["shank"].update(mass_kgs=2.0), "bodies.shank.mass_kgs"),
    (lambda m: m["bodies"]["thigh_soft"].update(com_above_midpoint_m=0.01), "bodies.thigh_soft.com_above_midpoint_m"),
    (lambda m: m["bodies"]["shank_soft"].update(parent="thigh"), "bodies.shank_soft.parent"),
    (lambda m: m["bodies"]["shank_soft"].update(rides_on="shank_bone"), "bodies.shank_soft.rides_on"),
    (lambda m: m["bodies"]["trunk"].update(joint="neck"), "bodies.trunk.joint"),
    (lambda m: m["bodies"]["foot"].pop("joint"), "bodies.foot.joint"),
    (lambda m: m["bodies"].update(pelvis={k: v for k, v in bone(None, None).items() if v is not None}), "bodies"),
    (lambda m: m["bodies"].update(toes=bone("shank", "mtp")), "bodies.toes.parent"),           # two children
    (lambda m: m["bodies"].update(a=bone("b", "ja"), b=bone("a", "jb")), "bodies.a.parent"),   # a loop
    (lambda m: m["bodies"]["thigh"].update(joint="knee"), "bodies.shank.joint"),              # joint twice
    (lambda m: m["bodies"]["shank"].update(points={"heel": [0.2, 0.0]}), "bodies.foot.points.heel"),
    (lambda m: m["bodies"]["shank"].update(points={"cop": [0.2, 0.0]}), "bodies.shank.points.cop"),
    (lambda m: m["bodies"]["shank"].update(segment="foot"), "bodies.foot.segment"),
    (lambda m: m["variants"].update(rigid=["shank_soft"]), "variants.rigid[0]"),
    (lambda m: m["components"]["knee_torque"].update(stiffness_n_m_per_deg=-10),
     "components.knee_torque.stiffness_n_m_per_deg"),
    (lambda m: m["components"]["knee_torque"].update(joint="elbow"), "components.knee_torque.joint"),
    (lambda m: m["components"]["thigh_coupling"]["axial"].update(k1_n_per_m=-5.0),
     "components.thigh_coupling.axial.k1_n_per_m"),
    (lambda m: m["components"]["thigh_coupling"].update(body="thigh"), "components.thigh_coupling.body"),
    (lambda m: m["components"]["heel"].update(point="elbow"), "components.heel.point"),
    (lambda m: m["components"]["heel"].update(body="hand"), "components.heel.body"),
    (lambda m: m["components"]["heel"]["normal"].update(b="soft"), "components.heel.normal.b"),
    (lambda m: m["components"].update(rocket={"type": "rocket"}), "components.rocket.type"),
    (lambda m: m["components"]["heel"].update(hysteresis={"fraction": 1.0}), "components.heel.hysteresis.fraction"),
    (lambda m: m["components"]["heel"].update(bottoming={"exponent": 1.0}), "components.heel.bottoming.exponent"),
    (lambda m: m["components"]["heel"].update(bottoming={"stiffnes": 1e9}), "components.heel.bottoming.stiffnes"),
    (lambda m: m["components"]["heel"].update(bottoming=[1e9]), "components.heel.bottoming"),
    (lambda m: m["components"]["knee_torque"].update(activation_at_touchdown=1.5),
     "components.knee_torque.activation_at_touchdown"),
    (lambda m: m["components"].update(plate={"type": "force_plate", "plate_response_time_s": -1e-4}),
     "components.plate.plate_response_time_s"),
    (lambda m: m["components"].update(shank=m["components"]["heel"]), "components.shank"),   # a body's name
    (lambda m: m["initial"]["angles_deg"].pop("thigh"), "initial.angles_deg.thigh"),
    (lambda m: m["initial"].update(drop_height_m=-0.4), "initial.drop_height_m"),
    (lambda m: m["initial"].update(com_velocity_m_per_s=[0.0, -2.9]), "initial"),            # and drop height
    (lambda m: m["initial"].update(first_contact=["heel", "elbow"]), "initial.first_contact"),
    (lambda m: m["initial"]["angular_velocities_deg_per_s"].update(shank_soft=10.0),
     "initial.angular_velocities_deg_per_s.shank_soft"),
])
def test_bad_parameter_is_named(edit, path):
    mapping = seed_mapping()
    edit(mapping)
    with pytest.raises(ParameterError) as caught:
        parse_parameters(mapping)
    message = str(caught.value)
    assert message.startswith(f"{path}: expected"), message
    assert "\n" not in message
    assert isinstance(caught.value, ValueError)


def test_message_reads_like_the_contract():
    mapping = seed_mapping()
    mapping["bodies"]["shank"]["mass_kg"] = -1
    with pytest.raises(ParameterError, match=r"^bodies\.shank\.mass_kg: expected a positive number, got -1$"):
        parse_parameters(mapping)


@pytest.mark.parametrize("old", [
    {"segments": {"foot": {}}, "components": []},
    {"bodies": seed_mapping()["bodies"], "components": [{"type": "contact"}]},
])
def test_the_old_layout_is_refused_in_one_line(old):
    with pytest.raises(ParameterError, match=r"^(segments|components): expected the layout of "
                                             r"docs/model-parameters\.md .*got the old layout"):
        parse_parameters({"gravity_m_per_s2": 9.81, "body_mass_kg": 85.0, "initial": {}, **old})


def test_table3_units_become_si():
    params = parse_parameters(seed_mapping())
    ankle = next(c for c in params.components if c.label == "ankle_torque")
    assert ankle.stiffness_n_m_per_rad == pytest.approx(70.0 * 180.0 / math.pi)
    assert ankle.damping_n_m_s_per_rad == pytest.approx(0.50 * 180.0 / math.pi)
    assert params.initial.angles_rad["shank"] == pytest.approx(math.radians(-175.0))


def test_round_trip_through_mapping():
    params = parse_parameters(seed_mapping())
    assert parse_parameters(copy.deepcopy(params.to_mapping())) == params


def test_the_skeleton_is_read_as_a_chain_with_its_joints():
    params = parse_parameters(seed_mapping())
    assert params.plan.skeleton == ("trunk", "thigh", "shank", "foot")
    assert dict(params.plan.joints) == {"hip": ("trunk", "thigh"), "knee": ("thigh", "shank"),
                                        "ankle": ("shank", "foot")}
    assert params.plan.riders == ("shank_soft", "thigh_soft", "trunk_soft")


def test_variants_default_to_the_seeds_three():
    mapping = seed_mapping()
    written = parse_parameters(mapping).variants
    del mapping["variants"]
    derived = parse_parameters(mapping).variants
    assert {k: set(v) for k, v in derived.items()} == {k: set(v) for k, v in written.items()}
    assert set(derived["rigid_legs"]) == {"shank", "thigh"}         # every rider but the root's


def test_every_free_rider_needs_exactly_one_coupling():
    mapping = seed_mapping()
    del mapping["components"]["trunk_coupling"]
    params = parse_parameters(mapping)
    with pytest.raises(ParameterError, match=r"^bodies\.trunk_soft: expected a component that couples it to "
                                             r"trunk \(variant wobbling"):
        simulate(params, variant="wobbling", duration_s=0.001)
    with pytest.raises(ParameterError, match="^bodies.trunk_soft"):
        simulate(params, variant="rigid_legs", duration_s=0.001)
    assert simulate(params, variant="rigid", duration_s=0.001).ok
    mapping = seed_mapping()
    mapping["components"]["second_shank_coupling"] = copy.deepcopy(mapping["components"]["shank_coupling"])
    with pytest.raises(ParameterError, match=r"^components\.second_shank_coupling: expected at most one "
                                             r"coupling per rider \(shank_soft is held by shank_coupling\)"):
        simulate(parse_parameters(mapping), duration_s=0.001)


def test_a_second_force_plate_is_refused():
    mapping = seed_mapping()
    mapping["components"]["plate"] = {"type": "force_plate"}
    mapping["components"]["second_plate"] = {"type": "force_plate"}
    with pytest.raises(ParameterError, match=r"^components\.second_plate: expected one component that records "
                                             r"the ground force \(plate does\)"):
        simulate(parse_parameters(mapping), duration_s=0.001)


def test_unknown_variant_is_named():
    with pytest.raises(ParameterError, match=r"^variant: expected one of \['wobbling', 'rigid', 'rigid_legs'\]"):
        simulate(parse_parameters(seed_mapping()), variant="floppy", duration_s=0.01)


SEED_ADDRESSES = {"heel.normal.a": 1e10, "trunk_coupling.axial.k1_n_per_m": 3e4, "shank_soft.mass_kg": 5.0,
                  "ankle_torque.stiffness_n_m_per_deg": 60, "initial.angles_deg.foot": -90,
                  "gravity_m_per_s2": 9.8}


def test_updated_sets_values_by_address_and_revalidates():
    params = parse_parameters(seed_mapping())
    changed = updated(params, values=SEED_ADDRESSES)
    for address, value in SEED_ADDRESSES.items():
        assert parameter_value(changed, address) == pytest.approx(value)
    heel = next(c for c in changed.components if c.label == "heel")
    assert heel.a == 1e10 and changed.bodies["shank_soft"].mass_kg == 5.0
    assert changed.initial.angles_rad["foot"] == pytest.approx(math.radians(-90.0))
    assert parameter_value(params, "heel.normal.a") == 9.23e9                  # the input is not modified
    assert parameter_value(params, "components.heel.normal.a") == 9.23e9       # the long form works too
    with pytest.raises(ParameterError, match=r"^components\.heel\.normal\.a: expected a non-negative number"):
        updated(params, values={"heel.normal.a": -1.0})


@pytest.mark.parametrize("address, hint", [
    ("heel.nromal.a", "close: heel.normal.a"), ("shank_soft.mass", "close: shank_soft.mass_kg"),
    ("foot.mass_kg.x", ""), ("heel.normal", ""), ("heel..normal.a", ""), ("elbow.mass_kg", "")])
def test_an_unknown_address_is_one_line_naming_it(address, hint):
    params = parse_parameters(seed_mapping())
    for call in (lambda: updated(params, values={address: 1.0}), lambda: parameter_value(params, address)):
        with pytest.raises(ParameterError) as caught:
            call()
        message = str(caught.value)
        assert message.startswith(f"{address}: expected") and "\n" not in message
        assert hint in message


def test_every_address_reads_and_sets_its_value():
    """Each numeric leaf: set it to another value, read the new value back."""
    params = parse_parameters(seed_mapping())
    addresses = parameter_addresses(params)
    assert addresses == sorted(addresses) and set(SEED_ADDRESSES) <= set(addresses)
    assert {"foot.joint_in_body_m[0]", "foot.points.heel[0]", "initial.angular_velocities_deg_per_s.trunk",
            "thigh_soft.rest_in_bone_m[1]", "knee_torque.onset_s"} <= set(addresses)
    for address in addresses:
        value = parameter_value(params, address)
        new = 0.9 * value if value else 0.1          # 0.9: fractions bounded by 1 stay valid
        assert parameter_value(updated(params, values={address: new}), address) == pytest.approx(new), address


def test_a_component_address_parses_only_its_component_and_equals_a_whole_parse():
    """updated() re-parses only the components its addresses name (the body plan, which
    their parse reads, is unchanged); for every component address of the seed, and of a
    set with every library entry on, the set equals a parse of the whole edited mapping,
    in its mapping and in every packed array."""
    import numpy as np

    from model.library import ENTRIES, apply_all
    from model.packed import pack

    everything = parse_parameters(apply_all(seed_mapping(), {name: {} for name in ENTRIES}))
    for params in (parse_parameters(seed_mapping()), everything):
        labels = {c.label for c in params.components}
        addresses = [a for a in parameter_addresses(params) if a.split(".")[0].split("[")[0] in labels]
        assert len(addresses) > 40
        for address in addresses:
            value = parameter_value(params, address)
            new = 0.9 * value if value else 0.1
            fast = updated(params, values={address: new})
            mapping = params.to_mapping()
            label, rest = address.split(".", 1)
            node = mapping["components"][label]
            keys = [int(k) if k.isdigit() else k for k in rest.replace("[", ".").replace("]", "").split(".")]
            for key in keys[:-1]:
                node = node[key]
            node[keys[-1]] = new
            whole = parse_parameters(mapping)
            assert fast.to_mapping() == whole.to_mapping(), address
            for mine, theirs in zip(pack(fast).arrays, pack(whole).arrays):
                np.testing.assert_array_equal(mine, theirs, err_msg=address)


def test_a_reused_assembly_is_the_one_a_fresh_build_gives():
    """pack reuses the assembly of a set whose components alone changed; what it packs (every
    array and the touchdown state) equals a build from scratch, and a set with another touchdown
    state, body or gravity gets an assembly of its own."""
    import numpy as np

    from model.assembly import Assembly, assembly_of
    from model.packed import pack

    params = parse_parameters(seed_mapping())
    stiffer = updated(params, values={"heel.normal.a": 2.0 * parameter_value(params, "heel.normal.a")})
    assert assembly_of(stiffer, "wobbling") is assembly_of(params, "wobbling")
    fresh = Assembly(stiffer, "wobbling")
    np.testing.assert_array_equal(pack(stiffer).y0, np.concatenate([fresh.q0, fresh.qd0, pack(stiffer).y0[30:]]))
    whole = parse_parameters(stiffer.to_mapping())          # another plan object: built anew
    for mine, theirs in zip(pack(stiffer).arrays + (pack(stiffer).y0,), pack(whole).arrays + (pack(whole).y0,)):
        np.testing.assert_array_equal(mine, theirs)
    initial = params.initial.to_mapping()
    later = params.with_initial({**initial, "angles_deg": {**initial["angles_deg"], "trunk": -160.0}})
    heavier = updated(params, values={"shank.mass_kg": 4.0})
    for other in (later, heavier, updated(params, values={"gravity_m_per_s2": 9.0})):
        assert assembly_of(other, "wobbling") is not assembly_of(params, "wobbling")
        np.testing.assert_array_equal(pack(other).y0[:30], np.concatenate(
            [Assembly(other, "wobbling").q0, Assembly(other, "wobbling").qd0]))
    assert not np.array_equal(pack(later).y0, pack(params).y0)


def test_an_address_stays_valid_when_other_components_come_and_go():
    mapping = seed_mapping()
    before = parse_parameters(mapping)
    del mapping["components"]["metatarsal_heads"], mapping["components"]["knee_torque"]
    mapping["components"] = {"toe_pad": {**mapping["components"]["heel"], "point": "toe"}, **mapping["components"]}
    after = parse_parameters(mapping)
    for address in ("heel.normal.a", "trunk_coupling.axial.k1_n_per_m", "ankle_torque.stiffness_n_m_per_deg"):
        assert parameter_value(after, address) == parameter_value(before, address)
        assert parameter_value(updated(after, values={address: 7.0}), address) == 7.0
    assert "knee_torque.stiffness_n_m_per_deg" not in parameter_addresses(after)


def test_composite_of_a_welded_rider_has_the_parts_energy_and_centre_of_mass():
    """A rider with a rest offset, welded: at touchdown the rigid variant's
    composite and the wobbling variant's separate bodies describe one physical
    state, so kinetic and potential energy and the whole-body COM agree. The
    composite's COM shift and parallel-axis inertia are what makes them agree
    while the trunk rotates."""
    mapping = seed_mapping()
    mapping["bodies"]["trunk_soft"]["rest_in_bone_m"] = [0.12, -0.07]
    mapping["components"]["trunk_coupling"]["attachments_along_m"] = [-0.3, 0.3]
    mapping["initial"]["angular_velocities_deg_per_s"] = {"foot": 40.0, "shank": -30.0, "thigh": 50.0, "trunk": 80.0}
    rows = {v: simulate(mapping, variant=v, duration_s=0.001).table.iloc[0] for v in ("wobbling", "rigid")}
    for column in ("energy_kinetic_j", "energy_potential_j", "com_body_x_m", "com_body_y_m", "com_trunk_soft_x_m",
                   "com_body_vx_m_per_s", "com_body_vy_m_per_s"):
        assert rows["rigid"][column] == pytest.approx(rows["wobbling"][column], rel=1e-12, abs=1e-12), column
    assert rows["rigid"]["energy_kinetic_j"] > 1.01 * 0.5 * 87.76 * 2.9046 ** 2      # the rotation counts
