"""The shocks of thesis Chapter 3: uniform, clumpy and fractal gas shocked in a shock tube (ST,
Section 3.2.1) or by the sinusoidal potential of eq 3.1 (SP, Section 3.2.2, oblique 3.2.5).

A *scene* is one row of Table 3.1 (`TABLE_3_1`) or one of the oblique shocks (`OBLIQUE`):

    st-m10-uniform  st-m10-clumps0.1  st-m10-clumps0.2  (and m20)    shock tubes, alpha=2 beta=4
    sp-uniform  sp-clumps0.1  sp-clumps0.2  sp-nested  sp-fractal2.2  sp-fractal2.7
    sp-oblique45-clumps0.1  sp-oblique30-clumps0.1

Common to all (Section 3.2): standard SPH with constant alpha, isothermal with c_s = 0.3 ("the
sound speed in all simulations is 0.3"), no self-gravity, velocities along x only.

Shock tube: the gas fills -2 < x < 2, -1 < y, z < 1 (periodic in y and z, open in x) and moves
at +v0 for x <= 0 and -v0 for x > 0, v0 = M c_s with M = 10 or 20 the Mach number of Table 3.1
(Fig 3.4's caption calls these M = 20 and 40: it counts the relative speed 2 v0, as Chapter 2
does). alpha = 2, beta = 4 (Section 3.2.4). The thesis measures "when a steady state is reached"
without a time; we measure when each stream has moved a distance of about 1 (t = 1/v0 on the
0.05 grid of output times: 0.35 for v0 = 10 c_s, 0.15 for 20 c_s), when half of each stream has
reached the shocks, with snapshots at a third and two thirds of that time.

Sinusoidal potential: psi = 100 cos(pi/4 (x + 2)) (eq 3.1), gas at 50 c_s along x, alpha = 1,
beta = 2; uniform and clumpy gas fills -1.5 < x < 1.5, -1 < y, z < 1, the fractals the cube
-1.5 < x, y, z < 1.5 (periodic in y and z). Snapshots at t = 0.15, 0.2, 0.25 (the times of
Figs 3.1-3.3) and 0.3. The thesis calls the shock "fully developed" at t = 0.25 and gives no
time for the dispersions; in our runs the gas first reaches the shock at t ~ 0.2 and only about
a quarter of it has been through the shock by 0.25, so the dispersion is measured at t = 0.3
(the tables also give the slope at 0.25). The oblique runs tilt the
potential's minima by theta = 45 or 30 degrees (`SinusoidalPotential(theta=...)`); such a
potential is not periodic across y = +-1, so those runs are open in y (periodic in z).

Pressure (Sections 3.2.1-3.2.2): uniform gas and the uniform-density clumps have constant-pressure
boundaries, P_ext = c_s^2 rho_clump (the engine's `external_pressure`), and are first settled at
rest (`settle`); the nested clumps and the fractals use the pressure switch instead (pressure only
where div v <= 0) and are not settled.

Every run writes `t<time>.nc` snapshots (particle datasets, `galsph.io.snapshot_dataset`) into its
run folder, t = 0 being the settled initial state; the attributes hold the scene, the resolution,
the seed, the wall time and particle updates so far, and the run configuration.
"""
import logging
import math
import time

import numpy as np

from ..analysis.dispersion import dispersion_curve
from ..errors import InputError
from ..ics.clumps import lattice_in_box, nested_clumps, uniform_clumps
from ..ics.fractals import THESIS_FRACTALS, fractal_particles
from ..io import provenance, read_dataset, snapshot_dataset
from ..parallel import set_threads
from ..potentials.base import NO_POTENTIAL, potential_from
from ..potentials.sinusoid import SinusoidalPotential
from ..sph import Box, Simulation, SPHParameters
from ..sph.boundaries import PERIODIC
from ..sph.runner import run

log = logging.getLogger(__name__)

SOUND_SPEED = 0.3  # Section 3.2.4: "the sound speed in all simulations is 0.3"
SP_SPEED = 50.0    # Section 3.2.2: initial speed along x in units of c_s
CODE_UNITS = {"length": "1", "velocity": "1", "mass": "1", "density": "1", "energy": "1",
              "time": "1"}
