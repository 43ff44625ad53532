"""Sagittal kinematics: landmarks, the lab-to-model projection, segment angles.

Convention (docs/model-parameters.md, seed Table 2): a segment's axis runs from
its upper to its lower landmark (trunk shoulder->hip, thigh hip->knee, shank
knee->ankle, foot toe->heel); its angle is measured from the vertical,
clockwise positive with x forward and y up: theta = atan2(e_x, e_y).
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
import pandas as pd

from pipeline.errors import InputError
from pipeline.recording import Markers
from pipeline.signal import check_time

LANDMARKS = ("toe", "heel", "ankle", "knee", "hip", "shoulder")
SEGMENTS = {"foot": ("toe", "heel"), "shank": ("knee", "ankle"),
            "thigh": ("hip", "knee"), "trunk": ("shoulder", "hip")}   # (upper, lower)
JOINTS = {"ankle": ("shank", "foot"), "knee": ("thigh", "shank"),
          "hip": ("trunk", "thigh")}                                  # (proximal, distal)

# Whole-body COM estimate (an estimate: the landmarks are not de Leva's exact
# endpoints).  Per leg, de Leva (1996, J Biomech 29:1223, Table 4, males): mass
# fraction and COM position from the first landmark toward the second --
# thigh 0.1416 at 0.4095 hip->knee, shank 0.0433 at 0.4459 knee->ankle (lateral
# malleolus), foot 0.0137 at 0.4415 heel->toe (de Leva's toe tip; ours is the
# 2nd metatarsal head).  Head-arms-trunk takes the remaining mass with its COM at
# 0.626 of hip->shoulder (Winter 2009, 4th ed., Table 4.1, HAT greater
# trochanter -> glenohumeral joint).  Legs are lumped, so leg fractions double.
_LEG = {"thigh": (0.1416, "hip", "knee", 0.4095), "shank": (0.0433, "knee", "ankle", 0.4459),
        "foot": (0.0137, "heel", "toe", 0.4415)}
COM_MODEL = {name: (2 * m, a, b, f) for name, (m, a, b, f) in _LEG.items()}
COM_MODEL["hat"] = (1.0 - sum(m for m, *_ in COM_MODEL.values()), "hip", "shoulder", 0.626)


@dataclass(frozen=True)
class Landmarks:
    """Model landmark trajectories: name -> (n, 3) [m] in the lab frame."""

    time_s: np.ndarray
    positions_m: dict
    vertical_axis: int | None = None


def resolve_landmarks(markers: Markers, /, *, spec: dict) -> Landmarks:
    """Landmark trajectories from a spec {landmark: label or [labels]} (a list is
    the per-sample mean, NaN if any member is missing)."""
    positions = {}
    for landmark, labels in spec.items():
        labels = [labels] if isinstance(labels, str) else list(labels)
        missing = [label for label in labels if label not in markers.labels]
        if not labels or missing:
            raise InputError(None, f"markers.{landmark}", f"the label(s) {labels} in the "
                             "marker file", got=f"missing {missing}")
        positions[landmark] = np.mean([markers.position(label) for label in labels], axis=0)
    return Landmarks(markers.time_s.copy(), positions, markers.vertical_axis)


@dataclass(frozen=True)
class SagittalFrame:
    """projection (2, 3): rows are the lab unit vectors of model x (forward) and
    y (up); ``how`` says where each came from."""

    projection: np.ndarray
    how: dict = field(default_factory=dict)


def _direction(spec, /, *, name: str) -> np.ndarray:
    """A lab direction from an axis index, "x" / "+y" / "-z", or a 3-vector."""
    if isinstance(spec, (int, np.integer)) and 0 <= spec <= 2:
        return np.eye(3)[spec]
    if isinstance(spec, str):
        text = spec.strip().lower()
        sign = -1.0 if text.startswith("-") else 1.0
        if text.lstrip("+-") in ("x", "y", "z"):
            return sign * np.eye(3)["xyz".index(text.lstrip("+-"))]
    vector = np.asarray(spec, dtype=float) if not isinstance(spec, str) else np.zeros(0)
    if vector.shape != (3,) or not np.linalg.norm(vector) > 0:
        raise InputError(None, name, 'an axis 0-2, "x", "+y", "-z" or a 3-vector', got=spec)
    return vector / np.linalg.norm(vector)


def _need(landmarks: Landmarks, name: str, purpose: str) -> np.ndarray:
    if name not in landmarks.positions_m:
        raise InputError(None, f"landmarks.{name}", f"a {name} landmark ({purpose})")
    return landmarks.positions_m[name]


def sagittal_frame(landmarks: Landmarks, /, *, vertical_axis=None, forward=None) -> SagittalFrame:
    """The lab -> model (x forward, y up) projection.

    Up: ``vertical_axis`` if configured, else the format's, else the lab axis
    along which the shoulder is on average farthest above the heel (signed).
    Forward: ``forward`` if configured (its horizontal part), else the principal
    horizontal direction of the toe - heel vectors, signed so the foot points
    forward.
    """
    how = {}
    if vertical_axis is not None:
        up, how["vertical"] = _direction(vertical_axis, name="vertical_axis"), "configured"
    elif landmarks.vertical_axis is not None:
        up, how["vertical"] = np.eye(3)[landmarks.vertical_axis], "format"
    else:
        rise = np.nanmean(_need(landmarks, "shoulder", "to find up")
                          - _need(landmarks, "heel", "to find up"), axis=0)
        k = int(np.nanargmax(np.abs(rise)))
        up, how["vertical"] = np.sign(rise[k]) * np.eye(3)[k], "detected (shoulder above heel)"
    flatten = np.eye(3) - np.outer(up, up)
    if forward is not None:
        ahead, how["forward"] = _direction(forward, name="forward") @ flatten, "configured"
    else:
        foot = (_need(landmarks, "toe", "to find forward")
                - _need(landmarks, "heel", "to find forward")) @ flatten
        foot = foot[np.all(np.isfinite(foot), axis=1)]
        if len(foot) == 0:
            raise InputError(None, "landmarks.toe", "visible toe and heel to find forward")
        _, vectors = np.linalg.eigh(foot.T @ foot)
        ahead = vectors[:, -1] * np.sign(vectors[:, -1] @ foot.mean(axis=0) or 1.0)
        how["forward"] = "detected (heel to toe)"
    if not np.linalg.norm(ahead) > 1e-6:
        raise InputError(None, "forward", "a direction not parallel to vertical", got=forward)
    return SagittalFrame(np.vstack([ahead / np.linalg.norm(ahead), up]), how)


def project_landmarks(landmarks: Landmarks, /, *, frame: SagittalFrame) -> pd.DataFrame:
    """Sagittal landmarks: columns time_s, <landmark>_x_m, <landmark>_y_m [m]."""
    columns = {"time_s": np.asarray(landmarks.time_s, dtype=float)}
    for name, xyz in landmarks.positions_m.items():
        planar = np.asarray(xyz, dtype=float) @ frame.projection.T
        columns[f"{name}_x_m"], columns[f"{name}_y_m"] = planar[:, 0], planar[:, 1]
    return pd.DataFrame(columns)


def _point(landmarks_2d: pd.DataFrame, name: str, *, needed_for: str = "the landing kinematics") -> np.ndarray:
    if f"{name}_x_m" not in landmarks_2d or f"{name}_y_m" not in landmarks_2d:
        raise InputError(None, f"landmarks.{name}", f"a '{name}' landmark for {needed_for}: add "
                         f"'{name}: <marker label>' (or a list of labels to average) under landmarks "
                         "in subject.yaml", "none")
    return landmarks_2d[[f"{name}_x_m", f"{name}_y_m"]].to_numpy(dtype=float)


def wrap_angle(angle_rad, /):
    """Angles wrapped to (-pi, pi] [rad]."""
    return np.pi - np.mod(np.pi - np.asarray(angle_rad, dtype=float), 2 * np.pi)


def unwrap_finite(angle_rad: np.ndarray) -> np.ndarray:
    """Unwrap across NaN gaps too, starting on the (-pi, pi] branch."""
    out = np.full_like(angle_rad, np.nan)
    ok = np.isfinite(angle_rad)
    out[ok] = np.unwrap(angle_rad[ok])
    return out


def on_touchdown_branch(angle_rad, time_s, /, *, touchdown_s: float) -> np.ndarray:
    """The one angle convention of landings.csv, landing_kinematics.json and the
    landing figure: continuous in time (no 2 pi jumps), on the branch where the
    touchdown value lies in (-pi, pi]. A foot at 170 deg that rotates 21 deg
    during the landing reads 191 deg at +40 ms everywhere, never -169 deg in one
    place and 191 deg in another."""
    continuous = unwrap_finite(np.asarray(angle_rad, dtype=float))
    at = value_at(np.asarray(time_s, dtype=float), continuous, touchdown_s)
    return continuous - (at - float(wrap_angle(at))) if np.isfinite(at) else continuous


def segment_angles(landmarks_2d: pd.DataFrame, /, *, segments=tuple(SEGMENTS)) -> pd.DataFrame:
    """Segment angles <segment>_rad (from vertical, clockwise +, unwrapped in
    time) and joint angles <joint>_rad (distal - proximal, wrapped to (-pi, pi])
    for every joint whose two segments were requested."""
    out = {"time_s": landmarks_2d["time_s"].to_numpy(dtype=float)}
    for segment in segments:
        if segment not in SEGMENTS:
            raise InputError(None, "segments", f"names among {list(SEGMENTS)}", got=segment)
        upper, lower = SEGMENTS[segment]
        needed_for = f"the {segment} angle ({upper} to {lower})"
        axis = (_point(landmarks_2d, lower, needed_for=needed_for)
                - _point(landmarks_2d, upper, needed_for=needed_for))
        out[f"{segment}_rad"] = unwrap_finite(np.arctan2(axis[:, 0], axis[:, 1]))
    for joint, (proximal, distal) in JOINTS.items():
        if proximal in segments and distal in segments:
            out[f"{joint}_rad"] = wrap_angle(out[f"{distal}_rad"] - out[f"{proximal}_rad"])
    return pd.DataFrame(out)


def value_at(time_s: np.ndarray, values: np.ndarray, instant_s: float) -> float:
    """Linear interpolation between the two samples around ``instant_s``; NaN
    if either is missing."""
    i = int(np.searchsorted(time_s, instant_s, side="right")) - 1
    i = min(max(i, 0), len(time_s) - 2)
    w = (instant_s - time_s[i]) / (time_s[i + 1] - time_s[i])
    return float((1 - w) * values[i] + w * values[i + 1])


def angle_track(angles: pd.DataFrame, /, *, touchdown_s: float, span_s: float) -> tuple[np.ndarray, dict]:
    """The segment angles' trajectories after touchdown: the marker samples from touchdown to
    touchdown + ``span_s`` (or the record's end), as (time from touchdown [s], {segment: angle
    [rad]}) on the touchdown branch (:func:`on_touchdown_branch`), NaN where a landmark is
    missing. What the fit compares a landing's rotation with (pipeline/fit/residuals.py)."""
    time_s = check_time(angles["time_s"].to_numpy(dtype=float), field="angles.time_s")
    inside = (time_s >= touchdown_s) & (time_s <= touchdown_s + span_s + 1e-9)
    track = {segment: on_touchdown_branch(angles[f"{segment}_rad"].to_numpy(), time_s,
                                          touchdown_s=touchdown_s)[inside]
             for segment in SEGMENTS if f"{segment}_rad" in angles}
    return time_s[inside] - touchdown_s, track


