"""Test-particle settling of thesis Section 4.5 (Fig 4.2): the in-plane start of the SPH disk.

N test particles start uniform in area between r_in = 5 and r_out = 10 kpc in the plane z = 0,
on clockwise circular orbits of the axisymmetric potential (disk + halo), and move without
pressure in the potential for t_settle (330 Myr: 1.7 circular orbits at 7.5 kpc, the thesis's
"a couple of orbits") while the spiral grows from zero to full strength, reached at t = 0. The
integration runs from t = -t_settle to t = 0, so the settled particles are the state at t = 0,
when the spiral pattern has the orientation of `GalacticPotential.phi(..., t=0)`; the SPH runs
start from there at t = 0, in the full potential.

The spiral's amplitude follows Dehnen's (2000) quintic switch-on over `spiral_ramp` (by default
the whole settling time), smooth at both ends. What matters is that the particles do not feel
the full spiral long before t = 0 (issue 21, benchmarks/2026-12-18-rings/): orbits near the
4:1 resonance (7.6 kpc) never settle in this strong spiral, and the longer the particles move
in it at full strength, the more their crossing orbits bunch into radial rings (Sigma(R)
rms/mean at t = 0: 0.05 after the default, 0.16 after the earlier linear ramp over one orbit
plus one orbit at full strength, 0.24 after this quintic ramp plus one orbit at full strength),
which the cold gas then collapses into rings on either side of the resonance (50 K, 1e5: radial
max/min of Sigma(R) 7 at 160 Myr and a gap of 0.3 between ring peaks, against Phantom's 2.2 and
0.9). Settled this way, as Phantom's setup of the same model does, the 50 K disk keeps its four
arms to 260 Myr and follows Phantom's ring measures (results/figures/disk_rings.png). The
settled arms are smooth and of even width along their length, as the thesis describes them
("smooth spiral arms", "widths are even along the length of each arm", Section 4.6.1;
particles "settled into their perturbed orbits", Section 4.5).

The thesis starts the particles with "circular velocities, according to the potential of the
disk (Equation 4.10)"; since the runs include the halo, whose pull adds 10 % to the circular
speed at 8 kpc, galsph uses the circular speed of disk + halo, so that the particles start in
equilibrium with the axisymmetric part of the potential they move in.
"""
import logging
import math
import time

import numpy as np
import xarray as xr
import yaml

from ..errors import InputError, check
from ..ics.disk import annulus_positions, circular_velocities
from ..io import provenance
from ..parallel import set_threads
from ..potentials import GalacticPotential
from ..potentials.orbits import SWITCH_ON_LAWS, integrate_orbits, jacobi_integral

log = logging.getLogger(__name__)

R_IN, R_OUT = 5.0, 10.0  # kpc, Section 4.5
DT = 1.0  # Myr: 135 steps per orbit at 5 kpc; Jacobi integral kept to ~3e-5
T_SETTLE = 330.0  # Myr
SWITCH_ON = "quintic"
RNG_STREAM = 0  # default_rng((seed, RNG_STREAM)): settle and ics draw independent streams


def settle_potential(potential=None):
    """The GalacticPotential of the given keyword overrides (None: thesis defaults)."""
    try:
        return GalacticPotential(**(potential or {}))
    except (TypeError, ValueError) as exc:
        raise InputError(f"potential: {exc}") from None


def _finite(value):
    return isinstance(value, (int, float, np.integer, np.floating)) and math.isfinite(value)


