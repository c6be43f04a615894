"""Issue 16: how well does the Section 3.2.4 measurement recover a known sigma(r) slope?

Particles at random in a periodic unit cube carry a Gaussian random velocity field with
sigma(r) ~ r^slope (galsph.analysis.dispersion.gaussian_velocity_field) plus, optionally,
uncorrelated particle noise. For each case the slope of the thesis's statistic (the mean over
regions, `dispersion_curve`) is fitted from fit_min_h * h to a quarter of the box and set beside
the slope of the field's exact sigma(r) over the same sizes (`gaussian_field_dispersion`, noise
added in quadrature) and the ideal slope. h = 1.2 N^(-1/3), as an SPH run of N particles has.
Writes synthetic_slopes.csv. One thread; about a minute.
"""
import csv
import itertools
from pathlib import Path

import numpy as np

from galsph.analysis.dispersion import (dispersion_curve, fit_slope, gaussian_field_dispersion,
                                        gaussian_velocity_field)
from galsph.parallel import set_threads
from galsph.sph import Box

set_threads(1)
box = Box(("periodic",) * 3, (0.0,) * 3, (1.0,) * 3)
rows = []
for n in (20000, 80000):
    x = np.random.default_rng(n).uniform(0.0, 1.0, (n, 3))
    h = 1.2 * n ** (-1.0 / 3.0)
    sizes = np.logspace(np.log10(h), np.log10(0.25), 14)
    for slope, seed in itertools.product((0.3, 0.5, 0.7), (1, 2, 3)):
        field = gaussian_velocity_field(x, slope, seed)
        exact = gaussian_field_dispersion(sizes, slope, seed)
        for noise_rel in (0.0, 0.5, 1.0):
            # noise as a fraction of the field's own sigma at r = 2h
            noise = noise_rel * float(np.interp(np.log(2 * h), np.log(sizes), exact))
            v = field + noise * np.random.default_rng(seed + 100).normal(size=n)
            c = dispersion_curve(x, v, 1.0 / n, np.ones(n), -np.inf, sizes, box=box,
                                 max_regions=50)
            expected = np.sqrt(exact ** 2 + noise ** 2)
            for fit_min_h in (1.0, 2.0, 3.0, 4.0):
                lo = fit_min_h * h
                a, err, npts = fit_slope(sizes, c["sigma"][:, 0], lo, 0.25)
                rows.append({"n": n, "h": round(h, 5), "slope": slope, "seed": seed,
                             "noise_over_sigma_2h": noise_rel, "fit_min_h": fit_min_h,
                             "fit_lo": round(lo, 5), "fit_hi": 0.25, "points": npts,
                             "measured": round(a, 4), "fit_error": round(err, 4),
                             "exact_over_range": round(fit_slope(sizes, expected, lo, 0.25)[0], 4),
                             "exact_no_noise": round(fit_slope(sizes, exact, lo, 0.25)[0], 4)})
out = Path(__file__).with_name("synthetic_slopes.csv")
with out.open("w", newline="") as f:
    w = csv.DictWriter(f, fieldnames=list(rows[0]))
    w.writeheader()
    w.writerows(rows)
print(f"wrote {out} ({len(rows)} rows)")
