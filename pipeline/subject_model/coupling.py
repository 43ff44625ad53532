"""Soft-tissue coupling constants from a frequency and a damping ratio.

A rider of mass m is held on its bone by two attachments, each a spring k1 and
a damper c per direction (docs/model-parameters.md). Moving against a bone held
still, one direction obeys m x'' + 2 c x' + 2 k1 x = 0, so

    w_n^2 = 2 k1 / m          ->  k1 = m w_n^2 / 2
    2 c = 2 zeta w_n m        ->  c = zeta w_n m = zeta sqrt(2 k1 m)

with w_n = 2 pi f_n the natural (undamped) angular frequency. A measured free
decay gives the damped frequency f_d and the decay rate sigma; then
w_n = sqrt((2 pi f_d)^2 + sigma^2) and zeta = sigma / w_n
(pipeline/softtissue/decay.py). The bone held still is the impact test's
condition (the segment is stopped by the plate and its support); in a landing
the bone moves too, which the fit stage absorbs.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

from pipeline.errors import InputError


@dataclass(frozen=True)
class CouplingConstants:
    """k1_n_per_m [N/m] and c_n_s_per_m [N s/m] of each attachment, per direction."""

    k1_n_per_m: float
    c_n_s_per_m: float


def coupling_constants(*, mass_kg: float, natural_frequency_hz: float, damping_ratio: float) -> CouplingConstants:
    """k1 and c of each of the two attachments that give a rider of ``mass_kg``
    [kg] the natural frequency [Hz] and damping ratio [-] asked for."""
    for name, value in (("mass_kg", mass_kg), ("natural_frequency_hz", natural_frequency_hz)):
        if not (isinstance(value, (int, float)) and math.isfinite(value) and value > 0):
            raise InputError(None, name, "a positive number", value)
    if not (isinstance(damping_ratio, (int, float)) and 0 <= damping_ratio < 1):
        raise InputError(None, "damping_ratio", "an underdamped ratio in [0, 1)", damping_ratio)
    omega = 2.0 * math.pi * natural_frequency_hz
    k1 = 0.5 * mass_kg * omega ** 2
    return CouplingConstants(k1_n_per_m=k1, c_n_s_per_m=damping_ratio * math.sqrt(2.0 * k1 * mass_kg))

