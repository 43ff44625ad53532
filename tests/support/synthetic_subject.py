"""A small synthetic subject written in real lab formats.

The landing is a Qualisys QTM export, as in the seed's lab (240 Hz markers,
1200 Hz plate, Z up), written by the generator's own writer
(pipeline.adapters.lab_files); the impact tests are OpenSim TRC markers with MOT
forces, written by the package's writers (pipeline.writers).

Used by the end-to-end workflow test: a landing with known angles and a known
touchdown, and shank/thigh impact tests whose marker arrays oscillate in the bone
frame at known frequencies. Everything is seeded, so the files are identical on
every run.
"""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd
import yaml

from pipeline.adapters.lab_files import write_qtm_trial
from pipeline.kinematics import com_position
from pipeline.recording import ForcePlate, ForcePlates, Markers, Provenance, Recording
from pipeline.writers.mot import grf_columns, mot_text
from pipeline.writers.trc import trc_text

G = 9.81
TIME_STAMP = "2026-01-01, 10:00:00"


def write_trc(path, time_s, labels, positions_m):
    """OpenSim TRC in mm (tab-separated; pipeline.writers.trc, the header OpenSim and OpenCap write)."""
    Path(path).write_text(trc_text(time_s, labels, positions_m, name=Path(path).name))
    return Path(path)


def write_forces_mot(path, time_s, force_n, cop_m):
    """OpenSim force MOT with one plate named '1' (Y up, N, m, no free moment; pipeline.writers.mot)."""
    plate = ("1_", force_n, cop_m, np.zeros((len(time_s), 3)))
    Path(path).write_text(mot_text(time_s, grf_columns([plate]), name=Path(path).name, in_degrees=False))
    return Path(path)


def qualisys_trial(time_s, labels, positions_m, force_time_s, force_on_subject_n, cop_m, *, corners_m):
    """A Recording as QTM holds it (lab frame, Z up): markers (None if
    ``time_s`` is None) and one plate whose moment is that of the force at the
    COP about the plate centre (no free moment)."""
    markers = None if time_s is None else Markers(time_s=np.asarray(time_s), positions_m=np.asarray(positions_m),
                                                  labels=tuple(labels))
    centre = np.mean(corners_m, axis=0)
    force = np.asarray(force_on_subject_n, float)
    plate = ForcePlate(name="Force-plate 1", force_n=force, moment_nm=np.cross(cop_m - centre, force),
                       cop_m=np.asarray(cop_m, float), free_moment_nm=np.zeros(len(force)),
                       corners_m=np.asarray(corners_m, float), moment_reference_m=centre)
    forces = ForcePlates(time_s=np.asarray(force_time_s), plates=(plate,), vertical_axis=2)
    return Recording(provenance=Provenance(path="", sha256="", format="synthetic"), markers=markers,
                     forces=forces)


def unit(angle_rad):
    """Segment axis e(θ) = (sin θ, cos θ) in the sagittal plane (docs/model-parameters.md);
    an array of angles gives (n, 2)."""
    return np.stack([np.sin(angle_rad), np.cos(angle_rad)], axis=-1)


SEGMENT_ORDER = ("foot", "shank", "thigh", "trunk")
LANDMARK_ORDER = ("toe", "heel", "ankle", "knee", "hip", "shoulder")


def _stick_figure(angles, heel, lengths):
    """Landmarks (n, 2) built upward from the heel; angles (n, 4) in SEGMENT_ORDER [rad]."""
    points = {"heel": heel, "toe": heel - lengths["foot"] * unit(angles[:, 0]),
              "ankle": heel + np.array([0.05, 0.07])}
    points["knee"] = points["ankle"] - lengths["shank"] * unit(angles[:, 1])
    points["hip"] = points["knee"] - lengths["thigh"] * unit(angles[:, 2])
    points["shoulder"] = points["hip"] - lengths["trunk"] * unit(angles[:, 3])
    return points


def _com_from_heel(angles, lengths):
    """The COM_MODEL estimate relative to the heel [m], (n, 2), for segment angles (n, 4)."""
    points = _stick_figure(angles, np.zeros((len(angles), 2)), lengths)
    return com_position(pd.DataFrame({f"{name}_{axis}_m": xy[:, i] for name, xy in points.items()
                                      for i, axis in enumerate("xy")}))


