"""The seed's shank and thigh impact tests as parameter sets of the model itself.

Pain & Challis (2006, Methods) measured soft-tissue motion in controlled
impacts: the subject stamps one foot down on a force plate, the *shank test*
with the knee flexed 90 deg and the thigh supported on a padded beam, the
*thigh test* with the leg straight and the upper body and other leg
supported. :func:`impact_test_parameters` turns a subject's landing parameter
set (both legs lumped, docs/model-parameters.md) into the parameter set of one
such test: the same components, so the couplings are the subject's own.

- **Bodies**: the thigh and every skeleton body below it (thigh, shank,
  foot) with their riders; what the support holds above the hip (trunk and
  the other leg) is left out, so the hip end is free. In the shank test the
  thigh lies horizontal on the padded beam (knee at 90 deg): its soft tissue,
  pressed between beam and bone, is welded to the bone (the test's
  ``wobbling`` variant welds it), while the shank's soft tissue is free.
- **One leg**: the landing set lumps both legs (seed Table 1), so every mass,
  moment of inertia, coupling, joint and pad constant is divided by
  ``legs_lumped`` (2). Frequencies and damping ratios, which the soft-tissue
  stage measures, are unchanged.
- **Support**: the beam (shank test) and the body support (thigh test) hold
  the thigh's orientation and the limb's place: the thigh angle and the
  chain base's horizontal position are locked coordinates of the simulation
  (``ImpactTest.locked_coordinates``, the model's own constraint), so the
  limb neither topples nor drifts off the plate after the stamp rebounds,
  while it still moves up and down with the plate's reaction.
- **Muscles**: the joint springs and dampers stay; ``initial_torque_n_m`` is
  set to zero (the landing's pre-activation is not the stamp's; the seed gives
  neither).
- **Touchdown**: shank vertical (180 deg), thigh horizontal (90 deg: knee
  forward) in the shank test and vertical in the thigh test (leg straight),
  the foot at ``foot_angle_deg`` (heel first), straight down at
  ``speed_m_per_s``. Without the thigh, the shank test's plate peak is under
  half the seed's 4615 N at any plausible stamping speed: the thigh's mass
  behind the knee is part of the stamp.

It lives in model/ because the fit stage (docs/fit.md) simulates the model side of
Table 4 with fitted couplings through it: a pure mapping-to-mapping function
beside the model it describes, with no pipeline import (model/ imports none).
"""
from __future__ import annotations

import copy
from collections.abc import Mapping
from dataclasses import dataclass

from model.errors import ParameterError
from model.parameters import parse_parameters

# test -> (the topmost body kept, angles of the kept bodies other than 180 deg, bones whose riders the
# support holds)
TESTS = {"shank": ("thigh", {"thigh": 90.0}, ("thigh",)), "thigh": ("thigh", {}, ())}

# per component type: the fields that add up over legs (divided per leg)
_PER_LEG = {
    "soft_tissue_coupling": [("axial", "k1_n_per_m"), ("axial", "k3_n_per_m3"), ("axial", "c_n_s_per_m"),
                             ("transverse", "k1_n_per_m"), ("transverse", "k3_n_per_m3"),
                             ("transverse", "c_n_s_per_m")],
    "torque_generator": [("stiffness_n_m_per_deg",), ("damping_n_m_s_per_deg",), ("initial_torque_n_m",)],
    "contact": [("normal", "a"), ("normal", "c"), ("friction", "stiffness_n_per_m"),
                ("friction", "damping_n_s_per_m")],
}


@dataclass(frozen=True)
class ImpactTest:
    """A test's parameter mapping (with its touchdown in ``initial:``) and the
    coordinates its support holds still (pass to ``model.simulate``)."""

    test: str
    mapping: dict
    locked_coordinates: tuple

    def simulate(self, **options):
        from model.simulation import simulate

        return simulate(self.mapping, locked_coordinates=self.locked_coordinates, **options)


def _scale(entry: dict, fields, factor: float) -> None:
    for path in fields:
        node = entry
        for key in path[:-1]:
            node = node[key]
        node[path[-1]] = node[path[-1]] * factor


