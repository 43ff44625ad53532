"""The component registry: type name -> parser class, kernel id -> kernel.

Adding a physics component = one new module in this package (a frozen
dataclass deriving from ``packing.Component``, with a ``label`` field,
``from_mapping``/``to_mapping``/``pack``, and a numba ``kernel`` with the
signature in :mod:`model.components.kernel_tools`; ``pack`` declares what it
contributes, see ``packing.PackedComponent``) plus two lines here: its entry in ``COMPONENT_TYPES`` and one branch in
``apply_component`` (and one in ``settle_component`` if its states jump at
events). The equations of motion (model/dynamics.py) only ever call these in
a loop and never change. An observer (a kind in ``OBSERVER_KINDS``, e.g. the
force plate) is dispatched by ``apply_observer`` instead: it runs after every
force component, reads their outputs, integrates its own states and applies
no wrench.

Why a branch and not a table of functions: numba can cache compiled code
that calls known functions, but not code that receives functions as values,
and a cold compile of the integrator takes seconds.
numba's own cache would not notice an edit to a kernel module made after its
callers were compiled; model/_kernel_cache.py keys the cache on all model
sources so it does.
"""
from __future__ import annotations

from numba import njit

from model.components import contact, force_plate, gravity, soft_tissue_coupling, torque_generator
from model.errors import ParameterError
from model.validation import mapping

COMPONENT_TYPES = {
    "torque_generator": torque_generator.TorqueGenerator,
    "soft_tissue_coupling": soft_tissue_coupling.SoftTissueCoupling,
    "contact": contact.Contact,
    "force_plate": force_plate.ForcePlate,
}
OBSERVER_KINDS = (force_plate.KIND,)


def parse_component(value, path: str, *, label: str, plan):
    """Parse one entry of ``components:`` (``label: {type: ..., ...}``) by its ``type``."""
    value = mapping(value, path)
    type_name = value.get("type")
    if type_name not in COMPONENT_TYPES:
        raise ParameterError(f"{path}.type", f"one of {sorted(COMPONENT_TYPES)}", repr(type_name))
    return COMPONENT_TYPES[type_name].from_mapping(value, path, label=label, plan=plan)


@njit(cache=True, error_model="numpy", inline="always")
def apply_component(kind, p, t, pos, vel, xs, wrench, dxs, out):
    """Run the kernel of component ``kind``; returns (energy_j, nonconservative_power_w)."""
    if kind == gravity.KIND:
        return gravity.kernel(p, t, pos, vel, xs, wrench, dxs, out)
    if kind == torque_generator.KIND:
        return torque_generator.kernel(p, t, pos, vel, xs, wrench, dxs, out)
    if kind == soft_tissue_coupling.KIND:
        return soft_tissue_coupling.kernel(p, t, pos, vel, xs, wrench, dxs, out)
    if kind == contact.KIND:
        return contact.kernel(p, t, pos, vel, xs, wrench, dxs, out)
    # An unknown kind means a component was registered after this was compiled
    # (a stale numba cache): fail loudly rather than leave the force out.
    raise ValueError("unknown component kind: stale numba cache? run: python -m model clear-cache")


@njit(cache=True, error_model="numpy", inline="always")
def is_observer(kind):
    return kind == force_plate.KIND


@njit(cache=True, error_model="numpy", inline="always")
def apply_observer(kind, p, t, outputs, xs, dxs, out):
    """Run the observer ``kind``: it reads every component output in ``outputs``
    (written by the force components this call) and writes its own ``out``."""
    if kind == force_plate.KIND:
        force_plate.observe(p, t, outputs, xs, dxs, out)
        return
    raise ValueError("unknown observer kind: stale numba cache? run: python -m model clear-cache")


@njit(cache=True, error_model="numpy", inline="always")
def settle_component(kind, p, pos0, vel0, pos1, vel1, h, xs):
    """Discrete update of a component's own states after an accepted integrator
    step of h [s] from body state (pos0, vel0) to (pos1, vel1): a hybrid event
    the ODE cannot express (a contact's touch point taken afresh at touchdown).
    Returns True if the forces at the step end changed. Other kinds have none."""
    if kind == contact.KIND:
        return contact.settle(p, pos0, vel0, pos1, vel1, h, xs)
    return False
