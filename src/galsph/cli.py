"""The `galsph` command: one subcommand per workflow stage.

Each subcommand checks its arguments, runs one stage function and writes its dataset. Bad input
prints one line on stderr and exits with status 2 before anything is written; a run stopped by an
engine guard exits with status 1. Heavy modules are imported inside the subcommands so that
`galsph --help` stays fast.
"""
import argparse
import logging
import math
import sys
from pathlib import Path

from galsph import __version__
from galsph.commandline import (Parser, add_parameter_options, check_parameters, checked_out_dir,
                                checked_output, finite_number, input_errors, probe)
from galsph.sph.parameters import SPHParameters

log = logging.getLogger("galsph")


def _with_yaml(argv, path, parser):
    """Put the options read from YAML file `path` after the subcommand name in `argv`.

    The command line comes later, so its options override the file's.
    """
    import yaml

    try:
        with open(path) as f:
            values = yaml.safe_load(f) or {}
    except (OSError, yaml.YAMLError) as err:
        parser.error(f"--config-yaml {path}: {err}".replace("\n", " "))
    if not isinstance(values, dict):
        parser.error(f"--config-yaml {path}: expected a mapping of option names to values")
    options = {o for a in parser._actions for o in a.option_strings}
    tokens = []
    for key, value in values.items():
        flag = "--" + str(key).replace("_", "-")
        if flag not in options or flag in ("--config-yaml", "--help"):
            parser.error(f"--config-yaml {path}: unknown key {key!r}")
        if isinstance(value, bool):
            tokens.append(flag if value else "--no-" + flag[2:])
        elif value is not None:
            tokens += [flag, str(value)]
    return [argv[0], *tokens, *argv[1:]]


def _set_threads(parser, threads):
    """Set numba's thread count from --threads (None leaves it), or fail with one line."""
    from galsph.errors import InputError
    from galsph.parallel import set_threads

    try:
        set_threads(threads)
    except InputError as err:
        parser.error(str(err).replace(f"threads={threads!r}", f"--threads {threads}"))


def _add_threads_and_progress(p):
    """--threads and --progress of the stages that take a while."""
    p.add_argument("--threads", type=int, metavar="N", help="numba threads")
    p.add_argument("--progress", action=argparse.BooleanOptionalAction,
                   help="show a progress bar (default: when stderr is a terminal)")


def _add_long_run_options(p):
    """--threads, --checkpoint-every and --progress of the stages that run for a long time."""
    _add_threads_and_progress(p)
    p.add_argument("--checkpoint-every", type=float, default=600.0, metavar="SECONDS",
                   help="wall-clock seconds between checkpoints (default 600)")


# --- shocktube: thesis Section 2.3 --------------------------------------------------------------

_SHOCKTUBE_REQUIRED = ("scheme", "lattice", "eos", "v0", "resolution", "t_end", "out")
# the SPH options of a shock tube (SPHParameters fields; unset: the thesis's values)
_SHOCKTUBE_SPH = ("alpha", "beta", "epsilon", "source_factor", "alpha_init", "alpha_star",
                  "integrator", "timestepping", "courant", "force_factor", "min_neighbours")


def _half_length(text):
    """--half-length: 'auto' or a finite number."""
    if text == "auto":
        return text
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is neither a number nor 'auto'") from None
    if not math.isfinite(value) or value <= 0:
        raise argparse.ArgumentTypeError(f"{text!r} must be a positive length or 'auto'")
    return value


def _add_shocktube(subparsers):
    p = subparsers.add_parser(
        "shocktube",
        help="colliding-flow shock tube (thesis Section 2.3)",
        description="Run one colliding-flow shock tube (thesis Sections 2.3-2.5) and write its "
        "final particle snapshot as netCDF. Unset options take the thesis defaults.",
    )
    run = p.add_argument_group("the run (required, on the command line or in --config-yaml)")
    run.add_argument("--scheme", choices=["sph", "xsph", "asph", "axsph"],
                     help="SPH, XSPH, variable-alpha SPH or both (thesis Section 2.3)")
    run.add_argument("--lattice", choices=["cubic", "unaligned", "offset"],
                     help="initial particle distribution (thesis Fig 2.1)")
    run.add_argument("--eos", choices=["isothermal", "adiabatic"], help="gamma = 1 or 5/3")
    run.add_argument("--v0", type=float, metavar="V",
                     help="speed of each stream in units of the sound speed; Mach number 2 v0")
    run.add_argument("--resolution", type=int, metavar="PPL", help="particles per unit length")
    run.add_argument("--t-end", type=float, metavar="T", help="end time (code units)")
    run.add_argument("--out", metavar="FILE.nc", help="output netCDF snapshot")
    sph = p.add_argument_group("SPH options (default: the thesis values)")
    add_parameter_options(sph, SPHParameters, _SHOCKTUBE_SPH, help={
        "min_neighbours": "neighbour-number floor: h never holds fewer than N neighbours "
                          "(default 30 here; 0: eq 2.7 alone)"})
    box = p.add_argument_group("box and physics")
    box.add_argument("--half-length", type=_half_length, metavar="L|auto",
                     help="the box is -L < x < L (default 4, the thesis's); 'auto': the "
                     "shortest L >= 4 keeping the inflow boundaries clear of the shock until "
                     "--t-end")
    box.add_argument("--half-width", type=float, metavar="W",
                     help="the periodic box is |y|, |z| < W (default 1, the thesis's); the "
                     "lattices repeat in y and z, so 0.5 gives the same tube with a quarter "
                     "of the particles at resolution >= 8")
    box.add_argument("--pressure-free", action=argparse.BooleanOptionalAction,
                     help="isothermal gas without pressure (with --alpha 0: free streaming, "
                     "the layer-count calibration of Section 2.4)")
    hist = p.add_argument_group("history (max alpha, layers past x = 0, shock density "
                                "against time)")
    hist.add_argument("--history", metavar="FILE.nc", help="also write the history here")
    hist.add_argument("--history-samples", type=int, default=100, metavar="N",
                      help="evenly spaced sample times (default 100)")
    hist.add_argument("--on-guard", choices=["fail", "record"], default="fail",
                      help="fail (exit 1, nothing written) or record: write the state when an "
                      "engine guard tripped, with status=guard in both files (needs --history)")
    p.add_argument("--threads", type=int, metavar="N", help="numba threads")
    p.add_argument("--checkpoint-dir", metavar="DIR",
                   help="write checkpoints here and resume from the latest one found")
    p.add_argument("--checkpoint-every", type=float, default=600.0, metavar="SECONDS",
                   help="wall-clock seconds between checkpoints (default 600)")
    p.add_argument("--config-yaml", metavar="FILE",
                   help="YAML file of these options (keys like t_end); the command line "
                   "overrides it")
    p.add_argument("--progress", action=argparse.BooleanOptionalAction,
                   help="show a progress bar (default: when stderr is a terminal)")
    p.set_defaults(run=_run_shocktube, parser=p)


def _run_shocktube(args):
    p = args.parser
    missing = [f"--{k.replace('_', '-')}" for k in _SHOCKTUBE_REQUIRED if getattr(args, k) is None]
    if missing:
        p.error("the following arguments are required: " + ", ".join(missing))
    if not (math.isfinite(args.v0) and args.v0 > 0):
        p.error(f"--v0 {args.v0}: must be a finite number > 0")
    if args.resolution < 2:
        p.error(f"--resolution {args.resolution}: must be an integer >= 2")
    if not (math.isfinite(args.t_end) and args.t_end > 0):
        p.error(f"--t-end {args.t_end}: must be a finite number > 0")
    finite_number(p, "--checkpoint-every", args.checkpoint_every, 0.0)
    check_parameters(p, SPHParameters, args, _SHOCKTUBE_SPH)
    _optional_numbers(p, args, {"half_width": (0.0, True)})
    if args.history is None and args.on_guard == "record":
        p.error("--on-guard record: needs --history (the guard is recorded there)")
    if args.history is not None and args.checkpoint_dir is not None:
        p.error("--history: cannot be combined with --checkpoint-dir (a resumed run would "
                "miss the history before the checkpoint)")
    if args.history_samples < 1:
        p.error(f"--history-samples {args.history_samples}: must be >= 1")
    out = checked_output(p, args.out)
    history_out = (checked_output(p, args.history, flag="--history")
                   if args.history is not None else None)
    if history_out is not None and history_out.absolute() == out.absolute():
        p.error(f"--history {args.history}: is the same file as --out")
    if args.checkpoint_dir is not None:
        checked_out_dir(p, args.checkpoint_dir, "--checkpoint-dir")

    _set_threads(p, args.threads)

    from galsph.errors import InputError, SimulationError
    from galsph.experiments.shocktube import run_shocktube, run_shocktube_history
    from galsph.io import write_dataset

    params = {k: getattr(args, k) for k in (
        "scheme", "lattice", "eos", "v0", "resolution", "t_end", "alpha", "beta", "epsilon",
        "source_factor", "alpha_init", "alpha_star", "integrator", "timestepping", "courant",
        "threads", "checkpoint_dir", "checkpoint_every")}
    params["progress"] = sys.stderr.isatty() if args.progress is None else args.progress
    for name in ("half_length", "half_width", "force_factor", "min_neighbours"):
        if getattr(args, name) is not None:
            params[name] = getattr(args, name)
    if args.pressure_free:
        params["pressure_free"] = True
    history = None
    try:
        if history_out is None:
            ds = run_shocktube(**params)
        else:
            del params["checkpoint_dir"], params["checkpoint_every"]
            ds, history = run_shocktube_history(
                **params, samples=args.history_samples,
                on_guard="record" if args.on_guard == "record" else "raise")
    except InputError as err:
        p.error(str(err))
    except SimulationError as err:
        print(f"galsph: simulation failed: {err}", file=sys.stderr)
        return 1
    write_dataset(ds, out)
    log.info("wrote %s", out)
    if history is not None:
        write_dataset(history, history_out)
        log.info("wrote %s (status %s)", history_out, history.attrs["status"])
    return 0


