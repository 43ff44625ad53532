"""The candidate physics library: named extensions of the base model, each a
few parameters with physical bounds and sources, a size whose zero is the
base, and its measured signature (docs/physics-library.md).

    from model.library import EXTENSIONS, apply_all, measure_signature
    extended = EXTENSIONS["viscera"].apply(mapping, mass_kg=5.0)      # a new mapping
    EXTENSIONS["viscera"].addresses(extended)     # what the fit stage may refit
    both = apply_all(mapping, {"viscera": {}, "torque_onset": {"delay_s": 0.03}})

Used by the diagnosis stage (which extension explains a residual) and the
synthetic-subject generator (physics hidden in a subject's truth).

``ENTRIES`` is the whole library; ``EXTENSIONS`` the entries the diagnosis
tries, those the benchmark sweeps and the calibration gives a threshold. An
entry outside it (``NOT_YET_CANDIDATES``) follows the same contract and can be
applied and fitted by hand, but the diagnosis does not name it: a verdict
needs a threshold calibrated with the very search it guards.
"""
from __future__ import annotations

from collections.abc import Mapping

from model.errors import ParameterError
from model.library import (arm_mass, cubic_coupling, heel_pad_bottoming, heel_pad_hysteresis, plate_dynamics,
                           stretch_reflex, torque_onset, viscera)
from model.library.extension import Extension, Parameter, Signature, normalized
from model.library.signature import measure_extension, measure_signature

EXTENSIONS = {module.EXTENSION.name: module.EXTENSION
              for module in (viscera, heel_pad_bottoming, heel_pad_hysteresis, torque_onset, arm_mass,
                             cubic_coupling, plate_dynamics)}
# name -> why it is not tried by the diagnosis yet
NOT_YET_CANDIDATES = {stretch_reflex.NAME: "not swept by the diagnosis benchmark and without a calibrated threshold"}
ENTRIES = {**EXTENSIONS, stretch_reflex.NAME: stretch_reflex.EXTENSION}

__all__ = ["ENTRIES", "EXTENSIONS", "NOT_YET_CANDIDATES", "Extension", "Parameter", "Signature", "apply_all", "measure_extension",
           "measure_signature"]


def apply_all(mapping, extensions: Mapping, /) -> dict:
    """``mapping`` with every extension of ``{name: {parameter: value}}`` applied, in the given order."""
    out = normalized(mapping)
    for name, values in extensions.items():
        if name not in ENTRIES:
            raise ParameterError(str(name), f"an extension, one of {sorted(ENTRIES)}", "no such extension")
        out = ENTRIES[name].apply(out, **dict(values or {}))
    return out
