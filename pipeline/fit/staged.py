"""The seed's order of identification (Pain & Challis 2006, Methods and
Discussion) as a sequence of calls to the one engine (pipeline/fit/engine.py).

A priori (never fitted here): inertia, each trial's touchdown state, the
coupling starting values and the heel-pad values of the subject model.

1. Torque generators: per joint stiffness, damping and initial torque, so
   that the bone AND the soft-tissue segment angles at 40 ms are within 1 deg
   of the measured ones (seed Table 2 criterion; the seed: "both the bone and
   soft tissue segments of the model were within one degree of the subject's
   body segment angles at 40 ms"). Nine parameters for at most four angle
   targets (seven with the soft tissue): regularised toward the starting
   (Table 3) values by Gaussian priors in ln, sd ln 3 (a factor 3 is one
   standard deviation, costing as much as a 1 deg miss), initial torques
   toward 0 N m with sd 200 N m.
2. Couplings and heel pad: each coupling's k1 and c (transverse tied to
   axial) within one order of magnitude of the start (bounds x/10..x10,
   prior sd ln 10 / 2: the bound is two standard deviations), the pad
   constants a and c within their range (bounds around the start), and one
   time shift per trial; target: the vertical GRF over the first 100 ms,
   the passive impact phase (0-50 ms, Nigg 1986 as cited by the seed)
   weighted 2, 50-100 ms weighted 1.
3. Iterate: when stage 2 moves any angle at 40 ms more than the tolerance
   from the measurement, stage 1 and 2 run again; stop when the angles hold
   after stage 2, when a round lowers the GRF cost by less than 1 %, or
   after ``max_rounds``.
4. Angle trajectories (our addition, for landings that are not heel-first):
   the GRF and the angles at 40 ms do not say when a forefoot-first
   landing's heel comes down, and a fit held to them alone can match one
   trial's GRF with a foot that never lands flat, a model that then fails on
   the next trial. Where the landing is not heel-first (``angle_track_landings``
   "forefoot"; "always" or "never" to choose), every stage also compares the
   bone segment angles' trajectories over the GRF span (residuals.track_residuals,
   tolerance ``angle_track_tolerance_deg``).
5. Joint refinement (our addition): every parameter of stages 1 and 2
   together, against the GRF and the angles at once, with the same priors,
   started from the staged solution. The seed's alternation is a block
   coordinate descent of this objective; with more torque parameters than
   angle targets, stage 1 can settle on torques that the angles accept but
   the GRF does not (on a round trip with known truth: an ankle initial
   torque of 61 N m for a true 150 N m, held by compensating couplings),
   and no later coupling stage can undo that. The joint step lets the GRF
   arbitrate, and its Jacobian covers every fitted parameter, so the
   uncertainty shows the compensations Pain & Challis (2004) warn of.
6. The forefoot's pad (our addition, off by default): the seed's landings
   are heel-first and its model gives the forefoot the heel pad's law and
   constants, so stage 2 fits one a and one c for both pads. A landing
   that is not heel-first loads the metatarsal pad first and hardest, and
   that contact stands for more than a fat pad (the foot is one rigid body:
   the arch and the toe joints give with it). ``own_pad_landings``
   "forefoot" (or "always") fits each pad's a and c on their own, each
   within ``pad_bound_factor`` of its own start. It stays "never" by
   default: measured on forefoot-first nulls it raised the diagnosis's
   false positives, and on the embedded drop-jump subject the metatarsal
   constant ran to its bound (docs/fit.md, item 8).
7. The torque generators' activation (our addition, off by default): a drop
   jump lands on pre-activated muscles that are not at full strength at
   touchdown. ``activation_landings`` "forefoot" (or "always") starts every
   generator at the library's torque_onset defaults (half strength at
   touchdown, full at 40 ms) where it has no activation, and stage 1 and the
   joint step fit one ramp time and one pre-activated fraction for all
   joints (ACTIVATION_RAMP_S, ACTIVATION_FRACTION), without a prior. Off by
   default until the diagnosis benchmark's forefoot nulls have measured it
   (docs/fit.md, item 9). The diagnosis then does not test torque_onset: its
   base has it.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field, replace

import numpy as np

from model import parameter_value, parse_parameters
from model.library import ENTRIES
from pipeline import settings
from pipeline.errors import InputError
from pipeline.fit.engine import fit
from pipeline.fit.problem import LINEAR, LOG, TIME_SHIFT, FreeParameter, Objective, Prior, time_shift_parameters
from pipeline.fit.residuals import angle_residuals


@dataclass(frozen=True)
class StagedOptions:
    """Settings of the staged fit (units in the names; defaults argued in the module docstring; those
    a run can change come from workflow/schemas/config.schema.yaml, key fit.*)."""

    angle_tolerance_deg: float = settings.FIT_ANGLE_TOLERANCE_DEG
    torque_prior_sd_ln: float = math.log(3.0)
    initial_torque_prior_sd_n_m: float = 200.0
    initial_torque_bound_n_m: float = 600.0
    torque_bound_factor: float = settings.FIT_TORQUE_BOUND_FACTOR
    coupling_bound_factor: float = settings.FIT_COUPLING_BOUND_FACTOR
    coupling_prior_sd_ln: float = math.log(10.0) / 2.0
    pad_bound_factor: float = settings.FIT_PAD_BOUND_FACTOR
    grf_windows: tuple = settings.FIT_GRF_WINDOWS
    grf_unit_fraction: float = settings.FIT_GRF_UNIT_FRACTION
    max_rounds: int = settings.FIT_MAX_ROUNDS
    max_evaluations: int = settings.FIT_MAX_EVALUATIONS
    joint_refinement: bool = True
    angle_track_tolerance_deg: float = settings.FIT_ANGLE_TRACK_TOLERANCE_DEG
    angle_track_landings: str = settings.FIT_ANGLE_TRACK_LANDINGS     # forefoot, always or never
    own_pad_landings: str = settings.FIT_OWN_PAD_LANDINGS             # forefoot, always or never
    activation_landings: str = settings.FIT_ACTIVATION_LANDINGS       # forefoot, always or never


TRACK_LANDINGS = ("forefoot", "always", "never")


def heel_first(trial) -> bool:
    first = trial.initial.get("first_contact")
    return "heel" in ([first] if isinstance(first, str) else list(first or []))


def _applies(choice: str, trials, *, key: str) -> bool:
    """Whether an option of the forefoot/always/never kind (``key`` its config name) applies to
    fitting ``trials``: forefoot when any of them is not heel-first."""
    if choice not in TRACK_LANDINGS:
        raise InputError(None, f"fit.{key}", f"one of {', '.join(TRACK_LANDINGS)}", choice)
    return choice == "always" or (choice == "forefoot" and not all(heel_first(t) for t in trials))


def track_fields(trials, options: StagedOptions, *, end_s: float) -> dict:
    """The Objective's angle-trajectory fields for fitting ``trials``: on when every trial has a
    measured trajectory and the option asks for it (module docstring, item 4), else off ({})."""
    wanted = _applies(options.angle_track_landings, trials, key="angle_track_landings")
    if not wanted or not all(t.angle_track_deg for t in trials):
        return {}
    return {"angle_track_tolerance_deg": options.angle_track_tolerance_deg, "angle_track_end_s": float(end_s)}


@dataclass
class StagedFit:
    params: object
    rounds: list = field(default_factory=list)     # [{"torque": FitResult, "coupling": FitResult}]
    joint: object = None                           # the FitResult of the joint refinement (None: not run)
    stop_reason: str = ""
    warnings: list = field(default_factory=list)
    priors: list = field(default_factory=list)     # the Prior objects of the final FitResult
    best_round: int = 0                            # index into rounds of the round kept
    start: object = None                           # the parameters the fit started from (None: the a-priori)

    @property
    def coupling(self):
        return self.rounds[self.best_round]["coupling"]

    @property
    def final(self):
        """The FitResult that produced ``params``."""
        return self.joint if self.joint is not None else self.coupling


def _log_or_linear(address, start, factor, stage, tied=()):
    if start > 0:
        return FreeParameter(address, start / factor, start * factor, scale=LOG, stage=stage, tied=tied)
    return None


# the activation's free range when fitted (item 7): the library's torque_onset bounds, its ramp from
# 5 ms (a ramp of 0 is no ramp at all, a step the fit could not move away from smoothly)
ACTIVATION_RAMP_S = (0.005, 0.1)
ACTIVATION_FRACTION = (0.0, 1.0)


def fits_activation(trials, options: StagedOptions) -> bool:
    """Whether fitting ``trials`` frees the torque generators' activation (module docstring, item 7)."""
    return _applies(options.activation_landings, trials, key="activation_landings")


