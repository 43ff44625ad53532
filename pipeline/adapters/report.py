"""Report stage: ``python -m pipeline report`` and ``report-summary``.

Loads a subject's processed files (only those the rule declares as inputs, so a
stale file from an earlier run is never read) into pipeline.report.data
containers, lays out the pages with pipeline.report and writes the PDF
atomically through pipeline.adapters.files.
"""
from __future__ import annotations

import json
import os
import platform
from importlib import metadata
from pathlib import Path

from pipeline.adapters import files
from pipeline.adapters.subject import load_subject
from pipeline.report.data import VARIANTS, Fit, RunInfo, SubjectData, Trial

SOFTWARE = ("numpy", "scipy", "pandas", "matplotlib", "snakemake", "numba", "ezc3d")


def software_versions() -> dict:
    versions = {"python": platform.python_version()}
    for name in SOFTWARE:
        try:
            versions[name] = metadata.version(name)
        except metadata.PackageNotFoundError:
            versions[name] = "not installed"
    return versions


class _Folder:
    """A subject's processed folder, read only where the rule declared the file."""

    def __init__(self, folder, inputs):
        self.folder = Path(folder)
        self.declared = None if inputs is None else {os.path.normpath(p) for p in inputs}

    def path(self, relative) -> Path | None:
        path = self.folder / relative
        if self.declared is not None and os.path.normpath(path) not in self.declared:
            return None
        return path if path.is_file() else None

    def json(self, relative):
        path = self.path(relative)
        return None if path is None else files.read_json(path)

    def csv(self, relative):
        path = self.path(relative)
        return None if path is None else files.read_csv(path)

    def listed(self, under: str, suffix: str) -> list:
        """Declared (or present) files directly under ``under`` ending in ``suffix``, sorted;
        a declared folder (a rule's ``directory()`` output, e.g. fit/simulation) lists its files."""
        base = self.folder / under
        if self.declared is None or os.path.normpath(base) in self.declared:
            names = list(base.glob("*")) if base.is_dir() else []
        else:
            names = [Path(p) for p in self.declared if os.path.normpath(Path(p).parent) == os.path.normpath(base)]
        return sorted(p for p in names if p.name.endswith(suffix) and p.is_file())


def _trial(folder: _Folder, name: str, role: str) -> Trial:
    base = f"trials/{name}/"
    return Trial(name=name, role=role, markers_meta=folder.json(base + "markers_raw.json"),
                 forces_meta=folder.json(base + "forces_raw.json"), events=folder.json(base + "events.json"),
                 quality=folder.json(base + "markers_quality.json"),
                 residuals=folder.csv(base + "markers_residuals.csv"),
                 kinematics=folder.json(base + "landing_kinematics.json"), angles=folder.csv(base + "angles.csv"))


def _simulation_key(path: Path):
    stem = path.stem
    for variant in sorted(VARIANTS, key=len, reverse=True):
        if stem.endswith(f"_{variant}"):
            return stem[: -len(variant) - 1], variant
    return None


def _fit(folder: _Folder) -> Fit | None:
    summary = folder.json("fit/fit.json")
    parameters_path = folder.path("fit/parameters.yaml")
    if summary is None and parameters_path is None:
        return None
    from model.files import read_parameter_file

    simulations = {}
    for path in folder.listed("fit/simulation", ".csv"):
        key = _simulation_key(path)
        if key is not None:
            simulations[key] = files.read_csv(path)
    spectra = {}
    for segment in ("shank", "thigh"):
        table = folder.csv(f"fit/softtissue_{segment}_model_spectrum.csv")
        if table is not None:
            spectra[segment] = table
    return Fit(parameters=read_parameter_file(parameters_path) if parameters_path else None,
               parameter_table=folder.csv("fit/parameters.csv"), summary=summary,
               uncertainty=folder.json("fit/uncertainty.json"), table2=folder.csv("fit/table2.csv"),
               table4=folder.csv("fit/table4.csv"), table5=folder.csv("fit/table5.csv"),
               sensitivity=folder.csv("fit/sensitivity.csv"), sensitivity_notes=folder.json("fit/sensitivity.json"),
               model_spectra=spectra, simulations=simulations)


def _rgb(path):
    """A PNG as RGB (None when absent or unreadable)."""
    if path is None:
        return None
    import cv2

    image = cv2.imread(str(path), cv2.IMREAD_COLOR)
    return None if image is None else image[..., ::-1]


def _filmstrip(folder: _Folder):
    """The simulate stage's filmstrip PNG as RGB, if one was declared."""
    pngs = folder.listed("simulation", ".png")
    return _rgb(pngs[0]) if pngs else None


def load_subject_data(subject_yaml, processed_dir, inputs=None) -> SubjectData:
    """Everything the report shows of one subject; ``inputs``: the declared files (None: all present)."""
    document = load_subject(subject_yaml)
    folder = _Folder(processed_dir, inputs)
    trials = {name: _trial(folder, name, entry["role"]) for name, entry in document.get("trials", {}).items()}
    softtissue = {s: folder.json(f"softtissue/{s}.json") for s in ("shank", "thigh")}
    spectra = {s: folder.csv(f"softtissue/{s}_spectrum.csv") for s in ("shank", "thigh")}
    return SubjectData(
        name=document["subject"], document=document, subject_file=str(subject_yaml),
        subject_sha256=files.sha256_of(subject_yaml), trials=trials, body_mass=folder.json("body_mass.json"),
        landings=folder.csv("landings.csv"), landing_grf=folder.csv("landing_grf.csv"),
        inertia_table=folder.csv("inertia/table1.csv"), inertia_checks=folder.json("inertia/checks.json"),
        softtissue={k: v for k, v in softtissue.items() if v is not None},
        softtissue_spectra={k: v for k, v in spectra.items() if v is not None},
        model_provenance=folder.json("model/provenance.json"), filmstrip=_filmstrip(folder), fit=_fit(folder),
        diagnosis=folder.json("diagnosis.json"), diagnosis_figure=_rgb(folder.path("diagnosis/before_after.png")),
        diagnosis_plates=folder.json("diagnosis/plates.json"))


def _run_info(config_json, git_commit, config_sources_json=None) -> RunInfo:
    return RunInfo(config=json.loads(config_json or "{}"), software=software_versions(),
                   git_commit=git_commit or "not a git checkout",
                   option_sources=json.loads(config_sources_json or "{}"))


def subject_report(*, subject, processed_dir, inputs, config_json, git_commit, out, config_sources_json=None):
    from pipeline.report import subject_report as pages

    data = load_subject_data(subject, processed_dir, inputs)
    report = pages(data, _run_info(config_json, git_commit, config_sources_json))
    files.write_pdf(out, report, metadata={"Title": f"Validation report: {data.name}"}, outline=report.outline)


def summary_report(*, subjects, processed_dirs, inputs, config_json, git_commit, out, config_sources_json=None):
    from pipeline.errors import InputError
    from pipeline.report import summary_report as pages

    if len(subjects) != len(processed_dirs):
        raise InputError("python -m pipeline report-summary", "--processed-dirs", f"one folder per subject ({len(subjects)})", len(processed_dirs))
    data = [load_subject_data(s, d, inputs) for s, d in zip(subjects, processed_dirs)]
    report = pages(data, _run_info(config_json, git_commit, config_sources_json))
    files.write_pdf(out, report, metadata={"Title": "Validation summary across subjects"}, outline=report.outline)
