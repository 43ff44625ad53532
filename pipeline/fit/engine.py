"""The fitting engine: one general, pure function used by every stage of the
identification (pipeline/fit/staged.py) and by the diagnosis stage.

    result = fit(params, free=[FreeParameter(...)], trials=[TrialData(...)],
                 objective=Objective(grf_windows=((0, 0.05, 2), (0.05, 0.1, 1))))

Optimiser: scipy.optimize.least_squares, trust-region reflective ("trf"),
bounded, deterministic (no random start). Each free parameter is mapped onto
[0, 1] across its bounds (in ln for log-scale parameters), so one finite-
difference step and one trust radius suit every parameter. The Jacobian is a
forward difference (backward at the upper bound) of step ``diff_step`` in that
coordinate; every perturbed parameter set of one Jacobian, for every trial, is
integrated in ONE ``model.simulate_batch`` call, on the step sequence of its
trial's base simulation (``replay_steps``). Adaptive steps would differ between
the base and a set 0.2 % of a span away, and the difference quotient would see
that change of discretisation (the integrator's tolerance over the step) beside
the parameter's effect; on one step sequence it sees the parameter only. The time-shift nuisance needs
no simulation: its column re-reads the base simulations at shifted times.

A parameter set that fails to integrate (or that the model refuses) gives
finite penalty residuals (pipeline/fit/residuals.py: PENALTY) and is counted
in ``failures``: never a crash.
"""
from __future__ import annotations

import math
import time
from dataclasses import dataclass, field

import numpy as np
from scipy.optimize import least_squares

from model import parameter_value, simulate_batch, updated
from model.errors import ParameterError
from pipeline.errors import InputError
from pipeline.fit.problem import LOG, TIME_SHIFT, FreeParameter, Objective, TrialData
from pipeline.fit.residuals import PENALTY, fit_columns, trial_residuals

DEFAULT_DIFF_STEP = 2e-3        # of the bounds' span (0.9 % of a x10..x/10 log range)
OUTPUT_OVERSAMPLING = 4         # model output rate = 4 x the recording's: interpolation error < 0.5 % at the impact peak


@dataclass
class FitResult:
    """Outcome of :func:`fit`.

    params: the fitted ModelParameters (the caller's touchdown state kept);
    values / start: address -> fitted / starting value (file units; time
    shifts [s]); free: the FreeParameters; residuals: trial -> channel ->
    residual array at the solution, ``priors`` -> array; labels: row labels of
    ``jacobian`` ((trial, channel, index) or ("priors", address, 0));
    jacobian: d residual / d natural coordinate (ln value for log scale,
    value for linear) at the solution; cost_start, cost: 0.5 * sum of
    squared residuals; history: one entry per residual evaluation
    (evaluation, cost, best cost, elapsed s); n_evaluations, n_jacobians,
    failures (simulations that did not integrate), seconds, message, success.
    """

    params: object
    values: dict
    start: dict
    free: list
    residuals: dict
    labels: list
    jacobian: np.ndarray
    cost_start: float
    cost: float
    history: list = field(default_factory=list)
    n_evaluations: int = 0
    n_jacobians: int = 0
    failures: int = 0
    seconds: float = 0.0
    message: str = ""
    success: bool = False

    @property
    def residual_vector(self) -> np.ndarray:
        parts = [r for trial in self.residuals.values() if isinstance(trial, dict) for r in trial.values()]
        return np.concatenate(parts + [self.residuals.get("_priors", np.zeros(0))])