def with_activation_start(params):
    """``params`` with every torque generator's activation at the library's torque_onset defaults
    where it has none (a ramp of 0): the start of a fit that frees it."""
    generators = [c for c in params.components if c.type_name == "torque_generator"]
    if not generators or any(c.activation_ramp_s > 0 for c in generators):
        return params
    return parse_parameters(ENTRIES["torque_onset"].apply(params.to_mapping()))


def torque_parameters(params, options: StagedOptions, *, activation: bool = False):
    """Stage 1's free parameters and priors: each generator's stiffness, damping and initial torque;
    with ``activation``, also one activation ramp and one pre-activated fraction for every generator
    (tied: the data of one landing do not tell joints' activations apart), with no prior."""
    free, priors = [], []
    for c in params.components:
        if c.type_name != "torque_generator":
            continue
        for key in ("stiffness_n_m_per_deg", "damping_n_m_s_per_deg"):
            address = f"{c.label}.{key}"
            start = float(parameter_value(params, address))
            parameter = _log_or_linear(address, start, options.torque_bound_factor, "torque")
            if parameter is not None:
                free.append(parameter)
                priors.append(Prior(address, start, options.torque_prior_sd_ln))
        address = f"{c.label}.initial_torque_n_m"
        bound = options.initial_torque_bound_n_m
        start = float(parameter_value(params, address))
        free.append(FreeParameter(address, min(-bound, start - 1.0), max(bound, start + 1.0), scale=LINEAR,
                                  stage="torque"))
        priors.append(Prior(address, 0.0, options.initial_torque_prior_sd_n_m))
    labels = [c.label for c in params.components if c.type_name == "torque_generator"]
    if activation and labels:
        for key, (low, high) in (("activation_ramp_s", ACTIVATION_RAMP_S),
                                 ("activation_at_touchdown", ACTIVATION_FRACTION)):
            free.append(FreeParameter(f"{labels[0]}.{key}", low, high, scale=LINEAR, stage="torque",
                                      tied=tuple(f"{label}.{key}" for label in labels[1:])))
    return free, priors


