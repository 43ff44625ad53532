"""Pack a parameter set and variant into the flat arrays the compiled kernels use.

The Python component objects stay the readable source of truth; ``pack``
turns each into a row of numbers once per simulation so the hot loop has no
Python objects (see model/dynamics.py for the array layout).
"""
from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from model.assembly import Assembly, assembly_of
from model.components.gravity import Gravity
from model.components.registry import OBSERVER_KINDS
from model.errors import ParameterError
from model.parameters import ModelParameters


@dataclass(frozen=True)
class PackedModel:
    assembly: Assembly
    arrays: tuple                  # the ``model`` tuple of model/dynamics.py
    y0: np.ndarray                 # initial state
    components: tuple              # the PackedComponents, in kernel order
    output_names: tuple            # names of the component output slots, in order

    @property
    def n_coordinates(self) -> int:
        return self.assembly.n_coordinates

    @property
    def labels(self) -> tuple:
        return tuple(c.label for c in self.components)


def _check_couplings(assembly: Assembly, packed) -> None:
    """Every rider that is not welded is held by exactly one coupling."""
    holders = {}
    for item in packed:
        if item.couples is not None:
            rider = item.couples[1]
            if rider in holders:
                raise ParameterError(f"components.{item.label}", f"at most one coupling per rider ({rider} is "
                                     f"held by {holders[rider]})", "a second one")
            holders[rider] = item.label
    for body in assembly.free:
        if body.name not in holders:
            bone = assembly.params.bodies[body.name].rides_on
            raise ParameterError(f"bodies.{body.name}", f"a component that couples it to {bone} (variant "
                                 f"{assembly.variant} does not weld it)", "none")


def _output_slots(packed) -> dict:
    """Output name -> its index in the kernels' output array (components' outputs in kernel order)."""
    names = [name for item in packed for name in item.outputs]
    return {name: index for index, name in enumerate(names)}


def pack(params: ModelParameters, /, *, variant: str = "wobbling",
         locked_coordinates: tuple = ()) -> PackedModel:
    """Build the arrays for ``variant``; ``locked_coordinates`` names coordinates
    (see Assembly.coordinate_names) held at their initial value (q'' = 0; a test
    and soft-tissue-test convenience, e.g. holding a bone still)."""
    assembly = assembly_of(params, variant)
    packed = [Gravity(params.gravity_m_per_s2).pack(assembly)]
    for component in params.components:
        item = component.pack(assembly)
        if item is not None:
            packed.append(item)
    _check_couplings(assembly, packed)
    plates = [p.label for p in packed if p.measured_ground_force is not None]
    if len(plates) > 1:
        raise ParameterError(f"components.{plates[1]}", f"one component that records the ground force "
                             f"({plates[0]} does)", "a second one")
    # observers read the outputs the force components write in the same call: they go last
    packed = ([p for p in packed if p.kind not in OBSERVER_KINDS] + [p for p in packed if p.kind in OBSERVER_KINDS])
    slots = _output_slots(packed)
    shares = [c.ground_force for c in packed if c.ground_force is not None]
    packed = [replace(p, params=p.params + (float(len(shares)),)
                      + tuple(float(slots[name]) for share in shares for name in share))
              if p.observes_ground_force else p for p in packed]
    width = max(len(p.params) for p in packed)
    params_array = np.zeros((len(packed), width))
    state_start, state_count, out_start, out_count = [], [], [], []
    states, outputs, writer = [], [], {}
    for k, item in enumerate(packed):
        params_array[k, :len(item.params)] = item.params
        state_start.append(len(states))
        state_count.append(len(item.initial_states))
        states.extend(item.initial_states)
        out_start.append(len(outputs))
        out_count.append(len(item.outputs))
        for name in item.outputs:
            if name in writer:
                raise ParameterError(f"components.{item.label}", f"outputs no other component writes ({name} "
                                     f"is written by {writer[name]}: one generator per joint)", "a second one")
            writer[name] = item.label
        outputs.extend(item.outputs)
    locked = np.zeros(assembly.n_coordinates, dtype=np.bool_)
    for name in locked_coordinates:
        if name not in assembly.coordinate_names:
            raise ParameterError("locked_coordinates", f"names from {list(assembly.coordinate_names)}",
                                 repr(name))
        locked[assembly.coordinate_names.index(name)] = True
    chain, free = assembly.chain, assembly.free
    arrays = (np.array([b.mass_kg for b in chain]), np.array([b.moment_of_inertia_kg_m2 for b in chain]),
              assembly.chain_vectors.copy(),
              np.array([b.mass_kg for b in free], dtype=float),
              np.array([b.moment_of_inertia_kg_m2 for b in free], dtype=float),
              np.array([p.kind for p in packed], dtype=np.int64), params_array,
              np.array(state_start, dtype=np.int64), np.array(state_count, dtype=np.int64),
              np.array(out_start, dtype=np.int64), np.array(out_count, dtype=np.int64), locked)
    y0 = np.concatenate([assembly.q0, assembly.qd0, np.array(states, dtype=float), [0.0]])
    return PackedModel(assembly, arrays, y0, tuple(packed), tuple(outputs))
