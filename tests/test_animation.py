"""The stick-figure renderer: pixels where the pose says, arrows that scale, files
that read back."""
from __future__ import annotations

import math

import cv2
import numpy as np
import pandas as pd
import pytest

from pipeline.animation import filmstrip, render_frame, render_frames
from pipeline.adapters.animation import write_mp4, write_png
from pipeline.errors import InputError

SCALE, SIZE, ORIGIN = 200.0, (400, 480), (100.0, 440.0)   # px/m, (w, h) px, px of the lab origin
BW = 85.0 * 9.81
LENGTHS = {"trunk_soft": 0.863}           # the riders to draw
LANDMARKS = {"heel": (0.0, 0.0), "toe": (0.26, 0.01), "ankle": (0.05, 0.08), "knee": (0.05, 0.50),
          "hip": (0.05, 0.92), "shoulder": (0.05, 1.78)}
TRUNK_SOFT_ANGLE = math.pi - 0.3      # the bone is vertical (θ = π); the soft tissue tilted


def pose(**overrides) -> pd.Series:
    row = {"time_from_touchdown_s": 0.0125, "grf_x_n": 0.0, "grf_y_n": 2 * BW, "cop_x_m": 0.0}
    for name, (x, y) in LANDMARKS.items():
        row[f"{name}_x_m"], row[f"{name}_y_m"] = x, y
    row.update(com_trunk_soft_x_m=0.05, com_trunk_soft_y_m=1.35, angle_trunk_soft_rad=TRUNK_SOFT_ANGLE)
    row.update(overrides)
    return pd.Series(row)


def draw(row, **options):
    kwargs = dict(scale_px_per_m=SCALE, size_px=SIZE, lengths_m=LENGTHS, body_weight_n=BW,
                  origin_px=ORIGIN, arrow_px_per_bw=20.0, show_labels=False)
    return render_frame(row, **{**kwargs, **options})


def to_pixel(x_m, y_m):
    return ORIGIN[0] + x_m * SCALE, ORIGIN[1] - y_m * SCALE


def white_mask(image):
    return np.all(image >= 230, axis=2)


def distance_to_segment(points, a, b):
    a, b = np.asarray(a), np.asarray(b)
    t = np.clip(((points - a) @ (b - a)) / ((b - a) @ (b - a)), 0.0, 1.0)
    return np.linalg.norm(points - (a + t[:, None] * (b - a)), axis=1)


def test_bone_pixels_lie_on_the_segments_and_only_there():
    image = draw(pose(grf_y_n=0.0))
    assert image.shape == (SIZE[1], SIZE[0], 3) and image.dtype == np.uint8
    segments = [("toe", "heel"), ("heel", "ankle"), ("ankle", "toe"), ("ankle", "knee"),
                ("knee", "hip"), ("hip", "shoulder")]
    for a, b in segments:   # the middle of every bone line is bright
        u, v = to_pixel(*(np.add(LANDMARKS[a], LANDMARKS[b]) / 2))
        assert white_mask(image)[int(round(v)), int(round(u))], (a, b)
    rows, cols = np.nonzero(white_mask(image))
    points = np.stack([cols, rows], axis=1).astype(float)
    nearest = np.min([distance_to_segment(points, to_pixel(*LANDMARKS[a]), to_pixel(*LANDMARKS[b]))
                      for a, b in segments], axis=0)
    assert points.shape[0] > 500 and nearest.max() <= 4.0   # 5 px thick lines, nothing bright elsewhere


def test_soft_tissue_ellipse_is_rotated_clockwise_by_its_angle():
    image = draw(pose(grf_y_n=0.0))
    soft = (image[..., 0] > 150) & (image[..., 2] < 120)    # the soft-tissue blue, not bone white
    centre = np.array([0.05, 1.35])

    def near(point_m):
        u, v = to_pixel(*point_m)
        return soft[int(v) - 2:int(v) + 3, int(u) - 2:int(u) + 3].any()

    half = LENGTHS["trunk_soft"] / 2
    for theta in (TRUNK_SOFT_ANGLE,):       # ends of the major axis along e(θ) = (sin θ, cos θ)
        e = np.array([math.sin(theta), math.cos(theta)])
        assert near(centre + half * e) and near(centre - half * e)
    mirrored = math.pi + 0.3                # the counter-clockwise tilt must not be drawn
    e = np.array([math.sin(mirrored), math.cos(mirrored)])
    assert not near(centre + half * e) and not near(centre - half * e)


def red_points(image):
    rows, cols = np.nonzero((image[..., 2] > 200) & (image[..., 1] < 120) & (image[..., 0] < 120))
    return np.stack([cols, rows], axis=1).astype(float)


def arrow_tip(image, start_px):
    """The red pixel farthest from the arrow's start [px]."""
    points = red_points(image)
    return points[np.argmax(np.linalg.norm(points - start_px, axis=1))]


def test_vertical_arrow_length_is_proportional_to_the_force():
    start = np.array(to_pixel(0.0, 0.0))
    lengths = {bw: start[1] - arrow_tip(draw(pose(grf_y_n=bw * BW)), start)[1] for bw in (1.5, 3.0, 6.0)}
    for bw, length in lengths.items():      # 20 px per BW, plus at most the line's half thickness
        assert 20.0 * bw - 1 <= length <= 20.0 * bw + 3
    assert lengths[6.0] - lengths[3.0] == pytest.approx(2 * (lengths[3.0] - lengths[1.5]), abs=2)


