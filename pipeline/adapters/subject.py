"""Read and validate ``raw/<subject>/subject.yaml`` and ``config/config.yaml``.

Validation uses the JSON schemas in ``workflow/schemas``; every failure becomes
one :class:`~pipeline.errors.InputError` line naming the file and the key.
"""
from __future__ import annotations

import math
from pathlib import Path

import jsonschema

from pipeline.adapters.files import read_yaml
from pipeline.errors import InputError
from pipeline.options import subject_options_schema

SCHEMA_DIR = Path(__file__).resolve().parents[2] / "workflow" / "schemas"


def _dotted(path) -> str:
    return ".".join(str(part) for part in path) or "<top level>"


def _expected(error: jsonschema.ValidationError) -> tuple[str, str, object]:
    """(field, expected, got) in words a person reads, from one schema error."""
    field = _dotted(error.absolute_path)
    if error.validator == "additionalProperties":
        allowed = sorted(error.schema.get("properties", {}))
        extra = sorted(set(error.instance) - set(allowed))
        where = f"{field}." if error.absolute_path else ""
        return f"{where}{extra[0]}", f"one of the known keys ({', '.join(allowed)})", "an unknown key"
    if error.validator == "required":
        missing = error.message.split("'")[1]
        where = f"{field}." if error.absolute_path else ""
        return f"{where}{missing}", "this required key", "nothing"
    if error.validator in ("exclusiveMinimum", "minimum"):
        bound = error.validator_value
        sign = ">" if error.validator == "exclusiveMinimum" else ">="
        return field, f"a number {sign} {bound}", error.instance
    if error.validator in ("minItems", "maxItems"):
        return field, f"{'at least' if error.validator == 'minItems' else 'at most'} {error.validator_value} item(s)", \
            error.instance
    if error.validator == "enum":
        return field, f"one of {error.validator_value}", error.instance
    if error.validator == "pattern":
        return field, "a safe name (letters, digits, '_', '-', '.'; no '..')", error.instance
    if error.validator == "type":
        return field, f"a {error.validator_value}", error.instance
    return field, error.message, None


def validate(document, *, schema_name: str, file) -> dict:
    """Validate against ``workflow/schemas/<schema_name>.schema.yaml``, filling defaults."""
    schema = read_yaml(SCHEMA_DIR / f"{schema_name}.schema.yaml")
    if document is None:
        raise InputError(file, "<top level>", "a YAML mapping", "an empty file")
    if not isinstance(document, dict):
        raise InputError(file, "<top level>", "a YAML mapping", type(document).__name__)
    _refuse_non_finite(document, file)
    validator_class = jsonschema.validators.validator_for(schema)
    errors = sorted(validator_class(schema).iter_errors(document), key=lambda e: list(e.absolute_path))
    _raise_first(errors, file)
    return _with_defaults(document, schema)


def _raise_first(errors, file, prefix: str = "") -> None:
    if errors:
        # the deepest error of the first path is the most specific message
        error = errors[0]
        while error.context:
            error = min(error.context, key=lambda e: -len(e.absolute_path))
        field, expected, got = _expected(error)
        raise InputError(file, prefix + field if field != "<top level>" else prefix.rstrip("."), expected, got)


def check_options(document, file) -> dict:
    """subject.yaml's ``options:`` against the config's stage sections (pipeline.options): an unknown
    or misspelt key is one line naming the file, the key and the known ones; the options as set."""
    options = document.get("options") or {}
    schema = subject_options_schema()
    validator_class = jsonschema.validators.validator_for(schema)
    _raise_first(sorted(validator_class(schema).iter_errors(options), key=lambda e: list(e.absolute_path)),
                 file, prefix="options.")
    return options


def _refuse_non_finite(value, file, path=()):
    """YAML's .nan and .inf are numbers to jsonschema (nan > 0 is simply False,
    so no bound ever fails), so they are refused here, naming the key."""
    if isinstance(value, dict):
        for key, item in value.items():
            _refuse_non_finite(item, file, (*path, key))
    elif isinstance(value, list):
        for index, item in enumerate(value):
            _refuse_non_finite(item, file, (*path, index))
    elif isinstance(value, float) and not math.isfinite(value):
        raise InputError(file, _dotted(path), "a finite number", value)


def _with_defaults(document: dict, schema: dict) -> dict:
    """A copy of ``document`` with the schema's ``default`` values filled in."""
    result = dict(document)
    for key, sub in schema.get("properties", {}).items():
        if key not in result and "default" in sub:
            result[key] = sub["default"]
        if isinstance(result.get(key), dict) and sub.get("type") == "object":
            result[key] = _with_defaults(result[key], sub)
    return result


FILE_KEYS = ("markers", "forces", "video")


def check_trial_files(path, document) -> None:
    """Every file a trial names exists inside the subject folder, and a symlink
    there does not lead outside it.

    Checked when the workflow is parsed: a mistyped name under an already built
    subject would otherwise leave Snakemake with outputs and no input to compare
    them with, and it reused the stale results.
    """
    folder = Path(path).parent
    inside = folder.resolve()
    for trial, entry in document.get("trials", {}).items():
        for key in FILE_KEYS:
            value = entry.get(key, [])
            for name in [value] if isinstance(value, str) else list(value):
                file = folder / name
                field = f"trials.{trial}.{key}"
                if not file.is_file():
                    others = sorted(p.name for p in folder.iterdir() if p.is_file() and p.name != "subject.yaml")
                    raise InputError(path, field, f"an existing file in {folder} (there: "
                                     f"{', '.join(others[:12])}{' ...' if len(others) > 12 else ''})",
                                     f"{name!r}, which does not exist")
                target = file.resolve()
                if not target.is_relative_to(inside):
                    raise InputError(path, field, f"a file inside {folder} (recordings are copied in, "
                                     "so a subject folder is complete on its own)",
                                     f"{name!r}, a link to {target}")


def load_subject(path) -> dict:
    """The validated subject document; its ``subject`` must match the folder
    name, and every file it names must be in the folder (:func:`check_trial_files`)."""
    path = Path(path)
    document = validate(read_yaml(path), schema_name="subject", file=path)
    if document["subject"] != path.parent.name:
        raise InputError(path, "subject", f"the folder name '{path.parent.name}'", document["subject"])
    check_trial_files(path, document)
    check_options(document, path)
    return document


def load_config(path) -> dict:
    return validate(read_yaml(path), schema_name="config", file=path)
