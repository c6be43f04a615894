"""Which of the sink formation tests refuses the dense gas of the 5e9 Msun disk?

For each given state (initial conditions or a snapshot of a `galsph disk` run), the engine is
set up as `galsph disk --self-gravity --disk-mass M` would (sinks off), one evaluation at that
time gives rho and div v, and every particle above the sink threshold then goes through the
tests of `galsph.sph.sinks` exactly as `Simulation._accrete_and_form` applies them (its group:
the gas within r_acc, by `sinks.within`; its energies: `sinks.group_energies` with the
particles' h as softening and E_th = 3/2 m c_s^2), without forming anything, so each
candidate is judged on its own.  Several accretion radii can be given: the group is then
the gas within each of them.

Usage: python formation_tests.py STATE.nc [...] [--disk-mass 5e9] [--temperature 1e4]
           [--sink-density 30] [--sink-radius 50 [100 ...]] [--candidates FILE] > formation_tests.csv
(the states first: --sink-radius takes every number after it)
Writes one row per state and radius: the number of candidates (rho above the threshold), how
many fail each test first ("converging": div v >= 0, "bound": E_grav >= 0 (never, with
positive masses), "alpha": alpha = E_th/|E_grav| > 1/2,
"alpha+beta": alpha + beta > 1 with beta = E_rot/|E_grav|, "energy": E_kin + E_th + E_grav >= 0;
"forms": none), how many fail the alpha test at all, and the smallest and median alpha, beta,
e = (E_kin + E_th + E_grav)/|E_grav| and group size.  `--candidates` writes one row per
candidate and radius: rho (Msun pc^-3), div v (km/s/kpc), group size and mass (Msun), alpha,
beta, e and the first test failed.
"""
import argparse
import sys

import numpy as np
import pandas as pd

from galsph import units
from galsph.experiments.disk import setup_disk, sink_density
from galsph.io import read_dataset
from galsph.potentials import GalacticPotential
from galsph.sph.sinks import failed_energy_test, group_energies, within


def first_failure(divv, energies):
    """The first formation test a candidate fails, in the engine's order: "converging" (div v
    must be < 0), then `sinks.failed_energy_test`'s; "forms" if it passes them all."""
    if not divv < 0.0:
        return "converging"
    return failed_energy_test(*energies) or "forms"


def candidates(path, disk_mass, temperature, threshold_cm3, radii_pc):
    """The candidates' rows of one state, for each accretion radius (pc), and the (state, time,
    n_gas, radius) judged.  The gas is rescaled to `disk_mass` (Msun) as `--disk-mass` does: a
    state holding sinks would need their mass added first (none of ours has any)."""
    ds = read_dataset(path)
    ds["mass"] = ds["mass"] * (disk_mass / float(ds["mass"].sum()))
    sim, _ = setup_disk(ds, temperature, potential=GalacticPotential(),
                        gravitational_constant=units.G)
    sim.evaluate(0)  # all particles, at the time of the state
    g = units.G
    rho_min = sink_density(threshold_cm3)
    u_th = 1.5 * sim.cs ** 2
    sim.tree.refit(sim.x, sim.h)
    dense = np.flatnonzero(sim.rho > rho_min)
    rows = []
    states = [(str(path), float(ds.attrs.get("time", 0.0)), sim.n, r) for r in radii_pc]
    for radius_pc in radii_pc:
        for i in dense[np.argsort(-sim.rho[dense], kind="stable")]:
            members = within(sim.x, sim.x[i], radius_pc * 1e-3, *sim.tree.arrays())
            energies = group_energies(members, sim.x, sim.v, sim.mass, sim.h, u_th, g)
            e_kin, e_th, e_rot, e_grav = energies
            alpha, beta = e_th / -e_grav, e_rot / -e_grav
            e = (e_kin + e_th + e_grav) / -e_grav
            rows.append({"state": str(path), "time_myr": float(ds.attrs.get("time", 0.0)),
                         "n_gas": sim.n, "radius_pc": radius_pc,
                         "rho": sim.rho[i] * units.MSUN_KPC3_IN_MSUN_PC3, "divv": sim.divv[i],
                         "n_group": members.size, "group_mass": sim.mass[members].sum(),
                         "alpha": alpha, "beta": beta, "e": e,
                         "fails": first_failure(sim.divv[i], energies)})
    return rows, states


def summary(t, states):
    """One row per state and radius of the candidates' table `t`; `states` holds (state, time,
    n_gas, radius) for each, so that a state without candidates has its row too."""
    rows = []
    for state, time_myr, n_gas, radius in states:
        c = t[(t["state"] == state) & (t["radius_pc"] == radius)] if len(t) else t
        first = c["fails"].value_counts() if len(c) else {}
        row = {"state": state, "time_myr": time_myr, "n_gas": n_gas, "radius_pc": radius,
               "candidates": len(c),
               **{f"first_{k}": int(first.get(k, 0))
                  for k in ("converging", "bound", "alpha", "alpha+beta", "energy", "forms")}}
        if len(c):
            row.update(fail_alpha=int((c["alpha"] > 0.5).sum()), rho_max=c["rho"].max(),
                       alpha_min=c["alpha"].min(), alpha_median=c["alpha"].median(),
                       beta_median=c["beta"].median(), e_min=c["e"].min(),
                       e_median=c["e"].median(), n_group_median=c["n_group"].median())
        rows.append(row)
    return pd.DataFrame(rows)


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("states", nargs="+")
    p.add_argument("--disk-mass", type=float, default=5e9)
    p.add_argument("--temperature", type=float, default=1e4)
    p.add_argument("--sink-density", type=float, default=30.0, help="H atoms cm^-3")
    p.add_argument("--sink-radius", type=float, nargs="+", default=[50.0], help="pc")
    p.add_argument("--candidates", help="CSV of every candidate")
    args = p.parse_args()
    rows, states = [], []
    for path in args.states:
        found, judged = candidates(path, args.disk_mass, args.temperature, args.sink_density,
                                   args.sink_radius)
        rows += found
        states += judged
    t = pd.DataFrame(rows)
    if args.candidates:
        t.to_csv(args.candidates, index=False, float_format="%.5g")
    summary(t, states).to_csv(sys.stdout, index=False, float_format="%.4g")


if __name__ == "__main__":
    main()
