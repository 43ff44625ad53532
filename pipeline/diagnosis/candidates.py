"""What the diagnosis needs to know of each library extension beyond the
library itself (model/library/): the shapes its score-test probe tries, the
addresses its refit frees (with bounds and scale), and how the fitted
addresses read back as the extension's own parameters.

Probe shapes: the size parameter at PROBE_FRACTION of its default (small,
around the fitted base), every other parameter at its default and at the
geometric middles between the default and each bound (the linearised score
test is one-parameter in the size; the shape parameters change what the
response looks like, so each shape is tried and the best counts).

Refit: the extension's addresses in the fit engine's FreeParameter form.
A rider's mass cannot be refitted by address (the library takes it from the
trunk soft tissue when it applies the extension; an address update would
change the body weight), so the mass is an outer parameter: the refit runs
at each of MASS_GRID x the score test's linearised estimate and keeps the
lowest training cost.
"""
from __future__ import annotations

import itertools
import math
from dataclasses import replace

import numpy as np

from model import parameter_value, updated
from model.library import two_feet
from pipeline.fit.problem import LINEAR, LOG, FreeParameter

PROBE_FRACTION = 0.5
MASS_GRID = (1.0,)
REFERENCE_DISPLACEMENT_M = 0.02     # cubic_coupling's d_ref (model/library/cubic_coupling.py)
RIDERS = {"viscera": "viscera", "arm_mass": "arms"}
# two_feet's refit: a second foot's gap at most this share of the first foot's largest compression on the
# fitted landing, so that the second foot lands (a second foot held off the ground is one foot with part of
# the pad: a softer pad, which the refit would otherwise find in its place: docs/diagnosis.md)
SECOND_FOOT_REACH = 0.8


def _middles(p, default):
    """The default and the geometric (arithmetic for a zero bound) middles toward each bound."""
    def middle(a, b):
        return math.sqrt(a * b) if a > 0 and b > 0 else 0.5 * (a + b)
    return sorted({default, middle(p.low, default), middle(default, p.high)})


def probe_shapes(extension, mapping) -> list[dict]:
    """Every probe value set of ``extension`` on the base ``mapping`` (module docstring)."""
    defaults = extension.defaults(mapping)
    grids = []
    for p in extension.parameters:
        if p.name == extension.size:
            grids.append([PROBE_FRACTION * defaults[p.name]])
        else:
            grids.append(_middles(p, defaults[p.name]))
    names = [p.name for p in extension.parameters]
    return [dict(zip(names, combo)) for combo in itertools.product(*grids)]


def outer_grid(name: str, size_estimate: float, extension) -> list[dict]:
    """Outer values the refit is repeated at (rider masses), else one empty set."""
    if name not in RIDERS:
        return [{}]
    p = next(q for q in extension.parameters if q.name == extension.size)
    return [{"mass_kg": min(max(f * size_estimate, 0.2), 0.95 * p.high)} for f in MASS_GRID]


def _labels(params, type_name):
    return [c.label for c in params.components if c.type_name == type_name]


def main_coupling(params) -> str:
    """The coupling of the heaviest wobbling mass (the trunk soft tissue in the seed): cubic_coupling's
    stiffening is read and refitted there, the others tied to it."""
    couplings = [c for c in params.components if c.type_name == "soft_tissue_coupling"]
    return max(couplings, key=lambda c: params.bodies[c.body].mass_kg).label


