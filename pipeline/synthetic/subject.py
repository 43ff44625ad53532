"""A whole synthetic subject from its specification (pure: spec in, recordings out).

``build_subject(spec, base=...)`` returns :class:`SyntheticSubject`: the
recordings a lab would have (landings, static trial, shank and thigh impact
tests), the ``subject.yaml`` document that describes them as a lab would, and
the answer key (the truth), which stays outside ``raw/``. The adapter
(pipeline/adapters/lab_files.py, ``write_subject``) puts them on disk.

Randomness: each trial draws from its own stream, ``SeedSequence(seed,
spawn_key=(kind, index))``, one for its touchdown variation and one for the
lab-realism layer, so the same spec and seed give the same bytes, and adding a
trial leaves the others unchanged. Layout and defaults: docs/synthetic.md.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from model import parse_parameters
from model.impact_test import impact_test_parameters
from pipeline import settings
from pipeline.errors import InputError
from pipeline.softtissue import displacement_magnitude, displacement_spectrum, spectrum_peaks
from pipeline.synthetic.geometry import MarkerPoint, marker_point, simulated_markers, tissue_displacement
from pipeline.synthetic.lab import LabFrame
from pipeline.synthetic.lab import wrench_to_lab
from pipeline.synthetic.plate import (Amplifier, PlateAcquisition, PlateNoise, acquire_plate, bridge_plate,
                                      calibrated_plate)
from pipeline.synthetic.realism import LabSetup, MarkerRealism, lab_recording, options_from
from pipeline.synthetic.truth import truth_parameters
from pipeline.synthetic import trials as make

KINDS = {"landing": 1, "static": 2, "shank_test": 3, "thigh_test": 4}
PLATES = {"bertec": calibrated_plate, "bridge": bridge_plate}
ROLES = {"shank": "shank_test", "thigh": "thigh_test"}


@dataclass(frozen=True)
class RecordingFile:
    """One recording to write: its file name in the subject folder, the
    Recording, the format ("c3d" or "qtm") and the writer's options."""

    name: str
    recording: object
    format: str
    options: dict = field(default_factory=dict)


@dataclass(frozen=True)
class SyntheticSubject:
    name: str
    subject_yaml: dict
    recordings: tuple
    answer_key: dict


def _rng(seed: int, kind: str, index: int) -> tuple:
    """(variation, realism) generators of one trial, independent of every other trial."""
    sequence = np.random.SeedSequence(int(seed), spawn_key=(KINDS[kind], int(index)))
    variation, realism = sequence.spawn(2)
    return np.random.default_rng(variation), np.random.default_rng(realism)


def _lab(spec: dict) -> tuple[LabFrame, object, dict]:
    lab = spec.get("lab", {})
    frame = LabFrame(yaw_rad=math.radians(lab.get("yaw_deg", 97.0)), origin_m=tuple(lab.get("origin_m", (1.2, 0.6, 0.0))))
    plate_spec = lab.get("plate", {})
    kind = plate_spec.get("kind", "bertec")
    if kind not in PLATES:
        raise InputError(None, "lab.plate.kind", f"one of {sorted(PLATES)}", repr(kind))
    # the plate's long side along the runway (the subject's forward direction, rounded to a lab axis),
    # centred ahead of the landing point by centre_ahead_m
    forward = frame.rotation[:, 0]
    axis = np.zeros(3)
    axis[int(np.argmax(np.abs(forward[:2])))] = np.sign(forward[np.argmax(np.abs(forward[:2]))])
    centre = np.asarray(frame.origin_m) + forward * plate_spec.get("centre_ahead_m", 0.1)
    centre = np.round(centre * 1000.0) / 1000.0          # surveyed plates sit on whole millimetres
    centre[2] = 0.0
    plate = PLATES[kind](centre_m=centre, x_axis=axis)
    forces = lab.get("forces", {})
    acquisition = PlateAcquisition(
        rate_hz=forces.get("rate_hz", 1200.0),
        amplifier=None if forces.get("amplifier", {}) is None else options_from(Amplifier, forces.get("amplifier"),
                                                                                   field_name="lab.forces.amplifier"),
        noise=options_from(PlateNoise, forces.get("noise"), field_name="lab.forces.noise"),
        quantise=forces.get("quantise", True))
    markers = dict(lab.get("markers", {}))
    if "gap_length_samples" in markers:
        markers["gap_length_samples"] = tuple(markers["gap_length_samples"])
    if markers.get("gap_clear_s") is not None and "gap_clear_s" in markers:
        markers["gap_clear_s"] = tuple(markers["gap_clear_s"])
    realism = options_from(MarkerRealism, markers, field_name="lab.markers")
    return frame, plate, {"markers": realism, "forces": acquisition}


