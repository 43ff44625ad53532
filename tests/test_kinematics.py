"""Sagittal kinematics on synthetic stick figures with known angles."""
import numpy as np
import pandas as pd
import pytest

from pipeline.errors import InputError
from pipeline.kinematics import (COM_MODEL, angle_track, landing_angles, project_landmarks,
                                 resolve_landmarks, sagittal_frame, segment_angles)
from pipeline.recording import Markers
from pipeline.touchdown import touchdown_velocities

RATE_HZ = 240.0
G = 9.81
LENGTHS_M = {"foot": 0.265, "shank": 0.410, "thigh": 0.425, "trunk": 0.55}
# Seed Table 2, degrees: impact and +40 ms.
IMPACT_DEG = {"foot": -92.0, "shank": -175.0, "thigh": 165.0, "trunk": -165.0}
AFTER_DEG = {"foot": -88.0, "shank": -172.0, "thigh": 147.0, "trunk": -149.0}
ANKLE_IN_HEEL_M = np.array([0.05, 0.08])     # ankle relative to heel, any fixed point


def e(theta_rad):
    """Axis unit vector of docs/model-parameters.md: (sin, cos), upper -> lower."""
    return np.stack([np.sin(theta_rad), np.cos(theta_rad)], axis=-1)


def stick_figure(angles_rad, heel_xy):
    """2-D landmarks from segment angles, built upward from the heel."""
    heel = heel_xy
    toe = heel - LENGTHS_M["foot"] * e(angles_rad["foot"])
    ankle = heel + ANKLE_IN_HEEL_M
    knee = ankle - LENGTHS_M["shank"] * e(angles_rad["shank"])
    hip = knee - LENGTHS_M["thigh"] * e(angles_rad["thigh"])
    shoulder = hip - LENGTHS_M["trunk"] * e(angles_rad["trunk"])
    return dict(toe=toe, heel=heel, ankle=ankle, knee=knee, hip=hip, shoulder=shoulder)


def landing_motion(touchdown_s=0.3 + 0.4 / RATE_HZ, seconds=0.6, speed=(0.3, -2.9)):
    """Angles linear in time between the Table 2 values; the whole figure
    falls freely with ``speed`` [m/s] at touchdown."""
    t = np.arange(0, seconds, 1 / RATE_HZ)
    s = (t - touchdown_s) / 0.040
    angles = {k: np.radians(IMPACT_DEG[k] + (AFTER_DEG[k] - IMPACT_DEG[k]) * s) for k in IMPACT_DEG}
    tau = t - touchdown_s
    heel = np.column_stack([1.0 + speed[0] * tau, 0.02 + speed[1] * tau - 0.5 * G * tau ** 2])
    return t, touchdown_s, stick_figure(angles, heel)


def to_lab(points_2d, forward_lab, up_lab, lateral_lab, lateral_m=0.0):
    x, y = points_2d[:, 0:1], points_2d[:, 1:2]
    return x * forward_lab + y * up_lab + lateral_m * lateral_lab


LABS = {  # name: (forward, up, lateral, vertical_axis from the format)
    "z_up_along_minus_x": (np.array([-1.0, 0, 0]), np.array([0, 0, 1.0]),
                           np.array([0, 1.0, 0]), None),
    "y_up_along_plus_z": (np.array([0, 0, 1.0]), np.array([0, 1.0, 0]),
                          np.array([1.0, 0, 0]), 1),
    "y_down_detected": (np.array([1.0, 0, 0]), np.array([0, -1.0, 0]),
                        np.array([0, 0, 1.0]), None),
    "z_up_diagonal": (np.array([0.6, 0.8, 0]), np.array([0, 0, 1.0]),
                      np.array([-0.8, 0.6, 0]), 2),
}


def markers_in_lab(figure, lab, t):
    """Left and right markers (0.1 m either side) for every landmark."""
    forward, up, lateral, vertical_axis = LABS[lab]
    labels, columns = [], []
    for name, xy in figure.items():
        for side, offset in (("R", 0.1), ("L", -0.1)):
            labels.append(f"{side}_{name}")
            columns.append(to_lab(xy, forward, up, lateral, offset))
    return Markers(t, np.stack(columns, axis=1), tuple(labels), vertical_axis)


SPEC = {name: [f"R_{name}", f"L_{name}"] for name in ("toe", "heel", "ankle", "knee", "hip",
                                                       "shoulder")}


def sagittal_angles(markers, **frame_options):
    landmarks = resolve_landmarks(markers, spec=SPEC)
    frame = sagittal_frame(landmarks, **frame_options)
    planar = project_landmarks(landmarks, frame=frame)
    return segment_angles(planar), planar, frame


