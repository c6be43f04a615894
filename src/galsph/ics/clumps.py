"""Uniform and clumpy initial distributions of thesis Sections 3.2.1-3.2.2.

uniform      a cubic lattice filling the box, density 1;
clumps       uniform-density spheres of one radius (0.1 or 0.2), density 1, no two overlapping,
             each cut from a cubic lattice of the same spacing;
nested       spheres of diameters 0.4, 0.1 and 0.04, smaller ones inside larger ones, each level
             denser than its parent (Section 3.2.2: "clumps of different size-scales and
             densities"; the smaller clumps "contain most of the mass", Section 3.2.4).

All particles have one mass. The thesis does not say how many clumps it used; Table 3.1 gives
only their filling factor F on a 32^3 grid (Section 3.2), so the number of clumps is the one
that gives that F at the thesis's 2e5 particles (`clump_count_for_filling`): for clumps the
thesis's F is an input, not a result. For the nested clumps the thesis gives neither the number
per level nor the densities; `NESTED_DEFAULTS` is our choice (4 medium clumps in each large one,
2 small in each medium one, the most that random placement fits easily; a quarter of the mass
between the medium clumps, a quarter between the small ones, half in the small ones), and the
number of large clumps again follows from F.

Clump centres are drawn from numpy.random.default_rng(seed); a clump lies wholly inside the box
along open axes and may wrap across periodic ones (`periodic` flags per axis).
"""
import math

import numpy as np

from ..analysis.filling import filling_factor

NESTED_DEFAULTS = {"radii": (0.2, 0.05, 0.02), "children": (4, 2),
                   "mass_fractions": (0.25, 0.25, 0.5)}
THESIS_PARTICLES = 200_000  # Table 3.1
MAX_TRIES = 20000  # rejection-sampling attempts per clump centre


def lattice_in_box(lo, hi, n_target, periodic=(False, True, True)):
    """Cubic lattice of about n_target points filling the box [lo, hi).

    The spacing is chosen so that every periodic side holds a whole number of spacings (the
    images then continue the lattice); returns (positions (N, 3), spacing).
    """
    lo = np.asarray(lo, dtype=float)
    hi = np.asarray(hi, dtype=float)
    size = hi - lo
    d = (np.prod(size) / n_target) ** (1.0 / 3.0)
    ref = next((a for a in range(3) if periodic[a]), None)
    if ref is not None:
        d = size[ref] / max(1, round(size[ref] / d))
    counts = [max(1, round(size[a] / d)) for a in range(3)]
    for a in range(3):
        if periodic[a] and abs(counts[a] * d - size[a]) > 1e-9 * size[a]:
            raise ValueError(f"periodic side {size[a]} on axis {'xyz'[a]} is not a whole "
                             f"number of lattice spacings {d:.6g}; use sides in integer ratio")
    axes = [lo[a] + (np.arange(counts[a]) + 0.5) * (size[a] / counts[a] if not periodic[a]
                                                    else d) for a in range(3)]
    grid = np.meshgrid(*axes, indexing="ij")
    return np.stack([g.ravel() for g in grid], axis=1), d


def sphere_lattice(radius, spacing, rng):
    """Points of a cubic lattice of the given spacing (random offset) inside a sphere at 0."""
    m = int(math.ceil(radius / spacing)) + 1
    axis = (np.arange(-m, m + 1) + rng.uniform(-0.5, 0.5, size=(3, 1))) * spacing
    gx, gy, gz = np.meshgrid(axis[0], axis[1], axis[2], indexing="ij")
    pts = np.stack([gx.ravel(), gy.ravel(), gz.ravel()], axis=1)
    return pts[np.einsum("ij,ij->i", pts, pts) < radius * radius]


def _wrap(x, lo, hi, periodic):
    x = x.copy()
    for a in range(3):
        if periodic[a]:
            x[:, a] = lo[a] + np.mod(x[:, a] - lo[a], hi[a] - lo[a])
    return x


def _separation2(c, centres, lo, hi, periodic):
    d = centres - c
    for a in range(3):
        if periodic[a]:
            length = hi[a] - lo[a]
            d[:, a] -= length * np.rint(d[:, a] / length)
    return np.einsum("ij,ij->i", d, d)


def spheres_inside(n, radius, container_centre, container_radius, rng, restarts=100):
    """Centres of n non-overlapping spheres lying wholly inside a larger sphere (rejection
    sampling, starting afresh when a sphere finds no room in MAX_TRIES attempts); ValueError
    after `restarts` fresh starts."""
    reach = container_radius - radius
    for _ in range(restarts):
        centres = np.empty((0, 3))
        while centres.shape[0] < n:
            for _ in range(MAX_TRIES):
                u = rng.normal(size=3)
                c = container_centre + u / np.linalg.norm(u) * reach * rng.uniform() ** (1 / 3)
                if centres.shape[0] == 0 or (((centres - c) ** 2).sum(axis=1).min()
                                             >= (2.0 * radius) ** 2):
                    centres = np.vstack([centres, c])
                    break
            else:
                break
        if centres.shape[0] == n:
            return centres
    raise ValueError(f"could not place {n} clumps of radius {radius} inside a clump of radius "
                     f"{container_radius} without overlap")


