"""Barnes-Hut tree gravity on the engine's kd-tree: monopole + quadrupole, softened pairs direct.

The particles are sorted into the balanced kd-tree of `galsph.sph.neighbours` (median splits,
heap order, each node a contiguous slice).  Every node carries its mass, centre of mass, traceless
quadrupole Q_ab = sum m (3 d_a d_b - d^2 delta_ab) about that centre, bounding box and largest
softening length.  Each particle walks the tree from the root and takes a node's multipole
expansion,

    phi = -G [M/d + Q_ab d_a d_b / (2 d^5)],
    a   = -G M d_vec/d^3 + G [Q d_vec / d^5 - 5/2 (d.Q.d) d_vec / d^7],

when both
- d > l/theta + delta (Barnes & Hut 1986 with the centre-of-mass offset delta of the node from
  its box centre added, as in Salmon & Warren 1994: a node whose mass sits at one corner of its
  box is not taken as if it were centred; l is the box's longest side), and
- the particle lies further than 2 max(eps_i, eps_max of the node) from the node's box, so no
  pair the expansion stands for is inside a softening kernel (those are then exactly Newtonian);
otherwise the node is opened, and a leaf's particles are summed directly with the softened pair
kernel (`softening`).  Each particle's sum is taken in a fixed order, so the result does not
depend on the thread count.  Against direct summation theta = 0.5 gives a median relative
error of 3-6e-4 and a 99th percentile of 1.5-2.2e-3 on uniform, clumped and disk-like sets
(benchmarks/2026-12-24-gravity/accuracy.csv, bounded in tests/gravity/test_gravity.py).
"""
import numpy as np
from numba import njit, prange

from .. import units
from ..errors import InputError
from ..sph.neighbours import build_order, node_ranges, refit, tree_depth
from .direct import checked_active, checked_inputs, pair_sum

# work items of the parallel walk: particles are dealt to threads in blocks of this size
WALK_BLOCK = 64


@njit(cache=True, error_model="numpy", parallel=True)
def _moments(x, m, depth, start, end, box_lo, box_hi, mass, com, quad, size, offset):
    """Mass, centre of mass, traceless quadrupole (xx, yy, zz, xy, xz, yz), longest box side and
    centre-of-mass offset from the box centre of every node, leaves first."""
    first_leaf = (1 << depth) - 1
    for c in prange(1 << depth):
        k = first_leaf + c
        mt = 0.0
        cx = 0.0
        cy = 0.0
        cz = 0.0
        for i in range(start[k], end[k]):
            mt += m[i]
            cx += m[i] * x[i, 0]
            cy += m[i] * x[i, 1]
            cz += m[i] * x[i, 2]
        if mt > 0.0:
            cx /= mt
            cy /= mt
            cz /= mt
        else:
            cx = 0.5 * (box_lo[k, 0] + box_hi[k, 0])
            cy = 0.5 * (box_lo[k, 1] + box_hi[k, 1])
            cz = 0.5 * (box_lo[k, 2] + box_hi[k, 2])
        mass[k] = mt
        com[k, 0] = cx
        com[k, 1] = cy
        com[k, 2] = cz
        for a in range(6):
            quad[k, a] = 0.0
        for i in range(start[k], end[k]):
            _add_point_quadrupole(quad[k], m[i], x[i, 0] - cx, x[i, 1] - cy, x[i, 2] - cz)
    for k in range(first_leaf - 1, -1, -1):
        l = 2 * k + 1
        r = l + 1
        mt = mass[l] + mass[r]
        mass[k] = mt
        for a in range(3):
            if mt > 0.0:
                com[k, a] = (mass[l] * com[l, a] + mass[r] * com[r, a]) / mt
            else:
                com[k, a] = 0.5 * (box_lo[k, a] + box_hi[k, a])
        for a in range(6):
            quad[k, a] = quad[l, a] + quad[r, a]
        for c in (l, r):
            _add_point_quadrupole(quad[k], mass[c], com[c, 0] - com[k, 0],
                                  com[c, 1] - com[k, 1], com[c, 2] - com[k, 2])
    for k in prange(first_leaf + (1 << depth)):
        s = 0.0
        o2 = 0.0
        for a in range(3):
            s = max(s, box_hi[k, a] - box_lo[k, a])
            d = com[k, a] - 0.5 * (box_lo[k, a] + box_hi[k, a])
            o2 += d * d
        size[k] = s
        offset[k] = o2 ** 0.5


