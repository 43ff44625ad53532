"""The one-time message before the model's kernels compile: said once per process, and only when
numba's cache holds no compiled copy of the kernel about to run (checked against numba's own
cache files, written when this process compiled or loaded the real kernel)."""
from __future__ import annotations

import io
import os
from pathlib import Path

from model import _kernel_cache
from model._kernel_cache import COMPILE_MESSAGE, announce_compile, cache_holds


class Kernel:           # a numba dispatcher as announce_compile sees it: a name, the signatures compiled here
    def __init__(self, name, signatures=()):
        self.__name__, self.signatures = name, list(signatures)


def test_said_once_when_the_cache_is_empty(tmp_path, monkeypatch):
    monkeypatch.setenv("NUMBA_CACHE_DIR", str(tmp_path))
    monkeypatch.setattr(_kernel_cache, "_announced", False)
    out = io.StringIO()
    assert announce_compile(Kernel("integrate"), stream=out)
    assert not announce_compile(Kernel("integrate_batch"), stream=out)       # once per process
    assert out.getvalue() == COMPILE_MESSAGE + "\n" == "compiling the model (once, about 25 s)\n"


def test_silent_when_the_cache_holds_the_kernel_or_it_is_compiled(tmp_path, monkeypatch):
    monkeypatch.setenv("NUMBA_CACHE_DIR", str(tmp_path))
    monkeypatch.setattr(_kernel_cache, "_announced", False)
    folder = tmp_path / "integrator_abc"
    folder.mkdir()
    (folder / "integrator.integrate-43.py311.nbi").write_bytes(b"")
    out = io.StringIO()
    assert not announce_compile(Kernel("integrate"), stream=out)
    assert not announce_compile(Kernel("step", signatures=["(float64,)"]), stream=out)
    # integrate's index must not stand in for integrate_batch's
    assert announce_compile(Kernel("integrate_batch"), stream=out) and out.getvalue() == COMPILE_MESSAGE + "\n"


def test_the_real_kernels_cache_files_are_recognised():
    from model import simulate
    from model.files import read_parameter_file
    from model.integrator import integrate

    seed = Path(__file__).resolve().parents[1] / "model" / "params" / "pain_challis_2006.yaml"
    simulate(read_parameter_file(seed), duration_s=0.005)
    assert os.environ["NUMBA_CACHE_DIR"] and cache_holds(integrate)     # numba wrote (or had) its index
