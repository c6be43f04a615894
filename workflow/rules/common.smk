"""Helpers shared by the rules: the Paramspace of each sweep and the options of each run."""
import itertools
import os
import shlex
import sys
from pathlib import Path

import pandas as pd
import yaml
from snakemake.utils import Paramspace

from galsph.names import snapshot_name, star_snapshot_name

# Rules call the `galsph` command installed beside the Python running Snakemake, so an
# unactivated virtual environment works too.
envvars:
    "PATH",


os.environ["PATH"] = f"{Path(sys.executable).parent}{os.pathsep}{os.environ['PATH']}"


def sweep_paramspace(sweep, order, floats):
    """One Paramspace row per combination of the sweep's listed values, columns in `order`.

    Columns named in `floats` are stored as floats, so `v0: [1]` and `v0: [1.0]` name one file.
    A sweep may give `t_end_v0` (the end time in units of 1/v0, as in thesis Table 2.1)
    instead of `t_end`; it becomes `t_end = t_end_v0 / v0`.
    """
    keys = [k for k in order if k in sweep]
    rows = pd.DataFrame(itertools.product(*(sweep[k] for k in keys)), columns=keys)
    if "t_end_v0" in rows:
        rows["t_end"] = rows.pop("t_end_v0") / rows["v0"]
    columns = [k for k in order if k in rows]
    rows = rows[columns].astype({k: float for k in floats if k in rows})
    return Paramspace(rows, filename_params="*", single_wildcard="run")


def cli_options(row):
    """`--key value` options of a galsph subcommand for one Paramspace row (a boolean value
    becomes `--key` or `--no-key`)."""
    options = []
    for k, v in row.items():
        flag = k.replace("_", "-")
        if str(v) in ("True", "False"):
            options.append(f"--{flag}" if str(v) == "True" else f"--no-{flag}")
        else:
            options.append(f"--{flag} {shlex.quote(str(v))}")
    return " ".join(options)


# --- shocktube ---------------------------------------------------------------------------------

# Order of the columns, hence of the parts of each file name.
SHOCKTUBE_KEYS = ["scheme", "lattice", "eos", "v0", "resolution", "t_end", "t_end_v0", "alpha",
                  "beta", "epsilon", "source_factor", "integrator", "timestepping", "courant",
                  "force_factor", "half_length", "half_width", "pressure_free", "min_neighbours"]
SHOCKTUBE_FLOATS = ["v0", "t_end", "alpha", "beta", "epsilon", "source_factor", "courant",
                    "force_factor", "half_width"]
SHOCKTUBE_SWEEPS = {
    sweep["name"]: sweep_paramspace(sweep, SHOCKTUBE_KEYS, SHOCKTUBE_FLOATS)
    for sweep in config["shocktube"]["sweeps"]
}
if len(SHOCKTUBE_SWEEPS) < len(config["shocktube"]["sweeps"]):
    raise ValueError("config shocktube.sweeps: two sweeps have the same name")


def shocktube_runs(*sweeps):
    """(sweep, run) of every run of the named sweeps (all sweeps if none named) in the config;
    a sweep the config does not define has no runs."""
    return [(name, run) for name, space in SHOCKTUBE_SWEEPS.items()
            if not sweeps or name in sweeps for run in space.instance_patterns]


def shocktube_targets():
    """Every snapshot of every shock-tube sweep in the config."""
    return [f"results/shocktube/{name}/{run}.nc" for name, run in shocktube_runs()]


def shocktube_options(wildcards):
    """The `galsph shocktube` options of the run named by the wildcards."""
    return cli_options(SHOCKTUBE_SWEEPS[wildcards.sweep].instance(wildcards))


# --- settle and ics (workflow/rules/settle.smk) -----------------------------------------------

SETTLE = config["settle"]
ICS = config["ics"]
ICS_SETS = {s["name"]: s for s in ICS["sets"]}
if len(ICS_SETS) < len(ICS["sets"]):
    raise ValueError("config ics.sets: two sets have the same name")
N_ARMS = 4  # thesis Section 4.3; a set may ask for another number (Fig 4.8: 2)


POTENTIAL = "printed"  # the named potential variant a set settles in unless it names one


def settled_path(n, n_arms=N_ARMS, potential=POTENTIAL, spiral=True):
    """results/settle/n<N>_arms<K>.nc, with _<potential> before .nc for a variant other than the
    printed one (galsph.potentials.NAMED_POTENTIALS), or _axisymmetric for the printed one
    without its spiral."""
    if not spiral:
        if potential != POTENTIAL:
            raise ValueError("config ics.sets: spiral: false settles in the printed potential")
        tail = "_axisymmetric"
    else:
        tail = "" if potential == POTENTIAL else f"_{potential}"
    return f"results/settle/n{int(n)}_arms{int(n_arms)}{tail}.nc"


def ics_settled(wildcards):
    """The settled file that the initial conditions `wildcards.name` start from."""
    s = ICS_SETS[wildcards.name]
    return settled_path(s["n"], s.get("n_arms", N_ARMS), s.get("potential", POTENTIAL),
                        s.get("spiral", True))