def test_table2_stick_figure_gives_table2_angles():
    angles = {k: np.radians([v]) for k, v in IMPACT_DEG.items()}
    figure = stick_figure(angles, np.array([[0.0, 0.0]]))
    planar = {"time_s": [0.0]}
    for name, xy in figure.items():
        planar[f"{name}_x_m"], planar[f"{name}_y_m"] = xy[:, 0], xy[:, 1]
    result = segment_angles(pd.DataFrame(planar)).iloc[0]
    for segment, degrees in IMPACT_DEG.items():
        assert np.degrees(result[f"{segment}_rad"]) == pytest.approx(degrees, abs=1e-9)
    assert np.degrees(result.ankle_rad) == pytest.approx(-92 + 175)        # foot - shank
    assert np.degrees(result.knee_rad) == pytest.approx(-175 - 165 + 360)  # wrapped: 20
    assert np.degrees(result.hip_rad) == pytest.approx(165 + 165 - 360)    # wrapped: -30


def test_flat_foot_and_clockwise_sign():
    # Flat foot, heel behind the toe: -90 deg (docs/model-parameters.md).
    # A shank rotating clockwise through the downward vertical: angle increases
    # smoothly through 180 deg (unwrapped, no jump to -180).
    delta = np.radians(np.linspace(-5, 5, 11))
    knee = np.zeros((11, 2))
    clockwise = np.column_stack([-np.sin(delta), -np.cos(delta)])   # (0,-1) turned clockwise
    frame = pd.DataFrame({"time_s": np.arange(11) / RATE_HZ,
                          "toe_x_m": 0.2, "toe_y_m": 0.0, "heel_x_m": 0.0, "heel_y_m": 0.0,
                          "knee_x_m": knee[:, 0], "knee_y_m": knee[:, 1],
                          "ankle_x_m": clockwise[:, 0], "ankle_y_m": clockwise[:, 1]})
    result = segment_angles(frame, segments=("foot", "shank"))
    np.testing.assert_allclose(np.degrees(result.foot_rad), -90.0)
    np.testing.assert_allclose(np.degrees(result.shank_rad) % 360, 180 + np.degrees(delta))
    assert np.all(np.diff(result.shank_rad) > 0)


@pytest.mark.parametrize("lab", sorted(LABS))
def test_rotated_labs_give_the_same_angles(lab):
    t, _, figure = landing_motion()
    truth = {k: np.radians(IMPACT_DEG[k] + (AFTER_DEG[k] - IMPACT_DEG[k])
                           * (t - landing_motion()[1]) / 0.040) for k in IMPACT_DEG}
    angles, _, frame = sagittal_angles(markers_in_lab(figure, lab, t))
    np.testing.assert_allclose(frame.projection[0], LABS[lab][0], atol=1e-9)
    np.testing.assert_allclose(frame.projection[1], LABS[lab][1], atol=1e-9)
    for segment, expected in truth.items():
        got = angles[f"{segment}_rad"].to_numpy()
        np.testing.assert_allclose(got - 2 * np.pi * np.round((got - expected) / (2 * np.pi)),
                                   expected, atol=1e-9)
        assert np.all(np.abs(np.diff(got)) < 0.1)                  # continuous in time


def test_configured_frame_overrides_detection():
    t, _, figure = landing_motion()
    markers = markers_in_lab(figure, "z_up_along_minus_x", t)
    _, _, frame = sagittal_angles(markers, vertical_axis="z", forward="-x")
    assert frame.how == {"vertical": "configured", "forward": "configured"}
    angles_flipped, _, _ = sagittal_angles(markers, vertical_axis="z", forward="+x")
    angles_right, _, _ = sagittal_angles(markers)
    # Looking from the other side mirrors the sagittal plane: angles change sign.
    np.testing.assert_allclose(np.sin(angles_flipped.thigh_rad), -np.sin(angles_right.thigh_rad),
                               atol=1e-9)


def test_landing_values_interpolated_and_fall_velocity_recovered():
    t, touchdown_s, figure = landing_motion()
    angles, planar, _ = sagittal_angles(markers_in_lab(figure, "y_up_along_plus_z", t))
    result = landing_angles(angles, touchdown_s=touchdown_s)
    for segment in IMPACT_DEG:
        # Table 2 values, wrapped to (-180, 180] as the seed reports them.
        assert np.degrees(result.touchdown_rad[segment]) == pytest.approx(IMPACT_DEG[segment], abs=1e-6)
        assert np.degrees(result.after_rad[segment]) == pytest.approx(AFTER_DEG[segment], abs=1e-6)
    assert np.degrees(result.after_rad["knee"]) == pytest.approx(-172 - 147 + 360, abs=1e-6)
    # noise-free flight: angles change linearly, so the angular velocity is the Table-2 change over 40 ms
    rates = touchdown_velocities(planar, touchdown_s=touchdown_s)
    for segment in IMPACT_DEG:
        rate_deg_per_s = (AFTER_DEG[segment] - IMPACT_DEG[segment]) / 0.040
        assert np.degrees(rates.angles[segment].rate) == pytest.approx(rate_deg_per_s, abs=1e-6)
    # The heel translates only, so its velocity is the fall velocity.
    assert [fit.rate for fit in rates.landmarks["heel"]] == pytest.approx([0.3, -2.9], abs=1e-6)


