"""One synthetic trial's clean signals: the model simulated, in its own frame.

- :func:`landing`: the flight before touchdown (whole-body COM on its
  parabola, each skeleton body turning at its touchdown rate, riders at rest,
  bodies rigid), the model's landing from the touchdown state, then quiet
  standing as a lab keeps recording.
- :func:`impact_test`: a shank or thigh test (model/impact_test.py): the
  stamp's approach and the model's impact.
- :func:`standing`: a static trial, the subject upright on the plate.

Each returns a :class:`~pipeline.synthetic.lab.SagittalTrial` on one fine
clock (``FINE_HZ``, a multiple of both lab rates and fine enough for the
amplifier's analog filter) and the truth the answer key holds.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from model import parse_parameters, simulate
from model.simulation import TRUTH_TOLERANCES
from pipeline.errors import InputError
from pipeline.synthetic.geometry import RestGeometry, simulated_markers
from pipeline.synthetic.lab import SagittalTrial, append_quiet_standing

FINE_HZ = 12000.0        # 50 x 240 Hz and 10 x 1200 Hz; 24 x the amplifier's 500 Hz


@dataclass(frozen=True)
class SimulatedTrial:
    """The clean trial (markers at the cameras' instants, forces on the fine
    clock), the simulation it came from (contact phase, t = 0 at touchdown), the
    number of fine samples before touchdown, the camera frames' rows of the
    simulation (``rows``: every ``step``-th from ``first_row``), and the
    markers' flight velocity at touchdown {label: (2,) [m/s]}."""

    trial: SagittalTrial
    result: object
    samples_before: int
    step: int
    first_row: int
    touchdown_velocity: dict

    @property
    def rows(self) -> slice:
        return slice(self.first_row, None, self.step)


def _simulate(params, duration_s, locked=()):
    result = simulate(params, duration_s=duration_s, output_rate_hz=FINE_HZ, locked_coordinates=locked,
                      **TRUTH_TOLERANCES)
    if not result.ok:
        raise InputError(None, "truth", "a simulation without flags", "; ".join(result.flags))
    return result


def _rigid_approach(params, result, points, tau, *, gravity_m_per_s2: float) -> dict:
    """Markers at the times ``tau`` (< 0) [s] before touchdown: the whole-body COM
    on its parabola back from the simulation's first state, each skeleton body at
    its touchdown angle plus its angular velocity times time, riders at rest."""
    tau = np.asarray(tau, float)
    initial = params.initial
    angles = {name: initial.angles_rad[name] + initial.angular_velocities_rad_per_s[name] * tau
              for name in params.plan.skeleton}
    table = result.table
    com0 = np.array([table["com_body_x_m"].iloc[0], table["com_body_y_m"].iloc[0]])
    v0 = np.array([table["com_body_vx_m_per_s"].iloc[0], table["com_body_vy_m_per_s"].iloc[0]])
    com = com0 + np.outer(tau, v0) - 0.5 * gravity_m_per_s2 * np.outer(tau ** 2, [0.0, 1.0])
    geometry = RestGeometry.of(params)
    relative, whole = geometry.positions(angles, {k: (p.body, p.along_m, p.transverse_m) for k, p in points.items()})
    return {label: xy - whole + com for label, xy in relative.items()}


# Vertical-force fluctuation of quiet standing as a fraction of body weight: an
# estimate (a few tenths of a percent; the realism layer's 1 % default is an
# upper bound). A slow sinusoid this size biases a 0.3 s mean by < 0.2 %.
STANDING_SWAY_FRACTION = 0.002


def _join(params, result, points, n_before, *, marker_hz, gravity_m_per_s2, standing_s=0.0) -> SimulatedTrial:
    """The approach and the simulation on one clock: forces on every fine sample,
    markers only at the cameras' instants (every FINE_HZ / marker_hz-th sample
    from the first), which is all the lab records of them."""
    step = int(round(FINE_HZ / marker_hz))
    if abs(step * marker_hz - FINE_HZ) > 1e-6 * FINE_HZ:
        raise InputError(None, "lab.markers.rate_hz", f"a rate dividing {FINE_HZ:g} Hz", marker_hz)
    table = result.table
    first_row = (-n_before) % step                  # the first camera instant at or after touchdown
    contact = simulated_markers(result, points, rows=slice(first_row, None, step))
    flight_tau = (np.arange(0, n_before, step) - n_before) / FINE_HZ
    before = _rigid_approach(params, result, points, flight_tau, gravity_m_per_s2=gravity_m_per_s2)
    markers = {label: np.vstack([before[label], contact[label]]) for label in points}
    force_time = np.concatenate([-np.arange(n_before, 0, -1) / FINE_HZ, table["time_from_touchdown_s"].to_numpy()])
    grf = np.vstack([np.zeros((n_before, 2)), table[["grf_x_n", "grf_y_n"]].to_numpy()])
    cop = np.concatenate([np.full(n_before, np.nan), table["cop_x_m"].to_numpy()])
    trial = SagittalTrial(force_time[::step], markers, force_time, grf, cop, touchdown_s=0.0)
    if standing_s:
        weight = sum(body.mass_kg for body in params.bodies.values()) * params.gravity_m_per_s2
        trial = append_quiet_standing(trial, duration_s=standing_s, body_weight_n=weight,
                                      sway_fraction=STANDING_SWAY_FRACTION)
    # the flight's velocity at touchdown: one fine step back along the rigid flight (the one-sided
    # difference is off by g h / 2 = 0.4 mm/s)
    at_td = simulated_markers(result, points, rows=slice(0, 1))
    back = _rigid_approach(params, result, points, [-1.0 / FINE_HZ], gravity_m_per_s2=gravity_m_per_s2)
    velocity = {label: (at_td[label][0] - back[label][0]) * FINE_HZ for label in points}
    return SimulatedTrial(trial, result, n_before, step, first_row, velocity)