# --- chapter2: tables and figures of thesis Chapter 2 -------------------------------------------

_CH2_TABLES = ("table2_1", "table2_2", "table2_3", "table2_4", "penetration_calibration")


def _ch2_figures():
    from galsph.plots.ch2 import FIGURES

    return tuple(FIGURES)


def _add_chapter2(subparsers):
    p = subparsers.add_parser(
        "chapter2",
        help="a table or figure of thesis Chapter 2 from shock-tube runs",
        description="Build one table (CSV) or figure (PNG, with the CSV of what it plots beside "
        "it) of thesis Chapter 2 from the snapshots and histories of `galsph shocktube` runs. "
        "Tables: " + ", ".join(_CH2_TABLES) + "; figures: fig2_1 ... fig2_11, "
        "ch2_speed_accuracy, ch2_penetration_mach, ch2_courant, ch2_source_term, ch2_failure_map, "
        "ch2_neighbour_floor.",
    )
    p.add_argument("product", metavar="PRODUCT", help="table or figure name")
    p.add_argument("--out", required=True, metavar="FILE",
                   help="output: .csv for a table, .png for a figure; further CSVs (the cells "
                   "of a table, the numbers behind a figure) go beside it as <stem>_<what>.csv")
    p.add_argument("--snapshots", nargs="*", default=[], metavar="RUN.nc",
                   help="final snapshots of the runs")
    p.add_argument("--histories", nargs="*", default=[], metavar="HISTORY.nc",
                   help="histories of the runs (galsph shocktube --history)")
    p.add_argument("--window", type=float, default=1.0, metavar="W",
                   help="L1 error window |x| < W (ch2_speed_accuracy, ch2_courant; default 1)")
    p.add_argument("--resolution", type=int, default=8, metavar="PPL",
                   help="lattice resolution of fig2_1 and of the calibration (default 8)")
    p.set_defaults(run=_run_chapter2, parser=p)


def _run_chapter2(args):
    p = args.parser
    tables, figures = _CH2_TABLES, _ch2_figures()
    if args.product not in tables + figures:
        p.error(f"{args.product!r}: unknown product, choose from {', '.join(tables + figures)}")
    finite_number(p, "--window", args.window, 0.0)
    if args.resolution < 2:
        p.error(f"--resolution {args.resolution}: must be an integer >= 2")
    out = checked_output(p, args.out, ".csv" if args.product in tables else ".png")

    from galsph.experiments import chapter2
    from galsph.io import write_csv

    snapshots = [_read_input(p, "--snapshots", f, chapter2.read_snapshot)
                 for f in args.snapshots]
    histories = [_read_input(p, "--histories", f, chapter2.read_history)
                 for f in args.histories]
    with input_errors(p):
        if args.product in tables:
            if args.product == "penetration_calibration":
                frames = {"": chapter2.free_streaming_calibration(histories, args.resolution),
                          "spacing": chapter2.consistent_layer_spacing()}
            else:
                table, cells = chapter2.penetration_table(
                    args.product.replace("_", "."), histories)
                frames = {"": table, "cells": cells}
            fig = None
        else:
            from galsph.plots.ch2 import FIGURES, save_figure

            options = {"fig2_1": {"resolution": args.resolution},
                       "ch2_speed_accuracy": {"window": args.window},
                       "ch2_courant": {"window": args.window}}.get(args.product, {})
            fig, frames = FIGURES[args.product](snapshots, histories, **options)
    if fig is not None:
        save_figure(fig, out)
    for name, frame in frames.items():
        path = out.with_name(out.stem + (f"_{name}" if name else "") + ".csv")
        write_csv(frame, path)
        log.info("wrote %s", path)
    if fig is not None:
        log.info("wrote %s", out)
    return 0


# --- settle and ics: thesis Section 4.5 ----------------------------------------------------------

def _optional_numbers(parser, args, bounds):
    """finite_number on each option of `bounds` (name: (minimum, strict)) that was given."""
    for name, (minimum, strict) in bounds.items():
        value = getattr(args, name)
        if value is not None:
            finite_number(parser, "--" + name.replace("_", "-"), value, minimum, strict)


def _at_least(parser, flag, value, minimum):
    """Fail unless the integer option `value` is >= minimum."""
    if value < minimum:
        parser.error(f"{flag} {value}: must be an integer >= {minimum}")


def _read_input(parser, flag, path, reader):
    """reader(path) (a stage's own checked reader, e.g. galsph.io.read_dataset with the
    variables the stage reads), or fail with one line naming the flag."""
    from galsph.errors import InputError

    try:
        return reader(path)
    except InputError as err:
        parser.error(f"{flag}: {err}".replace("\n", " "))


def _add_settle(subparsers):
    p = subparsers.add_parser(
        "settle",
        help="test-particle settling of the disk (thesis Section 4.5, Fig 4.2)",
        description="Place N test particles uniformly between two radii on clockwise circular "
        "orbits of the disk + halo potential, let them move without pressure in the full "
        "potential (with the spiral) from t = -T to t = 0, and write them at t = 0 as netCDF.",
    )
    p.add_argument("--n", type=int, required=True, metavar="N", help="number of test particles")
    p.add_argument("--out", required=True, metavar="SETTLED.nc", help="output netCDF file")
    p.add_argument("--seed", type=int, default=1, help="random seed (default 1)")
    p.add_argument("--t-settle", type=float, metavar="MYR",
                   help="settling time (default 330 Myr, 1.7 circular orbits at 7.5 kpc)")
    p.add_argument("--spiral-ramp", type=float, metavar="MYR",
                   help="time over which the spiral grows to full strength (default: the "
                   "whole settling time, so that it is full at t = 0; 0: at once)")
    p.add_argument("--switch-on", choices=["linear", "quintic"], default=None,
                   help="how the spiral's amplitude grows over --spiral-ramp: quintic "
                   "(Dehnen 2000, smooth at both ends; default) or linear")
    p.add_argument("--dt", type=float, default=1.0, metavar="MYR",
                   help="leapfrog step (default 1 Myr)")
    p.add_argument("--r-in", type=float, default=5.0, metavar="KPC", help="inner radius (5)")
    p.add_argument("--r-out", type=float, default=10.0, metavar="KPC", help="outer radius (10)")
    p.add_argument("--n-arms", type=int, metavar="N", help="spiral arms (thesis: 4; Fig 4.8: 2)")
    p.add_argument("--potential", choices=["printed", "corotation11"], default="printed",
                   help="named variant: printed (thesis Section 4.3 as printed, corotation "
                   "13.1 kpc; default) or corotation11 (Phantom's constants, corotation 10.9 "
                   "kpc, no halo)")
    p.add_argument("--halo", action=argparse.BooleanOptionalAction, default=None,
                   help="include the halo of eq 4.11 (default: as the --potential has it)")
    p.add_argument("--spiral", action=argparse.BooleanOptionalAction, default=True,
                   help="include the spiral of eq 4.12 (default: yes)")
    _add_threads_and_progress(p)
    p.set_defaults(run=_run_settle, parser=p)


