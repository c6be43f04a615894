"""The colliding-flow shock tube of thesis Section 2.3.

Two streams meet at x = 0: v_x = +v0 c_s for x < 0 and -v0 c_s for x > 0 (the thesis calls 2 v0
the Mach number), in the box -L < x < L (L = 4), -1 < y < 1, -1 < z < 1, periodic in y and z,
density rho0 = 1.  Isothermal runs have c_s = 1 (P = rho); adiabatic runs have p0 = rho0 = 1,
u0 = 1/(gamma - 1), c_s = sqrt(gamma) (Section 2.5), and v0 is in units of that c_s too.

The ends in x are inflow boundaries: the outermost `BOUNDARY_LAYERS` layers of each stream are
boundary particles that keep their velocity (and internal energy) but have densities and
individual alpha like the rest (Section 2.3: "boundary particles are also allocated individual
values of alpha").  Six layers are two kernel supports, enough that no free particle feels the
density deficit at the outer edge.  The boundary layers reach the shocked gas at about
t = (L - 6d - 2h) / (v0 c_s + v_shock); `boundary_clear_until` in the output says when, and
`half_length="auto"` picks the shortest box (a multiple of 1/2 holding whole layers, at least the
thesis's L = 4) that keeps them clear until t_end: the central evolution does not depend on L
before that time, since the boundary layers carry exactly the inflow they replace.

`half_width` (default the thesis's 1) narrows the box to |y|, |z| < w.  The lattices repeat
with period d in y and z, so a narrow box holds the same tube with w^2 of the particles and
only leaves out transverse modes longer than 2w.  At resolution 8, w = 1/2 gives 74 of the 80
cells of Tables 2.1 and 2.4 exactly and 77 within a layer, for a quarter of the CPU
(benchmarks/2026-12-21-ch2-failures/half_width).

`run_shocktube_history` also records, at evenly spaced times, what Chapter 2 plots against time:
the largest alpha (Figs 2.3, 2.5-2.7), the layers past x = 0 (Tables 2.1-2.4) and the density of
the shocked gas.
"""
import logging
import math
import time

import numpy as np
import xarray as xr

from ..analysis.penetration import crossed_fraction, penetrated_layers, penetration_distance
from ..analysis.shocks import (isothermal_shock_speed, shock_state,  # noqa: F401 (re-exported)
                               sound_speed)
from ..errors import InputError, SimulationError, check
from ..ics.lattice import LATTICES, colliding_flow_lattice
from ..io import provenance, snapshot_dataset
from ..parallel import set_threads
from ..potentials.base import NO_POTENTIAL
from ..sph import Box, SCHEMES, Simulation, SPHParameters
from ..sph.density import SLACK
from ..sph.parameters import EOS_KINDS
from ..sph.runner import run

log = logging.getLogger(__name__)

HALF_LENGTH = 4.0
HALF_WIDTH = 1.0
BOUNDARY_LAYERS = 6
DT_MAX = 0.05  # upper bound on the largest block step, in units of (length / c_s)
# h is held to at least this many neighbours (SPHParameters.min_neighbours).  Eq 2.7 alone lets
# XSPH's gas, compressed in x only, shrink h inside its own x-column and run away to 28 times
# the density of eq 2.19 (Fig 2.9); the thesis's code kept "usually ~50" neighbours (Section
# 2.1).  The floor changes 9 of Tables 2.1 and 2.4's 80 cells by 1-2 layers at resolution 4
# (benchmarks/2026-12-21-ch2-failures/fig2_9).  0 restores eq 2.7 alone.
MIN_NEIGHBOURS = 30
CODE_UNITS = {"length": "1", "velocity": "1", "mass": "1", "density": "1", "energy": "1",
              "time": "1"}


HISTORY_SAMPLES = 100
PRESSURE_FREE_CS = 1e-6  # sound speed of a pressure-free run, in units of the nominal c_s = 1