THESIS_N = 200_000  # Table 3.1: every run but the fractals (which used all N^H points)
DT_MAX = 0.05

# Table 3.1 of the thesis: (scene, test, distribution, L, F in %, Mach, slope alpha).
TABLE_3_1 = [
    ("st-m10-uniform", "ST", "uniform", 4, 100, 10, 0.2),
    ("st-m10-clumps0.1", "ST", "clumps0.1", 4, 27, 10, 0.7),
    ("st-m10-clumps0.2", "ST", "clumps0.2", 4, 50, 10, 0.6),
    ("st-m20-uniform", "ST", "uniform", 4, 100, 20, 0.17),
    ("st-m20-clumps0.1", "ST", "clumps0.1", 4, 27, 20, 0.5),
    ("st-m20-clumps0.2", "ST", "clumps0.2", 4, 50, 20, 0.42),
    ("sp-uniform", "SP", "uniform", 3, 100, 30, 0.16),
    ("sp-clumps0.1", "SP", "clumps0.1", 3, 12, 30, 0.43),
    ("sp-clumps0.2", "SP", "clumps0.2", 3, 23, 30, 0.32),
    ("sp-nested", "SP", "nested", 3, 32, 30, 0.75),
    ("sp-fractal2.2", "SP", "fractal2.2", 3, 10, 30, 0.4),
    ("sp-fractal2.7", "SP", "fractal2.7", 3, 23, 30, 0.29),
]
OBLIQUE = {"sp-oblique45-clumps0.1": 45.0, "sp-oblique30-clumps0.1": 30.0}


def scene_spec(scene):
    """Everything that defines a scene: test, distribution, box, Mach number, viscosity,
    pressure treatment, potential angle, thesis filling factor, output times."""
    rows = {r[0]: r for r in TABLE_3_1}
    if scene in rows:
        _, test, dist, _, filling, mach, _ = rows[scene]
        theta = 0.0
    elif scene in OBLIQUE:
        test, dist, filling, mach, theta = "SP", "clumps0.1", 12, 30, OBLIQUE[scene]
    else:
        raise InputError(f"scene={scene!r}: choose from "
                         f"{', '.join([r[0] for r in TABLE_3_1] + list(OBLIQUE))}")
    fractal = dist.startswith("fractal")
    if test == "ST":
        v0 = mach * SOUND_SPEED
        lo, hi = (-2.0, -1.0, -1.0), (2.0, 1.0, 1.0)
        t_measure = _on_grid(1.0 / v0)
        times = [_on_grid(f * t_measure) for f in (1 / 3, 2 / 3, 1.0)]
        alpha, beta = 2.0, 4.0
    else:
        v0 = SP_SPEED * SOUND_SPEED
        lo, hi = ((-1.5,) * 3, (1.5,) * 3) if fractal else ((-1.5, -1.0, -1.0), (1.5, 1.0, 1.0))
        times = [0.15, 0.2, 0.25, 0.3]
        t_measure = 0.3
        alpha, beta = 1.0, 2.0
    kinds = ("open", "open" if theta else "periodic", "periodic")
    switch = dist == "nested" or fractal
    return {"scene": scene, "test": test, "distribution": dist, "lo": lo, "hi": hi,
            "kinds": kinds, "mach": float(mach), "v0": v0, "alpha": alpha, "beta": beta,
            "theta": theta, "pressure_switch": switch, "filling_thesis": filling / 100.0,
            "times": times, "t_measure": t_measure,
            "t_thesis": 0.25 if test == "SP" else t_measure}


def _on_grid(t):
    """t rounded to the nearest multiple of DT_MAX (output times must be multiples of it)."""
    return round(max(1, round(t / DT_MAX)) * DT_MAX, 10)


