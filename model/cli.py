"""Command line: ``python -m model simulate PARAMS --variant wobbling --duration-ms 100 --out FILE.csv``
(``--initial FILE.yaml``: a file holding an ``initial:`` mapping, the touchdown
state used instead of the parameter file's). ``python -m model library
--markdown`` prints the candidate physics library's generated page section
(docs/physics-library.md).

Bad input prints one line (``file: parameter: expected ..., got ...``) and exits 2.
A simulation that ran but is flagged (integration failure, over-compression)
is still written, its flags are printed to stderr, and the exit status is 1.
"""
from __future__ import annotations

import argparse
import math
import sys

from model.errors import InputError
from model.version import add_version_option

# A landing's contact lasts well under 0.5 s (the seed simulates 100 ms); 10 s
# leaves room for a settle and still stops a typo (1e9 ms) before it exhausts memory.
MAX_DURATION_MS = 10_000.0
# Memory per output sample: the result table alone is ~600 B (74 float columns,
# measured on the seed set), and the integrator output, observables and CSV text
# come on top; x3 is our ESTIMATE. Runs whose estimate exceeds the budget stop.
BYTES_PER_OUTPUT_ROW = 2_000
MEMORY_BUDGET_BYTES = 2 * 2 ** 30
# Lowest output rate [Hz]: a sample every 10 ms at least, as a landing's impact
# peak comes 5-40 ms after touchdown (1 Hz over 100 ms is a single row at
# touchdown, where the force is 0 N). ESTIMATE.
MIN_RATE_HZ = 100.0


def check_run_size(duration_ms: float, rate_hz: float) -> None:
    """--duration-ms and --rate-hz inside their bounds and the memory estimate
    inside the budget; errors name the option the user typed."""
    if not (math.isfinite(duration_ms) and 0.0 < duration_ms <= MAX_DURATION_MS):
        raise InputError("command line", "--duration-ms", f"a duration above 0 and at most "
                         f"{MAX_DURATION_MS:g} ms", f"{duration_ms:g} ms")
    if not (math.isfinite(rate_hz) and rate_hz > 0.0):
        raise InputError("command line", "--rate-hz", "a positive output rate [Hz]", f"{rate_hz:g} Hz")
    rows = duration_ms / 1e3 * rate_hz + 1
    if rate_hz < MIN_RATE_HZ:
        raise InputError("command line", "--rate-hz", f"an output rate of at least {MIN_RATE_HZ:g} Hz (a sample "
                         "every 10 ms: the impact peak comes 5-40 ms after touchdown)", f"{rate_hz:g} Hz")
    estimate = rows * BYTES_PER_OUTPUT_ROW
    if estimate > MEMORY_BUDGET_BYTES:
        raise InputError("command line", "--rate-hz", f"at most {MEMORY_BUDGET_BYTES / 2 ** 30:g} GiB of "
                         f"output (about {BYTES_PER_OUTPUT_ROW} B per sample)",
                         f"{rows:.3g} samples for {duration_ms:g} ms at {rate_hz:g} Hz, about "
                         f"{estimate / 2 ** 30:.3g} GiB")


def _parser() -> argparse.ArgumentParser:
    parser = add_version_option(argparse.ArgumentParser(prog="python -m model", description=__doc__.splitlines()[0]))
    commands = parser.add_subparsers(dest="command", required=True)
    run = commands.add_parser("simulate", help="simulate a drop landing and write the result table")
    run.add_argument("params", help="parameter file (YAML or JSON, docs/model-parameters.md)")
    run.add_argument("--variant", default="wobbling", help="a variant of the parameter file (default wobbling)")
    run.add_argument("--initial", help="YAML/JSON file with an initial: mapping (touchdown state)")
    run.add_argument("--duration-ms", type=float, default=100.0, help="simulated time after touchdown [ms]")
    run.add_argument("--rate-hz", type=float, default=1200.0, help="output sample rate [Hz]")
    run.add_argument("--out", required=True, help="output CSV file")
    library = commands.add_parser("library", help="the candidate physics library (model/library/)")
    library.add_argument("--markdown", action="store_true", required=True,
                         help="print the generated section of docs/physics-library.md (parameters and "
                              "signatures measured now)")
    commands.add_parser("clear-cache", help="delete the compiled numba kernels of the model package "
                                            "(rarely needed: an edit to model/ already starts a fresh "
                                            "cache; the next run recompiles, ~25 s)")
    for subcommand in commands.choices.values():
        add_version_option(subcommand)
    return parser


def main(argv=None) -> int:
    args = _parser().parse_args(argv)
    if args.command == "clear-cache":
        from model.files import clear_numba_cache
        print(f"removed {clear_numba_cache()} cached kernel files")
        return 0
    if args.command == "library":
        from model.library.report import markdown
        print(markdown())
        return 0
    from model.files import check_output_path, read_initial_file, read_parameter_file, write_table_atomically
    from model.simulation import simulate
    try:
        check_run_size(args.duration_ms, args.rate_hz)
        check_output_path(args.out)             # before the simulation, not after it
        params = read_parameter_file(args.params)
        if args.initial is not None:
            params = read_initial_file(args.initial, params)
        result = simulate(params, variant=args.variant, duration_s=args.duration_ms / 1000.0,
                          output_rate_hz=args.rate_hz)
    except InputError as error:
        if error.file == "<input>":         # the simulation's error: a value of the parameter file
            error = error.with_file(args.params)
        print(f"error: {error}", file=sys.stderr)
        return 2
    write_table_atomically(result.table, args.out)
    flags = list(result.flags)
    if not result.table["grf_y_n"].max() > 0.0:
        flags.append(f"no ground contact: the vertical GRF is 0 N over all {args.duration_ms:g} ms (the touchdown "
                     "state does not bring the feet onto the ground)")
    for flag in flags:
        print(f"flag: {flag}", file=sys.stderr)
    return 0 if not flags else 1