def shocktube_parameters(scheme, eos, t_end, **sph_options):
    """SPHParameters for a shock tube; options left at None keep the thesis defaults (and the
    neighbour floor MIN_NEIGHBOURS)."""
    check("scheme", scheme, scheme in SCHEMES, f"unknown scheme, choose from {', '.join(SCHEMES)}")
    check("eos", eos, eos in EOS_KINDS, f"choose from {', '.join(EOS_KINDS)}")
    # numpy scalars (values read from a dataset) as plain Python numbers, for the YAML config
    options = {k: v.item() if isinstance(v, np.generic) else v for k, v in sph_options.items()
               if v is not None}
    options.setdefault("min_neighbours", MIN_NEIGHBOURS)
    steps = math.ceil(t_end / DT_MAX - 1e-9)
    try:
        return SPHParameters(ndim=3, scheme=scheme, eos=eos, dt_max=float(t_end) / steps,
                             **options)
    except (ValueError, TypeError) as exc:
        raise InputError(str(exc)) from None


def boundary_clear_time(half_length, eos, v0, resolution, gamma, hfact):
    """When the inflow boundary layers reach the kernel range of the shocked gas:
    (L - 6 d - 2 h) / (v0 + v_shock) c_s, with v_shock from eqs 2.15-2.19."""
    cs0 = sound_speed(eos, gamma)
    d = 1.0 / resolution
    speed = (v0 + shock_state(eos, v0, gamma)["v_shock"]) * cs0
    return (half_length - BOUNDARY_LAYERS * d - 2.0 * hfact * d) / speed


def clear_half_length(eos, v0, resolution, t_end, gamma, hfact):
    """The shortest box half-length, at least the thesis's 4, whose inflow boundary layers stay
    clear of the shocked gas until t_end: a multiple of 1/2 that holds a whole number of layers
    (an integer for an odd resolution; see `setup_shocktube`)."""
    cs0 = sound_speed(eos, gamma)
    speed = (v0 + shock_state(eos, v0, gamma)["v_shock"]) * cs0
    need = speed * t_end + (BOUNDARY_LAYERS + 2.0 * hfact) / resolution
    step = 0.5 if resolution % 2 == 0 else 1.0
    return max(HALF_LENGTH, step * math.ceil(need / step - 1e-9))


def setup_shocktube(scheme, lattice, eos, v0, resolution, t_end, half_length=HALF_LENGTH,
                    pressure_free=False, half_width=HALF_WIDTH, **sph_options):
    """The Simulation of a colliding-flow test, plus the per-particle layer and stream labels.

    half_length="auto" picks `clear_half_length`; half_width (default the thesis's 1) is the
    periodic half-width in y and z (`check_half_width`); pressure_free=True (isothermal only)
    gives the gas a negligible sound speed, so that with alpha = 0 the streams stream freely (the
    calibration of Section 2.4); velocities stay in units of the nominal c_s = 1.  The labels
    include the half-length used.
    """
    check("lattice", lattice, lattice in LATTICES, f"choose from {', '.join(LATTICES)}")
    check("v0", v0, isinstance(v0, (int, float)) and v0 > 0 and math.isfinite(v0),
          "must be a positive number (units of c_s)")
    check("resolution", resolution, isinstance(resolution, (int, np.integer)) and resolution >= 2,
          "particles per unit length must be an integer >= 2")
    check("t_end", t_end, isinstance(t_end, (int, float)) and t_end > 0, "must be positive")
    check("pressure_free", pressure_free, not pressure_free or eos == "isothermal",
          "only an isothermal run can be made pressure-free")
    params = shocktube_parameters(scheme, eos, t_end, **sph_options)
    if half_length == "auto":
        half_length = clear_half_length(eos, v0, resolution, t_end, params.gamma, params.hfact)
    check("half_length", half_length, isinstance(half_length, (int, float))
          and half_length > BOUNDARY_LAYERS / resolution + 1.0,
          "must be 'auto' or a number long enough for the boundary layers")
    # Each stream must hold whole layers, at x = -/+(k + 1/2) d.  With an odd layer count one
    # layer starts on x = 0, the contact sits at x = -d/2 and the plane the layers are counted
    # at lies inside the compressed gas (Fig 2.7 at resolution 7 counted 13 layers so).
    layers = half_length * resolution
    check("half_length", half_length, abs(layers - round(layers)) < 1e-9,
          f"half_length x resolution must be a whole number (each stream holds whole layers "
          f"of spacing 1/{resolution}, none starting on x = 0)")
    check_half_width(half_width, resolution, params.hfact)
    pos, labels = shocktube_lattice(lattice, resolution, half_length, half_width)
    stream, boundary = labels["stream"], labels["boundary"] == 1
    d = 1.0 / resolution
    n = pos.shape[0]
    cs0 = sound_speed(eos, params.gamma)
    vel = np.zeros((n, 3))
    vel[:, 0] = stream * v0 * cs0
    box = Box(("open", "periodic", "periodic"), (-half_length, -half_width, -half_width),
              (half_length, half_width, half_width))
    eos_kw = ({"cs": PRESSURE_FREE_CS if pressure_free else 1.0} if eos == "isothermal"
              else {"u": 1.0 / (params.gamma - 1.0)})  # p0 = rho0 = 1
    sim = Simulation(pos, vel, np.full(n, d ** 3), params, box=box, h=params.hfact * d,
                     fixed=boundary, **eos_kw)
    return sim, {**labels, "half_length": float(half_length)}