def initial_particles(spec, n, seed):
    """Positions, one particle mass and labels of a scene's distribution (before settling).

    Uniform gas and clumps have density 1 (P_ext = c_s^2); the nested clumps and fractals have
    total mass 1. Labels: `level` (nested clumps: 0 large, 1 medium, 2 small; else 0).
    """
    dist = spec["distribution"]
    lo, hi = spec["lo"], spec["hi"]
    periodic = tuple(k == "periodic" for k in spec["kinds"])
    info = {}
    level = None
    try:
        if dist == "uniform":
            x, d = lattice_in_box(lo, hi, n, periodic=periodic)
            mass = d ** 3
        elif dist.startswith("clumps"):
            radius = float(dist[len("clumps"):])
            x, mass, centres = uniform_clumps(radius, n, lo, hi, periodic, seed,
                                              filling=spec["filling_thesis"])
            info["n_clumps"] = centres.shape[0]
        elif dist == "nested":
            x, mass, level, n_large = nested_clumps(n, lo, hi, periodic, seed,
                                                    filling=spec["filling_thesis"])
            info["n_clumps"] = n_large
        else:
            p = THESIS_FRACTALS[dist[len("fractal"):] + "D"]
            x = fractal_particles(p["L"], p["N"], p["H"], n, seed, lo[0], hi[0])
            mass = 1.0 / x.shape[0]
            info.update(fractal_L=p["L"], fractal_N=p["N"], fractal_H=p["H"],
                        fractal_points=p["N"] ** p["H"])
    except ValueError as exc:
        raise InputError(str(exc)) from None
    if level is None:
        level = np.zeros(x.shape[0], dtype=np.int8)
    return x, float(mass), level, info


def sph_parameters(spec, alpha=None, beta=None, dt_max=DT_MAX, **options):
    """Standard SPH with the scene's viscosity and pressure treatment."""
    p_ext = 0.0 if spec["pressure_switch"] else SOUND_SPEED ** 2  # rho_clump = 1
    try:
        return SPHParameters(scheme="sph", eos="isothermal",
                             alpha=spec["alpha"] if alpha is None else alpha,
                             beta=spec["beta"] if beta is None else beta,
                             pressure_switch=spec["pressure_switch"], external_pressure=p_ext,
                             dt_max=dt_max, **options)
    except (TypeError, ValueError) as exc:
        raise InputError(str(exc)) from None


def box_of(spec):
    return Box(spec["kinds"], spec["lo"], spec["hi"])


def initial_h(x, box, neighbours=58):
    """First guess of h: half the distance to the `neighbours`-th nearest particle, periodic
    images included (the engine re-solves h against the density at once). The engine's own
    guess, from the volume of each tree leaf, overshoots for clumps and fractals, whose leaves
    may span empty space."""
    from scipy.spatial import cKDTree

    kind, lo, hi = box.arrays()[:3]
    origin = np.where(kind == PERIODIC, lo, x.min(axis=0))
    size = np.where(kind == PERIODIC, hi - lo, 10.0 * np.ptp(x, axis=0) + 1.0)
    y = np.mod(x - origin, size)  # open axes: a box so large that nothing wraps
    k = min(neighbours, x.shape[0] - 1)
    d, _ = cKDTree(y, boxsize=size).query(y, k=k + 1)
    return 0.5 * d[:, -1]


def settle(x, mass, params, box, crossings=2.0, segments=8, length=0.1, progress=None):
    """Relax gas at rest under the constant external pressure (Section 3.2.1: "the clumps are
    initially allowed to settle into equilibrium before the simulation is carried out").

    The gas evolves for `crossings` sound-crossing times of `length` (the clump radius) in
    `segments` equal pieces; after each piece every velocity is set back to zero (a new
    Simulation starts from the positions and smoothing lengths reached), which drains the
    oscillations the lattice surfaces start. Returns (positions, smoothing lengths, the largest
    speed removed at the last reset in units of c_s).
    """
    duration = crossings * length / SOUND_SPEED / segments
    seg_params = SPHParameters.from_dict({**params.as_dict(), "dt_max": duration})
    h = initial_h(x, box)
    vmax = 0.0
    for k in range(segments):
        try:
            sim = Simulation(x, np.zeros_like(x), mass, seg_params, box=box, h=h,
                             cs=SOUND_SPEED)
        except ValueError as exc:
            raise InputError(f"{x.shape[0]} particles: too few to settle? ({exc})") from None
        sim.advance_to(duration, progress=progress)
        order = sim.sorted_by_id()
        x, h = sim.x[order].copy(), sim.h[order].copy()
        vmax = float(np.sqrt((sim.v ** 2).sum(axis=1)).max()) / SOUND_SPEED
        log.info("settle segment %d/%d: largest speed %.3g c_s", k + 1, segments, vmax)
    return x, h, vmax