def _run_settle(args):
    p = args.parser
    if args.n < 1:
        p.error(f"--n {args.n}: the number of particles must be >= 1")
    if args.seed < 0:
        p.error(f"--seed {args.seed}: must be >= 0")
    if args.t_settle is not None:
        finite_number(p, "--t-settle", args.t_settle, 0.0, strict=False)
    if args.spiral_ramp is not None:
        finite_number(p, "--spiral-ramp", args.spiral_ramp, 0.0, strict=False)
    finite_number(p, "--dt", args.dt, 0.0)
    finite_number(p, "--r-in", args.r_in, 0.0)
    finite_number(p, "--r-out", args.r_out, args.r_in)
    if args.n_arms is not None and args.n_arms < 1:
        p.error(f"--n-arms {args.n_arms}: must be >= 1")
    _set_threads(p, args.threads)
    out = checked_output(p, args.out)

    from galsph.experiments.settle import run_settle
    from galsph.io import write_dataset
    from galsph.potentials import named_potential

    potential = {**named_potential(args.potential), "spiral": args.spiral}
    if args.halo is not None:
        potential["halo"] = args.halo
    if args.n_arms is not None:
        potential["n_arms"] = args.n_arms
    with input_errors(p):
        options = {} if args.switch_on is None else {"switch_on": args.switch_on}
        ds = run_settle(args.n, seed=args.seed, t_settle=args.t_settle,
                        spiral_ramp=args.spiral_ramp, dt=args.dt, **options,
                        r_in=args.r_in, r_out=args.r_out, potential=potential,
                        threads=args.threads,
                        progress=sys.stderr.isatty() if args.progress is None else args.progress)
    write_dataset(ds, out)
    log.info("wrote %s (%d particles settled for %.1f Myr)", out, args.n, ds.attrs["t_settle"])
    return 0


def _add_ics(subparsers):
    p = subparsers.add_parser(
        "ics",
        help="3D SPH initial conditions of the disk from settled particles (Section 4.5)",
        description="Turn settled test particles into 3D SPH initial conditions: Gaussian "
        "heights, velocity dispersions of a fraction of the orbital speed, equal masses and a "
        "temperature (one value, or the two-phase medium of Section 6.1). Or take a peer's "
        "initial conditions from a Phantom dump (--from-phantom, read with sarracen).",
    )
    source = p.add_mutually_exclusive_group(required=True)
    source.add_argument("--settled", metavar="SETTLED.nc", help="output of `galsph settle`")
    source.add_argument("--from-phantom", metavar="DUMP",
                        help="a Phantom dump (gas only; needs sarracen): its particles, "
                        "converted from its udist/umass/utime to kpc, Msun, km/s")
    p.add_argument("--out", required=True, metavar="ICS.nc", help="output netCDF file")
    p.add_argument("--potential", metavar="YAML",
                   help="--from-phantom: the potential to store, a YAML mapping of "
                   "GalacticPotential options (default {}: the thesis's)")
    gas = p.add_mutually_exclusive_group()
    gas.add_argument("--temperature", type=float, metavar="K",
                     help="one temperature for all (--from-phantom: instead of the dump's)")
    gas.add_argument("--two-phase", action="store_true",
                     help="half the particles cold, half warm, at random (Section 6.1)")
    p.add_argument("--cold-temperature", type=float, default=100.0, metavar="K",
                   help="two-phase: cold temperature (100 K)")
    p.add_argument("--warm-temperature", type=float, default=1e4, metavar="K",
                   help="two-phase: warm temperature (1e4 K)")
    p.add_argument("--disk-mass", type=float, metavar="MSUN",
                   help="total gas mass (default 5e8 Msun; 1e9 with --two-phase)")
    p.add_argument("--seed", type=int, default=1, help="random seed (default 1)")
    p.add_argument("--scale-height", type=float, default=0.1, metavar="KPC",
                   help="standard deviation of the Gaussian heights (0.1 kpc)")
    p.add_argument("--dispersion", type=float, default=0.025, metavar="FRACTION",
                   help="velocity dispersion as a fraction of the orbital speed (0.025)")
    p.add_argument("--threads", type=int, default=1, metavar="N",
                   help="threads of the neighbour search (default 1)")
    p.set_defaults(run=_run_ics, parser=p)


def _run_ics(args):
    p = args.parser
    if args.from_phantom is not None:
        return _run_ics_from_phantom(args)
    if args.potential is not None:
        p.error("--potential: only with --from-phantom (--settled keeps its own potential)")
    if args.temperature is None and not args.two_phase:
        p.error("one of the arguments --temperature --two-phase is required")
    if args.temperature is not None:
        finite_number(p, "--temperature", args.temperature, 0.0)
    finite_number(p, "--cold-temperature", args.cold_temperature, 0.0)
    finite_number(p, "--warm-temperature", args.warm_temperature, 0.0)
    if args.disk_mass is not None:
        finite_number(p, "--disk-mass", args.disk_mass, 0.0)
    if args.seed < 0:
        p.error(f"--seed {args.seed}: must be >= 0")
    finite_number(p, "--scale-height", args.scale_height, 0.0)
    finite_number(p, "--dispersion", args.dispersion, 0.0, strict=False)
    if args.threads < 1:
        p.error(f"--threads {args.threads}: must be >= 1")
    out = checked_output(p, args.out)
    if Path(args.settled).absolute() == out.absolute():
        p.error(f"--out {args.out}: would overwrite the --settled input")

    from galsph.errors import InputError
    from galsph.experiments.disk_ics import check_settled, make_disk_ics
    from galsph.io import read_dataset, write_dataset

    settled = _read_input(p, "--settled", args.settled, read_dataset)
    try:
        check_settled(settled)
    except InputError as err:
        p.error(f"--settled {args.settled}: {err}".replace("\n", " "))
    with input_errors(p):
        ds = make_disk_ics(settled, seed=args.seed, temperature=args.temperature,
                           two_phase=args.two_phase, cold_temperature=args.cold_temperature,
                           warm_temperature=args.warm_temperature, disk_mass=args.disk_mass,
                           scale_height=args.scale_height, dispersion=args.dispersion,
                           threads=args.threads)
    write_dataset(ds, out)
    log.info("wrote %s (%d particles)", out, ds.sizes["particle"])
    return 0


def _run_ics_from_phantom(args):
    """`galsph ics --from-phantom DUMP`: a Phantom dump as disk initial conditions."""
    p = args.parser
    if args.two_phase:
        p.error("--two-phase: not with --from-phantom (the dump's own temperatures are kept)")
    for dest in ("cold_temperature", "warm_temperature", "disk_mass", "seed", "scale_height",
                 "dispersion", "threads"):
        if getattr(args, dest) != p.get_default(dest):
            p.error(f"--{dest.replace('_', '-')}: has no effect with --from-phantom (the dump "
                    "gives the particles)")
    if args.temperature is not None:
        finite_number(p, "--temperature", args.temperature, 0.0)
    out = checked_output(p, args.out)
    if Path(args.from_phantom).absolute() == out.absolute():
        p.error(f"--out {args.out}: would overwrite the --from-phantom input")

    from galsph.errors import InputError
    from galsph.export import ics_from_phantom
    from galsph.io import write_dataset

    try:
        ds = ics_from_phantom(args.from_phantom, potential=args.potential or "{}",
                              temperature=args.temperature)
    except InputError as err:
        message = str(err)
        p.error(message if message.startswith("--") else f"--from-phantom {message}")
    write_dataset(ds, out)
    log.info("wrote %s (%d particles from %s)", out, ds.sizes["particle"], args.from_phantom)
    return 0


# --- export: snapshots for other codes (GADGET/SWIFT HDF5, Phantom) ---------------------------


def _add_export(subparsers):
    p = subparsers.add_parser(
        "export",
        help="a disk snapshot as GADGET/SWIFT HDF5 or a Phantom dump",
        description="Write a disk snapshot (a snapshot or initial-conditions netCDF, or the last "
        "snapshot of a `galsph disk` run folder, or the one at --time) in a format other SPH "
        "tools read: GADGET/SWIFT-style HDF5 (PartType0, Header, Units) or a Phantom full dump "
        "(sarracen.read_phantom, splash). Units: kpc, Msun, km/s.",
    )
    p.add_argument("source", metavar="RUN_OR_SNAPSHOT",
                   help="a disk snapshot netCDF, or a disk run folder")
    p.add_argument("--format", required=True, dest="fmt", metavar="FORMAT",
                   help="gadget-hdf5 or phantom")
    p.add_argument("--out", required=True, metavar="FILE", help="output file")
    p.add_argument("--time", type=float, metavar="MYR",
                   help="run folder: the snapshot at this time (default the last)")
    p.set_defaults(run=_run_export, parser=p)


def _run_export(args):
    p = args.parser
    if args.time is not None:
        finite_number(p, "--time", args.time, 0.0, strict=False)
    out = Path(args.out)
    if out.is_dir():
        p.error(f"--out {args.out}: is a directory")
    probe(p, "--out", out)

    from galsph.errors import InputError
    from galsph.export import export

    try:
        _, source = export(args.source, args.fmt, out, args.time)
    except InputError as err:
        message = str(err)
        p.error(message if message.startswith("--") else f"RUN_OR_SNAPSHOT {message}")
    log.info("wrote %s (%s) from %s", out, args.fmt, source)
    return 0


