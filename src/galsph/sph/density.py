"""Density by summation (eq 2.5) with smoothing lengths kept consistent with it (eq 2.7).

For every active particle the smoothing length solves

    rho_i(h_i) = sum_j m_j W(|r_i - r_j|, h_i)   and   h_i = hfact (m_i / rho_i)^(1/d),

the second being eq 2.7 with h_0 rho_0^(1/3) = hfact m^(1/3), so that each particle keeps
~(4 pi / 3)(2 hfact)^3 ~ 58 neighbours in 3D.  The starting guess is the h evolved with eq 2.9
(dh/dt = h div v / d) since the particle's last density evaluation; Newton-Raphson iterations on
f(h) = rho_sum(h) - m (hfact/h)^d, safeguarded by bisection, usually converge after one sum.
The velocity divergence used by eqs 2.9 and 2.12 comes out of the same sum:

    (div v)_i = (1 / rho_i) sum_j m_j (v_j - v_i) . grad_i W(r_ij, h_i).
"""
import math

import numpy as np
from numba import njit, prange

from .kernel import dw_q, sigma, w_q
from .neighbours import (BLOCK, CHUNKS, candidate_count, collect_grow, compact, fill_candidates,
                         fill_leaf, leaf_buffer, partial_sort)

# h may grow by this factor over its predicted value without a new neighbour walk
SLACK = 1.1
MAX_ITERATIONS = 60
# the floor certainly binds when eq 2.7's root lies below this fraction of the floor's h
FLOOR_MARGIN = 0.9

OK, NEED_WIDER, FAILED = 0, 1, 2


@njit(cache=True, error_model="numpy")
def _gather_set(x, i, reach, self_pos, n, buf, r2, keep, sel):
    """Buffer positions of the candidates closer than `reach` to particle i, in buffer order,
    with r^2 from i to every candidate left in `r2`; the candidate at self_pos (particle i
    itself) is left out, coincident particles are kept.  Returns the count."""
    xi0, xi1, xi2 = x[i, 0], x[i, 1], x[i, 2]
    r2max = reach * reach
    for b in range(n):
        d0 = xi0 - buf[0, b]
        d1 = xi1 - buf[1, b]
        d2 = xi2 - buf[2, b]
        rr = d0 * d0 + d1 * d1 + d2 * d2
        r2[b] = rr
        keep[b] = rr < r2max
    if self_pos >= 0:
        keep[self_pos] = False
    return compact(n, keep, sel)


@njit(cache=True, error_model="numpy", inline="always")
def _prepare(x, v, m, i, n, sel, buf, pj, r2, fr, fm, fdvdx):
    """For the selected candidates: r, m_j and (v_j - v_i).(r_i - r_j)/r."""
    xi0, xi1, xi2 = x[i, 0], x[i, 1], x[i, 2]
    vi0, vi1, vi2 = v[i, 0], v[i, 1], v[i, 2]
    for q in range(n):
        b = sel[q]
        acc = 0.0
        acc += (buf[4, b] - vi0) * (xi0 - buf[0, b])
        acc += (buf[5, b] - vi1) * (xi1 - buf[1, b])
        acc += (buf[6, b] - vi2) * (xi2 - buf[2, b])
        r = math.sqrt(r2[b])
        fr[q] = r
        fm[q] = m[pj[b]]
        fdvdx[q] = acc / r if r > 0.0 else 0.0


@njit(cache=True, error_model="numpy")
def _floor_radius(n, fr, n_min, scratch):
    """The floor's h: just past half the distance of the n_min-th nearest candidate (found by
    `partial_sort` on a copy in scratch rows 0 and 1)."""
    keys, carried = scratch[0], scratch[1]
    for k in range(n):
        keys[k] = fr[k]
    partial_sort(keys, carried, 0, n - 1, n_min - 1)
    return 0.5 * keys[n_min - 1] * (1.0 + 1e-9)


@njit(cache=True, error_model="numpy")
def _floor_sum(mi, hf, n, fr, fm, fdvdx, ndim):
    """rho, div v and the neighbour count of the sum (eq 2.5) at h = hf."""
    hinv = 1.0 / hf
    wnorm = sigma(ndim) * hinv ** ndim
    rho_s = mi * wnorm
    dv = 0.0
    nn = 0
    for k in range(n):
        q = fr[k] * hinv
        rho_s += fm[k] * wnorm * w_q(q)
        dv += fm[k] * fdvdx[k] * wnorm * hinv * dw_q(q)
        nn += fr[k] < 2.0 * hf
    return rho_s, dv / rho_s, nn