def run_scene(scene, n, seed, on_snapshot, threads=None, progress=False, alpha=None, beta=None,
              times=None, settle_crossings=2.0, settle_segments=8, checkpoint_dir=None,
              checkpoint_every=600.0):
    """Set up, settle and run one scene with about n particles; on_snapshot(dataset) receives
    each snapshot (t = 0 after settling, then the output times). Returns the last snapshot's
    attributes (with the cost of the run).

    `alpha`, `beta` override the scene's viscosity, `times` its output times (multiples of
    DT_MAX). With a `checkpoint_dir` a killed run resumes from its last checkpoint (the
    snapshots already delivered are not delivered again).
    """
    import numba

    set_threads(threads)
    spec = scene_spec(scene)
    if not (isinstance(n, (int, np.integer)) and n >= 100):
        raise InputError(f"n={n!r}: the number of particles must be an integer >= 100")
    if not (isinstance(seed, (int, np.integer)) and seed >= 0):
        raise InputError(f"seed={seed!r}: must be an integer >= 0")
    times = sorted(spec["times"] if times is None else [float(t) for t in times])
    for t in times:
        if not (t > 0 and abs(t / DT_MAX - round(t / DT_MAX)) < 1e-9):
            raise InputError(f"times: {t} is not a positive multiple of {DT_MAX}")
    params = sph_parameters(spec, alpha, beta)
    box = box_of(spec)
    potential = (SinusoidalPotential(theta=spec["theta"]) if spec["test"] == "SP" else None)
    config = {"experiment": "chapter3", "scene": scene, "n": int(n), "seed": int(seed),
              "times": times, "settle_crossings": float(settle_crossings),
              "settle_segments": int(settle_segments), "sph": params.as_dict(),
              "potential": potential.parameters() if potential is not None else None}
    attrs = {"experiment": "chapter3", "thesis_section": "3.2", "scene": scene,
             "test": spec["test"], "distribution": spec["distribution"], "mach": spec["mach"],
             "v0": spec["v0"], "theta": spec["theta"], "sound_speed": SOUND_SPEED,
             "seed": int(seed), "n_requested": int(n), "t_measure": spec["t_measure"],
             "filling_thesis": spec["filling_thesis"], "box_kinds": ",".join(spec["kinds"]),
             "box_lo": list(spec["lo"]), "box_hi": list(spec["hi"]),
             "pressure_switch": int(spec["pressure_switch"]),
             "potential_class": potential.class_name if potential is not None else NO_POTENTIAL,
             "external_pressure": params.external_pressure}
    if potential is not None:
        attrs.update({f"potential_{k}": v for k, v in potential.parameters().items()})
    for key, value in params.as_dict().items():
        if value is not None:
            attrs[f"sph_{key}"] = int(value) if isinstance(value, bool) else value
    attrs.update(provenance(config))
    state = {"wall0": time.perf_counter(), "settle_wall": 0.0, "updates0": 0}
    # drawn whether the run starts or resumes: the snapshots carry the clump levels and the
    # set-up's numbers either way
    x0, mass, level, info = initial_particles(spec, n, seed)
    attrs.update(info)

    def make():
        x = x0
        t0 = time.perf_counter()
        h = initial_h(x, box)
        if not spec["pressure_switch"]:
            radius = (float(spec["distribution"][len("clumps"):])
                      if spec["distribution"].startswith("clumps") else 0.1)
            x, h, vres = settle(x, mass, params, box, settle_crossings, settle_segments,
                                radius)
            attrs["settle_residual_speed"] = vres
        state["settle_wall"] = time.perf_counter() - t0
        v = np.zeros_like(x)
        if spec["test"] == "ST":
            v[:, 0] = np.where(x[:, 0] <= 0.0, spec["v0"], -spec["v0"])
        else:
            v[:, 0] = spec["v0"]
        try:
            sim = Simulation(x, v, mass, params, box=box, h=h, cs=SOUND_SPEED,
                             external=potential)
        except ValueError as exc:
            raise InputError(f"n={n}: too few particles for {scene}? ({exc})") from None
        sim.advance_to(0.0)
        return sim

    bar = None
    if progress:
        from tqdm import tqdm
        bar = tqdm(total=times[-1], unit="t", desc=scene,
                   bar_format="{l_bar}{bar}| {n:.3f}/{total:.3f} [{elapsed}<{remaining}]")

    def report(t):
        if bar is not None:
            bar.update(t - bar.n)

    def output(sim):
        stats = sim.neighbour_stats()
        a = dict(attrs, n_particles=sim.n, n_evaluations=sim.n_evaluations,
                 particle_updates=sim.particle_updates,
                 wall_time_s=time.perf_counter() - state["wall0"],
                 settle_wall_time_s=state["settle_wall"], threads=numba.get_num_threads(),
                 neighbours_mean=stats["mean"])
        extra = {"level": (level, "1",
                           "nested-clump level (0 large, 1 medium, 2 small; else 0)")}
        on_snapshot(snapshot_dataset(sim, CODE_UNITS, a, extra=extra))
        attrs.update({k: a[k] for k in ("n_particles", "particle_updates", "wall_time_s")})

    def make_and_output():
        sim = make()
        output(sim)
        return sim

    try:
        run(make_and_output, config, times[-1], output_times=times, on_output=output,
            checkpoint_dir=checkpoint_dir, checkpoint_every=checkpoint_every,
            progress=report if bar is not None else None, external=potential)
    finally:
        if bar is not None:
            bar.close()
    return attrs