# --- chapter 3: the velocity dispersion of shocked gas (thesis Sections 3.2-3.3) -------------


def _scenes():
    from galsph.experiments.chapter3 import OBLIQUE, TABLE_3_1

    return [row[0] for row in TABLE_3_1] + list(OBLIQUE)


def _add_ch3_run(subparsers):
    p = subparsers.add_parser(
        "ch3-run",
        help="one shock of thesis Chapter 3 (Table 3.1 row or oblique shock)",
        description="Set up one Chapter 3 scene (uniform, clumpy, nested or fractal gas in a "
        "shock tube or the sinusoidal potential of eq 3.1), settle it if it has constant-pressure "
        "boundaries, run it and write its snapshots t<time>.nc (t = 0 after settling) into "
        "--out-dir. The folder appears only when the run is complete; a killed run resumes from "
        "the checkpoints kept beside it in .<name>.partial/.",
    )
    # the scene names are not listed here: that would import the engine to build the parser
    p.add_argument("--scene", required=True, metavar="SCENE",
                   help="a row of Table 3.1 (e.g. sp-uniform, st-m10-clumps0.1, sp-fractal2.2) "
                   "or an oblique shock (sp-oblique45-clumps0.1); an unknown name lists them all")
    p.add_argument("--n", type=int, required=True, metavar="N", help="about how many particles")
    p.add_argument("--seed", type=int, default=1, help="random seed of the distribution (1)")
    p.add_argument("--out-dir", required=True, metavar="DIR", help="run folder to create")
    p.add_argument("--times", type=float, nargs="+", metavar="T",
                   help="output times (multiples of 0.05; default: the scene's)")
    p.add_argument("--alpha", type=float, help="viscosity alpha (default: the scene's)")
    p.add_argument("--beta", type=float, help="viscosity beta (default: the scene's)")
    p.add_argument("--settle-crossings", type=float, default=2.0, metavar="C",
                   help="settling time in sound crossings of the clump radius (2)")
    p.add_argument("--settle-segments", type=int, default=8, metavar="K",
                   help="velocity resets while settling (8)")
    _add_long_run_options(p)
    p.set_defaults(run=_run_ch3_run, parser=p)


def _run_ch3_run(args):
    import shutil

    p = args.parser
    if args.scene not in _scenes():
        p.error(f"--scene {args.scene}: unknown scene, choose from {', '.join(_scenes())}")
    if args.n < 100:
        p.error(f"--n {args.n}: must be an integer >= 100")
    if args.seed < 0:
        p.error(f"--seed {args.seed}: must be >= 0")
    from galsph.experiments.chapter3 import DT_MAX

    for t in args.times or []:
        finite_number(p, "--times", t, 0.0)
        if abs(t / DT_MAX - round(t / DT_MAX)) >= 1e-9:
            p.error(f"--times {t}: must be a multiple of {DT_MAX}")
    for flag in ("alpha", "beta"):
        if getattr(args, flag) is not None:
            finite_number(p, f"--{flag}", getattr(args, flag), 0.0, strict=False)
    finite_number(p, "--settle-crossings", args.settle_crossings, 0.0)
    if args.settle_segments < 1:
        p.error(f"--settle-segments {args.settle_segments}: must be >= 1")
    finite_number(p, "--checkpoint-every", args.checkpoint_every, 0.0)
    out = checked_out_dir(p, args.out_dir)
    _set_threads(p, args.threads)

    from galsph.errors import InputError, SimulationError
    from galsph.experiments.chapter3 import run_scene
    from galsph.io import remove_stale_temporaries, run_lock, write_dataset

    partial = out.with_name(f".{out.name}.partial")
    # the folders this call makes, removed on bad input; a .partial folder left by a killed
    # run (its checkpoints) is kept whatever the input
    made = [d for d in (partial, *partial.parents) if not d.exists()]

    def snapshot(ds):
        path = write_dataset(ds, partial / f"t{ds.attrs['time']:.3f}.nc")
        log.info("wrote %s (%d particle updates, %.0f s)", path, ds.attrs["particle_updates"],
                 ds.attrs["wall_time_s"])

    try:
        with run_lock(partial):  # a second ch3-run on the same --out-dir is refused
            remove_stale_temporaries(partial)
            run_scene(args.scene, args.n, args.seed, snapshot, threads=args.threads,
                      progress=sys.stderr.isatty() if args.progress is None else args.progress,
                      alpha=args.alpha, beta=args.beta, times=args.times,
                      settle_crossings=args.settle_crossings,
                      settle_segments=args.settle_segments,
                      checkpoint_dir=partial / "checkpoints",
                      checkpoint_every=args.checkpoint_every)
    except InputError as err:
        if made:
            shutil.rmtree(partial, ignore_errors=True)
            for folder in made[1:]:  # then the empty parents it had to make
                _rmdir(folder)
        p.error(str(err))
    except SimulationError as err:
        print(f"galsph: simulation failed: {err}", file=sys.stderr)
        return 1
    shutil.rmtree(partial / "checkpoints", ignore_errors=True)
    if out.exists():
        shutil.rmtree(out)
    partial.rename(out)
    log.info("wrote %s", out)
    return 0


def _rmdir(folder):
    """Remove `folder` if it is empty."""
    try:
        folder.rmdir()
    except OSError:
        pass


def _add_dispersion(subparsers):
    p = subparsers.add_parser(
        "dispersion",
        help="velocity dispersion against size of a finished ch3-run (Section 3.2.4)",
        description="Measure sigma(r) of the shocked gas in spheres centred on the densest "
        "shocked particles, for every snapshot after t = 0 of "
        "a `galsph ch3-run` folder (or those of --times), and write one CSV row per time, "
        "velocity component and size.",
    )
    p.add_argument("--run-dir", required=True, metavar="DIR", help="folder of a ch3-run")
    p.add_argument("--out", required=True, metavar="FILE.csv", help="output CSV table")
    p.add_argument("--times", type=float, nargs="+", metavar="T", help="only these snapshots")
    p.add_argument("--size-min", type=float, default=0.01, metavar="R", help="smallest r (0.01)")
    p.add_argument("--size-max", type=float, default=1.0, metavar="R", help="largest r (1)")
    p.add_argument("--n-sizes", type=int, default=15, metavar="K",
                   help="sizes, log-spaced (15)")
    p.add_argument("--max-regions", type=int, default=50, metavar="K",
                   help="regions per size at most (50)")
    p.add_argument("--min-particles", type=int, default=10, metavar="K",
                   help="shocked particles a region needs to count (10)")
    p.add_argument("--selection", choices=["energy", "density", "dense"], nargs="+",
                   default=["energy"], metavar="RULE",
                   help="shocked gas, one or more of: energy (specific energy changed by >= "
                   "TOL x v0^2/2; the default), density (the thesis's literal rule, denser than "
                   "the densest pre-shock gas), dense (the denser half of the energy rule's); "
                   "each gives its own rows (column selection)")
    p.add_argument("--tolerance", type=float, default=0.1, metavar="TOL",
                   help="energy change that marks gas as shocked, in units of v0^2/2 (0.1)")
    p.add_argument("--los-step", type=float, metavar="DEG",
                   help="also the line-of-sight projections at 0, DEG, 2 DEG, ... < 360 degrees "
                   "in the xy plane (Fig 3.10)")
    p.add_argument("--threads", type=int, metavar="N", help="numba threads")
    p.set_defaults(run=_run_dispersion, parser=p)


