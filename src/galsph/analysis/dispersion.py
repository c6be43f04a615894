"""Velocity dispersion against size scale: the measurement of thesis Section 3.2.4 and the
analytic clump collisions of Section 3.3.

Measurement (`dispersion_curve`). "The 1D velocity dispersion of the post-shock gas ... Only the
v_x velocities ... averaged over numerous regions of that size scale. The regions are 3-D and
chosen to centre on the densest particles in the shock. Only particles with densities greater
than the maximum pre-shock density are considered." Which gas is "in the shock" is the
caller's choice, passed as densities and a threshold (galsph.experiments.chapter3.shocked_gas
selects it by the change of its specific energy, and says why). Our reading of the rest, where
the thesis leaves a choice open:
  - a region of size r is a sphere of radius r (the analytic models of Section 3.3 use disks of
    radius r, and Fig 3.14's turnover at r ~ r_cl - b/2 is a radius);
  - centres: the densest shocked particles, taken in order of decreasing density and skipping
    any closer than r to a centre already taken (so the regions of one size are distinct), at
    most `max_regions` of them; a region counts when it holds at least `min_particles` shocked
    particles;
  - the dispersion of a region is the mass-weighted standard deviation of the velocity
    component, with the unbiased (reliability-weights) variance
        s^2 = sum w (v - vbar)^2 / (W - sum w^2 / W),   W = sum w,
    which for equal masses is the sample variance with n - 1;
  - sigma(r) is the mean of the regions' dispersions; its standard error is also returned.
Periodic axes are honoured through the engine's tree images (galsph.sph.neighbours).

Slope (`fit_slope`): least-squares fit of log sigma against log r, with the standard error of
the slope from the fit's residuals, over the range `fit_range` takes from the run itself: from
FIT_MIN_H median smoothing lengths of the shocked gas (below that a region sees the velocity
field as the kernel has smoothed it, and the local slope climbs towards 1 at every N) to the
size where sigma levels off (the region then holds "the full range of structure inherent in
the initial distribution", Section 3.2.4), at most FIT_MAX, and never past a step in sigma
steeper than r^1 (JUMP_SLOPE): no statistically homogeneous velocity field gives one (its
structure function grows at most as r^2, so sigma at most as r), so there the regions have
reached gas of another flow (the second dense layer of a uniform shock's slab, the pre-shock
stream; benchmarks/2026-12-25-ch3-uniform-sp/).

Analytic models (Section 3.3): two uniform spheres of radii r1 = 1 and r2 and equal density,
moving at +-v0 = 1 along x, centres at y = -b/2 and +b/2; all their gas is compressed into the
yz plane. Column densities are scaled so that sphere 1 has Sigma_max = 1 along its diameter:
Sigma_i(d) = sqrt(r_i^2 - d^2) at distance d from the sphere's axis; the shocked gas moves at
v_s = (Sigma_1 - Sigma_2) v0 / (Sigma_1 + Sigma_2) (eq 3.3). The mass-weighted dispersion of v_s
within disks of radius R (`two_clump_dispersion`) is centred on the point of maximum overlap,
the point of the line of centres where the smaller of the two columns is largest (where most
mass from both clumps meets head on; y = 0 for equal radii, as in the thesis). Only gas that
meets gas of the other clump (both columns > 0) is shocked, and only that gas is counted: the
dispersion then levels off once the disk covers the overlap (Section 3.3.1: "for size-scales
> r - b/2 ... the velocity size-scale relation flattens") at ~0.3 v0 for b >= 0.5 (the thesis's
"maximum of ~0.3"); counting the unshocked gas too, at +-v0, would instead make sigma climb
towards v0 beyond r - b/2.
"""
import math

import numpy as np
from numba import njit, prange

from ..sph.boundaries import Box
from ..sph.neighbours import KDTree, collect_grow

# --- measurement (Section 3.2.4) --------------------------------------------------------------


@njit(cache=True)
def _choose_centres(order, x, radius, max_regions, kind, lo, hi):
    """Greedy centres: particles in `order` (densest first) at least `radius` from the centres
    already taken (minimum image on periodic axes)."""
    chosen = np.empty(max_regions, dtype=np.int64)
    n = 0
    r2 = radius * radius
    for k in range(order.shape[0]):
        i = order[k]
        ok = True
        for c in range(n):
            j = chosen[c]
            d2 = 0.0
            for a in range(3):
                d = x[i, a] - x[j, a]
                if kind[a] == 1:
                    length = hi[a] - lo[a]
                    d -= length * math.floor(d / length + 0.5)
                d2 += d * d
            if d2 < r2:
                ok = False
                break
        if ok:
            chosen[n] = i
            n += 1
            if n == max_regions:
                break
    return chosen[:n]


