"""Time integration with individual block timesteps (thesis Section 2.1).

Each particle i advances with a step dt_max / 2^n_i, 0 <= n_i <= max_bin (20 in the thesis), chosen
at the start of its step from the Courant and force criteria (Benz 1990; Monaghan 1989)

    dt_C = C h / (c + h |div v| + 1.2 (alpha c + beta max_j |mu_ij|)),   dt_F = f sqrt(h / |a|),

(or, with signal_speed="phantom", dt_C = C h / (c + beta max_j |mu_ij|), Price et al. 2018),

limited to at most 2^limiter_levels times the smallest step among its neighbours.  A step may only
lengthen when the current time is a multiple of the longer step, so that steps nest and all
particles meet at every multiple of dt_max ("sync points", where snapshots and checkpoints are
taken).  Time is counted in integer ticks of dt_max / 2^(max_bin + 1).

The limiter also works the other way (`wake_up`, Saitoh & Makino 2009): when a particle starts a
step more than 2^limiter_levels times shorter than a neighbour's current step, that neighbour's
step is cut short, to end at the next time its new, shorter step's bin is due (`wake_up`).
Without it a particle on a long step that a shock or a blast reaches in mid-step keeps its long
step and sleeps through the shock (a Sedov blast then loses 8% of its energy, issue 20).

Between its own evaluations a particle's state is predicted linearly, y(t) = y_b + (t - t_b) k,
from the base state y_b (positions, velocities, u, alpha) and rates k of its current step; h is
predicted with eq 2.9 as h_b exp((t - t_h) div v / d) and then re-solved against the density when
the particle is evaluated (see `density`).  Two integrators share this representation:

* ``rk2``: the thesis's second-order Runge-Kutta, midpoint form.  At the start of a step the
  rates k1 are evaluated; at t_b + dt/2 the rates k2 are evaluated at the midpoint state
  y_b + dt/2 k1; the step ends at y_b + dt k2.  Two force evaluations per step.
* ``leapfrog``: kick-drift-kick.  v_half = v + dt/2 a; x advances with v_half (plus the XSPH
  correction); at the end of the step a is re-evaluated and v = v_half + dt/2 a.  One force
  evaluation per step.

The global-timestep mode gives every particle the deepest bin any of them asks for.

With self-gravity (`gravitational_constant`) the Barnes-Hut tree of `galsph.gravity` adds its
pull to the active particles at each evaluation; with sinks (`sink_density`, `sinks`) the sink
particles move by velocity Verlet at every evaluation, pull the gas, and take the gas that
collapses or falls onto them, which then leaves the particle arrays.
"""
import logging
import math
import time

import numpy as np
import yaml
from numba import njit, prange

from ..errors import InputError, SimulationError
from ..gravity import tree as gravity_tree  # a module: galsph.gravity.tree imports sph.neighbours
from ..io import read_checkpoint, write_checkpoint
from .boundaries import OPEN, PERIODIC, REFLECTIVE, Box, wrap_periodic
from .density import NEED_WIDER, OK, SLACK, density_from_h, density_pass, density_wider
from .eos import eos_pass
from .forces import force_pass
from .kernel import kernel_norms
from .neighbours import KDTree, active_bounds, leaf_slices
from .parameters import SPHParameters
from .sinks import Sinks, forms_sink, group_energies, sink_potential, sink_pull, within
from .viscosity import alpha_rate

log = logging.getLogger(__name__)

# per-particle arrays, in the order they are checkpointed; all are reordered with the tree
PER_PARTICLE = (
    "id", "mass", "fixed", "cs",
    "x", "v", "u", "alpha", "h", "rho", "divv", "nneigh",
    "xb", "kx", "vb", "kv", "ub", "ku", "alb", "kal", "hb", "th",
    "tb", "next_eval", "bin", "phase",
    "acc", "dudt", "xsph", "dalpha", "mu_max", "neighbour_bin", "status",
    "ext_rate", "ext_impulse", "rho_excess",
)
# absent from checkpoints written before the external field's bookkeeping: read as zeros
SINCE_EXTERNAL_BOOKKEEPING = ("ext_rate", "ext_impulse")
# ln(rho / eq 2.7's) where the neighbour floor binds; absent before it: read as zeros
SINCE_NEIGHBOUR_FLOOR = ("rho_excess",)


@njit(cache=True, error_model="numpy", parallel=True)
def predict(tick, tick_dt, ndim, xb, kx, vb, kv, ub, ku, alb, kal, hb, divv, th, tb, x, v, u,
            alpha, h, kind, lo, hi):
    """Predict every particle to `tick`; reflect at reflective walls.

    Returns how far any particle has drifted outside a periodic box (it is wrapped back at the
    next tree rebuild).
    """
    n = x.shape[0]
    out = np.zeros(n)
    for i in prange(n):
        dt = (tick - tb[i]) * tick_dt
        for a in range(3):
            xa = xb[i, a] + dt * kx[i, a]
            if kind[a] == REFLECTIVE and (xa < lo[a] or xa > hi[a]):
                wall = lo[a] if xa < lo[a] else hi[a]
                xb[i, a] = 2.0 * wall - xb[i, a]
                kx[i, a] = -kx[i, a]
                vb[i, a] = -vb[i, a]
                kv[i, a] = -kv[i, a]
                xa = xb[i, a] + dt * kx[i, a]
            elif kind[a] == PERIODIC:
                out[i] = max(out[i], lo[a] - xa, xa - hi[a])
            x[i, a] = xa
            v[i, a] = vb[i, a] + dt * kv[i, a]
        u[i] = ub[i] + dt * ku[i]
        alpha[i] = alb[i] + dt * kal[i]
        h[i] = hb[i] * math.exp((tick - th[i]) * tick_dt * divv[i] / ndim)
    return out.max() if n else 0.0