def check_half_width(half_width, resolution, hfact):
    """Refuse a y-z half-width w whose box 2w does not hold whole spacings d (the lattices of
    Fig 2.1 repeat with period d in y and z) or whose periodic box is too narrow for the
    kernel: the engine needs 2 SLACK h < w (`Box.max_search_radius`), here with h = 2^(1/3)
    hfact d, since the outermost layers of the open x ends hold at most half a kernel's
    neighbours and their h grows by up to 2^(1/3) (by 1.09 at resolution 8)."""
    check("half_width", half_width, isinstance(half_width, (int, float)) and half_width > 0
          and math.isfinite(half_width), "must be a positive number")
    cells = 2.0 * half_width * resolution
    check("half_width", half_width, abs(cells - round(cells)) < 1e-9,
          f"2 x half_width x resolution must be a whole number (the box holds whole lattice "
          f"cells of spacing 1/{resolution})")
    need = 2.0 ** (1.0 / 3.0) * 2.0 * SLACK * hfact / resolution
    check("half_width", half_width, half_width > need,
          f"too narrow for the kernel at resolution {resolution}: must exceed {need:.3g}")


def shocktube_lattice(lattice, resolution, half_length, half_width=HALF_WIDTH):
    """Initial positions (N, 3) in -L < x < L, |y|, |z| < w and the labels `layer`, `stream`
    (+1 at x < 0) and `boundary` (1 in the outer `BOUNDARY_LAYERS` layers of each end)."""
    try:
        pos, layer = colliding_flow_lattice(lattice, resolution, (-half_length, half_length),
                                            (-half_width, half_width), (-half_width, half_width))
    except ValueError as exc:
        raise InputError(str(exc)) from None
    n_layers = layer.max() + 1
    boundary = (layer < BOUNDARY_LAYERS) | (layer >= n_layers - BOUNDARY_LAYERS)
    return pos, {"layer": layer, "stream": np.where(pos[:, 0] < 0.0, 1, -1),
                 "boundary": boundary.astype(np.int8)}


def run_shocktube(scheme, lattice, eos, v0, resolution, t_end, alpha=None, beta=None,
                  epsilon=None, source_factor=None, integrator=None, timestepping=None,
                  courant=None, threads=None, progress=False, half_length=HALF_LENGTH,
                  checkpoint_dir=None, checkpoint_every=600.0, **sph_options):
    """Run one colliding-flow test to `t_end` and return the final snapshot as a Dataset.

    The named options and any further `SPHParameters` field in `sph_options` (alpha_init,
    alpha_star, pressure_switch, ...) override the thesis defaults; None keeps them.
    `half_length` is a number or "auto" (`clear_half_length`), `half_width=w` narrows the
    periodic y-z box to |y|, |z| < w (`check_half_width`); `pressure_free=True` removes the
    pressure (`setup_shocktube`).  With a `checkpoint_dir` the run checkpoints every
    `checkpoint_every` wall seconds and resumes from a checkpoint found there.

    Variables x y z vx vy vz mass rho h alpha (u if adiabatic), plus `layer` (initial x-layer
    index), `stream` (+1 for the stream starting at x < 0) and `boundary` (1 for the held
    boundary particles), all on dimension `particle`; every parameter is an attribute.
    """
    sph_options.update(alpha=alpha, beta=beta, epsilon=epsilon, source_factor=source_factor,
                       integrator=integrator, timestepping=timestepping, courant=courant)
    snapshot, _ = _run(scheme, lattice, eos, v0, resolution, t_end, threads, progress,
                       half_length, checkpoint_dir, checkpoint_every, sph_options, None, "raise")
    return snapshot


