"""Run the model: ``simulate`` one parameter set, ``simulate_batch`` many.

A result is never silently wrong: integration failure, non-finite values and
every limit a component declares (e.g. heel-pad compression beyond the pad
thickness, checked at every accepted integrator step) end up in
``result.flags`` and make ``result.ok`` False; rows after a failure are NaN.
"""
from __future__ import annotations

import math
import os
from collections.abc import Mapping
from concurrent.futures import ThreadPoolExecutor
from functools import cached_property

import numpy as np

from model._kernel_cache import announce_compile
from model.errors import ParameterError
from model.integrator import STATUS_MESSAGES, integrate, integrate_batch, replay_or_integrate
from model.observables import observe
from model.packed import PackedModel, pack
from model.parameters import ModelParameters, parse_parameters
from model.results_table import build_table, frame_point, summarize

# The accuracy criterion is the tolerance-tenfold test: tightening both tolerances
# tenfold moves the peak GRF by < 0.1 %. benchmarks/step_control.py on the seed's
# three variants and every library extension: at atol 3e-5 the peak moves by at most
# 0.004 % and no output column by more than 0.26 % of its own peak (the heel's small
# friction force; 0.24 % at the former atol 1e-7), in 127-236 steps where atol 1e-7
# took 179-299 (plate dynamics: 736 either way, its resonance sets the step). The
# error against a reference at rtol 1e-10, atol 1e-12 is the same size, and the
# independent formulation (tests/test_independent_formulation.py) agrees within
# 0.26 % of each GRF peak (0.12 % at 1e-7; the test allows 0.5 %). atol 1e-4 would
# take 7 % fewer steps again but puts the horizontal GRF 0.79 % off that formulation.
# Truths a generator makes (pipeline/synthetic, the benchmark's cases) keep
# TRUTH_TOLERANCES, the former defaults, so that the model measuring them is never
# the more accurate.
DEFAULT_RTOL = 1e-5
DEFAULT_ATOL = 3e-5
TRUTH_TOLERANCES = {"rtol": 1e-5, "atol": 1e-7}
# sets per chunk of a batch: the first chunk starts integrating after this many packs (about 0.3 ms
# each), and a chunk's own cost (stacking, the kernel call: about 0.1 ms) is under 1 % of its sets'
# integration (about 2.5 ms each)
PIPELINE_CHUNK = 16


class SimulationResult:
    """Outcome of one simulation.

    ``table``: pandas DataFrame, SI units, one row per output sample (columns in
    model/results_table.py), built on first use; ``ok``: no flags; ``flags``:
    reasons the result must not be trusted; ``variant``; ``params``; ``steps``:
    accepted+rejected integrator steps; ``step_sizes``: the accepted steps [s], which
    ``replay_steps`` of ``simulate`` and ``simulate_batch`` take; ``summary()``: peak values;
    ``pose(body)`` and ``point_trajectory(body, ...)``: any body of the
    parameter set, in every variant.
    """

    def __init__(self, packed: PackedModel, params: ModelParameters, variant: str,
                 t_out: np.ndarray, y_out: np.ndarray, status: int, steps: int, output_max: np.ndarray,
                 observed=None, step_sizes: np.ndarray | None = None):
        self.packed = packed
        self.params = params
        self.variant = variant
        self.time_from_touchdown_s = t_out
        self.states = y_out
        self.steps = int(steps)
        self.step_sizes = np.zeros(0) if step_sizes is None else step_sizes
        self.output_max = output_max
        # every observation (model.observables.observe), or the batch's forces only (its first three)
        self._observed = observe(packed.arrays, t_out, y_out) if observed is None else observed
        self.flags = tuple(self._flags(status))
        self.ok = not self.flags

    @property
    def observed(self) -> tuple:
        """model.observables.observe at every output sample: positions, velocities, component
        outputs, energies, kinetic energy, joint reactions, the top body's residual."""
        if len(self._observed) < 7:
            self._observed = observe(self.packed.arrays, self.time_from_touchdown_s, self.states)
        return self._observed

    @property
    def component_outputs(self) -> np.ndarray:
        """Every component output slot at every output sample (n, slots), named by ``packed.output_names``."""
        return self._observed[2]

    def _flags(self, status: int):
        if status:
            yield STATUS_MESSAGES[status] + f" (results valid up to t = {self._last_finite_time():.4g} s)"
        elif not np.all(np.isfinite(self.states)):
            yield "non-finite values (NaN) in the result"
        for component in self.packed.components:
            for name, maximum, message in component.limits:
                highest = self.output_max[self.packed.output_names.index(name)]
                if highest > maximum:
                    yield f"{message}: {name} reached {highest:.4g} > {maximum:.4g}"

    def _last_finite_time(self) -> float:
        finite = np.all(np.isfinite(self.states), axis=1)
        return float(self.time_from_touchdown_s[finite][-1]) if finite.any() else 0.0

    def pose(self, body: str) -> np.ndarray:
        """COM x, y [m] and angle [rad] of a body of the parameter set at every output sample (n, 3).
        A welded body is its place on the composite that carries it."""
        if body not in self.params.bodies:
            raise ParameterError("body", f"a body, one of {list(self.params.bodies)}", repr(body))
        index, along, transverse = self.packed.assembly.placement[body]
        carrier = self._observed[0][:, index, :]
        return np.column_stack([frame_point(carrier[:, :2], carrier[:, 2], along, transverse), carrier[:, 2]])

    def angle(self, body: str) -> np.ndarray:
        """The angle [rad] of a body at every output sample (n,): ``pose(body)[:, 2]`` without the
        COM, which a fit's residuals never read (a welded body's is its carrier's)."""
        if body not in self.params.bodies:
            raise ParameterError("body", f"a body, one of {list(self.params.bodies)}", repr(body))
        return self._observed[0][:, self.packed.assembly.placement[body][0], 2]

    def point_trajectory(self, body: str, along_m: float, transverse_m: float) -> np.ndarray:
        """Lab x, y [m] of a point given in a body's frame, at every output sample (n, 2)."""
        pose = self.pose(body)
        return frame_point(pose[:, :2], pose[:, 2], along_m, transverse_m)

    @cached_property
    def table(self):
        return build_table(self)

    def summary(self) -> dict:
        """peak_grf_bw, time_of_peak_s, peak torques and vertical joint forces per joint."""
        return summarize(self.table, body_weight_n=self.params.body_weight_n, joints=self.params.plan.joints)