@njit(cache=True, error_model="numpy")
def _floor_h(mi, h, rlim, n, fr, fm, fdvdx, ndim, n_min, scratch):
    """The neighbour-number floor: if fewer than n_min neighbours lie within 2h, widen h to
    just past the n_min-th nearest and take rho and div v from the sum at that h (eq 2.5), not
    from eq 2.7.  Returns (h, rho, div v, neighbour count, status) like `_solve_h`, or h < 0
    when the floor does not bind."""
    count = 0
    for k in range(n):
        count += fr[k] < 2.0 * h
    if count >= n_min:
        return -1.0, 0.0, 0.0, 0, OK
    if n < n_min:
        return 0.5 * rlim * SLACK, 0.0, 0.0, 0, NEED_WIDER
    hf = _floor_radius(n, fr, n_min, scratch)
    if 2.0 * hf > rlim:
        return hf, 0.0, 0.0, 0, NEED_WIDER
    rho_s, dv, nn = _floor_sum(mi, hf, n, fr, fm, fdvdx, ndim)
    return hf, rho_s, dv, nn, OK


@njit(cache=True, error_model="numpy")
def _floor_certain(mi, rlim, n, fr, fm, ndim, hfact, tol, n_min, scratch):
    """The floor's h where it certainly binds, else -1 (a shortcut for particles the floor held
    at their last solve, whose predicted h is then far from eq 2.7's root).

    h^d rho_sum(h) grows with h, so f(h) = rho_sum(h) - m (hfact/h)^d changes sign once, at
    eq 2.7's root: f(FLOOR_MARGIN h_floor) > 0 puts the root, and the Newton solution within tol
    of it, below FLOOR_MARGIN h_floor, where fewer than n_min candidates lie within 2h.  The
    floor then binds and `_solve_h` would return the floor's sum at h_floor: skip its Newton
    iterations.  The margin holds while tol (1 + 1e-9) stays well below 1 - FLOOR_MARGIN, so a
    looser tol than 0.1 (1 - FLOOR_MARGIN) turns the shortcut off.
    """
    if n < n_min or tol > 0.1 * (1.0 - FLOOR_MARGIN):
        return -1.0
    hf = _floor_radius(n, fr, n_min, scratch)
    if 2.0 * hf > rlim:
        return -1.0
    hinv = 1.0 / (FLOOR_MARGIN * hf)
    wnorm = sigma(ndim) * hinv ** ndim
    rho_s = mi * wnorm
    for k in range(n):
        rho_s += fm[k] * wnorm * w_q(fr[k] * hinv)
    return hf if rho_s > mi * (hfact * hinv) ** ndim else -1.0