def clump_count_for_filling(radius, filling, lo, hi, periodic, seed, n_particles, grid=32):
    """Smallest number of clumps (centres drawn by `seed`, as in `uniform_clumps`) whose
    particles, n_particles in all, fill a fraction `filling` of the grid^3 cells.

    The thesis measured F from its particles (2e5 of them, Table 3.1), so the count is found at
    that particle number and then kept at any other: the clumps are the distribution, the
    particles only sample it (fewer particles leave more edge cells empty).
    """
    if not 0.0 < filling < 1.0:
        raise ValueError(f"filling={filling!r}: must lie in (0, 1)")
    lo = np.asarray(lo, dtype=float)
    hi = np.asarray(hi, dtype=float)

    sequence = {"centres": np.empty((0, 3))}

    def f(n):
        if sequence["centres"].shape[0] < n:  # the sequence is a prefix-stable draw: extend it
            sequence["centres"] = _centre_sequence(2 * n, radius, lo, hi, periodic, seed)
        if sequence["centres"].shape[0] < n:
            raise ValueError(f"only {sequence['centres'].shape[0]} clumps fit")
        x = _clump_particles(sequence["centres"][:n], radius, n_particles, lo, hi, periodic,
                             seed)[0]
        return filling_factor(x, lo, hi, grid)

    return _bisect_count(f, filling, f"clumps of radius {radius}")


def _bisect_count(f, filling, what):
    """Smallest n with f(n) >= filling, f a filling factor growing with n that raises
    ValueError when n clumps do not fit."""
    def reaches(n):
        try:
            return f(n) >= filling
        except ValueError:
            return None  # does not fit

    low, high = 0, 1
    while (ok := reaches(high)) is False:
        low, high = high, 2 * high
    while high - low > 1:
        mid = (low + high) // 2
        ok_mid = reaches(mid)
        if ok_mid is False:
            low = mid
        else:
            high, ok = mid, ok_mid
    if not ok:
        raise ValueError(f"{what} cannot reach filling factor {filling}: at most {low} fit, "
                         f"filling {f(low) if low else 0.0:.3f}")
    return high


def _centre_sequence(n_max, radius, lo, hi, periodic, seed):
    """Up to n_max centres of non-overlapping spheres in the box (wholly inside along open axes,
    wrapping across periodic ones), by rejection sampling from default_rng(seed); stops at the
    first sphere that finds no room in MAX_TRIES attempts."""
    rng = np.random.default_rng(seed)
    lo = np.asarray(lo, dtype=float)
    hi = np.asarray(hi, dtype=float)
    centres = []
    sep2 = (2.0 * radius) ** 2
    low = np.where(periodic, lo, lo + radius)
    high = np.where(periodic, hi, hi - radius)
    arr = np.empty((0, 3))
    for _ in range(n_max):
        for _ in range(MAX_TRIES):
            c = rng.uniform(low, high)
            if not centres or _separation2(c, arr, lo, hi, periodic).min() >= sep2:
                centres.append(c)
                arr = np.asarray(centres)
                break
        else:
            break
    return arr


def uniform_clumps(radius, n_particles, lo, hi, periodic, seed, filling=None, n_clumps=None,
                   calibration_particles=THESIS_PARTICLES):
    """Non-overlapping uniform spheres of density 1 holding about n_particles in all.

    Give either `filling` (the 32^3 filling factor, Table 3.1's F; the number of clumps follows
    from `clump_count_for_filling` at `calibration_particles`) or `n_clumps`. Returns
    (positions, particle mass, centres).
    """
    if (filling is None) == (n_clumps is None):
        raise ValueError("give exactly one of filling and n_clumps")
    if n_clumps is None:
        n_clumps = clump_count_for_filling(radius, filling, lo, hi, periodic, seed,
                                           calibration_particles)
    centres = _centre_sequence(n_clumps, radius, lo, hi, periodic, seed)
    if centres.shape[0] < n_clumps:
        raise ValueError(f"could not place {n_clumps} clumps of radius {radius} without overlap")
    x, mass = _clump_particles(centres, radius, n_particles, lo, hi, periodic, seed)
    return x, mass, centres