def ics_options(wildcards):
    """The `galsph ics` options of the set `wildcards.name`."""
    s = ICS_SETS[wildcards.name]
    options = ["--two-phase"] if s.get("two_phase") else [f"--temperature {s['temperature']}"]
    if "disk_mass" in s:
        options.append(f"--disk-mass {s['disk_mass']}")
    return " ".join(options)


def settle_targets():
    """Every initial-conditions file of config ics.sets, the Chapter 4 figures and table."""
    return [
        *(f"results/ics/{name}.nc" for name in ICS_SETS),
        "results/figures/fig4_1.png",
        "results/figures/fig4_2.png",
        "results/tables/potential.csv",
    ]


# --- chapter 2 tables and figures (workflow/rules/figures_ch2.smk) ------------------------------

CH2 = config["chapter2"]
# product: (output folder, galsph chapter2 product, required sweeps, optional sweeps, options)
CH2_PRODUCTS = {
    "table2_1": ("tables", "table2_1", ["table2.1"], [], ""),
    "table2_2": ("tables", "table2_2", ["table2.2"], [], ""),
    "table2_3": ("tables", "table2_3", ["table2.3"], [], ""),
    "table2_4": ("tables", "table2_4", ["table2.4"], [], ""),
    "penetration_calibration": ("tables", "penetration_calibration", ["calibration"], [],
                                f"--resolution {CH2['calibration_resolution']}"),
    "fig2_1": ("figures", "fig2_1", [], [], f"--resolution {CH2['fig2_1_resolution']}"),
    "fig2_2": ("figures", "fig2_2", ["fig2.2-alpha0", "fig2.2-alpha1"], [], ""),
    "fig2_3": ("figures", "fig2_3", ["fig2.2-alpha1"], [], ""),
    "fig2_4": ("figures", "fig2_4", ["fig2.4"], [], ""),
    "fig2_5": ("figures", "fig2_5", ["table2.1"], ["fig2.5-long"], ""),
    "fig2_6": ("figures", "fig2_6", ["table2.1", "table2.4", "fig2.6"], [], ""),
    "fig2_7": ("figures", "fig2_7", ["fig2.7"], ["fig2.7-coarse"], ""),
    "fig2_8": ("figures", "fig2_8", ["fig2.8"], [], ""),
    "fig2_9": ("figures", "fig2_9", ["fig2.9"], [], ""),
    "fig2_10": ("figures", "fig2_10", ["fig2.10"], [], ""),
    "fig2_11": ("figures", "fig2_11", ["fig2.11"], [], ""),
    "ch2_speed_accuracy_mach2": ("figures", "ch2_speed_accuracy", ["speed-mach2"], [],
                                 f"--window {CH2['speed_window_mach2']}"),
    "ch2_speed_accuracy_mach20": ("figures", "ch2_speed_accuracy", ["speed-mach20"], [],
                                  f"--window {CH2['speed_window_mach20']}"),
    "ch2_penetration_mach": ("figures", "ch2_penetration_mach", ["table2.1"], ["mach-scan"], ""),
    "ch2_courant": ("figures", "ch2_courant", ["courant"], [],
                    f"--window {CH2['speed_window_mach20']}"),
    "ch2_source_term": ("figures", "ch2_source_term", ["table2.2"], [], ""),
    "ch2_failure_map": ("figures", "ch2_failure_map", ["failure-map"], ["table2.4"], ""),
    "ch2_neighbour_floor": ("figures", "ch2_neighbour_floor", ["fig2.9-eq27"], ["fig2.9"], ""),
}


def ch2_products(folder):
    """The chapter-2 products of `folder` whose required sweeps are all in the config."""
    return [name for name, (where, _, required, _, _) in CH2_PRODUCTS.items()
            if where == folder and all(s in SHOCKTUBE_SWEEPS for s in required)]


def ch2_runs(wildcards, kind):
    """Snapshots (kind "snapshot") or histories of the runs that product `wildcards.product`
    reads: every run of its sweeps in the config."""
    _, _, required, optional, _ = CH2_PRODUCTS[wildcards.product]
    folder = "" if kind == "snapshot" else "history/"
    return [f"results/shocktube/{name}/{folder}{run}.nc"
            for name, run in shocktube_runs(*required, *optional)]


def ch2_command(wildcards):
    """`galsph chapter2` product name and options of `wildcards.product`."""
    _, product, _, _, options = CH2_PRODUCTS[wildcards.product]
    return f"{product} {options}".strip()


def ch2_targets():
    """Every chapter-2 table and figure the config's sweeps allow."""
    return [*(f"results/tables/{p}.csv" for p in ch2_products("tables")),
            *(f"results/figures/{p}.png" for p in ch2_products("figures"))]


# --- disk runs (workflow/rules/disk.smk) ---------------------------------------------------------

# Settling, initial conditions, disk runs and zooms start before the shock tubes when both are
# ready: they are the workflow's longest chain (settle, ICs, the two-phase disk, its zoom, H2,
# catalogues: ~10 min on one core), and the ~200 tubes fill the other core around it instead of
# leaving a long zoom alone at the end.
LONG_CHAIN_PRIORITY = 1

