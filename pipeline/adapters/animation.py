"""Animation files: ``python -m pipeline animate`` and the PNG/MP4 writers.

A simulation CSV (``python -m model simulate``) and its parameter file in; an
MP4 of the stick figure and a filmstrip PNG out (:mod:`pipeline.animation`
draws). Both writers go through a temporary file in the target directory and
rename it, so a crash never leaves a half-written output.
"""
from __future__ import annotations

import os
import uuid
from pathlib import Path

import cv2
import numpy as np

from pipeline.errors import InputError


def _temporary_sibling(path: Path, suffix: str) -> Path:
    """A unique name next to ``path``, left for the writer (OpenCV, ffmpeg) to create (so the file gets
    the usual umask permissions, unlike mkstemp's 0600). The suffix tells the writer
    the format."""
    return path.with_name(f".{path.name}.{os.getpid()}.{uuid.uuid4().hex[:12]}.tmp{suffix}")


def write_png(image, path, /) -> None:
    """Writes a uint8 image (H, W) or (H, W, 3) BGR as PNG."""
    image = np.asarray(image)
    if image.dtype != np.uint8 or image.ndim not in (2, 3):
        raise InputError(path, "image", "a uint8 array of shape (H, W) or (H, W, 3)",
                         got=f"{image.dtype} {image.shape}")
    path = Path(path)
    temporary = _temporary_sibling(path, ".png")
    try:
        if not cv2.imwrite(str(temporary), image):
            raise OSError(f"{path}: OpenCV could not write the PNG")
        os.replace(temporary, path)
    finally:
        temporary.unlink(missing_ok=True)


# H.264 in yuv420p, the MP4 that browsers and slide software play; libx264 single-threaded
# and the container without metadata or encoder stamps, so the same frames give the same bytes
H264_OUTPUT = ["-threads", "1", "-fflags", "+bitexact", "-flags:v", "+bitexact", "-map_metadata", "-1",
               "-movflags", "+faststart"]


def write_mp4(frames, path, /, *, fps: float) -> None:
    """Writes equally sized BGR uint8 frames as an H.264 MP4 (yuv420p, through the ffmpeg
    that imageio-ffmpeg ships) at ``fps`` [1/s]. H.264 in 4:2:0 needs even sides: an odd
    width or height is padded by one black pixel column or row."""
    import imageio_ffmpeg

    frames = list(frames)
    if not frames:
        raise InputError(path, "frames", "at least one frame")
    shape = frames[0].shape
    if len(shape) != 3 or shape[2] != 3 or any(f.shape != shape or f.dtype != np.uint8 for f in frames):
        raise InputError(path, "frames", "uint8 BGR frames all of one shape (H, W, 3)",
                         got=sorted({(f.shape, str(f.dtype)) for f in frames}))
    if not (np.isfinite(fps) and fps > 0):
        raise InputError(path, "fps", "a positive frame rate [1/s]", got=fps)
    path = Path(path)
    temporary = _temporary_sibling(path, ".mp4")
    height, width = shape[0] + shape[0] % 2, shape[1] + shape[1] % 2
    writer = imageio_ffmpeg.write_frames(str(temporary), (width, height), fps=float(fps), codec="libx264",
                                         pix_fmt_in="bgr24", pix_fmt_out="yuv420p", quality=None,
                                         macro_block_size=1, ffmpeg_log_level="error",
                                         output_params=["-crf", "18", *H264_OUTPUT])
    try:
        writer.send(None)                                     # starts ffmpeg
        for frame in frames:
            padded = np.zeros((height, width, 3), np.uint8)
            padded[:shape[0], :shape[1]] = frame
            writer.send(padded.tobytes())
        writer.close()                                        # waits for ffmpeg to finish the file
        os.replace(temporary, path)
    except (OSError, RuntimeError) as error:
        raise OSError(f"{path}: ffmpeg could not write the H.264 MP4: {error}") from error
    finally:
        writer.close()
        temporary.unlink(missing_ok=True)


def animate(*, simulation, params, mp4, filmstrip, every_ms, fps, columns):
    import pandas as pd

    from model.files import read_parameter_file
    from pipeline import animation

    parameters = read_parameter_file(params)
    table = pd.read_csv(simulation)
    try:
        options = animation.view_options(table, parameters, size_px=(480, 640))
        every_frame = animation.render_frames(table, every_s=1.0 / fps, **options)
        strip = animation.filmstrip(animation.render_frames(table, every_s=every_ms / 1e3, **options),
                                    columns=columns)
    except InputError as error:
        raise error.with_file(simulation) from None
    write_mp4(every_frame, mp4, fps=fps / 10.0)   # ten times slower than real time
    write_png(strip, filmstrip)