@njit(cache=True, error_model="numpy", inline="always")
def _add_point_quadrupole(q, m, dx, dy, dz):
    """q += the traceless quadrupole of mass m at offset (dx, dy, dz)."""
    d2 = dx * dx + dy * dy + dz * dz
    q[0] += m * (3.0 * dx * dx - d2)
    q[1] += m * (3.0 * dy * dy - d2)
    q[2] += m * (3.0 * dz * dz - d2)
    q[3] += m * 3.0 * dx * dy
    q[4] += m * 3.0 * dx * dz
    q[5] += m * 3.0 * dy * dz


@njit(cache=True, error_model="numpy")
def _walk_point(xi, yi, zi, eps_i, skip, stack, x, m, eps, inv_theta, depth, start, end, box_lo,
                box_hi, epsmax, mass, com, quad, size, offset):
    """Pull per unit G at the point (xi, yi, zi) of softening eps_i, particle `skip` left out
    (-1: none): (a_x, a_y, a_z, phi, interactions: nodes plus pairs summed)."""
    first_leaf = (1 << depth) - 1
    ax = 0.0
    ay = 0.0
    az = 0.0
    p = 0.0
    count = 0
    top = 0
    stack[0] = 0
    while top >= 0:
        k = stack[top]
        top -= 1
        if mass[k] == 0.0:
            continue
        dx = xi - com[k, 0]
        dy = yi - com[k, 1]
        dz = zi - com[k, 2]
        d2 = dx * dx + dy * dy + dz * dz
        gx = max(max(box_lo[k, 0] - xi, xi - box_hi[k, 0]), 0.0)
        gy = max(max(box_lo[k, 1] - yi, yi - box_hi[k, 1]), 0.0)
        gz = max(max(box_lo[k, 2] - zi, zi - box_hi[k, 2]), 0.0)
        gap2 = gx * gx + gy * gy + gz * gz
        reach = 2.0 * max(eps_i, epsmax[k])
        crit = size[k] * inv_theta + offset[k]
        if gap2 > reach * reach and d2 > crit * crit:
            inv_d2 = 1.0 / d2
            inv_d = inv_d2 ** 0.5
            inv3 = inv_d * inv_d2
            inv5 = inv3 * inv_d2
            q = quad[k]
            qx = q[0] * dx + q[3] * dy + q[4] * dz
            qy = q[3] * dx + q[1] * dy + q[5] * dz
            qz = q[4] * dx + q[5] * dy + q[2] * dz
            dqd = dx * qx + dy * qy + dz * qz
            mono = mass[k] * inv3
            quad_r = 2.5 * dqd * inv5 * inv_d2
            ax += -mono * dx + qx * inv5 - quad_r * dx
            ay += -mono * dy + qy * inv5 - quad_r * dy
            az += -mono * dz + qz * inv5 - quad_r * dz
            p -= mass[k] * inv_d + 0.5 * dqd * inv5
            count += 1
        elif k >= first_leaf:
            lx, ly, lz, lp = pair_sum(x, m, eps, xi, yi, zi, eps_i, skip, start[k], end[k])
            ax += lx
            ay += ly
            az += lz
            p += lp
            count += end[k] - start[k]
        else:
            top += 1
            stack[top] = 2 * k + 2
            top += 1
            stack[top] = 2 * k + 1
    return ax, ay, az, p, count


@njit(cache=True, error_model="numpy", parallel=True)
def _walk(x, m, eps, active, theta, depth, start, end, box_lo, box_hi, epsmax, mass, com, quad,
          size, offset, g):
    """Acceleration, potential and interaction count (nodes + pairs) of every active particle."""
    n = x.shape[0]
    acc = np.zeros((n, 3))
    phi = np.zeros(n)
    work = np.zeros(n, dtype=np.int64)
    inv_theta = 1.0 / theta
    nblock = (n + WALK_BLOCK - 1) // WALK_BLOCK
    for b in prange(nblock):
        stack = np.empty(2 * depth + 4, dtype=np.int64)
        for i in range(b * WALK_BLOCK, min(n, (b + 1) * WALK_BLOCK)):
            if not active[i]:
                continue
            ax, ay, az, p, count = _walk_point(x[i, 0], x[i, 1], x[i, 2], eps[i], i, stack, x,
                                               m, eps, inv_theta, depth, start, end, box_lo,
                                               box_hi, epsmax, mass, com, quad, size, offset)
            acc[i, 0] = g * ax
            acc[i, 1] = g * ay
            acc[i, 2] = g * az
            phi[i] = g * p
            work[i] = count
    return acc, phi, work


