"""The force plate and its amplifier between the true ground force and the recorded one.

An observer, not a force: it reads the ground-force shares of the components
that declare one (model/components/packing.py), passes their sums through the
plate's and the amplifier's dynamics, and writes what a plate would record.
It applies no wrench and stores no energy, so the body's motion is the same
with or without it; only the recorded GRF and COP change.

Per channel u (the summed Fx, Fy and the moment sum(Fy x) about the origin,
from which the COP is Fy-weighted):
* plate: a lightly damped second-order resonance, y'' + 2 zeta w y' + w^2 y =
  w^2 u, w = 1 / ``plate_response_time_s`` (the top plate's mass on its
  transducers' stiffness: it rings at about its natural frequency w / 2 pi);
* amplifier: a second-order Butterworth low-pass, z'' + sqrt(2) w_a z' +
  w_a^2 z = w_a^2 y, w_a = 1 / ``amplifier_response_time_s`` (the
  anti-aliasing filter; the same form as pipeline/synthetic/plate.py's
  ``Amplifier`` at order 2).
A response time of 0 is an ideal stage: the output is its input, no state moves.
Every state starts at 0: the plate is unloaded before touchdown.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

from numba import njit

from model.components.packing import Component, PackedComponent
from model.errors import ParameterError
from model.validation import mapping, number, only_keys

KIND = 4
CHANNELS = 3            # Fx, Fy, moment about the origin
_KEYS = ("type", "plate_response_time_s", "plate_damping_ratio", "amplifier_response_time_s")


@dataclass(frozen=True)
class ForcePlate(Component):
    label: str
    plate_response_time_s: float = 0.0          # 1 / (2 pi f_n); 0: an ideal plate
    plate_damping_ratio: float = 0.05
    amplifier_response_time_s: float = 0.0      # 1 / (2 pi f_c); 0: no amplifier filter
    type_name = "force_plate"

    @classmethod
    def from_mapping(cls, value, path: str, *, label: str, plan) -> "ForcePlate":
        value = mapping(value, path)
        only_keys(value, path, _KEYS)
        damping = number(value.get("plate_damping_ratio", 0.05), f"{path}.plate_damping_ratio", sign="positive")
        if damping > 10.0:
            raise ParameterError(f"{path}.plate_damping_ratio", "a damping ratio of at most 10", damping)
        return cls(label=label,
                   plate_response_time_s=number(value.get("plate_response_time_s", 0.0),
                                                f"{path}.plate_response_time_s", sign="non-negative"),
                   plate_damping_ratio=damping,
                   amplifier_response_time_s=number(value.get("amplifier_response_time_s", 0.0),
                                                    f"{path}.amplifier_response_time_s", sign="non-negative"))

    def to_mapping(self) -> dict:
        return {"type": self.type_name, "plate_response_time_s": self.plate_response_time_s,
                "plate_damping_ratio": self.plate_damping_ratio,
                "amplifier_response_time_s": self.amplifier_response_time_s}

    def pack(self, assembly) -> PackedComponent:
        prefix = f"measured_{self.label}"
        # model.packed.pack appends the output slots of every ground-force share
        return PackedComponent(
            kind=KIND, label=self.label,
            params=(self.plate_response_time_s, self.plate_damping_ratio, self.amplifier_response_time_s),
            initial_states=(0.0,) * (4 * CHANNELS),
            outputs=(f"{prefix}_fx_n", f"{prefix}_fy_n", f"{prefix}_moment_n_m"),
            energy="none", observes_ground_force=True,
            measured_ground_force=(f"{prefix}_fx_n", f"{prefix}_fy_n", f"{prefix}_moment_n_m"))


@njit(cache=True, error_model="numpy", inline="always")
def _second_order(u, x, v, response_time, damping):
    """(output, dx, dv) of x'' + 2 zeta w x' + w^2 x = w^2 u, w = 1 / response_time; an ideal stage at 0."""
    if response_time == 0.0:
        return u, 0.0, 0.0
    w = 1.0 / response_time
    return x, v, w * w * (u - x) - 2.0 * damping * w * v


@njit(cache=True, error_model="numpy")
def observe(p, t, outputs, xs, dxs, out):
    """Read the ground-force shares from ``outputs`` (slots packed after the
    three stage constants: count, then fx, fy, x slot per share), filter, write ``out``."""
    fx = 0.0
    fy = 0.0
    moment = 0.0
    for share in range(int(p[3])):
        base = 4 + 3 * share
        fx += outputs[int(p[base])]
        f = outputs[int(p[base + 1])]
        fy += f
        moment += f * outputs[int(p[base + 2])]
    _channel(fx, 0, p, xs, dxs, out)
    _channel(fy, 1, p, xs, dxs, out)
    _channel(moment, 2, p, xs, dxs, out)


@njit(cache=True, error_model="numpy", inline="always")
def _channel(u, channel, p, xs, dxs, out):
    """Plate then amplifier for one channel: states xs[4 channel : 4 channel + 4]."""
    s = 4 * channel
    y, dxs[s], dxs[s + 1] = _second_order(u, xs[s], xs[s + 1], p[0], p[1])
    # 2 zeta = sqrt(2): the Butterworth damping
    out[channel], dxs[s + 2], dxs[s + 3] = _second_order(y, xs[s + 2], xs[s + 3], p[2], math.sqrt(0.5))
