"""A force plate as a lab has it: geometry, calibration, amplifier, ADC (pure functions).

The readers turn a plate's six transducer channels into the force on the
subject (pipeline/readers/plates.py); this module goes the other way, so that
the synthetic files hold what a real amplifier and ADC would have produced:

    true wrench on the subject (lab)  -> loads on the plate about the transducer
    origin, plate frame (N, N m)      -> amplifier low-pass (analog, causal)
    -> sampled at the plate rate      -> + electronic noise + offset drifting
    linearly                          -> ADC: volts = L^-1 loads, rounded to
    counts                            -> loads = L volts

``L`` (``PlateSpec.load_per_volt``) maps the six ADC input voltages to loads.
A plate with a calibrated-output amplifier (Bertec AM6500 class) has a
diagonal L: each output is one load times a sensitivity, written as C3D
TYPE 2. A strain-gauge plate read through raw bridge channels (AMTI class) has
a full L, its cross-talk correction: the C3D TYPE-4 CAL_MATRIX.

Plate conventions (corner order, ORIGIN, z into the plate) are the readers',
from the C3D User Guide; see pipeline/readers/plates.py.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from functools import lru_cache

import numpy as np
from scipy.signal import butter, cont2discrete, freqs, lfilter, lfilter_zi

from pipeline.errors import InputError
from pipeline.readers.plates import (COP_MIN_FORCE_N, lab_vertical_axis, plate_from_transducer,
                                     plate_rotation)
from pipeline.recording import ForcePlates
from pipeline.writers.c3d import LOADS, MM_PER_M, PlateCalibration, transducer_loads


def _float32_exact(values, scale=1.0):
    """``values`` as a C3D file stores them: 32-bit floats in file units
    (``values * scale``), returned in the caller's units. Keeping the truth on
    these numbers makes a written file and the truth it came from identical."""
    return np.asarray(np.float32(np.asarray(values, float) * scale), float) / scale


def _moment_rows_scale() -> np.ndarray:
    """Row factors from SI loads (N, N m) to the file's (N, N mm)."""
    return np.array([1.0, 1.0, 1.0, MM_PER_M, MM_PER_M, MM_PER_M])


@dataclass(frozen=True)
class PlateSpec:
    """One force plate's hardware.

    corners_m (4, 3) [m] lab frame, C3D quadrant order (+x+y, -x+y, -x-y, +x-y
    of the plate's own frame, whose z points into the plate); origin_m (3,)
    [m] plate frame, from the transducer origin to the centre of the working
    surface (z < 0: the transducer lies below the surface, C3D User Guide,
    FORCE_PLATFORM:ORIGIN); load_per_volt (6, 6): loads [N, N, N, N m, N m,
    N m] = load_per_volt @ ADC input [V]; the ADC has ``adc_bits`` over
    +/- ``adc_range_v`` [V]. Geometry and calibration are held as the C3D file
    stores them (32-bit floats, mm, N mm), so a written file and this spec agree
    to the last bit.
    """

    corners_m: np.ndarray
    origin_m: np.ndarray
    load_per_volt: np.ndarray
    adc_bits: int = 16
    adc_range_v: float = 10.0
    name: str = "plate1"
    manufacturer: str = ""
    model: str = ""

    def __post_init__(self):
        corners = np.asarray(self.corners_m, float)
        origin = np.asarray(self.origin_m, float)
        matrix = np.asarray(self.load_per_volt, float)
        if corners.shape != (4, 3) or not np.all(np.isfinite(corners)):
            raise InputError(None, "corners_m", "4 finite corners (4 x 3) [m]", corners.shape)
        if origin.shape != (3,) or not np.all(np.isfinite(origin)):
            raise InputError(None, "origin_m", "3 finite coordinates [m]", origin.shape)
        if not origin[2] < 0:
            raise InputError(None, "origin_m", "z < 0 (transducer origin below the surface, "
                             "C3D FORCE_PLATFORM:ORIGIN)", origin[2])
        if matrix.shape != (6, 6) or not np.all(np.isfinite(matrix)):
            raise InputError(None, "load_per_volt", "a finite 6 x 6 matrix", matrix.shape)
        if abs(np.linalg.det(matrix)) < 1e-300 or np.linalg.cond(matrix) > 1e12:
            raise InputError(None, "load_per_volt", "an invertible matrix", "singular")
        if int(self.adc_bits) != self.adc_bits or not 8 <= self.adc_bits <= 24:
            raise InputError(None, "adc_bits", "an integer between 8 and 24", self.adc_bits)
        if not (np.isfinite(self.adc_range_v) and self.adc_range_v > 0):
            raise InputError(None, "adc_range_v", "a positive voltage [V]", self.adc_range_v)
        plate_rotation(corners)                       # rejects degenerate corners
        rows = _moment_rows_scale()[:, None]
        object.__setattr__(self, "corners_m", _float32_exact(corners, MM_PER_M))
        object.__setattr__(self, "origin_m", _float32_exact(origin, MM_PER_M))
        object.__setattr__(self, "load_per_volt", _float32_exact(matrix, rows))
        object.__setattr__(self, "adc_bits", int(self.adc_bits))

    @property
    def rotation(self) -> np.ndarray:
        """(3, 3) plate frame -> lab frame (columns: plate axes in the lab)."""
        return plate_rotation(self.corners_m)

    @property
    def centre_m(self) -> np.ndarray:
        return self.corners_m.mean(axis=0)

    @property
    def volts_per_count(self) -> float:
        """ADC step [V]: the full range 2 * adc_range_v over 2**adc_bits counts."""
        return 2.0 * self.adc_range_v / 2.0 ** self.adc_bits

    @property
    def calibration(self) -> PlateCalibration:
        """What a C3D file holds of this plate (the C3D writer's input)."""
        return PlateCalibration(corners_m=self.corners_m, origin_m=self.origin_m,
                                load_per_volt=self.load_per_volt, volts_per_count=self.volts_per_count,
                                adc_bits=self.adc_bits)


