"""A subject's model parameter set: parse and validate a mapping (from YAML/JSON)
into frozen dataclasses, SI inside.

The layout is the contract in ``docs/model-parameters.md``: the body plan
(model/body_plan.py), the variants, the touchdown state and the components by
label. The only unit conversions are at this edge: ``*_deg`` keys become
radians and the seed's Table-3 units (N m/deg, N m s/deg) become N m/rad and
N m s/rad (done by the torque-generator parser). Every problem raises
:class:`model.errors.ParameterError` naming the parameter path.
"""
from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass, replace

from model.body_plan import BodyPlan, parse_body_plan, parse_variants
from model.errors import ParameterError
from model.validation import mapping, named_entries, number, only_keys, pair

TOP_LEVEL_KEYS = ("name", "gravity_m_per_s2", "body_mass_kg", "bodies", "variants", "initial", "components")
_INITIAL_KEYS = ("angles_deg", "angular_velocities_deg_per_s", "com_velocity_m_per_s", "drop_height_m",
                 "first_contact")
_CURRENT_LAYOUT = "the layout of docs/model-parameters.md (bodies:, and components: by label)"


@dataclass(frozen=True)
class InitialConditions:
    """The touchdown state (placement and velocities: model/assembly.py)."""

    angles_rad: Mapping[str, float]                     # every skeleton body [rad]
    angular_velocities_rad_per_s: Mapping[str, float]   # every skeleton body (clockwise +) [rad/s]
    first_contact: tuple                                # named body points; the lowest sits at the origin
    com_velocity_m_per_s: tuple | None = None           # whole-body COM velocity (x forward, y up)
    drop_height_m: float | None = None                  # used when com_velocity_m_per_s is None

    def com_velocity(self, gravity_m_per_s2: float) -> tuple[float, float]:
        """Whole-body COM velocity at touchdown [m/s]: as given, else straight down at sqrt(2 g h)."""
        if self.com_velocity_m_per_s is not None:
            return self.com_velocity_m_per_s
        return (0.0, -math.sqrt(2.0 * gravity_m_per_s2 * self.drop_height_m))

    def to_mapping(self) -> dict:
        out = {"angles_deg": {k: math.degrees(v) for k, v in self.angles_rad.items()},
               "angular_velocities_deg_per_s": {k: math.degrees(v)
                                                for k, v in self.angular_velocities_rad_per_s.items()},
               "first_contact": self.first_contact[0] if len(self.first_contact) == 1 else list(self.first_contact)}
        if self.com_velocity_m_per_s is not None:
            out["com_velocity_m_per_s"] = list(self.com_velocity_m_per_s)
        else:
            out["drop_height_m"] = self.drop_height_m
        return out


@dataclass(frozen=True)
class ModelParameters:
    name: str
    gravity_m_per_s2: float
    body_mass_kg: float                 # for body-weight normalisation only
    plan: BodyPlan
    variants: Mapping[str, tuple]       # variant -> skeleton bodies whose riders are welded
    initial: InitialConditions
    components: tuple = ()              # parsed component objects, each with its .label

    @property
    def bodies(self) -> Mapping:
        return self.plan.bodies

    @property
    def body_weight_n(self) -> float:
        return self.body_mass_kg * self.gravity_m_per_s2

    def with_initial(self, value) -> "ModelParameters":
        """This set with another touchdown state (a mapping in the layout of ``initial:``)."""
        return replace(self, initial=parse_initial(value, "initial", plan=self.plan))

    def to_mapping(self) -> dict:
        """The plain mapping this set parses from (round trip, file units, every default spelled out)."""
        return {
            "name": self.name,
            "gravity_m_per_s2": self.gravity_m_per_s2,
            "body_mass_kg": self.body_mass_kg,
            "bodies": self.plan.to_mapping(),
            "variants": {name: list(welded) for name, welded in self.variants.items()},
            "initial": self.initial.to_mapping(),
            "components": {c.label: c.to_mapping() for c in self.components},
        }


# The bodies of a parameter set are parts of the body whose mass normalises the
# GRF: their sum may exceed body_mass_kg only by rounding and by independent
# sources (the seed's segments add up to 87.8 kg for its 85 kg subject, 3 %);
# 25 % over is no longer the same body. ESTIMATE. A one-leg model (an impact
# test) is lighter than the body, which is fine.
MAX_SEGMENTS_TO_BODY_MASS = 1.25


