"""What the report reads, loaded: one plain container per subject.

Every field that comes from a stage's output is ``None`` (or empty) when that
stage did not run for the subject; the sections say so in words. Loading is
the adapter's job (pipeline.adapters.report); the sections only read these.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
import pandas as pd

SEGMENTS = ("foot", "shank", "thigh", "trunk")
JOINTS = ("ankle", "knee", "hip")
VARIANTS = ("wobbling", "rigid", "rigid_legs")
SOFT_TISSUE_SEGMENTS = ("shank", "thigh")
# the seed's published figures (Pain & Challis 2006), for the columns beside ours
SEED = {
    "table2_touchdown_deg": {"foot": -92.0, "shank": -175.0, "thigh": 165.0, "trunk": -165.0},
    "table2_40ms_deg": {"foot": -88.0, "shank": -172.0, "thigh": 147.0, "trunk": -149.0},
    "table4": {"shank": ("1.8 ± 0.2", "14, 28, 50", "1.4", "12, 24, 39"),
               "thigh": ("3.2 ± 0.9", "14, 18", "2.8", "15, 20")},
    "table5": {"ankle": (-228.0, 11080.0, -370.0, 17140.0), "knee": (267.0, 7720.0, 500.0, 13280.0),
               "hip": (-240.0, 5100.0, -460.0, 7700.0)},
    "peak_grf_bw": {"subject": 16.4, "wobbling": 16.2, "rigid": 40.5, "rigid_legs": 31.4},
    "fit_metrics_percent": {"peak": 1.2, "0-15": 5.0, "0-40": 12.0},
}


@dataclass(frozen=True)
class Trial:
    """One trial's processed files (None where the stage did not run)."""

    name: str
    role: str
    markers_meta: dict | None = None        # trials/<t>/markers_raw.json
    forces_meta: dict | None = None         # trials/<t>/forces_raw.json
    events: dict | None = None              # trials/<t>/events.json
    quality: dict | None = None             # trials/<t>/markers_quality.json
    residuals: pd.DataFrame | None = None   # trials/<t>/markers_residuals.csv
    kinematics: dict | None = None          # trials/<t>/landing_kinematics.json
    angles: pd.DataFrame | None = None      # trials/<t>/angles.csv


@dataclass(frozen=True)
class Fit:
    """The fit stage's outputs (docs/data.md, "Fit outputs")."""

    parameters: object | None = None                  # fit/parameters.yaml as model.ModelParameters
    parameter_table: pd.DataFrame | None = None       # fit/parameters.csv
    summary: dict | None = None                       # fit/fit.json
    uncertainty: dict | None = None                   # fit/uncertainty.json
    table2: pd.DataFrame | None = None
    table4: pd.DataFrame | None = None
    table5: pd.DataFrame | None = None
    sensitivity: pd.DataFrame | None = None
    sensitivity_notes: dict | None = None             # fit/sensitivity.json
    model_spectra: dict = field(default_factory=dict)   # segment -> DataFrame (frequency_hz, amplitude_m)
    simulations: dict = field(default_factory=dict)     # (trial, variant) -> simulation table

    def body_weight_n(self) -> float | None:
        p = self.parameters
        return None if p is None else float(p.body_mass_kg * p.gravity_m_per_s2)


@dataclass(frozen=True)
class RunInfo:
    """How the report was made: stage options, software versions, code commit."""

    config: dict
    software: dict          # package -> version
    git_commit: str         # "<hash>", "<hash> with uncommitted changes" or "not a git checkout"
    option_sources: dict = field(default_factory=dict)   # section.key -> where its value came from


@dataclass(frozen=True)
class SubjectData:
    name: str
    document: dict                                   # raw/<s>/subject.yaml
    subject_file: str
    subject_sha256: str
    trials: dict = field(default_factory=dict)       # name -> Trial, in subject.yaml order
    body_mass: dict | None = None                    # body_mass.json
    landings: pd.DataFrame | None = None             # landings.csv
    landing_grf: pd.DataFrame | None = None          # landing_grf.csv
    inertia_table: pd.DataFrame | None = None        # inertia/table1.csv
    inertia_checks: dict | None = None               # inertia/checks.json
    softtissue: dict = field(default_factory=dict)   # segment -> softtissue/<segment>.json
    softtissue_spectra: dict = field(default_factory=dict)   # segment -> <segment>_spectrum.csv
    model_provenance: object | None = None           # model/provenance.json
    filmstrip: np.ndarray | None = None              # the simulate stage's filmstrip, RGB
    fit: Fit | None = None
    diagnosis: dict | None = None                    # diagnosis.json
    diagnosis_figure: np.ndarray | None = None       # diagnosis/before_after.png, RGB
    diagnosis_plates: dict | None = None             # diagnosis/plates.json (two feet, each against its plate)

    def trials_with_role(self, *roles) -> list:
        return [t for t in self.trials.values() if t.role in roles]

    def landing_trials(self) -> list:
        return self.trials_with_role("landing")

    def impact_tests(self) -> list:
        return self.trials_with_role("shank_test", "thigh_test")

    def body_weight_n(self) -> float | None:
        if not self.body_mass or self.body_mass.get("body_mass_kg") is None:
            return None
        return float(self.body_mass["body_mass_kg"]) * float(self.body_mass.get("gravity_m_per_s2", 9.81))


def finite(value) -> bool:
    try:
        return value is not None and math.isfinite(float(value))
    except (TypeError, ValueError):
        return False