@njit(cache=True, error_model="numpy", parallel=True)
def choose_bins(idx, h, c, divv, alpha, beta_fixed, mu_max, acc, neighbour_bin, courant,
                monaghan1989, force_factor, dt_max, max_bin, limiter_levels, wanted):
    """Bin each particle starting a step asks for (Courant, force, limiter); -1 below the floor.

    v_sig is Monaghan's (1989) if `monaghan1989`, else c + beta max|mu| (Phantom's form)."""
    for k in prange(idx.shape[0]):
        i = idx[k]
        beta = beta_fixed if beta_fixed >= 0.0 else 2.0 * alpha[i]
        if monaghan1989:
            vsig = c[i] + h[i] * abs(divv[i]) + 1.2 * (alpha[i] * c[i] + beta * mu_max[i])
        else:
            vsig = c[i] + beta * mu_max[i]
        dt = np.inf
        if vsig > 0.0:
            dt = courant * h[i] / vsig
        amag = math.sqrt(acc[i, 0] ** 2 + acc[i, 1] ** 2 + acc[i, 2] ** 2)
        if amag > 0.0:
            dt = min(dt, force_factor * math.sqrt(h[i] / amag))
        n = 0
        if dt < dt_max:
            n = int(math.ceil(math.log2(dt_max / dt)))
        n = max(n, neighbour_bin[i] - limiter_levels)
        wanted[i] = n if n <= max_bin and dt > 0.0 else -1


@njit(cache=True, error_model="numpy")
def allowed_bin(n_old, n_req, tick, ticks_per_dtmax):
    """Deepen at once; lengthen only while the time is a multiple of the longer step."""
    if n_req >= n_old:
        return n_req
    n = n_old
    while n > n_req and tick % (ticks_per_dtmax >> (n - 1)) == 0:
        n -= 1
    return n


@njit(cache=True, error_model="numpy", parallel=True)
def set_bins(idx, tick, ticks_per_dtmax, wanted, bins, global_bin):
    """Move the particles starting a step to their new bins (global_bin >= 0 forces one bin)."""
    for k in prange(idx.shape[0]):
        i = idx[k]
        n_req = global_bin if global_bin >= 0 else wanted[i]
        bins[i] = allowed_bin(bins[i], n_req, tick, ticks_per_dtmax)


@njit(cache=True, error_model="numpy", parallel=True)
def leapfrog_update(idx, tick, tick_dt, ticks_per_dtmax, bins, x, v, u, alpha, xb, kx, vb, kv,
                    ub, ku, alb, kal, acc, dudt, dalpha, xsph, tb, next_eval):
    """Closing half kick of the step that ends now, opening half kick and drift of the next."""
    for k in prange(idx.shape[0]):
        i = idx[k]
        if tick > tb[i]:
            half = 0.5 * (tick - tb[i]) * tick_dt
            for a in range(3):
                v[i, a] = vb[i, a] + half * (kv[i, a] + acc[i, a])
            u[i] = ub[i] + half * (ku[i] + dudt[i])
            alpha[i] = alb[i] + half * (kal[i] + dalpha[i])
        length = ticks_per_dtmax >> bins[i]
        half_new = 0.5 * length * tick_dt
        for a in range(3):
            xb[i, a] = x[i, a]
            vb[i, a] = v[i, a]
            kv[i, a] = acc[i, a]
            kx[i, a] = v[i, a] + half_new * acc[i, a] + xsph[i, a]
        ub[i] = u[i]
        ku[i] = dudt[i]
        alb[i] = alpha[i]
        kal[i] = dalpha[i]
        tb[i] = tick
        next_eval[i] = tick + length


@njit(cache=True, error_model="numpy", parallel=True)
def rk2_update(idx, tick, ticks_per_dtmax, bins, phase, x, v, u, alpha, xb, kx, vb, kv, ub, ku,
               alb, kal, acc, dudt, dalpha, xsph, tb, next_eval):
    """Midpoint Runge-Kutta: rates k1 at the start of a step, k2 at its midpoint."""
    for k in prange(idx.shape[0]):
        i = idx[k]
        for a in range(3):
            kx[i, a] = v[i, a] + xsph[i, a]
            kv[i, a] = acc[i, a]
        ku[i] = dudt[i]
        kal[i] = dalpha[i]
        length = ticks_per_dtmax >> bins[i]
        if phase[i] == 0:
            for a in range(3):
                xb[i, a] = x[i, a]
                vb[i, a] = v[i, a]
            ub[i] = u[i]
            alb[i] = alpha[i]
            tb[i] = tick
            next_eval[i] = tick + length // 2
            phase[i] = 1
        else:
            next_eval[i] = tb[i] + length
            phase[i] = 0


@njit(cache=True, error_model="numpy")
def wake_requests(leaves, slice_offsets, slices, depth, start, end, active, bins, x, h, signs,
                  offsets, limiter_levels, wake):
    """Deepest bin each particle must move to because an active neighbour has just chosen a
    step more than 2^limiter_levels shorter (`wake`, -1 where none; active particles included).

    Leaf by leaf over the listed (active) leaves and their candidate leaves: particle j of a
    candidate leaf (seen through its image) is a neighbour when it lies within
    2 SLACK max(h_A, h_j) of the box of the leaf's active particles (h_A their largest h),
    a superset of the kernel's reach that the candidate lists are complete to.  Serial, so the
    result does not depend on the thread count; only leaves with an active particle more than
    limiter_levels bins deep can ask anything of their neighbours, and only they are looked at.
    """
    first_leaf = (1 << depth) - 1
    reach = 2.0 * SLACK
    qlo = np.empty(3)
    qhi = np.empty(3)
    for c in range(leaves.shape[0]):
        k = first_leaf + leaves[c]
        need = -1
        for i in range(start[k], end[k]):
            if active[i]:
                need = max(need, bins[i] - limiter_levels)
        if need <= 0:
            continue
        hq = active_bounds(start[k], end[k], active, x, h, qlo, qhi)
        for r in range(slice_offsets[c], slice_offsets[c + 1]):
            kk = slices[r, 0]
            m = slices[r, 1]
            for j in range(start[kk], end[kk]):
                if bins[j] >= need or wake[j] >= need:
                    continue
                gap2 = 0.0
                for a in range(3):
                    p = signs[m, a] * x[j, a] + offsets[m, a]
                    g = max(max(qlo[a] - p, p - qhi[a]), 0.0)
                    gap2 += g * g
                lim = reach * max(hq, h[j])
                if gap2 < lim * lim:
                    wake[j] = need


