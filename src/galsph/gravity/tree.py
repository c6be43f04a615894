"""Barnes-Hut tree gravity on the engine's kd-tree: monopole + quadrupole, softened pairs direct.

The particles are sorted into the balanced kd-tree of `galsph.sph.neighbours` (median splits,
heap order, each node a contiguous slice, leaves of at most 8).  Every node carries its mass,
centre of mass, traceless quadrupole Q_ab = sum m (3 d_a d_b - d^2 delta_ab) about that centre,
bounding box and largest softening length.  The points asked for (the active particles, or
other points such as the gas in a live stellar disk) walk the tree in groups of at most 32
neighbours (a node of the particles' tree, or a leaf of the points' own kd-tree), once per
group (Barnes 1990).  The group takes a node's multipole expansion,

    phi = -G [M/d + Q_ab d_a d_b / (2 d^5)],
    a   = -G M d_vec/d^3 + G [Q d_vec / d^5 - 5/2 (d.Q.d) d_vec / d^7],

when both
- d > l/theta + delta for the point of the group's box nearest the node's centre of mass
  (Barnes & Hut 1986 with the centre-of-mass offset delta of the node from its box centre added,
  as in Salmon & Warren 1994: a node whose mass sits at one corner of its box is not taken as if
  it were centred; l is the box's longest side), so every point of the group meets it, and
- the group's box lies further than 2 max(eps of the group, eps_max of the node) from the
  node's box, so no pair the expansion stands for is inside a softening kernel (those are then
  exactly Newtonian);
otherwise the node is opened, and a leaf's particles are summed directly with the softened pair
kernel (`softening`).  The listed nodes and particles are copied into contiguous buffers and
each point sums them in list order, TERM_BLOCK terms at a time by loops without branches, so
the result does not depend on the thread count.  Against direct summation theta = 0.5 gives a
median relative error of 1.2-3.5e-4 and a 99th percentile of 1.1-1.6e-3 on uniform, clumped and
disk-like sets, about half the error of a walk per particle at the same theta, at 1.6-2.5 times
its speed (benchmarks/2026-12-25-group-walk; bounded in tests/gravity/test_gravity.py).
"""
import numpy as np
from numba import njit, prange

from .. import units
from ..errors import InputError
from ..sph.neighbours import active_bounds, build_order, node_ranges, refit, tree_depth
from .direct import checked_active, checked_inputs
from .softening import pair_kernel

# the walk is taken once per group of at most this many neighbouring points (a node of the
# particles' tree, or of the query points' own kd-tree)
GROUP_SIZE = 32
# the groups are dealt to threads in at most this many chunks, each with its own lists
WALK_CHUNKS = 256
# a point's terms are evaluated this many at a time by one vectorised loop, then summed in order
TERM_BLOCK = 64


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
def _group_lists(lo, hi, eps_g, inv_theta, depth, box_lo, box_hi, epsmax, mass, com, size,
                 offset, stack, nodes, leaves):
    """One walk of the tree for a group of points inside the box lo..hi, of largest softening
    eps_g: the nodes whose expansion every point of the box takes (written to `nodes`) and the
    leaves summed pair by pair (`leaves`); returns their counts."""
    first_leaf = (1 << depth) - 1
    n_nodes = 0
    n_leaves = 0
    top = 0
    stack[0] = 0
    while top >= 0:
        k = stack[top]
        top -= 1
        if mass[k] == 0.0:
            continue
        d2 = 0.0  # from the node's centre of mass to the nearest point of the group's box
        gap2 = 0.0  # between the group's box and the node's
        for a in range(3):
            d = max(max(lo[a] - com[k, a], com[k, a] - hi[a]), 0.0)
            d2 += d * d
            gap = max(max(box_lo[k, a] - hi[a], lo[a] - box_hi[k, a]), 0.0)
            gap2 += gap * gap
        reach = 2.0 * max(eps_g, epsmax[k])
        crit = size[k] * inv_theta + offset[k]
        if gap2 > reach * reach and d2 > crit * crit:
            nodes[n_nodes] = k
            n_nodes += 1
        elif k >= first_leaf:
            leaves[n_leaves] = k
            n_leaves += 1
        else:
            top += 1
            stack[top] = 2 * k + 2
            top += 1
            stack[top] = 2 * k + 1
    return n_nodes, n_leaves


@njit(cache=True, error_model="numpy")
def _gather_lists(nodes, n_nodes, leaves, n_leaves, x, m, eps, start, end, mass, com, quad,
                  node_buf, pair_buf, s, e, own_slot):
    """Copy the listed nodes' mass, centre of mass and quadrupole into the rows of `node_buf`
    (mass, x, y, z, Q_xx, Q_yy, Q_zz, Q_xy, Q_xz, Q_yz) and the listed leaves' particles into
    `pair_buf` (x, y, z, mass, softening, 1/softening), so that every point of the group sums
    contiguous arrays; own_slot[i - s] is where tree particle s <= i < e went.  Returns the
    number of particles copied."""
    for j in range(n_nodes):
        k = nodes[j]
        node_buf[0, j] = mass[k]
        for a in range(3):
            node_buf[1 + a, j] = com[k, a]
        for a in range(6):
            node_buf[4 + a, j] = quad[k, a]
    n_pairs = 0
    for j in range(n_leaves):
        k = leaves[j]
        for i in range(start[k], end[k]):
            for a in range(3):
                pair_buf[a, n_pairs] = x[i, a]
            pair_buf[3, n_pairs] = m[i]
            pair_buf[4, n_pairs] = eps[i]
            pair_buf[5, n_pairs] = 1.0 / eps[i]
            if s <= i < e:
                own_slot[i - s] = n_pairs
            n_pairs += 1
    return n_pairs


