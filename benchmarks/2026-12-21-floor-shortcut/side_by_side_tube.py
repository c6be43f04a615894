"""Run one tube with the galsph on sys.path; save the final state sorted by id."""
import sys, time, numpy as np
import galsph
from galsph.experiments.shocktube import setup_shocktube
from galsph.parallel import set_threads
set_threads(int(sys.argv[7]) if len(sys.argv) > 7 else 1)
scheme, lattice, v0, res, t_end, out = sys.argv[1], sys.argv[2], float(sys.argv[3]), int(sys.argv[4]), float(sys.argv[5]), sys.argv[6]
sim, lab = setup_shocktube(scheme, lattice, "isothermal", v0, res, t_end, half_length="auto", half_width=0.5 if res >= 7 else 1.0)
t0 = time.perf_counter()
sim.advance_to(t_end)
w = time.perf_counter() - t0
o = sim.sorted_by_id()
np.savez(out, x=sim.x[o], v=sim.v[o], h=sim.h[o], rho=sim.rho[o], alpha=sim.alpha[o], wall=w, updates=sim.particle_updates)
print(galsph.__file__, out, "wall %.2f upd/s %.3g dens %.1f force %.1f" % (w, sim.particle_updates / w, sim.timers["density"], sim.timers["force"]))
