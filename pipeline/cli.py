"""``python -m pipeline <command>``: the entry point Snakemake rules and people use.

The same commands are installed as the ``wobblingmass`` console command
(``wobblingmass inspect FILE``). Each command parses its arguments and calls one
adapter; ``--version`` on the command and on every subcommand prints the installed
package's version. Bad input ends in one line on stderr (``error: <file>: <field>:
expected ...``) and exit status 2.
"""
from __future__ import annotations

import argparse
import os
import sys

from model.version import DISTRIBUTION, add_version_option
from pipeline import settings
from pipeline.errors import InputError


def _pair(parser, name, help_text):
    parser.add_argument(name, nargs=2, type=float, metavar=("START", "END"), help=help_text)


def _fit_options(parser):
    """The staged fit's options (config key fit.*): the fit stage takes them, and so does every stage
    that rebuilds the fit's free parameters, bounds and objective (the diagnosis), so both see the
    same ones."""
    parser.add_argument("--grf-windows", nargs="+", type=float,
                        default=[v for w in settings.FIT_GRF_WINDOWS for v in w],
                        help="fit.grf_windows: start_s end_s weight, repeated")
    parser.add_argument("--grf-unit-fraction", type=float, default=settings.FIT_GRF_UNIT_FRACTION,
                        help="fit.grf_unit_fraction")
    parser.add_argument("--angle-tolerance-deg", type=float, default=settings.FIT_ANGLE_TOLERANCE_DEG,
                        help="fit.angle_tolerance_deg")
    parser.add_argument("--angle-track-landings", choices=("forefoot", "always", "never"),
                        default=settings.FIT_ANGLE_TRACK_LANDINGS, help="fit.angle_track_landings")
    parser.add_argument("--own-pad-landings", choices=("forefoot", "always", "never"),
                        default=settings.FIT_OWN_PAD_LANDINGS, help="fit.own_pad_landings")
    parser.add_argument("--activation-landings", choices=("forefoot", "always", "never"),
                        default=settings.FIT_ACTIVATION_LANDINGS, help="fit.activation_landings")
    parser.add_argument("--angle-track-tolerance-deg", type=float, default=settings.FIT_ANGLE_TRACK_TOLERANCE_DEG,
                        help="fit.angle_track_tolerance_deg")
    parser.add_argument("--torque-bound-factor", type=float, default=settings.FIT_TORQUE_BOUND_FACTOR,
                        help="fit.torque_bound_factor")
    parser.add_argument("--coupling-bound-factor", type=float, default=settings.FIT_COUPLING_BOUND_FACTOR,
                        help="fit.coupling_bound_factor")
    parser.add_argument("--pad-bound-factor", type=float, default=settings.FIT_PAD_BOUND_FACTOR,
                        help="fit.pad_bound_factor")
    parser.add_argument("--max-rounds", type=int, default=settings.FIT_MAX_ROUNDS, help="fit.max_rounds")
    parser.add_argument("--max-evaluations", type=int, default=settings.FIT_MAX_EVALUATIONS,
                        help="fit.max_evaluations (the diagnosis: its refit of the base over the span)")


def _report_options(parser):
    parser.add_argument("--inputs", nargs="*", default=None,
                        help="the processed files to read (default: every file present in the folders)")
    parser.add_argument("--config-json", default="{}", help="stage options to print, as JSON")
    parser.add_argument("--config-sources-json", default="{}",
                        help="section.key -> where each option came from (config file, subject.yaml options:)")
    parser.add_argument("--git-commit", default="not a git checkout", help="the code's commit, to print")
    parser.add_argument("--out", required=True, help="the PDF to write")


CONSOLE_COMMAND = DISTRIBUTION       # [project.scripts] in pyproject.toml


def _program() -> str:
    """How the user started us, for usage lines: the console command or ``python -m pipeline``."""
    return CONSOLE_COMMAND if os.path.basename(sys.argv[0] or "") == CONSOLE_COMMAND else "python -m pipeline"


