"""Where numba keeps the model's compiled kernels: a folder named by a hash of
the model's source files.

numba checks a cached function against its own source file only, so after an
edit to a kernel that another module's kernel calls, it would silently reuse
stale machine code. Keying the cache folder on every ``model/**/*.py`` makes
any edit start a fresh cache (one recompile), and stale folders are removed.
The candidate physics library (``model/library/``) compiles nothing: editing an
extension or its written signature does not cost a recompile.
This must run before the first ``@njit(cache=True, error_model="numpy")`` is applied. It does not
import numba itself (numba reads the variable when it is imported), so that
``import model.errors`` stays cheap for the pipeline.

:func:`announce_compile` says, once per process and only when the cache holds
no compiled copy of the kernel about to run, that the next half minute is
compilation, not a hang.
"""
from __future__ import annotations

import hashlib
import os
import shutil
import sys
from pathlib import Path

PACKAGE = Path(__file__).resolve().parent
CACHE_ROOT = PACKAGE / "__pycache__" / "kernels"


def source_digest() -> str:
    digest = hashlib.sha256()
    for path in sorted(PACKAGE.rglob("*.py")):
        if path.relative_to(PACKAGE).parts[0] == "library":
            continue
        digest.update(path.relative_to(PACKAGE).as_posix().encode() + b"\0" + path.read_bytes())
    return digest.hexdigest()[:16]


def use_source_keyed_cache() -> Path:
    """Point numba at CACHE_ROOT/<digest>, unless the user chose NUMBA_CACHE_DIR."""
    if "NUMBA_CACHE_DIR" in os.environ and not os.environ["NUMBA_CACHE_DIR"].startswith(str(CACHE_ROOT)):
        return Path(os.environ["NUMBA_CACHE_DIR"])
    folder = CACHE_ROOT / source_digest()
    if CACHE_ROOT.is_dir():
        for stale in CACHE_ROOT.iterdir():
            if stale != folder:
                shutil.rmtree(stale, ignore_errors=True)
    os.environ["NUMBA_CACHE_DIR"] = str(folder)
    if "numba" in sys.modules:                 # imported before us: make it read the variable again
        from numba.core import config

        config.reload_config()
    return folder


COMPILE_MESSAGE = "compiling the model (once, about 25 s)"
_announced = False


def cache_holds(kernel) -> bool:
    """Whether numba's cache folder holds an index for ``kernel`` (a numba dispatcher): numba
    names it ``<module>.<function>-<line>.py<version>.nbi``."""
    folder = Path(os.environ.get("NUMBA_CACHE_DIR") or PACKAGE / "__pycache__")
    name = getattr(kernel, "__name__", "")
    return folder.is_dir() and any(f".{name}-" in path.name for path in folder.rglob("*.nbi"))


def announce_compile(kernel, *, stream=None) -> bool:
    """Print COMPILE_MESSAGE on stderr (or ``stream``) once per process when ``kernel`` is neither
    compiled in this process nor in the cache; returns whether it printed."""
    global _announced
    if _announced or getattr(kernel, "signatures", None) or cache_holds(kernel):
        return False
    _announced = True
    print(COMPILE_MESSAGE, file=stream or sys.stderr, flush=True)
    return True