def run_shocktube_history(scheme, lattice, eos, v0, resolution, t_end, samples=HISTORY_SAMPLES,
                          on_guard="raise", threads=None, progress=False, half_length=HALF_LENGTH,
                          **sph_options):
    """`run_shocktube` that also returns a history Dataset on dimension `time`.

    The history is sampled at the first evaluation at or after each of `samples` + 1 evenly
    spaced times in [0, t_end] (the run itself is unchanged: no extra evaluations), with
    `alpha_max` (largest alpha of a free particle), `crossed_fraction` (time, stream, depth:
    fraction of each layer past x = 0, see analysis.penetration), `layers` (time, stream),
    `penetration_distance` (time, stream), `rho_shock` (mean density of the free particles
    inside the analytic shocked region |x| < v_shock t, eqs 2.15-2.20), `wall_time`,
    `particle_updates`.  on_guard="record" turns an engine guard into a result: the snapshot
    is the state when the guard tripped and both datasets carry status="guard" with the
    guard's message and time (default "raise": the SimulationError propagates).
    """
    check("samples", samples, isinstance(samples, (int, np.integer)) and samples >= 1,
          "must be an integer >= 1")
    check("on_guard", on_guard, on_guard in ("raise", "record"), "choose raise or record")
    return _run(scheme, lattice, eos, v0, resolution, t_end, threads, progress, half_length,
                None, 600.0, sph_options, samples, on_guard)


class _History:
    """Samples of the run's state at evenly spaced times (see `run_shocktube_history`)."""

    def __init__(self, labels, t_end, samples, v_shock):
        self.labels = labels
        self.times = np.linspace(0.0, t_end, samples + 1)
        self.tol = 1e-9 * t_end
        self.next = 0
        self.v_shock = v_shock
        layer = labels["layer"]
        self.n_depth = (int(layer.max()) + 1) // 2 - BOUNDARY_LAYERS
        self.rows = []
        self.wall0 = time.perf_counter()

    def record(self, sim, t):
        if self.next >= self.times.size or t < self.times[self.next] - self.tol:
            return
        while self.next < self.times.size and self.times[self.next] <= t + self.tol:
            self.next += 1
        order = sim.sorted_by_id()
        lab = self.labels
        x = sim.x[order, 0]
        free = lab["boundary"] == 0
        frac = crossed_fraction(x, lab["layer"], lab["stream"], lab["boundary"], self.n_depth)
        shocked = free & (np.abs(x) < self.v_shock * t)
        self.rows.append({
            "time": t, "alpha_max": float(sim.alpha[order][free].max()),
            "crossed_fraction": frac, "layers": penetrated_layers(frac),
            "penetration_distance": penetration_distance(x, lab["stream"], lab["boundary"]),
            "rho_shock": float(sim.rho[order][shocked].mean()) if shocked.any() else np.nan,
            "wall_time": time.perf_counter() - self.wall0,
            "particle_updates": sim.particle_updates})

    def dataset(self, attrs):
        rows = self.rows
        col = lambda k: np.array([r[k] for r in rows])  # noqa: E731
        spec = {
            "alpha_max": (("time",), col("alpha_max"), "1", "largest alpha of a free particle"),
            "crossed_fraction": (("time", "stream", "depth"), col("crossed_fraction"), "1",
                                 "fraction of the layer's particles past x = 0"),
            "layers": (("time", "stream"), col("layers"), "1",
                       "layers with more than half their particles past x = 0"),
            "penetration_distance": (("time", "stream"), col("penetration_distance"), "1",
                                     "distance of the deepest particle past x = 0"),
            "rho_shock": (("time",), col("rho_shock"), "1",
                          "mean density inside the analytic shocked region"),
            "wall_time": (("time",), col("wall_time"), "s", "wall-clock time since the start"),
            "particle_updates": (("time",), col("particle_updates"), "1",
                                 "particle evaluations so far"),
        }
        data_vars = {k: (dims, v, {"units": u, "long_name": ln})
                     for k, (dims, v, u, ln) in spec.items()}
        coords = {"time": ("time", col("time"), {"units": "1", "long_name": "time"}),
                  "stream": ("stream", [1, -1], {"units": "1", "long_name":
                             "+1: stream starting at x < 0, -1: at x > 0"}),
                  "depth": ("depth", np.arange(self.n_depth), {"units": "1", "long_name":
                            "layer depth below the interface (0: the layer nearest x = 0)"})}
        ds = xr.Dataset(data_vars, coords=coords)
        ds.attrs.update(attrs)
        return ds


