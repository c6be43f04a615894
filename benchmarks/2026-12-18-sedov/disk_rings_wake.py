"""Cold (50 K) disk to 200 Myr with and without the wake-up: the rings measures (issue 21).

    .venv/bin/python benchmarks/2026-12-18-sedov/disk_rings_wake.py 1e5 > disk_rings_wake.txt
"""
import sys
import time

import numba
import numpy as np

from galsph import units
from galsph.analysis.radial_profile import ring_metrics
from galsph.experiments.disk import setup_disk
from galsph.experiments.disk_ics import make_disk_ics
from galsph.experiments.settle import run_settle
numba.set_num_threads(2)
n = int(float(sys.argv[1]))
ics = make_disk_ics(run_settle(n, threads=2), temperature=50.0, threads=2)
for opts in (dict(), dict(wake_up=False)):
    sim, _ = setup_disk(ics, temperature=50.0, snapshot_every=20.0, **opts)
    t0 = time.perf_counter()
    for t in (160.0, 200.0):
        sim.advance_to(t / units.KPC_PER_KMS_IN_MYR)
        print(opts, t, ring_metrics(sim.x[:, 0], sim.x[:, 1], sim.mass), "updates", sim.particle_updates, "woken", sim.n_woken, "wall", round(time.perf_counter() - t0, 1), flush=True)