DISK = config["disk"]
DISK_RUNS = {r["name"]: r for r in DISK["runs"]}
if len(DISK_RUNS) < len(DISK["runs"]):
    raise ValueError("config disk.runs: two runs have the same name")


# the runs in the fixed spiral potential, which the Chapter 4 tables and charts measure (a run
# in a live stellar disk has no fixed pattern: Fig 7.2's rules draw it)
SPIRAL_RUNS = {name: run for name, run in DISK_RUNS.items() if "stellar_disk" not in run}


def disk_times(run):
    """Snapshot times (Myr) of a disk or stellar-disk run: every snapshot_every from 0 to t_end."""
    n = round(run["t_end"] / run["snapshot_every"])
    return [k * run["snapshot_every"] for k in range(n + 1)]


def disk_snapshot(name, t):
    """Path of the snapshot of disk run `name` at t Myr."""
    return f"results/disk/{name}/{snapshot_name(t)}"


def disk_options(run):
    """The `galsph disk` options of a configured run."""
    options = ["--two-phase"] if run.get("two_phase") else [f"--temperature {run['temperature']}"]
    options += [f"--t-end {run['t_end']}", f"--snapshot-every {run['snapshot_every']}",
                f"--integrator {run.get('integrator', DISK['integrator'])}"]
    if run.get("self_gravity"):
        options.append("--self-gravity")
        if "gravity_theta" in run:
            options.append(f"--gravity-theta {run['gravity_theta']}")
    if "sink_density_cm3" in run:  # galsph disk refuses it without --self-gravity
        options.append(f"--sink-density {run['sink_density_cm3']} "
                       f"--sink-radius {run['sink_radius_pc']}")
    if "disk_mass" in run:
        options.append(f"--disk-mass {run['disk_mass']}")
    if "stellar_disk" in run:
        options.append(f"--stellar-disk {stellar_dir(run['stellar_disk'])}")
    for key, value in (run.get("sph") or {}).items():
        flag = f"--{key.replace('_', '-')}"
        options.append((flag if value else f"--no-{flag[2:]}") if isinstance(value, bool)
                       else f"{flag} {value}")
    return " ".join(options)



# --- self-gravitating disks (workflow/rules/gravity.smk) ----------------------------------------

GRAVITY = config["gravity"]
GRAVITY_FIG7_1 = GRAVITY.get("fig7_1") or {}
_self_gravitating = ([GRAVITY_FIG7_1["run"]] if GRAVITY_FIG7_1 else []) + GRAVITY["collapse"]
for _name in _self_gravitating + ([GRAVITY_FIG7_1["compare"]]
                                  if GRAVITY_FIG7_1.get("compare") else []):
    if _name not in DISK_RUNS:
        raise ValueError(f"config gravity: {_name!r} is not in disk.runs")
for _name in _self_gravitating:
    if not DISK_RUNS[_name].get("self_gravity"):
        raise ValueError(f"config gravity: disk run {_name!r} has no self_gravity")


def gravity_targets():
    """Fig 7.1 and the collapse chart, where configured."""
    targets = ["results/figures/fig7_1.png"] if GRAVITY_FIG7_1 else []
    if GRAVITY["collapse"]:
        targets.append("results/figures/gravity_collapse.png")
    return targets


# --- live stellar disks (workflow/rules/stellar_disk.smk) ---------------------------------------

STELLAR = config["stellar_disk"]
STELLAR_RUNS = {r["name"]: r for r in STELLAR["runs"]}
if len(STELLAR_RUNS) < len(STELLAR["runs"]):
    raise ValueError("config stellar_disk.runs: two runs have the same name")
STELLAR_FIG7_2 = STELLAR.get("fig7_2") or {}


def stellar_dir(name):
    return f"results/stellar/{name}"


def star_snapshot(name, t):
    """Path of the snapshot of stellar-disk run `name` at t Myr."""
    return f"{stellar_dir(name)}/{star_snapshot_name(t)}"


def star_snapshots(name):
    """Every snapshot of the stellar-disk run `name`, 0 to t_end."""
    return [star_snapshot(name, t) for t in disk_times(STELLAR_RUNS[name])]


def stellar_options(run):
    """The `galsph stellar-disk` options of a configured run (its model's too)."""
    options = [f"--n {run['n']}", f"--t-end {run['t_end']}", f"--dt {run['dt']}",
               f"--snapshot-every {run['snapshot_every']}", f"--theta {run['theta']}",
               f"--seed {run['seed']}"]
    options += [f"--{key.replace('_', '-')} {value}" for key, value in run["model"].items()]
    return " ".join(options)


for _name, _run in DISK_RUNS.items():
    if "stellar_disk" in _run:
        _stars = STELLAR_RUNS.get(_run["stellar_disk"])
        if _stars is None:
            raise ValueError(f"config disk.runs {_name}: stellar_disk {_run['stellar_disk']!r} "
                             "is not in stellar_disk.runs")
        if _run["t_end"] > _stars["t_end"]:
            raise ValueError(f"config disk.runs {_name}: t_end {_run['t_end']} outlasts its "
                             f"stellar disk ({_stars['t_end']} Myr)")
