"""The project's command lines, run in this process: the same argument parsing, dispatch and error
handling as `python -m pipeline` (pipeline.cli.main) and `python -m model` (model.cli.main), without a
new interpreter importing numpy, scipy, pandas and the compiled model for every call (about 2 s each).
Tests of the entry point itself (the console script, the exit status a shell sees) keep a real
subprocess."""
from __future__ import annotations

import contextlib
import io
import subprocess
import sys


def run_in_process(module: str, *args) -> subprocess.CompletedProcess:
    """`python -m MODULE ARGS` in this process: returncode, stdout and stderr as subprocess.run gives them."""
    from importlib import import_module

    main = import_module(f"{module}.cli").main
    argv = [str(arg) for arg in args]
    stdout, stderr = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(stdout), contextlib.redirect_stderr(stderr):
        try:
            code = main(argv)
        except SystemExit as exit_:          # argparse's usage errors
            code = exit_.code if isinstance(exit_.code, int) else 2
    return subprocess.CompletedProcess([sys.executable, "-m", module, *argv], code,
                                       stdout.getvalue(), stderr.getvalue())


def run_pipeline(*args) -> subprocess.CompletedProcess:
    return run_in_process("pipeline", *args)


def run_model(*args) -> subprocess.CompletedProcess:
    return run_in_process("model", *args)