def _setup(frame, plate, parts, points: dict) -> LabSetup:
    return LabSetup(frame=frame, plate=plate, lateral_offset_m={k: p.lateral_m for k, p in points.items()},
                    markers=parts["markers"], forces=parts["forces"])


def _jitter(rng, sd, limit_sd=1.5):
    """A normal draw of SD ``sd`` cut at limit_sd SDs: trial-to-trial variation stays
    within the spec's stated spread (seed Methods: orientations within 1 deg)."""
    return float(sd * np.clip(rng.standard_normal(), -limit_sd, limit_sd))


def _touchdown(spec: dict, rng, *, gravity, drop_height_m) -> dict:
    """A trial's touchdown state (an ``initial:`` block) drawn around the spec's mean."""
    td = spec["touchdown"]
    angles = {k: float(v) + _jitter(rng, td.get("angle_sd_deg", 0.0)) for k, v in td["angles_deg"].items()}
    rates = {k: float(v) + _jitter(rng, td.get("angular_velocity_sd_deg_per_s", 0.0))
             for k, v in td.get("angular_velocities_deg_per_s", {}).items()}
    down = math.sqrt(2.0 * gravity * drop_height_m) * (1.0 + _jitter(rng, td.get("speed_sd_fraction", 0.0)))
    forward = float(td.get("forward_m_per_s", 0.0)) + _jitter(rng, td.get("forward_sd_m_per_s", 0.0))
    return {"angles_deg": angles, "angular_velocities_deg_per_s": rates,
            "com_velocity_m_per_s": [forward, -down], "first_contact": td.get("first_contact", "heel")}


def _points(params, specs: dict, field_name: str) -> dict:
    return {label: marker_point(params, entry, field=f"{field_name}.{label}") for label, entry in specs.items()}


def _array_points(params, array: dict, *, body: str, rider: str) -> dict:
    """The 28-marker array: rows along the segment x columns across it, on the
    tissue's surface (transverse_m), following the tissue by skin_fraction."""
    rows, columns = int(array.get("rows", 7)), int(array.get("columns", 4))
    along = np.linspace(*array["along_m"], rows)
    lateral = np.linspace(*array["lateral_m"], columns)
    points, k = {}, 0
    for a in along:
        for z in lateral:
            k += 1
            points[f"A{k:02d}"] = MarkerPoint(body, float(a), float(array["transverse_m"]), float(z), rider,
                                              float(array.get("skin_fraction", 1.0)))
    return points


def _recorded_peak(trial, setup: LabSetup) -> float:
    """Peak vertical force [N] of what the plate records without noise, offset or
    quantisation: the truth after the amplifier's low-pass and the sampling,
    which no analysis of the file can undo."""
    quiet = PlateAcquisition(rate_hz=setup.forces.rate_hz, amplifier=setup.forces.amplifier,
                             noise=PlateNoise(noise_sd_n_nm=(0.0,) * 6, offset_n_nm=(0.0,) * 6,
                                              drift_n_nm_per_s=(0.0,) * 6), quantise=False)
    force, cop = wrench_to_lab(trial.grf_n, trial.cop_x_m, frame=setup.frame)
    plates = acquire_plate(trial.force_time_s - trial.force_time_s[0], force, cop, spec=setup.plate,
                           rng=np.random.default_rng(0), acquisition=quiet)
    return float(np.max(plates.plates[0].force_n[:, 2]))