def _run_dispersion(args):
    p = args.parser
    run_dir = Path(args.run_dir)
    if not run_dir.is_dir():
        p.error(f"--run-dir {args.run_dir}: "
                + ("is not a folder" if Path(args.run_dir).exists() else "no such folder"))
    finite_number(p, "--size-min", args.size_min, 0.0)
    finite_number(p, "--size-max", args.size_max, args.size_min)
    if args.n_sizes < 2:
        p.error(f"--n-sizes {args.n_sizes}: must be >= 2")
    if args.max_regions < 1:
        p.error(f"--max-regions {args.max_regions}: must be >= 1")
    if args.min_particles < 2:
        p.error(f"--min-particles {args.min_particles}: must be >= 2")
    if args.los_step is not None:
        finite_number(p, "--los-step", args.los_step, 0.0)
    finite_number(p, "--tolerance", args.tolerance, 0.0)
    for t in args.times or []:
        finite_number(p, "--times", t, 0.0, strict=False)
    out = checked_output(p, args.out, ".csv")
    initial_path = run_dir / "t0.000.nc"
    if not initial_path.is_file():
        p.error(f"--run-dir {args.run_dir}: no t0.000.nc (not a finished ch3-run folder)")
    found = {float(f.stem[1:]): f for f in run_dir.glob("t*.nc")
             if f.stem[1:].replace(".", "", 1).isdigit()}
    times = sorted(t for t in found if t > 0) if args.times is None else args.times
    missing = [t for t in times if round(t, 3) not in found]
    if missing:
        p.error(f"--times: no snapshot at t = {missing[0]:g} in {args.run_dir}")
    if not times:
        p.error(f"--run-dir {args.run_dir}: no snapshot after t = 0")
    _set_threads(p, args.threads)

    import numpy as np
    import pandas as pd

    from galsph.experiments.chapter3 import measure_dispersion, read_snapshot
    from galsph.io import write_csv

    initial = _read_input(p, "--run-dir", initial_path, read_snapshot)
    snapshots = [_read_input(p, "--run-dir", found[round(t, 3)], read_snapshot) for t in times]
    angles = (np.arange(0.0, 360.0 - 1e-9, args.los_step) if args.los_step is not None
              else ())
    sizes = np.logspace(np.log10(args.size_min), np.log10(args.size_max), args.n_sizes)
    with input_errors(p):
        table = pd.concat([measure_dispersion(initial, snapshots, sizes, angles,
                                              args.max_regions, args.min_particles, rule,
                                              args.tolerance)
                           for rule in dict.fromkeys(args.selection)], ignore_index=True)
    write_csv(table, out)
    log.info("wrote %s (%d rows)", out, len(table))
    return 0


def _add_mass_loading(subparsers):
    p = subparsers.add_parser(
        "mass-loading",
        help="semi-analytic mass-loading sigma(r) over seeds (thesis Section 3.2.6, Fig 3.11)",
        description="Build the initial distribution of a sinusoidal-potential scene for seeds "
        "1..K, give each cell of a grid across the central plane the momentum-conserving "
        "velocity of the mass within l of it on either side (l = 0.2 clumps, 0.6 fractals; "
        "v0 = 1), and measure sigma against size on those cells as in Section 3.2.4.",
    )
    p.add_argument("--distribution", required=True, choices=["clumps0.1", "fractal2.2",
                                                               "fractal2.7"])
    p.add_argument("--n", type=int, required=True, metavar="N",
                   help="particles (0 with a fractal: all N^H points)")
    p.add_argument("--seeds", type=int, default=20, metavar="K", help="seeds 1..K (20)")
    p.add_argument("--cell", type=float, default=1 / 32, metavar="D",
                   help="grid cell side (1/32)")
    p.add_argument("--size-min", type=float, default=0.01, metavar="R")
    p.add_argument("--size-max", type=float, default=1.0, metavar="R")
    p.add_argument("--n-sizes", type=int, default=15, metavar="K")
    p.add_argument("--max-regions", type=int, default=50, metavar="K")
    p.add_argument("--min-particles", type=int, default=10, metavar="K",
                   help="cells a region needs to count (10)")
    p.add_argument("--out", required=True, metavar="FILE.csv", help="output CSV table")
    p.add_argument("--threads", type=int, metavar="N", help="numba threads")
    p.set_defaults(run=_run_mass_loading, parser=p)


def _run_mass_loading(args):
    p = args.parser
    if args.n < 0 or (args.n == 0 and not args.distribution.startswith("fractal")) or (
            0 < args.n < 100):
        p.error(f"--n {args.n}: must be >= 100 (or 0 for all the points of a fractal)")
    if args.seeds < 1:
        p.error(f"--seeds {args.seeds}: must be >= 1")
    finite_number(p, "--cell", args.cell, 0.0)
    finite_number(p, "--size-min", args.size_min, 0.0)
    finite_number(p, "--size-max", args.size_max, args.size_min)
    if args.n_sizes < 2:
        p.error(f"--n-sizes {args.n_sizes}: must be >= 2")
    _at_least(p, "--max-regions", args.max_regions, 1)
    _at_least(p, "--min-particles", args.min_particles, 2)
    out = checked_output(p, args.out, ".csv")
    _set_threads(p, args.threads)

    import numpy as np

    from galsph.experiments.chapter3 import mass_loading_table
    from galsph.io import write_csv

    sizes = np.logspace(np.log10(args.size_min), np.log10(args.size_max), args.n_sizes)
    with input_errors(p):
        table = mass_loading_table(args.distribution, args.n, range(1, args.seeds + 1),
                                   args.cell, sizes, args.max_regions, args.min_particles)
    write_csv(table, out)
    log.info("wrote %s", out)
    return 0


# --- disk: thesis Sections 4.5-4.6 and 6.1 --------------------------------------------------------

# the SPH options of a disk run (SPHParameters fields; config disk.runs[].sph)
_DISK_SPH = ("integrator", "alpha", "beta", "courant", "force_factor", "force_criterion",
             "signal_speed", "timestepping", "min_neighbours", "h_tolerance", "limiter_levels",
             "wake_up")


def _add_disk(subparsers):
    p = subparsers.add_parser(
        "disk",
        help="SPH run of the gas disk in the spiral potential (thesis Sections 4.5, 6.1)",
        description="Evolve isothermal gas from initial conditions made by `galsph ics` in the "
        "potential stored with them, writing one netCDF snapshot per output time, a run log "
        "and checkpoints into --out-dir; a killed run started again resumes.",
    )
    p.add_argument("--ics", required=True, metavar="ICS.nc", help="initial conditions")
    phase = p.add_mutually_exclusive_group(required=True)
    phase.add_argument("--temperature", type=float, metavar="K",
                       help="one temperature for all gas (thesis: 10, 50, 100, 1000, 1e4 K)")
    phase.add_argument("--two-phase", action="store_true",
                       help="keep the two temperatures of the initial conditions (Section 6.1)")
    p.add_argument("--t-end", type=float, required=True, metavar="MYR", help="end time (Myr)")
    p.add_argument("--snapshot-every", type=float, default=10.0, metavar="MYR",
                   help="snapshot interval (Myr, default 10); t-end must be a multiple")
    p.add_argument("--out-dir", required=True, metavar="DIR", help="output folder")
    sph = p.add_argument_group("SPH options (config disk.runs[].sph; default: the engine's, "
                               "but for those that say otherwise here)")
    add_parameter_options(sph, SPHParameters, _DISK_SPH, help={
        "integrator": "time integrator (default leapfrog here)",
        "alpha": "viscosity alpha (default 1)",
        "force_criterion": "acceleration in the step criterion 0.25 sqrt(h/|a|): the SPH one "
                           "alone (hydro, default here: the galactic field does not set the "
                           "step, about 30% fewer updates) or SPH + field (total; "
                           "benchmarks/2026-12-18-amd-epyc-2vcpu/)",
        "signal_speed": "signal speed of the Courant condition: c + beta max|mu| (phantom, "
                        "default here) or c + h|div v| + 1.2 (alpha c + beta max|mu|) "
                        "(monaghan1989, the engine's default elsewhere; "
                        "benchmarks/2026-12-18-signal-speed/)"})
    p.add_argument("--self-gravity", action="store_true",
                   help="the gas's own gravity (Barnes-Hut tree, softened by each particle's h; "
                   "thesis Section 7.2) besides the galactic potential")
    p.add_argument("--gravity-theta", type=float, metavar="THETA",
                   help="opening angle of the gravity tree, 0 < THETA <= 1.5 (default 0.5)")
    p.add_argument("--disk-mass", type=float, metavar="MSUN",
                   help="rescale the particle masses to this total (Msun; the thesis's nominal "
                   "disk is 5e8, Fig 7.1's 2e9): without self-gravity the same as rescaling "
                   "after the run, with it a different disk")
    p.add_argument("--stellar-disk", metavar="DIR",
                   help="a `galsph stellar-disk` run: the gas feels its rigid halo and its stars "
                   "(interpolated between their snapshots) instead of the potential stored with "
                   "the initial conditions (thesis Fig 7.2)")
    p.add_argument("--sink-density", type=float, metavar="CM3",
                   help="with --self-gravity: gas denser than this (H atoms per cm^3) may "
                   "collapse into sink particles (Bate, Bonnell & Price 1995); default: no sinks")
    p.add_argument("--sink-radius", type=float, metavar="PC",
                   help="the sinks' accretion radius (pc), needed with --sink-density")
    _add_long_run_options(p)
    p.set_defaults(run=_run_disk, parser=p)


