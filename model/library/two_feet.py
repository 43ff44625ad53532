"""two_feet: the base's one lumped foot lands as two feet that do not reach
the ground together. Every contact pad is split into the first foot's and the
second foot's (``<label>_2``, at the same point of the same foot body, with
the same law and constants): the first carries ``first_foot_share`` of the
law's forces, the second the rest (the contact's ``force_share``), so that two
feet landing together are the base, and a fit that moves the lumped pad's
constants moves both feet's. The second foot's soles sit a gap above the first's (the contact's
``gap_m``, model/components/contact.py): ``heel_gap_m`` at the heel (the
contact farthest toward the foot's lower end, the heel in the seed's body
plan) and ``forefoot_gap_fraction`` times that at every other contact. The
second heel then strikes the gap over the heel's downward speed later: at
about 1 m/s, 5 mm is 5 ms.

The skeleton stays lumped, one leg for both, as in the base: what the entry
adds is the contact's timing, not a second leg's dynamics. The recorded
summed force of two plates is what it is compared with.
"""
from __future__ import annotations

from model.errors import ParameterError
from model.library.extension import Extension, Parameter, Signature, components_of_type, require

NAME = "two_feet"
SECOND = "_2"                     # the second foot's contact: <label>_2
PARAMETERS = (
    Parameter("heel_gap_m", "how far the second foot's heel is above the first's when the first lands", 0.005,
              0.0, 0.03,
              "ESTIMATE: two feet of a bilateral drop landing reach the plates a few ms apart; 5 mm at a heel "
              "speed of about 1 m/s is 5 ms; bound 30 mm (30 ms: a staggered landing rather than a two-footed "
              "one)"),
    Parameter("forefoot_gap_fraction", "the second foot's forefoot gap over its heel gap", 0.0, 0.0, 2.0,
              "ESTIMATE: default 0, the forefeet landing together and the second heel coming down later "
              "(the foot's rotation onto the heel differs); up to twice the heel's (a second foot landing "
              "flatter)"),
    Parameter("first_foot_share", "the share of each pad's constants the first foot keeps", 0.5, 0.2, 0.8,
              "ESTIMATE: two alike feet halve the lumped pad (0.5); 0.2-0.8 allows one foot up to four times "
              "as stiff as the other, about what a foot on each plate shows: OpenCap subject 5's right plate "
              "carried 64-66 % of the summed peak in both drop jumps, and a refit bounded at 0.3-0.7 ended "
              "at the bound"),
)


def _heel_label(contacts: dict, mapping) -> str:
    """The contact at the point farthest along its body toward the lower end (the heel in the seed's plan)."""
    def along(label):
        contact = contacts[label]
        return float(mapping["bodies"][contact["body"]]["points"][contact["point"]][0])
    return max(contacts, key=along)


def _build(mapping, values):
    if values["heel_gap_m"] == 0.0:
        return mapping                              # two feet landing together: the base itself
    contacts = require(components_of_type(mapping, "contact"), "components", "a contact", NAME)
    heel = _heel_label(contacts, mapping)
    share = values["first_foot_share"]
    for label, contact in list(contacts.items()):
        second = label + SECOND
        if second in mapping["components"] or second in mapping["bodies"]:
            raise ParameterError(f"components.{second}", f"no component of that label ({NAME} adds it)",
                                 "already there")
        twin = {key: (dict(value) if isinstance(value, dict) else value) for key, value in contact.items()}
        lumped = float(contact.get("force_share", 1.0))
        contact["force_share"], twin["force_share"] = share * lumped, (1.0 - share) * lumped
        gap = values["heel_gap_m"] * (1.0 if label == heel else values["forefoot_gap_fraction"])
        twin["gap_m"] = float(contact.get("gap_m", 0.0)) + gap
        mapping["components"][second] = twin
    return mapping


def feet(contact_labels) -> tuple[list, list]:
    """The first and the second foot's contact labels of a model this entry built; with one foot
    (the base, or the entry at size zero) the second list is empty."""
    labels = set(contact_labels)
    second = [label for label in contact_labels if label.endswith(SECOND) and label[:-len(SECOND)] in labels]
    return [label for label in contact_labels if label not in second], second


def _added(mapping):
    contacts = components_of_type(mapping, "contact")
    return [f"{label}.gap_m" for label in contacts if label.endswith(SECOND) and label[:-len(SECOND)] in contacts]


EXTENSION = Extension(
    name=NAME,
    description="Two feet land a little apart in time: the second foot's heel strikes later than the first's, "
                "so the summed heel-strike force rises in two steps instead of one.",
    parameters=PARAMETERS, size="heel_gap_m",
    signature=Signature("grf_y_n", (0.3, 64.3), 3.0, -1, 39.4,
                        "vertical GRF lower through the impact's rise (half the pad meets the ground first; "
                        "peak change near 3 ms), then an oscillation at about 40 Hz from the second heel's "
                        "strike, to about 65 ms"),
    build=_build,
    added=_added)
