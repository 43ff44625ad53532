"""Concealed-effect cases for the diagnosis benchmark and tests: a truth (the
seed's model, values varied, nuisance the base model cannot absorb, at most
one hidden effect), landings simulated from it and recorded as a lab would
(per-trial touchdown states, a causal amplifier, plate sampling with the
touchdown between samples, plate noise, marker-based angles with error), and
the a-priori model a subject-model stage would build (the seed's nominal
values, the measured touchdown states).

Only the scorer reads ``Case.answer``. The diagnosis sees ``Case.model``
(a-priori ModelParameters) and ``Case.trials`` (pipeline.fit TrialData).

A case is a plain mapping (``suite.yaml``), e.g.::

    {name: dev-sweep-viscera-z4-r1, seed: 20030, extension: {viscera: {mass_kg: 8, frequency_hz: 6}},
     nuisance: true, noise_n: 2.0}
    {name: dev-ool-forefoot_fat_pad, seed: 26000, out_of_library: forefoot_fat_pad, nuisance: true}

The answer of a case with an effect also carries its size in the GRF (``answer["effect"]``): on the
first landing, noise-free, the truth with and without the effect (same touchdown state): the change
of the peak vertical GRF and the RMS of the change over 0-200 ms, both in body weights.

``landing: forefoot`` (default ``heel``): every landing touches down on the
metatarsal heads, the foot 22 deg short of flat and rotating onto the heel at
300 deg/s (about OpenCap's drop jumps); with the seed's ankle the heel comes
down about 110 ms later, inside the diagnosis span. Every trial also carries
the bone angles' trajectories at the seed's 240 Hz marker rate (the fit uses
them where the landing is not heel-first), with the angles' bias and 0.3 deg
noise drawn from a generator of their own, so a heel-first case's draws, and
so its data, are what they were before trajectories existed.

The nuisance (drawn from the case's seed, ``nuisance: true``): the contact
exponent b of both pads in 2.8-3.2 (the model keeps 3: x^b changes shape, not
scale), friction coefficient 0.5-1.1 and friction stiffness x/2 (model: 0.8
and 2e5 N/m), each segment's mass moved by up to +-10 % between bone and soft
tissue and each moment of inertia off by up to +-10 % (inertia estimates),
an amplifier low-pass of 400-1000 Hz the model does not have (filtering),
measured angles biased by up to +-1 deg per segment (marker placement). The
free parameters of the fit (couplings, pad a and c, joint torque constants)
are varied too (log-uniform x/1.3): the fit must find them.
"""
from __future__ import annotations

import copy
import math
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
from scipy.signal import butter, lfilter, lfilter_zi

from model import parse_parameters, simulate
from model.simulation import TRUTH_TOLERANCES
from model.files import read_parameter_file
from model.library import ENTRIES

ROOT = Path(__file__).resolve().parents[2]
SEED_FILE = ROOT / "model" / "params" / "pain_challis_2006.yaml"
FINE_RATE_HZ = 12000.0          # the truth is simulated at 10 x the plate rate
PLATE_RATE_HZ = 1200.0          # seed Methods
RECORD_S = 0.210
ANGLE_TIME_S = 0.040            # seed Table 2
SEGMENTS = ("foot", "shank", "thigh", "trunk")
FREE_VARIED = ("shank_coupling", "thigh_coupling", "trunk_coupling")


@dataclass
class Case:
    name: str
    model: object               # the a-priori ModelParameters the pipeline would build
    trials: list                # pipeline.fit.problem.TrialData
    answer: dict                # the truth: extension, out_of_library, nuisance, values (scorer only)
    flight_noise_n: np.ndarray = field(default_factory=lambda: np.zeros(0))    # plate before touchdown [N]


def _vary_free(mapping, rng, factor=1.3):
    """The fit's own free parameters varied log-uniform within x/factor (the fit must find them)."""
    values = {}
    for label in FREE_VARIED:
        for direction in ("axial", "transverse"):
            law = mapping["components"][label][direction]
            k = rng.uniform(-1, 1)
            for key in ("k1_n_per_m", "c_n_s_per_m"):
                law[key] *= factor ** k
        values[label] = dict(mapping["components"][label]["axial"])
    for key in ("a", "c"):
        f = factor ** rng.uniform(-1, 1)
        for pad in ("heel", "metatarsal_heads"):
            mapping["components"][pad]["normal"][key] *= f
    for joint in ("ankle_torque", "knee_torque", "hip_torque"):
        mapping["components"][joint]["stiffness_n_m_per_deg"] *= factor ** rng.uniform(-1, 1)
    return values


