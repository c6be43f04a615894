"""sigma(r) of the shocked gas of sinusoidal-potential runs (sp-uniform, sp-clumps0.1) before
and after removing each region's mean velocity gradient, and over the denser part of the
shocked gas (issue 16).
Usage: gradient.py OUT_DIR RUN_DIR...

For every run (a `galsph ch3-run` folder) at the scene's time, t = 0.3, and three selections:
  energy         the gas the energy rule calls shocked (the workflow's);
  dense-half     the shocked gas at least as dense as the shocked gas's median density
                 (`shocked_gas(..., "dense")`, `galsph dispersion --selection dense`);
  dense-quarter  the shocked gas at least as dense as its 75th percentile;
the regions of `analysis.dispersion.dispersion_curve` (the same greedy densest-first centres,
15 sizes 0.01-1, at most 50 regions of at least 10 particles), and in each region the
mass-weighted dispersion of v_x
  raw       about the region's mean (what Table 3.1 measures), and
  residual  about the region's mass-weighted least-squares linear field v_x = a + G . (x - x_c),
            i.e. with the bulk velocity gradient across the region taken out.
A linear field alone gives sigma_raw = |G| r / sqrt(5) in a uniformly filled ball (slope 1)
and sigma_residual = 0.  Writes gradient_curves.csv and gradient_slopes.csv: slopes over the
fit range of `analysis.dispersion.fit_range` (as Table 3.1 fits them) and over 3 h to
BELOW_LAYERS, sizes smaller than the distance between the slab's two dense layers."""
import sys
from pathlib import Path

import numpy as np
import pandas as pd
from scipy.spatial import cKDTree

from galsph.analysis.dispersion import _choose_centres, fit_range, fit_slope, local_slopes
from galsph.experiments.chapter3 import box_from_attrs, read_snapshot, shocked_gas

SIZES = np.logspace(-2, 0, 15)
MAX_REGIONS, MIN_PARTICLES = 50, 10
# the two dense layers at the slab's edges lie ~0.26 apart at t = 0.3 (at 5e4, 1e5 and 2e5)
BELOW_LAYERS = 0.2


def region_sigmas(y, v, m, centre, members, size):
    """(raw, residual, |G|) of v over the particles `members` (mass-weighted), positions taken
    relative to the centre by the minimum image."""
    w = m[members] / m[members].sum()
    vv = v[members]
    raw = np.sqrt(max(w @ (vv - w @ vv) ** 2, 0.0))
    d = y[members] - y[centre]
    d -= size * np.round(d / size)
    d -= w @ d
    a = np.hstack([np.ones((len(members), 1)), d]) * np.sqrt(w)[:, None]
    coef, *_ = np.linalg.lstsq(a, vv * np.sqrt(w), rcond=None)
    resid = vv - (coef[0] + d @ coef[1:])
    return raw, np.sqrt(max(w @ resid ** 2, 0.0)), float(np.linalg.norm(coef[1:]))


def measure(ds, selection, shocked):
    """The sigma(r) curve (a DataFrame) and the slopes (a list of rows) of one selection."""
    x = np.stack([ds.x.values, ds.y.values, ds.z.values], axis=1)[shocked]
    v, m = ds.vx.values[shocked], ds.mass.values[shocked]
    rho, h = ds.rho.values[shocked], float(np.median(ds.h.values[shocked]))
    kind, lo, hi = box_from_attrs(ds.attrs).arrays()[:3]
    # periodic y, z as in the scene; x open (a box so wide that nothing wraps)
    origin = np.where(kind == 1, lo, x.min(axis=0))
    size = np.where(kind == 1, hi - lo, 10.0 * np.ptp(x, axis=0) + 1.0)
    y = np.mod(x - origin, size)
    tree = cKDTree(y, boxsize=size)
    order = np.argsort(-rho, kind="stable")
    rows = []
    for r in SIZES:
        centres = _choose_centres(order, x, float(r), MAX_REGIONS, kind, lo, hi)
        found = [region_sigmas(y, v, m, c, members, size) for c in centres
                 if (members := np.asarray(tree.query_ball_point(y[c], r), dtype=np.int64)).size
                 >= MIN_PARTICLES]
        if found:
            raw, res, grad = np.array(found).T
            rows.append({"scene": ds.attrs["scene"], "n_particles": int(ds.attrs["n_particles"]),
                         "selection": selection,
                         "n_selected": int(shocked.sum()), "size": r, "r_over_h": r / h,
                         "n_regions": len(found), "sigma_raw": raw.mean(),
                         "sigma_residual": res.mean(), "gradient_median": np.median(grad)})
    curve = pd.DataFrame(rows)
    curve["local_slope_raw"] = local_slopes(curve["size"].values, curve["sigma_raw"].values)
    fits = []
    for name in ("sigma_raw", "sigma_residual"):
        r, s = curve["size"].values, curve[name].values
        lo_, hi_ = fit_range(r, s, h)
        a, e, n = fit_slope(r, s, lo_, hi_)
        b, f, k = fit_slope(r, s, lo_, BELOW_LAYERS)
        fits.append({"scene": ds.attrs["scene"], "n_particles": int(ds.attrs["n_particles"]),
                     "selection": selection,
                     "n_selected": int(shocked.sum()), "sigma": name, "h_shocked": h,
                     "fit_lo": lo_, "fit_hi": hi_, "fit_points": n, "slope": a,
                     "fit_error": e, "slope_below_layers": b, "error_below_layers": f,
                     "points_below_layers": k})
    return curve, fits


out = Path(sys.argv[1])
curves, fits = [], []
for run in map(Path, sys.argv[2:]):
    ini, ds = read_snapshot(run / "t0.000.nc"), read_snapshot(run / "t0.300.nc")
    energy, _ = shocked_gas(ini, ds)
    rho = ds.rho.values
    selections = {"energy": energy, "dense-half": shocked_gas(ini, ds, "dense")[0],
                  "dense-quarter": energy & (rho >= np.percentile(rho[energy], 75))}
    for selection, shocked in selections.items():
        curve, slopes = measure(ds, selection, shocked)
        curves.append(curve)
        fits += slopes
curves = pd.concat(curves)
curves.to_csv(out / "gradient_curves.csv", index=False, float_format="%.4g")
fits = pd.DataFrame(fits)
fits.to_csv(out / "gradient_slopes.csv", index=False, float_format="%.4g")
with pd.option_context("display.width", 200):
    print(curves.to_string(index=False, float_format=lambda v: f"{v:.3g}"))
    print(fits.to_string(index=False, float_format=lambda v: f"{v:.3g}"))
