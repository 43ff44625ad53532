"""The lab-realism layer in one call: a clean sagittal trial -> what a lab records.

    trial (model frame, fine clock) --markers_to_lab, sample, noise, gaps--> Markers
                                    --wrench_to_lab, acquire_plate-------> ForcePlates
    both on the lab clock (0 s at the first frame), in one Recording.

Every part is an option with a default and its source; see docs/synthetic.md.
"""
from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field

import numpy as np

from pipeline.errors import InputError
from pipeline.recording import Provenance, Recording
from pipeline.synthetic.lab import (LabFrame, SagittalTrial, add_marker_gaps, add_marker_noise,
                                    check_gaps, check_noise_sd, markers_to_lab, wrench_to_lab)
from pipeline.synthetic.plate import PlateAcquisition, PlateSpec, acquire_plate, sampling_step


@dataclass(frozen=True)
class MarkerRealism:
    """Marker capture. rate_hz 240: the seed's Qualisys ProReflex (seed
    Methods). noise_sd_m 0.5 mm per coordinate: our chosen figure, an
    estimate within the sub-millimetre random error reviewed by Chiari et al.
    (2005, Gait Posture 21:197-211). Gaps (estimates): 0.1 per marker per
    second, 2-8 samples long (8 ms-33 ms at 240 Hz, inside the 50 ms the
    markers stage fills), none from 50 ms before to 100 ms after touchdown
    (the instants the kinematics report) unless ``gap_clear_s`` is None."""

    rate_hz: float = 240.0
    noise_sd_m: float = 0.0005
    gap_rate_per_s: float = 0.1
    gap_length_samples: tuple = (2, 8)
    gap_clear_s: tuple | None = (-0.05, 0.10)

    def __post_init__(self):
        if not (np.isfinite(self.rate_hz) and self.rate_hz > 0):
            raise InputError(None, "marker rate_hz", "a positive frame rate [Hz]", self.rate_hz)
        check_noise_sd(self.noise_sd_m)
        check_gaps(self.gap_rate_per_s, self.gap_length_samples)
        if self.gap_clear_s is not None and (len(self.gap_clear_s) != 2
                                             or not self.gap_clear_s[0] <= self.gap_clear_s[1]):
            raise InputError(None, "gap_clear_s", "(before, after) [s] relative to touchdown, "
                             "before <= after", self.gap_clear_s)


@dataclass(frozen=True)
class LabSetup:
    """One lab: its frame, its plate, where the markers sit laterally
    (lateral_offset_m {label: [m]}), how markers and plate are recorded, and
    where the COP lies laterally (cop_lateral_m [m]; 0: the model's plane)."""

    frame: LabFrame
    plate: PlateSpec
    lateral_offset_m: dict
    markers: MarkerRealism = field(default_factory=MarkerRealism)
    forces: PlateAcquisition = field(default_factory=PlateAcquisition)
    cop_lateral_m: float = 0.0

    def __post_init__(self):
        if not np.isfinite(self.cop_lateral_m):
            raise InputError(None, "cop_lateral_m", "a finite lateral position [m]", self.cop_lateral_m)


@dataclass(frozen=True)
class LabTrial:
    """The recording and where touchdown fell on the lab's clock [s]."""

    recording: Recording
    touchdown_s: float


def lab_recording(trial: SagittalTrial, /, *, setup: LabSetup, rng: np.random.Generator) -> LabTrial:
    """What the lab records of ``trial``: Markers (Z up, m; None for a trial
    without markers) and one plate, both from 0 s at the first frame, spanning
    whole marker frames with the plate samples inside them (as a C3D file
    needs: plate rate a multiple of the frame rate gives exactly rate ratio x
    frames samples)."""
    t0 = float(trial.marker_time_s[0])
    span_s = min(trial.marker_time_s[-1], trial.force_time_s[-1]) - t0
    rates = setup.markers.rate_hz, setup.forces.rate_hz
    n_frames = int(np.floor(span_s * rates[0] + 1e-9))
    ratio = rates[1] / rates[0]
    n_plate = int(round(n_frames * ratio)) if abs(ratio - round(ratio)) < 1e-9 \
        else int(np.floor(span_s * rates[1] + 1e-9))
    if n_frames < 2:
        raise InputError(None, "marker_time_s", "a trial of at least two marker frames", f"{span_s:g} s")
    # independent streams, so switching one part off leaves the others' draws alone
    noise_rng, gap_rng, plate_rng = rng.spawn(3)

    step = sampling_step(trial.marker_time_s, rate_hz=rates[0], field="marker")
    touchdown_s = float(trial.touchdown_s - t0)
    markers = None
    if trial.markers_m:
        # cameras expose at instants: the frames are grid samples, not averages
        sampled = {label: xy[::step][:n_frames] for label, xy in trial.markers_m.items()}
        # the lab's clock: frame k at k / rate exactly, 0 s at the first frame
        markers = markers_to_lab(np.arange(n_frames) / rates[0], sampled, frame=setup.frame,
                                 lateral_offset_m=setup.lateral_offset_m)
        options = setup.markers
        markers = add_marker_noise(markers, sd_m=options.noise_sd_m, rng=noise_rng)
        clear = () if options.gap_clear_s is None else (tuple(touchdown_s + np.asarray(options.gap_clear_s)),)
        markers = add_marker_gaps(markers, rate_per_s=options.gap_rate_per_s,
                                  length_samples=options.gap_length_samples, clear_windows_s=clear,
                                  rng=gap_rng)

    force, cop = wrench_to_lab(trial.grf_n, trial.cop_x_m, frame=setup.frame,
                               cop_lateral_m=setup.cop_lateral_m)
    plates = acquire_plate(trial.force_time_s - trial.force_time_s[0], force, cop, spec=setup.plate, rng=plate_rng,
                           acquisition=setup.forces, free_moment_nm=trial.free_moment_nm, n_samples=n_plate)
    provenance = Provenance(path="", sha256="", format="synthetic",
                            original_units={"points": "m", "force": "N", "moment": "N m"})
    return LabTrial(Recording(provenance=provenance, markers=markers, forces=plates), touchdown_s)


def options_from(cls, mapping, /, *, field_name: str):
    """``cls(**mapping)`` for a spec's options, naming a key ``cls`` does not have.

    The generator reads each realism part from its specification with this, so
    a typo ("noise_sd_mm") is one line naming ``<field_name>.<key>``.
    """
    mapping = dict(mapping or {})
    names = {f.name for f in dataclasses.fields(cls)}
    unknown = sorted(set(mapping) - names)
    if unknown:
        raise InputError(None, f"{field_name}.{unknown[0]}", f"one of {', '.join(sorted(names))}",
                         repr(unknown[0]))
    return cls(**mapping)