def thesis_particles(scene):
    """The particle number Table 3.1 used for a scene (2e5; all N^H points for fractals)."""
    dist = scene_spec(scene)["distribution"]
    if dist.startswith("fractal"):
        p = THESIS_FRACTALS[dist[len("fractal"):] + "D"]
        return p["N"] ** p["H"]
    return THESIS_N


SHOCK_TOLERANCE = 0.1
# the rules of `shocked_gas`, the default (what the figures and Table 3.1's alpha_ours use) first
SELECTIONS = ("energy", "dense", "density")
# what measure_dispersion reads from every snapshot of a run (t = 0 included)
SNAPSHOT_KIND = "a Chapter 3 snapshot (galsph ch3-run)"
SNAPSHOT_VARIABLES = ("particle", "x", "y", "z", "vx", "vy", "vz", "mass", "rho", "h")
SNAPSHOT_ATTRS = ("scene", "seed", "n_particles", "time", "v0", "box_kinds", "box_lo", "box_hi")


def read_snapshot(path):
    """One snapshot of a `galsph ch3-run` folder; InputError if it is missing, unreadable or
    lacks what measure_dispersion reads (SNAPSHOT_VARIABLES, SNAPSHOT_ATTRS)."""
    return read_dataset(path, SNAPSHOT_KIND, SNAPSHOT_VARIABLES, SNAPSHOT_ATTRS)


def scene_potential(attrs):
    """The potential a Chapter 3 snapshot was run in, from its `potential_class` and
    `potential_*` attributes (None for the shock tubes).  Snapshots written before
    `potential_class` was recorded are sinusoidal where they carry `potential_*` attributes."""
    params = {k[len("potential_"):]: v for k, v in attrs.items()
              if k.startswith("potential_") and k != "potential_class"}
    kind = attrs.get("potential_class", "SinusoidalPotential" if params else NO_POTENTIAL)
    return None if kind == NO_POTENTIAL else potential_from(kind, params)