if STELLAR_FIG7_2:
    for _key in ("gas", "compare"):
        if _key in STELLAR_FIG7_2 and STELLAR_FIG7_2[_key] not in DISK_RUNS:
            raise ValueError(f"config stellar_disk.fig7_2: {STELLAR_FIG7_2[_key]!r} is not in "
                             "disk.runs")
    if "stellar_disk" not in DISK_RUNS[STELLAR_FIG7_2["gas"]]:
        raise ValueError("config stellar_disk.fig7_2: its gas run has no stellar_disk")


def stellar_targets():
    """Every stellar-disk run's last snapshot, and Fig 7.2 with its chart where configured."""
    targets = [star_snapshots(name)[-1] for name in STELLAR_RUNS]
    if STELLAR_FIG7_2:
        targets += ["results/figures/fig7_2.png", "results/figures/fig7_2_modes.png"]
    return targets


# --- zoom re-simulations (workflow/rules/zoom.smk) ----------------------------------------------

ZOOM = config["zoom"]
ZOOM_RUNS = {z["name"]: z for z in ZOOM["runs"]}
if len(ZOOM_RUNS) < len(ZOOM["runs"]):
    raise ValueError("config zoom.runs: two zooms have the same name")
ZOOM_CONVERGENCE = ZOOM.get("convergence") or {}
ZOOM_CONVERGENCE_ZOOMS = []  # its zoom and one per factor, lightest particles last
if ZOOM_CONVERGENCE:
    _of = ZOOM_RUNS.get(ZOOM_CONVERGENCE["of"])
    if _of is None:
        raise ValueError(f"config zoom.convergence.of: {ZOOM_CONVERGENCE['of']!r} is not in "
                         "zoom.runs")
    if _of.get("frame", "snapshot") != "snapshot":
        raise ValueError("config zoom.convergence.of: its zoom must give its centre in the "
                         "snapshot frame (the catalogues' frame)")
    for _k in ZOOM_CONVERGENCE["factors"]:
        if _k != _of["factor"]:
            _name = f"{_of['name']}-K{_k}"
            if _name in ZOOM_RUNS:
                raise ValueError(f"config zoom.runs {_name}: the name of a zoom of "
                                 "zoom.convergence")
            ZOOM_RUNS[_name] = {**_of, "name": _name, "factor": _k}
    ZOOM_CONVERGENCE_ZOOMS = sorted({_of["name"], *(f"{_of['name']}-K{k}" for k in
                                                    ZOOM_CONVERGENCE["factors"]
                                                    if k != _of["factor"])},
                                    key=lambda n: ZOOM_RUNS[n]["factor"])
for _zoom in ZOOM_RUNS.values():
    if _zoom["name"] in DISK_RUNS:
        raise ValueError(f"config zoom.runs {_zoom['name']}: also the name of a disk run")
    _global = DISK_RUNS.get(_zoom["run"])
    if _global is None:
        raise ValueError(f"config zoom.runs {_zoom['name']}: run {_zoom['run']!r} is not in "
                         "disk.runs")
    for _key in ("start", "time"):
        if not any(abs(t - _zoom[_key]) < 1e-9 for t in disk_times(_global)):
            raise ValueError(f"config zoom.runs {_zoom['name']}: {_key} {_zoom[_key]} is not a "
                             f"snapshot time of disk run {_zoom['run']}")
    if not _zoom["start"] < _zoom["time"]:
        raise ValueError(f"config zoom.runs {_zoom['name']}: start must be before time")
if ZOOM.get("fig7_3") and ZOOM["fig7_3"] not in ZOOM_RUNS:
    raise ValueError(f"config zoom.fig7_3: {ZOOM['fig7_3']!r} is not in zoom.runs")


def zoom_times(zoom):
    """Snapshot times (Myr) of a zoom: those of its global run from `start` to `time`."""
    return [t for t in disk_times(DISK_RUNS[zoom["run"]])
            if zoom["start"] - 1e-9 <= t <= zoom["time"] + 1e-9]


def is_run(name):
    """Whether `name` is a run with snapshots: a disk run or a zoom (a zoom is a run like the
    disk runs, in results/disk/<name>, and the H2 and cloud rules take it by name)."""
    return name in DISK_RUNS or name in ZOOM_RUNS


def run_times(name):
    """Snapshot times (Myr) of a disk run or a zoom."""
    return disk_times(DISK_RUNS[name]) if name in DISK_RUNS else zoom_times(ZOOM_RUNS[name])


def times_text(times):
    """'0-100 every 10 Myr' for an error message."""
    step = times[1] - times[0] if len(times) > 1 else 0
    return f"{times[0]:g}-{times[-1]:g} every {step:g} Myr"


def zoom_options(zoom):
    """The `galsph zoom` options of a configured zoom (but --run-dir and --out-dir)."""
    options = [f"--time {zoom['time']}", f"--start {zoom['start']}",
               f"--centre {zoom['centre'][0]} {zoom['centre'][1]}",
               f"--frame {zoom.get('frame', 'snapshot')}", f"--size {zoom['size']}",
               f"--factor {zoom['factor']}"]
    if "buffer" in zoom:
        options.append(f"--buffer {zoom['buffer']}")
    return " ".join(options)