def _run_disk(args):
    from galsph.io import read_dataset

    p = args.parser
    if args.temperature is not None:
        finite_number(p, "--temperature", args.temperature, 0.0)
    finite_number(p, "--t-end", args.t_end, 0.0)
    finite_number(p, "--snapshot-every", args.snapshot_every, 0.0)
    finite_number(p, "--checkpoint-every", args.checkpoint_every, 0.0)
    sph_options = check_parameters(p, SPHParameters, args, _DISK_SPH)
    _optional_numbers(p, args, {"sink_density": (0.0, True), "sink_radius": (0.0, True),
                                "disk_mass": (0.0, True)})
    if args.sink_density is not None and not args.self_gravity:
        p.error("--sink-density needs --self-gravity")
    if (args.sink_density is None) != (args.sink_radius is None):
        p.error("--sink-density and --sink-radius go together")
    if args.gravity_theta is not None:
        if not 0.0 < args.gravity_theta <= 1.5:
            p.error(f"--gravity-theta {args.gravity_theta:g}: must lie in (0, 1.5]")
        if not args.self_gravity:
            p.error("--gravity-theta needs --self-gravity")
    out_dir = checked_out_dir(p, args.out_dir)
    _set_threads(p, args.threads)

    from galsph import units
    from galsph.errors import InputError, SimulationError
    from galsph.experiments.disk import ICS_KIND, ICS_VARIABLES, run_disk, snapshot_times

    try:
        snapshot_times(args.t_end, args.snapshot_every)
    except InputError:
        p.error(f"--t-end {args.t_end:g}: must be a whole number of --snapshot-every "
                f"{args.snapshot_every:g} Myr intervals")
    variables = ICS_VARIABLES + (("temperature",) if args.two_phase else ())
    ics = _read_input(p, "--ics", args.ics, lambda f: read_dataset(
        f, ICS_KIND, variables, ("potential",)))
    try:
        paths = run_disk(ics, out_dir, args.t_end, snapshot_every=args.snapshot_every,
                         temperature=args.temperature, two_phase=args.two_phase,
                         **sph_options,
                         gravitational_constant=units.G if args.self_gravity else None,
                         gravity_theta=args.gravity_theta,
                         disk_mass=args.disk_mass, sink_density_cm3=args.sink_density,
                         sink_radius_pc=args.sink_radius, stellar_disk=args.stellar_disk,
                         checkpoint_every=args.checkpoint_every,
                         progress=sys.stderr.isatty() if args.progress is None else args.progress)
    except InputError as err:
        p.error(str(err))
    except SimulationError as err:
        print(f"galsph: simulation failed: {err}", file=sys.stderr)
        return 1
    log.info("wrote %d snapshots to %s", len(paths), out_dir)
    return 0


# --- zoom: thesis Section 7.2, Fig 7.3 -------------------------------------------------------

# --- stellar-disk: thesis Section 7.2, Fig 7.2 ---------------------------------------------------

_STELLAR_MODEL = ("disk_mass", "scale_length", "scale_height", "r_max", "q_toomre", "r_match",
                  "softening")


def _add_stellar_disk(subparsers):
    from galsph.ics.stellar_disk import StellarDiskModel

    p = subparsers.add_parser(
        "stellar-disk",
        help="N-body run of a live stellar disk whose pull a gas disk can feel (Section 7.2)",
        description="Draw an exponential disk of star particles with a given Toomre Q in the "
        "rigid halo of the thesis potential and evolve it under its own tree gravity "
        "(collisionless, leapfrog), writing stars_<t>Myr.nc every --snapshot-every Myr into "
        "--out-dir (t = 0 is the initial conditions). Run again, it resumes from its last "
        "snapshot. `galsph disk --stellar-disk DIR` runs gas in its potential (Fig 7.2).",
    )
    p.add_argument("--n", type=int, required=True, help="number of star particles")
    p.add_argument("--out-dir", required=True, metavar="DIR", help="output folder")
    p.add_argument("--t-end", type=float, required=True, metavar="MYR", help="end time (Myr)")
    p.add_argument("--dt", type=float, default=0.5, metavar="MYR",
                   help="the leapfrog's step (Myr, default 0.5)")
    p.add_argument("--snapshot-every", type=float, default=5.0, metavar="MYR",
                   help="snapshot interval (Myr, default 5): a gas run interpolates between "
                   "snapshots; t-end must be a multiple, and of --dt")
    p.add_argument("--theta", type=float, default=0.5,
                   help="opening angle of the gravity tree, 0 < THETA <= 1.5 (default 0.5)")
    p.add_argument("--seed", type=int, default=1, help="random seed (default 1)")
    model = p.add_argument_group("the disk (galsph.ics.stellar_disk.StellarDiskModel)")
    add_parameter_options(model, StellarDiskModel, _STELLAR_MODEL)
    _add_threads_and_progress(p)
    p.set_defaults(run=_run_stellar_disk, parser=p)


def _run_stellar_disk(args):
    from galsph.ics.stellar_disk import StellarDiskModel

    p = args.parser
    _at_least(p, "--n", args.n, 100)
    if args.seed < 0:
        p.error(f"--seed {args.seed}: must be >= 0")
    for flag in ("t_end", "dt", "snapshot_every"):
        finite_number(p, "--" + flag.replace("_", "-"), getattr(args, flag), 0.0)
    if not 0.0 < args.theta <= 1.5:
        p.error(f"--theta {args.theta:g}: must lie in (0, 1.5]")
    options = check_parameters(p, StellarDiskModel, args, _STELLAR_MODEL)
    out_dir = checked_out_dir(p, args.out_dir)
    _set_threads(p, args.threads)

    from galsph.experiments.disk import snapshot_times
    from galsph.experiments.stellar_disk import run_stellar_disk
    from galsph.ics.stellar_disk import make_stellar_disk

    with input_errors(p):
        snapshot_times(args.t_end, args.snapshot_every)
        ics = make_stellar_disk(StellarDiskModel(**options), args.n, seed=args.seed)
        paths = run_stellar_disk(
            ics, out_dir, args.t_end, dt=args.dt, snapshot_every=args.snapshot_every,
            theta=args.theta,
            progress=sys.stderr.isatty() if args.progress is None else args.progress)
    log.info("wrote %d snapshots to %s", len(paths), out_dir)
    return 0


def _add_zoom(subparsers):
    p = subparsers.add_parser(
        "zoom",
        help="re-run a section of a disk run at K times the mass resolution (Section 7.2)",
        description="Split the particles that lie in a square section (all z) of a `galsph "
        "disk` run at --time, plus a buffer, K ways at their positions in the run's snapshot at "
        "--start, and run the whole disk again from --start to --time with the run's potential "
        "and SPH settings. Writes what `galsph disk` writes, with `refinement` and `parent` per "
        "particle, and zoom_report.csv (the coarse mass fraction inside the section); exit "
        "status 1 if coarse gas carries more than 1% of the section's mass at --time.",
    )
    p.add_argument("--run-dir", required=True, metavar="DIR", help="the global disk run")
    p.add_argument("--time", type=float, required=True, metavar="MYR",
                   help="the time of the section (a snapshot of the run)")
    p.add_argument("--start", type=float, required=True, metavar="MYR",
                   help="the snapshot the split particles start from (before --time)")
    p.add_argument("--centre", type=float, nargs=2, required=True, metavar=("X", "Y"),
                   help="centre of the section at --time (kpc, in the --frame)")
    p.add_argument("--frame", choices=["snapshot", "pattern"], default="snapshot",
                   help="frame of --centre: the snapshot's own (default) or the one rotating "
                   "with the spiral pattern, as the map figures are drawn")
    p.add_argument("--size", type=float, required=True, metavar="KPC",
                   help="side of the square section (kpc)")
    p.add_argument("--factor", type=int, required=True, metavar="K",
                   help="children per split particle (at least 2)")
    p.add_argument("--buffer", type=float, metavar="KPC",
                   help="margin around the section whose particles are split too (kpc; "
                   "default half the size)")
    p.add_argument("--snapshot-every", type=float, metavar="MYR",
                   help="snapshot interval (Myr; default the global run's)")
    p.add_argument("--out-dir", required=True, metavar="DIR", help="output folder")
    _add_long_run_options(p)
    p.set_defaults(run=_run_zoom, parser=p)


