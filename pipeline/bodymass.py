"""Body mass from the force plates, and the choice between it and subject.yaml.

Quiet standing gives it directly (m = mean vertical force / g over a steady
plateau). Drop jumps (the OpenCap trials) have no quiet standing: the subject steps off a
box, lands, and jumps again. Body mass then follows from the impulse–momentum
balance over a window with known centre-of-mass velocities at both ends:

    ∫ F_y dt = m (v_end − v_start) + m g (t_end − t_start)

and the velocities at touchdown and take-off come from the flight phases either
side, where the centre of mass is in free fall: a parabola with curvature −g
fitted to a marker near the centre of mass (the hip joint centres) gives its
velocity at the edge of the flight. During flight the whole body is a free
projectile, so this needs no segment model.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from pipeline.errors import InputError
from pipeline.forces import STANDARD_GRAVITY_M_PER_S2, vertical_signal
from pipeline.signal import finite_runs, moving_mean_std


def body_mass_from_impulse(vertical_force_n, /, *, time_s, start_s, end_s,
                           velocity_start_m_per_s, velocity_end_m_per_s,
                           gravity_m_per_s2=STANDARD_GRAVITY_M_PER_S2) -> float:
    """Mass [kg] from the vertical impulse over [start_s, end_s] [s].

    Velocities are vertical centre-of-mass velocities [m/s], up positive.
    """
    time_s = np.asarray(time_s, float)
    force = np.asarray(vertical_force_n, float)
    inside = (time_s >= start_s) & (time_s <= end_s)
    if inside.sum() < 2:
        raise InputError(None, "impulse window", f"at least 2 force samples between {start_s:g} s "
                         f"and {end_s:g} s", got=int(inside.sum()))
    impulse = np.trapezoid(force[inside], time_s[inside])
    momentum_per_kg = (velocity_end_m_per_s - velocity_start_m_per_s
                       + gravity_m_per_s2 * (time_s[inside][-1] - time_s[inside][0]))
    if momentum_per_kg <= 0:
        raise InputError(None, "impulse window", "a net upward change of momentum", f"{momentum_per_kg:.3g} m/s")
    return float(impulse / momentum_per_kg)


def free_fall_velocity(height_m, /, *, time_s, at_s, gravity_m_per_s2=STANDARD_GRAVITY_M_PER_S2) -> tuple[float, float]:
    """Vertical velocity [m/s] at ``at_s`` of a point in free fall.

    Fits h(t) = h0 + v0 (t − at_s) − g/2 (t − at_s)² by least squares (g fixed)
    to the samples given, which must all lie in one flight phase. Returns the
    velocity and the RMS fit residual [m] so a poor fit (not really in flight)
    can be flagged.
    """
    t = np.asarray(time_s, float) - at_s
    h = np.asarray(height_m, float)
    keep = np.isfinite(h)
    if keep.sum() < 4:
        raise InputError(None, "flight phase markers", "at least 4 valid samples in flight", int(keep.sum()))
    t, h = t[keep], h[keep]
    design = np.column_stack([np.ones_like(t), t])
    target = h + 0.5 * gravity_m_per_s2 * t**2
    (h0, v0), *_ = np.linalg.lstsq(design, target, rcond=None)
    residual = target - design @ np.array([h0, v0])
    return float(v0), float(np.sqrt(np.mean(residual**2)))


@dataclass(frozen=True)
class QuietStanding:
    """Body weight from a quiet-standing plateau: mass [kg], mean weight [N],
    its standard deviation [N], and the window (t0, t1) [s] in the file's clock."""

    mass_kg: float
    weight_n: float
    sd_n: float
    window_s: tuple