def _table1(mapping: dict, *, source: str) -> dict:
    """subject.yaml's ``segment_inertia`` (seed Table 1 layout, cm) of a parameter
    mapping: each bone, its heaviest rider as its soft tissue (both legs lumped)."""
    bodies = mapping["bodies"]

    def row(body, com_above_m):
        return {"mass_kg": body["mass_kg"], "moment_of_inertia_kg_m2": body["moment_of_inertia_kg_m2"],
                "length_cm": body["length_m"] * 100.0, "com_above_midpoint_cm": com_above_m * 100.0}

    segments = {}
    for name, body in bodies.items():
        segment = body.get("segment")
        if segment is None:
            continue
        riders = [r for r in bodies.values() if r.get("rides_on") == name]
        if not riders:
            segments[segment] = {"whole": row(body, body["com_above_midpoint_m"])}
            continue
        soft = max(riders, key=lambda r: r["mass_kg"])
        # a rider resting r along the bone (toward its lower end) has its COM r below the bone's
        segments[segment] = {"bone": row(body, body["com_above_midpoint_m"]),
                             "soft_tissue": row(soft, body["com_above_midpoint_m"] - soft["rest_in_bone_m"][0])}
    return {"source": source, "segments": segments}


def _steps(duration_s: float, name: str) -> int:
    n = int(round(duration_s * make.FINE_HZ))
    if n < 2:
        raise InputError(None, name, "a duration of at least two fine samples", duration_s)
    return n


def _bone_angles(result, times_s, skeleton) -> dict:
    """{instant: {body: deg}} of the bones (skeleton bodies), wrapped to (-180, 180]."""
    table = result.table
    t = table["time_from_touchdown_s"].to_numpy()
    out = {}
    for name, instant in times_s.items():
        out[name] = {b: float(np.degrees(np.angle(np.exp(1j * np.interp(instant, t, table[f"angle_{b}_rad"])))))
                     for b in skeleton}
    return out


def _line_angles(markers: dict, index: int, landmarks: dict, segments: dict) -> dict:
    """Angles of the lines between clean markers at one fine sample (deg, from the
    vertical, clockwise +): what the markers themselves say, skin motion included."""
    out = {}
    for segment, (upper, lower) in segments.items():
        d = markers[landmarks[lower]][index] - markers[landmarks[upper]][index]
        out[segment] = float(np.degrees(math.atan2(d[0], d[1])))
    return out


SEGMENT_LINES = {"foot": ("toe", "heel"), "shank": ("knee", "ankle"), "thigh": ("hip", "knee"),
                 "trunk": ("shoulder", "hip")}


