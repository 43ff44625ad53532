"""Small checks shared by the parameter parser and the component parsers.

Each returns the cleaned value or raises :class:`ParameterError` naming the
dotted parameter path, so a typo or a bad number is reported in one line.
"""
from __future__ import annotations

import math
import re
from collections.abc import Mapping

from model.errors import ParameterError


def mapping(value, path: str) -> Mapping:
    if not isinstance(value, Mapping):
        raise ParameterError(path, "a mapping", type(value).__name__)
    return value


def only_keys(value: Mapping, path: str, allowed, required=()) -> None:
    """Reject unknown keys (typos) and missing required ones."""
    for key in value:
        if key not in allowed:
            raise ParameterError(f"{path}.{key}" if path else str(key),
                                 f"one of the keys {sorted(allowed)}", "an unknown key")
    for key in required:
        if key not in value:
            raise ParameterError(f"{path}.{key}" if path else key, "a value", "nothing (missing)")


def number(value, path: str, *, sign: str = "any") -> float:
    """A finite float; ``sign`` is "any", "positive" or "non-negative"."""
    if type(value) is float and math.isfinite(value) and (
            sign == "any" or value > 0.0 or (sign == "non-negative" and value == 0.0)):
        return value                   # the common case, first: a parse checks hundreds of numbers
    description = {"any": "a finite number", "positive": "a positive number",
                   "non-negative": "a non-negative number"}[sign]
    if isinstance(value, str):
        # PyYAML reads 2.0e5 as a float but 2e5 as a string (YAML 1.1): accept both.
        try:
            value = float(value)
        except ValueError:
            raise ParameterError(path, description, repr(value)) from None
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise ParameterError(path, description, repr(value))
    result = float(value)
    if not math.isfinite(result):
        raise ParameterError(path, description, value)
    if sign == "positive" and not result > 0.0:
        raise ParameterError(path, description, value)
    if sign == "non-negative" and result < 0.0:
        raise ParameterError(path, description, value)
    return result


def optional_number(value, path: str, *, sign: str = "any"):
    return None if value is None else number(value, path, sign=sign)


def pair(value, path: str) -> tuple[float, float]:
    """Two finite numbers, e.g. a point ``[along_m, transverse_m]`` in a body frame."""
    if not isinstance(value, (list, tuple)) or len(value) != 2:
        raise ParameterError(path, "a list of two numbers", repr(value))
    return (number(value[0], f"{path}[0]"), number(value[1], f"{path}[1]"))


_IDENTIFIER = re.compile(r"[a-z][a-z0-9_]*\Z")


def identifier(value, path: str) -> str:
    """A name that becomes part of result column names: lower case, digits, underscores."""
    if not isinstance(value, str) or not _IDENTIFIER.match(value):
        raise ParameterError(path, "a name of lower-case letters, digits and underscores", repr(value))
    return value


def named_entries(value, path: str, what: str, *, empty_ok: bool = False) -> Mapping:
    """A mapping (non-empty unless ``empty_ok``) whose keys are names (``identifier``), e.g. bodies by name."""
    value = mapping(value, path)
    if not value and not empty_ok:
        raise ParameterError(path, f"at least one {what}", "none")
    for name in value:
        identifier(name, f"{path}.{name}")
    return value