def build_parser() -> argparse.ArgumentParser:
    parser = add_version_option(argparse.ArgumentParser(prog=_program(), description=__doc__.splitlines()[0]))
    commands = parser.add_subparsers(dest="command", required=True)

    p = commands.add_parser("inspect", help="print what a recording file holds")
    p.add_argument("file")
    p.add_argument("--threshold-n", type=float, default=settings.CONTACT_THRESHOLD_N, help="contact threshold [N]")
    p.add_argument("--labels", action="store_true",
                   help="list every marker label with the time span it is present")

    for name in ("ingest-markers", "ingest-forces"):
        p = commands.add_parser(name, help=f"{name.split('-')[1]}: raw trial files to a tidy SI table")
        p.add_argument("--subject", required=True, help="raw/<subject>/subject.yaml")
        p.add_argument("--trial", required=True)
        p.add_argument("--out", required=True)
        p.add_argument("--meta", required=True)
        if name == "ingest-forces":
            p.add_argument("--cop-threshold-n", type=float, default=settings.COP_THRESHOLD_N,
                           help="COP undefined below this vertical force [N] (readers gate with it)")

    p = commands.add_parser("forces", help="baseline, plates summed, COP gating, touchdown")
    p.add_argument("--table", required=True)
    p.add_argument("--meta", required=True)
    p.add_argument("--contact-threshold-n", type=float, default=settings.CONTACT_THRESHOLD_N)
    p.add_argument("--cop-threshold-n", type=float, default=settings.COP_THRESHOLD_N)
    p.add_argument("--min-flight-s", type=float, default=settings.MIN_FLIGHT_S)
    p.add_argument("--no-touchdown", dest="find_touchdown", action="store_false",
                   help="a static trial: no landing to detect")
    p.add_argument("--out", required=True)
    p.add_argument("--events", required=True)

    p = commands.add_parser("body-mass", help="body mass from the force plate and/or subject.yaml")
    p.add_argument("--subject", required=True)
    p.add_argument("--forces", nargs="*", default=[])
    p.add_argument("--events", nargs="*", default=[])
    p.add_argument("--markers", nargs="*", default=[])
    p.add_argument("--tolerance-fraction", type=float, default=settings.BODY_MASS_TOLERANCE_FRACTION)
    p.add_argument("--gravity", type=float, default=settings.GRAVITY_M_PER_S2, help="[m/s^2]")
    p.add_argument("--out", required=True)

    p = commands.add_parser("markers", help="gap filling and residual-analysis low-pass filter")
    p.add_argument("--table", required=True)
    p.add_argument("--meta", required=True)
    p.add_argument("--max-gap-s", type=float, default=settings.MAX_GAP_S)
    _pair(p, "--cutoff-search-hz", "residual-analysis search range [Hz]")
    p.add_argument("--out", required=True)
    p.add_argument("--filled-out", required=True, help="gap-filled, unfiltered markers")
    p.add_argument("--quality", required=True)
    p.add_argument("--residuals", required=True, help="residual-analysis curves of every marker coordinate (CSV)")

    p = commands.add_parser("kinematics", help="segment angles, touchdown velocities, first contact")
    p.add_argument("--subject", required=True)
    p.add_argument("--markers", required=True, help="gap-filled, low-passed markers (angles)")
    p.add_argument("--filled-markers", required=True, help="gap-filled, unfiltered markers (flight fit)")
    p.add_argument("--meta", required=True)
    p.add_argument("--events", required=True)
    p.add_argument("--forces", required=True, help="forces.csv (centre of pressure)")
    p.add_argument("--after-touchdown-s", type=float, default=settings.AFTER_TOUCHDOWN_S)
    p.add_argument("--flight-window-s", type=float, default=settings.FLIGHT_WINDOW_S,
                   help="flight fit window, positions [s]")
    p.add_argument("--flight-angle-window-s", type=float, default=settings.FLIGHT_ANGLE_WINDOW_S,
                   help="flight fit window, angles [s]")
    p.add_argument("--first-contact-window-s", type=float, default=settings.FIRST_CONTACT_WINDOW_S,
                   help="COP window [s]")
    p.add_argument("--gravity-m-per-s2", type=float, default=settings.GRAVITY_M_PER_S2)
    p.add_argument("--angles", required=True)
    p.add_argument("--landing", required=True)

    p = commands.add_parser("landing-summary", help="per-subject landing table and plot")
    p.add_argument("--trials", nargs="+", required=True)
    p.add_argument("--body-mass", required=True)
    p.add_argument("--forces", nargs="+", required=True)
    p.add_argument("--events", nargs="+", required=True)
    p.add_argument("--landing", nargs="*", default=[])
    p.add_argument("--table", required=True)
    p.add_argument("--grf", required=True, help="per-sample GRF of every landing in N and BW")
    p.add_argument("--figure", required=True)

    p = commands.add_parser("inertia", help="segment inertia and bone/soft-tissue partition")
    p.add_argument("--subject", required=True)
    p.add_argument("--body-mass", required=True)
    p.add_argument("--table", required=True)
    p.add_argument("--segments", required=True)
    p.add_argument("--checks", required=True)

    p = commands.add_parser("softtissue", help="marker-array motion magnitude and spectra")
    p.add_argument("--subject", required=True)
    p.add_argument("--segment", required=True, choices=["shank", "thigh"])
    p.add_argument("--trials", nargs="+", required=True)
    p.add_argument("--markers", nargs="+", required=True)
    p.add_argument("--events", nargs="+", required=True)
    _pair(p, "--window-s", "passive impact window after impact [s]")
    _pair(p, "--spectrum-window-s", "spectrum window after impact [s]")
    p.add_argument("--prominence-fraction", type=float, default=settings.PEAK_PROMINENCE_FRACTION)
    p.add_argument("--summary", required=True)
    p.add_argument("--spectrum", required=True)
    p.add_argument("--figure", required=True)
    p = commands.add_parser("report", help="a subject's PDF validation report")
    p.add_argument("--subject", required=True, help="raw/<subject>/subject.yaml")
    p.add_argument("--processed-dir", required=True, help="processed/<subject>")
    _report_options(p)

    p = commands.add_parser("report-summary", help="the PDF comparing subjects")
    p.add_argument("--subjects", nargs="+", required=True, help="each subject's subject.yaml")
    p.add_argument("--processed-dirs", nargs="+", required=True, help="each subject's processed folder, same order")
    _report_options(p)
    p = commands.add_parser("subject-model", help="a subject's model parameter set with the provenance of each value")
    p.add_argument("--subject", required=True, help="raw/<subject>/subject.yaml")
    p.add_argument("--body-mass", required=True)
    p.add_argument("--table", required=True, help="inertia/table1.csv")
    p.add_argument("--segments", required=True, help="inertia/segments.yaml")
    p.add_argument("--checks", required=True, help="inertia/checks.json (the anthropometry used)")
    p.add_argument("--defaults", required=True, help="model/params/defaults.yaml")
    p.add_argument("--trials", nargs="*", default=[], help="landing trials (none: the seed's touchdown state)")
    p.add_argument("--landing", nargs="*", default=[], help="landing_kinematics.json per trial")
    p.add_argument("--angles", nargs="*", default=[], help="angles.csv per trial (landmarks at touchdown)")
    p.add_argument("--softtissue", nargs="*", default=[], help="softtissue/<segment>.json")
    p.add_argument("--gravity-m-per-s2", type=float, default=9.81)
    p.add_argument("--params", required=True, help="output: model/parameters.yaml")
    p.add_argument("--provenance", required=True, help="output: model/provenance.json")
    p.add_argument("--provenance-csv", required=True, help="output: model/provenance.csv")

    p = commands.add_parser("touchdown-state", help="one landing trial's initial: block for the model")
    p.add_argument("--subject", required=True)
    p.add_argument("--trial", required=True)
    p.add_argument("--landing", required=True, help="the trial's landing_kinematics.json")
    p.add_argument("--params", required=True, help="the subject's model/parameters.yaml")
    p.add_argument("--defaults", required=True, help="model/params/defaults.yaml")
    p.add_argument("--out", required=True)

    p = commands.add_parser("simulate", help="one landing in one variant from its touchdown state")
    p.add_argument("--params", required=True)
    p.add_argument("--initial", required=True, help="touchdown/<trial>.yaml")
    p.add_argument("--variant", required=True)
    p.add_argument("--duration-s", type=float, default=0.1)
    p.add_argument("--rate-hz", type=float, default=1200.0, help="output sample rate [Hz]")
    p.add_argument("--out", required=True)
    p.add_argument("--flags", required=True, help="sidecar JSON: ok, flags, summary")

    def diagnosis_inputs(p):
        p.add_argument("--apriori", required=True, help="the subject model (model/parameters.yaml)")
        p.add_argument("--fitted", required=True, help="the fit stage's parameters (fit/parameters.yaml)")
        p.add_argument("--fit-json", required=True, help="fit/fit.json (which trial was fitted)")
        p.add_argument("--trials", nargs="+", required=True, help="landing trials")
        p.add_argument("--touchdown", nargs="+", required=True, help="model/touchdown/<trial>.yaml, one per trial")
        p.add_argument("--landing", nargs="+", required=True, help="trials/<trial>/landing_kinematics.json, one per trial")
        p.add_argument("--grf", required=True, help="landing_grf.csv")
        p.add_argument("--span-s", type=float, default=settings.DIAGNOSIS_SPAN_S, help="analysed span after touchdown [s]")
        _fit_options(p)

    p = commands.add_parser("diagnose", help="diagnosis of missing physics, every job in one process")
    diagnosis_inputs(p)
    p.add_argument("--calibration", required=True, help="pipeline/diagnosis/calibration.yaml (thresholds)")
    p.add_argument("--out", required=True, help="diagnosis.json (the jobs' files go beside it, in diagnosis/)")
    p.add_argument("--figure", required=True, help="before/after PNG")
    p = commands.add_parser("diagnose-rank", help="diagnosis job 1: locate, noise, score-test ranking")
    diagnosis_inputs(p)
    p.add_argument("--out", required=True, help="diagnosis/ranking.json")
    p.add_argument("--base", required=True, help="output: the base refitted over the span (diagnosis/base.yaml)")
    p = commands.add_parser("diagnose-refit", help="diagnosis job 2: refit the extension ranked --slot")
    diagnosis_inputs(p)
    p.add_argument("--base", required=True)
    p.add_argument("--ranking", required=True)
    p.add_argument("--slot", type=int, required=True, help="0-based rank of the extension to refit")
    p.add_argument("--out", required=True)
    p.add_argument("--params-out", required=True, help="the refitted parameter set (empty when skipped)")
    p = commands.add_parser("diagnose-entry", help="refit one library entry of your choice as a candidate (after "
                            "diagnose-rank; no calibrated threshold is applied)")
    diagnosis_inputs(p)
    p.add_argument("--base", required=True)
    p.add_argument("--ranking", required=True)
    p.add_argument("--entry", required=True, help="a library entry (docs/physics-library.md), e.g. two_feet")
    p.add_argument("--values", nargs="*", default=[], metavar="NAME=NUMBER",
                   help="its starting values (default: the score test's, else the entry's defaults)")
    p.add_argument("--plate-weight", type=float, default=None, metavar="W",
                   help="also fit each foot's vertical GRF to its own plate's, weighted W against the summed "
                        "GRF (a two-footed entry, feet on plates of their own; default: the summed GRF only)")
    p.add_argument("--only-with-plates", action="store_true",
                   help="write a 'skipped' record at once unless a trial has a foot on each of two plates")
    p.add_argument("--out", required=True)
    p.add_argument("--params-out", required=True, help="the refitted parameter set")
    p = commands.add_parser("diagnose-pair", help="diagnosis job 3: refit the best two together when needed")
    diagnosis_inputs(p)
    p.add_argument("--base", required=True)
    p.add_argument("--ranking", required=True)
    p.add_argument("--singles", nargs="+", required=True)
    p.add_argument("--calibration", required=True)
    p.add_argument("--out", required=True)
    p.add_argument("--params-out", required=True)
    p = commands.add_parser("diagnose-conclude", help="diagnosis job 4: verdict, diagnosis.json, figure")
    p.add_argument("--ranking", required=True)
    p.add_argument("--singles", nargs="+", required=True)
    p.add_argument("--pair", required=True)
    p.add_argument("--calibration", required=True)
    p.add_argument("--grf", required=True)
    p.add_argument("--fitted", required=True)
    p.add_argument("--out", required=True)
    p.add_argument("--figure", required=True)
    p = commands.add_parser("fit", help="model identification, validation, loads, sensitivity, uncertainty")
    p.add_argument("--params", required=True, help="the subject model (model/parameters.yaml)")
    p.add_argument("--provenance", help="model/provenance.json (units and coupling-start sources)")
    p.add_argument("--trials", nargs="*", default=[], help="landing trials")
    p.add_argument("--touchdown", nargs="*", default=[], help="model/touchdown/<trial>.yaml, one per trial")
    p.add_argument("--landing", nargs="*", default=[], help="trials/<trial>/landing_kinematics.json, one per trial")
    p.add_argument("--grf", required=True, help="landing_grf.csv")
    p.add_argument("--softtissue", nargs="*", default=[], help="softtissue/<segment>.json (measured Table 4)")
    p.add_argument("--impact-events", nargs="*", default=[], metavar="SEGMENT=EVENTS_JSON",
                   help="events.json of each impact test, as shank=... or thigh=... (peak force)")
    p.add_argument("--fit-trial", help="the trial fitted (default: the first)")
    _fit_options(p)
    p.add_argument("--replicates", type=int, default=settings.FIT_BOOTSTRAP_REPLICATES)
    p.add_argument("--seed", type=int, default=settings.FIT_RANDOM_SEED)
    p.add_argument("--morris-trajectories", type=int, default=settings.FIT_MORRIS_TRAJECTORIES)
    p.add_argument("--out", required=True, help="the fit/ folder")

    p = commands.add_parser("animate", help="stick-figure MP4 and filmstrip PNG of a simulation CSV")
    p.add_argument("simulation", help="CSV from python -m model simulate")
    p.add_argument("--params", required=True, help="the parameter file the simulation used")
    p.add_argument("--mp4", required=True)
    p.add_argument("--filmstrip", required=True)
    p.add_argument("--every-ms", type=float, default=10.0, help="filmstrip frame interval [ms]")
    p.add_argument("--fps", type=float, default=1000.0, help="simulated frames per second in the MP4")
    p.add_argument("--columns", type=int, default=6, help="filmstrip frames per row")

    p = commands.add_parser("opensim-model", help="the subject's planar model as an OpenSim model.osim")
    p.add_argument("--subject", required=True, help="raw/<subject>/subject.yaml (its landmarks: name the markers)")
    p.add_argument("--params", required=True, help="the subject's model/parameters.yaml")
    p.add_argument("--markers", nargs="*", default=[], help="trials/<trial>/markers.csv of each landing")
    p.add_argument("--markers-meta", nargs="*", default=[], help="trials/<trial>/markers_raw.json, one per table")
    p.add_argument("--landing", nargs="*", default=[], help="trials/<trial>/landing_kinematics.json, one per table")
    p.add_argument("--out", required=True, help="model.osim")

    p = commands.add_parser("opensim-trial", help="a landing's markers (.trc), GRF (.mot) and ExternalLoads (.xml)")
    p.add_argument("--subject", required=True, help="raw/<subject>/subject.yaml (its landmarks: lumped markers)")
    p.add_argument("--params", required=True, help="the subject's model/parameters.yaml (the loaded body)")
    p.add_argument("--markers", required=True, help="trials/<trial>/markers.csv")
    p.add_argument("--markers-meta", required=True, help="trials/<trial>/markers_raw.json")
    p.add_argument("--landing", required=True, help="trials/<trial>/landing_kinematics.json (the sagittal frame)")
    p.add_argument("--forces", required=True, help="trials/<trial>/forces_raw.csv")
    p.add_argument("--forces-meta", required=True, help="trials/<trial>/forces_raw.json")
    p.add_argument("--cop-threshold-n", type=float, default=settings.COP_THRESHOLD_N,
                   help="COP undefined below this vertical force [N]: the load is written as zero there")
    p.add_argument("--trc-out", required=True)
    p.add_argument("--grf-out", required=True)
    p.add_argument("--loads-out", required=True)

    p = commands.add_parser("opensim-coordinates", help="a simulated landing as the OpenSim model's coordinates (.mot)")
    p.add_argument("--params", required=True, help="the parameter file the simulation used")
    p.add_argument("--simulation", required=True, help="simulation/<trial>_<variant>.csv")
    p.add_argument("--flags", required=True, help="its sidecar JSON")
    p.add_argument("--events", required=True, help="trials/<trial>/events.json (touchdown in the trial's clock)")
    p.add_argument("--out", required=True)

    for subcommand in commands.choices.values():
        add_version_option(subcommand)
    return parser


