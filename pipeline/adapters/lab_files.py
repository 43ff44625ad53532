"""Write Recordings in lab formats (C3D, Qualisys TSV), atomically.

The encoders are pure (pipeline/writers/c3d.py, qualisys.py); this adapter only
puts their output on disk through :mod:`pipeline.adapters.files`, so a failure
leaves no half-written recording and the same Recording gives the same bytes.
"""
from __future__ import annotations

from pathlib import Path

from pipeline.adapters import files
from pipeline.errors import InputError
from pipeline.recording import Recording
from pipeline.writers import c3d as c3d_layout
from pipeline.writers import qualisys as qtm


def write_c3d(path, recording: Recording, /, *, plates=(), plate_type=2, point_residual_mm=0.5,
              software="pipeline.writers") -> Path:
    """``recording`` as a C3D file (see pipeline/writers/c3d.py for the layout).

    plates: one :class:`pipeline.writers.c3d.PlateCalibration` per force plate
    of the recording; plate_type 2 (N, N mm channels) or 4 (volts +
    CAL_MATRIX); software: the program named in MANUFACTURER:SOFTWARE.
    """
    path = Path(path)
    if path.suffix.lower() != ".c3d":
        raise InputError(path, "path", "a file name ending .c3d", path.name)
    content = c3d_layout.c3d_object(recording, plates=plates, plate_type=plate_type,
                                    point_residual_mm=point_residual_mm, software=software)
    with files.atomic_path(path, suffix=".tmp.c3d") as tmp:
        content.write(str(tmp))
    return path


def write_qtm_trial(path, recording: Recording, /, *, time_stamp: str, force_frame="lab",
                    plates=()) -> tuple:
    """A QTM trial: ``<trial>.tsv`` (markers, if any) and ``<trial>_f_<n>.tsv``
    per plate, as QTM exports them. time_stamp: the recording date to print
    ("YYYY-MM-DD, HH:MM:SS"), from the spec. plates: optional PlateSpecs whose
    manufacturer and model go in the force header. Returns the paths written.
    """
    path = Path(path)
    if path.suffix.lower() != ".tsv":
        raise InputError(path, "path", "a file name ending .tsv", path.name)
    outputs = []            # every file encoded before any is written: a bad option writes nothing
    if recording.markers is not None:
        outputs.append((path, qtm.marker_export(recording.markers, time_stamp=time_stamp)))
    forces = recording.forces
    for k, plate in enumerate(() if forces is None else forces.plates, start=1):
        spec = plates[k - 1] if k <= len(plates) else None
        data = qtm.force_export(forces.time_s, plate, time_stamp=time_stamp, frame=force_frame,
                                manufacturer=spec.manufacturer if spec else "",
                                model=spec.model if spec else "")
        outputs.append((path.with_name(f"{path.stem}_f_{k}.tsv"), data))
    for target, data in outputs:
        files.write_bytes(target, data)
    return tuple(target for target, _ in outputs)


def write_subject(folder, subject, /, *, answer_path=None, header: str = "") -> tuple:
    """A :class:`pipeline.synthetic.subject.SyntheticSubject` on disk: its
    recordings and subject.yaml in ``folder``, its answer key at
    ``answer_path`` (outside ``folder``: the truth never goes under raw/).
    Returns the paths written, answer key last."""
    folder = Path(folder)
    if answer_path is not None and Path(answer_path).resolve().is_relative_to(folder.resolve()):
        raise InputError(answer_path, "answer", f"a path outside {folder} (the pipeline must not find the truth)",
                         str(answer_path))
    written = []
    for item in subject.recordings:
        target = folder / item.name
        if item.format == "c3d":
            written.append(write_c3d(target, item.recording, **item.options))
        else:
            written.extend(write_qtm_trial(target, item.recording, **item.options))
    files.write_yaml(folder / "subject.yaml", subject.subject_yaml, header=header)
    written.append(folder / "subject.yaml")
    if answer_path is not None:
        files.write_yaml(answer_path, subject.answer_key,
                         header="# Answer key of a synthetic subject: its truth. Only tests and benchmarks read it.\n")
        written.append(Path(answer_path))
    return tuple(written)