def landing_trial(*, touchdown_s=0.30, speed_m_per_s=2.9, forward_m_per_s=0.0,
                  flight_rates_deg_per_s=(0.0, 0.0, 0.0, 0.0),
                  flight_accelerations_deg_per_s2=(0.0, 0.0, 0.0, 0.0),
                  rate_hz=240.0, force_rate_hz=1200.0, body_mass_kg=70.0, seed=1):
    """Markers and force of a stick figure falling, then landing heel first.

    Flight: the whole-body COM estimate (pipeline.kinematics.COM_MODEL, so the truth
    is that of the quantity the pipeline estimates) falls freely and reaches
    (forward_m_per_s, -speed_m_per_s) at touchdown.  Segments (SEGMENT_ORDER) reach
    ``flight_rates_deg_per_s`` at touchdown, with ``flight_accelerations_deg_per_s2``
    over the last 150 ms of flight (a constant rate before).  At touchdown the heel
    stops dead -- the hard deceleration a low-pass filter smears into the flight --
    the flight rotation dies away with a 20 ms time constant and the angles (deg,
    seed Table 2 at impact) reach the Table-2 change at 40 ms after touchdown.
    Lab frame: X forward, Y up, Z lateral.  Marker noise 0.5 mm per axis (seeded).
    """
    rng = np.random.default_rng(seed)
    t = np.arange(0.0, 1.4, 1.0 / rate_hz)
    tau = t - touchdown_s
    at_impact = np.radians([-92.0, -175.0, 165.0, -165.0])          # SEGMENT_ORDER
    change_40ms = np.radians([4.0, 3.0, -18.0, 16.0])
    rates, accelerations = np.radians(flight_rates_deg_per_s), np.radians(flight_accelerations_deg_per_s2)
    # flight: theta_td + omega tau + alpha tau^2 / 2 over the last 150 ms, its tangent before
    late = np.clip(tau, -0.150, 0.0)
    flight = np.outer(np.minimum(tau, 0.0), rates) + np.outer(late ** 2 / 2 + (np.minimum(tau, 0.0) - late) * late, accelerations)
    # contact: the rotation decays (rate continuous at touchdown) while the Table-2 change starts
    # smoothly: s = 1 - cos(pi t / 80 ms), held after 80 ms
    decay_s = 0.020
    after = np.clip(tau, 0.0, None)
    contact = (np.outer(decay_s * (1.0 - np.exp(-after / decay_s)), rates)
               + np.outer(1.0 - np.cos(np.pi * np.minimum(after, 0.080) / 0.080), change_40ms))
    angles = at_impact + flight + contact
    lengths = {"foot": 0.25, "shank": 0.42, "thigh": 0.43, "trunk": 0.60}
    com_from_heel = _com_from_heel(angles, lengths)
    heel_td = np.array([0.0, 0.03])
    com_td = heel_td + _com_from_heel(at_impact[None, :], lengths)[0]
    before = np.minimum(tau, 0.0)[:, None]
    com = com_td + before * np.array([forward_m_per_s, -speed_m_per_s]) - 0.5 * G * before ** 2 * np.array([0.0, 1.0])
    heel = np.where(tau[:, None] < 0, com - com_from_heel, heel_td)
    points = _stick_figure(angles, heel, lengths)
    labels = ["TOE", "HEEL", "ANK", "KNEE", "HIP", "SHO"]
    positions = np.stack([np.column_stack([points[k], np.zeros_like(t)]) for k in LANDMARK_ORDER], axis=1)
    positions += rng.normal(0.0, 0.0005, positions.shape)

    tf = np.arange(0.0, 1.4, 1.0 / force_rate_hz)
    weight = body_mass_kg * G
    since = tf - touchdown_s
    impact = np.where((since >= 0) & (since < 0.03), 12.0 * weight * np.sin(np.pi * since / 0.03), 0.0)
    settle = np.where(since >= 0, weight * (1.0 + 1.5 * np.exp(-np.clip(since, 0, None) / 0.08)), 0.0)
    force = np.column_stack([np.zeros_like(tf), impact + settle, np.zeros_like(tf)])
    force[:, 1] += rng.normal(0.0, 2.0, len(tf))
    force[since < 0, 1] = rng.normal(0.0, 2.0, (since < 0).sum())
    # heel strike: the COP sits under the heel pad, 5 cm ahead of the heel landmark (0.2 of the
    # heel -> toe line), for 30 ms, then rolls forward as the forefoot comes down
    roll = np.clip((since - 0.030) / 0.050, 0.0, 1.0)
    cop = np.column_stack([0.05 + 0.13 * roll, np.zeros_like(tf), np.zeros_like(tf)])
    rates_deg = dict(zip(SEGMENT_ORDER, np.asarray(flight_rates_deg_per_s, dtype=float)))
    rates_deg |= {"ankle": rates_deg["foot"] - rates_deg["shank"], "knee": rates_deg["shank"] - rates_deg["thigh"],
                  "hip": rates_deg["thigh"] - rates_deg["trunk"]}
    return {"time_s": t, "labels": labels, "positions_m": positions, "touchdown_s": touchdown_s,
            "force_time_s": tf, "force_n": force, "cop_m": cop, "angles_at_impact_rad": at_impact,
            "angles_at_40ms_rad": at_impact + decay_s * (1.0 - np.exp(-0.040 / decay_s)) * rates + change_40ms,
            "com_velocity_touchdown_m_per_s": (forward_m_per_s, -speed_m_per_s),
            "angular_velocity_touchdown_deg_per_s": rates_deg, "marker_noise_m": 0.0005}