@njit(cache=True, error_model="numpy")
def _solve_h(mi, h, rlim, n, fr, fm, fdvdx, terms, ndim, hfact, tol, n_min, floored):
    """Newton-bisection solution of rho(h) = m (hfact/h)^d over a filtered candidate list
    (separations fr, masses fm, (v_j - v_i).(r_i - r_j)/r in fdvdx; `terms` is (3, >= n)
    scratch).

    A Newton step that leaves the bracket or changes h by more than a factor 2 is replaced by
    bisection (or by 1.5 h while there is no upper bound): where f(h) is nearly flat, an
    unlimited step can land at h ~ 1e-8 of the root, from which the self term alone climbs
    back by only 4/3 per iteration.

    Each iteration first evaluates every candidate's terms (one branch-free loop that LLVM
    vectorises; candidates beyond 2h contribute exact zeros, as w(q) = w'(q) = 0 for q >= 2),
    then sums them in candidate order.  Converged when a Newton step changes h by less than
    `tol` h; the density is then m (hfact/h)^d at the new h, which equals the summation
    (eq 2.5) to O(tol^2).  Returns (h, rho, div v, neighbour count, status); status NEED_WIDER
    means the support 2h would pass `rlim`, the radius the candidate list is complete to.
    With n_min > 0 a converged h is then held to at least n_min neighbours (`_floor_h`);
    `floored` says the floor held h at the particle's last solve, and the solve first tries
    `_floor_certain`, which gives the same answer without the iterations.
    """
    if n_min > 0 and floored:
        hf = _floor_certain(mi, rlim, n, fr, fm, ndim, hfact, tol, n_min, terms)
        if hf > 0.0:
            rho_s, dv, nn = _floor_sum(mi, hf, n, fr, fm, fdvdx, ndim)
            return hf, rho_s, dv, nn, OK
    hlo = 0.0
    hhi = np.inf
    norm = sigma(ndim)
    tw = terms[0]
    tdr = terms[1]
    tdv = terms[2]
    for _ in range(MAX_ITERATIONS):
        if 2.0 * h > rlim:
            return h, 0.0, 0.0, 0, NEED_WIDER
        hinv = 1.0 / h
        wnorm = norm * hinv ** ndim
        gnorm = wnorm * hinv
        support = 2.0 * h
        nn = 0
        for k in range(n):
            r = fr[k]
            q = r * hinv
            mj = fm[k]
            wq = w_q(q)
            dwq = dw_q(q)
            tw[k] = mj * wnorm * wq
            tdr[k] = mj * gnorm * (ndim * wq + q * dwq)
            tdv[k] = mj * fdvdx[k] * gnorm * dwq
            nn += r < support
        rho_s = mi * wnorm
        drho = -ndim * mi * gnorm
        dv = 0.0
        for k in range(n):
            rho_s += tw[k]
            drho -= tdr[k]
            dv += tdv[k]
        rho_h = mi * (hfact * hinv) ** ndim
        f = rho_s - rho_h
        if f < 0.0:
            hlo = h
        else:
            hhi = h
        fp = drho + ndim * rho_h * hinv
        hn = h - f / fp if fp > 0.0 else np.nan
        if not (hn > max(hlo, 0.5 * h) and hn < min(hhi, 2.0 * h)):
            hn = 0.5 * (hlo + hhi) if hhi < np.inf else 1.5 * h
        if abs(hn - h) <= tol * h:
            if n_min > 0:
                held = _floor_h(mi, hn, rlim, n, fr, fm, fdvdx, ndim, n_min, terms)
                if held[0] > 0.0:
                    return held
            return hn, mi * (hfact / hn) ** ndim, dv / rho_s, nn, OK
        h = hn
    return h, 0.0, 0.0, 0, FAILED


@njit(cache=True, error_model="numpy", inline="always")
def _store(i, h_i, rho_i, divv_i, nneigh_i, status_i, h, rho, divv, nneigh, status, n_min, m,
           ndim, hfact, excess):
    """Keep one particle's solution; with a neighbour floor (n_min > 0) also ln(rho over eq
    2.7's m (hfact/h)^d), 0 where the floor does not bind, for `density_from_h`."""
    h[i] = h_i
    status[i] = status_i
    if status_i == OK:
        rho[i] = rho_i
        divv[i] = divv_i
        nneigh[i] = nneigh_i
        if n_min > 0:
            excess[i] = math.log(rho_i / (m[i] * (hfact / h_i) ** ndim))


@njit(cache=True, error_model="numpy")
def _solve_buffers(size):
    """Scratch for one particle's density sum: r, m_j and (v_j - v_i).r_ij/r per neighbour,
    and the (3, size) terms of `_solve_h`."""
    return np.empty(size), np.empty(size), np.empty(size), np.empty((3, size))