def plate_corners(centre_m, /, *, length_m, width_m, x_axis=(1.0, 0.0, 0.0), up=(0.0, 0.0, 1.0)):
    """(4, 3) [m] corners of a rectangular plate flush with the floor.

    centre_m (3,) [m] the surface centre in the lab; length_m along the plate's
    x axis, whose lab direction is ``x_axis`` (horizontal); the plate z axis
    points down (-``up``), so plate y = z x x.
    """
    up = np.asarray(up, float) / np.linalg.norm(up)
    x = np.asarray(x_axis, float)
    x = x - (x @ up) * up
    if not np.linalg.norm(x) > 1e-9:
        raise InputError(None, "x_axis", "a direction with a horizontal part", x_axis)
    if not (length_m > 0 and width_m > 0):
        raise InputError(None, "length_m", "positive plate dimensions [m]", (length_m, width_m))
    x = x / np.linalg.norm(x)
    y = np.cross(-up, x)
    half = np.array([[1, 1], [-1, 1], [-1, -1], [1, -1]]) * 0.5 * np.array([length_m, width_m])
    return np.asarray(centre_m, float) + half[:, :1] * x + half[:, 1:] * y


def calibrated_plate(*, centre_m, x_axis=(1.0, 0.0, 0.0), name="plate1") -> PlateSpec:
    """The seed's plate class: a Bertec 4080 ("Berotec ... Type 4080s", seed
    Methods) read through a calibrated-output amplifier, written as C3D TYPE 2.

    Size 0.4 m x 0.8 m: read from the model number (Bertec names plates by
    width x length in cm), an estimate. ORIGIN (0, 0, -40.9) mm: Bertec's
    older plates, Visual3D wiki "FP ORIGIN" (wiki.has-motion.com). Amplifier:
    Bertec AM65xx gives +/-5 V at the rated load (Bertec instrumented treadmill
    manual, "General Amplifier Specifications"); rated loads 10 kN (Fx, Fy),
    20 kN (Fz), 2 kN m (Mx, My), 1 kN m (Mz) are estimates chosen so a
    16-body-weight landing of 85 kg (13.7 kN, seed Results) fits.
    """
    rated = np.array([10e3, 10e3, 20e3, 2e3, 2e3, 1e3])
    return PlateSpec(corners_m=plate_corners(centre_m, length_m=0.8, width_m=0.4, x_axis=x_axis),
                     origin_m=np.array([0.0, 0.0, -0.0409]), load_per_volt=np.diag(rated / 5.0),
                     name=name, manufacturer="Bertec", model="4080")