def zoom_targets():
    """Every zoom's snapshots and report, and Fig 7.3 where configured."""
    targets = [p for name, z in ZOOM_RUNS.items()
               for p in [disk_snapshot(name, t) for t in zoom_times(z)]
               + [f"results/disk/{name}/zoom_report.csv"]]
    if ZOOM.get("fig7_3"):
        targets += ["results/figures/fig7_3.png", "results/figures/fig7_3_numbers.csv"]
    if zoom_convergence_on():
        targets += ["results/figures/zoom_convergence.png",
                    "results/figures/zoom_convergence_numbers.csv"]
    return targets


def zoom_convergence_on():
    """Whether the config asks for the zoom convergence figure and has its catalogues."""
    return bool(ZOOM_CONVERGENCE) and clump_run_ok(ZOOM_CONVERGENCE["of"])


def zoom_section_extent(zoom):
    """(xmin, xmax, ymin, ymax) kpc of a zoom's section (its snapshot frame)."""
    (cx, cy), half = zoom["centre"], 0.5 * zoom["size"]
    return [cx - half, cx + half, cy - half, cy + half]


def disk_targets():
    """The last snapshot of every configured disk run."""
    return [disk_snapshot(name, disk_times(run)[-1]) for name, run in DISK_RUNS.items()]


# --- H2 post-processing and the Chapter 5-6 H2 figures (workflow/rules/h2.smk) -----------------

H2 = config["h2"]
H2_KEYS = ["disk_mass_factor", "photodissociation_factor"]
H2_SWEEPS = {s["name"]: (s["run"], sweep_paramspace(s, H2_KEYS, H2_KEYS)) for s in H2["sweeps"]}
if len(H2_SWEEPS) < len(H2["sweeps"]):
    raise ValueError("config h2.sweeps: two sweeps have the same name")
H2_VARIANTS = {v["name"]: v for v in H2["variants"]["list"]}
H2_FIG = H2["figures"]
# Fig 5.1: (n_p, T) of the left (T = 20 K) and right (n_p = 1400 cm^-3) panels
H2_PARCELS = [(60.0, 20.0), (600.0, 20.0), (6000.0, 20.0), (1400.0, 10.0), (1400.0, 100.0),
              (1400.0, 1000.0)]


def _h2_check_runs():
    """Every run the h2 section names must be a configured disk run (one clear error)."""
    named = {"h2.runs": H2["runs"], "h2.variants.runs": H2["variants"]["runs"],
             "h2.resolution_runs": H2["resolution_runs"],
             "h2.figures.fig5_4_runs": H2_FIG["fig5_4_runs"],
             "h2.figures.fig5_5_runs": H2_FIG["fig5_5_runs"],
             **{f"h2.figures.{k}": [H2_FIG[k]] for k in ("single_run", "two_phase_run",
                                                         "fig5_3_run") if H2_FIG.get(k)},
             **{f"h2.sweeps {n}": [run] for n, (run, _) in H2_SWEEPS.items()}}
    for where, runs in named.items():
        for run in runs:
            if not is_run(run):
                raise ValueError(f"config {where}: {run!r} is not a run of config disk.runs "
                                 "or zoom.runs")


if H2["enabled"]:
    _h2_check_runs()


def h2_point(F=1.0, G=1.0):
    """File name (no folder) of the sweep point disk mass x F, photodissociation x G."""
    return f"disk_mass_factor~{float(F)}_photodissociation_factor~{float(G)}"


def h2_path(run, F=1.0, G=1.0):
    return f"results/h2/{run}/{h2_point(F, G)}.nc"


def h2_variant_path(run, variant):
    return f"results/h2/{run}/variant~{variant}.nc"


def h2_run_snapshots(name):
    """Every snapshot of run `name`: the input of its post-processing."""
    return [disk_snapshot(name, t) for t in run_times(name)]


def h2_initial(name, path):
    """For a zoom, the same post-processing (`path`: results/h2/<zoom>/<file>) of the run it
    came from, where its H2 starts (galsph h2 --initial); nothing for a disk run."""
    if name not in ZOOM_RUNS:
        return []
    return [path.replace(f"results/h2/{name}/", f"results/h2/{ZOOM_RUNS[name]['run']}/", 1)]


def h2_model_options(overrides=None):
    """`galsph h2` options of config h2.model, with a variant's overrides."""
    model = {**H2["model"], **(overrides or {})}
    model.pop("name", None)
    return cli_options({k: model[k] for k in sorted(model)})


def h2_sweep_paths(name):
    run, space = H2_SWEEPS[name]
    return [f"results/h2/{run}/{p}.nc" for p in space.instance_patterns]


def h2_parcel_path(column, n_p, temperature):
    return f"results/h2/parcel/column~{column}_n_p~{float(n_p)}_temperature~{float(temperature)}.nc"


def h2_parcel_paths():
    return [h2_parcel_path(c, n, t) for c in ("shock", "fixed") for n, t in H2_PARCELS]


def h2_snapshot_at(run, t):
    """The snapshot of `run` at t Myr; a clear error if the run has no snapshot then."""
    times = run_times(run)
    if not any(abs(float(t) - s) < 1e-6 for s in times):
        raise ValueError(f"config h2.figures: run {run} has no snapshot at {t} Myr "
                         f"(its snapshots: {times_text(times)})")
    return disk_snapshot(run, t)