def free_parameters(name: str, params, *, reach: dict | None = None) -> list[FreeParameter]:
    """The addresses the refit frees for extension ``name`` on ``params`` (it applied already).
    reach: contact label -> its largest compression [m] on the fitted landings in the base (two_feet:
    a second foot's gap stays below SECOND_FOOT_REACH of it, so the second foot lands; None: the
    library's bound)."""
    value = lambda address: float(parameter_value(params, address))     # noqa: E731
    if name in RIDERS:
        rider = RIDERS[name]
        mass = value(f"{rider}.mass_kg")
        out = []
        for key, low, high in (("k1_n_per_m", mass * (2 * math.pi * 2.0) ** 2 / 2, mass * (2 * math.pi * 25) ** 2 / 2),
                               ("c_n_s_per_m", 0.05 * mass * 2 * math.pi * 2.0, 1.0 * mass * 2 * math.pi * 25)):
            address = f"{rider}_coupling.axial.{key}"
            out.append(FreeParameter(address, low, high, scale=LOG, stage="extension",
                                     tied=(f"{rider}_coupling.transverse.{key}",)))
        return out
    contacts = _labels(params, "contact")
    first, others = contacts[0], contacts[1:]
    if name == "heel_pad_bottoming":
        thickness = value(f"{first}.pad_thickness_m")
        return [FreeParameter(f"{first}.bottoming.stiffness", 1e7, 1e11, scale=LOG, stage="extension",
                              tied=tuple(f"{o}.bottoming.stiffness" for o in others)),
                FreeParameter(f"{first}.bottoming.onset_m", 0.3 * thickness, 0.95 * thickness, scale=LINEAR,
                              stage="extension", tied=tuple(f"{o}.bottoming.onset_m" for o in others))]
    if name == "heel_pad_hysteresis":
        return [FreeParameter(f"{first}.hysteresis.fraction", 0.01, 0.9, scale=LINEAR, stage="extension",
                              tied=tuple(f"{o}.hysteresis.fraction" for o in others)),
                FreeParameter(f"{first}.hysteresis.rate_scale_m_per_s", 0.005, 0.5, scale=LOG, stage="extension",
                              tied=tuple(f"{o}.hysteresis.rate_scale_m_per_s" for o in others))]
    if name == "torque_onset":
        torques = _labels(params, "torque_generator")
        return [FreeParameter(f"{torques[0]}.activation_ramp_s", 0.002, 0.1, scale=LINEAR, stage="extension",
                              tied=tuple(f"{t}.activation_ramp_s" for t in torques[1:])),
                FreeParameter(f"{torques[0]}.activation_at_touchdown", 0.0, 0.99, scale=LINEAR, stage="extension",
                              tied=tuple(f"{t}.activation_at_touchdown" for t in torques[1:]))]
    if name == "stretch_reflex":
        torques = _labels(params, "torque_generator")
        return [FreeParameter(f"{torques[0]}.reflex_gain_n_m_s_per_rad", 0.5, 200.0, scale=LOG, stage="extension",
                              tied=tuple(f"{t}.reflex_gain_n_m_s_per_rad" for t in torques[1:])),
                FreeParameter(f"{torques[0]}.reflex_delay_s", 0.01, 0.1, scale=LINEAR, stage="extension",
                              tied=tuple(f"{t}.reflex_delay_s" for t in torques[1:]))]
    if name == "cubic_coupling":
        couplings = _labels(params, "soft_tissue_coupling")
        main = main_coupling(params)
        k1 = value(f"{main}.axial.k1_n_per_m")
        ref = k1 / REFERENCE_DISPLACEMENT_M ** 2
        tied = tuple(f"{c}.{d}.k3_n_per_m3" for c in couplings for d in ("axial", "transverse")
                     if f"{c}.{d}" != f"{main}.axial")
        return [FreeParameter(f"{main}.axial.k3_n_per_m3", 0.02 * ref, 10.0 * ref, scale=LOG, stage="extension",
                              tied=tied)]
    if name == "two_feet":
        twins = [label for label in contacts if _twin(label) in set(contacts)]
        bound = next(p.high for p in two_feet.PARAMETERS if p.name == "heel_gap_m")
        gaps = [FreeParameter(f"{_twin(label)}.gap_m", 0.0,
                              bound if reach is None else max(min(bound, SECOND_FOOT_REACH * reach.get(label, 0.0)),
                                                              1e-4),
                              scale=LINEAR, stage="extension") for label in twins]
        # the first foot's share of every pad, the second foot's the rest (opposed): the lumped pad stays whole
        share = next(p for p in two_feet.PARAMETERS if p.name == "first_foot_share")
        lumped = value(f"{twins[0]}.force_share") + value(f"{_twin(twins[0])}.force_share")
        return gaps + [FreeParameter(f"{twins[0]}.force_share", share.low * lumped, share.high * lumped,
                                     scale=LINEAR, stage="extension",
                                     tied=tuple(f"{label}.force_share" for label in twins[1:]),
                                     opposed=tuple(f"{_twin(label)}.force_share" for label in twins))]
    if name == "plate_dynamics":
        return [FreeParameter("force_plate.plate_response_time_s", 1.0 / (2 * math.pi * 1500), 1.06e-3, scale=LOG,
                              stage="extension"),
                FreeParameter("force_plate.plate_damping_ratio", 0.01, 1.0, scale=LOG, stage="extension"),
                FreeParameter("force_plate.amplifier_response_time_s", 1.0 / (2 * math.pi * 3000),
                              1.0 / (2 * math.pi * 100), scale=LOG, stage="extension")]
    raise KeyError(name)