def com_position(landmarks_2d: pd.DataFrame, /) -> np.ndarray:
    """Whole-body COM estimate (COM_MODEL) [m], (n, 2) x forward, y up; NaN
    where a landmark it needs is missing."""
    com = np.zeros((len(landmarks_2d), 2))
    for mass_fraction, first, second, along in COM_MODEL.values():
        if f"{first}_x_m" not in landmarks_2d or f"{second}_x_m" not in landmarks_2d:
            return np.full_like(com, np.nan)
        com += mass_fraction * ((1 - along) * _point(landmarks_2d, first) + along * _point(landmarks_2d, second))
    return com


COM_NOTE = ("estimate: de Leva (1996) leg fractions, Winter (2009) HAT, on the landmarks; "
            "arms and head lumped with the trunk")


@dataclass(frozen=True)
class LandingAngles:
    """Segment and joint angles [rad] at touchdown (wrapped to (-pi, pi]) and at
    touchdown + after_s (continuing from it, :func:`on_touchdown_branch`); times
    in the marker file's clock [s]."""

    touchdown_s: float
    after_s: float
    touchdown_rad: dict
    after_rad: dict


def landing_angles(angles: pd.DataFrame, /, *, touchdown_s: float, after_s: float = 0.040) -> LandingAngles:
    """Angles at the landing instants, interpolated linearly between samples
    (not the nearest sample).

    Convention (:func:`on_touchdown_branch`): the touchdown value is wrapped to
    (-pi, pi], the form of the seed's Table 2 (a near-vertical shank is -175
    deg, not 185 deg), and the +after value continues from it without a jump.
    Velocities at touchdown are not taken here: see pipeline.touchdown.
    """
    time_s = check_time(angles["time_s"].to_numpy(dtype=float), field="angles.time_s")
    # a record triggered by the plate starts at touchdown, up to one sample late: the
    # angle at touchdown is then extrapolated by less than one sample interval (1 %
    # slack for times rounded in the file)
    one_sample_s = 1.01 * float(np.median(np.diff(time_s)))
    if not (time_s[0] - one_sample_s <= touchdown_s and touchdown_s + after_s <= time_s[-1]):
        raise InputError(None, "touchdown_s", f"touchdown and +{after_s * 1e3:g} ms inside the "
                         f"marker record {time_s[0]:g}-{time_s[-1]:g} s", got=touchdown_s)
    names = [c for c in angles.columns if c.endswith("_rad")]
    branch = {c: on_touchdown_branch(angles[c].to_numpy(), time_s, touchdown_s=touchdown_s) for c in names}

    def at(instant_s):
        return {c[:-4]: value_at(time_s, branch[c], instant_s) for c in names}

    return LandingAngles(float(touchdown_s), float(after_s), at(touchdown_s), at(touchdown_s + after_s))