def h2_final_snapshot(run):
    return disk_snapshot(run, run_times(run)[-1])


def h2_sweep_for_figures():
    """The sweep of Figs 5.8-5.9: the first in config h2.sweeps (none: no such figures)."""
    return next(iter(H2_SWEEPS), None)


H2_FIGURES = ["fig5_1", "fig5_2", "fig5_3", "fig5_4", "fig5_5", "fig5_6", "fig5_7", "fig6_4",
              "fig6_5", "fig6_6", "h2_integration", "h2_variants", "h2_resolution"]
H2_SWEEP_FIGURES = ["fig5_8", "fig5_9", "fig5_10"]
H2_NUMBERED = ["fig5_1", "fig5_2", "fig5_3", "fig5_7", "fig5_8", "fig5_9", "fig6_4", "fig6_5",
               "fig6_6", "h2_integration", "h2_variants", "h2_resolution"]


def h2_figures():
    """The H2 figures the config allows (the sweep figures need a sweep)."""
    return H2_FIGURES + (H2_SWEEP_FIGURES if h2_sweep_for_figures() else [])


def h2_targets():
    """Every H2 product: the post-processed runs, sweeps, variants, parcels, figures, table
    (none with config h2.enabled false)."""
    if not H2["enabled"]:
        return []
    paths = [h2_path(run) for run in H2["runs"]]
    for name in H2_SWEEPS:
        paths += h2_sweep_paths(name)
    paths += [h2_variant_path(run, v) for run in H2["variants"]["runs"] for v in H2_VARIANTS]
    paths += h2_parcel_paths()
    paths += [f"results/figures/{f}.png" for f in h2_figures()]
    paths.append("results/tables/h2_summary.csv")
    return list(dict.fromkeys(paths))


# --- Chapter 4 and Section 6.2 figures and tables (workflow/rules/figures_ch4.smk) ------------

CH4 = config["chapter4"]
CH4_ROLES = {role: name for role, name in CH4["runs"].items() if name in DISK_RUNS}
CH4_CONVERGENCE = [name for name in CH4["convergence"] if name in DISK_RUNS]


def ch4_time(name, t):
    """The snapshot time of disk run `name` nearest t Myr (the last one if the run is shorter)."""
    return min(disk_times(DISK_RUNS[name]), key=lambda s: (abs(s - t), -s))


def ch4_snapshot(role, t):
    name = CH4_ROLES[role]
    return disk_snapshot(name, ch4_time(name, t))


def ch4_all_snapshots(role):
    name = CH4_ROLES[role]
    return [disk_snapshot(name, t) for t in disk_times(DISK_RUNS[name])]


# product: (module, [(role, thesis time)] or ("all", role), extra outputs, options)
CH4_FIGURES = {
    "fig4_3": ("ch4", [("t50", 0), ("t50", 100), ("t50", 280)], [], ""),
    "fig4_4": ("ch4", [("t10", 100), ("t100", 100), ("t1000", 100), ("t10000", 100)], [], ""),
    "fig4_5": ("ch4", [("t50", 100), ("t1000", 100), ("t10000", 100)], [], ""),
    "fig4_6": ("ch4", [("t50", 50), ("t50", 100), ("t50", 150)], [], ""),
    "fig4_7": ("ch4", [("t50", 100)], [], ""),
    "fig4_8": ("ch4", [("n2_t100", 100), ("n2_t10000", 100)], [], ""),
    "fig4_9": ("ch4", [("t50", 10), ("t50", 50)], [], ""),
    "fig4_11": ("ch4", ("all", "tracks"), ["fig4_11_numbers.csv"], ""),
    "fig4_12": ("ch4", ("all", "tracks"), [], ""),
    "fig4_13": ("ch4", ("all", "tracks"), [], ""),
    "fig4_14": ("ch4", [("t50", 0), ("t50", 140), ("t50", 280)], [], ""),
    "fig4_15": ("ch4", [("t50", 50)], [], ""),
    "fig4_16": ("ch4", [("t50", 100)], [], ""),
    "fig4_17": ("ch4", [("t50", 0), ("t50", 60), ("t50", 160), ("t50", 260)], [], ""),
    "fig4_18": ("ch4", [("t50", 80), ("t50", 120), ("t50", 160)], [],
                "--extent " + " ".join(str(v) for v in CH4["fig4_18_extent"])),
    "fig4_19": ("ch4", [("t100", 220), ("t1000", 220), ("t10000", 220)], [], ""),
    "fig4_20": ("ch4", [("t50", 100), ("t50", 160)], ["fig4_20_members.csv"], ""),
    "fig4_21": ("ch4", [("t1000", 180), ("t1000", 220)], ["fig4_21_members.csv"], ""),
    "fig4_22": ("ch4", ("all", "tracks"), [], ""),
    "fig6_1": ("ch6", [("two_phase", 60), ("two_phase", 140), ("two_phase", 220)], [], ""),
    "fig6_2": ("ch6", [("two_phase", 100)], [], ""),
    "fig6_3": ("ch6", [("two_phase", 100), ("t50", 100)], [], ""),
}