def own_pads(trials, options: StagedOptions) -> bool:
    """Whether fitting ``trials`` gives each pad its own a and c (module docstring, item 6)."""
    return _applies(options.own_pad_landings, trials, key="own_pad_landings")


def coupling_parameters(params, trials, options: StagedOptions, *, own_pads: bool = False):
    """Stage 2's free parameters and priors (module docstring): the couplings, the pads (one a and c
    for all, the first contact component's, or each pad's own when ``own_pads``) and the time shifts
    of ``trials``."""
    free, priors = [], []
    for c in params.components:
        if c.type_name == "soft_tissue_coupling":
            for key in ("k1_n_per_m", "c_n_s_per_m"):
                address = f"{c.label}.axial.{key}"
                start = float(parameter_value(params, address))
                parameter = _log_or_linear(address, start, options.coupling_bound_factor, "coupling",
                                           tied=(f"{c.label}.transverse.{key}",))
                if parameter is not None:
                    free.append(parameter)
                    priors.append(Prior(address, start, options.coupling_prior_sd_ln))
    contacts = [c for c in params.components if c.type_name == "contact"]
    groups = [[c] for c in contacts] if own_pads else [contacts] if contacts else []
    for first, *others in groups:
        for key in ("a", "c"):
            address = f"{first.label}.normal.{key}"
            start = float(parameter_value(params, address))
            parameter = _log_or_linear(address, start, options.pad_bound_factor, "heel_pad",
                                       tied=tuple(f"{o.label}.normal.{key}" for o in others))
            if parameter is not None:
                free.append(parameter)
    return free + time_shift_parameters(trials), priors