def test_arrow_points_along_the_force_from_the_centre_of_pressure():
    cop_x_m = 0.3
    start = np.array(to_pixel(cop_x_m, 0.0))
    image = draw(pose(grf_x_n=3 * BW, grf_y_n=4 * BW, cop_x_m=cop_x_m))
    expected_tip = start + 20.0 * np.array([3.0, -4.0])      # image rows grow downwards
    assert np.linalg.norm(arrow_tip(image, start) - expected_tip) <= 3.0
    assert np.min(np.linalg.norm(red_points(image) - start, axis=1)) <= 1.5   # the tail sits on the COP


def test_no_arrow_without_contact():
    image = draw(pose(grf_y_n=0.0, cop_x_m=float("nan")))
    assert not ((image[..., 2] > 200) & (image[..., 1] < 120)).any()


def test_labels_are_drawn_only_when_asked():
    plain, labelled = draw(pose()), draw(pose(), show_labels=True)
    assert (plain[:30, :120] == 0).all() and (labelled[:30, :120] > 0).any()   # time label, top left


def test_same_input_gives_identical_png_bytes(tmp_path):
    write_png(draw(pose(), show_labels=True), tmp_path / "a.png")
    write_png(draw(pose(), show_labels=True), tmp_path / "b.png")
    assert (tmp_path / "a.png").read_bytes() == (tmp_path / "b.png").read_bytes()
    np.testing.assert_array_equal(cv2.imread(str(tmp_path / "a.png")), draw(pose(), show_labels=True))
    assert sorted(p.name for p in tmp_path.iterdir()) == ["a.png", "b.png"]   # no temporary left
    (tmp_path / "plain").write_bytes(b"")     # outputs get the permissions of any new file
    assert (tmp_path / "a.png").stat().st_mode == (tmp_path / "plain").stat().st_mode


def table(n_rows=101):
    rows = [pose(time_from_touchdown_s=t, grf_y_n=BW * 10 * math.sin(math.pi * t / 0.1)) for t in np.linspace(0, 0.1, n_rows)]
    return pd.DataFrame(rows)


def test_render_frames_samples_the_table_every_interval():
    frames = render_frames(table(), every_s=0.02, scale_px_per_m=SCALE, size_px=SIZE, lengths_m=LENGTHS,
                           body_weight_n=BW, origin_px=ORIGIN)
    assert len(frames) == 6                             # 0, 20, ..., 100 ms
    assert not np.array_equal(frames[1], frames[2])     # the arrow changed


def test_filmstrip_tiles_row_by_row():
    frames = [np.full((30, 40, 3), 10 * (k + 1), np.uint8) for k in range(5)]
    strip = filmstrip(frames, columns=3)
    assert strip.shape == (60, 120, 3)
    assert strip[0, 0, 0] == 10 and strip[0, 119, 0] == 30 and strip[59, 0, 0] == 40
    assert strip[59, 79, 0] == 50 and (strip[30:, 80:] == 0).all()


def test_mp4_reads_back_with_the_right_frame_count_and_size(tmp_path):
    frames = [draw(pose(grf_y_n=k * BW)) for k in range(7)]
    path = tmp_path / "landing.mp4"
    write_mp4(frames, path, fps=25.0)
    capture = cv2.VideoCapture(str(path))
    read = []
    while True:
        ok, frame = capture.read()
        if not ok:
            break
        read.append(frame)
    capture.release()
    assert len(read) == 7 and read[0].shape == frames[0].shape
    assert [p.name for p in tmp_path.iterdir()] == ["landing.mp4"]
    # lossy, but visually lossless (CRF 18): mean error of a few grey levels of 255, the
    # figure's sharp one-pixel edges carrying most of it (4:2:0 halves the colour resolution)
    assert np.mean([np.abs(a.astype(int) - b).mean() for a, b in zip(read, frames)]) < 4.0


def test_mp4_is_h264_that_browsers_play_and_the_same_frames_give_the_same_bytes(tmp_path):
    import imageio_ffmpeg

    frames = [np.full((31, 41, 3), 30 * k, np.uint8) for k in range(5)]       # odd sides: padded to even
    for name in ("a.mp4", "b.mp4"):
        write_mp4(frames, tmp_path / name, fps=25.0)
    assert (tmp_path / "a.mp4").read_bytes() == (tmp_path / "b.mp4").read_bytes()
    reader = imageio_ffmpeg.read_frames(str(tmp_path / "a.mp4"))
    meta = next(reader)
    assert meta["codec"] == "h264" and meta["pix_fmt"].startswith("yuv420p") and meta["size"] == (42, 32)
    assert meta["fps"] == 25.0 and len(list(reader)) == 5


def test_bad_inputs_name_the_field():
    with pytest.raises(InputError, match="knee_x_m"):
        draw(pose().drop("knee_x_m"))
    with pytest.raises(InputError, match="scale_px_per_m"):
        draw(pose(), scale_px_per_m=0.0)
    with pytest.raises(InputError, match="com_shank_soft_x_m"):
        draw(pose(), lengths_m={"shank_soft": 0.41})          # a rider the table does not have
    with pytest.raises(InputError, match="hip_x_m/_y_m"):
        draw(pose(hip_y_m=float("nan")))
    with pytest.raises(InputError, match="frames"):
        filmstrip([np.zeros((3, 4, 3), np.uint8), np.zeros((3, 5, 3), np.uint8)], columns=2)
    with pytest.raises(InputError, match="every_s"):
        render_frames(table(), every_s=0.0, scale_px_per_m=SCALE, size_px=SIZE, lengths_m=LENGTHS,
                      body_weight_n=BW)
    with pytest.raises(InputError, match="frames"):
        write_mp4([], "unused.mp4", fps=25.0)
