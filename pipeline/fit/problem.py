"""What a fit is made of: free parameters (addresses with bounds and a scale),
the recorded trials, and the objective (GRF windows and weights, angle
targets, priors). Plain frozen data: the engine (pipeline/fit/engine.py) reads
it, nothing here simulates.

Units: addresses are in file units (docs/model-parameters.md); times [s],
forces [N], angles [deg] where the name says so.
"""
from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass, field

import numpy as np

from pipeline.errors import InputError

LOG, LINEAR = "log", "linear"
# a fitted value this close to a bound, in the optimiser's unit coordinate, sits at the bound (the fit
# wanted to go further): the fit report and the diagnosis say so
BOUND_MARGIN = 1e-4
# A nuisance parameter that is no model address: the shift of one trial's
# recorded clock, ``time_shift_s.<trial>``. The plate's touchdown is the first
# sample above a threshold, so the true contact lies up to one sample before
# it: the model's t = 0 is recorded time -shift, shift in [0, one sample].
TIME_SHIFT = "time_shift_s"


@dataclass(frozen=True)
class FreeParameter:
    """One fitted value, by address, within [lower, upper] (file units).

    scale: "log" (stiffnesses, dampings, pad constants: positive, fitted in
    ln) or "linear" (torques, angles, the time shift); stage: a label for
    reports (torque, coupling, heel_pad, nuisance); tied: further addresses
    that move with this one by the same factor (log) or offset (linear) from
    their own starting values (e.g. a coupling's transverse stiffness with
    its axial one); opposed: addresses that move by the opposite offset
    (linear scale only: two shares whose sum stays what it was, e.g. the two
    feet's parts of one pad); start: the starting value (None: the parameter
    set's value; 0 s for a time shift).
    """

    address: str
    lower: float
    upper: float
    scale: str = LOG
    stage: str = ""
    tied: tuple = ()
    start: float | None = None
    opposed: tuple = ()

    def __post_init__(self):
        if self.scale not in (LOG, LINEAR):
            raise InputError(None, f"free parameter {self.address}: scale", "log or linear", self.scale)
        if not (math.isfinite(self.lower) and math.isfinite(self.upper) and self.lower < self.upper):
            raise InputError(None, f"free parameter {self.address}: bounds", "finite lower < upper",
                             f"[{self.lower}, {self.upper}]")
        if self.scale == LOG and self.lower <= 0:
            raise InputError(None, f"free parameter {self.address}: lower", "> 0 on a log scale", self.lower)
        if self.opposed and self.scale != LINEAR:
            raise InputError(None, f"free parameter {self.address}: opposed", "a linear scale", self.scale)

    @property
    def is_time_shift(self) -> bool:
        return self.address.startswith(TIME_SHIFT + ".")

    def _span(self):
        if self.scale == LOG:
            return math.log(self.lower), math.log(self.upper)
        return self.lower, self.upper

    def natural(self, value: float) -> float:
        """The coordinate uncertainty is stated in: ln(value) on a log scale, else value."""
        return math.log(value) if self.scale == LOG else float(value)

    def to_unit(self, value: float) -> float:
        """value -> [0, 1] across the bounds (the optimiser's coordinate)."""
        low, high = self._span()
        return (self.natural(value) - low) / (high - low)

    def bound_reached(self, value: float, *, margin: float = BOUND_MARGIN) -> str | None:
        """"lower" or "upper" when ``value`` lies within ``margin`` of that bound (in the optimiser's
        unit coordinate: the fit wanted to go further), else None."""
        unit = self.to_unit(value)
        return "lower" if unit < margin else ("upper" if unit > 1 - margin else None)

    def from_unit(self, unit: float) -> float:
        low, high = self._span()
        z = low + float(unit) * (high - low)
        return math.exp(z) if self.scale == LOG else z

    @property
    def unit_width(self) -> float:
        """d natural / d unit: converts a unit-space Jacobian to natural coordinates."""
        low, high = self._span()
        return high - low


@dataclass(frozen=True)
class Prior:
    """A Gaussian penalty on one free parameter's natural coordinate:
    residual (natural(value) - natural(centre)) / sd; sd in ln units on a log
    scale (ln 3: a factor of 3 is one standard deviation), file units on a
    linear one."""

    address: str
    centre: float
    sd: float

    def __post_init__(self):
        if not (math.isfinite(self.sd) and self.sd > 0):
            raise InputError(None, f"prior {self.address}: sd", "a positive number", self.sd)