# command -> "module:function" of the adapter it calls
ADAPTERS = {
    "inspect": "pipeline.adapters.inspect:inspect_command",
    "ingest-markers": "pipeline.adapters.ingest:ingest_markers",
    "ingest-forces": "pipeline.adapters.ingest:ingest_forces",
    "forces": "pipeline.adapters.forces:process_forces",
    "body-mass": "pipeline.adapters.forces:body_mass",
    "markers": "pipeline.adapters.kinematics:process_markers",
    "kinematics": "pipeline.adapters.kinematics:landing_kinematics",
    "landing-summary": "pipeline.adapters.summary:landing_summary",
    "inertia": "pipeline.adapters.inertia:inertia",
    "softtissue": "pipeline.adapters.softtissue:softtissue",
    "animate": "pipeline.adapters.animation:animate",
    "diagnose": "pipeline.adapters.diagnosis:diagnose",
    "diagnose-rank": "pipeline.adapters.diagnosis:diagnose_rank",
    "diagnose-refit": "pipeline.adapters.diagnosis:diagnose_refit",
    "diagnose-entry": "pipeline.adapters.diagnosis:diagnose_entry",
    "diagnose-pair": "pipeline.adapters.diagnosis:diagnose_pair",
    "diagnose-conclude": "pipeline.adapters.diagnosis:diagnose_conclude",
    "fit": "pipeline.adapters.fit:fit_command",
    "report": "pipeline.adapters.report:subject_report",
    "report-summary": "pipeline.adapters.report:summary_report",
    "subject-model": "pipeline.adapters.subject_model:subject_model",
    "touchdown-state": "pipeline.adapters.subject_model:touchdown_state",
    "simulate": "pipeline.adapters.subject_model:simulate",
    "opensim-model": "pipeline.adapters.opensim:opensim_model",
    "opensim-trial": "pipeline.adapters.opensim:opensim_trial",
    "opensim-coordinates": "pipeline.adapters.opensim:opensim_coordinates",
}