def _twin(label: str) -> str:
    return label + two_feet.SECOND


def with_twins(base_free: list, params) -> list:
    """The base's free parameters with each contact's second-foot twin (two_feet) tied to it: the
    refit moves both feet's pad constants (the lumped pad's, each foot carrying its share of the
    law) together."""
    labels = set(_labels(params, "contact"))
    out = []
    for p in base_free:
        extra = tuple(_twin(a.split(".", 1)[0]) + "." + a.split(".", 1)[1] for a in (p.address,) + p.tied
                      if a.split(".", 1)[0] in labels and _twin(a.split(".", 1)[0]) in labels)
        out.append(replace(p, tied=p.tied + extra) if extra else p)
    return out


def clip_start(free: list, params) -> dict:
    """Starting values inside each FreeParameter's bounds (a probe value may sit outside them)."""
    out = {}
    for p in free:
        v = float(parameter_value(params, p.address))
        out[p.address] = min(max(v, p.lower * (1.0001 if p.scale == LOG else 1) + (0 if p.scale == LOG else 1e-9)),
                             p.upper * (0.9999 if p.scale == LOG else 1) - (0 if p.scale == LOG else 1e-9))
    return out


def read_back(name: str, params) -> dict:
    """The extension's own parameters (docs/physics-library.md names and units) from ``params``."""
    value = lambda address: float(parameter_value(params, address))     # noqa: E731
    if name in RIDERS:
        rider = RIDERS[name]
        m = value(f"{rider}.mass_kg")
        k1, c = value(f"{rider}_coupling.axial.k1_n_per_m"), value(f"{rider}_coupling.axial.c_n_s_per_m")
        omega = math.sqrt(2 * k1 / m)
        return {"mass_kg": m, "frequency_hz": omega / (2 * math.pi), "damping_ratio": c / (m * omega)}
    contacts = _labels(params, "contact")
    if name == "heel_pad_bottoming":
        return {"stiffness_n_per_m2": value(f"{contacts[0]}.bottoming.stiffness"),
                "onset_fraction": value(f"{contacts[0]}.bottoming.onset_m") / value(f"{contacts[0]}.pad_thickness_m")}
    if name == "heel_pad_hysteresis":
        return {"fraction": value(f"{contacts[0]}.hysteresis.fraction"),
                "rate_scale_m_per_s": value(f"{contacts[0]}.hysteresis.rate_scale_m_per_s")}
    if name == "torque_onset":
        torque = _labels(params, "torque_generator")[0]
        return {"delay_s": value(f"{torque}.activation_ramp_s"),
                "at_touchdown_fraction": value(f"{torque}.activation_at_touchdown")}
    if name == "stretch_reflex":
        torque = _labels(params, "torque_generator")[0]
        return {"gain_n_m_s_per_rad": value(f"{torque}.reflex_gain_n_m_s_per_rad"),
                "delay_s": value(f"{torque}.reflex_delay_s")}
    if name == "cubic_coupling":
        main = main_coupling(params)
        return {"stiffening": value(f"{main}.axial.k3_n_per_m3") * REFERENCE_DISPLACEMENT_M ** 2
                / value(f"{main}.axial.k1_n_per_m")}
    if name == "two_feet":
        twins = [label for label in contacts if _twin(label) in set(contacts)]
        component = {c.label: c for c in params.components}
        heel = max(twins, key=lambda label: params.bodies[component[label].body].points[component[label].point][0])
        gap = value(f"{_twin(heel)}.gap_m")
        others = [value(f"{_twin(label)}.gap_m") for label in twins if label != heel]
        first, second = value(f"{heel}.force_share"), value(f"{_twin(heel)}.force_share")
        return {"heel_gap_m": gap,
                "forefoot_gap_fraction": (max(others) / gap if gap > 0 else math.nan) if others else 0.0,
                "first_foot_share": first / (first + second)}
    if name == "plate_dynamics":
        tau = value("force_plate.plate_response_time_s")
        return {"response_time_s": tau, "damping_ratio": value("force_plate.plate_damping_ratio"),
                "amplifier_cutoff_ratio": tau / value("force_plate.amplifier_response_time_s")}
    raise KeyError(name)


