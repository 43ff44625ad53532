"""Gravity: -m g in y at every body's COM; potential energy m g y."""
from __future__ import annotations

from dataclasses import dataclass

from numba import njit

from model.components.packing import PackedComponent

KIND = 0


@dataclass(frozen=True)
class Gravity:
    """Uniform gravity [m/s^2]; added automatically from ``gravity_m_per_s2``."""

    gravity_m_per_s2: float

    def pack(self, assembly) -> PackedComponent:
        masses = [b.mass_kg for b in assembly.bodies]
        return PackedComponent(kind=KIND, label="gravity_m_per_s2",   # the key it comes from: no label can be it
                               params=(self.gravity_m_per_s2, float(len(masses)), *masses),
                               energy="potential")


@njit(cache=True, error_model="numpy", inline="always")
def kernel(p, t, pos, vel, xs, wrench, dxs, out):
    g = p[0]
    energy = 0.0
    for i in range(int(p[1])):
        weight = p[2 + i] * g
        wrench[i, 1] -= weight
        energy += weight * pos[i, 1]
    return energy, 0.0