def landing(mapping, /, *, touchdown: dict, points: dict, samples_before: int, contact_s: float,
            standing_s: float, marker_hz: float = 240.0) -> SimulatedTrial:
    """A landing: ``samples_before`` fine samples of flight, the model's landing
    from ``touchdown`` (an ``initial:`` block) for ``contact_s`` [s], then
    ``standing_s`` [s] of quiet standing at the truth's total weight."""
    params = parse_parameters(mapping).with_initial(touchdown)
    result = _simulate(params, contact_s)
    return _join(params, result, points, samples_before, marker_hz=marker_hz,
                 gravity_m_per_s2=params.gravity_m_per_s2, standing_s=standing_s)


def impact_test(test, /, *, points: dict, samples_before: int, duration_s: float,
                marker_hz: float = 240.0) -> SimulatedTrial:
    """An impact test (model.impact_test.ImpactTest): the stamp's approach (the
    limb moving rigidly at its contact velocity under gravity) and
    ``duration_s`` [s] of the model's impact, its support's coordinates held."""
    params = parse_parameters(test.mapping)
    result = _simulate(params, duration_s, test.locked_coordinates)
    return _join(params, result, points, samples_before, marker_hz=marker_hz,
                 gravity_m_per_s2=params.gravity_m_per_s2)


def standing(mapping, /, *, angles_deg: dict, points: dict, duration_s: float, sway_m: float = 0.004,
             sway_fraction: float = STANDING_SWAY_FRACTION, sway_hz: float = 0.4,
             marker_hz: float = 240.0) -> SagittalTrial:
    """Quiet standing on the plate, feet flat: the body at ``angles_deg`` with
    heel and metatarsal heads on the floor, swaying forward and back by
    ``sway_m`` [m] at ``sway_hz``, the vertical force body weight x (1 +
    ``sway_fraction`` sin), the centre of pressure under the swaying centre of
    mass. Sway sizes are estimates of quiet stance (a few mm of COM motion)."""
    params = parse_parameters(mapping)
    time_s = np.arange(int(round(duration_s * FINE_HZ))) / FINE_HZ
    geometry = RestGeometry.of(params)
    angles = {name: np.radians(float(angles_deg[name])) for name in params.plan.skeleton}
    contacts = [p for c in params.components for p in c.ground_points]
    named = {label: (p.body, p.along_m, p.transverse_m) for label, p in points.items()}
    for name in contacts:
        body, xy = params.plan.point(name)
        named[f"_contact_{name}"] = (body, *xy)
    positions, whole = geometry.positions(angles, named)
    ground = {name: positions.pop(f"_contact_{name}")[0] for name in contacts}
    lowest = min(point[1] for point in ground.values())
    heel_x = min(point[0] for point in ground.values())
    shift = np.array([heel_x, lowest])
    phase = np.sin(2 * np.pi * sway_hz * time_s)
    sway = np.outer(sway_m * phase, [1.0, 0.0])
    step = int(round(FINE_HZ / marker_hz))
    markers = {label: (xy[0] - shift) + sway[::step] for label, xy in positions.items()}
    weight = sum(body.mass_kg for body in params.bodies.values()) * params.gravity_m_per_s2
    grf = np.column_stack([np.zeros_like(time_s), weight * (1.0 + sway_fraction * phase)])
    front = max(point[0] for point in ground.values()) - heel_x
    cop = np.clip(whole[0, 0] - heel_x + sway[:, 0], 0.0, front)
    return SagittalTrial(time_s[::step], markers, time_s, grf, cop, touchdown_s=0.0)