def _clump_particles(centres, radius, n_particles, lo, hi, periodic, seed):
    """Lattice particles (randomly offset per clump) filling spheres at `centres` to density 1:
    (positions, particle mass)."""
    rng = np.random.default_rng([seed, 1])
    volume = centres.shape[0] * 4.0 / 3.0 * math.pi * radius ** 3
    spacing = (volume / n_particles) ** (1.0 / 3.0)
    pts = [c + sphere_lattice(radius, spacing, rng) for c in centres]
    x = _wrap(np.concatenate(pts), np.asarray(lo, float), np.asarray(hi, float), periodic)
    return x, spacing ** 3


def nested_clumps(n_particles, lo, hi, periodic, seed, filling=None, n_large=None,
                  radii=NESTED_DEFAULTS["radii"], children=NESTED_DEFAULTS["children"],
                  mass_fractions=NESTED_DEFAULTS["mass_fractions"],
                  calibration_particles=THESIS_PARTICLES):
    """Clumps inside clumps (Section 3.2.2): `radii` (large, medium, small), `children` medium
    clumps per large and small per medium, and the fractions of the mass in the large clumps
    outside the medium ones, in the medium ones outside the small ones, and in the small ones.

    Each part is uniformly filled by a jittered cubic lattice (uniform random offsets of up to
    half a spacing break the alignment between levels), all particles of one mass. The number of
    large clumps follows from `filling` (their spheres touch that fraction of the 32^3 cells;
    the smaller clumps lie inside them) unless `n_large` is given. Returns (positions, mass,
    level per particle: 0 large, 1 medium, 2 small, number of large clumps).
    """
    if len(radii) != 3 or len(children) != 2 or len(mass_fractions) != 3:
        raise ValueError("nested clumps need three radii, two child counts, three fractions")
    if not (radii[0] > radii[1] > radii[2] > 0):
        raise ValueError(f"radii={radii!r}: must decrease")
    if abs(sum(mass_fractions) - 1.0) > 1e-9 or min(mass_fractions) < 0:
        raise ValueError(f"mass_fractions={mass_fractions!r}: must be >= 0 and sum to 1")
    if (filling is None) == (n_large is None):
        raise ValueError("give exactly one of filling and n_large")
    r0, r1, r2 = radii
    lo = np.asarray(lo, dtype=float)
    hi = np.asarray(hi, dtype=float)
    if n_large is None:
        n_large = _nested_count_for_filling(filling, lo, hi, periodic, seed, radii, children,
                                            mass_fractions, calibration_particles)
    large = _centre_sequence(n_large, r0, lo, hi, periodic, seed)
    if large.shape[0] < n_large:
        raise ValueError(f"could not place {n_large} clumps of radius {r0} without overlap")
    rng = np.random.default_rng([seed, 1])
    n1, n2 = children
    medium = np.concatenate([spheres_inside(n1, r1, c, r0, rng)
                             for c in large])
    small = np.concatenate([spheres_inside(n2, r2, c, r1, rng)
                            for c in medium])
    vol = 4.0 / 3.0 * math.pi * np.array(radii) ** 3
    shell_volume = [n_large * vol[0] - medium.shape[0] * vol[1],
                    medium.shape[0] * vol[1] - small.shape[0] * vol[2],
                    small.shape[0] * vol[2]]
    parts, levels = [], []
    levels_of = ((large, r0, medium, r1, n1), (medium, r1, small, r2, n2), (small, r2, None, 0, 0))
    for level, (centres, r, inner, r_inner, per) in enumerate(levels_of):
        n_level = n_particles * mass_fractions[level]
        spacing = (shell_volume[level] / n_level) ** (1.0 / 3.0)
        for k, c in enumerate(centres):
            pts = c + sphere_lattice(r, spacing, rng)
            pts += rng.uniform(-0.5, 0.5, size=pts.shape) * spacing
            if inner is not None:  # the children of clump k are inner[k * per:(k + 1) * per]
                kids = inner[k * per:(k + 1) * per]
                d2 = ((pts[:, None, :] - kids[None, :, :]) ** 2).sum(axis=2)
                pts = pts[(d2 >= r_inner ** 2).all(axis=1)]
            parts.append(pts)
            levels.append(np.full(pts.shape[0], level, dtype=np.int8))
    x = _wrap(np.concatenate(parts), lo, hi, periodic)
    return x, 1.0 / n_particles, np.concatenate(levels), int(n_large)


def _nested_count_for_filling(filling, lo, hi, periodic, seed, radii, children, mass_fractions,
                              n_particles, grid=32):
    """`clump_count_for_filling` for the nested clumps (bisection on the large-clump count)."""
    if not 0.0 < filling < 1.0:
        raise ValueError(f"filling={filling!r}: must lie in (0, 1)")

    def f(n):
        x = nested_clumps(n_particles, lo, hi, periodic, seed, n_large=n, radii=radii,
                          children=children, mass_fractions=mass_fractions)[0]
        return filling_factor(x, lo, hi, grid)

    return _bisect_count(f, filling, "nested clumps")