@njit(cache=True, error_model="numpy")
def wake_up(wake, tick, tick_dt, ticks_per_dtmax, rk2, bins, phase, x, xb, kx, vb, kv, xsph, tb,
            next_eval):
    """Cut short the current steps of the particles with wake[j] > bins[j] (`wake_requests`).

    A particle not due now moves to bin wake[j] and its step ends at that bin's next sync point
    t' (a multiple of the new step, so steps still nest); if it would end there anyway, nothing
    changes.  Leapfrog: the closing kick at t' spans the step's actual length (as every kick
    does); the drift, set up at the step's start for the old length, is re-aimed from the
    position now to the kick-drift-kick position of the shorter step, x_b + dt' (v_b +
    dt'/2 a_b + XSPH), so the position stays continuous.  RK2: before the midpoint, the step
    takes the deepest bin up to wake[j] whose midpoint is still ahead; after it, the step ends
    at t' with the rates of the old midpoint (first order for that one step).  Particles due now
    (their step starts now) just take the deeper bin.  Returns the number woken.
    """
    woken = 0
    for j in range(wake.shape[0]):
        b_new = wake[j]
        if b_new <= bins[j]:
            continue
        if next_eval[j] == tick:
            if not (rk2 and phase[j] == 1):
                bins[j] = b_new
            continue
        if rk2 and phase[j] == 1:
            while b_new > bins[j] and tb[j] + (ticks_per_dtmax >> b_new) // 2 <= tick:
                b_new -= 1
            t_new = tb[j] + (ticks_per_dtmax >> b_new) // 2
        else:
            length = ticks_per_dtmax >> b_new
            t_new = (tick // length + 1) * length
        if t_new >= next_eval[j]:
            continue
        if not rk2:
            span = (t_new - tb[j]) * tick_dt
            left = (t_new - tick) * tick_dt
            gone = (tick - tb[j]) * tick_dt
            for a in range(3):
                target = xb[j, a] + span * (vb[j, a] + 0.5 * span * kv[j, a] + xsph[j, a])
                kx[j, a] = (target - x[j, a]) / left
                xb[j, a] = x[j, a] - gone * kx[j, a]
        bins[j] = b_new
        next_eval[j] = t_new
        woken += 1
    return woken


@njit(cache=True, error_model="numpy")
def first_bad(idx, acc, dudt, h, rho, u, adiabatic, h_min):
    """First active particle with a non-finite or unphysical value: (index, code) or (-1, 0)."""
    for k in range(idx.shape[0]):
        i = idx[k]
        if not (np.isfinite(acc[i, 0]) and np.isfinite(acc[i, 1]) and np.isfinite(acc[i, 2])):
            return i, 1
        if not np.isfinite(dudt[i]):
            return i, 2
        if not (np.isfinite(rho[i]) and rho[i] > 0.0):
            return i, 3
        if not (h[i] >= h_min and np.isfinite(h[i])):
            return i, 4
        if adiabatic and not u[i] > 0.0:
            return i, 5
    return -1, 0


BAD_VALUE = {1: "non-finite acceleration", 2: "non-finite du/dt", 3: "non-positive or non-finite "
             "density", 4: "smoothing length collapsed below the floor h_min", 5: "non-positive internal energy"}


def fresh_timers(params):
    """Wall seconds per part of `Simulation.evaluate`: gravity only with self-gravity."""
    names = ["neighbours", "density", "force"]
    if params.gravitational_constant is not None:
        names.append("gravity")
    return dict.fromkeys(names + ["integrate"], 0.0)


class Simulation:
    """An SPH run: particles, parameters, box and optional external force.

    Parameters
    ----------
    x, v : (N, 3) arrays of positions and velocities (unused dimensions zero)
    mass : (N,) particle masses
    params : SPHParameters
    box : Box (default: open in every direction)
    h : initial smoothing lengths (guesses; re-solved at the first evaluation); estimated if None
    u : internal energies (adiabatic), cs : isothermal sound speeds per particle
    alpha : initial viscosity parameters (default params.initial_alpha)
    ids : particle ids (default 0..N-1); fixed : particles whose velocity is held (boundaries)
    external : object with ``acceleration(x, y, z, t) -> (ax, ay, az)`` (optional ``phi``)
    t0 : initial time
    """

    def __init__(self, x, v, mass, params, box=None, h=None, u=None, cs=None, alpha=None,
                 ids=None, fixed=None, external=None, t0=0.0):
        self.params = params if isinstance(params, SPHParameters) else SPHParameters(**params)
        self.box = box if box is not None else Box.open()
        self.external = external
        p = self.params
        x = np.array(x, dtype=np.float64).reshape(-1, 3)
        n = x.shape[0]
        if n < 2:
            raise ValueError("a simulation needs at least two particles")

        def per_particle(value, default=None, dtype=np.float64):
            return np.array(np.broadcast_to(default if value is None else value, (n,)),
                            dtype=dtype)

        v = np.array(v, dtype=np.float64).reshape(-1, 3)
        if v.shape != x.shape:
            raise ValueError(f"v has shape {v.shape}, expected {x.shape}")
        mass = per_particle(mass)
        if not np.all(mass > 0) or not np.all(np.isfinite(mass)):
            raise ValueError("particle masses must be positive and finite")
        if not (np.all(np.isfinite(x)) and np.all(np.isfinite(v))):
            raise ValueError("positions and velocities must be finite")
        kind, lo, hi = self.box.arrays()[:3]
        if p.gravitational_constant is not None and np.any(kind != OPEN):
            raise ValueError("self-gravity needs a box open on every axis (no periodic or "
                             "mirror images of the potential)")
        for a in np.flatnonzero(kind == REFLECTIVE):
            if np.any((x[:, a] < lo[a]) | (x[:, a] > hi[a])):
                raise ValueError(f"particles lie outside the reflective walls on axis "
                                 f"{'xyz'[a]} ({lo[a]} .. {hi[a]})")
        adiabatic = p.eos == "adiabatic"
        if adiabatic:
            if u is None:
                raise ValueError("the adiabatic equation of state needs internal energies u")
            u = per_particle(u)
            if not np.all(u > 0):
                raise ValueError("internal energies must be positive")
            cs = np.zeros(n)
        else:
            if cs is None:
                raise ValueError("the isothermal equation of state needs sound speeds cs")
            cs = per_particle(cs)
            if not np.all(cs > 0):
                raise ValueError("sound speeds must be positive")
            u = np.zeros(n)
        alpha = per_particle(alpha, p.initial_alpha)
        ids = per_particle(ids, np.arange(n), dtype=np.int64)
        if np.unique(ids).size != n:
            raise ValueError("particle ids must be unique")
        fixed = per_particle(fixed, False, dtype=np.bool_)

        self.n = n
        self.tick_dt = p.dt_max / 2 ** (p.max_bin + 1)
        self.ticks_per_dtmax = 1 << (p.max_bin + 1)
        self.t0 = float(t0)
        self.tick = -1  # tick of the last evaluation (-1: none yet)
        self.tree = KDTree(n, p.leaf_size)
        self.n_evaluations = 0
        self.particle_updates = 0
        self.n_rebuilds = 0
        self.n_recollections = 0
        self.n_woken = 0
        self.timers = fresh_timers(p)
        self.sinks = (Sinks(p.sink_density, p.sink_radius, p.sink_eps())
                      if p.sink_density is not None else None)

        zeros3 = lambda: np.zeros((n, 3))  # noqa: E731
        self.id, self.mass, self.fixed, self.cs = ids, mass, fixed, cs
        self.x, self.v, self.u, self.alpha = x, v, u, alpha
        self.h = np.zeros(n)
        self.rho = np.zeros(n)
        self.divv = np.zeros(n)
        self.nneigh = np.zeros(n, dtype=np.int64)
        self.rho_excess = np.zeros(n)
        self.xb, self.kx, self.vb, self.kv = x.copy(), zeros3(), v.copy(), zeros3()
        self.ub, self.ku, self.alb, self.kal = u.copy(), np.zeros(n), alpha.copy(), np.zeros(n)
        self.tb = np.zeros(n, dtype=np.int64)
        self.th = np.zeros(n, dtype=np.int64)
        self.next_eval = np.zeros(n, dtype=np.int64)
        self.bin = np.zeros(n, dtype=np.int64)
        self.phase = np.zeros(n, dtype=np.int64)
        self.acc, self.xsph = zeros3(), zeros3()
        self.dudt, self.dalpha, self.mu_max = np.zeros(n), np.zeros(n), np.zeros(n)
        self.neighbour_bin = np.zeros(n, dtype=np.int64)
        self.status = np.zeros(n, dtype=np.int8)
        # the external field per unit mass: (a_x, a_y, a_z, torque_z) over the current step
        # (`_account_external`) and its time integral over the completed steps
        self.ext_rate, self.ext_impulse = np.zeros((n, 4)), np.zeros((n, 4))

        if h is not None:
            h = per_particle(h)
            if not (np.all(h > 0) and np.all(np.isfinite(h))):
                raise ValueError("smoothing lengths must be positive and finite")
        self.hb = h if h is not None else np.zeros(n)
        self._rebuild()
        if h is None:
            self.hb = self._estimate_h()
        self.h[:] = self.hb
        self.tree.refit(self.x, self.h)
        self.tree.mark_built()
        self.h_floor = p.h_min if p.h_min is not None else 1e-6 * float(self.hb.min())
        radius = self.box.max_search_radius()
        if 2.0 * SLACK * self.hb.max() >= radius:
            raise ValueError(f"the kernel support 2h = {2 * self.hb.max():.4g} is too large for the "
                             f"periodic box (must stay below {radius:.4g}/{SLACK})")

    # ------------------------------------------------------------------ bookkeeping
    @property
    def time(self):
        """Simulation time of the last evaluation (t0 before the first)."""
        return self.t0 + max(self.tick, 0) * self.tick_dt

    def time_of(self, tick):
        return self.t0 + tick * self.tick_dt

    def tick_of(self, t):
        ticks = (t - self.t0) / self.tick_dt
        nearest = round(ticks)
        if abs(ticks - nearest) > 1e-6 * max(1.0, abs(ticks)) or nearest % self.ticks_per_dtmax:
            raise ValueError(f"time {t} is not a multiple of dt_max = {self.params.dt_max} after "
                             f"t0 = {self.t0}")
        return int(nearest)

    def _rebuild(self):
        """Wrap periodic positions and sort the particles into a new tree."""
        kind, lo, hi = self.box.arrays()[:3]
        shifted = self.x.copy()
        if wrap_periodic(shifted, kind, lo, hi):
            shift = shifted - self.x
            self.x += shift
            self.xb += shift
        order = KDTree.build_order(self.x, self.params.leaf_size)
        for name in PER_PARTICLE:
            setattr(self, name, np.ascontiguousarray(getattr(self, name)[order]))
        self.n_rebuilds += 1

    def _estimate_h(self):
        """Initial h guess from the volume per particle of each tree leaf."""
        nd = self.params.ndim
        self.tree.refit(self.x, np.ones(self.n))
        h = np.empty(self.n)
        for c in range(self.tree.n_leaves):
            k = self.tree.first_leaf + c
            s, e = self.tree.start[k], self.tree.end[k]
            ext = self.tree.box_hi[k, :nd] - self.tree.box_lo[k, :nd]
            spacing = np.prod(ext) ** (1.0 / nd) / max(e - s, 1) ** (1.0 / nd)
            ext = ext + spacing
            vol = np.prod(ext)
            h[s:e] = self.params.hfact * (vol / (e - s)) ** (1.0 / nd) if vol > 0 else 0.0
        if not np.all(h > 0):
            h[:] = np.where(h > 0, h, h[h > 0].min() if np.any(h > 0) else 1.0)
        return h

    def _fail(self, tick, i, what):
        raise SimulationError(f"t = {self.time_of(tick):.6g}: particle {int(self.id[i])}: {what}")

    # ------------------------------------------------------------------ one evaluation
    def evaluate(self, tick):
        """Density, forces and integrator update of the particles due at `tick`."""
        p = self.params
        kind, lo, hi, signs, offsets = self.box.arrays()
        t_start = time.perf_counter()
        drift = predict(tick, self.tick_dt, p.ndim, self.xb, self.kx, self.vb, self.kv, self.ub,
                        self.ku, self.alb, self.kal, self.hb, self.divv, self.th, self.tb, self.x,
                        self.v, self.u, self.alpha, self.h, kind, lo, hi)
        sinks = self.sinks
        if sinks is not None:
            sinks.predict(tick, self.tick_dt)
        t_pred = time.perf_counter()

        tree = self.tree
        tree.refit(self.x, self.h)
        if tree.growth() > p.rebuild_growth or drift > 0.25 * tree.hmax[0]:
            self._rebuild()
            tree.refit(self.x, self.h)
            tree.mark_built()
            drift = 0.0
        active = self.next_eval == tick
        idx = np.flatnonzero(active)
        margin = drift
        leaves = np.unique(_leaf_index(idx, tree.start[tree.first_leaf:], tree.n_leaves))
        offs, slices = leaf_slices(leaves, SLACK, margin, *tree.arrays(), kind, lo, hi, signs,
                                   offsets)
        t_nb = time.perf_counter()

        h_pred = self.h[idx]
        density_pass(leaves, active, offs, slices, *tree.arrays(), self.x, self.v, self.mass,
                     self.h, self.rho, self.divv, self.nneigh, self.status, self.rho_excess,
                     signs, offsets, p.ndim, p.hfact, p.h_tolerance, p.min_neighbours)
        status = self.status[idx]
        wider = idx[status == NEED_WIDER]
        if wider.size:
            density_wider(wider, margin, self.x, self.v, self.mass, self.h, self.rho, self.divv,
                          self.nneigh, self.status, self.rho_excess, *tree.arrays(), kind, lo,
                          hi, signs, offsets, p.ndim, p.hfact, p.h_tolerance, p.min_neighbours)
            status = self.status[idx]
        if np.any(status != OK):
            self._fail(tick, idx[np.argmax(status != OK)], "smoothing-length iteration did "
                       "not converge (too few neighbours for hfact?)")
        inactive = np.flatnonzero(~active)
        density_from_h(inactive, self.mass, self.h, self.rho, self.rho_excess, p.ndim, p.hfact)
        self.hb[idx] = self.h[idx]
        self.th[idx] = tick
        t_dens = time.perf_counter()

        tree.refit(self.x, self.h, boxes=False)
        if 2.0 * SLACK * tree.hmax[0] >= self.box.max_search_radius():
            self._fail(tick, int(np.argmax(self.h)), f"h = {self.h.max():.4g} is too large for "
                       f"the periodic box")
        if np.any(self.h[idx] > SLACK * h_pred):
            # h outgrew the slack the candidate leaves were collected with: collect again
            offs, slices = leaf_slices(leaves, 1.0, margin, *tree.arrays(), kind, lo, hi, signs,
                                       offsets)
            self.n_recollections += 1
        t_nb2 = time.perf_counter()

        c = np.empty(self.n)
        p_over_rho2 = np.empty(self.n)
        eos_pass(self.rho, self.u, self.cs, self.divv, p.eos == "adiabatic", p.gamma,
                 p.pressure_switch, p.external_pressure, c, p_over_rho2)
        hinv, wnorm, gnorm = np.empty(self.n), np.empty(self.n), np.empty(self.n)
        kernel_norms(self.h, p.ndim, hinv, wnorm, gnorm)
        force_pass(leaves, active, offs, slices, *tree.arrays(), self.x, self.v, self.mass,
                   self.h, hinv, wnorm, gnorm, self.rho, c, p_over_rho2, self.alpha,
                   p.beta_fixed, self.bin, signs, offsets, p.xsph_epsilon, self.acc, self.dudt,
                   self.xsph, self.mu_max, self.neighbour_bin)
        t_hydro = time.perf_counter()
        has_sinks = sinks is not None and sinks.n > 0
        if p.gravitational_constant is not None and (idx.size or has_sinks):
            gtree = self._gravity_tree()
            if idx.size:
                g_acc, _, _ = gtree.gravity(p.gravity_theta, active, p.gravitational_constant)
                self.acc[idx] += g_acc[idx]
            if has_sinks:
                sink_pull(idx, self.x, gtree.eps, sinks.x, sinks.mass, sinks.eps(),
                          p.gravitational_constant, self.acc)
                self._move_sinks(tick, gtree)
        t_grav = time.perf_counter()
        acc_step = self.acc  # what the force criterion of the bins sees (rows idx are read)
        if self.external is not None and idx.size:
            if p.force_criterion == "hydro":
                acc_step = np.empty_like(self.acc)
                acc_step[idx] = self.acc[idx]
            xa = self.x[idx]
            ax, ay, az = self.external.acceleration(xa[:, 0], xa[:, 1], xa[:, 2],
                                                    self.time_of(tick))
            self._account_external(tick, idx, xa, ax, ay, az)
            self.acc[idx, 0] += ax
            self.acc[idx, 1] += ay
            self.acc[idx, 2] += az
        t_force = time.perf_counter()

        held = idx[self.fixed[idx]]
        self.acc[held] = 0.0
        acc_step[held] = 0.0
        self.dudt[held] = 0.0
        self.xsph[held] = 0.0
        if p.variable_alpha:
            alpha_rate(idx, self.alpha, self.divv, c, self.h, p.alpha_star, p.c1,
                       p.source_factor, self.dalpha)
        bad, code = first_bad(idx, self.acc, self.dudt, self.h, self.rho, self.u,
                              p.eos == "adiabatic", self.h_floor)
        if bad >= 0:
            self._fail(tick, bad, BAD_VALUE[code])
        self._advance(tick, idx, active, c, acc_step, leaves, offs, slices)
        if sinks is not None and idx.size:
            self._accrete_and_form(tick, idx)
        self.tick = tick
        self.n_evaluations += 1
        self.particle_updates += idx.size
        t_end = time.perf_counter()
        self.timers["neighbours"] += (t_nb - t_pred) + (t_nb2 - t_dens)
        self.timers["density"] += t_dens - t_nb
        self.timers["force"] += (t_force - t_nb2) - (t_grav - t_hydro)
        if p.gravitational_constant is not None:
            self.timers["gravity"] += t_grav - t_hydro
        self.timers["integrate"] += (t_pred - t_start) + (t_end - t_force)
        return idx.size

    def _gravity_tree(self):
        """The self-gravity tree of the current positions, softened by h or the fixed
        `gravity_softening`: a tree of its own, with leaves of 8 (`GravityTree`; on the
        engine's kd-tree, leaves of 32, a disk step took 5-20% longer with the walk per particle
        of benchmarks/2026-12-24-sinks)."""
        return gravity_tree.GravityTree(self.x, self.mass, self._softening())

    def _softening(self):
        """Each particle's gravitational softening: its h, or the fixed `gravity_softening`."""
        eps = self.params.gravity_softening
        return self.h if eps is None else np.full(self.n, eps)

    def _move_sinks(self, tick, gtree):
        """The sinks' accelerations at `tick` (the gas by the tree `gtree`, one another, the
        external field) and their velocity Verlet kick (`Sinks.kick`)."""
        p = self.params
        s = self.sinks
        acc, _ = gtree.at_points(s.x, s.eps(), p.gravity_theta, p.gravitational_constant)
        # sink on sink (a sink's own term is zero: it sits at distance 0)
        sink_pull(np.arange(s.n), s.x, s.eps(), s.x, s.mass, s.eps(), p.gravitational_constant,
                  acc)
        rate = np.zeros((s.n, 4))
        if self.external is not None:
            ax, ay, az = self.external.acceleration(s.x[:, 0], s.x[:, 1], s.x[:, 2],
                                                    self.time_of(tick))
            rate = np.column_stack((ax, ay, az, s.x[:, 0] * ay - s.x[:, 1] * ax))
            acc += rate[:, :3]
        s.kick(tick, self.tick_dt, acc, rate, self.ticks_per_dtmax, p.force_factor, p.max_bin)

    def _accrete_and_form(self, tick, idx):
        """Accretion onto the sinks, then new sinks, among the gas particles `idx` whose step
        ends at `tick` (`sinks`, BBP95); the gas taken leaves the particle arrays."""
        p = self.params
        s = self.sinks
        g = p.gravitational_constant
        taken = np.zeros(self.n, dtype=np.bool_)
        gas, to = s.accretion_targets(idx, self.x, self.v, g)
        for k in np.unique(to):
            members = gas[to == k]
            s.accrete(k, members, self.x, self.v, self.mass, self.acc, self.ext_rate)
            taken[members] = True
        dense = idx[(self.rho[idx] > s.density) & (self.divv[idx] < 0.0) & ~taken[idx]]
        if dense.size:
            self.tree.refit(self.x, self.h)  # the boxes `within` walks, at these positions
            soft = self._softening()
            u_th = self.u if p.eos == "adiabatic" else 1.5 * self.cs ** 2
            for i in dense[np.argsort(-self.rho[dense], kind="stable")]:
                if taken[i] or (s.n and np.min(np.sum((s.x - self.x[i]) ** 2, axis=1))
                                < s.radius ** 2):
                    continue
                members = within(self.x, self.x[i], s.radius, *self.tree.arrays())
                members = members[~taken[members]]
                if forms_sink(*group_energies(members, self.x, self.v, self.mass, soft, u_th,
                                              g)):
                    s.form(s.n_formed, self.time_of(tick), members, self.x, self.v, self.mass,
                           self.acc, self.ext_rate)
                    taken[members] = True
                    log.info("t = %.6g: sink %d formed from %d gas particles", self.time_of(tick),
                             s.n_formed - 1, members.size)
        if taken.any():
            s.rebase(tick)  # the sinks' state now (already kicked to `tick`, if any were)
            s.schedule(tick, self.tick_dt, self.ticks_per_dtmax, p.force_factor, p.max_bin)
            s.gas_impulse += (self.mass[taken, None] * self.ext_impulse[taken]).sum(axis=0)
            self._remove(~taken)

    def _remove(self, keep):
        """Drop the gas particles not in `keep` (taken by sinks) and sort the rest anew."""
        for name in PER_PARTICLE:
            setattr(self, name, np.ascontiguousarray(getattr(self, name)[keep]))
        self.n = int(keep.sum())
        if self.n < 2:
            raise SimulationError(f"t = {self.time:.6g}: the sinks took all but {self.n} gas "
                                  f"particles")
        self.tree = KDTree(self.n, self.params.leaf_size)
        self._rebuild()
        self.tree.refit(self.x, self.h)
        self.tree.mark_built()

    def _account_external(self, tick, idx, xa, ax, ay, az):
        """Add to `ext_impulse` what the external field gave, per unit mass, to the particles
        whose step ends at `tick`: momentum and torque_z times the step, the rate taken as the
        mean of the step's two ends for leapfrog (exact for L_z: a kick-drift-kick step changes
        x × v by dt (x0 × a0 + x1 × a1) / 2, when it drifts at the half-kicked velocity, i.e.
        without XSPH and not woken) and at its midpoint for RK2 (second order)."""
        rate = np.column_stack((ax, ay, az, xa[:, 0] * ay - xa[:, 1] * ax))
        rate[self.fixed[idx]] = 0.0
        dt = (tick - self.tb[idx]) * self.tick_dt  # the step that ends now (0 at the start)
        if self.params.integrator == "rk2":
            ending = self.phase[idx] == 0
            done = idx[ending]
            self.ext_impulse[done] += dt[ending, None] * self.ext_rate[done]
            self.ext_rate[idx[~ending]] = rate[~ending]
        else:
            self.ext_impulse[idx] += 0.5 * dt[:, None] * (self.ext_rate[idx] + rate)
            self.ext_rate[idx] = rate

    def _advance(self, tick, idx, active, c, acc_step, leaves, offs, slices):
        """Choose new bins for the particles starting a step among the active ones (`idx`, the
        mask `active`; the force criterion on `acc_step`), wake their neighbours on much longer
        steps (the candidate lists `leaves`, `offs`, `slices` of this evaluation), then apply
        the integrator update."""
        p = self.params
        if p.integrator == "rk2":
            starting = idx[self.phase[idx] == 0]
        else:
            starting = idx
        if starting.size:
            wanted = np.empty(self.n, dtype=np.int64)
            choose_bins(starting, self.h, c, self.divv, self.alpha, p.beta_fixed, self.mu_max,
                        acc_step, self.neighbour_bin, p.courant,
                        p.signal_speed == "monaghan1989", p.force_factor, p.dt_max,
                        p.max_bin, p.limiter_levels, wanted)
            w = wanted[starting]
            if np.any(w < 0):
                self._fail(tick, starting[np.argmax(w < 0)], f"timestep below the floor "
                           f"dt_max/2^{p.max_bin} = {p.dt_max / 2 ** p.max_bin:.3g}")
            global_bin = int(w.max()) if p.timestepping == "global" else -1
            set_bins(starting, tick, self.ticks_per_dtmax, wanted, self.bin, global_bin)
            if p.wake_up and p.timestepping == "individual":
                kind, lo, hi, signs, offsets = self.box.arrays()
                wake = np.full(self.n, -1, dtype=np.int64)
                wake_requests(leaves, offs, slices, self.tree.depth, self.tree.start,
                              self.tree.end, active, self.bin, self.x, self.h, signs, offsets,
                              p.limiter_levels, wake)
                self.n_woken += wake_up(wake, tick, self.tick_dt, self.ticks_per_dtmax,
                                        p.integrator == "rk2", self.bin, self.phase, self.x,
                                        self.xb, self.kx, self.vb, self.kv, self.xsph, self.tb,
                                        self.next_eval)
        if p.integrator == "rk2":
            rk2_update(idx, tick, self.ticks_per_dtmax, self.bin, self.phase, self.x, self.v,
                       self.u, self.alpha, self.xb, self.kx, self.vb, self.kv, self.ub, self.ku,
                       self.alb, self.kal, self.acc, self.dudt, self.dalpha, self.xsph, self.tb,
                       self.next_eval)
        else:
            leapfrog_update(idx, tick, self.tick_dt, self.ticks_per_dtmax, self.bin, self.x,
                            self.v, self.u, self.alpha, self.xb, self.kx, self.vb, self.kv,
                            self.ub, self.ku, self.alb, self.kal, self.acc, self.dudt,
                            self.dalpha, self.xsph, self.tb, self.next_eval)

    # ------------------------------------------------------------------ running
    def advance_to(self, t, progress=None, on_sync=None):
        """Integrate until time `t` (a multiple of dt_max after t0), ending with an evaluation.

        `progress(t_now)` is called after every evaluation, `on_sync(sim)` at every sync point
        (all particles at the same time).
        """
        target = self.tick_of(t)
        if target < self.tick:
            raise ValueError(f"cannot go back from t = {self.time} to t = {t}")
        if target == self.tick:
            return
        while True:
            tick = int(self.next_eval.min())
            if self.sinks is not None:
                tick = min(tick, int(self.sinks.next_due))
            if tick > target:
                raise AssertionError("a timestep crossed an output time")
            self.evaluate(tick)
            if progress is not None:
                progress(self.time_of(tick))
            if tick % self.ticks_per_dtmax == 0 and on_sync is not None:
                on_sync(self)
            if tick == target:
                return

    # ------------------------------------------------------------------ diagnostics
    def sorted_by_id(self):
        """Permutation that puts the particle arrays in id order."""
        return np.argsort(self.id, kind="stable")

    def total_mass(self):
        """Gas plus sinks, summed exactly (math.fsum)."""
        sink = self.sinks.mass if self.sinks is not None else []
        return math.fsum(np.concatenate([self.mass, sink]))

    def total_momentum(self):
        """Of the gas and the sinks."""
        p = (self.mass[:, None] * self.v).sum(axis=0)
        return p + self.sinks.momentum() if self.sinks is not None else p

    def external_impulse(self):
        """Momentum (3) and L_z given to the gas (and sinks) by the external field over the
        completed steps (all of them at a sync point): what the totals may change by
        physically."""
        impulse = (self.mass[:, None] * self.ext_impulse).sum(axis=0)
        if self.sinks is not None:
            impulse = impulse + self.sinks.ext_impulse + self.sinks.gas_impulse
        return impulse

    def total_energy(self):
        """Kinetic + thermal (+ external potential if it has `phi`, + the self-gravity's,
        1/2 sum m phi by the run's tree) energy, the sinks' kinetic and potential energy
        included."""
        e = 0.5 * np.sum(self.mass * np.sum(self.v ** 2, axis=1)) + np.sum(self.mass * self.u)
        p = self.params
        s = self.sinks
        if p.gravitational_constant is not None:
            gtree = self._gravity_tree()
            _, phi, _ = gtree.gravity(p.gravity_theta, g=p.gravitational_constant)
            e += 0.5 * np.sum(self.mass * phi)
            if s is not None and s.n:
                e += s.kinetic_energy() + sum(sink_potential(
                    self.x, gtree.eps, self.mass, s.x, s.mass, s.eps(), p.gravitational_constant))
        if self.external is not None and hasattr(self.external, "phi"):
            e += np.sum(self.mass * self.external.phi(self.x[:, 0], self.x[:, 1], self.x[:, 2],
                                                      self.time))
            if s is not None and s.n:
                e += np.sum(s.mass * self.external.phi(s.x[:, 0], s.x[:, 1], s.x[:, 2],
                                                       self.time))
        return e

    def neighbour_stats(self):
        """Min, mean, max and standard deviation of the neighbour counts (self excluded)."""
        nn = self.nneigh
        return {"min": int(nn.min()), "mean": float(nn.mean()), "max": int(nn.max()),
                "std": float(nn.std())}

    def bin_histogram(self):
        return np.bincount(self.bin, minlength=self.params.max_bin + 1)

    # ------------------------------------------------------------------ checkpoints
    def state(self):
        """Everything needed to continue the run bit for bit (arrays stay in tree order)."""
        arrays = {name: getattr(self, name) for name in PER_PARTICLE}
        arrays["tree_diagonals_at_build"] = self.tree.diagonals_at_build
        attrs = {"t0": self.t0, "tick": self.tick, "n_evaluations": self.n_evaluations,
                 "particle_updates": self.particle_updates, "n_rebuilds": self.n_rebuilds,
                 "n_recollections": self.n_recollections, "n_woken": self.n_woken,
                 "h_floor": self.h_floor}
        if self.sinks is not None:
            sink_arrays, sink_attrs = self.sinks.state()
            arrays.update(sink_arrays)
            attrs.update(sink_attrs)
        return arrays, attrs

    def save_checkpoint(self, path, extra_attrs=None):
        """Write the full state to an HDF5 checkpoint (atomically); returns the path."""
        arrays, attrs = self.state()
        attrs.update(extra_attrs or {})
        attrs["sph_parameters"] = yaml.safe_dump(self.params.as_dict())
        attrs["box"] = yaml.safe_dump(self.box.as_dict())
        return write_checkpoint(path, arrays, attrs)

    @classmethod
    def load_checkpoint(cls, path, external=None):
        """Continue a run from `save_checkpoint` output (the external force is not stored)."""
        arrays, attrs = read_checkpoint(path)
        try:
            params = SPHParameters.from_dict(yaml.safe_load(attrs["sph_parameters"]))
            box_d = yaml.safe_load(attrs["box"])
            box = Box(tuple(box_d["kinds"]), tuple(box_d["lo"]), tuple(box_d["hi"]))
            missing = [name for name in (*PER_PARTICLE, "tree_diagonals_at_build")
                       if name not in arrays
                       and name not in SINCE_EXTERNAL_BOOKKEEPING + SINCE_NEIGHBOUR_FLOOR]
        except (KeyError, ValueError, TypeError, yaml.YAMLError) as exc:
            raise InputError(f"{path} is not a galsph checkpoint ({exc})") from None
        if missing:
            raise InputError(f"{path} is not a galsph checkpoint (no {', '.join(missing)})")
        return cls.from_state(arrays, attrs, params, box, external)

    @classmethod
    def from_state(cls, arrays, attrs, params, box, external=None):
        """Rebuild a Simulation from `state()` output (e.g. read back from a checkpoint)."""
        sim = cls.__new__(cls)
        sim.params = params
        sim.box = box
        sim.external = external
        sim.n = arrays["x"].shape[0]
        sim.tick_dt = params.dt_max / 2 ** (params.max_bin + 1)
        sim.ticks_per_dtmax = 1 << (params.max_bin + 1)
        sim.t0 = float(attrs["t0"])
        sim.tick = int(attrs["tick"])
        sim.n_evaluations = int(attrs["n_evaluations"])
        sim.particle_updates = int(attrs["particle_updates"])
        sim.n_rebuilds = int(attrs["n_rebuilds"])
        sim.n_recollections = int(attrs["n_recollections"])
        sim.n_woken = int(attrs.get("n_woken", 0))  # checkpoints from before the wake-up
        sim.h_floor = float(attrs["h_floor"])
        sim.timers = fresh_timers(params)
        for name in SINCE_EXTERNAL_BOOKKEEPING:
            arrays.setdefault(name, np.zeros((sim.n, 4)))
        for name in SINCE_NEIGHBOUR_FLOOR:
            arrays.setdefault(name, np.zeros(sim.n))
        for name in PER_PARTICLE:
            setattr(sim, name, np.ascontiguousarray(arrays[name]))
        sim.sinks = (Sinks.from_state(params, arrays, attrs) if params.sink_density is not None
                     else None)
        sim.tree = KDTree(sim.n, params.leaf_size)
        sim.tree.diagonals_at_build = np.asarray(arrays["tree_diagonals_at_build"])
        return sim


@njit(cache=True, error_model="numpy")
def _leaf_index(idx, leaf_starts, n_leaves):
    """Leaf number of each listed particle (leaves are contiguous, in order)."""
    out = np.empty(idx.shape[0], dtype=np.int64)
    for k in range(idx.shape[0]):
        out[k] = np.searchsorted(leaf_starts[:n_leaves], idx[k], side="right") - 1
    return out