def test_angle_track_is_the_landing_on_the_touchdown_branch():
    """The trajectories start at touchdown (the first sample at or after it), end at the span, and
    continue the touchdown value without a 360 deg jump (the shank near -180 deg)."""
    t, touchdown_s, figure = landing_motion()
    angles, _, _ = sagittal_angles(markers_in_lab(figure, "y_up_along_plus_z", t))
    times, track = angle_track(angles, touchdown_s=touchdown_s, span_s=0.040)
    assert sorted(track) == ["foot", "shank", "thigh", "trunk"]
    assert times[0] >= 0.0 and times[0] < 1.0 / RATE_HZ and times[-1] <= 0.040 + 1e-9
    at = landing_angles(angles, touchdown_s=touchdown_s)
    for segment, values in track.items():
        assert np.all(np.abs(np.diff(np.degrees(values))) < 10.0), segment
        # linear in time here, so the sample nearest +40 ms is within one sample's rotation of it
        step = abs(AFTER_DEG[segment] - IMPACT_DEG[segment]) / 0.040 / RATE_HZ
        assert np.degrees(values[-1] - at.after_rad[segment]) == pytest.approx(0.0, abs=step + 1e-6)


def test_com_of_a_rigidly_falling_body_falls_at_2_9_m_per_s():
    t = np.arange(0, 0.5, 1 / RATE_HZ)
    touchdown_s = 0.25 + 0.3 / RATE_HZ
    tau = t - touchdown_s
    drop = np.column_stack([0.0 * tau, -2.9 * tau - 0.5 * G * tau ** 2])
    angles0 = {k: np.radians([v]) for k, v in IMPACT_DEG.items()}
    figure = {k: xy + drop for k, xy in stick_figure(angles0, np.array([[0.0, 0.0]])).items()}
    _, planar, _ = sagittal_angles(markers_in_lab(figure, "z_up_along_minus_x", t))
    com = touchdown_velocities(planar, touchdown_s=touchdown_s).com
    assert [fit.rate for fit in com] == pytest.approx([0.0, -2.9], abs=1e-6)
    assert sum(m for m, *_ in COM_MODEL.values()) == pytest.approx(1.0)


def test_missing_label_and_out_of_range_touchdown_are_input_errors():
    t, touchdown_s, figure = landing_motion()
    markers = markers_in_lab(figure, "z_up_along_minus_x", t)
    with pytest.raises(InputError, match=r"markers\.knee: expected the label"):
        resolve_landmarks(markers, spec={**SPEC, "knee": ["R_knee", "R_KNE"]})
    angles, planar, _ = sagittal_angles(markers)
    with pytest.raises(InputError, match="touchdown_s"):
        landing_angles(angles, touchdown_s=t[-1])
    with pytest.raises(InputError, match="landmarks.toe"):
        segment_angles(planar.drop(columns=["toe_x_m"]))


def test_bad_frame_options_are_input_errors():
    t, _, figure = landing_motion()
    landmarks = resolve_landmarks(markers_in_lab(figure, "z_up_along_minus_x", t), spec=SPEC)
    with pytest.raises(InputError, match="forward"):
        sagittal_frame(landmarks, forward="sideways")
    with pytest.raises(InputError, match="not parallel to vertical"):
        sagittal_frame(landmarks, vertical_axis="z", forward="-z")


def _figure_3d(scale=1.0, n=20):
    """The Table 2 impact posture as (n, 3) lab trajectories (x forward, y up, z lateral)."""
    planar = stick_figure({k: np.radians(v) for k, v in IMPACT_DEG.items()}, np.zeros(2))
    return {name: np.tile([*(scale * xy), 0.0], (n, 1)) for name, xy in planar.items()}


def test_marker_scale_check_returns_the_built_lengths_and_names_a_unit_mix_up():
    from pipeline.plausibility import check_marker_scale

    lengths = check_marker_scale(_figure_3d())
    assert lengths == pytest.approx(LENGTHS_M)
    with pytest.raises(InputError, match=r"foot length.*mm and m confused"):
        check_marker_scale(_figure_3d(scale=1e-3))


def test_marker_scale_check_compares_joint_lengths_with_the_declared_ones():
    from pipeline.plausibility import check_marker_scale

    declared = dict(LENGTHS_M, foot=0.10, trunk=0.90)   # foot, trunk: defined differently by labs
    assert check_marker_scale(_figure_3d(), declared_lengths_m=declared) == pytest.approx(LENGTHS_M)
    with pytest.raises(InputError, match=r"thigh length.*within 25%"):
        check_marker_scale(_figure_3d(), declared_lengths_m=dict(LENGTHS_M, thigh=0.60))
