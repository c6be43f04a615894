"""The semi-analytic mass-loading estimate of thesis Section 3.2.6 (Fig 3.11).

"The initial distribution of particles is set up and a grid is positioned across the plane in
which the shock will occur, at the centre of the distribution. For each grid cell, the mass of
particles located within a distance l either side of the grid is calculated. By applying the
conservation of momentum, the expected velocity of the gas entering each grid cell can be
determined, assuming that all the gas within the width l of the centre is compressed into the
shock ... The velocity dispersion was then calculated as described in Section 3.2.4."

Here: the plane x = x_c (the middle of the distribution's box), cells of side `cell` over its yz
extent; M1 the mass in x_c - l < x < x_c (moving at +v0) and M2 in x_c < x < x_c + l (moving at
-v0) above each cell; the cell's gas moves at v = (M1 - M2) v0 / (M1 + M2) (momentum
conservation, as eq 3.3) and has mass M1 + M2. The dispersion against size is then
`dispersion_curve` on the cells (as points in the plane, so the regions are disks), centred on
the most massive cells; every cell holding gas counts (there is no pre-shock gas to exclude).
The thesis does not give the cell size; `cell` is ours.
"""
import numpy as np

from ..sph.boundaries import Box
from .dispersion import dispersion_curve


def mass_loading_cells(x, mass, x_c, half_width, lo_yz, hi_yz, cell, v0=1.0):
    """Cell centres (K, 3) in the plane x = x_c, the mass M1 + M2 of each and its velocity
    (M1 - M2) v0 / (M1 + M2); only cells holding gas are returned."""
    x = np.asarray(x, dtype=float)
    mass = np.broadcast_to(np.asarray(mass, dtype=float), (x.shape[0],))
    lo_yz = np.asarray(lo_yz, dtype=float)
    hi_yz = np.asarray(hi_yz, dtype=float)
    ncell = np.maximum(np.round((hi_yz - lo_yz) / cell).astype(int), 1)
    left = (x[:, 0] > x_c - half_width) & (x[:, 0] < x_c)
    right = (x[:, 0] >= x_c) & (x[:, 0] < x_c + half_width)
    edges = [np.linspace(lo_yz[a], hi_yz[a], ncell[a] + 1) for a in range(2)]
    m1, _, _ = np.histogram2d(x[left, 1], x[left, 2], bins=edges, weights=mass[left])
    m2, _, _ = np.histogram2d(x[right, 1], x[right, 2], bins=edges, weights=mass[right])
    tot = m1 + m2
    has = tot > 0
    cy = 0.5 * (edges[0][1:] + edges[0][:-1])
    cz = 0.5 * (edges[1][1:] + edges[1][:-1])
    gy, gz = np.meshgrid(cy, cz, indexing="ij")
    centres = np.stack([np.full(has.sum(), x_c), gy[has], gz[has]], axis=1)
    return centres, tot[has], (m1[has] - m2[has]) / tot[has] * v0


def mass_loading_curve(x, mass, box_lo, box_hi, half_width, cell, sizes, periodic_yz=True,
                       v0=1.0, max_regions=50, min_particles=10):
    """sigma(r) of the mass-loading velocities (see module doc) of the distribution x in the box
    [box_lo, box_hi]; the shock plane is the box's middle in x. Returns `dispersion_curve`'s
    dict (component axis of length 1)."""
    box_lo = np.asarray(box_lo, dtype=float)
    box_hi = np.asarray(box_hi, dtype=float)
    x_c = 0.5 * (box_lo[0] + box_hi[0])
    centres, m, v = mass_loading_cells(x, mass, x_c, half_width, box_lo[1:], box_hi[1:], cell,
                                       v0)
    kinds = ("open",) + (("periodic",) * 2 if periodic_yz else ("open",) * 2)
    box = Box(kinds, tuple(box_lo), tuple(box_hi))
    # the cell mass plays the density's role in choosing centres (most massive first)
    return dispersion_curve(centres, v, m, m, -np.inf, sizes, box=box, max_regions=max_regions,
                            min_particles=min_particles)
