"""Neighbour search: a balanced kd-tree over spatially sorted particles.

The tree is a complete binary tree in heap order (children of node k are 2k+1 and 2k+2).  The
node ranges depend only on the particle number and the depth: the root holds [0, N) and each node
splits its range in half.  `build_order` finds the permutation that makes every node's particles
lie on one side of a median plane (split along the node's longest extent); the engine then
reorders all particle arrays by it, so each node is a contiguous slice of memory and particles that
are close in space are close in memory.  Between rebuilds only the bounding boxes and the largest
smoothing length of each node are refitted (O(N)).

Queries walk the tree once per leaf (a group of <= `leaf_size` particles) and return the candidate
leaves, each with the image (periodic copy or mirror, see `boundaries`) it is seen through.  A node
is opened when its box comes within `radius` of the query box or, for the symmetric search of the
force loop, within twice its own largest h.  The density and force passes then copy, once per
leaf, the particles of those candidate leaves that can reach the leaf's active particles into a
buffer, from which each active particle selects its neighbours (`fill_leaf`).  The cost is
O(N log N) for the build and O(log N + k) per leaf walk, whatever the spread of h.
"""
import numpy as np
from numba import njit, prange

from .boundaries import MAX_IMAGES, PERIODIC, images_near

# entries of a candidate list: (leaf node, image number)
SLICE_COLS = 2
# candidate leaves a leaf's walk can hold without walking twice (a uniform 3D box needs ~60)
LEAF_SLICES = 128


@njit(cache=True, error_model="numpy")
def tree_depth(n, leaf_size):
    """Smallest depth whose leaves hold at most `leaf_size` particles."""
    depth = 0
    while ((n + (1 << depth) - 1) >> depth) > leaf_size:
        depth += 1
    return depth


@njit(cache=True, error_model="numpy")
def node_ranges(n, depth):
    """First and one-past-last particle of every node, in heap order."""
    nnodes = (1 << (depth + 1)) - 1
    start = np.empty(nnodes, dtype=np.int64)
    end = np.empty(nnodes, dtype=np.int64)
    start[0] = 0
    end[0] = n
    for k in range((1 << depth) - 1):
        s = start[k]
        e = end[k]
        m = s + (e - s) // 2
        start[2 * k + 1] = s
        end[2 * k + 1] = m
        start[2 * k + 2] = m
        end[2 * k + 2] = e
    return start, end


@njit(cache=True, error_model="numpy")
def partial_sort(keys, idx, lo, hi, kth):
    """Partial sort of keys[lo..hi] (and idx alongside) so that keys[kth] is in sorted position
    (quickselect, median-of-three pivot)."""
    while hi > lo:
        mid = (lo + hi) // 2
        a = keys[lo]
        b = keys[mid]
        c = keys[hi]
        if a < b:
            pivot = b if b < c else (c if a < c else a)
        else:
            pivot = a if a < c else (c if b < c else b)
        i = lo
        j = hi
        while i <= j:
            while keys[i] < pivot:
                i += 1
            while keys[j] > pivot:
                j -= 1
            if i <= j:
                t = keys[i]
                keys[i] = keys[j]
                keys[j] = t
                ti = idx[i]
                idx[i] = idx[j]
                idx[j] = ti
                i += 1
                j -= 1
        if kth <= j:
            hi = j
        elif kth >= i:
            lo = i
        else:
            return


