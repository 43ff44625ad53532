"""Every configurable setting's default, read from its one home.

The home is ``workflow/schemas/config.schema.yaml``: it validates
``config/config.yaml``, documents each key with its unit, and holds its default.
Function defaults, command-line defaults and reader defaults all come from
here, so no layer can silently keep an older number (a reader's fixed
20 N COP cutoff made a lower ``cop_threshold_n`` do nothing). A run changes a
setting in ``config/config.yaml``; the workflow passes it to every command.
"""
from __future__ import annotations

import functools
from pathlib import Path

import yaml

CONFIG_SCHEMA = Path(__file__).resolve().parents[1] / "workflow" / "schemas" / "config.schema.yaml"


@functools.cache
def _schema() -> dict:
    with open(CONFIG_SCHEMA, encoding="utf-8") as handle:
        return yaml.safe_load(handle)


def config_schema() -> dict:
    """The whole schema (sections, keys, defaults), read once; do not modify it."""
    return _schema()


def default(section: str, key: str):
    """The schema default of ``<section>.<key>`` (a tuple for list values)."""
    value = _schema()["properties"][section]["properties"][key]["default"]
    return tuple(value) if isinstance(value, list) else value


CONTACT_THRESHOLD_N = default("forces", "contact_threshold_n")
COP_THRESHOLD_N = default("forces", "cop_threshold_n")
MIN_FLIGHT_S = default("forces", "min_flight_s")
BODY_MASS_TOLERANCE_FRACTION = default("forces", "body_mass_tolerance_fraction")
GRAVITY_M_PER_S2 = default("forces", "gravity_m_per_s2")
MAX_GAP_S = default("markers", "max_gap_s")
CUTOFF_SEARCH_HZ = default("markers", "cutoff_search_hz")
AFTER_TOUCHDOWN_S = default("kinematics", "after_touchdown_s")
FLIGHT_WINDOW_S = default("kinematics", "flight_window_s")
FLIGHT_ANGLE_WINDOW_S = default("kinematics", "flight_angle_window_s")
FIRST_CONTACT_WINDOW_S = default("kinematics", "first_contact_window_s")
PASSIVE_WINDOW_S = default("softtissue", "window_s")
SPECTRUM_WINDOW_S = default("softtissue", "spectrum_window_s")
PEAK_PROMINENCE_FRACTION = default("softtissue", "peak_prominence_fraction")
FIT_GRF_WINDOWS = tuple(tuple(w) for w in default("fit", "grf_windows"))
FIT_GRF_UNIT_FRACTION = default("fit", "grf_unit_fraction")
FIT_ANGLE_TOLERANCE_DEG = default("fit", "angle_tolerance_deg")
FIT_ANGLE_TRACK_TOLERANCE_DEG = default("fit", "angle_track_tolerance_deg")
FIT_ANGLE_TRACK_LANDINGS = default("fit", "angle_track_landings")
FIT_OWN_PAD_LANDINGS = default("fit", "own_pad_landings")
FIT_ACTIVATION_LANDINGS = default("fit", "activation_landings")
FIT_TORQUE_BOUND_FACTOR = default("fit", "torque_bound_factor")
FIT_COUPLING_BOUND_FACTOR = default("fit", "coupling_bound_factor")
FIT_PAD_BOUND_FACTOR = default("fit", "pad_bound_factor")
FIT_MAX_ROUNDS = default("fit", "max_rounds")
FIT_MAX_EVALUATIONS = default("fit", "max_evaluations")
FIT_BOOTSTRAP_REPLICATES = default("fit", "bootstrap_replicates")
FIT_RANDOM_SEED = default("fit", "random_seed")
FIT_MORRIS_TRAJECTORIES = default("fit", "morris_trajectories")
DIAGNOSIS_SPAN_S = default("diagnosis", "span_s")