@njit(cache=True, parallel=True)
def _region_moments(centres, radius, x, vel, w, depth, start, end, box_lo, box_hi, hmax, kind,
                    lo, hi, signs, offsets):
    """Count, weight sum, weight^2 sum, weighted mean and weighted second central moment of
    each velocity column within `radius` of each centre (tree order; images included)."""
    nc = centres.shape[0]
    ncomp = vel.shape[1]
    count = np.zeros(nc, dtype=np.int64)
    wsum = np.zeros(nc)
    w2sum = np.zeros(nc)
    mean = np.zeros((nc, ncomp))
    m2 = np.zeros((nc, ncomp))
    r2 = radius * radius
    for c in prange(nc):
        i = centres[c]
        q = x[i].copy()
        out, nout = collect_grow(q, q, radius, False, radius, depth, start, end, box_lo, box_hi,
                                 hmax, kind, lo, hi, signs, offsets, 64)
        # Welford's weighted update per component: stable for tiny dispersions
        for r in range(nout):
            k = out[r, 0]
            m = out[r, 1]
            for j in range(start[k], end[k]):
                d2 = 0.0
                for a in range(3):
                    d = q[a] - (signs[m, a] * x[j, a] + offsets[m, a])
                    d2 += d * d
                if d2 >= r2:
                    continue
                count[c] += 1
                wj = w[j]
                wsum[c] += wj
                w2sum[c] += wj * wj
                for b in range(ncomp):
                    delta = vel[j, b] - mean[c, b]
                    mean[c, b] += delta * wj / wsum[c]
                    m2[c, b] += wj * delta * (vel[j, b] - mean[c, b])
    return count, wsum, w2sum, mean, m2


def region_dispersions(x, vel, mass, centres, radius, box=None, leaf_size=16):
    """Dispersion of each velocity column (vel is (N, ncomp)) within `radius` of each centre
    (indices into x): returns (counts (K,), sigma (K, ncomp)); sigma is NaN below 2 particles."""
    box = box if box is not None else Box.open()
    x = np.ascontiguousarray(x, dtype=np.float64)
    vel = np.asarray(vel, dtype=np.float64)
    vel = np.ascontiguousarray(vel[:, None] if vel.ndim == 1 else vel)
    mass = np.ascontiguousarray(np.broadcast_to(np.asarray(mass, dtype=np.float64),
                                                (x.shape[0],)))
    order = KDTree.build_order(x, leaf_size)
    inverse = np.empty_like(order)
    inverse[order] = np.arange(order.size)
    tree = KDTree(x.shape[0], leaf_size)
    xs = np.ascontiguousarray(x[order])
    tree.refit(xs, np.zeros(x.shape[0]))
    count, wsum, w2sum, _, m2 = _region_moments(
        inverse[np.asarray(centres, dtype=np.int64)], float(radius), xs,
        np.ascontiguousarray(vel[order]), np.ascontiguousarray(mass[order]), *tree.arrays(),
        *box.arrays())
    with np.errstate(invalid="ignore", divide="ignore"):
        denom = wsum - w2sum / wsum
        var = m2 / denom[:, None]
    sigma = np.sqrt(np.maximum(var, 0.0))
    sigma[count < 2] = np.nan
    return count, sigma