def build_subject(spec: dict, /, *, base: dict) -> SyntheticSubject:
    """The subject described by ``spec`` (validated by the adapter against
    workflow/schemas/synthetic-spec.schema.yaml), its truth built on the
    parameter mapping ``base``."""
    name = spec["subject"]
    seed = int(spec["seed"])
    truth_spec = spec.get("truth", {})
    truth = truth_parameters(base, values=truth_spec.get("values"), extensions=truth_spec.get("extensions"))
    params = parse_parameters(truth)
    gravity = params.gravity_m_per_s2
    total_mass = sum(b.mass_kg for b in params.bodies.values())
    frame, plate, parts = _lab(spec)
    stamp = spec.get("time_stamp", "2026-01-01, 09:00:00")
    recordings, trials, key_trials = [], {}, {}
    landmarks = {k: v["landmark"] for k, v in spec["markers"].items()}
    landmark_of = {lm: label for label, lm in landmarks.items()}
    points = _points(params, {k: {f: v for f, v in e.items() if f != "landmark"} for k, e in spec["markers"].items()},
                     "markers")
    setup = _setup(frame, plate, parts, points)
    after_s = float(spec.get("after_touchdown_s", settings.AFTER_TOUCHDOWN_S))

    landing = spec["landings"]
    for i in range(int(landing.get("trials", 2))):
        trial = f"{landing.get('name', 'drop')}{i + 1:02d}"
        variation, realism = _rng(seed, "landing", i)
        touchdown = _touchdown(landing, variation, gravity=gravity, drop_height_m=spec["drop_height_m"])
        # touchdown falls between camera frames and plate samples, as a real one does
        before = _steps(landing.get("flight_s", 0.25), "landings.flight_s") + int(variation.integers(1, 50))
        made = make.landing(truth, touchdown=touchdown, points=points, samples_before=before,
                            contact_s=landing.get("contact_s", 0.4), standing_s=landing.get("standing_s", 1.0),
                            marker_hz=parts["markers"].rate_hz)
        lab = lab_recording(made.trial, setup=setup, rng=realism)
        fmt = landing.get("format", "c3d")
        file = f"{trial}.{'c3d' if fmt == 'c3d' else 'tsv'}"
        options = ({"plates": [plate.calibration], "plate_type": landing.get("plate_type", 2),
                    "software": "pipeline.synthetic"} if fmt == "c3d"
                   else {"plates": [plate], "time_stamp": stamp})
        recordings.append(RecordingFile(file, lab.recording, fmt, options))
        forces = file if fmt == "c3d" else f"{trial}_f_1.tsv"
        trials[trial] = {"role": "landing", "markers": file, "forces": forces,
                         "marker_rate_hz": parts["markers"].rate_hz, "force_rate_hz": parts["forces"].rate_hz}
        table = made.result.table
        grf = table["grf_y_n"].to_numpy()
        peak = int(np.argmax(grf))
        clean = {instant: simulated_markers(made.result, points, rows=slice(row, row + 1))
                 for instant, row in (("touchdown", 0), ("after", int(round(after_s * make.FINE_HZ))))}
        key_trials[trial] = {
            "role": "landing", "file": file, "touchdown_s": lab.touchdown_s, "touchdown": touchdown,
            "peak_grf_n": float(grf[peak]), "peak_grf_bw": float(grf[peak] / (total_mass * gravity)),
            "peak_grf_recorded_n": _recorded_peak(made.trial, setup),
            "time_of_peak_s": float(table["time_from_touchdown_s"].iloc[peak]),
            "com_velocity_touchdown_m_per_s": [float(table["com_body_vx_m_per_s"].iloc[0]),
                                               float(table["com_body_vy_m_per_s"].iloc[0])],
            "landmark_velocity_touchdown_m_per_s": {lm: [float(v) for v in made.touchdown_velocity[label]]
                                                    for lm, label in landmark_of.items()},
            "bone_angles_deg": _bone_angles(made.result, {"touchdown": 0.0, "after": after_s}, params.plan.skeleton),
            "marker_angles_deg": {instant: _line_angles(markers, 0, landmark_of, SEGMENT_LINES)
                                  for instant, markers in clean.items()},
        }

    static = spec.get("static")
    for i in range(int(static.get("trials", 1)) if static else 0):
        trial = f"{static.get('name', 'static')}{i + 1:02d}"
        _, realism = _rng(seed, "static", i)
        standing = make.standing(truth, angles_deg=static["angles_deg"], points=points,
                                 duration_s=static.get("duration_s", 3.0), marker_hz=parts["markers"].rate_hz)
        lab = lab_recording(standing, setup=setup, rng=realism)
        recordings.append(RecordingFile(f"{trial}.tsv", lab.recording, "qtm", {"plates": [plate], "time_stamp": stamp}))
        trials[trial] = {"role": "static", "markers": f"{trial}.tsv", "forces": f"{trial}_f_1.tsv"}
        key_trials[trial] = {"role": "static", "body_weight_n": total_mass * gravity}

    softtissue = {}
    for test, entry in (spec.get("impact_tests") or {}).items():
        role = ROLES[test]
        body, rider = entry["array"]["body"], entry["array"]["rider"]
        bone_points = _points(params, entry["bone_markers"], f"impact_tests.{test}.bone_markers")
        array = _array_points(params, entry["array"], body=body, rider=rider)
        test_points = {**bone_points, **array}
        test_setup = _setup(frame, plate, parts, test_points)
        passive, longer = [], []
        for i in range(int(entry.get("trials", 6))):
            trial = f"{test}{i + 1:02d}"
            variation, realism = _rng(seed, role, i)
            speed = entry["speed_m_per_s"] * (1.0 + _jitter(variation, entry.get("speed_sd_fraction", 0.0)))
            test_model = impact_test_parameters(truth, test=test, speed_m_per_s=speed,
                                             foot_angle_deg=entry.get("foot_angle_deg", -95.0),
                                             tilt_deg=entry.get("tilt_deg", 0.0))
            before = _steps(entry.get("before_s", 0.15), f"impact_tests.{test}.before_s") + int(variation.integers(1, 50))
            made = make.impact_test(test_model, points=test_points, samples_before=before,
                                    marker_hz=parts["markers"].rate_hz,
                                    duration_s=entry.get("duration_s", 1.0))
            lab = lab_recording(made.trial, setup=test_setup, rng=realism)
            recordings.append(RecordingFile(f"{trial}.tsv", lab.recording, "qtm",
                                            {"plates": [plate], "time_stamp": stamp}))
            trials[trial] = {"role": role, "markers": f"{trial}.tsv", "forces": f"{trial}_f_1.tsv",
                             "bone_markers": list(entry["bone_marker_order"]), "array_markers": list(array)}
            table = made.result.table
            key_trials[trial] = {"role": role, "touchdown_s": lab.touchdown_s, "speed_m_per_s": speed,
                                 "peak_grf_n": float(table["grf_y_n"].max()),
                                 "peak_grf_recorded_n": _recorded_peak(made.trial, test_setup)}
            # at the cameras' instants after touchdown: what the arrays could show
            displacement = tissue_displacement(made.result, array, rows=made.rows)
            time_s = made.result.time_from_touchdown_s[made.rows]
            # the soft-tissue stage's windows (their one home: pipeline.settings), whose truth the key gives
            passive.append(_window(displacement, time_s, settings.PASSIVE_WINDOW_S))
            longer.append(_window(displacement, time_s, settings.SPECTRUM_WINDOW_S))
        magnitude = displacement_magnitude(passive)
        spectrum = displacement_spectrum(longer, rate_hz=parts["markers"].rate_hz)
        peaks = spectrum_peaks(spectrum, prominence_fraction=settings.PEAK_PROMINENCE_FRACTION)
        top = peaks.sort_values("amplitude", ascending=False).head(3)
        softtissue[test] = {"magnitude_m": magnitude.mean_m, "magnitude_sd_m": magnitude.sd_m,
                            "per_trial_m": [float(v) for v in magnitude.per_trial_m],
                            "peak_frequencies_hz": sorted(float(f) for f in top["frequency_hz"]),
                            "spectrum_window_s": list(settings.SPECTRUM_WINDOW_S)}

    # a subject measured (DXA, MRI) gives the inertia of its tissues as they are, not of the
    # extension's parts: the rows come from the truth before its extensions
    inertia = ({"segment_inertia": _table1(truth_parameters(base, values=truth_spec.get("values")),
                                           source=spec["segment_inertia"]["source"])}
               if "segment_inertia" in spec else {})
    subject_yaml = {"subject": name, "description": spec.get("description", ""),
                    **({"source": spec["source"]} if "source" in spec else {}),
                    "anthropometry": spec["anthropometry"], **inertia, "drop_height_m": spec["drop_height_m"],
                    "lab": {"point_units": "mm"}, "landmarks": {lm: label for label, lm in landmarks.items()},
                    "trials": trials}
    answer = {"subject": name, "seed": seed, "body_mass_kg": total_mass,
              "extensions": truth_spec.get("extensions") or {}, "truth": truth,
              "trials": key_trials, "softtissue": softtissue,
              "note": "the truth of this synthetic subject; only tests and benchmarks read it"}
    return SyntheticSubject(name, subject_yaml, tuple(recordings), answer)


def _window(displacement, time_s, window_s) -> np.ndarray:
    """The samples inside window_s [s] after touchdown, both ends inclusive."""
    inside = (time_s >= window_s[0] - 1e-9) & (time_s <= window_s[1] + 1e-9)
    return displacement[inside]