@njit(cache=True, error_model="numpy")
def _node_block(xi, yi, zi, node_buf, j0, nq, terms):
    """The expansions of gathered nodes j0..j0+nq-1 at (xi, yi, zi), per unit G, into the rows
    of `terms` (a_x, a_y, a_z, phi): one loop without branches, which vectorises."""
    for q in range(nq):
        j = j0 + q
        dx = xi - node_buf[1, j]
        dy = yi - node_buf[2, j]
        dz = zi - node_buf[3, j]
        inv_d2 = 1.0 / (dx * dx + dy * dy + dz * dz)
        inv_d = inv_d2 ** 0.5
        inv3 = inv_d * inv_d2
        inv5 = inv3 * inv_d2
        qx = node_buf[4, j] * dx + node_buf[7, j] * dy + node_buf[8, j] * dz
        qy = node_buf[7, j] * dx + node_buf[5, j] * dy + node_buf[9, j] * dz
        qz = node_buf[8, j] * dx + node_buf[9, j] * dy + node_buf[6, j] * dz
        dqd = dx * qx + dy * qy + dz * qz
        mono = node_buf[0, j] * inv3
        quad_r = 2.5 * dqd * inv5 * inv_d2
        terms[0, q] = -mono * dx + qx * inv5 - quad_r * dx
        terms[1, q] = -mono * dy + qy * inv5 - quad_r * dy
        terms[2, q] = -mono * dz + qz * inv5 - quad_r * dz
        terms[3, q] = -(node_buf[0, j] * inv_d + 0.5 * dqd * inv5)


@njit(cache=True, error_model="numpy")
def _pair_block(xi, yi, zi, eps_i, inv_eps_i, pair_buf, j0, nq, terms):
    """The softened pulls of gathered particles j0..j0+nq-1 at (xi, yi, zi) of softening
    eps_i, per unit G, into the rows of `terms`: one loop without branches, which vectorises."""
    for q in range(nq):
        j = j0 + q
        dx = xi - pair_buf[0, j]
        dy = yi - pair_buf[1, j]
        dz = zi - pair_buf[2, j]
        r = (dx * dx + dy * dy + dz * dz) ** 0.5
        f, pp = pair_kernel(r, 1.0 / r, eps_i, inv_eps_i, pair_buf[4, j], pair_buf[5, j])
        mj = pair_buf[3, j]
        terms[0, q] = -mj * f * dx
        terms[1, q] = -mj * f * dy
        terms[2, q] = -mj * f * dz
        terms[3, q] = mj * pp


@njit(cache=True, error_model="numpy", inline="always")
def _sum_lists(xi, yi, zi, eps_i, node_buf, n_nodes, pair_buf, n_pairs, terms):
    """Pull per unit G at (xi, yi, zi) of the gathered nodes' expansions and particles, summed in
    list order: (a_x, a_y, a_z, phi)."""
    ax = 0.0
    ay = 0.0
    az = 0.0
    p = 0.0
    for j0 in range(0, n_nodes, TERM_BLOCK):
        nq = min(TERM_BLOCK, n_nodes - j0)
        _node_block(xi, yi, zi, node_buf, j0, nq, terms)
        for q in range(nq):
            ax += terms[0, q]
            ay += terms[1, q]
            az += terms[2, q]
            p += terms[3, q]
    inv_eps_i = 1.0 / eps_i
    for j0 in range(0, n_pairs, TERM_BLOCK):
        nq = min(TERM_BLOCK, n_pairs - j0)
        _pair_block(xi, yi, zi, eps_i, inv_eps_i, pair_buf, j0, nq, terms)
        for q in range(nq):
            ax += terms[0, q]
            ay += terms[1, q]
            az += terms[2, q]
            p += terms[3, q]
    return ax, ay, az, p