def specific_energy(ds):
    """1/2 |v|^2 + psi(x) of every particle of a snapshot (psi = 0 for the shock tubes)."""
    e = 0.5 * (ds.vx.values ** 2 + ds.vy.values ** 2 + ds.vz.values ** 2)
    pot = scene_potential(ds.attrs)
    if pot is not None:
        e = e + pot.phi(ds.x.values, ds.y.values, ds.z.values)
    return e


def shocked_gas(initial, ds, selection="energy", tolerance=SHOCK_TOLERANCE):
    """Which particles of a snapshot count as gas in the shock (Section 3.2.4), and the density
    threshold used (NaN for the energy selection).

    Gas that has not been through a shock moves ballistically: its specific energy
    1/2 |v|^2 + psi is what it was at t = 0 (up to the weak pressure forces of the pre-shock
    gas). Gas in the shock has exchanged momentum and energy through the viscous and pressure
    forces: the fast parcels lose energy, the slow ones they run into gain it.
      energy   (default) shocked = |Delta E| >= tolerance x 1/2 v0^2;
      density  the thesis's literal rule: "only particles with densities greater than the
               maximum pre-shock density", the pre-shock gas being |Delta E| < tolerance x
               1/2 v0^2 at the snapshot's time;
      dense    the denser half of the energy rule's gas: at least as dense as its median
               density (the threshold).  A fixed fraction, so it does not depend on N; over
               it the uniform gas of sp-uniform is flat below the distance between its two
               dense layers (benchmarks/2026-12-25-ch3-uniform-sp).
    At our resolutions the density rule keeps almost nothing of the pressure-switch
    distributions (nested clumps, fractals: their densest pre-shock clumps are as dense as our
    barely resolved shocked layers), and only part of the clumpy shock-tube gas (shocked clump
    gas splashes into the voids and re-expands), so the tables use the energy rule, which
    selects what the thesis's rule is for ("ensuring only gas in the shock is included").
    """
    if selection not in SELECTIONS:
        raise InputError(f"selection={selection!r}: choose from {', '.join(SELECTIONS)}")
    if not np.array_equal(initial.particle.values, ds.particle.values):
        raise InputError("the snapshot and the initial state hold different particles")
    change = np.abs(specific_energy(ds) - specific_energy(initial)) / (0.5 * ds.attrs["v0"] ** 2)
    through = change >= tolerance
    if selection == "energy":
        return through, math.nan
    if selection == "dense":
        if not through.any():
            return through, math.nan
        threshold = float(np.median(ds.rho.values[through]))
        return through & (ds.rho.values >= threshold), threshold
    if through.all():
        threshold = float(initial.rho.values.max())
    else:
        threshold = float(ds.rho.values[~through].max())
    return ds.rho.values > threshold, threshold


def box_from_attrs(attrs):
    """The Box a chapter-3 snapshot was run in."""
    return Box(tuple(attrs["box_kinds"].split(",")), tuple(np.atleast_1d(attrs["box_lo"])),
               tuple(np.atleast_1d(attrs["box_hi"])))


def velocity_components(ds, los_angles=()):
    """Velocity columns measured by `measure_dispersion`: vx, vy, vz; for an oblique shock
    (theta != 0) the components along the potential's normal (cos theta, sin theta, 0) and the
    in-plane tangent (-sin theta, cos theta, 0) (eq 3.2); then the line-of-sight projections
    v . (cos phi, sin phi, 0) for each phi (degrees) in `los_angles` (Fig 3.10)."""
    vx, vy, vz = ds.vx.values, ds.vy.values, ds.vz.values
    cols = {"x": vx, "y": vy, "z": vz}
    theta = float(ds.attrs.get("theta", 0.0))
    if theta:
        c, s = math.cos(math.radians(theta)), math.sin(math.radians(theta))
        cols["normal"] = c * vx + s * vy
        cols["tangent"] = -s * vx + c * vy
    for phi in los_angles:
        c, s = math.cos(math.radians(phi)), math.sin(math.radians(phi))
        cols[f"los{phi:g}"] = c * vx + s * vy
    return cols