def run_settle(n, seed=1, t_settle=None, dt=DT, r_in=R_IN, r_out=R_OUT, potential=None,
               threads=None, progress=False, spiral_ramp=None, switch_on=SWITCH_ON):
    """Settle n test particles (Section 4.5) and return them at t = 0 as a Dataset.

    t_settle (Myr) defaults to T_SETTLE and spiral_ramp (Myr, the time over which the spiral
    grows to full strength) to t_settle, with the amplitude law
    `switch_on` (one of SWITCH_ON_LAWS: "linear", "quintic"); `potential` holds
    GalacticPotential keyword overrides (e.g. {"n_arms": 2}). Variables x y z vx vy vz (kpc,
    km s-1; z = vz = 0) on dimension `particle`; the test particles have no mass. Attributes:
    time 0 Myr, the parameters, the potential (YAML), the largest relative change of the Jacobi
    integral once the spiral is at full strength, and provenance.
    """
    check("n", n, isinstance(n, (int, np.integer)) and not isinstance(n, bool) and n >= 1,
          "the number of particles must be an integer >= 1")
    check("seed", seed, isinstance(seed, (int, np.integer)) and seed >= 0,
          "must be an integer >= 0")
    check("r_in", r_in, _finite(r_in) and r_in > 0, "must be a finite radius > 0 (kpc)")
    check("r_out", r_out, _finite(r_out) and r_out > r_in, "must be a finite radius > r_in")
    check("dt", dt, _finite(dt) and dt > 0, "must be a finite time step > 0 (Myr)")
    pot = settle_potential(potential)
    if pot.disk is None and pot.halo is None:
        raise InputError("potential: circular orbits need the disk or the halo switched on")
    if t_settle is None:
        t_settle = T_SETTLE
    check("t_settle", t_settle, _finite(t_settle) and t_settle >= 0,
          "must be a finite time >= 0 (Myr)")
    if spiral_ramp is None:
        spiral_ramp = float(t_settle)
    check("spiral_ramp", spiral_ramp, _finite(spiral_ramp) and 0 <= spiral_ramp <= t_settle,
          "must be a time between 0 and t_settle (Myr)")
    check("switch_on", switch_on, switch_on in SWITCH_ON_LAWS,
          f"must be one of {', '.join(SWITCH_ON_LAWS)}")
    set_threads(threads)

    rng = np.random.default_rng((seed, RNG_STREAM))
    x, y = annulus_positions(rng, n, r_in, r_out)
    vx, vy = circular_velocities(pot, x, y)
    pos0 = np.stack([x, y, np.zeros(n)], axis=1)
    vel0 = np.stack([vx, vy, np.zeros(n)], axis=1)
    t0 = -float(t_settle)
    nsteps = math.ceil(t_settle / dt - 1e-9) if t_settle > 0 else 0
    log.info("settling %d test particles for %.1f Myr (%d steps)", n, t_settle, nsteps)
    wall = time.perf_counter()
    bar = None
    if progress:
        from tqdm import tqdm

        bar = tqdm(total=float(t_settle), unit="Myr", desc=f"settle n={n}",
                   bar_format="{l_bar}{bar}| {n:.0f}/{total:.0f} Myr [{elapsed}<{remaining}]")
    report = (lambda t: bar.update(t - t0 - bar.n)) if bar else None
    t_full = t0 + float(spiral_ramp)
    try:
        pos, vel = integrate_orbits(pot, pos0, vel0, t0, t_full, dt, progress=report,
                                    spiral_ramp=spiral_ramp, switch_on_law=switch_on)
        ej0 = jacobi_integral(pot, pos, vel, t_full)  # conserved once the spiral is full
        pos, vel = integrate_orbits(pot, pos, vel, t_full, 0.0, dt, progress=report)
    finally:
        if bar is not None:
            bar.close()
    wall = time.perf_counter() - wall
    ej1 = jacobi_integral(pot, pos, vel, 0.0)
    drift = float(np.max(np.abs(ej1 - ej0) / np.abs(ej0)))

    config = {"experiment": "settle", "n": int(n), "seed": int(seed), "t_settle": float(t_settle),
              "spiral_ramp": float(spiral_ramp), "switch_on": switch_on, "dt": float(dt),
              "r_in": float(r_in), "r_out": float(r_out), "potential": pot.parameters()}
    attrs = {"experiment": "settle", "thesis_section": "4.5", "thesis_figure": "4.2",
             "time": 0.0, "time_units": "Myr", "n_particles": int(n), "seed": int(seed),
             "t_settle": float(t_settle), "t_settle_units": "Myr",
             "spiral_ramp": float(spiral_ramp), "switch_on": switch_on, "dt": float(dt),
             "n_steps": int(nsteps), "r_in": float(r_in), "r_out": float(r_out),
             "radius_units": "kpc", "potential_class": pot.class_name,
             "potential": yaml.safe_dump(pot.parameters(), sort_keys=True),
             "jacobi_rel_change_max": drift, "wall_time_s": wall}
    try:
        attrs["corotation_radius_kpc"] = pot.corotation_radius()
    except ValueError:  # no spiral, or no corotation radius
        pass
    attrs.update(provenance(config))
    spec = {"x": (pos[:, 0], "kpc", "x position"), "y": (pos[:, 1], "kpc", "y position"),
            "z": (pos[:, 2], "kpc", "z position"), "vx": (vel[:, 0], "km s-1", "x velocity"),
            "vy": (vel[:, 1], "km s-1", "y velocity"), "vz": (vel[:, 2], "km s-1", "z velocity")}
    data = {k: ("particle", v, {"units": u, "long_name": ln}) for k, (v, u, ln) in spec.items()}
    coords = {"particle": ("particle", np.arange(n, dtype=np.int64),
                           {"long_name": "particle id", "units": "1"})}
    return xr.Dataset(data, coords=coords, attrs=attrs)
