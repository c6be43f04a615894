"""The step error of the Courant condition on a travelling sound wave (issue 13).

An isothermal sound wave (amplitude 1e-3 c, one wavelength across a periodic unit box, 16^3
particles, period 1, leapfrog, block steps) after one period, for both signal speeds of the
Courant condition (`SPHParameters.signal_speed`) at C = 0.3, 0.6 and 1, with alpha = 1 (the
disks) and alpha = 0.  `dt_error` is the rms difference of v_x from a global-step run at
C = 0.3/8 (the time-converged wave), `error` the rms difference from the exact wave, both in
units of the amplitude: the first is what the step costs, the second adds what the kernel and
the viscosity cost.

    .venv/bin/python benchmarks/2026-12-18-signal-speed/sound_wave.py OUT.csv
"""
import sys

import numba
import numpy as np
import pandas as pd

from galsph.sph import Box, Simulation, SPHParameters

AMP, K, N_SIDE, T_END = 1e-3, 2.0 * np.pi, 16, 1.0


def run(**params):
    g = (np.arange(N_SIDE) + 0.5) / N_SIDE
    x0 = np.stack([a.ravel() for a in np.meshgrid(g, g, g, indexing="ij")], axis=1)
    x = x0.copy()
    x[:, 0] = (x0[:, 0] + AMP / K * np.cos(K * x0[:, 0])) % 1.0  # rho = 1 + AMP sin(k x)
    v = np.zeros_like(x)
    v[:, 0] = AMP * np.sin(K * x0[:, 0])
    p = SPHParameters(eos="isothermal", integrator="leapfrog", dt_max=0.05, **params)
    box = Box(("periodic",) * 3, (0.0, 0.0, 0.0), (1.0, 1.0, 1.0))
    sim = Simulation(x, v, np.full(N_SIDE ** 3, 1.0 / N_SIDE ** 3), p, box=box, cs=1.0)
    sim.advance_to(T_END)
    exact = AMP * np.sin(K * x0[:, 0] - K * T_END)
    return sim.v[sim.sorted_by_id(), 0] / AMP, exact / AMP, sim.particle_updates


def main(out):
    numba.set_num_threads(1)
    rows = []
    rms = lambda a: float(np.sqrt(np.mean(a ** 2)))  # noqa: E731
    for alpha in (1.0, 0.0):
        ref, exact, _ = run(alpha=alpha, timestepping="global", courant=0.3 / 8)
        for signal in ("monaghan1989", "phantom"):
            for courant in (0.3, 0.6, 1.0):
                vx, _, updates = run(alpha=alpha, signal_speed=signal, courant=courant)
                rows.append({"alpha": alpha, "signal_speed": signal, "courant": courant,
                             "particle_updates": updates, "dt_error": rms(vx - ref),
                             "error": rms(vx - exact), "reference_error": rms(ref - exact)})
                print(rows[-1], flush=True)
    pd.DataFrame(rows).to_csv(out, index=False)


if __name__ == "__main__":
    main(sys.argv[1])