# the two-sided 95 % normal quantile: an extension parameter's interval is its linearised value +- Z95
# sd (positive parameters in ln, so the interval stays positive)
Z95 = 1.959963984540054
WIDEST_FACTOR = 1e3        # a positive parameter whose interval spans more than this either way: not identifiable
UNIT_SUFFIXES = (("_n_per_m2", "N/m^2"), ("_m_per_s", "m/s"), ("_kg", "kg"), ("_hz", "Hz"), ("_s", "s"), ("_m", "m"))


def unit_of(parameter: str) -> str:
    """The unit in a library parameter's name (docs/physics-library.md): mass_kg -> kg; "1" for a
    ratio or fraction."""
    return next((unit for suffix, unit in UNIT_SUFFIXES if parameter.endswith(suffix)), "1")


def _moved_with(p: FreeParameter, moved: float, params) -> dict:
    """The values of ``p``'s address at ``moved`` and of the addresses that move with it (tied: the same
    factor or offset; opposed: the opposite offset), as the engine moves them (pipeline.fit.engine)."""
    x = float(parameter_value(params, p.address))
    out = {p.address: moved}
    for address in p.tied:
        base = float(parameter_value(params, address))
        out[address] = base * moved / x if p.scale == LOG else base + moved - x
    for address in p.opposed:
        out[address] = float(parameter_value(params, address)) - (moved - x)
    return out


def parameter_intervals(name: str, fit, uncertainty: dict, /, *, step: float = 1e-4) -> dict:
    """{parameter: {value, unit, low, high, refitted, identifiable}} of extension ``name`` in a refit.

    fit: the refit's FitResult; uncertainty: pipeline.fit.uncertainty.bootstrap of it (the sd of
    each free parameter in its natural coordinate, ln for log scale, and their correlations). Each
    of the extension's own parameters (read_back) is a function of the refit's addresses; its
    variance is the gradient (finite differences of ``step`` in the natural coordinates) through
    their covariance. A parameter no refitted address moves (a rider's mass: an outer value) has no
    interval (low, high None; refitted False). identifiable: False when an address it depends on
    is not identifiable by the bootstrap's criteria or sits at a bound, or when the interval spans more
    than WIDEST_FACTOR either way (low, high None, with a note)."""
    params = fit.params
    values = read_back(name, params)
    own = {p.address for p in free_parameters(name, params)}
    free = [p for p in fit.free if p.address in own]
    sd = uncertainty["sd_natural"]
    weak = {item["address"] for item in uncertainty.get("not_identifiable", [])} | set(uncertainty.get("at_bound", []))
    covariance = np.array([[sd[a.address] * sd[b.address] * uncertainty["correlation"][a.address][b.address]
                            for b in free] for a in free])
    gradient = {q: np.zeros(len(free)) for q in values}
    for j, p in enumerate(free):
        x = float(fit.values[p.address])
        moved = math.exp(math.log(x) + step) if p.scale == LOG else x + step
        shifted = read_back(name, updated(params, values=_moved_with(p, moved, params)))
        for q, v in values.items():
            f = (lambda y: math.log(y)) if v > 0 else (lambda y: y)
            gradient[q][j] = (f(shifted[q]) - f(v)) / step
    out = {}
    for q, v in values.items():
        g = gradient[q]
        moved_by = [free[j].address for j in np.flatnonzero(np.abs(g) > 1e-9)]
        entry = {"value": float(v), "unit": unit_of(q), "low": None, "high": None, "refitted": bool(moved_by),
                 "identifiable": None}
        unseen = [a for a in moved_by if any(item["address"] == a and "do not depend" in item["reason"]
                                             for item in uncertainty.get("not_identifiable", []))]
        if unseen:
            # the fitted landing never felt it (e.g. a second foot that never touched): no interval
            entry.update(identifiable=False, note=f"the fitted landing does not depend on {', '.join(unseen)}")
        elif moved_by:
            s = math.sqrt(max(float(g @ covariance @ g), 0.0))
            if v > 0 and Z95 * s > math.log(WIDEST_FACTOR):
                # a linearised interval wider than this says only that the data do not fix the value
                entry.update(identifiable=False, note=f"the 95 % interval spans more than a factor {WIDEST_FACTOR:g}")
            else:
                low, high = (v * math.exp(-Z95 * s), v * math.exp(Z95 * s)) if v > 0 else (v - Z95 * s, v + Z95 * s)
                entry.update(low=float(low), high=float(high), identifiable=not (set(moved_by) & weak))
        out[q] = entry
    return out
