"""Read and validate ``raw/<subject>/subject.yaml`` and ``config/config.yaml``.

Validation uses the JSON schemas in ``workflow/schemas``; every failure becomes
one :class:`~pipeline.errors.InputError` line naming the file and the key.
"""
from __future__ import annotations

import math
import re
from pathlib import Path

import jsonschema

from pipeline.adapters import files
from pipeline.adapters.files import read_yaml
from pipeline.errors import InputError
from pipeline.options import subject_options_schema

SCHEMA_DIR = Path(__file__).resolve().parents[2] / "workflow" / "schemas"


# each schema pattern in words (a regular expression is no message for a person)
PATTERN_WORDS = {
    "^[A-Za-z0-9][A-Za-z0-9_-]*$": "a name of letters, digits, '_' and '-' that starts with a letter or digit",
    "^(?!.*\\.\\.)[A-Za-z0-9_][A-Za-z0-9_./ -]*$":
        "a file name inside the subject folder (letters, digits, '_', '-', '.', '/', ' '; no '..')",
    "^[+-][xyz]$": "a signed lab axis (+x, -x, +y, -y, +z or -z)",
}


def _shown(value):
    """A value as the file holds it: text in quotes, so "82" (text) is not read as 82."""
    return f'"{value}"' if isinstance(value, str) else value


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
        return field, PATTERN_WORDS.get(error.validator_value, f"text matching {error.validator_value}"), \
            _shown(error.instance)
    if error.validator == "type":
        return field, f"a {error.validator_value}", _shown(error.instance)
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


def _refuse_non_finite(value, file, path=(), seen=None):
    """YAML's .nan and .inf are numbers to jsonschema (nan > 0 is simply False,
    so no bound ever fails), so they are refused here, naming the key. Each
    mapping and list is walked once: a document from a loader that keeps aliases
    (Snakemake's, for the config) shares them, and a nest of aliases walked as a
    tree would take exponential time."""
    seen = set() if seen is None else seen
    if isinstance(value, (dict, list)):
        if id(value) in seen:
            return
        seen.add(id(value))
    if isinstance(value, dict):
        for key, item in value.items():
            _refuse_non_finite(item, file, (*path, key), seen)
    elif isinstance(value, list):
        for index, item in enumerate(value):
            _refuse_non_finite(item, file, (*path, index), seen)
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


def trial_files(folder, entry, key) -> list:
    """The files of one trial's ``key`` (markers, forces, video) in ``folder``;
    for forces, an OpenSim ExternalLoads ``.xml`` brings the data file it names
    (a file the trial reads, so a workflow input)."""
    from pipeline.readers.external_loads import declared_data_file

    value = entry.get(key, [])
    named = [Path(folder) / name for name in ([value] if isinstance(value, str) else list(value))]
    data = [declared_data_file(file) for file in named
            if key == "forces" and file.suffix.lower() == ".xml" and file.is_file()]
    return named + data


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
            for file in trial_files(folder, entry, key):
                name = file.relative_to(folder).as_posix() if file.is_relative_to(folder) else str(file)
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


def check_distinct_recordings(path, document) -> None:
    """No two trials name the same recording (a file, or a copy of it byte for byte):
    two takes of a movement never agree to the last bit, and a trial held out to
    test a fit on its own data would report the fit's own error."""
    folder = Path(path).parent
    seen = {}                    # (key, size) -> [(trial, name)]
    for trial, entry in document.get("trials", {}).items():
        for key in FILE_KEYS:
            value = entry.get(key, [])
            for name in [value] if isinstance(value, str) else list(value):
                seen.setdefault((key, (folder / name).stat().st_size), []).append((trial, name))
    for (key, _), named in seen.items():
        if len({trial for trial, _ in named}) < 2:
            continue             # only files of equal size can be equal: hash just those
        by_digest = {}
        for trial, name in named:
            digest = files.sha256_of(folder / name)
            earlier = by_digest.setdefault(digest, (trial, name))
            if earlier[0] != trial:
                same = "the same file" if earlier[1] == name else f"a byte-for-byte copy of {earlier[1]!r}"
                raise InputError(path, f"trials.{trial}.{key}", f"a recording of its own (each trial is a "
                                 f"separate take)", f"{name!r}, {same} of trial {earlier[0]} (sha256 "
                                 f"{digest[:12]})")


def load_subject(path) -> dict:
    """The validated subject document; its ``subject`` must match the folder
    name, and every file it names must be in the folder (:func:`check_trial_files`)."""
    path = Path(path)
    document = validate(read_yaml(path), schema_name="subject", file=path)
    if document["subject"] != path.parent.name:
        raise InputError(path, "subject", f"the folder name '{path.parent.name}'", document["subject"])
    for trial in document.get("trials", {}):
        check_name(trial, file=path, field=f"trials.{trial}")
    check_trial_files(path, document)
    check_distinct_recordings(path, document)
    check_options(document, path)
    return document


def load_config(path) -> dict:
    return validate(read_yaml(path), schema_name="config", file=path)


# Snakemake takes a wildcard value that ends in one run repeated 20 times or more
# for a rule feeding itself (snakemake.io.PeriodicityDetector, min_repeat=20)
_PERIODIC = re.compile(r"(.+)\1{19,}$")


def check_name(name, *, file, field) -> None:
    """A subject or trial name Snakemake can use as a wildcard value."""
    found = _PERIODIC.search(str(name))
    if found:
        raise InputError(file, field, "a name that does not end in one run of characters repeated 20 times or "
                         "more (Snakemake reads it as a rule that feeds itself)",
                         f"'{name}' ('{found.group(1)}' x {len(found.group(0)) // len(found.group(1))})")


def check_workflow_config(config: dict, *, file) -> None:
    """The subject names are usable wildcard values; the processed and reports
    folders (logs live in the processed one) neither are, contain nor lie inside
    the raw folder: no stage may write under raw/."""
    for index, name in enumerate(config.get("subjects") or []):
        check_name(name, file=file, field=f"subjects.{index}")
    raw = Path(config["raw_dir"]).resolve()
    for key in ("processed_dir", "reports_dir"):
        folder = Path(config[key]).resolve()
        if folder == raw or folder.is_relative_to(raw) or raw.is_relative_to(folder):
            relation = ("is" if folder == raw else "lies inside" if folder.is_relative_to(raw) else "contains")
            raise InputError(file, key, f"a folder apart from raw_dir '{config['raw_dir']}' (recordings are "
                             f"never written to)", f"'{config[key]}', which {relation} it")


def config_origin(field: str, *, configfiles, command_line_files=(), command_line_values=None) -> str:
    """The config file (or ``--config``) whose value of ``field`` (dotted) is the
    one in effect, for an error to name: Snakemake applies ``--config`` values
    last, ``--configfile`` files over the workflow's own (a later one winning)."""
    keys = [part for part in str(field).split(".") if part and part != "<top level>"]

    def holds(document):
        for key in keys[:1]:
            if not isinstance(document, dict) or key not in document:
                return False
        return bool(keys)

    if command_line_values and holds(command_line_values):
        return "--config"
    ordered = [*reversed(list(command_line_files)), *[f for f in configfiles if f not in command_line_files]]
    for name in ordered:
        try:
            if holds(read_yaml(name)):
                return str(name)
        except InputError:
            return str(name)
    return str(ordered[0]) if ordered else "config"