def _run(scheme, lattice, eos, v0, resolution, t_end, threads, progress, half_length,
         checkpoint_dir, checkpoint_every, sph_options, samples, on_guard):
    """Shared body of `run_shocktube` and `run_shocktube_history`: (snapshot, history or None)."""
    import numba

    set_threads(threads)
    if samples is not None and checkpoint_dir is not None:
        raise InputError("checkpoint_dir: a run that records a history cannot resume from a "
                         "checkpoint (its history would be incomplete)")
    pressure_free = bool(sph_options.pop("pressure_free", False))
    half_width = sph_options.pop("half_width", HALF_WIDTH)
    initial, labels = setup_shocktube(scheme, lattice, eos, v0, resolution, t_end,
                                      half_length=half_length, pressure_free=pressure_free,
                                      half_width=half_width, **sph_options)
    half_length = labels.pop("half_length")
    p = initial.params
    config = {"experiment": "shocktube", "scheme": scheme, "lattice": lattice, "eos": eos,
              "v0": float(v0), "resolution": int(resolution), "t_end": float(t_end),
              "half_length": half_length, "half_width": float(half_width),
              "boundary_layers": BOUNDARY_LAYERS,
              "pressure_free": pressure_free, "sph": p.as_dict()}
    cs0 = sound_speed(eos, p.gamma)
    history = (_History(labels, t_end, samples, shock_state(eos, v0, p.gamma)["v_shock"] * cs0)
               if samples is not None else None)
    bar = None
    if progress:
        from tqdm import tqdm

        bar = tqdm(total=t_end, unit="t", desc=f"shocktube {scheme} v0={v0}",
                   bar_format="{l_bar}{bar}| {n:.3f}/{total:.3f} [{elapsed}<{remaining}]")

    def report(t):
        if bar is not None:
            bar.update(t - bar.n)
        if history is not None:
            history.record(initial, t)

    status = {"status": "completed"}
    wall, cpu = time.perf_counter(), time.process_time()
    try:
        sim = run(lambda: initial, config, t_end, checkpoint_dir=checkpoint_dir,
                  checkpoint_every=checkpoint_every,
                  progress=report if (bar is not None or history is not None) else None)
    except SimulationError as err:
        if on_guard != "record":
            raise
        sim = initial
        status = {"status": "guard", "guard_message": str(err), "guard_time": sim.time}
        log.warning("guard tripped: %s", err)
    finally:
        if bar is not None:
            bar.close()
    wall, cpu = time.perf_counter() - wall, time.process_time() - cpu
    clear = boundary_clear_time(half_length, eos, v0, resolution, p.gamma, p.hfact)
    stats = sim.neighbour_stats()
    attrs = {"experiment": "shocktube", "thesis_section": "2.3", "scheme": scheme,
             "lattice": lattice, "eos": eos, "v0": float(v0), "mach": 2.0 * float(v0),
             "resolution": int(resolution), "t_end": float(t_end),
             "half_length": half_length, "half_width": float(half_width),
             "boundary_layers": BOUNDARY_LAYERS, "pressure_free": int(pressure_free),
             "potential_class": NO_POTENTIAL,
             "boundary_clear_until": float(clear), "sound_speed": cs0,
             "n_particles": sim.n, "n_evaluations": sim.n_evaluations,
             "particle_updates": sim.particle_updates, "wall_time_s": wall, "cpu_time_s": cpu,
             "threads": numba.get_num_threads(), "neighbours_mean": stats["mean"],
             "neighbours_min": stats["min"], "neighbours_max": stats["max"]}
    attrs.update(status)
    for key, value in p.as_dict().items():
        if value is not None:
            attrs[f"sph_{key}"] = int(value) if isinstance(value, bool) else value
    attrs.update(provenance(config))
    extra = {"layer": (labels["layer"], "1", "initial x-layer index"),
             "stream": (labels["stream"], "1", "+1: stream starting at x < 0, -1: at x > 0"),
             "boundary": (labels["boundary"], "1", "1: held inflow boundary particle")}
    if t_end > clear:
        log.warning("t_end = %g is past t = %.3g, when the inflow boundary layers reach the "
                    "shocked gas; lengthen the box (half_length)", t_end, clear)
    snapshot = snapshot_dataset(sim, CODE_UNITS, attrs, extra=extra)
    return snapshot, (history.dataset(attrs) if history is not None else None)