@njit(cache=True, error_model="numpy", parallel=True)
def build_order(x, depth, start, end):
    """Permutation that sorts particles into the kd-tree (median split on the longest axis)."""
    n = x.shape[0]
    perm = np.arange(n)
    keys = np.empty(n)
    for level in range(depth):
        first = (1 << level) - 1
        for c in prange(1 << level):
            k = first + c
            s = start[k]
            e = end[k]
            if e - s < 2:
                continue
            best = 0
            extent = -1.0
            for a in range(3):
                lo = np.inf
                hi = -np.inf
                for i in range(s, e):
                    v = x[perm[i], a]
                    lo = min(lo, v)
                    hi = max(hi, v)
                if hi - lo > extent:
                    extent = hi - lo
                    best = a
            for i in range(s, e):
                keys[i] = x[perm[i], best]
            partial_sort(keys, perm, s, e - 1, s + (e - s) // 2)
    return perm


@njit(cache=True, error_model="numpy", parallel=True)
def refit(x, h, depth, start, end, box_lo, box_hi, hmax, boxes):
    """Recompute node bounding boxes (if `boxes`) and largest h bottom-up, in place.

    The leaves are done in parallel; the internal nodes, one per ~leaf_size particles, in one
    serial sweep (a parallel region per level would cost more to start than it saves).
    """
    first_leaf = (1 << depth) - 1
    for c in prange(1 << depth):
        k = first_leaf + c
        hm = 0.0
        for i in range(start[k], end[k]):
            hm = max(hm, h[i])
        hmax[k] = hm
        if boxes:
            for a in range(3):
                lo = np.inf
                hi = -np.inf
                for i in range(start[k], end[k]):
                    lo = min(lo, x[i, a])
                    hi = max(hi, x[i, a])
                box_lo[k, a] = lo
                box_hi[k, a] = hi
    for k in range(first_leaf - 1, -1, -1):
        l = 2 * k + 1
        r = l + 1
        hmax[k] = max(hmax[l], hmax[r])
        if boxes:
            for a in range(3):
                box_lo[k, a] = min(box_lo[l, a], box_lo[r, a])
                box_hi[k, a] = max(box_hi[l, a], box_hi[r, a])


@njit(cache=True, error_model="numpy", inline="always")
def box_gap2(qlo, qhi, nlo, nhi):
    """Squared distance between two axis-aligned boxes (0 if they overlap)."""
    d2 = 0.0
    for a in range(3):
        g = max(nlo[a] - qhi[a], qlo[a] - nhi[a])
        if g > 0.0:
            d2 += g * g
    return d2


# ---------------------------------------------------------------- leaf candidate buffers
#
# The density and force passes work leaf by leaf.  The positions, h and velocities of the
# particles of a leaf's candidate leaves that can reach the leaf are copied once into a buffer
# (structure of arrays, images applied), in the order of the candidate leaves; each particle of
# the leaf then picks its neighbours from it with a vectorisable test and a branchless
# compaction, and sums over them in buffer order, so every sum is taken in a fixed order,
# whatever the thread count.

# buffer rows: position (images applied), h, velocity (image signs applied)
BUFFER_ROWS = 7
# parallel loops over leaves: CHUNKS tasks, each taking every CHUNKS-th block of BLOCK leaves,
# so that a clustered stretch of expensive leaves is shared by all threads
CHUNKS = 64
BLOCK = 4
# a buffer may hold particles up to this factor beyond the reach it promises (guards rounding)
REACH_MARGIN = 1.0 + 1e-9
# Indices in the hot loops are unsigned (np.uint64 counters, uint32/uint8 index arrays): numba
# wraps negative indices Python-style, which costs a compare and a select per access and keeps
# LLVM from vectorising the loop; an unsigned index needs neither.  (Mixing uint64 with int64 in
# arithmetic gives float64 in numba, so counts go back to int64 before they are used.)
U = np.uint64


@njit(cache=True, error_model="numpy")
def candidate_count(slices, s0, s1, start, end):
    """Particles held by candidate leaves s0..s1."""
    total = 0
    for r in range(s0, s1):
        total += end[slices[r, 0]] - start[slices[r, 0]]
    return total


@njit(cache=True, error_model="numpy")
def leaf_buffer(size):
    """Buffer for `size` candidates: buf[BUFFER_ROWS, size], particle index and image number of
    each, and per-particle scratch (r^2, a keep flag, the selected positions)."""
    return (np.empty((BUFFER_ROWS, size)), np.empty(size, dtype=np.uint32),
            np.empty(size, dtype=np.uint8), np.empty(size), np.empty(size, dtype=np.uint8),
            np.empty(size, dtype=np.uint32))


@njit(cache=True, error_model="numpy", inline="always")
def fill_leaf(c, leaves, slice_offsets, slices, depth, start, end, box_lo, box_hi, hmax, active,
              x, h, v, slack, symmetric, signs, offsets, bufs, qlo, qhi):
    """Buffer the candidates of entry c of the leaf list for its active particles, within
    2 slack h_active (max(h_active, h_j) if `symmetric`) of their box [qlo, qhi]
    (`fill_candidates`), growing the buffers `bufs` (a `leaf_buffer`) when the candidate leaves
    hold more particles than they fit.  The tree's boxes and largest h must be current.

    Returns the leaf's node, the candidate count, the buffer position of the leaf's own first
    particle, the largest active h and the buffers.
    """
    k = (1 << depth) - 1 + leaves[c]
    s0 = slice_offsets[c]
    s1 = slice_offsets[c + 1]
    tot = candidate_count(slices, s0, s1, start, end)
    if tot > bufs[1].shape[0]:
        bufs = leaf_buffer(2 * tot)
    buf, pj, pm = bufs[0], bufs[1], bufs[2]
    hq = active_bounds(start[k], end[k], active, x, h, qlo, qhi)
    nb, own = fill_candidates(slices, s0, s1, start, end, k, qlo, qhi, hq, slack, symmetric,
                              box_lo, box_hi, hmax, x, h, v, signs, offsets, buf, pj, pm)
    return k, nb, own, hq, bufs


@njit(cache=True, error_model="numpy")
def fill_candidates(slices, s0, s1, start, end, own, qlo, qhi, hq, slack, symmetric, box_lo,
                    box_hi, hmax, x, h, v, signs, offsets, buf, pj, pm):
    """Copy the particles of candidate leaves s0..s1 that may lie within 2 slack hq of the query
    box [qlo, qhi] (2 slack max(hq, h_j) if `symmetric`) into the buffer, in order (rows:
    position, h, velocity, with the image applied); the passes read the rest of a neighbour's
    data through pj.  A candidate leaf whose box (image applied) lies beyond that reach with its
    largest h is skipped whole: no particle of it could pass, so the buffer is the same.

    Returns the count and the buffer position of the first particle of leaf `own` (seen
    directly; -1 if absent), whose particles are all kept, in order, active or not.
    """
    b = U(0)
    own_first = -1
    reach = 2.0 * slack
    for r in range(s0, s1):
        k = slices[r, 0]
        m = slices[r, 1]
        whole = k == own and m == 0
        if whole:
            own_first = np.int64(b)
        s_0, s_1, s_2 = signs[m, 0], signs[m, 1], signs[m, 2]
        o0, o1, o2 = offsets[m, 0], offsets[m, 1], offsets[m, 2]
        if not whole:
            # the leaf's box carried to the image as each particle is below (not the query box
            # carried back, as `collect` does): rounding is then monotone, so no particle that
            # the test below would keep lies in a skipped leaf
            gap2 = 0.0
            for a in range(3):
                if signs[m, a] > 0.0:
                    nlo = box_lo[k, a] + offsets[m, a]
                    nhi = box_hi[k, a] + offsets[m, a]
                else:
                    nlo = -box_hi[k, a] + offsets[m, a]
                    nhi = -box_lo[k, a] + offsets[m, a]
                g = max(max(nlo - qhi[a], qlo[a] - nhi), 0.0)
                gap2 += g * g
            lim = reach * (max(hq, hmax[k]) if symmetric else hq)
            if gap2 >= lim * lim * REACH_MARGIN:
                continue
        for j in range(U(start[k]), U(end[k])):
            p0 = s_0 * x[j, 0] + o0
            p1 = s_1 * x[j, 1] + o1
            p2 = s_2 * x[j, 2] + o2
            g0 = max(max(qlo[0] - p0, p0 - qhi[0]), 0.0)
            g1 = max(max(qlo[1] - p1, p1 - qhi[1]), 0.0)
            g2 = max(max(qlo[2] - p2, p2 - qhi[2]), 0.0)
            hj = h[j]
            lim = reach * (max(hq, hj) if symmetric else hq)
            if g0 * g0 + g1 * g1 + g2 * g2 >= lim * lim * REACH_MARGIN and not whole:
                continue
            buf[0, b] = p0
            buf[1, b] = p1
            buf[2, b] = p2
            buf[3, b] = hj
            buf[4, b] = s_0 * v[j, 0]
            buf[5, b] = s_1 * v[j, 1]
            buf[6, b] = s_2 * v[j, 2]
            pj[b] = j
            pm[b] = m
            b += U(1)
    return np.int64(b), own_first


@njit(cache=True, error_model="numpy")
def active_bounds(s, e, active, x, h, qlo, qhi):
    """Bounding box of the active particles among s..e-1 into qlo, qhi; returns their largest
    h (0 if none is active).  The candidates a leaf needs are those that can reach its active
    particles: with individual timesteps most of a leaf is usually asleep."""
    hq = 0.0
    for a in range(3):
        qlo[a] = np.inf
        qhi[a] = -np.inf
    for i in range(s, e):
        if active[i]:
            hq = max(hq, h[i])
            for a in range(3):
                qlo[a] = min(qlo[a], x[i, a])
                qhi[a] = max(qhi[a], x[i, a])
    return hq


@njit(cache=True, error_model="numpy", inline="always")
def compact(n, keep, sel):
    """Positions b < n with keep[b] set, in order, into sel; returns their count.  Branchless:
    a data-dependent branch here costs more than the stores."""
    c = U(0)
    for b in range(n):
        sel[c] = b
        c += keep[b]
    return np.int64(c)


@njit(cache=True, error_model="numpy")
def walk(qlo, qhi, radius, symmetric, image, depth, start, end, box_lo, box_hi, hmax, out, nout,
         stack):
    """Append to `out` the leaves within reach of the query box; returns the new count or -1.

    A node is within reach when its box is closer than `radius` to the query box, or (if
    `symmetric`) closer than twice its own largest h.  -1 means `out` is full.
    """
    first_leaf = (1 << depth) - 1
    top = 0
    stack[0] = 0
    r2q = radius * radius
    while top >= 0:
        k = stack[top]
        top -= 1
        if end[k] == start[k]:
            continue
        reach2 = r2q
        if symmetric:
            hn = 2.0 * hmax[k]
            if hn * hn > reach2:
                reach2 = hn * hn
        if box_gap2(qlo, qhi, box_lo[k], box_hi[k]) > reach2:
            continue
        if k >= first_leaf:
            if nout >= out.shape[0]:
                return -1
            out[nout, 0] = k
            out[nout, 1] = image
            nout += 1
        else:
            top += 1
            stack[top] = 2 * k + 2
            top += 1
            stack[top] = 2 * k + 1
    return nout


@njit(cache=True, error_model="numpy")
def collect(qlo, qhi, radius, symmetric, image_radius, depth, start, end, box_lo, box_hi,
            hmax, kind, lo, hi, signs, offsets, out, ids, stack):
    """Candidate leaves of a query box, seen directly and through the images near its walls.

    Image m of particle j sits at sign*x_j + offset, so it is near the query exactly when x_j is
    near the inverse image sign*(q - offset) of the query: that is the box walked.
    `image_radius` decides which walls are close enough to need images.  Returns the number of
    entries written to `out`, or -1 if `out` is too small.
    """
    nimg = images_near(qlo, qhi, image_radius, kind, lo, hi, ids)
    tlo = np.empty(3)
    thi = np.empty(3)
    nout = 0
    for n in range(nimg):
        m = ids[n]
        for a in range(3):
            if signs[m, a] < 0.0:
                tlo[a] = offsets[m, a] - qhi[a]
                thi[a] = offsets[m, a] - qlo[a]
            else:
                tlo[a] = qlo[a] - offsets[m, a]
                thi[a] = qhi[a] - offsets[m, a]
        nout = walk(tlo, thi, radius, symmetric, m, depth, start, end, box_lo, box_hi, hmax,
                    out, nout, stack)
        if nout < 0:
            return -1
    return nout


@njit(cache=True, error_model="numpy")
def collect_grow(qlo, qhi, radius, symmetric, image_radius, depth, start, end, box_lo, box_hi,
                 hmax, kind, lo, hi, signs, offsets, capacity):
    """`collect` into a buffer that grows until the candidates fit; returns (slices, count)."""
    ids = np.empty(MAX_IMAGES, dtype=np.int64)
    stack = np.empty(2 * depth + 4, dtype=np.int64)
    while True:
        out = np.empty((capacity, SLICE_COLS), dtype=np.int64)
        nout = collect(qlo, qhi, radius, symmetric, image_radius, depth, start, end, box_lo,
                       box_hi, hmax, kind, lo, hi, signs, offsets, out, ids, stack)
        if nout >= 0:
            return out, nout
        capacity *= 2


@njit(cache=True, error_model="numpy", parallel=True)
def leaf_slices(leaves, hfac, margin, depth, start, end, box_lo, box_hi, hmax, kind, lo, hi,
                signs, offsets):
    """Candidate leaves of every listed leaf, as CSR arrays (offsets into `slices`, slices).

    Symmetric search: a pair (i, j) is a candidate when it may lie within 2 max(h_i, h_j), with
    every h inflated by `hfac` (>= 1) so that the density iteration can grow h without a new walk.
    `margin` is how far particles may have drifted out of a periodic box since the last rebuild.
    Each leaf walks once into a buffer of LEAF_SLICES entries; the few that need more walk again.
    The leaves are shared among threads in interleaved blocks (CHUNKS, BLOCK).
    """
    nleaf = leaves.shape[0]
    first_leaf = (1 << depth) - 1
    hreach = hfac * hmax
    image_radius = 2.0 * hreach[0] + margin
    buffer = np.empty((nleaf, LEAF_SLICES, SLICE_COLS), dtype=np.int32)
    counts = np.zeros(nleaf + 1, dtype=np.int64)
    for t in prange(CHUNKS):
        out = np.empty((LEAF_SLICES, SLICE_COLS), dtype=np.int64)
        ids = np.empty(MAX_IMAGES, dtype=np.int64)
        stack = np.empty(2 * depth + 4, dtype=np.int64)
        for blk in range(t, (nleaf + BLOCK - 1) // BLOCK, CHUNKS):
            for c in range(blk * BLOCK, min(blk * BLOCK + BLOCK, nleaf)):
                k = first_leaf + leaves[c]
                nout = collect(box_lo[k], box_hi[k], 2.0 * hreach[k], True, image_radius, depth,
                               start, end, box_lo, box_hi, hreach, kind, lo, hi, signs, offsets,
                               out, ids, stack)
                while nout < 0:
                    out = np.empty((2 * out.shape[0], SLICE_COLS), dtype=np.int64)
                    nout = collect(box_lo[k], box_hi[k], 2.0 * hreach[k], True, image_radius,
                                   depth, start, end, box_lo, box_hi, hreach, kind, lo, hi,
                                   signs, offsets, out, ids, stack)
                counts[c + 1] = nout
                if nout <= LEAF_SLICES:
                    for r in range(nout):
                        buffer[c, r, 0] = out[r, 0]
                        buffer[c, r, 1] = out[r, 1]
    slice_offsets = np.cumsum(counts)
    slices = np.empty((slice_offsets[nleaf], SLICE_COLS), dtype=np.int32)
    for c in prange(nleaf):
        nout = counts[c + 1]
        s0 = slice_offsets[c]
        if nout <= LEAF_SLICES:
            for r in range(nout):
                slices[s0 + r, 0] = buffer[c, r, 0]
                slices[s0 + r, 1] = buffer[c, r, 1]
        else:
            k = first_leaf + leaves[c]
            out, _ = collect_grow(box_lo[k], box_hi[k], 2.0 * hreach[k], True, image_radius,
                                  depth, start, end, box_lo, box_hi, hreach, kind, lo, hi, signs,
                                  offsets, nout)
            for r in range(nout):
                slices[s0 + r, 0] = out[r, 0]
                slices[s0 + r, 1] = out[r, 1]
    return slice_offsets, slices


class KDTree:
    """kd-tree over particle positions `x` (N, 3) with smoothing lengths `h`.

    `order = KDTree.build_order(x, leaf_size)` gives the sorting permutation; after the caller has
    reordered its arrays, `KDTree(n, leaf_size)` plus `refit(x, h)` gives a usable tree.
    """

    def __init__(self, n, leaf_size=16):
        if leaf_size < 2:
            raise ValueError("leaf_size must be at least 2")
        self.n = n
        self.leaf_size = leaf_size
        self.depth = tree_depth(n, leaf_size)
        self.start, self.end = node_ranges(n, self.depth)
        nnodes = self.start.shape[0]
        self.box_lo = np.empty((nnodes, 3))
        self.box_hi = np.empty((nnodes, 3))
        self.hmax = np.zeros(nnodes)
        self.first_leaf = (1 << self.depth) - 1
        self.n_leaves = 1 << self.depth

    @staticmethod
    def build_order(x, leaf_size=16):
        n = x.shape[0]
        depth = tree_depth(n, leaf_size)
        start, end = node_ranges(n, depth)
        return build_order(np.ascontiguousarray(x), depth, start, end)

    def refit(self, x, h, boxes=True):
        refit(x, h, self.depth, self.start, self.end, self.box_lo, self.box_hi, self.hmax, boxes)

    def leaf_diagonals(self):
        """Diagonal length of every leaf's box (after a refit)."""
        ext = self.box_hi[self.first_leaf:] - self.box_lo[self.first_leaf:]
        return np.sqrt(np.sum(ext * ext, axis=1))

    def mark_built(self):
        """Remember the leaf sizes of a freshly built tree, to measure how they grow."""
        self.diagonals_at_build = self.leaf_diagonals()

    def growth(self):
        """Mean growth of the leaf boxes since the tree was built (0: as built).

        Shear and mixing spread a leaf's particles and its box grows; a bulk motion (the
        rotation of a disk, a uniform flow) leaves it as it was.
        """
        built = self.diagonals_at_build
        ok = built > 0
        return float(np.mean(self.leaf_diagonals()[ok] / built[ok])) - 1.0 if ok.any() else 0.0

    def arrays(self):
        """Tree arrays in the order the numba passes take them."""
        return (self.depth, self.start, self.end, self.box_lo, self.box_hi, self.hmax)


@njit(cache=True, error_model="numpy", parallel=True)
def _count_or_fill(x, h, symmetric, depth, start, end, box_lo, box_hi, hmax, kind, lo, hi,
                   signs, offsets, list_offsets, fill, indices):
    """Neighbours of each particle within 2h_i (gather) or 2max(h_i, h_j) (symmetric)."""
    n = x.shape[0]
    counts = np.zeros(n, dtype=np.int64)
    hglob = hmax[0]
    for i in prange(n):
        q = x[i]
        reach = 2.0 * h[i]
        img_r = 2.0 * max(h[i], hglob) if symmetric else reach
        out, nout = collect_grow(q, q, reach, symmetric, img_r, depth, start, end, box_lo,
                                 box_hi, hmax, kind, lo, hi, signs, offsets, 64)
        c = 0
        for r in range(nout):
            k = out[r, 0]
            m = out[r, 1]
            for j in range(start[k], end[k]):
                if j == i and m == 0:
                    continue
                r2 = 0.0
                for a in range(3):
                    d = x[i, a] - (signs[m, a] * x[j, a] + offsets[m, a])
                    r2 += d * d
                lim = 2.0 * (max(h[i], h[j]) if symmetric else h[i])
                if r2 < lim * lim:
                    if fill:
                        indices[list_offsets[i] + c] = j
                    c += 1
        counts[i] = c
    return counts


def neighbour_lists(x, h, box, symmetric=False, leaf_size=16):
    """Neighbour lists (excluding self) as CSR arrays (offsets, indices) in the input order.

    Positions must lie inside the box on periodic axes.  An image of j is listed as j, so j
    appears twice when both it and an image are in range.  For analysis and tests; the engine
    walks the tree itself.
    """
    x = np.ascontiguousarray(x, dtype=np.float64)
    h = np.ascontiguousarray(h, dtype=np.float64)
    order = KDTree.build_order(x, leaf_size)
    xs, hs = x[order], h[order]
    tree = KDTree(x.shape[0], leaf_size)
    tree.refit(xs, hs)
    barr = box.arrays()
    dummy = np.zeros(1, dtype=np.int64)
    counts = _count_or_fill(xs, hs, symmetric, *tree.arrays(), *barr, dummy, False, dummy)
    offsets = np.zeros(x.shape[0] + 1, dtype=np.int64)
    np.cumsum(counts, out=offsets[1:])
    indices = np.empty(offsets[-1], dtype=np.int64)
    _count_or_fill(xs, hs, symmetric, *tree.arrays(), *barr, offsets[:-1], True, indices)
    inverse = np.empty_like(order)
    inverse[order] = np.arange(order.size)
    out_offsets = np.zeros_like(offsets)
    np.cumsum(counts[inverse], out=out_offsets[1:])
    out_indices = np.empty_like(indices)
    for i_orig in range(x.shape[0]):
        i = inverse[i_orig]
        out_indices[out_offsets[i_orig]:out_offsets[i_orig + 1]] = np.sort(
            order[indices[offsets[i]:offsets[i + 1]]])
    return out_offsets, out_indices


def brute_force_neighbours(x, h, box, symmetric=False):
    """O(N^2) reference for `neighbour_lists` (tests only): minimum image and mirrors, no tree."""
    kind, lo, hi = box.arrays()[:3]
    x = np.asarray(x, dtype=np.float64)
    n = x.shape[0]
    lists = []
    for i in range(n):
        reach = 2.0 * (np.maximum(h[i], h) if symmetric else np.full(n, h[i]))
        found = []
        # the particles themselves (minimum image on periodic axes) ...
        d = x[i] - x
        for a in range(3):
            if kind[a] == PERIODIC:
                length = hi[a] - lo[a]
                d[:, a] -= length * np.rint(d[:, a] / length)
        sel = np.nonzero(((d ** 2).sum(axis=1) < reach ** 2) & (np.arange(n) != i))[0]
        found.extend(sel.tolist())
        # ... and their mirror images in every combination of reflective walls
        refl = [a for a in range(3) if kind[a] == 2]
        for combo in range(1, 3 ** len(refl)):
            img = x.copy()
            for b, a in enumerate(refl):
                choice = (combo // 3 ** b) % 3
                if choice:
                    img[:, a] = 2.0 * (lo[a] if choice == 1 else hi[a]) - img[:, a]
            d = x[i] - img
            for a in range(3):
                if kind[a] == PERIODIC:
                    length = hi[a] - lo[a]
                    d[:, a] -= length * np.rint(d[:, a] / length)
            found.extend(np.nonzero((d ** 2).sum(axis=1) < reach ** 2)[0].tolist())
        lists.append(sorted(found))
    offsets_out = np.zeros(n + 1, dtype=np.int64)
    offsets_out[1:] = np.cumsum([len(lst) for lst in lists])
    return offsets_out, np.array([j for lst in lists for j in lst], dtype=np.int64)
