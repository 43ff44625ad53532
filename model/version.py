"""The installed distribution's version, for ``--version`` on the command lines
(``python -m model``, ``python -m pipeline`` and the ``wobblingmass`` console command)."""
from __future__ import annotations

DISTRIBUTION = "wobblingmass"         # [project] name in pyproject.toml


def package_version() -> str:
    """The version pyproject.toml gave the installed package, or a plain statement that the
    code runs from a source tree without being installed."""
    from importlib.metadata import PackageNotFoundError, version

    try:
        return version(DISTRIBUTION)
    except PackageNotFoundError:
        return "unknown (run from a source tree, not installed)"


def add_version_option(parser, /):
    """``--version`` on an argparse parser: prints '<distribution> <version>' and exits 0."""
    parser.add_argument("--version", action="version", version=f"{DISTRIBUTION} {package_version()}",
                        help="print the version and exit")
    return parser