def impact_test_parameters(landing: Mapping, /, *, test: str, speed_m_per_s: float,
                           foot_angle_deg: float = -95.0, tilt_deg: float = 0.0,
                           legs_lumped: int = 2) -> ImpactTest:
    """The parameter mapping (with its ``initial:`` block) of one impact test,
    and the coordinates its support locks.

    landing: a landing parameter mapping (docs/model-parameters.md); test
    "shank" or "thigh"; speed_m_per_s [m/s] downward at contact; foot_angle_deg:
    the foot's angle at contact (-90 flat, below -90 heel lower); tilt_deg: the
    tested segment's tilt from the vertical (clockwise +: a stamp is never
    exactly along the bone, and the tilt loads the tissue across it too); legs_lumped:
    how many legs the landing set lumps into one. Raises ParameterError naming
    the option or the component it cannot split per leg.
    """
    if test not in TESTS:
        raise ParameterError("test", f"one of {sorted(TESTS)}", repr(test))
    if not speed_m_per_s > 0:
        raise ParameterError("speed_m_per_s", "a downward speed > 0 [m/s]", speed_m_per_s)
    if int(legs_lumped) != legs_lumped or legs_lumped < 1:
        raise ParameterError("legs_lumped", "a whole number of legs >= 1", legs_lumped)
    source = parse_parameters(landing).to_mapping()          # validated, every default spelled out
    plan = parse_parameters(source).plan
    top, posture, held = TESTS[test]
    if top not in plan.skeleton:
        raise ParameterError("test", f"a landing set with a {top} body", list(plan.skeleton))
    kept_bones = plan.skeleton[plan.skeleton.index(top):]
    kept = set(kept_bones) | {r for bone in kept_bones for r in plan.riders_of(bone)}
    joints = {plan.bodies[b].joint for b in kept_bones[1:]}
    per_leg = 1.0 / legs_lumped

    bodies = {}
    for name, body in source["bodies"].items():
        if name not in kept:
            continue
        body = copy.deepcopy(body)
        body["mass_kg"] *= per_leg
        body["moment_of_inertia_kg_m2"] *= per_leg
        if name == top:
            for key in ("parent", "joint", "joint_in_body_m"):
                body.pop(key, None)
        bodies[name] = body

    components = {}
    for label, entry in source["components"].items():
        named = [entry.get("body"), entry.get("joint")]
        if not any(n in kept or n in joints for n in named if n is not None):
            continue                                   # acts on something the support holds
        kind = entry["type"]
        if kind not in _PER_LEG:
            raise ParameterError(f"components.{label}.type", f"a type the impact test can split per leg "
                                 f"({', '.join(sorted(_PER_LEG))})", repr(kind))
        entry = copy.deepcopy(entry)
        _scale(entry, _PER_LEG[kind], per_leg)
        if kind == "torque_generator":
            entry["initial_torque_n_m"] = 0.0
        components[label] = entry

    with_riders = [bone for bone in kept_bones if plan.riders_of(bone)]
    angles = {bone: posture.get(bone, 180.0) for bone in kept_bones if bone != "foot"}
    angles[test] += float(tilt_deg)
    if "foot" in kept_bones:
        angles["foot"] = float(foot_angle_deg)
    mapping = {
        "name": f"{source.get('name', 'subject')}-{test}-test",
        "gravity_m_per_s2": source["gravity_m_per_s2"],
        "body_mass_kg": source["body_mass_kg"],
        "bodies": bodies,
        "variants": {"wobbling": [b for b in held if b in with_riders], "rigid": with_riders},
        "initial": {"angles_deg": angles,
                    "angular_velocities_deg_per_s": {bone: 0.0 for bone in kept_bones},
                    "com_velocity_m_per_s": [0.0, -float(speed_m_per_s)],
                    "first_contact": source["initial"]["first_contact"]},
        "components": components,
    }
    # the chain's base is its far end from the root (model/assembly.py): its x is the limb's
    return ImpactTest(test, parse_parameters(mapping).to_mapping(), (f"angle_{top}_rad", f"{kept_bones[-1]}_x_m"))