class _Problem:
    """The residual function of a fit and its batched Jacobian, with a cache."""

    def __init__(self, params, free, trials, objective, *, diff_step, threads, progress):
        self.params, self.free, self.trials, self.objective = params, list(free), list(trials), objective
        self.diff_step, self.threads, self.progress = diff_step, threads, progress
        names = [t.name for t in self.trials]
        self.shift_of = {}
        for index, p in enumerate(self.free):
            if p.is_time_shift:
                trial = p.address.split(".", 1)[1]
                if trial not in names:
                    raise InputError(None, p.address, f"a time shift of a fitted trial ({', '.join(names)})",
                                     "no such trial")
                self.shift_of[trial] = index
        self.start = {p.address: (float(p.start) if p.start is not None else
                                  0.0 if p.is_time_shift else float(parameter_value(params, p.address)))
                      for p in self.free}
        if any(p.start is not None and not p.is_time_shift for p in self.free):
            params = updated(params, values={p.address: p.start for p in self.free
                                             if p.start is not None and not p.is_time_shift})
            self.params = params
        self.tied_start = {a: float(parameter_value(params, a)) for p in self.free for a in p.tied + p.opposed}
        by_address = {p.address: p for p in self.free}
        for prior in objective.priors:
            if prior.address not in by_address:
                raise InputError(None, f"prior {prior.address}", "the address of a free parameter",
                                 "not fitted")
        self.priors = [(by_address[prior.address], prior) for prior in objective.priors]
        self.prior_index = [self.free.index(p) for p, _ in self.priors]
        rate = max(1.0 / t.sample_interval_s for t in self.trials)
        self.output_rate_hz = OUTPUT_OVERSAMPLING * rate
        longest = max([objective.end_s] + [t.angle_time_s for t in self.trials if objective.angle_tolerance_deg])
        self.duration_s = longest + max(t.sample_interval_s for t in self.trials) + 2.0 / self.output_rate_hz
        self.cache, self.history, self.best = {}, [], math.inf
        self.n_evaluations = self.n_jacobians = self.failures = 0
        self.started = time.perf_counter()

    # --- parameter sets -------------------------------------------------
    def values(self, u) -> dict:
        out = {}
        for p, unit in zip(self.free, u):
            value = p.from_unit(unit)
            out[p.address] = value
            for address in p.tied:
                base = self.tied_start[address]
                out[address] = (base * value / self.start[p.address] if p.scale == LOG
                                else base + value - self.start[p.address])
            for address in p.opposed:
                out[address] = self.tied_start[address] - (value - self.start[p.address])
        return out

    def model_values(self, u) -> dict:
        return {a: v for a, v in self.values(u).items() if not a.startswith(TIME_SHIFT + ".")}

    def candidate(self, u):
        try:
            return updated(self.params, values=self.model_values(u))
        except ParameterError:
            return None

    def simulate(self, units, replay=None) -> list:
        """(table, parameter set, step sizes) or None for a failure, for each u in ``units``
        and each trial: [u][trial]. ``replay``: per trial, the step sizes to integrate with
        (None: adaptive)."""
        replay = replay or [None] * len(self.trials)
        sets, where = [], []
        for i, u in enumerate(units):
            candidate = self.candidate(u)
            for j, trial in enumerate(self.trials):
                if candidate is None:
                    continue
                try:
                    sets.append(candidate.with_initial(trial.initial))
                except ParameterError:
                    continue
                where.append((i, j))
        tables = [[None] * len(self.trials) for _ in units]
        results = simulate_batch(sets, variant=self.objective.variant, duration_s=self.duration_s,
                                 output_rate_hz=self.output_rate_hz, threads=self.threads,
                                 replay_steps=[replay[j] for _, j in where], forces_only=True) if sets else []
        for (i, j), candidate_set, result in zip(where, sets, results):
            if not np.all(np.isfinite(result.states)):
                self.failures += 1
            tables[i][j] = (fit_columns(result), candidate_set, result.step_sizes)
        self.failures += sum(1 for row in tables for cell in row if cell is None)
        return tables

    # --- residuals ------------------------------------------------------
    def shift(self, u, trial) -> float:
        index = self.shift_of.get(trial.name)
        return 0.0 if index is None else self.free[index].from_unit(u[index])

    def residual_parts(self, u, tables, *, labelled: bool = True) -> tuple[dict, list]:
        """The residuals of each trial's channels and the priors; with ``labelled``, a (trial,
        channel, index) label for each residual (a Jacobian's columns need none)."""
        parts, labels = {}, []
        for trial, cell in zip(self.trials, tables):
            if cell is None:
                reference = self.reference_sizes.get(trial.name)
                if reference is None:
                    raise InputError(None, "start", "a starting parameter set that integrates for every trial",
                                     f"failed for {trial.name}")
                channels = {name: np.full(size, PENALTY) for name, size in reference.items()}
            else:
                table, candidate_set, _ = cell
                channels = trial_residuals(table, candidate_set, trial, shift_s=self.shift(u, trial),
                                           objective=self.objective)
            parts[trial.name] = channels
            if labelled:
                labels += [(trial.name, name, k) for name, values in channels.items() for k in range(len(values))]
        priors = np.array([(p.natural(p.from_unit(u[index])) - p.natural(prior.centre)) / prior.sd
                           for (p, prior), index in zip(self.priors, self.prior_index)])
        parts["_priors"] = priors
        if labelled:
            labels += [("priors", prior.address, 0) for _, prior in self.priors]
        return parts, labels

    @staticmethod
    def flatten(parts) -> np.ndarray:
        pieces = [v for trial in parts.values() if isinstance(trial, dict) for v in trial.values()]
        return np.concatenate(pieces + [parts["_priors"]])

    def evaluate(self, u):
        key = np.asarray(u, dtype=float).tobytes()
        if key not in self.cache:
            tables = self.simulate([u])[0]
            parts, labels = self.residual_parts(u, tables)
            vector = self.flatten(parts)
            self.cache = {k: v for k, v in self.cache.items() if k == key}   # keep the cache small
            self.cache[key] = (tables, parts, labels, vector)
            self.n_evaluations += 1
            cost = 0.5 * float(vector @ vector)
            self.best = min(self.best, cost)
            self.history.append((self.n_evaluations, cost, self.best, time.perf_counter() - self.started))
        return self.cache[key]

    def fun(self, u):
        return self.evaluate(u)[3]

    def jac(self, u):
        u = np.asarray(u, dtype=float)
        base_tables, _, _, base = self.evaluate(u)
        steps, perturbed = [], []
        for j in range(len(u)):
            h = self.diff_step if u[j] + self.diff_step <= 1.0 else -self.diff_step
            moved = u.copy()
            moved[j] += h
            steps.append(h)
            perturbed.append(moved)
        model_columns = [j for j, p in enumerate(self.free) if not p.is_time_shift]
        replay = [None if cell is None else cell[2] for cell in base_tables]
        simulated = self.simulate([perturbed[j] for j in model_columns], replay=replay)
        tables = {j: simulated[k] for k, j in enumerate(model_columns)}
        jacobian = np.zeros((len(base), len(u)))
        for j in range(len(u)):
            parts, _ = self.residual_parts(perturbed[j], tables.get(j, base_tables), labelled=False)
            jacobian[:, j] = (self.flatten(parts) - base) / steps[j]
        self.n_jacobians += 1
        if self.progress is not None:
            self.progress(f"iteration {self.n_jacobians}: best cost {self.best:.6g}, "
                          f"{self.n_evaluations} evaluations, {time.perf_counter() - self.started:.1f} s")
        return jacobian