def _as_parameters(params, initial=None) -> ModelParameters:
    if isinstance(params, Mapping):
        params = parse_parameters(params)
    if not isinstance(params, ModelParameters):
        raise ParameterError("params", "ModelParameters or a parameter mapping", type(params).__name__)
    return params if initial is None else params.with_initial(initial)


def _replay_sizes(step_sizes, t_out: np.ndarray) -> np.ndarray:
    """Steps to replay, checked: positive and spanning the output times."""
    sizes = np.ascontiguousarray(step_sizes, dtype=float)
    span = t_out[-1] - t_out[0]
    if sizes.ndim != 1 or not sizes.size or not np.all(sizes > 0) or abs(sizes.sum() - span) > 1e-9 * span:
        raise ParameterError("replay_steps", f"positive step sizes [s] summing to the duration {span:g} s",
                             f"{sizes.size} steps summing to {sizes.sum():g} s")
    return sizes


def _output_times(duration_s: float, output_rate_hz: float) -> np.ndarray:
    if not (isinstance(duration_s, (int, float)) and math.isfinite(duration_s) and duration_s > 0):
        raise ParameterError("duration_s", "a positive number of seconds", duration_s)
    if not (isinstance(output_rate_hz, (int, float)) and math.isfinite(output_rate_hz) and output_rate_hz > 0):
        raise ParameterError("output_rate_hz", "a positive rate [Hz]", output_rate_hz)
    n = int(round(duration_s * output_rate_hz))
    return np.arange(n + 1) / float(output_rate_hz)


def simulate(params, /, *, variant: str = "wobbling", duration_s: float = 0.1,
             output_rate_hz: float = 1200.0, rtol: float = DEFAULT_RTOL, atol: float = DEFAULT_ATOL,
             max_step_s: float = 1e-3, max_steps: int = 200_000,
             locked_coordinates: tuple = (), initial=None, replay_steps=None) -> SimulationResult:
    """Simulate a landing from touchdown (t = 0) for ``duration_s`` [s].

    params: ModelParameters (or a mapping, parsed); variant: one of the
    set's ``variants`` (the seed: "wobbling", "rigid", "rigid_legs");
    output_rate_hz: rate of the result table [Hz]; rtol/atol: integrator
    tolerances (relative, absolute in SI units of the state);
    locked_coordinates: coordinate names held still (testing aid); initial:
    a touchdown state in the layout of the file's ``initial:`` block, used
    instead of it (per-trial touchdowns need no separate parameter files);
    replay_steps: step sizes [s] (another result's ``step_sizes``) to integrate
    with, in order and without step control, instead of adaptive steps (for
    finite differences; where they do not suit this set, it takes steps of its
    own: model.integrator.replay_or_integrate).
    """
    params = _as_parameters(params, initial)
    t_out = _output_times(duration_s, output_rate_hz)
    packed = pack(params, variant=variant, locked_coordinates=tuple(locked_coordinates))
    if replay_steps is None:
        announce_compile(integrate)
        y_out, status, steps, output_max, sizes = integrate(packed.arrays, packed.y0, t_out, float(rtol),
                                                            float(atol), float(max_step_s), int(max_steps))
    else:
        announce_compile(replay_or_integrate)
        y_out, status, steps, output_max, sizes = replay_or_integrate(
            packed.arrays, packed.y0, t_out, _replay_sizes(replay_steps, t_out), float(rtol), float(atol),
            float(max_step_s), int(max_steps))
    return SimulationResult(packed, params, variant, t_out, y_out, int(status), int(steps), output_max,
                            step_sizes=sizes)