def _nuisance(mapping, rng) -> dict:
    """Perturbations the base fit cannot absorb exactly (module docstring); returns what was done."""
    done = {}
    b = float(rng.uniform(2.8, 3.2))
    for pad in ("heel", "metatarsal_heads"):
        normal = mapping["components"][pad]["normal"]
        # keep the pad force at 8 mm compression, the seed's typical peak, unchanged: a x^b = a' x^b'
        normal["a"] *= 0.008 ** (normal["b"] - b)
        normal["b"] = b
        friction = mapping["components"][pad]["friction"]
        friction["mu"] = float(rng.uniform(0.5, 1.1))
        friction["stiffness_n_per_m"] *= 2.0 ** rng.uniform(-1, 1)
    done["contact_exponent"] = b
    bodies = mapping["bodies"]
    for bone, soft in (("shank", "shank_soft"), ("thigh", "thigh_soft"), ("trunk", "trunk_soft")):
        moved = float(rng.uniform(-0.1, 0.1)) * bodies[bone]["mass_kg"]
        bodies[bone]["mass_kg"] += moved
        bodies[soft]["mass_kg"] -= moved
    for body in bodies.values():
        body["moment_of_inertia_kg_m2"] *= float(rng.uniform(0.9, 1.1))
    done["amplifier_cutoff_hz"] = float(rng.uniform(400.0, 1000.0))
    done["angle_bias_deg"] = {s: float(rng.uniform(-1.0, 1.0)) for s in SEGMENTS}
    return done


def _add_rider(mapping, name, *, bone, tissue, mass_kg, frequency_hz, damping_ratio, rest, length_m):
    """An out-of-library wobbling mass on ``bone``, its mass taken from ``tissue`` (or the bone)."""
    bodies = mapping["bodies"]
    source = bodies[tissue]
    source["mass_kg"] -= mass_kg
    bodies[name] = {"rides_on": bone, "rest_in_bone_m": list(rest), "mass_kg": mass_kg,
                    "moment_of_inertia_kg_m2": mass_kg * length_m ** 2 / 12.0, "length_m": length_m, "points": {}}
    omega = 2 * math.pi * frequency_hz
    law = {"k1_n_per_m": mass_kg * omega ** 2 / 2, "k3_n_per_m3": 0.0, "c_n_s_per_m": damping_ratio * mass_kg * omega}
    mapping["components"][f"{name}_coupling"] = {"type": "soft_tissue_coupling", "body": name,
                                                 "attachments_along_m": [-length_m / 4, length_m / 4],
                                                 "axial": dict(law), "transverse": dict(law)}


# physics outside the library: (bone, tissue the mass comes from, mass [kg], frequency [Hz], damping ratio,
# rest in the bone frame [m], length [m])
_FOREFOOT = ("forefoot_pad", "foot", "foot", [-0.05, 0.03], 0.08)       # the plantar fat pad: the library's pads are massless
_HAMSTRINGS = ("hamstrings", "thigh", "thigh_soft", [0.0, 0.04], 0.25)  # a second thigh mass: the library adds them to the trunk only
RIDERS_OUT_OF_LIBRARY = {
    "forefoot_fat_pad": (_FOREFOOT, 0.25, 40.0, 0.3),
    "hamstring_mass": (_HAMSTRINGS, 4.0, 25.0, 0.15),
    # the same at sizes whose residual stands above the nulls' ordinary misfit (added after the first
    # scored run showed the two above within it: docs/diagnosis.md)
    "forefoot_fat_pad_large": (_FOREFOOT, 0.8, 30.0, 0.2),
    "hamstring_mass_large": (_HAMSTRINGS, 8.0, 20.0, 0.1),
}


def add_out_of_library(mapping, kind: str) -> None:
    (name, bone, tissue, rest, length), mass, frequency, damping = RIDERS_OUT_OF_LIBRARY[kind]
    _add_rider(mapping, name, bone=bone, tissue=tissue, mass_kg=mass, frequency_hz=frequency,
               damping_ratio=damping, rest=rest, length_m=length)


SPIN_DEG_PER_S = {"heel": {"foot": 10.0, "shank": -15.0, "thigh": -20.0, "trunk": 25.0},
                  "forefoot": {"foot": 300.0, "shank": -15.0, "thigh": -20.0, "trunk": 25.0}}