def ch4_roles_of(spec):
    return [spec[1]] if spec[0] == "all" else [role for role, _ in spec]


def ch4_figure_inputs(spec):
    if spec[0] == "all":
        return ch4_all_snapshots(spec[1])
    return [ch4_snapshot(role, t) for role, t in spec]


def ch4_figure_options(spec):
    if spec[0] == "all":
        return ""
    return "--thesis-times " + " ".join(str(t) for _, t in spec)


CH4_MADE = {p: s for p, s in CH4_FIGURES.items()
            if all(role in CH4_ROLES for role in ch4_roles_of(s[1]))}


def ch4_targets():
    """Every Chapter 4 / Section 6.2 product the config's runs allow."""
    targets = [f"results/figures/{p}.png" for p in CH4_MADE]
    if "settled" in CH4 and CH4["settled"] is not None:
        targets.append("results/figures/fig4_10.png")
    if SPIRAL_RUNS:
        targets.append("results/tables/disk_summary.csv")
        targets.append("results/tables/ch4_thesis_comparison.csv")
        targets.append("results/figures/disk_rings.png")
    if CH4_CONVERGENCE:
        targets.append("results/figures/ch4_convergence.png")
    if "two_phase" in CH4_ROLES and "t50" in CH4_ROLES:
        targets.append("results/tables/ch6_two_phase.csv")
    return targets


def ch4_comparison_inputs():
    inputs = {"summary": "results/tables/disk_summary.csv"}
    if "fig4_3" in CH4_MADE:
        inputs["fig4_3"] = "results/figures/fig4_3.csv"
    if "fig4_11" in CH4_MADE:
        inputs["arm_numbers"] = "results/figures/fig4_11_numbers.csv"
    if "two_phase" in CH4_ROLES and "t50" in CH4_ROLES:
        inputs["two_phase"] = "results/tables/ch6_two_phase.csv"
    return inputs


def h2_figure_outputs(name):
    """png, csv (and numbers) of an H2 figure."""
    out = {"png": f"results/figures/{name}.png", "csv": f"results/figures/{name}.csv"}
    if name in H2_NUMBERED:
        out["numbers"] = f"results/figures/{name}_numbers.csv"
    return out


def h2_runs_arg(runs):
    """`LABEL=H2.nc ...` of runs at the default point, for the figure commands."""
    return " ".join(f"{r}={h2_path(r)}" for r in runs)


def h2_variant_items():
    """(run:variant, path) of every run of config h2.variants, its default first."""
    items = []
    for run in H2["variants"]["runs"]:
        items.append((f"{run}:default", h2_path(run)))
        items += [(f"{run}:{v}", h2_variant_path(run, v)) for v in H2_VARIANTS]
    return items


# --- molecular cloud catalogues and their figures (workflow/rules/clumps.smk) ------------------

CLUMPS = config["clumps"]
CLUMPS_LV = CLUMPS["lv"]


def clump_time(t):
    """The time (Myr) as it appears in a catalogue's file name: 100, 2, 7.5."""
    return f"{float(t):g}"


def clump_path(run, method, t):
    return f"results/clumps/{run}/{method}_t{clump_time(t)}.nc"


def clump_lv_path(run, t):
    return f"results/clumps/{run}/lv_t{clump_time(t)}.nc"


def clump_run_ok(run):
    """A run can have catalogues: a configured disk run or zoom, H2 post-processing on."""
    return bool(CLUMPS["enabled"] and H2["enabled"] and run and is_run(run))


def clump_snapshot(run, t):
    """The snapshot of `run` at t Myr; a clear error if the run has none then."""
    times = run_times(run)
    if not any(abs(float(t) - s) < 1e-6 for s in times):
        raise ValueError(f"config clumps: run {run} has no snapshot at {t} Myr (its snapshots: "
                         f"{times_text(times)})")
    return disk_snapshot(run, t)


def _clump_catalogues():
    """(run, method, time) of every catalogue: config clumps.catalogues and those the figures
    need, leaving out the runs that are not disk runs."""
    items = [(c["run"], c["method"], float(c["time"])) for c in CLUMPS["catalogues"]]
    for run in (CLUMPS["two_phase_run"], CLUMPS["single_run"],
                *CLUMPS["section_runs"].values()):
        items.append((run, "cf1", float(CLUMPS["time"])))
    items += [(run, method, float(CLUMPS["time"])) for run in CLUMPS["resolution_runs"]
              for method in ("cf1", "cf2")]
    items = [item for item in dict.fromkeys(items) if clump_run_ok(item[0])]
    for run, _, t in items:
        clump_snapshot(run, t)  # the error now, not at the job
    return items


CLUMP_CATALOGUES = _clump_catalogues()
CLUMP_TWO = CLUMPS["two_phase_run"] if clump_run_ok(CLUMPS["two_phase_run"]) else None
CLUMP_SINGLE = CLUMPS["single_run"] if clump_run_ok(CLUMPS["single_run"]) else None
CLUMP_LV_SINGLE = [r for r in CLUMPS_LV["runs"] if clump_run_ok(r)]
CLUMP_LV_TWO = CLUMPS_LV["two_phase_run"] if (CLUMPS_LV["two_phase_run"]
                                              and clump_run_ok(CLUMPS_LV["two_phase_run"])) else None