def impact_test(*, frequencies_hz, amplitudes_m, impact_s=0.20, rate_hz=240.0, force_rate_hz=1200.0,
                n_array=28, damping_s=0.12, seed=2):
    """A stamping impact: bone markers rigid, a 28-marker array oscillating in the bone frame."""
    rng = np.random.default_rng(seed)
    t = np.arange(0.0, 1.3, 1.0 / rate_hz)
    since = np.clip(t - impact_s, 0.0, None)
    envelope = np.where(t >= impact_s, np.exp(-since / damping_s), 0.0)
    oscillation = sum(a * np.sin(2 * np.pi * f * since) for f, a in zip(frequencies_hz, amplitudes_m)) * envelope
    bone_origin = np.column_stack([0.2 + 0.0 * t, 0.5 - 0.3 * np.clip(impact_s - t, 0, None), 0.0 * t])
    bone = {"LMAL": [0.0, 0.0, 0.04], "MMAL": [0.0, 0.0, -0.04], "LKNE": [0.0, 0.40, 0.05]}
    grid = [(0.02 * (i % 4), 0.10 + 0.03 * (i // 4), 0.06) for i in range(n_array)]
    labels = list(bone) + [f"A{i + 1:02d}" for i in range(n_array)]
    positions = [bone_origin + np.array(offset) for offset in bone.values()]
    for offset in grid:
        moving = bone_origin + np.array(offset)
        moving[:, 1] += oscillation
        positions.append(moving)
    positions = np.stack(positions, axis=1) + rng.normal(0.0, 0.0002, (len(t), len(labels), 3))

    tf = np.arange(0.0, 1.3, 1.0 / force_rate_hz)
    since_f = tf - impact_s
    fy = np.where((since_f >= 0) & (since_f < 0.04), 4000.0 * np.sin(np.pi * since_f / 0.04), 0.0)
    fy = fy + np.where(since_f >= 0.04, 300.0, 0.0) + rng.normal(0.0, 2.0, len(tf))
    force = np.column_stack([np.zeros_like(tf), fy, np.zeros_like(tf)])
    cop = np.column_stack([np.full_like(tf, 0.2), np.zeros_like(tf), np.zeros_like(tf)])
    return {"time_s": t, "labels": labels, "positions_m": positions,
            "force_time_s": tf, "force_n": force, "cop_m": cop}


def write_subject(folder, *, name="synthetic-01", body_mass_kg=70.0):
    """Write raw/<name>/ with one landing, two shank and two thigh tests. Returns the landing truth."""
    folder = Path(folder) / name
    folder.mkdir(parents=True, exist_ok=True)
    landing = landing_trial(body_mass_kg=body_mass_kg)
    # the landing as a Qualisys lab records it: X forward, Y lateral, Z up
    to_z_up = np.array([[1.0, 0.0, 0.0], [0.0, 0.0, 1.0], [0.0, -1.0, 0.0]])   # (x, y, z) -> (x, -z, y)
    corners = np.array([[0.3, 0.2, 0.0], [-0.3, 0.2, 0.0], [-0.3, -0.2, 0.0], [0.3, -0.2, 0.0]])
    write_qtm_trial(folder / "land01.tsv", qualisys_trial(
        landing["time_s"], landing["labels"], landing["positions_m"] @ to_z_up.T, landing["force_time_s"],
        landing["force_n"] @ to_z_up.T, landing["cop_m"] @ to_z_up.T, corners_m=corners), time_stamp=TIME_STAMP)
    trials = {"land01": {"role": "landing", "markers": "land01.tsv", "forces": "land01_f_1.tsv",
                         "marker_rate_hz": 240.0, "force_rate_hz": 1200.0}}
    # quiet standing on the plate: body weight with 1 % postural sway
    rng = np.random.default_rng(3)
    t_stand = np.arange(0.0, 2.0, 1.0 / 1200.0)
    sway = body_mass_kg * G * (1.0 + 0.01 * np.sin(2 * np.pi * 0.4 * t_stand)) + rng.normal(0.0, 2.0, t_stand.size)
    standing = np.column_stack([np.zeros_like(t_stand), np.zeros_like(t_stand), sway])
    cop_stand = np.tile([0.02, 0.0, 0.0], (t_stand.size, 1))
    write_qtm_trial(folder / "stand01.tsv", qualisys_trial(None, (), None, t_stand, standing, cop_stand,
                                                           corners_m=corners), time_stamp=TIME_STAMP)
    trials["stand01"] = {"role": "static", "forces": "stand01_f_1.tsv"}
    # seed Table 4 frequencies; the thigh's 14 and 18 Hz ring longer so a 0.5 s window can part them
    tests = {"shank": ((14.0, 28.0, 50.0), (0.006, 0.003, 0.002), 0.12), "thigh": ((14.0, 18.0), (0.010, 0.006), 0.4)}
    for segment, (frequencies, amplitudes, damping_s) in tests.items():
        for k in (1, 2):
            trial = impact_test(frequencies_hz=frequencies, amplitudes_m=amplitudes, damping_s=damping_s, seed=10 * k)
            stem = f"{segment}{k:02d}"
            write_trc(folder / f"{stem}.trc", trial["time_s"], trial["labels"], trial["positions_m"])
            write_forces_mot(folder / f"{stem}_forces.mot", trial["force_time_s"], trial["force_n"], trial["cop_m"])
            trials[stem] = {"role": f"{segment}_test", "markers": f"{stem}.trc", "forces": f"{stem}_forces.mot",
                            "bone_markers": ["LMAL", "MMAL", "LKNE"],
                            "array_markers": [f"A{i + 1:02d}" for i in range(28)]}
    subject = {"subject": name, "description": "synthetic subject for the workflow test",
               "anthropometry": {"body_mass_kg": body_mass_kg, "height_m": 1.75, "sex": "male",
                                 "body_fat_fraction": 0.12,
                                 "segment_lengths_m": {"foot": 0.25, "shank": 0.42, "thigh": 0.43, "trunk": 0.60}},
               "drop_height_m": 0.43, "lab": {"point_units": "mm"},
               "landmarks": {"toe": "TOE", "heel": "HEEL", "ankle": "ANK", "knee": "KNEE", "hip": "HIP",
                             "shoulder": "SHO"},
               "trials": trials}
    (folder / "subject.yaml").write_text(yaml.safe_dump(subject, sort_keys=False))
    return landing


def edit_subject(folder, change):
    """Apply ``change(document)`` to ``folder/subject.yaml`` and write it back."""
    path = Path(folder) / "subject.yaml"
    document = yaml.safe_load(path.read_text())
    change(document)
    path.write_text(yaml.safe_dump(document, sort_keys=False))
    return path


def add_opensim_landing(folder, trial):
    """The synthetic landing again as OpenSim TRC + MOT files (a plate without
    corners), named ``<trial>.trc`` and ``<trial>_forces.mot``, and its trial entry."""
    truth = landing_trial()
    folder = Path(folder)
    write_trc(folder / f"{trial}.trc", truth["time_s"], truth["labels"], truth["positions_m"])
    write_forces_mot(folder / f"{trial}_forces.mot", truth["force_time_s"], truth["force_n"], truth["cop_m"])
    edit_subject(folder, lambda d: d["trials"].update(
        {trial: {"role": "landing", "markers": f"{trial}.trc", "forces": f"{trial}_forces.mot"}}))
    return truth