FOREFOOT_ANGLE_DEG = -70.0      # the foot at touchdown (seed's heel-first: -92 deg, flat at -90)
MARKER_RATE_HZ = 240.0          # seed Methods
TRACK_NOISE_DEG = 0.3           # as the angles at 40 ms


def nominal_touchdown(nominal: dict, landing: str) -> dict:
    """The seed's touchdown state for a ``landing`` (heel: as it is; forefoot: module docstring)."""
    if landing == "heel":
        return nominal
    if landing != "forefoot":
        raise ValueError(f"landing: expected heel or forefoot, got {landing!r}")
    out = copy.deepcopy(nominal)
    out["first_contact"] = "metatarsal_heads"
    out["angles_deg"] = {**out["angles_deg"], "foot": FOREFOOT_ANGLE_DEG}
    return out


def _touchdown(rng, nominal) -> dict:
    """One trial's touchdown state around the seed's (angles +-0.5 deg, velocities, speed +-1 %)."""
    initial = copy.deepcopy(nominal)
    initial["angles_deg"] = {k: v + float(rng.normal(0, 0.5)) for k, v in nominal["angles_deg"].items()}
    spin = SPIN_DEG_PER_S["heel" if nominal.get("first_contact", "heel") == "heel" else "forefoot"]
    initial["angular_velocities_deg_per_s"] = {k: spin[k] + float(rng.normal(0, 2.0)) for k in spin}
    initial["drop_height_m"] = float(nominal["drop_height_m"] * (1 + rng.normal(0, 0.01)) ** 2)
    return initial


def _startable_touchdown(rng, nominal, truth_params, model, bias, *, attempts: int = 20) -> dict:
    """A touchdown state (``_touchdown``) that the truth and the a-priori ``model`` can both start
    from as recorded (the angles with their measurement ``bias``): heel first, no other contact point
    below the ground. A drawn state either refuses (the foot near flat puts the metatarsal heads under
    the ground for one body plan) is drawn again; a case where every state drawn so far is accepted
    keeps its draws."""
    from model.errors import ParameterError
    from model.packed import pack

    for _ in range(attempts):
        initial = _touchdown(rng, nominal)
        seen = copy.deepcopy(initial)
        seen["angles_deg"] = {s: v + bias.get(s, 0.0) for s, v in initial["angles_deg"].items()}
        try:
            pack(truth_params.with_initial(initial))
            pack(model.with_initial(seen))
        except ParameterError:
            continue
        return initial
    raise RuntimeError(f"no startable touchdown state in {attempts} draws around {nominal['angles_deg']}")


def _record(time_fine, grf_fine, *, rng, cutoff_hz, noise_n):
    """The plate's record: amplifier (causal 2nd-order Butterworth, None: none), sampling at the
    plate rate with the touchdown between samples, white noise [N] SD noise_n."""
    if cutoff_hz:
        b, a = butter(2, cutoff_hz / (FINE_RATE_HZ / 2))
        grf_fine = lfilter(b, a, grf_fine, zi=lfilter_zi(b, a) * grf_fine[0])[0]
    step = int(FINE_RATE_HZ / PLATE_RATE_HZ)
    offset = int(rng.integers(1, step))        # true contact 1..9 fine samples before the plate's first sample
    samples = np.arange(offset, len(time_fine), step)
    time = time_fine[samples] - time_fine[offset]
    return time, grf_fine[samples] + rng.normal(0.0, noise_n, samples.size), float(time_fine[offset])


def _track(table, truth_params, *, contact_offset_s: float, bias: dict, rng) -> tuple:
    """The bone angles' trajectories as markers record them: at MARKER_RATE_HZ from the plate's
    touchdown to the diagnosis span, on the plate's clock (the truth's contact ``contact_offset_s``
    earlier), with the segments' ``bias`` and TRACK_NOISE_DEG noise [deg]."""
    times = np.arange(0.0, EFFECT_SPAN_S + 1e-9, 1.0 / MARKER_RATE_HZ)
    model_t = table["time_from_touchdown_s"].to_numpy()
    bodies = {b.segment: n for n, b in truth_params.bodies.items() if getattr(b, "rides_on", None) is None}
    track = {s: np.degrees(np.interp(times + contact_offset_s, model_t, table[f"angle_{bodies[s]}_rad"].to_numpy()))
             + bias.get(s, 0.0) + rng.normal(0.0, TRACK_NOISE_DEG, times.size) for s in SEGMENTS}
    return times, track


EFFECT_SPAN_S = 0.200     # the diagnosis span