def fit(params, /, *, free, trials, objective: Objective, max_evaluations: int = 40,
        diff_step: float = DEFAULT_DIFF_STEP, tolerance: float = 1e-6, threads: int | None = None,
        progress=None) -> FitResult:
    """Fit ``free`` (FreeParameters: model addresses, tied addresses and
    time-shift nuisances) of ``params`` (ModelParameters) to ``trials``
    (TrialData, each simulated from its own touchdown state) under
    ``objective``. Bounded and deterministic; at most ``max_evaluations``
    residual evaluations (each one simulation per trial) plus one batched
    Jacobian per iteration. ``tolerance``: least_squares ftol and xtol.
    ``progress``: a callable taking one line (iteration, best cost, time).
    """
    free = list(free)
    trials = list(trials)
    if not trials:
        raise InputError(None, "trials", "at least one landing trial to fit", "none")
    if not free:
        raise InputError(None, "free", "at least one free parameter", "none")
    if len({p.address for p in free}) != len(free):
        raise InputError(None, "free", "each address once", [p.address for p in free])
    problem = _Problem(params, free, trials, objective, diff_step=diff_step, threads=threads, progress=progress)
    u0 = np.array([p.to_unit(problem.start[p.address]) for p in free])
    if np.any(u0 < -1e-12) or np.any(u0 > 1 + 1e-12):
        outside = [p.address for p, u in zip(free, u0) if not -1e-12 <= u <= 1 + 1e-12]
        raise InputError(None, "free", "starting values inside their bounds", ", ".join(outside))
    u0 = np.clip(u0, 1e-6, 1 - 1e-6)
    problem.reference_sizes = {}
    tables0, parts0, _, r0 = problem.evaluate(u0)
    for trial in trials:
        if trial.name not in parts0:
            continue
        problem.reference_sizes[trial.name] = {k: len(v) for k, v in parts0[trial.name].items()}
    if any(cell is None for cell in tables0):
        raise InputError(None, "start", "a starting parameter set that integrates for every trial",
                         f"failed for {[t.name for t, c in zip(trials, tables0) if c is None]}")
    cost_start = 0.5 * float(r0 @ r0)
    solution = least_squares(problem.fun, u0, jac=problem.jac, bounds=(0.0, 1.0), method="trf",
                             x_scale=1.0, max_nfev=max_evaluations, ftol=tolerance, xtol=tolerance,
                             gtol=tolerance)
    u = solution.x
    _, parts, labels, vector = problem.evaluate(u)
    jacobian_unit = problem.jac(u)
    widths = np.array([p.unit_width for p in free])
    values = problem.values(u)
    fitted = updated(problem.params, values=problem.model_values(u))
    return FitResult(params=fitted, values={p.address: values[p.address] for p in free},
                     start=dict(problem.start), free=free, residuals=parts, labels=labels,
                     jacobian=jacobian_unit / widths, cost_start=cost_start, cost=0.5 * float(vector @ vector),
                     history=problem.history, n_evaluations=problem.n_evaluations,
                     n_jacobians=problem.n_jacobians, failures=problem.failures,
                     seconds=time.perf_counter() - problem.started, message=str(solution.message),
                     success=bool(solution.success))