@dataclass(frozen=True)
class TrialData:
    """One recorded landing: its touchdown state and what it is compared with.

    initial: a touchdown state in the layout of the parameter file's
    ``initial:`` block; time_s [s] from the plate's touchdown and grf_y_n [N]
    the recorded vertical GRF; angles_deg: measured segment angles [deg] at
    ``angle_time_s`` [s] after touchdown (segment name -> angle; the seed's
    Table 2 at 40 ms); sample_interval_s: the plate's sampling interval [s]
    (bounds the time shift); angle_track_time_s [s after touchdown] and
    angle_track_deg (segment name -> bone angle [deg] at those times): the
    measured segment-angle trajectories after touchdown (empty: none);
    plate_grf_y_n: each loaded plate's own vertical force [N] at ``time_s``
    (plate name -> array), when the feet landed on plates of their own
    (empty: one plate, or plates not recorded apart).
    """

    name: str
    initial: Mapping
    time_s: np.ndarray
    grf_y_n: np.ndarray
    angles_deg: Mapping = field(default_factory=dict)
    angle_time_s: float = 0.040
    sample_interval_s: float = 1.0 / 1200.0
    angle_track_time_s: np.ndarray = field(default_factory=lambda: np.zeros(0))
    angle_track_deg: Mapping = field(default_factory=dict)
    plate_grf_y_n: Mapping = field(default_factory=dict)

    @property
    def peak_grf_n(self) -> float:
        return float(np.nanmax(self.grf_y_n))


@dataclass(frozen=True)
class Objective:
    """What the residual vector holds.

    grf_windows: ((start_s, end_s, weight), ...) of the vertical GRF, each
    sample's error divided by grf_unit_fraction x the trial's recorded peak
    and by sqrt(samples in its window), times the weight: a window with an
    RMS error of 1 % of the peak (the default unit) adds weight^2 / 2 to the
    cost, whatever the sampling rate (empty: no GRF target). angle_tolerance_deg: bone and soft-tissue segment angles at the
    trial's angle_time_s, residual (model - measured) / tolerance (None: no
    angle target); angle_track_tolerance_deg: the bone segment angles'
    trajectories from touchdown to angle_track_end_s [s], residual (model -
    measured) / tolerance / sqrt(samples of the segment), so a segment whose
    RMS error is one tolerance adds 1/2 to the cost, as one angle target
    missed by its tolerance (None: no trajectory target); priors: Prior
    penalties. variant: the model variant simulated. plate_weight: each foot's
    vertical GRF against its own plate's, for a two-footed model and a trial with
    a foot on each of two plates, weighted so that 1 counts as much as the
    summed GRF (None: no per-plate target).
    """

    grf_windows: tuple = ()
    grf_unit_fraction: float = 0.01
    angle_tolerance_deg: float | None = None
    priors: tuple = ()
    variant: str = "wobbling"
    angle_track_tolerance_deg: float | None = None
    angle_track_end_s: float = 0.0
    plate_weight: float | None = None

    @property
    def end_s(self) -> float:
        track = self.angle_track_end_s if self.angle_track_tolerance_deg is not None else 0.0
        return max([end for _, end, _ in self.grf_windows] + [track], default=0.0)


def time_shift_parameters(trials, /, *, starts: Mapping | None = None) -> list[FreeParameter]:
    """One bounded time-shift nuisance per trial: [0, one plate sample] [s], started at
    ``starts[trial name]`` where given (a shift fitted before), else at 0 s.

    A fit that follows another should start from its shift: the shift is no model address, so
    the fitted parameters do not carry it, and a shift restarted at 0 s misaligns the impact by
    up to a sample (at the impact's slope, several % of the peak GRF per sample), so that the
    first steps of the trust region move the model's parameters to make up for the clock."""
    starts = starts or {}
    out = []
    for t in trials:
        start = starts.get(t.name)
        start = None if start is None else min(max(float(start), 0.0), t.sample_interval_s)
        out.append(FreeParameter(f"{TIME_SHIFT}.{t.name}", 0.0, t.sample_interval_s, scale=LINEAR,
                                 stage="nuisance", start=start))
    return out