# A shift fitted alone (the model fixed) needs up to about 30 evaluations to reach its optimum from the
# lower bound (10 stopped at the start on a plate-dynamics benchmark case and tripled its held-out
# error: benchmarks/diagnosis, E14), so 40, as every stage of the fit.
SHIFT_EVALUATIONS = 40


def shift_only(params, trial, *, grf_windows, grf_unit_fraction: float, variant: str = "wobbling") -> float:
    """A trial's own time shift [s], the model fixed: how the fit stage validates a trial, and
    how a fit that follows another is aligned before it starts."""
    result = fit(params, free=time_shift_parameters([trial]), trials=[trial],
                 objective=Objective(grf_windows=grf_windows, grf_unit_fraction=grf_unit_fraction, variant=variant),
                 max_evaluations=SHIFT_EVALUATIONS)
    return float(result.values[f"{TIME_SHIFT}.{trial.name}"])


def _fitted_shifts(result) -> dict:
    return {a.split(".", 1)[1]: float(v) for a, v in result.values.items() if a.startswith(TIME_SHIFT + ".")}


def staged_fit(params, /, *, fit_trial, options: StagedOptions = StagedOptions(), progress=None) -> StagedFit:
    """The seed's identification on one landing trial (TrialData with its
    touchdown state, GRF and angles at 40 ms). Returns the final parameters
    and every stage's FitResult."""
    say = progress or (lambda line: None)
    out = StagedFit(params=params)
    if not fit_trial.angles_deg:
        out.warnings.append(f"trial {fit_trial.name}: no measured angles at {fit_trial.angle_time_s * 1000:.0f} ms, "
                            "torque generators kept at their starting values")
    activation = fits_activation([fit_trial], options)
    if activation:
        params = with_activation_start(params)
        out.params = out.start = params
        say(f"trial {fit_trial.name} is not heel-first: the torque generators' activation is fitted too")
    # bounds and priors from the starting (a-priori) values, the same in every stage and round
    torque_free, torque_priors = torque_parameters(params, options, activation=activation)
    coupling_free, coupling_priors = coupling_parameters(params, [], options,    # the shift: below
                                                         own_pads=own_pads([fit_trial], options))
    track = track_fields([fit_trial], options, end_s=max(end for _, end, _ in options.grf_windows))
    if not track and not fit_trial.angle_track_deg and track_fields(
            [replace(fit_trial, angle_track_deg={"any": ()})], options, end_s=0.0):
        out.warnings.append(f"trial {fit_trial.name}: not heel-first, but no angle trajectories to fit (a "
                            "landing_kinematics.json without angles_track_deg: rerun the kinematics stage)")
    if track:
        say(f"angle trajectories of trial {fit_trial.name} fitted over 0-{track['angle_track_end_s'] * 1e3:g} ms "
            f"(tolerance {track['angle_track_tolerance_deg']:g} deg)")
    torque_objective = Objective(angle_tolerance_deg=options.angle_tolerance_deg, priors=tuple(torque_priors),
                                 **track)
    coupling_objective = Objective(grf_windows=options.grf_windows, grf_unit_fraction=options.grf_unit_fraction,
                                   priors=tuple(coupling_priors), **track)
    current, best, shifts = params, None, {}
    for round_number in range(1, options.max_rounds + 1):
        stage = {"torque": None}
        if fit_trial.angles_deg:
            say(f"round {round_number}, torque generators: {len(torque_free)} parameters")
            stage["torque"] = fit(current, free=torque_free, trials=[fit_trial], objective=torque_objective,
                                  max_evaluations=options.max_evaluations, progress=say)
            current = stage["torque"].params
        say(f"round {round_number}, couplings and heel pad: {len(coupling_free)} parameters")
        # each stage starts from the time shift the one before found (problem.time_shift_parameters)
        stage["coupling"] = fit(current, free=coupling_free + time_shift_parameters([fit_trial], starts=shifts),
                                trials=[fit_trial],
                                objective=coupling_objective, max_evaluations=options.max_evaluations, progress=say)
        current = stage["coupling"].params
        shifts = _fitted_shifts(stage["coupling"])
        out.rounds.append(stage)
        if not fit_trial.angles_deg:
            out.stop_reason = "no angle targets: one round (couplings and heel pad only)"
            best = stage
            break
        shift = stage["coupling"].values.get(f"time_shift_s.{fit_trial.name}", 0.0)
        misses = angles_after(current, fit_trial, shift_s=shift)
        worst = max((abs(v) for v in misses.values()), default=0.0)
        torque_prior_cost = 0.5 * float(np.sum(stage["torque"].residuals["_priors"] ** 2))
        stage["combined_cost"] = (stage["coupling"].cost + torque_prior_cost
                                  + 0.5 * sum((v / options.angle_tolerance_deg) ** 2 for v in misses.values()))
        stage["worst_angle_miss_deg"] = worst
        if best is not None and stage["combined_cost"] > 0.99 * best["combined_cost"]:
            out.stop_reason = (f"round {round_number} lowered the combined cost (GRF, angles, priors) by less "
                               f"than 1 %: kept round {out.rounds.index(best) + 1}")
            break
        best = stage
        if worst <= options.angle_tolerance_deg:
            out.stop_reason = (f"round {round_number}: every angle at 40 ms within "
                               f"{options.angle_tolerance_deg:g} deg after the coupling stage")
            break
        out.stop_reason = f"{options.max_rounds} rounds (worst angle miss {worst:.2f} deg)"
    current = best["coupling"].params
    shifts = _fitted_shifts(best["coupling"])
    out.best_round = out.rounds.index(best)
    out.priors = list(coupling_priors)
    if options.joint_refinement and fit_trial.angles_deg:
        say(f"joint refinement: {len(torque_free) + len(coupling_free)} parameters")
        objective = Objective(grf_windows=options.grf_windows, grf_unit_fraction=options.grf_unit_fraction,
                              angle_tolerance_deg=options.angle_tolerance_deg,
                              priors=tuple(torque_priors + coupling_priors), **track)
        out.joint = fit(current, free=torque_free + coupling_free + time_shift_parameters([fit_trial], starts=shifts),
                        trials=[fit_trial],
                        objective=objective, max_evaluations=options.max_evaluations, progress=say)
        current = out.joint.params
        out.priors = torque_priors + coupling_priors
    out.params = current
    return out



def angles_after(params, trial, *, shift_s: float = 0.0) -> dict:
    """"<segment>_<bone|soft>" -> model - measured angle [deg] at the trial's angle time."""
    from model import simulate

    result = simulate(params.with_initial(trial.initial), duration_s=trial.angle_time_s + 0.01,
                      output_rate_hz=4.0 / trial.sample_interval_s)
    if not np.all(np.isfinite(result.states)):
        return {"failed": math.inf}
    values, labels = angle_residuals(result.table, params, trial, shift_s=shift_s, tolerance_deg=1.0)
    return {f"{segment}_{kind}": float(v) for (segment, kind), v in zip(labels, values)}
