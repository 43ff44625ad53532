"""Atomic, deterministic file writing and small readers for processed files."""
from __future__ import annotations

import errno
import hashlib
import json
import os
import re
import tempfile
from contextlib import contextmanager
from pathlib import Path

import numpy as np
import pandas as pd
import yaml

from pipeline.errors import InputError

FLOAT_FORMAT = "%.9g"   # enough digits for 1e-9 relative, and byte-identical reruns


@contextmanager
def atomic_path(path, *, suffix: str = ".tmp"):
    """Yield a temporary path beside ``path``; rename onto it only on success.

    suffix: the temporary name's ending (ezc3d appends ".c3d" to any other).
    """
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=suffix, dir=path.parent)
    os.close(fd)
    try:
        yield Path(tmp)
        os.replace(tmp, path)
    except OSError as error:
        Path(tmp).unlink(missing_ok=True)
        if error.errno in (errno.ENOSPC, errno.EDQUOT):
            raise InputError(path, "file", "space to write it", "no space left on device") from None
        raise
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


def write_text(path, text: str) -> None:
    with atomic_path(path) as tmp:
        tmp.write_text(text, encoding="utf-8")


def write_bytes(path, data: bytes) -> None:
    with atomic_path(path) as tmp:
        tmp.write_bytes(data)