def _dispatch(args) -> None:
    import importlib

    module_name, function_name = ADAPTERS[args.command].split(":")
    handler = getattr(importlib.import_module(module_name), function_name)
    handler(**{k.replace("-", "_"): v for k, v in vars(args).items() if k != "command"})


def _inputs_named(args) -> str:
    """Where an unattributed error's value came from, as near as the command line says: the command
    and the files it was given (an adapter that knows the one file attributes the error itself)."""
    from pathlib import Path

    given = []
    for key, value in vars(args).items():
        for item in value if isinstance(value, list) else [value]:
            if key != "command" and isinstance(item, str) and Path(item.partition("=")[2] or item).is_file():
                given.append(item)
    return f"python -m pipeline {args.command} (one of {', '.join(given)})" if given else \
        f"python -m pipeline {args.command} command line"


def main(argv=None) -> int:
    args = build_parser().parse_args(argv)
    try:
        _dispatch(args)
    except InputError as error:
        if error.file == "<input>":         # a pure function's error no adapter attributed
            error = error.with_file(_inputs_named(args))
        if error.detail:
            print(f"note: {error.detail}", file=sys.stderr)
        print(f"error: {error}", file=sys.stderr)
        return 2
    except BrokenPipeError:          # `inspect ... | head` closed the pipe: nothing left to say
        sys.stderr.close()
        return 0
    except (FileNotFoundError, IsADirectoryError, PermissionError) as error:
        print(f"error: {error.filename}: file: expected a readable file, got {error.strerror}", file=sys.stderr)
        return 2
    return 0
