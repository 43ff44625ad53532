"""A subject's stage options: the run's config with the subject's own ``options:`` over it.

Every stage option has one home, ``workflow/schemas/config.schema.yaml`` (its meaning, unit and
default; ``pipeline/settings.py`` reads the defaults). A run changes one in ``config/config.yaml``;
one subject changes one in its ``subject.yaml`` under ``options:`` (subjects in shoes, with stiff
heel pads, children), with the same keys, and only for that subject. The workflow passes the
effective value to every command that uses it, and the report prints each with where it came from.
"""
from __future__ import annotations

from pipeline import settings

DEFAULT_SOURCE = "default (workflow/schemas/config.schema.yaml)"


def stage_sections() -> tuple:
    """The config sections that hold stage options (forces, markers, ..., diagnosis)."""
    properties = settings.config_schema()["properties"]
    return tuple(name for name, entry in properties.items() if entry.get("type") == "object")


def subject_options_schema() -> dict:
    """The schema of ``options:`` in subject.yaml: the config's stage sections, without defaults
    (only what the subject sets is kept), unknown keys refused as in the config."""
    properties = settings.config_schema()["properties"]
    return {"type": "object", "additionalProperties": False,
            "properties": {name: _without_defaults(properties[name]) for name in stage_sections()}}


def _without_defaults(schema):
    if isinstance(schema, dict):
        return {key: _without_defaults(value) for key, value in schema.items() if key != "default"}
    if isinstance(schema, list):
        return [_without_defaults(item) for item in schema]
    return schema


def effective(config: dict, subject_options: dict | None) -> dict:
    """The config (defaults filled in) with the subject's options over it, key by key within each
    stage section."""
    subject_options = subject_options or {}
    out = dict(config)
    for section in stage_sections():
        out[section] = {**config.get(section, {}), **subject_options.get(section, {})}
    return out


def sources(user_config: dict, subject_options: dict | None, *, config_file: str, subject_file: str) -> dict:
    """``section.key`` -> where its effective value came from: the subject's options, the config
    file (what the user set, before defaults were filled in), else the schema's default."""
    subject_options = subject_options or {}
    out = {}
    for section in stage_sections():
        keys = settings.config_schema()["properties"][section].get("properties", {})
        for key in keys:
            if key in subject_options.get(section, {}):
                out[f"{section}.{key}"] = f"{subject_file} options:"
            elif key in (user_config.get(section) or {}):
                out[f"{section}.{key}"] = str(config_file)
            else:
                out[f"{section}.{key}"] = DEFAULT_SOURCE
    return out