def parse_initial(value, path: str, *, plan: BodyPlan) -> InitialConditions:
    value = mapping(value, path)
    only_keys(value, path, _INITIAL_KEYS, required=("angles_deg", "first_contact"))
    skeleton = plan.skeleton
    angles = mapping(value["angles_deg"], f"{path}.angles_deg")
    only_keys(angles, f"{path}.angles_deg", skeleton, required=skeleton)
    rates = mapping(value.get("angular_velocities_deg_per_s", {}), f"{path}.angular_velocities_deg_per_s")
    only_keys(rates, f"{path}.angular_velocities_deg_per_s", skeleton)
    given = [key for key in ("com_velocity_m_per_s", "drop_height_m") if value.get(key) is not None]
    if len(given) != 1:
        raise ParameterError(path, "exactly one of com_velocity_m_per_s and drop_height_m (straight down at "
                             "sqrt(2 g h))", given or "neither")
    first = value["first_contact"]
    first = [first] if isinstance(first, str) else first
    points = [point for body in plan.bodies.values() for point in body.points]
    if not isinstance(first, (list, tuple)) or not first or len(set(first)) != len(first):
        raise ParameterError(f"{path}.first_contact", "a point name or a list of distinct names",
                             repr(value["first_contact"]))
    for name in first:
        if name not in points:
            raise ParameterError(f"{path}.first_contact", f"named body points, among {points}", repr(name))
    return InitialConditions(
        angles_rad={k: math.radians(number(angles[k], f"{path}.angles_deg.{k}")) for k in skeleton},
        angular_velocities_rad_per_s={
            k: math.radians(number(rates.get(k, 0.0), f"{path}.angular_velocities_deg_per_s.{k}"))
            for k in skeleton},
        first_contact=tuple(first),
        com_velocity_m_per_s=(_downward(pair(value["com_velocity_m_per_s"], f"{path}.com_velocity_m_per_s"),
                                        f"{path}.com_velocity_m_per_s")
                              if "com_velocity_m_per_s" in given else None),
        drop_height_m=(number(value["drop_height_m"], f"{path}.drop_height_m", sign="non-negative")
                       if "drop_height_m" in given else None),
    )


def _downward(velocity, path: str):
    """A touchdown velocity (x forward, y up) [m/s] that moves the body down: a
    landing whose centre of mass rises never loads the ground."""
    if not velocity[1] < 0.0:
        raise ParameterError(path, "a downward vertical velocity at touchdown (y < 0: a landing moves down)",
                             f"[{velocity[0]:g}, {velocity[1]:g}]")
    return velocity


def _refuse_old_layout(value: Mapping) -> None:
    if "segments" in value:
        raise ParameterError("segments", _CURRENT_LAYOUT, "the old layout (segments:)")
    if isinstance(value.get("components"), (list, tuple)):
        raise ParameterError("components", _CURRENT_LAYOUT, "the old layout (a list of components)")


def _parse_components(value, path: str, plan: BodyPlan) -> tuple:
    from model.components.registry import parse_component   # components import this module

    components = []
    for label, spec in named_entries(value, path, "component", empty_ok=True).items():
        if label in plan.bodies or label in TOP_LEVEL_KEYS:
            raise ParameterError(f"{path}.{label}", "a label that is no body name or top-level key (they share "
                                 "one namespace: addresses like heel.normal.a)", repr(label))
        components.append(parse_component(spec, f"{path}.{label}", label=label, plan=plan))
    return tuple(components)


def parse_parameters(value, /) -> ModelParameters:
    """Validate a parameter mapping and return :class:`ModelParameters` (SI).

    Raises ParameterError naming the first bad parameter path.
    """
    value = mapping(value, "")
    _refuse_old_layout(value)
    only_keys(value, "", TOP_LEVEL_KEYS,
              required=("gravity_m_per_s2", "body_mass_kg", "bodies", "initial", "components"))
    plan = parse_body_plan(value["bodies"], "bodies")
    components = _parse_components(value["components"], "components", plan)
    body_mass_kg = number(value["body_mass_kg"], "body_mass_kg", sign="positive")
    segments_kg = sum(body.mass_kg for body in plan.bodies.values())
    if segments_kg > MAX_SEGMENTS_TO_BODY_MASS * body_mass_kg:
        raise ParameterError("body_mass_kg", f"at least the bodies' {segments_kg:.4g} kg / "
                             f"{MAX_SEGMENTS_TO_BODY_MASS:g} (the parts cannot outweigh the whole)",
                             f"{body_mass_kg:g}")
    return ModelParameters(
        name=str(value.get("name", "unnamed")),
        gravity_m_per_s2=number(value["gravity_m_per_s2"], "gravity_m_per_s2", sign="non-negative"),
        body_mass_kg=body_mass_kg,
        plan=plan,
        variants=parse_variants(value.get("variants"), "variants", plan),
        initial=parse_initial(value["initial"], "initial", plan=plan),
        components=components,
    )
