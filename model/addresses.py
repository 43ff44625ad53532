"""Parameters by address: ``heel.normal.a``, ``trunk_coupling.axial.k1_n_per_m``,
``shank_soft.mass_kg``, ``initial.angles_deg.foot``, ``gravity_m_per_s2``.

The first dotted token is a body name, a component label or a top-level key
(one namespace, checked by the parser); list elements are ``[i]``, as in error
paths. Values are in file units. An address names a label, never a position,
so it stays valid when other components are added or removed. The fit and
diagnosis stages read and set parameters only through these three functions.
"""
from __future__ import annotations

import difflib
import re
from collections.abc import Mapping
from dataclasses import replace
from functools import lru_cache

from model.errors import ParameterError
from model.parameters import ModelParameters, parse_parameters

_TOKEN = re.compile(r"\[(\d+)\]|([^.\[\]]+)")
_LABELLED = ("bodies", "components")      # their keys are addressed without the prefix
_ADDRESS = re.compile(r"[A-Za-z0-9_]+(?:\.[A-Za-z0-9_]+|\[\d+\])*\Z")
_MISSING = object()


def _keys(address: str) -> list:
    return [int(index) if index else name for index, name in _TOKEN.findall(address)]


@lru_cache(maxsize=4096)
def _address_keys(address) -> tuple | None:
    """The keys of a well-formed address, else None (cached: a fit sets the same few addresses
    thousands of times)."""
    return tuple(_keys(address)) if isinstance(address, str) and _ADDRESS.match(address) else None


def _leaves(node, prefix: str):
    if isinstance(node, Mapping):
        for key, value in node.items():
            yield from _leaves(value, f"{prefix}.{key}" if prefix else str(key))
    elif isinstance(node, list):
        for i, value in enumerate(node):
            yield from _leaves(value, f"{prefix}[{i}]")
    else:
        yield prefix, node


def _all_leaves(mapping: dict):
    for key, value in mapping.items():
        if key in _LABELLED:
            yield from _leaves(value, "")
        else:
            yield from _leaves(value, key)


def parameter_addresses(params: ModelParameters, /) -> list[str]:
    """Every numeric parameter's address, sorted."""
    return sorted(address for address, value in _all_leaves(params.to_mapping())
                  if isinstance(value, (int, float)) and not isinstance(value, bool))


def _child(node, key):
    if isinstance(node, Mapping) and isinstance(key, str):
        return node.get(key, _MISSING)
    if isinstance(node, list) and isinstance(key, int) and key < len(node):
        return node[key]
    return _MISSING


def _locate(mapping: dict, address: str):
    """(container, key) of ``address`` in a to_mapping() tree; ParameterError if there is none."""
    keys = list(_address_keys(address) or [_MISSING]) if isinstance(address, str) else [_MISSING]
    if keys[0] not in mapping:
        keys = [next((c for c in _LABELLED if keys[0] in mapping[c]), _MISSING)] + keys
    parent, node = None, mapping
    for key in keys:
        parent, node = node, _child(node, key)
        if node is _MISSING:
            close = difflib.get_close_matches(str(address), [a for a, _ in _all_leaves(mapping)], n=3)
            hint = f" (close: {', '.join(close)})" if close else ""
            raise ParameterError(str(address), f"an existing parameter address{hint}", "no such parameter")
    if isinstance(node, Mapping):
        raise ParameterError(address, "the address of one value, not of a group of them", "a group")
    return parent, keys[-1]


def parameter_value(params: ModelParameters, address: str, /):
    """The value at ``address``, in file units."""
    node, key = _locate(params.to_mapping(), address)
    return node[key]


def updated(params: ModelParameters, /, *, values: Mapping[str, float]) -> ModelParameters:
    """A copy of ``params`` with values set by address, in file units, e.g.
    ``{"heel.normal.a": 1e10, "shank_soft.mass_kg": 5.0}``. Revalidated (an
    error names the file path, e.g. ``components.heel.normal.a``); an unknown
    address raises ParameterError naming it."""
    labels = {c.label: c for c in params.components}
    firsts = {(_address_keys(a) or (None,))[0] if isinstance(a, str) else None for a in values}
    if values and firsts <= labels.keys():
        return _updated_components(params, values, {label: labels[label] for label in firsts})
    mapping = params.to_mapping()          # a fresh tree each call: safe to edit in place
    for address, value in values.items():
        node, key = _locate(mapping, address)
        node[key] = value
    return parse_parameters(mapping)


def _updated_components(params: ModelParameters, values: Mapping[str, float], touched: dict) -> ModelParameters:
    """``updated`` when every address is in a component: only those components are parsed
    again (a component's parse reads its own entry and the body plan, which is unchanged),
    so a fit's parameter sets cost a tenth of a whole parse; the result is equal to it
    (tests/test_model_parameters.py)."""
    from model.components.registry import parse_component   # components import model.parameters

    tree = {"bodies": {}, "components": {label: c.to_mapping() for label, c in touched.items()}}
    for address, value in values.items():
        node, key = _locate(tree, address)
        node[key] = value
    components = tuple(parse_component(tree["components"][c.label], f"components.{c.label}", label=c.label,
                                       plan=params.plan) if c.label in touched else c
                       for c in params.components)
    return replace(params, components=components)