def body_weight_from_quiet_standing(vertical_force_n, /, *, time_s, window_s: float = 0.5,
                                    min_weight_n: float = 200.0,
                                    max_relative_sd: float = 0.03,
                                    gravity_m_per_s2: float = STANDARD_GRAVITY_M_PER_S2
                                    ) -> QuietStanding:
    """Mass from the longest quiet-standing stretch: the centres of consecutive
    ``window_s`` [s] windows each with a mean above ``min_weight_n`` [N] (well
    above an empty plate) and a standard deviation at most ``max_relative_sd``
    of its mean.
    The mass is the mean over the whole stretch, so slow postural sway averages
    out instead of biasing the answer toward one phase of it. The 3 % default
    is our estimate of postural-sway fluctuation, not a literature value."""
    force, time_s = vertical_signal(vertical_force_n, time_s)
    n = int(round(window_s * (1.0 / np.median(np.diff(time_s)))))
    expected = (f"a quiet-standing plateau of {window_s:g} s with mean above "
                f"{min_weight_n:g} N and sd below {max_relative_sd:.0%} of it")
    if n < 2 or n > len(force):
        raise InputError(None, "vertical force", expected, got=f"{len(force)} samples")
    mean, sd = moving_mean_std(force, window=n)
    ok = (mean > min_weight_n) & (sd <= max_relative_sd * mean)
    if not ok.any():
        raise InputError(None, "vertical force", expected)
    first, last = max(finite_runs(ok), key=lambda run: run[1] - run[0])
    # the centres of the steady windows: edge windows are steady "enough" while
    # still holding a little of whatever came before or after the plateau
    start, stop = first + n // 2, last + n // 2
    stretch = force[start:stop]
    weight_n = float(stretch.mean())
    return QuietStanding(weight_n / gravity_m_per_s2, weight_n, float(stretch.std()),
                         (float(time_s[start]), float(time_s[stop - 1])))


@dataclass(frozen=True)
class BodyMass:
    """The mass used for BW normalisation [kg], where it came from, and a note."""

    mass_kg: float
    source: str                      # "subject" or "force"; a disagreement is in flagged and note
    note: str
    flagged: bool


# The word a flagged body-mass note carries (body_mass.json "note", and the model's
# provenance of body_mass_kg), so later stages can find the disagreement.
DISAGREE = "DISAGREE"
CALIBRATION_SUSPECTED = "suspected force calibration (or body mass) error"


def calibration_suspicion(body_mass_note) -> str | None:
    """The words later stages carry (the fit's warnings, the diagnosis's finding)
    when the declared and the force-plate body mass disagree, else None: a force
    gain error and a wrong declared mass look the same, and either scales every
    force in body weights, so a fit to them and a diagnosis of them carry it."""
    if not body_mass_note or DISAGREE not in str(body_mass_note):
        return None
    return (f"{CALIBRATION_SUSPECTED}: {str(body_mass_note).split('; ' + DISAGREE)[0]}: "
            "the GRF in body weights, the fit and any missing physics found carry this ratio")


def resolve_body_mass(*, from_force_kg, from_subject_kg, tolerance_fraction: float = 0.05,
                      prefer: str = "subject") -> BodyMass:
    """Choose between the force-plate mass and the subject file's mass [kg].

    Either may be None.  Both present: ``prefer`` ("subject" or "force") wins and a
    relative difference beyond ``tolerance_fraction`` is flagged in the note.
    """
    if prefer not in ("subject", "force"):
        raise InputError(None, "prefer", '"subject" or "force"', got=prefer)
    valid = {name: float(v) for name, v in (("force", from_force_kg),
                                            ("subject", from_subject_kg))
             if v is not None and np.isfinite(v) and v > 0}
    if not valid:
        raise InputError(None, "body mass", "a positive mass [kg] from subject.yaml (anthropometry.body_mass_kg), "
                         "from quiet standing on the force plates, or from a landing whose force record holds "
                         "flight on both sides of its contact (impulse-momentum)",
                         got=f"force {from_force_kg}, subject {from_subject_kg}")
    if len(valid) == 1:
        (source, mass), = valid.items()
        return BodyMass(mass, source, f"only the {source} mass is available", False)
    other = "force" if prefer == "subject" else "subject"
    difference = (valid["force"] - valid["subject"]) / valid["subject"]
    flagged = abs(difference) > tolerance_fraction
    note = (f"force-plate mass {valid['force']:.1f} kg vs subject {valid['subject']:.1f} kg "
            f"({difference:+.1%}); using {prefer}")
    if flagged:
        note += f"; {DISAGREE} beyond {tolerance_fraction:.0%}, check the {other} value"
    return BodyMass(valid[prefer], prefer, note, flagged)