@njit(cache=True, error_model="numpy", parallel=True)
def _walk_groups(qx, qeps, qactive, own, gstart, gend, theta, x, m, eps, depth, start, end,
                 box_lo, box_hi, epsmax, mass, com, quad, size, offset, g):
    """Acceleration, potential and interaction count (nodes + pairs) of every active query
    point; the points come in groups of neighbours (gstart..gend, contiguous), each group walks
    the tree once.  `own`: the points are the tree's particles in its order, so point i leaves
    out particle i."""
    n = qx.shape[0]
    acc = np.zeros((n, 3))
    phi = np.zeros(n)
    work = np.zeros(n, dtype=np.int64)
    inv_theta = 1.0 / theta
    n_groups = gstart.shape[0]
    n_chunks = min(n_groups, WALK_CHUNKS)
    largest = 0
    for grp in range(n_groups):
        largest = max(largest, gend[grp] - gstart[grp])
    for c in prange(n_chunks):
        stack = np.empty(2 * depth + 4, dtype=np.int64)
        nodes = np.empty(start.shape[0], dtype=np.int64)
        leaves = np.empty(1 << depth, dtype=np.int64)
        node_buf = np.empty((10, start.shape[0]))
        pair_buf = np.empty((6, x.shape[0]))
        terms = np.empty((4, TERM_BLOCK))
        own_slot = np.empty(largest, dtype=np.int64)
        lo = np.empty(3)
        hi = np.empty(3)
        for grp in range(c * n_groups // n_chunks, (c + 1) * n_groups // n_chunks):
            s = gstart[grp]
            e = gend[grp]
            eps_g = active_bounds(s, e, qactive, qx, qeps, lo, hi)
            if eps_g == 0.0:
                continue  # no active point (softenings are > 0)
            n_nodes, n_leaves = _group_lists(lo, hi, eps_g, inv_theta, depth, box_lo, box_hi,
                                             epsmax, mass, com, size, offset, stack, nodes,
                                             leaves)
            own_slot[:e - s] = -1  # (a massless leaf is never listed)
            n_pairs = _gather_lists(nodes, n_nodes, leaves, n_leaves, x, m, eps, start, end,
                                    mass, com, quad, node_buf, pair_buf, s if own else 0,
                                    e if own else 0, own_slot)
            for i in range(s, e):
                if not qactive[i]:
                    continue
                slot = own_slot[i - s] if own else -1
                if slot >= 0:  # the point's own particle, at distance 0, pulls with no mass
                    m_own = pair_buf[3, slot]
                    pair_buf[3, slot] = 0.0
                ax, ay, az, p = _sum_lists(qx[i, 0], qx[i, 1], qx[i, 2], qeps[i], node_buf,
                                           n_nodes, pair_buf, n_pairs, terms)
                if slot >= 0:
                    pair_buf[3, slot] = m_own
                acc[i, 0] = g * ax
                acc[i, 1] = g * ay
                acc[i, 2] = g * az
                phi[i] = g * p
                work[i] = n_nodes + n_pairs
    return acc, phi, work


class GravityTree:
    """The gravity tree of one particle set; `gravity(theta)` evaluates it.

    pos (N, 3) in kpc, mass (N,) in Msun, soft (N,) or a scalar in kpc (the softening length of
    `softening`: Newtonian beyond 2 soft).  Build it once per step; `gravity` may then be asked
    for any subset of active particles; `at_points` gives its pull at other points.
    """

    def __init__(self, pos, mass, soft, leaf_size=8):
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
        level = tree_depth(self.n, GROUP_SIZE)
        first = (1 << level) - 1
        groups = slice(first, first + (1 << level))
        acc_s, phi_s, work_s = _walk_groups(self.x, self.eps, np.ascontiguousarray(act[self.order]),
                                            True, self.start[groups], self.end[groups],
                                            float(theta), *self._arrays(), float(g))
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
        if not np.all(np.isfinite(pts)):
            raise InputError("points must be finite")
        if not np.all(np.isfinite(eps) & (eps > 0.0)):
            raise InputError("soft must be finite and > 0")
        n = pts.shape[0]
        if n == 0:
            return np.zeros((0, 3)), np.zeros(0)
        level = tree_depth(n, GROUP_SIZE)  # the points' own kd-tree: its leaves are the groups
        gstart, gend = node_ranges(n, level)
        order = build_order(pts, level, gstart, gend)
        first = (1 << level) - 1
        groups = slice(first, first + (1 << level))
        acc_s, phi_s, _ = _walk_groups(np.ascontiguousarray(pts[order]),
                                       np.ascontiguousarray(eps[order]),
                                       np.ones(n, dtype=np.bool_), False, gstart[groups],
                                       gend[groups], float(theta), *self._arrays(), float(g))
        acc = np.empty_like(acc_s)
        acc[order] = acc_s
        phi = np.empty_like(phi_s)
        phi[order] = phi_s
        return acc, phi

    def _arrays(self):
        """The tree's particle and node arrays, as the walk takes them."""
        return (self.x, self.m, self.eps, self.depth, self.start, self.end, self.box_lo,
                self.box_hi, self.epsmax, self.mass, self.com, self.quad, self.size, self.offset)


def tree_gravity(pos, mass, soft, theta=0.5, active=None, leaf_size=8):
    """Tree acceleration ((N, 3), (km/s)^2/kpc), potential ((N,), (km/s)^2) and interaction count
    of every particle (`GravityTree`)."""
    return GravityTree(pos, mass, soft, leaf_size).gravity(theta, active)


def tree_acceleration(pos, mass, soft, theta=0.5):
    """Softened gravitational acceleration by the Barnes-Hut tree, (N, 3) in (km/s)^2/kpc."""
    return tree_gravity(pos, mass, soft, theta)[0]