def _plain(value):
    """Numpy scalars/arrays and tuples to JSON/YAML-friendly Python values."""
    if isinstance(value, dict):
        return {str(k): _plain(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_plain(v) for v in value]
    if isinstance(value, np.ndarray):
        return _plain(value.tolist())
    if isinstance(value, np.generic):
        value = value.item()
    if isinstance(value, float) and not np.isfinite(value):
        return None
    return value


def write_json(path, data) -> None:
    write_text(path, json.dumps(_plain(data), indent=2, sort_keys=True) + "\n")


def write_yaml(path, data, *, header: str = "") -> None:
    body = yaml.safe_dump(_plain(data), sort_keys=False, default_flow_style=None)
    write_text(path, header + body)


def write_csv(path, table: pd.DataFrame) -> None:
    with atomic_path(path) as tmp:
        table.to_csv(tmp, index=False, float_format=FLOAT_FORMAT, lineterminator="\n")


def write_figure(path, figure) -> None:
    """Save a matplotlib figure without timestamps or version stamps."""
    import matplotlib.pyplot as plt

    fmt = Path(path).suffix.lower().lstrip(".")
    metadata = {"pdf": {"CreationDate": None, "Producer": None, "Creator": None},
                "png": {"Software": None}}.get(fmt, {})
    with atomic_path(path) as tmp:
        figure.savefig(tmp, format=fmt, dpi=120, metadata=metadata)
    plt.close(figure)


def read_json(path):
    with open(path, encoding="utf-8") as handle:
        return json.load(handle)


class _Refused(yaml.YAMLError):
    """A construct the strict loader refuses: (field, expected, got) for the InputError."""

    def __init__(self, field, expected, got):
        super().__init__(f"{field}: {got}")
        self.parts = (field, expected, got)


_SEXAGESIMAL = re.compile(r"^[-+]?[0-9][0-9_]*(?::[0-5]?[0-9])+(?:\.[0-9_]*)?$")


class StrictLoader(yaml.SafeLoader):
    """PyYAML's safe loader without three YAML 1.1 surprises of a hand-written
    file: a key given twice (PyYAML keeps the last one silently), aliases (``*a``:
    a kilobyte of nested aliases expands exponentially, and no file we read needs
    them) and base-60 numbers (``1:22`` read as 82)."""

    def compose_node(self, parent, index):
        if self.check_event(yaml.AliasEvent):
            event = self.peek_event()
            raise _Refused(f"line {event.start_mark.line + 1}", "no YAML aliases (write each value out)",
                           f"the alias *{event.anchor}")
        return super().compose_node(parent, index)

    def construct_mapping(self, node, deep=False):
        first_line = {}
        for key_node, _ in node.value:
            key = self.construct_object(key_node, deep=True)
            if key in first_line:
                raise _Refused(f"{key} (line {key_node.start_mark.line + 1})",
                               "each key once in its mapping (the last one would silently win)",
                               f"a second '{key}' (the first at line {first_line[key]})")
            first_line[key] = key_node.start_mark.line + 1
        return super().construct_mapping(node, deep=deep)

    def construct_yaml_int(self, node):
        return self._not_base_60(node) or super().construct_yaml_int(node)

    def construct_yaml_float(self, node):
        return self._not_base_60(node) or super().construct_yaml_float(node)

    def _not_base_60(self, node):
        """A plain ``1:22`` stays the text it is (the schema then asks for a number)."""
        return node.value if _SEXAGESIMAL.match(node.value) else None


StrictLoader.add_constructor("tag:yaml.org,2002:int", StrictLoader.construct_yaml_int)
StrictLoader.add_constructor("tag:yaml.org,2002:float", StrictLoader.construct_yaml_float)


def load_yaml_text(text, *, file):
    """YAML text to a Python object with :class:`StrictLoader`; its refusals and
    syntax errors are one InputError naming ``file``."""
    try:
        return yaml.load(text, Loader=StrictLoader)
    except _Refused as error:
        raise InputError(file, *error.parts) from None
    except yaml.YAMLError as error:
        mark = getattr(error, "problem_mark", None)
        where = f"line {mark.line + 1}" if mark else "YAML"
        raise InputError(file, where, "valid YAML", getattr(error, "problem", None)) from None


def read_yaml(path):
    """YAML file to a Python object (:func:`load_yaml_text`); every way the file
    can fail to be readable YAML text (missing, a folder, no permission, not
    UTF-8, bad syntax, a duplicate key, an alias) is one InputError."""
    try:
        with open(path, encoding="utf-8") as handle:
            text = handle.read()
    except FileNotFoundError:
        raise InputError(path, "file", "an existing file", "no such file") from None
    except IsADirectoryError:
        raise InputError(path, "file", "a YAML file", "a directory") from None
    except PermissionError:
        raise InputError(path, "file", "a readable file", "permission denied") from None
    except UnicodeDecodeError as error:
        raise InputError(path, "file", "UTF-8 text", f"byte {error.object[error.start]:#04x} at offset "
                         f"{error.start} (a binary file, or another encoding)") from None
    return load_yaml_text(text, file=path)


def read_csv(path) -> pd.DataFrame:
    return pd.read_csv(path)


def sha256_of(path) -> str:
    digest = hashlib.sha256()
    with open(path, "rb") as handle:
        for block in iter(lambda: handle.read(1 << 20), b""):
            digest.update(block)
    return digest.hexdigest()


def write_pdf(path, figures, /, *, metadata: dict | None = None, outline=()) -> None:
    """Matplotlib figures as the pages of one PDF, byte-identical on reruns: no
    creation date or producer stamp, TrueType fonts embedded (pdf.fonttype 42) so
    the text stays extractable; ``outline``: (title, 0-based page) bookmarks
    (pipeline.report.outline)."""
    import matplotlib
    from matplotlib.backends.backend_pdf import PdfPages

    from pipeline.report.outline import add_outline

    info = {"CreationDate": None, "ModDate": None, "Producer": None, "Creator": "wobblingmass", **(metadata or {})}
    umask = os.umask(0)
    os.umask(umask)
    with matplotlib.rc_context({"pdf.fonttype": 42}), atomic_path(path) as tmp:
        with PdfPages(tmp, metadata=info) as pdf:
            for figure in figures:
                pdf.savefig(figure)
        if outline:
            Path(tmp).write_bytes(add_outline(Path(tmp).read_bytes(), outline))
        os.chmod(tmp, 0o666 & ~umask)      # a report is for reading: not mkstemp's owner-only mode