@njit(cache=True, error_model="numpy", parallel=True)
def density_pass(leaves, active, slice_offsets, slices, depth, start, end, box_lo, box_hi, hmax,
                 x, v, m, h, rho, divv, nneigh, status, excess, signs, offsets, ndim, hfact, tol,
                 n_min):
    """Update h, rho, div v and neighbour counts of the active particles of the listed leaves.

    `h` holds the predicted smoothing lengths on entry (the Newton starting guesses); the
    candidate leaves must be complete to 2 SLACK max(h) of each leaf.  Particles whose h outgrows
    that get status NEED_WIDER and are finished by `density_wider`.  n_min > 0 is the
    neighbour-number floor (`_floor_h`; `excess` records where it binds).
    """
    nleaf = leaves.shape[0]
    for t in prange(CHUNKS):
        bufs = leaf_buffer(256)
        fr, fm, fdvdx, terms = _solve_buffers(256)
        qlo = np.empty(3)
        qhi = np.empty(3)
        for blk in range(t, (nleaf + BLOCK - 1) // BLOCK, CHUNKS):
            for c in range(blk * BLOCK, min(blk * BLOCK + BLOCK, nleaf)):
                k, nb, own, hleaf, bufs = fill_leaf(c, leaves, slice_offsets, slices, depth,
                                                    start, end, box_lo, box_hi, hmax, active, x,
                                                    h, v, SLACK, False, signs, offsets, bufs,
                                                    qlo, qhi)
                buf, pj, pm, r2, keep, sel = bufs
                if pj.shape[0] > fr.shape[0]:
                    fr, fm, fdvdx, terms = _solve_buffers(pj.shape[0])
                rwalk = 2.0 * SLACK * hleaf
                for i in range(start[k], end[k]):
                    if not active[i]:
                        continue
                    h0 = h[i]
                    reach = 2.0 * SLACK * h0
                    self_pos = own + i - start[k]
                    n = _gather_set(x, i, reach, self_pos, nb, buf, r2, keep, sel)
                    _prepare(x, v, m, i, n, sel, buf, pj, r2, fr, fm, fdvdx)
                    floored = excess[i] != 0.0
                    hi_, rho_i, dv, nn, st = _solve_h(m[i], h0, reach, n, fr, fm, fdvdx, terms,
                                                       ndim, hfact, tol, n_min, floored)
                    if st == NEED_WIDER and reach < rwalk:
                        # h outgrew its own slack: try again with all of the leaf's candidates
                        wide = 2.0 * (rwalk / (2.0 * h0)) * h0
                        n = _gather_set(x, i, wide, self_pos, nb, buf, r2, keep, sel)
                        _prepare(x, v, m, i, n, sel, buf, pj, r2, fr, fm, fdvdx)
                        hi_, rho_i, dv, nn, st = _solve_h(m[i], hi_, rwalk, n, fr, fm, fdvdx,
                                                           terms, ndim, hfact, tol, n_min,
                                                           floored)
                    _store(i, hi_, rho_i, dv, nn, st, h, rho, divv, nneigh, status, n_min, m,
                           ndim, hfact, excess)


@njit(cache=True, error_model="numpy", parallel=True)
def density_wider(idx, margin, x, v, m, h, rho, divv, nneigh, status, excess, depth, start, end,
                  box_lo, box_hi, hmax, kind, lo, hi, signs, offsets, ndim, hfact, tol, n_min):
    """Finish the NEED_WIDER particles `idx` with their own, widening, neighbour walks."""
    for c in prange(idx.shape[0]):
        i = idx[c]
        q = x[i]
        for _ in range(40):
            h0 = h[i]
            reach = 2.0 * SLACK * h0
            out, nout = collect_grow(q, q, reach, False, reach + margin, depth, start, end,
                                     box_lo, box_hi, hmax, kind, lo, hi, signs, offsets, 64)
            tot = candidate_count(out, 0, nout, start, end)
            buf, pj, pm, r2, keep, sel = leaf_buffer(tot)
            fr, fm, fdvdx, terms = _solve_buffers(tot)
            nb, _ = fill_candidates(out, 0, nout, start, end, -1, q, q, h0, SLACK, False, box_lo,
                                    box_hi, hmax, x, h, v, signs, offsets, buf, pj, pm)
            self_pos = -1
            for b in range(nb):
                if pj[b] == i and pm[b] == 0:
                    self_pos = b
            n = _gather_set(x, i, reach, self_pos, nb, buf, r2, keep, sel)
            _prepare(x, v, m, i, n, sel, buf, pj, r2, fr, fm, fdvdx)
            hi_, rho_i, dv, nn, st = _solve_h(m[i], h0, reach, n, fr, fm, fdvdx, terms, ndim,
                                               hfact, tol, n_min, excess[i] != 0.0)
            _store(i, hi_, rho_i, dv, nn, st, h, rho, divv, nneigh, status, n_min, m, ndim,
                   hfact, excess)
            if st != NEED_WIDER:
                break


@njit(cache=True, error_model="numpy", parallel=True)
def density_from_h(idx, m, h, rho, excess, ndim, hfact):
    """rho = m (hfact/h)^d (eq 2.7) for particles whose h was predicted, not re-solved; times
    exp(excess) where the neighbour floor held h above eq 2.7's (rho then scales as h^-d from
    its last sum, as dh/dt = h div v / d implies)."""
    for c in prange(idx.shape[0]):
        i = idx[c]
        rho[i] = m[i] * (hfact / h[i]) ** ndim
        if excess[i] != 0.0:
            rho[i] *= math.exp(excess[i])
