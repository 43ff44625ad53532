"""The candidate physics library: named extensions of the base model, each a
few parameters with physical bounds and sources, a size whose zero is the
base, and its measured signature (docs/physics-library.md).

    from model.library import EXTENSIONS, apply_all, measure_signature
    extended = EXTENSIONS["viscera"].apply(mapping, mass_kg=5.0)      # a new mapping
    EXTENSIONS["viscera"].addresses(extended)     # what the fit stage may refit
    both = apply_all(mapping, {"viscera": {}, "torque_onset": {"delay_s": 0.03}})

Used by the diagnosis stage (which extension explains a residual) and the
synthetic-subject generator (physics hidden in a subject's truth).

``ENTRIES`` is the whole library; ``CANDIDATES`` the entries the diagnosis
tries, per kind of landing: those the benchmark sweeps on landings of that
kind and their calibration gives a threshold (a verdict needs a threshold
calibrated with the very search it guards). ``EXTENSIONS`` are the heel-first
candidates, which every landing tries; an entry that is a candidate for no
landing, or not for this one, follows the same contract and can be applied and
fitted by hand (``NOT_YET_CANDIDATES`` says for which landings and why).
"""
from __future__ import annotations

from collections.abc import Mapping

from model.errors import ParameterError
from model.library import (arm_mass, cubic_coupling, heel_pad_bottoming, heel_pad_hysteresis, plate_dynamics,
                           stretch_reflex, torque_onset, two_feet, viscera)
from model.library.extension import Extension, Parameter, Signature, normalized
from model.library.signature import measure_extension, measure_signature

EXTENSIONS = {module.EXTENSION.name: module.EXTENSION
              for module in (viscera, heel_pad_bottoming, heel_pad_hysteresis, torque_onset, arm_mass,
                             cubic_coupling, plate_dynamics)}
ENTRIES = {**EXTENSIONS, stretch_reflex.NAME: stretch_reflex.EXTENSION, two_feet.NAME: two_feet.EXTENSION}
# landing (the diagnosis's rank record: heel | forefoot) -> the entries it tries, in the library's order.
# The reflex only where the muscles are pre-activated and stretched by a landing on the forefoot, and
# only there is it swept and calibrated (benchmarks/diagnosis/suite.yaml, forefoot subsets).
CANDIDATES = {"heel": tuple(EXTENSIONS), "forefoot": tuple(EXTENSIONS) + (stretch_reflex.NAME,)}
# name -> for which landings it is not tried, and why
NOT_YET_CANDIDATES = {stretch_reflex.NAME: "heel-first landings: not swept on them by the diagnosis benchmark and "
                                           "without a threshold calibrated on them",
                      two_feet.NAME: "any landing: not yet swept by the diagnosis benchmark, so without a threshold "
                                     "calibrated on it; fitted by hand (docs/diagnosis.md, the OpenCap drop jumps)"}

__all__ = ["CANDIDATES", "ENTRIES", "EXTENSIONS", "NOT_YET_CANDIDATES", "Extension", "Parameter", "Signature",
           "apply_all", "candidates", "measure_extension", "measure_signature"]


def candidates(landing: str | None) -> tuple:
    """The entries the diagnosis tries on a ``landing`` (None: heel first)."""
    if (landing or "heel") not in CANDIDATES:
        raise ParameterError("landing", f"one of {sorted(CANDIDATES)}", repr(landing))
    return CANDIDATES[landing or "heel"]


def apply_all(mapping, extensions: Mapping, /) -> dict:
    """``mapping`` with every extension of ``{name: {parameter: value}}`` applied, in the given order."""
    out = normalized(mapping)
    for name, values in extensions.items():
        if name not in ENTRIES:
            raise ParameterError(str(name), f"an extension, one of {sorted(ENTRIES)}", "no such extension")
        out = ENTRIES[name].apply(out, **dict(values or {}))
    return out