# Cross-talk of a real strain-gauge plate: BTK's Gait.c3d (Motion Analysis,
# plate 1) FORCE_PLATFORM:CAL_MATRIX, each row divided by its diagonal element
# (so only the pattern is taken, not that file's gains), rounded to 4 digits.
GAIT_C3D_CROSS_TALK = np.array([
    [1.0, 0.0016, -0.0031, 0.0, -0.0017, 0.0059],
    [-0.0065, 1.0, -0.0044, 0.0019, -0.0017, 0.0017],
    [-0.0022, -0.0003, 1.0, -0.0020, -0.0053, 0.0],
    [0.0009, 0.0014, -0.0049, 1.0, 0.0018, 0.0076],
    [0.0016, -0.0022, -0.0054, 0.0039, 1.0, 0.0001],
    [0.0030, -0.0021, 0.0031, 0.0, 0.0017, 1.0],
])


def bridge_plate(*, centre_m, x_axis=(1.0, 0.0, 0.0), name="plate1") -> PlateSpec:
    """A strain-gauge plate read through raw bridge channels and a full
    calibration matrix (AMTI class, C3D TYPE 4).

    Geometry from BTK's Gait.c3d plate 1: 0.6096 m (plate x) x 0.9144 m
    (24 x 36 in) and ORIGIN (-0.94, -0.917, -59.428) mm; cross-talk pattern
    ``GAIT_C3D_CROSS_TALK``. Gains (load per volt at the ADC: 1000 N/V Fx, Fy,
    2500 N/V Fz, 500 N m/V Mx, My, 250 N m/V Mz) are estimates that keep a
    25 kN impact inside +/-10 V.
    """
    gains = np.array([1000.0, 1000.0, 2500.0, 500.0, 500.0, 250.0])
    return PlateSpec(corners_m=plate_corners(centre_m, length_m=0.6096, width_m=0.9144, x_axis=x_axis),
                     origin_m=np.array([-0.00094, -0.000917, -0.059428]),
                     load_per_volt=GAIT_C3D_CROSS_TALK * gains[:, None], name=name,
                     manufacturer="AMTI", model="")


def wrench_at_cop(force_n, cop_m, free_moment_nm, /, *, up) -> tuple[np.ndarray, np.ndarray]:
    """Moment about the COP (free moment about ``up``) and a finite reference.

    Where the force is zero the COP is undefined (NaN allowed); there the
    moment is zero too. A NaN COP under a non-zero force is an input error.
    """
    force = np.asarray(force_n, float)
    cop = np.asarray(cop_m, float)
    loaded = np.any(force != 0.0, axis=1)
    if np.any(~np.all(np.isfinite(cop), axis=1) & loaded):
        raise InputError(None, "cop_m", "a finite COP wherever the force is not zero",
                         f"{int(np.sum(~np.isfinite(cop).all(axis=1) & loaded))} NaN samples under load")
    free = np.zeros(len(force)) if free_moment_nm is None else np.asarray(free_moment_nm, float)
    moment = np.outer(np.where(loaded, free, 0.0), np.asarray(up, float))
    return moment, np.nan_to_num(cop)


@dataclass(frozen=True)
class Amplifier:
    """The amplifier's anti-aliasing low-pass: an analog Butterworth filter.

    cutoff_hz 500: Bertec AM65xx "standard bandwidth of 500 Hz" (Bertec
    instrumented treadmill manual, General Amplifier Specifications). The order
    (2) is our estimate: the manual does not give it.
    """

    cutoff_hz: float = 500.0
    order: int = 2

    def __post_init__(self):
        if not (np.isfinite(self.cutoff_hz) and self.cutoff_hz > 0):
            raise InputError(None, "amplifier.cutoff_hz", "a positive frequency [Hz]", self.cutoff_hz)
        if int(self.order) != self.order or not 1 <= self.order <= 8:
            raise InputError(None, "amplifier.order", "an integer filter order 1-8", self.order)

    def analog(self):
        """(b, a) of the continuous transfer function H(s), s in rad/s."""
        return butter(int(self.order), 2.0 * np.pi * self.cutoff_hz, btype="low", analog=True)

    def response(self, frequency_hz) -> np.ndarray:
        """Complex gain H(j 2 pi f) at ``frequency_hz`` [Hz]."""
        b, a = self.analog()
        _, h = freqs(b, a, worN=2.0 * np.pi * np.atleast_1d(np.asarray(frequency_hz, float)))
        return h


