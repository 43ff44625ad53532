"""The truth of a synthetic subject: the project's own model parameter set.

A spec names a base parameter file (the seed subject, model/params/), sets
values by address (``model.updated``: the corrections a spec makes, each
commented there) and adds extensions from the physics library
(``model.library``, docs/physics-library.md), the physics a diagnosis should
find. Everything returned is a plain mapping in the layout of
docs/model-parameters.md, so the answer key holds it as it is.
"""
from __future__ import annotations

from model import parse_parameters, updated
from model.errors import ParameterError
from model.library import ENTRIES
from pipeline.errors import InputError


def truth_parameters(base: dict, /, *, values=None, extensions=None) -> dict:
    """The truth mapping: ``base`` with ``values`` set by address, then each of
    ``extensions`` {name: {parameter: value}} applied in order. Validated; a bad
    address, extension or value is one line naming it."""
    try:
        mapping = updated(parse_parameters(base), values=dict(values or {})).to_mapping()
    except ParameterError as error:
        raise InputError(None, f"truth.values: {error.path}", error.expected, error.got) from None
    for name, settings in (extensions or {}).items():
        if name not in ENTRIES:
            raise InputError(None, f"truth.extensions.{name}", f"one of {sorted(ENTRIES)}", repr(name))
        try:
            mapping = ENTRIES[name].apply(mapping, **(settings or {}))
        except ParameterError as error:
            raise InputError(None, f"truth.extensions.{name}: {error.path}", error.expected, error.got) from None
    return parse_parameters(mapping).to_mapping()