for _run in CLUMP_LV_SINGLE + ([CLUMP_LV_TWO] if CLUMP_LV_TWO else []):
    clump_snapshot(_run, CLUMPS_LV["time"])


CLUMP_RESOLUTION = [r for r in CLUMPS["resolution_runs"] if clump_run_ok(r)]


def clump_resolution_paths():
    """CF1 and CF2 at clumps.time of every run of clumps.resolution_runs (the table against N)."""
    return [clump_path(run, method, CLUMPS["time"]) for run in CLUMP_RESOLUTION
            for method in ("cf1", "cf2")]


def clump_catalogue_paths():
    """Every catalogue of config clumps (the slopes and summary read them all)."""
    return [clump_path(run, method, t) for run, method, t in CLUMP_CATALOGUES]


def clump_extent_option(run):
    """`galsph clumps --extent` of a run's catalogues: a zoom's own section (snapshot frame),
    since outside it the zoom is its coarse global run; none (the whole disk) otherwise."""
    zoom = ZOOM_RUNS.get(run)
    if zoom is None or zoom.get("frame", "snapshot") != "snapshot":
        return ""
    return "--extent " + " ".join(str(v) for v in zoom_section_extent(zoom))


def clump_section_run(role):
    """The run of the section figures (Fig 6.7: "two", Fig 6.8: "single"): the one of config
    clumps.section_runs (a zoom at the thesis's particle mass), else the global run."""
    run = CLUMPS["section_runs"].get(role)
    if run and not clump_run_ok(run):
        raise ValueError(f"config clumps.section_runs.{role}: {run!r} is not a run of config "
                         "disk.runs or zoom.runs (or H2 is off)")
    return run or (CLUMP_TWO if role == "two" else CLUMP_SINGLE)


def clump_figure_catalogue(role, section=False):
    """The CF1 catalogue at clumps.time of the two-phase ("two") or single-phase run, or of
    the run of its section figure (`clump_section_run`)."""
    run = clump_section_run(role) if section else (CLUMP_TWO if role == "two" else CLUMP_SINGLE)
    return clump_path(run, "cf1", CLUMPS["time"])


# product: (runs it needs: "two", "single")
CLUMP_FIGURES = {"fig6_7": ("two",), "fig6_8": ("single",), "fig6_9": ("two", "single"),
                 "fig6_10": ("two", "single"), "fig6_11": ("two",), "fig6_12": ("two",)}


def clump_figures():
    """The cloud figures whose runs the config has."""
    have = {"two": CLUMP_TWO, "single": CLUMP_SINGLE}
    return [f for f, roles in CLUMP_FIGURES.items() if all(have[r] for r in roles)]


def clump_lv_figures():
    """(figure, run) of the l-v figures the config allows."""
    figures = []
    if CLUMP_LV_SINGLE:
        figures += [(f, CLUMP_LV_SINGLE[0]) for f in ("fig5_11", "fig5_12", "fig5_13",
                                                      "fig5_14")]
    if CLUMP_LV_TWO:
        figures.append(("fig6_13", CLUMP_LV_TWO))
    return figures


def clump_figure_outputs(name):
    """png, csv and numbers of a cloud figure."""
    return {"png": f"results/figures/{name}.png", "csv": f"results/figures/{name}.csv",
            "numbers": f"results/figures/{name}_numbers.csv"}


def clump_lv_catalogues():
    return [clump_lv_path(r, CLUMPS_LV["time"]) for r in
            dict.fromkeys(CLUMP_LV_SINGLE + ([CLUMP_LV_TWO] if CLUMP_LV_TWO else []))]


def clump_targets():
    """Every catalogue, cloud figure and table the config allows (none with clumps.enabled
    false)."""
    if not CLUMP_CATALOGUES and not clump_lv_catalogues():
        return []
    paths = clump_catalogue_paths() + clump_lv_catalogues()
    paths += [f"results/figures/{f}.png" for f in clump_figures()]
    paths += [f"results/figures/{f}.png" for f, _ in clump_lv_figures()]
    if CLUMP_CATALOGUES:
        paths += ["results/tables/cloud_spectra.csv", "results/tables/clumps_summary.csv"]
    if CLUMP_RESOLUTION:
        paths.append("results/tables/clumps_resolution.csv")
    return list(dict.fromkeys(paths))


# --- the manifest's named targets and the report (workflow/rules/report.smk) -------------------

MANIFEST_PATH = Path(workflow.basedir) / "config" / "figures.yaml"
MANIFEST = yaml.safe_load(MANIFEST_PATH.read_text())
MANIFEST_OUTPUTS = {e["id"]: e["output"] for e in MANIFEST["figures"] + MANIFEST["extras"]
                    if e.get("output")}


def named_target_ids(targets, rule_names):
    """The manifest ids whose output is among `targets` and that no rule already answers to
    (a rule named fig4_1 that makes fig4_1.png is the target already)."""
    planned = set(targets)
    return [i for i, out in MANIFEST_OUTPUTS.items() if out in planned and i not in rule_names]