def _run_zoom(args):
    p = args.parser
    finite_number(p, "--time", args.time, 0.0)
    finite_number(p, "--start", args.start, 0.0, strict=False)
    if not args.start < args.time:
        p.error(f"--start {args.start:g}: must be before --time {args.time:g} Myr")
    for value in args.centre:
        finite_number(p, "--centre", value)
    finite_number(p, "--size", args.size, 0.0)
    if args.factor < 2:
        p.error(f"--factor {args.factor}: must be at least 2")
    if args.buffer is not None:
        finite_number(p, "--buffer", args.buffer, 0.0, strict=False)
    if args.snapshot_every is not None:
        finite_number(p, "--snapshot-every", args.snapshot_every, 0.0)
    finite_number(p, "--checkpoint-every", args.checkpoint_every, 0.0)
    out_dir = checked_out_dir(p, args.out_dir)
    _set_threads(p, args.threads)

    from galsph.errors import InputError, SimulationError
    from galsph.experiments.zoom import zoom

    try:
        paths = zoom(args.run_dir, args.time, args.start, tuple(args.centre), args.size,
                     args.factor, out_dir, buffer=args.buffer, frame=args.frame,
                     snapshot_every=args.snapshot_every, checkpoint_every=args.checkpoint_every,
                     progress=sys.stderr.isatty() if args.progress is None else args.progress)
    except InputError as err:
        p.error(str(err))
    except SimulationError as err:
        print(f"galsph: zoom failed: {err}", file=sys.stderr)
        return 1
    log.info("wrote %d snapshots to %s", len(paths), out_dir)
    return 0


# --- h2: thesis Chapter 5 (H2 post-processed over the disk runs; the single parcel) ---------------

def _add_h2_model_options(p, factor=True):
    """The constants of eqs 5.3-5.4 (unset: the thesis values, galsph.chem.h2)."""
    g = p.add_argument_group("the model (eqs 5.3-5.4; unset means the thesis value)")
    if factor:
        g.add_argument("--photodissociation-factor", type=float, default=1.0, metavar="G",
                       help="factor on zeta_diss(0) = 4.17e-11 s^-1 (Section 5.3.2, default 1)")
    g.add_argument("--dust", action=argparse.BooleanOptionalAction, default=True,
                   help="dust attenuation exp(-3.74 A_V), A_V = N_H / 1.87e21 cm^-2 "
                   "(default on: eq 5.4 has the factor, the thesis not its value)")
    g.add_argument("--recombination-efficiency", type=float, metavar="S",
                   help="S of R_gr = 2.2e-18 S T^0.5 cm^3 s^-1 (default 0.3)")
    g.add_argument("--zeta-cr", type=float, metavar="RATE",
                   help="cosmic-ray destruction rate (s^-1, default 6e-18)")
    g.add_argument("--zeta-diss0", type=float, metavar="RATE",
                   help="unshielded photodissociation rate (s^-1, default 4.17e-11)")


def _h2_parameters(p, args, factor):
    from galsph.chem.h2 import H2Parameters

    values = {"dust": args.dust, "photodissociation_factor": factor}
    for name, strict in (("recombination_efficiency", False), ("zeta_cr", False),
                         ("zeta_diss0", True)):
        value = getattr(args, name)
        if value is not None:
            finite_number(p, "--" + name.replace("_", "-"), value, 0.0, strict=strict)
            values[name] = value
    with input_errors(p):
        return H2Parameters(**values)


def _add_h2(subparsers):
    p = subparsers.add_parser(
        "h2",
        help="H2 post-processed over a disk run (thesis Sections 5.1.2, 5.3.2)",
        description="Post-process the snapshots of one `galsph disk` run with eq 5.3: the H2 "
        "fraction 2 n(H2)/n_p of every particle at every snapshot (0 at the first), as netCDF "
        "with dimensions time x particle. Unset options take the thesis values.",
    )
    p.add_argument("--run-dir", metavar="DIR", help="folder of snapshot_<t>Myr.nc files")
    p.add_argument("--initial", metavar="H2.nc",
                   help="a zoom re-simulation (galsph zoom): start from the H2 of the run it "
                   "came from, post-processed with the same options (default: none at first)")
    p.add_argument("--disk-mass-factor", type=float, default=1.0, metavar="F",
                   help="factor on every particle mass and density (Section 5.3.2, default 1)")
    p.add_argument("--out", metavar="FILE.nc", help="output netCDF")
    _add_h2_model_options(p)
    c = p.add_argument_group("column density and integration")
    c.add_argument("--column", choices=["scale-height", "smoothing-length"],
                   default="scale-height",
                   help="N(H2) = n(H2) x the local disk scale height (default, Section 5.1.1) "
                   "or x the particle's smoothing length")
    c.add_argument("--column-time", choices=["previous", "current", "midpoint"],
                   default="previous",
                   help="the column of the previous frame or sub-step (default, Section 5.1.2), "
                   "the self-consistent column of the current one, or the exponential midpoint "
                   "rule (second order)")
    c.add_argument("--substeps", type=int, default=1, metavar="N",
                   help="exponential sub-steps between two snapshots (default 1)")
    c.add_argument("--scale-height-cell", type=float, default=0.25, metavar="KPC",
                   help="side of the cells of the local scale height (default 0.25 kpc)")
    c.add_argument("--scale-height-fraction", type=float, default=2.0 / 3.0, metavar="Q",
                   help="the scale height holds this fraction of the local mass (default 2/3, "
                   "Section 4.5)")
    c.add_argument("--scale-height-min-particles", type=int, default=16, metavar="N",
                   help="fewest particles of a cell (else the cell twice as wide; default 16)")
    _add_threads_and_progress(p)
    p.add_argument("--config-yaml", metavar="FILE",
                   help="the same options as YAML keys; the command line overrides the file")
    p.set_defaults(run=_run_h2, parser=p)


def _run_h2(args):
    p = args.parser
    for flag in ("run_dir", "out"):
        if getattr(args, flag) is None:
            p.error(f"--{flag.replace('_', '-')} is required")
    out = checked_output(p, args.out)
    finite_number(p, "--disk-mass-factor", args.disk_mass_factor, 0.0)
    finite_number(p, "--photodissociation-factor", args.photodissociation_factor, 0.0)
    if args.substeps < 1:
        p.error(f"--substeps {args.substeps}: must be >= 1")
    finite_number(p, "--scale-height-cell", args.scale_height_cell, 0.0)
    finite_number(p, "--scale-height-fraction", args.scale_height_fraction, 0.0,
                   maximum=1.0)
    if args.scale_height_fraction == 1.0:
        p.error(f"--scale-height-fraction {args.scale_height_fraction}: must be < 1")
    _at_least(p, "--scale-height-min-particles", args.scale_height_min_particles, 1)
    if not Path(args.run_dir).is_dir():
        p.error(f"--run-dir {args.run_dir}: "
                + ("is not a folder" if Path(args.run_dir).exists() else "no such folder"))
    if args.initial is not None and not Path(args.initial).is_file():
        p.error(f"--initial {args.initial}: no such file")
    params = _h2_parameters(p, args, args.photodissociation_factor)
    _set_threads(p, args.threads)

    from galsph.experiments.h2 import check_series, post_process, snapshot_series
    from galsph.io import write_dataset

    with input_errors(p):
        series = snapshot_series(args.run_dir)
    _read_input(p, "--run-dir", series, check_series)  # every snapshot, before computing
    with input_errors(p):
        ds = post_process(args.run_dir, args.disk_mass_factor, args.photodissociation_factor,
                          params=params, column=args.column, column_time=args.column_time,
                          substeps=args.substeps, scale_height_cell=args.scale_height_cell,
                          scale_height_fraction=args.scale_height_fraction,
                          scale_height_min_particles=args.scale_height_min_particles,
                          initial=args.initial, progress=sys.stderr.isatty()
                          if args.progress is None else args.progress)
    write_dataset(ds, out)
    log.info("wrote %s", out)
    return 0


def _add_h2_parcel(subparsers):
    p = subparsers.add_parser(
        "h2-parcel",
        help="eq 5.3 for one parcel at fixed density and temperature (thesis Fig 5.1)",
        description="Integrate eq 5.3 for one parcel from no H2 at t = 0, its column either "
        "accumulated behind a shock (N_H = n0 v0 t) or over a fixed length; writes time (Myr), "
        "h2_fraction (2 n(H2)/n_p), h2_over_np (n(H2)/n_p), the columns and the scipy "
        "reference solution on dimension time.",
    )
    p.add_argument("--n-p", type=float, required=True, metavar="N",
                   help="number density of hydrogen nuclei (cm^-3)")
    p.add_argument("--temperature", type=float, required=True, metavar="K")
    p.add_argument("--t-end", type=float, required=True, metavar="MYR")
    p.add_argument("--column", choices=["shock", "fixed"], required=True,
                   help="shock: N_H = n0 v0 t; fixed: N_H = n_p x --column-length")
    p.add_argument("--out", required=True, metavar="FILE.nc")
    p.add_argument("--column-length", type=float, default=10.0, metavar="PC",
                   help="length of the fixed column (pc, default 10)")
    p.add_argument("--n0", type=float, default=1.0, metavar="N",
                   help="pre-shock density (cm^-3, default 1, Section 5.1.1)")
    p.add_argument("--v0", type=float, default=15.0, metavar="KMS",
                   help="shock speed (km/s, default 15, Section 5.1.1)")
    _add_h2_model_options(p)
    p.add_argument("--output-every", type=float, default=0.1, metavar="MYR",
                   help="output interval (default 0.1 Myr)")
    p.add_argument("--step", type=float, default=1e-3, metavar="MYR",
                   help="integration step (default 1e-3 Myr)")
    p.add_argument("--method", choices=["exponential", "exponential-current",
                                        "exponential-midpoint", "euler"],
                   default="exponential-midpoint",
                   help="exact exponential steps with the column of each step's start, the "
                   "self-consistent one, or the midpoint rule (default, second order); or "
                   "forward Euler")
    p.add_argument("--reference", action=argparse.BooleanOptionalAction, default=True,
                   help="also write the scipy Radau solution (default on)")
    p.set_defaults(run=_run_h2_parcel, parser=p)