@lru_cache(maxsize=16)
def _discrete(amplifier: Amplifier, rate_hz: float) -> tuple:
    """The filter's difference equation at one rate (a matrix exponential: worth keeping, every
    trial of a subject uses the same one)."""
    num, den, _ = cont2discrete(amplifier.analog(), 1.0 / rate_hz, method="foh")
    return np.ravel(num), den


def amplify(values, /, *, rate_hz, amplifier: Amplifier) -> np.ndarray:
    """The analog filter applied to ``values`` (n, ...) sampled at ``rate_hz``.

    The continuous filter is discretised exactly for an input that is linear
    between samples (first-order hold), so on a grid much finer than the plate
    rate (e.g. 12 kHz for 1200 Hz) this is the analog circuit's response to the
    sampled truth. Causal; it starts in the steady state of the first sample
    (a loaded plate at t = 0 has no switch-on transient).
    """
    if not (np.isfinite(rate_hz) and rate_hz > 2.0 * amplifier.cutoff_hz):
        raise InputError(None, "rate_hz", f"a simulation rate above twice the amplifier "
                         f"cutoff ({2 * amplifier.cutoff_hz:g} Hz)", rate_hz)
    num, den = _discrete(amplifier, float(rate_hz))
    values = np.asarray(values, float)
    zi = lfilter_zi(num, den)
    zi = zi.reshape((-1,) + (1,) * (values.ndim - 1)) * values[:1]
    out, _ = lfilter(num, den, values, axis=0, zi=zi)
    return out


def _six(values, name):
    out = np.asarray(values, float)
    if out.shape != (6,) or not np.all(np.isfinite(out)):
        raise InputError(None, name, "6 finite values (Fx Fy Fz [N], Mx My Mz [N m])", out.shape)
    return out


@dataclass(frozen=True)
class PlateNoise:
    """Per channel (Fx Fy Fz [N], Mx My Mz [N m]): white electronic noise SD,
    offset at the first sample and its linear drift per second.

    All defaults are estimates. The offsets stay inside what a Bertec amplifier
    leaves after auto-zero (+/-5 mV at the output, Bertec manual, "Auto Zero"),
    which on the Fz channel of ``calibrated_plate`` (0.25 mV/N) is +/-20 N; the
    noise (about 1 N on Fz) and the drift (1 N/s on Fz) are our estimates for a
    strain-gauge plate.
    """

    noise_sd_n_nm: tuple = (0.5, 0.5, 1.0, 0.2, 0.2, 0.1)
    offset_n_nm: tuple = (3.0, -2.0, 8.0, 0.5, -0.8, 0.2)
    drift_n_nm_per_s: tuple = (0.2, -0.2, 1.0, 0.05, -0.05, 0.02)

    def __post_init__(self):
        if np.any(_six(self.noise_sd_n_nm, "noise_sd_n_nm") < 0):
            raise InputError(None, "noise_sd_n_nm", "standard deviations >= 0", self.noise_sd_n_nm)
        _six(self.offset_n_nm, "offset_n_nm")
        _six(self.drift_n_nm_per_s, "drift_n_nm_per_s")


def adc_counts(loads, /, *, spec: PlateSpec) -> np.ndarray:
    """Integer ADC counts (as floats) for ``loads`` (n, 6) [N, N m].

    Volts = L^-1 loads, rounded to the nearest count; beyond the ADC's range
    a real converter clips, which would silently cut the impact peak, so it is
    an input error naming ``adc_range_v``.
    """
    volts = np.asarray(loads, float) @ np.linalg.inv(spec.load_per_volt).T
    counts = np.rint(volts / spec.volts_per_count)
    limit = 2.0 ** (spec.adc_bits - 1)
    if np.any(counts < -limit) or np.any(counts > limit - 1):
        worst = float(np.max(np.abs(volts)))
        raise InputError(None, "adc_range_v", f"a range holding the signal (+/-{spec.adc_range_v:g} V)",
                         f"{worst:.3g} V on channel {LOADS[int(np.argmax(np.max(np.abs(volts), axis=0)))]}")
    return counts


def quantise(loads, /, *, spec: PlateSpec) -> np.ndarray:
    """``loads`` (n, 6) [N, N m] as the ADC and calibration return them."""
    return (adc_counts(loads, spec=spec) * spec.volts_per_count) @ spec.load_per_volt.T