def simulate_batch(params_list, /, *, variant: str = "wobbling", duration_s: float = 0.1,
                   output_rate_hz: float = 1200.0, rtol: float = DEFAULT_RTOL,
                   atol: float = DEFAULT_ATOL, max_step_s: float = 1e-3,
                   max_steps: int = 200_000, threads: int | None = None,
                   replay_steps=None, forces_only: bool = False) -> list[SimulationResult]:
    """``simulate`` for many parameter sets, run in parallel threads (default: one per CPU).

    The sets are packed one by one in this thread (Python, on the GIL) while
    the chunks already packed integrate in the pool (the kernel releases the
    GIL), so packing overlaps the integration. Sets with the same structure (same
    components) are stacked and integrated together, in chunks of at most
    ``PIPELINE_CHUNK``; each set's integration is independent of the others
    in its chunk, so the results do not depend on the chunking. Tables are
    built only when a result's ``.table`` is read. ``replay_steps``: one entry per
    set, step sizes [s] to replay (as in ``simulate``) or None for adaptive steps.
    ``forces_only``: the kernel observes the component outputs and body states alone (the
    GRF and the angles a fit reads; the equations of motion are not solved again at each
    output sample), and the rest of a result's observation is made when first read.
    """
    threads = max(1, int(threads or os.cpu_count() or 1))
    t_out = _output_times(duration_s, output_rate_hz)
    params_list = list(params_list)
    if replay_steps is None:
        replay_steps = [None] * len(params_list)
    replay_steps = [None if sizes is None else _replay_sizes(sizes, t_out) for sizes in replay_steps]
    if len(replay_steps) != len(params_list):
        raise ParameterError("replay_steps", f"one entry per parameter set ({len(params_list)})",
                             f"{len(replay_steps)} entries")
    chunk_size = max(1, min(PIPELINE_CHUNK, -(-len(params_list) // threads)))
    sets, packed = [], []

    def run(indices):
        stacked = tuple(np.stack([packed[i].arrays[k] for i in indices])
                        for k in range(len(packed[indices[0]].arrays)))
        y0s = np.stack([packed[i].y0 for i in indices])
        counts = np.array([0 if replay_steps[i] is None else replay_steps[i].size for i in indices])
        steps = np.zeros((len(indices) if counts.any() else 0, counts.max()))
        for row, i in enumerate(indices):
            if counts[row]:
                steps[row, :counts[row]] = replay_steps[i]
        return indices, integrate_batch(stacked, y0s, t_out, float(rtol), float(atol),
                                        float(max_step_s), int(max_steps), steps, counts, bool(forces_only))

    announce_compile(integrate_batch)
    futures, pending = [], {}
    with ThreadPoolExecutor(max_workers=threads) as pool:
        for item in params_list:
            params = _as_parameters(item)
            one = pack(params, variant=variant)
            sets.append(params)
            packed.append(one)
            # same shapes, kinds and states per component (a reflex's lag states exist only when it is on)
            key = tuple(a.shape for a in one.arrays) + (tuple(one.arrays[5]), tuple(one.arrays[8]))
            group = pending.setdefault(key, [])
            group.append(len(packed) - 1)
            if len(group) == chunk_size:
                futures.append(pool.submit(run, pending.pop(key)))
        futures += [pool.submit(run, group) for group in pending.values()]
        results: list = [None] * len(packed)
        for future in futures:
            indices, (y_out, status, steps, observed, output_max, sizes, counts) = future.result()
            for j, i in enumerate(indices):
                results[i] = SimulationResult(packed[i], sets[i], variant, t_out, y_out[j],
                                              int(status[j]), int(steps[j]), output_max[j],
                                              observed=tuple(array[j] for array in
                                                             (observed[:3] if forces_only else observed)),
                                              step_sizes=sizes[j, :counts[j]].copy())
    return results
