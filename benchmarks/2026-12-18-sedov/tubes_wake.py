"""Chapter 2 adiabatic tubes (Figs 2.10, 2.11) with and without the wake-up, and with one global
step: the change of total energy (boundary inflow included, the same in every run) and the
post-shock state.

    .venv/bin/python benchmarks/2026-12-18-sedov/tubes_wake.py > tubes_wake.txt
"""
import sys
import time

import numba
import numpy as np

from galsph.experiments.shocktube import setup_shocktube
numba.set_num_threads(2)
rows = []
for fig, v0, t_end in (("fig2.10", 1.0, 1.0), ("fig2.11", 10.0, 0.1)):
    for scheme in ("sph", "asph"):
        for name, opts in (("wake", {}), ("asleep", {"wake_up": False}), ("wake_L1", {"limiter_levels": 1}), ("global", {"timestepping": "global"})):
            out = setup_shocktube(scheme, "unaligned", "adiabatic", v0, 6, t_end, **opts)
            sim = out[0] if isinstance(out, tuple) else out
            sim.advance_to(0.0); e0 = sim.total_energy()
            t = time.perf_counter(); sim.advance_to(t_end); wall = time.perf_counter() - t
            central = np.abs(sim.x[:, 0]) < 0.25
            print(fig, scheme, name, "dE/E0 %.4e" % (sim.total_energy() / e0 - 1), "rho_c %.4f" % np.median(sim.rho[central]), "u_c %.4f" % np.median(sim.u[central]), "updates", sim.particle_updates, "woken", sim.n_woken, "wall %.1f" % wall, flush=True)