def sampling_step(time_s, /, *, rate_hz, field) -> int:
    """Samples of the fine grid ``time_s`` per sample at ``rate_hz``.

    Sampling picks grid points (no interpolation), so the grid rate must be an
    integer multiple of ``rate_hz``.
    """
    time_s = np.asarray(time_s, float)
    if time_s.ndim != 1 or len(time_s) < 2 or np.any(np.diff(time_s) <= 0):
        raise InputError(None, f"{field} time", "a strictly increasing time vector [s]")
    fine_hz = 1.0 / np.median(np.diff(time_s))
    step = int(round(fine_hz / rate_hz)) if rate_hz > 0 else 0
    if step < 1 or abs(step * rate_hz - fine_hz) > 1e-6 * fine_hz:
        raise InputError(None, f"{field} rate_hz", f"a rate that divides the signal's "
                         f"{fine_hz:.6g} Hz by an integer", rate_hz)
    return step


@dataclass(frozen=True)
class PlateAcquisition:
    """How the plate's channels are recorded: rate, amplifier (None: the force
    passed in is already filtered, e.g. by a model of the plate's own dynamics;
    it is then sampled as it is), noise and drift, and whether the ADC
    quantises. Rate 1200 Hz: the seed's force plate (seed Methods)."""

    rate_hz: float = 1200.0
    amplifier: Amplifier | None = field(default_factory=Amplifier)
    noise: PlateNoise = field(default_factory=PlateNoise)
    quantise: bool = True

    def __post_init__(self):
        if not (np.isfinite(self.rate_hz) and self.rate_hz > 0):
            raise InputError(None, "plate rate_hz", "a positive sampling rate [Hz]", self.rate_hz)


def acquire_plate(time_s, force_n, cop_m, /, *, spec: PlateSpec, rng: np.random.Generator,
                  acquisition: PlateAcquisition = PlateAcquisition(), free_moment_nm=None,
                  n_samples=None, cop_min_force_n=COP_MIN_FORCE_N) -> ForcePlates:
    """What the lab's system records of a true ground reaction.

    time_s (k,) [s] a fine uniform grid (lab clock); force_n (k, 3) [N] the
    force of the ground on the subject and cop_m (k, 3) [m] its centre of
    pressure, lab frame; free_moment_nm (k,) [N m] about the lab's up axis, or
    None (a planar model has none). Returns the plate sampled at
    ``acquisition.rate_hz`` from time_s[0] (``n_samples`` samples, default as
    many as the grid holds), as the C3D and Qualisys readers return it.
    """
    force = np.asarray(force_n, float)
    if force.ndim != 2 or force.shape[1] != 3 or len(force) != len(time_s):
        raise InputError(None, "force_n", "(n, 3) forces on the time grid", force.shape)
    if not np.all(np.isfinite(force)):
        raise InputError(None, "force_n", "finite forces [N]")
    R = spec.rotation
    up = -R[:, 2]                                      # the plate's z points into the floor
    moment, reference = wrench_at_cop(force, cop_m, free_moment_nm, up=up)
    loads = transducer_loads(force, moment, reference_m=reference, corners_m=spec.corners_m,
                             origin_m=spec.origin_m)
    step = sampling_step(time_s, rate_hz=acquisition.rate_hz, field="plate")
    if acquisition.amplifier is not None:
        loads = amplify(loads, rate_hz=acquisition.rate_hz * step, amplifier=acquisition.amplifier)
    loads = loads[::step]
    if n_samples is not None:
        if n_samples > len(loads):
            raise InputError(None, "n_samples", f"at most {len(loads)} samples", n_samples)
        loads = loads[:n_samples]
    t = time_s[0] + np.arange(len(loads)) / acquisition.rate_hz
    noise = acquisition.noise
    loads = (loads + rng.normal(0.0, 1.0, loads.shape) * np.asarray(noise.noise_sd_n_nm)
             + np.asarray(noise.offset_n_nm) + np.outer(t - t[0], noise.drift_n_nm_per_s))
    if acquisition.quantise:
        loads = quantise(loads, spec=spec)
    plate, _ = plate_from_transducer(spec.name, loads[:, :3], loads[:, 3:], corners_m=spec.corners_m,
                                     origin_m=spec.origin_m, convention="on_plate",
                                     cop_min_force_n=cop_min_force_n)
    return ForcePlates(time_s=t, plates=(plate,), vertical_axis=lab_vertical_axis(R))