def _effect(without, truth_params, initial, table) -> dict:
    """The effect's size in the GRF (module docstring) [BW]: ``table`` is the truth's simulation."""
    other = simulate(without.with_initial(initial), duration_s=RECORD_S, output_rate_hz=FINE_RATE_HZ,
                     **TRUTH_TOLERANCES).table
    body_weight = truth_params.body_weight_n
    time = table["time_from_touchdown_s"].to_numpy()
    inside = time <= EFFECT_SPAN_S + 1e-9
    with_effect, base = table["grf_y_n"].to_numpy()[inside], other["grf_y_n"].to_numpy()[inside]
    change = with_effect - base
    return {"peak_change_bw": float((with_effect.max() - base.max()) / body_weight),
            "rms_change_bw": float(np.sqrt(np.mean(change ** 2)) / body_weight),
            "max_abs_change_bw": float(np.max(np.abs(change)) / body_weight)}


def build_case(spec: dict, /, *, trials: int = 3) -> Case:
    """A Case from its mapping (module docstring); deterministic in ``spec['seed']``."""
    from pipeline.fit.problem import TrialData
    from pipeline.fit.residuals import segment_angles_deg

    rng = np.random.default_rng(int(spec["seed"]))
    nominal = read_parameter_file(SEED_FILE).to_mapping()
    truth = copy.deepcopy(nominal)
    answer = {"name": spec["name"], "extension": None, "out_of_library": spec.get("out_of_library"),
              "nuisance": None, "noise_n": float(spec.get("noise_n", 2.0))}
    answer["free_values"] = _vary_free(truth, rng)
    nuisance = _nuisance(truth, rng) if spec.get("nuisance", True) else {"amplifier_cutoff_hz": None,
                                                                           "angle_bias_deg": {}}
    answer["nuisance"] = nuisance
    without = parse_parameters(truth)
    if spec.get("out_of_library"):
        add_out_of_library(truth, spec["out_of_library"])
    extensions = spec.get("extension") or {}
    for name, values in extensions.items():
        truth = ENTRIES[name].apply(truth, **(values or {}))
        answer["extension"] = {n: ENTRIES[n].values(truth, v or {}) for n, v in extensions.items()}
    if "plate_dynamics" in extensions:
        nuisance["amplifier_cutoff_hz"] = None    # the extension holds the plate's own amplifier
    truth_params = parse_parameters(truth)
    model = parse_parameters(nominal)
    landing = spec.get("landing", "heel")
    answer["landing"] = landing
    touchdown = nominal_touchdown(nominal["initial"], landing)
    track_rng = np.random.default_rng([int(spec["seed"]), 240])
    out, flight = [], []
    for k in range(trials):
        initial = _startable_touchdown(rng, touchdown, truth_params, model, nuisance["angle_bias_deg"])
        result = simulate(truth_params.with_initial(initial), duration_s=RECORD_S, output_rate_hz=FINE_RATE_HZ,
                          **TRUTH_TOLERANCES)
        table = result.table
        time, grf, contact_offset_s = _record(table["time_from_touchdown_s"].to_numpy(), table["grf_y_n"].to_numpy(),
                                              rng=rng, cutoff_hz=nuisance["amplifier_cutoff_hz"],
                                              noise_n=answer["noise_n"])
        angles = segment_angles_deg(table, truth_params, ANGLE_TIME_S)
        bias = nuisance["angle_bias_deg"]
        measured = {s: angles[(s, "bone")] + bias.get(s, 0.0) + float(rng.normal(0, 0.3)) for s in SEGMENTS}
        seen = copy.deepcopy(initial)
        seen["angles_deg"] = {s: v + bias.get(s, 0.0) for s, v in initial["angles_deg"].items()}
        if k == 0 and (extensions or spec.get("out_of_library")):
            answer["effect"] = _effect(without, truth_params, initial, table)
        track_time, track = _track(table, truth_params, contact_offset_s=contact_offset_s, bias=bias, rng=track_rng)
        out.append(TrialData(f"drop{k + 1:02d}", seen, time, grf, measured, angle_time_s=ANGLE_TIME_S,
                             sample_interval_s=1.0 / PLATE_RATE_HZ, angle_track_time_s=track_time,
                             angle_track_deg=track))
        flight.append(rng.normal(0.0, answer["noise_n"], 240))      # 0.2 s of unloaded plate before contact
    return Case(spec["name"], model, out, answer, np.concatenate(flight))