def _run_h2_parcel(args):
    p = args.parser
    out = checked_output(p, args.out)
    for flag in ("n_p", "temperature", "t_end", "column_length", "n0", "v0", "output_every",
                 "step", "photodissociation_factor"):
        finite_number(p, "--" + flag.replace("_", "-"), getattr(args, flag), 0.0)
    params = _h2_parameters(p, args, args.photodissociation_factor)

    from galsph.experiments.h2 import run_parcel
    from galsph.io import write_dataset

    with input_errors(p):
        ds = run_parcel(args.n_p, args.temperature, args.t_end, args.column,
                        column_length_pc=args.column_length, n0=args.n0, v0=args.v0,
                        params=params, output_every=args.output_every, step=args.step,
                        method=args.method, reference=args.reference)
    write_dataset(ds, out)
    log.info("wrote %s", out)
    return 0


# --- clumps: thesis Sections 6.2.1-6.2.2 (molecular cloud catalogues, CF1 and CF2) ------------

def _add_clumps(subparsers):
    p = subparsers.add_parser(
        "clumps",
        help="molecular cloud catalogue of one snapshot, CF1 or CF2 (thesis Section 6.2)",
        description="Find the H2 clumps of one disk snapshot with the grid finder CF1 (H2 mass "
        "binned by particle position, density threshold) or CF2 (kernel-rendered H2 column, "
        "clumpfind) of Section 6.2.1, and write their catalogue (masses, radii, velocity "
        "dispersion, virial parameter, arm or interarm; dimension clump) as netCDF, with a CSV "
        "of the same clumps beside it.",
    )
    p.add_argument("--h2", metavar="FILE.nc", help="H2 dataset of `galsph h2`")
    p.add_argument("--time", type=float, metavar="MYR", help="snapshot time (Myr)")
    p.add_argument("--method", choices=["cf1", "cf2"], help="clump finder")
    p.add_argument("--out", metavar="CATALOGUE.nc", help="output netCDF (a .csv is written "
                   "beside it)")
    p.add_argument("--snapshot", metavar="FILE.nc",
                   help="the disk snapshot at --time (default: snapshot_<t>Myr.nc in --run-dir)")
    p.add_argument("--run-dir", metavar="DIR",
                   help="folder of the disk run (default: results/disk/<run> of the H2 "
                   "dataset's `run`, relative to the current directory)")
    p.add_argument("--extent", type=float, nargs=4, default=[-10.0, 10.0, -10.0, 10.0],
                   metavar=("XMIN", "XMAX", "YMIN", "YMAX"),
                   help="the grid (kpc, default -10 10 -10 10)")
    p.add_argument("--cell-pc", type=float, default=5.0, metavar="PC",
                   help="grid cell (pc, default 5, Section 6.2.2)")
    p.add_argument("--threshold", type=float, metavar="T",
                   help="cf1: Msun of H2 per cell (default 100); cf2: H2 column in g cm^-2 "
                   "(default 0.001), Section 6.2.2")
    p.add_argument("--connectivity", type=int, choices=[4, 8], default=8,
                   help="cell neighbours: sides (4) or sides and corners (8, default)")
    p.add_argument("--rule", choices=["highest", "nearest"], default="highest",
                   help="cf2: a cell touching several clumps joins the highest peak (default) "
                   "or the nearest (Williams et al. 1994)")
    p.add_argument("--threads", type=int, metavar="N", help="numba threads")
    p.set_defaults(run=_run_clumps, parser=p)


def _run_clumps(args):
    p = args.parser
    for flag in ("h2", "time", "method", "out"):
        if getattr(args, flag) is None:
            p.error(f"--{flag} is required")
    out = checked_output(p, args.out)
    finite_number(p, "--time", args.time)
    finite_number(p, "--cell-pc", args.cell_pc, 0.0)
    if args.threshold is not None:
        finite_number(p, "--threshold", args.threshold, 0.0)
    x_min, x_max, y_min, y_max = args.extent
    if not (all(math.isfinite(v) for v in args.extent) and x_max > x_min and y_max > y_min):
        p.error(f"--extent {' '.join(f'{v:g}' for v in args.extent)}: needs finite "
                "XMIN < XMAX and YMIN < YMAX")
    _set_threads(p, args.threads)

    from galsph.errors import InputError
    from galsph.experiments.clumps import catalogue_table, cloud_catalogue, read_h2, read_snapshot
    from galsph.experiments.disk import snapshot_path
    from galsph.experiments.h2 import h2_time_index
    from galsph.io import write_csv, write_dataset

    h2 = _read_input(p, "--h2", args.h2, read_h2)
    try:
        h2_time_index(h2, args.time)
    except InputError as err:
        p.error(f"--h2 {args.h2}: {err}")
    flag = "--snapshot"
    if args.snapshot is not None:
        snap = Path(args.snapshot)
    else:
        flag = "--run-dir"
        if args.run_dir is not None:
            run_dir = Path(args.run_dir)
        else:
            run = str(h2.attrs.get("run", ""))
            if not run:
                p.error(f"--h2 {args.h2}: has no `run` attribute; give --snapshot or --run-dir")
            run_dir = Path("results") / "disk" / run
        snap = snapshot_path(run_dir, args.time)
        if not snap.is_file():
            p.error(f"no snapshot at {args.time:g} Myr: {snap} does not exist (give --snapshot "
                    "or --run-dir)")
    written = {out.absolute(), out.with_suffix(".csv").absolute()}
    for name, path in (("--h2", args.h2), (flag, snap)):
        if Path(path).absolute() in written:
            p.error(f"--out {args.out}: would overwrite the {name} input {path}")
    snapshot = _read_input(p, flag, snap, read_snapshot)
    with input_errors(p):
        ds = cloud_catalogue(h2, snapshot, args.method, time_myr=args.time,
                             extent=tuple(args.extent), cell_pc=args.cell_pc,
                             threshold=args.threshold, connectivity=args.connectivity,
                             rule=args.rule)
    write_dataset(ds, out)
    csv = out.with_suffix(".csv")
    write_csv(catalogue_table(ds), csv)
    log.info("wrote %s (%d clumps) and %s", out, ds.sizes["clump"], csv)
    return 0


def build_parser():
    """The `galsph` argument parser, one subparser per stage."""
    parser = Parser(prog="galsph", description=__doc__.splitlines()[0])
    parser.add_argument("--version", action="version", version=f"galsph {__version__}")
    subparsers = parser.add_subparsers(dest="command", required=True, metavar="STAGE")
    _add_shocktube(subparsers)
    _add_disk(subparsers)
    _add_zoom(subparsers)
    _add_stellar_disk(subparsers)
    _add_chapter2(subparsers)
    _add_settle(subparsers)
    _add_ics(subparsers)
    _add_ch3_run(subparsers)
    _add_dispersion(subparsers)
    _add_mass_loading(subparsers)
    _add_h2(subparsers)
    _add_h2_parcel(subparsers)
    _add_clumps(subparsers)
    _add_export(subparsers)
    return parser


def main(argv=None):
    """Entry point of the `galsph` console script; returns the exit status."""
    argv = sys.argv[1:] if argv is None else list(argv)
    logging.basicConfig(level=logging.INFO, format="%(asctime)s %(name)s: %(message)s")
    parser = build_parser()
    args = parser.parse_args(argv)
    if getattr(args, "config_yaml", None):
        args = parser.parse_args(_with_yaml(argv, args.config_yaml, args.parser))
    from galsph.errors import InputError

    try:
        return args.run(args)
    except InputError as err:  # found by a stage function after the subcommand's own checks
        args.parser.error(str(err))
    except OSError as err:  # a write failed during the run: a full disk, a quota, a lost folder
        where = f"{err.filename}: " if err.filename else ""
        print(f"galsph: error: {where}{err.strerror or err}", file=sys.stderr)
        return 1
