"""Table 2.1 cells at v0 = 10 on our offset lattice ((d/2, d/2) shift of the x > 0 stream) and on a
(d/2, 0) variant, SPH and aXSPH: does the construction set the deep interpenetration?

    .venv/bin/python benchmarks/2026-12-21-ch2-failures/table2_1_res8/offset_variant.py RES
"""
import sys, time
import numpy as np
import galsph.experiments.shocktube as st
from galsph.ics import lattice as L
from galsph.parallel import set_threads
set_threads(1)
orig = L.colliding_flow_lattice
def variant(kind, resolution, xr, yr, zr):
    pos, layer = orig(kind, resolution, xr, yr, zr)
    if kind == "offset" and MODE == "y-only":
        d = 1.0 / resolution
        right = pos[:, 0] > 0.5 * (xr[0] + xr[1])
        pos[right, 2] = zr[0] + np.mod(pos[right, 2] - 0.5 * d - zr[0], zr[1] - zr[0])
    return pos, layer
st.colliding_flow_lattice = variant
res = int(sys.argv[1])
for MODE in ("both", "y-only"):
    for scheme in ("sph", "axsph"):
        t = time.time()
        _, h = st.run_shocktube_history(scheme, "offset", "isothermal", 10.0, res, 0.4, samples=40, half_length="auto", threads=1)
        i2 = np.argmin(abs(h.time.values - 0.2))
        print(MODE, scheme, res, "layers t2", h.layers.values[i2].tolist(), "t4", h.layers.values[-1].tolist(), "dist t4 %.3f" % h.penetration_distance.values[-1].max(), f"{time.time()-t:.0f}s", flush=True)