def dispersion_curve(x, vel, mass, rho, threshold, sizes, box=None, max_regions=50,
                     min_particles=10):
    """sigma(r) of the gas denser than `threshold` (Section 3.2.4) for each size r in `sizes`.

    vel is (N,) or (N, ncomp) (velocity components or projections). Returns a dict of arrays
    over sizes: `sigma` (sizes, ncomp): mean over regions (the thesis's "averaged over
    numerous regions"); `sigma_sem`: its standard error; `sigma_rms`: the root mean square over
    regions, which is what a field's spectrum predicts (`gaussian_field_dispersion`; the mean
    falls below it where the regions' dispersions scatter: by 2-5% for regions of a few h on
    the Gaussian test field, where a region's dispersion is the field's local gradient);
    `n_regions`; `median_particles` (per region); plus `n_shocked`.
    """
    x = np.asarray(x, dtype=np.float64).reshape(-1, 3)
    vel = np.asarray(vel, dtype=np.float64)
    vel = vel[:, None] if vel.ndim == 1 else vel
    rho = np.asarray(rho, dtype=np.float64)
    mass = np.broadcast_to(np.asarray(mass, dtype=np.float64), rho.shape)
    box = box if box is not None else Box.open()
    sel = np.flatnonzero(rho > threshold)
    sizes = np.asarray(sizes, dtype=np.float64)
    ncomp = vel.shape[1]
    out = {"size": sizes, "sigma": np.full((sizes.size, ncomp), np.nan),
           "sigma_sem": np.full((sizes.size, ncomp), np.nan),
           "sigma_rms": np.full((sizes.size, ncomp), np.nan),
           "n_regions": np.zeros(sizes.size, dtype=np.int64),
           "median_particles": np.zeros(sizes.size), "n_shocked": int(sel.size)}
    if sel.size < max(min_particles, 2):
        return out
    xs, vs, ms, rs = x[sel], vel[sel], mass[sel], rho[sel]
    by_density = np.argsort(-rs, kind="stable")
    kind, lo, hi = box.arrays()[:3]
    for k, r in enumerate(sizes):
        centres = _choose_centres(by_density, xs, float(r), int(max_regions), kind, lo, hi)
        counts, sig = region_dispersions(xs, vs, ms, centres, r, box)
        good = counts >= min_particles
        if not good.any():
            continue
        out["n_regions"][k] = int(good.sum())
        out["median_particles"][k] = float(np.median(counts[good]))
        out["sigma"][k] = sig[good].mean(axis=0)
        out["sigma_rms"][k] = np.sqrt((sig[good] ** 2).mean(axis=0))
        if good.sum() > 1:
            out["sigma_sem"][k] = sig[good].std(axis=0, ddof=1) / math.sqrt(good.sum())
    return out


def fit_slope(sizes, sigma, lo=None, hi=None):
    """Least-squares slope alpha of log sigma = alpha log r + c over lo <= r <= hi (finite,
    positive sigma only); returns (alpha, standard error, number of points). NaN if < 3."""
    sizes = np.asarray(sizes, dtype=float)
    sigma = np.asarray(sigma, dtype=float)
    use = np.isfinite(sigma) & (sigma > 0)
    if lo is not None:
        use &= sizes >= lo * (1 - 1e-12)
    if hi is not None:
        use &= sizes <= hi * (1 + 1e-12)
    n = int(use.sum())
    if n < 3:
        return math.nan, math.nan, n
    lx, ly = np.log(sizes[use]), np.log(sigma[use])
    coef, cov = np.polyfit(lx, ly, 1, cov="unscaled")
    resid = ly - np.polyval(coef, lx)
    s2 = float(resid @ resid) / (n - 2)
    return float(coef[0]), float(math.sqrt(cov[0, 0] * s2)), n


# fit_range: the resolved sizes start at FIT_MIN_H median h of the shocked gas; sigma has
# levelled off where its local slope falls below FLAT_SLOPE; a step between two sizes steeper
# than r^JUMP_SLOPE ends the fit below it; no fit reaches beyond FIT_MAX
FIT_MIN_H = 3.0
FLAT_SLOPE = 0.1
JUMP_SLOPE = 1.0
FIT_MAX = 0.5


def local_slopes(sizes, sigma):
    """d ln sigma / d ln r at each size, by centred differences over the finite, positive part
    of the curve (one-sided at its ends); NaN elsewhere."""
    sizes = np.asarray(sizes, dtype=float)
    sigma = np.asarray(sigma, dtype=float)
    out = np.full(sizes.shape, np.nan)
    use = np.flatnonzero(np.isfinite(sigma) & (sigma > 0))
    if use.size >= 2:
        out[use] = np.gradient(np.log(sigma[use]), np.log(sizes[use]))
    return out