@njit(cache=True, error_model="numpy")
def _walk_points(points, eps_points, x, m, eps, theta, depth, start, end, box_lo, box_hi,
                 epsmax, mass, com, quad, size, offset, g):
    """Acceleration and potential of the tree's particles at points outside it (sinks): serial,
    as there are few."""
    acc = np.zeros((points.shape[0], 3))
    phi = np.zeros(points.shape[0])
    stack = np.empty(2 * depth + 4, dtype=np.int64)
    for s in range(points.shape[0]):
        ax, ay, az, p, _ = _walk_point(points[s, 0], points[s, 1], points[s, 2], eps_points[s],
                                       -1, stack, x, m, eps, 1.0 / theta, depth, start, end,
                                       box_lo, box_hi, epsmax, mass, com, quad, size, offset)
        acc[s, 0] = g * ax
        acc[s, 1] = g * ay
        acc[s, 2] = g * az
        phi[s] = g * p
    return acc, phi


class GravityTree:
    """The gravity tree of one particle set; `gravity(theta)` evaluates it.

    pos (N, 3) in kpc, mass (N,) in Msun, soft (N,) or a scalar in kpc (the softening length of
    `softening`: Newtonian beyond 2 soft).  Build it once per step; `gravity` may then be asked
    for any subset of active particles; `at_points` gives its pull at other points.
    """

    def __init__(self, pos, mass, soft, leaf_size=16):
        x, m, eps, _ = checked_inputs(pos, mass, soft)
        n = x.shape[0]
        if n == 0:
            raise InputError("no particles")
        self.n = n
        self.depth = tree_depth(max(n, 1), leaf_size)
        self.start, self.end = node_ranges(n, self.depth)
        self.order = build_order(x, self.depth, self.start, self.end)
        self.x = np.ascontiguousarray(x[self.order])
        self.m = np.ascontiguousarray(m[self.order])
        self.eps = np.ascontiguousarray(eps[self.order])
        nnodes = self.start.shape[0]
        self.box_lo = np.empty((nnodes, 3))
        self.box_hi = np.empty((nnodes, 3))
        self.epsmax = np.zeros(nnodes)
        refit(self.x, self.eps, self.depth, self.start, self.end, self.box_lo, self.box_hi,
              self.epsmax, True)
        self.mass = np.empty(nnodes)
        self.com = np.empty((nnodes, 3))
        self.quad = np.empty((nnodes, 6))
        self.size = np.empty(nnodes)
        self.offset = np.empty(nnodes)
        _moments(self.x, self.m, self.depth, self.start, self.end, self.box_lo, self.box_hi,
                 self.mass, self.com, self.quad, self.size, self.offset)

    def gravity(self, theta=0.5, active=None, g=units.G):
        """(acceleration (N, 3) in (km/s)^2/kpc, potential (N,) in (km/s)^2, interactions (N,):
        nodes plus pairs summed), in the input order; zeros for particles not `active`.  `g`:
        the gravitational constant in the particles' units (default kpc, Msun, km/s)."""
        if not 0.0 < theta <= 1.5:
            raise InputError(f"theta must lie in (0, 1.5], not {theta}")
        act = checked_active(active, self.n)
        acc_s, phi_s, work_s = _walk(self.x, self.m, self.eps, np.ascontiguousarray(act[self.order]),
                                     float(theta), self.depth, self.start, self.end, self.box_lo,
                                     self.box_hi, self.epsmax, self.mass, self.com, self.quad,
                                     self.size, self.offset, float(g))
        acc = np.empty_like(acc_s)
        acc[self.order] = acc_s
        phi = np.empty_like(phi_s)
        phi[self.order] = phi_s
        work = np.empty_like(work_s)
        work[self.order] = work_s
        return acc, phi, work

    def at_points(self, points, soft, theta=0.5, g=units.G):
        """Acceleration ((S, 3)) and potential ((S,)) the tree's particles exert at points that
        are not among them (`points` (S, 3), each softened by `soft` (S,), pairs by the mean
        kernel as between particles)."""
        pts = np.ascontiguousarray(points, dtype=np.float64).reshape(-1, 3)
        eps = np.ascontiguousarray(np.broadcast_to(np.asarray(soft, dtype=np.float64),
                                                   (pts.shape[0],)))
        return _walk_points(pts, eps, self.x, self.m, self.eps, float(theta), self.depth,
                            self.start, self.end, self.box_lo, self.box_hi, self.epsmax,
                            self.mass, self.com, self.quad, self.size, self.offset, float(g))


def tree_gravity(pos, mass, soft, theta=0.5, active=None, leaf_size=16):
    """Tree acceleration ((N, 3), (km/s)^2/kpc), potential ((N,), (km/s)^2) and interaction count
    of every particle (`GravityTree`)."""
    return GravityTree(pos, mass, soft, leaf_size).gravity(theta, active)


def tree_acceleration(pos, mass, soft, theta=0.5):
    """Softened gravitational acceleration by the Barnes-Hut tree, (N, 3) in (km/s)^2/kpc."""
    return tree_gravity(pos, mass, soft, theta)[0]