def measure_dispersion(initial, snapshots, sizes, los_angles=(), max_regions=50,
                       min_particles=10, selection="energy", tolerance=SHOCK_TOLERANCE):
    """sigma against size (Section 3.2.4) of every snapshot of a run, as a long table.

    `initial` is the t = 0 snapshot; `shocked_gas(selection, tolerance)` says which gas
    counts. Columns:
    scene, seed, n_particles, time, component (x, y, z, los<phi>), size, sigma, sigma_sem,
    n_regions, median_particles, n_shocked, selection, threshold (density, dense), h_shocked (the
    median smoothing length of the shocked gas).
    """
    import pandas as pd

    rows = []
    for ds in snapshots:
        shocked, threshold = shocked_gas(initial, ds, selection, tolerance)
        x = np.stack([ds.x.values, ds.y.values, ds.z.values], axis=1)
        cols = velocity_components(ds, los_angles)
        names = list(cols)
        vel = np.stack([cols[k] for k in names], axis=1)
        curve = dispersion_curve(x[shocked], vel[shocked], ds.mass.values[shocked],
                                 ds.rho.values[shocked], -np.inf, sizes,
                                 box=box_from_attrs(ds.attrs), max_regions=max_regions,
                                 min_particles=min_particles)
        h_shocked = float(np.median(ds.h.values[shocked])) if shocked.any() else math.nan
        for c, name in enumerate(names):
            for k, r in enumerate(curve["size"]):
                rows.append({"scene": ds.attrs["scene"], "seed": int(ds.attrs["seed"]),
                             "n_particles": int(ds.attrs["n_particles"]),
                             "time": float(ds.attrs["time"]), "component": name, "size": r,
                             "sigma": curve["sigma"][k, c], "sigma_sem": curve["sigma_sem"][k, c],
                             "n_regions": int(curve["n_regions"][k]),
                             "median_particles": curve["median_particles"][k],
                             "n_shocked": curve["n_shocked"], "selection": selection,
                             "tolerance": tolerance,
                             "threshold": threshold,
                             "h_shocked": h_shocked})
    return pd.DataFrame(rows)


ML_HALF_WIDTH = {"clumps": 0.2, "fractal": 0.6}  # Section 3.2.6: l = 0.2 clumpy, 0.6 fractal


def mass_loading_table(distribution, n, seeds, cell, sizes, max_regions=50, min_particles=10):
    """The semi-analytic sigma(r) of Section 3.2.6 (`analysis.mass_loading`) for the initial
    distribution of the sinusoidal-potential scene of `distribution` (clumps0.1, fractal2.2 or
    fractal2.7), once per seed, v0 = 1. n particles (None: all fractal points). Long table:
    distribution, seed, n_particles, half_width, cell, size, sigma, n_regions, median_cells.
    """
    import pandas as pd

    from ..analysis.mass_loading import mass_loading_curve

    if distribution not in ("clumps0.1", "fractal2.2", "fractal2.7"):
        raise InputError(f"distribution={distribution!r}: choose clumps0.1, fractal2.2 or "
                         "fractal2.7 (the distributions of Fig 3.11)")
    spec = scene_spec(f"sp-{distribution}")
    half_width = ML_HALF_WIDTH["fractal" if distribution.startswith("fractal") else "clumps"]
    rows = []
    for seed in seeds:
        x, mass, _, _ = initial_particles(spec, n if n else None, seed)
        curve = mass_loading_curve(x, mass, spec["lo"], spec["hi"], half_width, cell, sizes,
                                   max_regions=max_regions, min_particles=min_particles)
        for k, r in enumerate(curve["size"]):
            rows.append({"distribution": distribution, "seed": int(seed),
                         "n_particles": x.shape[0], "half_width": half_width, "cell": cell,
                         "size": r, "sigma": curve["sigma"][k, 0],
                         "n_regions": int(curve["n_regions"][k]),
                         "median_cells": curve["median_particles"][k]})
        log.info("mass loading %s seed %d done", distribution, seed)
    return pd.DataFrame(rows)