def fit_range(sizes, sigma, h, min_h=FIT_MIN_H, flat=FLAT_SLOPE, max_size=FIT_MAX,
              jump=JUMP_SLOPE):
    """(lo, hi) of the sizes a run's slope is fitted over: lo = min_h h (h the median smoothing
    length of the shocked gas); hi the size before the plateau, at most max_size, and at most
    the size below the first step of the resolved curve steeper than r^jump.  The plateau is
    where sigma has levelled off for good: the sizes from which the local slope (of the curve
    above lo) stays below `flat` to the largest size; a flat stretch followed by a rise (the
    fractals' curves) is not one.  A step d ln sigma / d ln r > jump between neighbouring
    sizes is where the regions take in another flow (module docstring); what lies above it is
    not the power law of the gas within one flow.  A curve flat from lo on (or up to such a
    step) leaves fewer than 3 sizes in the range: no power law is resolved."""
    sizes = np.asarray(sizes, dtype=float)
    sigma = np.asarray(sigma, dtype=float)
    lo = float(min_h * h)
    resolved = np.flatnonzero(sizes >= lo * (1 - 1e-12))
    # local slopes of the resolved part only: the unresolved sizes below lo do not enter
    slopes = local_slopes(sizes[resolved], sigma[resolved])
    finite = np.isfinite(slopes)
    rising = np.flatnonzero(finite & (slopes >= flat))
    last = rising[-1] if rising.size else -1
    hi = float(max_size)
    if finite[last + 1:].any():
        # the plateau starts at the first finite size after the last rising one
        k = resolved[last + 1 + np.flatnonzero(finite[last + 1:])[0]]
        hi = min(hi, float(sizes[k - 1]) if k > 0 else 0.0)
    good = resolved[np.isfinite(sigma[resolved]) & (sigma[resolved] > 0)]
    steps = np.diff(np.log(sigma[good])) / np.diff(np.log(sizes[good]))
    steep = np.flatnonzero(steps > jump)
    if steep.size:
        hi = min(hi, float(sizes[good[steep[0]]]))
    return lo, hi


def _rfft_wavenumbers(grid):
    """Integer wavenumbers kx, ky, kz of the half-spectrum of a grid^3 real FFT, broadcast."""
    k1 = np.fft.fftfreq(grid) * grid
    kz = np.fft.rfftfreq(grid) * grid
    return k1[:, None, None], k1[None, :, None], kz[None, None, :]


def _gaussian_field_grid(slope, seed, grid):
    """The grid^3 realisation behind `gaussian_velocity_field`: P(k) ~ k^-(3 + 2 slope), zero
    mean, unit variance."""
    if not 0.0 < slope < 1.0:
        raise ValueError(f"slope={slope!r}: must lie in (0, 1), where sigma(r) ~ r^slope")
    rng = np.random.default_rng(seed)
    kx, ky, kz = _rfft_wavenumbers(grid)
    k = np.sqrt(kx ** 2 + ky ** 2 + kz ** 2)
    amp = np.zeros_like(k)
    amp[k > 0] = k[k > 0] ** (-(3.0 + 2.0 * slope) / 2.0)
    field = np.fft.irfftn(np.fft.rfftn(rng.normal(size=(grid,) * 3)) * amp, s=(grid,) * 3,
                          axes=(0, 1, 2))
    return field / field.std()


def gaussian_velocity_field(x, slope, seed, box_size=1.0, grid=128):
    """One velocity component at positions x (N, 3) in a periodic cube [0, box_size)^3: a
    Gaussian random field with power spectrum P(k) ~ k^-(3 + 2 slope), so that the dispersion
    within spheres of radius r grows as r^slope (0 < slope < 1) between a few grid cells and a
    fraction of the box: the test field of the measurement (`dispersion_curve`), whose answer
    `gaussian_field_dispersion` gives. Trilinear interpolation from the grid; unit variance."""
    field = _gaussian_field_grid(slope, seed, grid)
    u = np.mod(np.asarray(x, dtype=float) / box_size, 1.0) * grid
    i0 = np.floor(u).astype(np.int64)
    f = u - i0
    out = np.zeros(u.shape[0])
    for corner in range(8):
        o = np.array([(corner >> a) & 1 for a in range(3)])
        w = np.prod(np.where(o, f, 1.0 - f), axis=1)
        idx = (i0 + o) % grid
        out += w * field[idx[:, 0], idx[:, 1], idx[:, 2]]
    return out


def gaussian_field_dispersion(radii, slope, seed, box_size=1.0, grid=128):
    """The dispersion within spheres of the given radii, averaged over all centres, of the
    `gaussian_velocity_field` of the same (slope, seed, grid): from its own Fourier amplitudes,
    sigma^2(r) = sum_k |a_k|^2 T_k^2 (1 - W(k r)^2), W(x) = 3 (sin x - x cos x) / x^3 the
    sphere's window and T_k = prod_axes sinc^2(k_a / grid) the trilinear interpolation's.
    Power that the interpolation aliases to k beyond the grid (below 1% of the variance at
    grid >= 64) is left out."""
    amp2 = np.abs(np.fft.rfftn(_gaussian_field_grid(slope, seed, grid))) ** 2 / grid ** 6
    amp2[..., 1:(grid + 1) // 2] *= 2.0  # rfft: the kz > 0 modes stand for kz < 0 too
    kx, ky, kz = _rfft_wavenumbers(grid)
    transfer = (np.sinc(kx / grid) * np.sinc(ky / grid) * np.sinc(kz / grid)) ** 4
    power = (amp2 * transfer).ravel()
    kmag = (2.0 * math.pi / box_size * np.sqrt(kx ** 2 + ky ** 2 + kz ** 2)).ravel()
    out = np.empty(len(radii))
    for i, r in enumerate(np.asarray(radii, dtype=float)):
        xr = np.maximum(kmag * r, 1e-12)
        window = np.where(xr > 1e-3, 3.0 * (np.sin(xr) - xr * np.cos(xr)) / xr ** 3,
                          1.0 - xr ** 2 / 10.0)
        out[i] = math.sqrt(float(np.sum(power * (1.0 - window ** 2))))
    return out


# --- analytic clump collisions (Section 3.3) --------------------------------------------------

@njit(cache=True, inline="always")
def _columns(y, z, b, r2):
    """Columns of sphere 1 (radius 1, centre y = -b/2) and sphere 2 (r2, y = +b/2)."""
    d1 = (y + 0.5 * b) ** 2 + z * z
    d2 = (y - 0.5 * b) ** 2 + z * z
    s1 = math.sqrt(1.0 - d1) if d1 < 1.0 else 0.0
    s2 = math.sqrt(r2 * r2 - d2) if d2 < r2 * r2 else 0.0
    return s1, s2


def column_densities(y, z, b, r2=1.0):
    """Sigma_1, Sigma_2 and the post-shock velocity (eq 3.3, v0 = 1; NaN where no gas) at the
    points (y, z) of the shock plane."""
    y, z = np.broadcast_arrays(np.asarray(y, dtype=float), np.asarray(z, dtype=float))
    s1 = np.sqrt(np.maximum(1.0 - ((y + 0.5 * b) ** 2 + z ** 2), 0.0))
    s2 = np.sqrt(np.maximum(r2 ** 2 - ((y - 0.5 * b) ** 2 + z ** 2), 0.0))
    with np.errstate(invalid="ignore"):
        v = (s1 - s2) / (s1 + s2)
    return s1, s2, v


def overlap_centre(b, r2=1.0):
    """y of the point of maximum overlap: where min(Sigma_1, Sigma_2) peaks on the line of
    centres (z = 0). It is concave there, so a golden-section search finds it."""
    lo = max(-1.0 - 0.5 * b, 0.5 * b - r2)
    hi = min(1.0 - 0.5 * b, 0.5 * b + r2)
    if not hi > lo:
        raise ValueError(f"b={b}, r2={r2}: the clumps do not overlap")
    g = (math.sqrt(5.0) - 1.0) / 2.0

    def f(y):
        s1, s2, _ = column_densities(y, 0.0, b, r2)
        return float(min(s1, s2))

    a, c = lo, hi
    for _ in range(100):
        y1 = c - g * (c - a)
        y2 = a + g * (c - a)
        if f(y1) < f(y2):
            a = y1
        else:
            c = y2
    return 0.5 * (a + c)


@njit(cache=True, parallel=True)
def _disk_moments(radii, yc, b, r2, nodes, weights, n_phi):
    """Mass, mass*v and mass*v^2 within disks of the (increasing) radii centred on (yc, 0):
    Gauss-Legendre in radius over each annulus, the trapezoid rule (exact for periodic
    functions up to the kinks at the clump edges) in angle."""
    nr = radii.shape[0]
    ann = np.zeros((nr, 3))
    for k in prange(nr):
        r_in = radii[k - 1] if k > 0 else 0.0
        r_out = radii[k]
        half = 0.5 * (r_out - r_in)
        mid = 0.5 * (r_out + r_in)
        m0 = 0.0
        m1 = 0.0
        m2 = 0.0
        for i in range(nodes.shape[0]):
            s = mid + half * nodes[i]
            ws = weights[i] * half * s * (2.0 * math.pi / n_phi)
            for j in range(n_phi):
                phi = 2.0 * math.pi * (j + 0.5) / n_phi
                y = yc + s * math.cos(phi)
                z = s * math.sin(phi)
                s1, s2 = _columns(y, z, b, r2)
                if s1 > 0.0 and s2 > 0.0:  # only gas that meets the other clump is shocked
                    tot = s1 + s2
                    v = (s1 - s2) / tot
                    m0 += ws * tot
                    m1 += ws * tot * v
                    m2 += ws * tot * v * v
        ann[k, 0] = m0
        ann[k, 1] = m1
        ann[k, 2] = m2
    return ann


def two_clump_dispersion(b, r2=1.0, radii=np.logspace(-2, 0.5, 26), n_radial=48, n_phi=720):
    """Mass-weighted 1D velocity dispersion of two colliding clumps (Section 3.3.1; v0 = 1,
    r1 = 1, equal densities) within disks of the given radii centred on the point of maximum
    overlap (`overlap_centre`). b is the impact parameter, r2 the second clump's radius.
    Only the shocked gas (where both clumps have a column) counts. Returns an array like
    `radii` (v0 units); b = 0 with r2 = 1 gives exactly zero.
    """
    b = float(b)
    r2 = float(r2)
    if not (math.isfinite(b) and b >= 0.0):
        raise ValueError(f"b={b!r}: the impact parameter must be >= 0")
    if not (math.isfinite(r2) and r2 > 0.0):
        raise ValueError(f"r2={r2!r}: must be > 0")
    radii = np.asarray(radii, dtype=float)
    if radii.ndim != 1 or np.any(radii <= 0) or np.any(~np.isfinite(radii)):
        raise ValueError("radii must be a 1D array of positive numbers")
    order = np.argsort(radii)
    yc = overlap_centre(b, r2)
    nodes, weights = np.polynomial.legendre.leggauss(n_radial)
    ann = _disk_moments(radii[order], yc, b, r2, nodes, weights, int(n_phi))
    cum = np.cumsum(ann, axis=0)
    with np.errstate(invalid="ignore"):
        mean = cum[:, 1] / cum[:, 0]
        var = np.maximum(cum[:, 2] / cum[:, 0] - mean ** 2, 0.0)
    out = np.empty_like(radii)
    out[order] = np.sqrt(var)
    return out


def two_clump_monte_carlo(b, r2, radius, n_points, seed):
    """Brute-force check of `two_clump_dispersion`: points drawn uniformly in the volume of both
    spheres (equal density, so equal point masses), each moving with the shock velocity of its
    column (eq 3.3); the unweighted dispersion of the shocked ones (columns of both clumps) within
    `radius` of the overlap centre."""
    rng = np.random.default_rng(seed)
    n1 = int(round(n_points / (1.0 + r2 ** 3)))
    pts = []
    for n, r, yc in ((n1, 1.0, -0.5 * b), (n_points - n1, r2, 0.5 * b)):
        u = rng.normal(size=(n, 3))
        u *= (r * rng.uniform(size=n) ** (1.0 / 3.0) / np.linalg.norm(u, axis=1))[:, None]
        u[:, 1] += yc
        pts.append(u)
    p = np.concatenate(pts)
    s1, s2, v = column_densities(p[:, 1], p[:, 2], b, r2)
    yc = overlap_centre(b, r2)
    inside = ((p[:, 1] - yc) ** 2 + p[:, 2] ** 2 < radius ** 2) & (s1 > 0) & (s2 > 0)
    return float(np.std(v[inside]))


def multiple_collision_dispersion(n_collisions, seed, b_pdf="uniform", r2_random=False,
                                  radii=np.logspace(-2, 0, 21)):
    """Mean dispersion over many two-clump collisions (Section 3.3.2, Fig 3.16): b drawn on
    (0, 1) from f(b) = 1 (`b_pdf="uniform"`) or f(b) = b (`"linear"`, b = sqrt(u)), r1 = 1 and
    r2 = 1 or (r2_random) uniform on (0, 1). Returns (radii, mean sigma, the b and r2 drawn)."""
    if b_pdf not in ("uniform", "linear"):
        raise ValueError(f"b_pdf={b_pdf!r}: choose uniform or linear")
    if not (isinstance(n_collisions, (int, np.integer)) and n_collisions >= 1):
        raise ValueError(f"n_collisions={n_collisions!r}: must be an integer >= 1")
    rng = np.random.default_rng(seed)
    u = rng.uniform(size=n_collisions)
    bs = u if b_pdf == "uniform" else np.sqrt(u)
    r2s = rng.uniform(size=n_collisions) if r2_random else np.ones(n_collisions)
    radii = np.asarray(radii, dtype=float)
    sig = np.array([two_clump_dispersion(b, r2, radii, n_radial=24, n_phi=360)
                    for b, r2 in zip(bs, r2s)])
    return radii, sig.mean(axis=0), bs, r2s
