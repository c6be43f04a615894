"""Sink particles (Bate, Bonnell & Price 1995, "BBP95"): gas that collapses below the resolution
is replaced by point masses that go on accreting what falls onto them, so a self-gravitating run
keeps going where its timesteps would otherwise shrink without end.

Formation (BBP95 Section 2.2.2).  At each evaluation the gas particles whose step ends there are
tried, densest first; particle i becomes a sink when
  1. rho_i > rho_sink (`SPHParameters.sink_density`),
  2. it lies outside the accretion radius r_acc (`sink_radius`) of every sink,
  3. its flow converges, div v_i < 0, and
  4. the gas within r_acc of it (the group, the particle included), in the group's
     centre-of-mass frame, is bound and collapsing: alpha = E_th/|E_grav| <= 1/2 (thermal support
     alone cannot stop it), alpha + beta <= 1 (beta = E_rot/|E_grav|, E_rot the kinetic energy
     of the motion about the centre of mass perpendicular to the radius) and
     E_kin + E_th + E_grav < 0.  E_th is sum m u (adiabatic) or sum 3/2 m c_s^2 (isothermal, as
     BBP95), E_grav the group's softened self-energy by direct summation.
BBP95's fifth test, div a < 0, is left out: with 1-4 a group with div a > 0 is rare, and the
gas it would keep is accreted by the first sink near it.  The group becomes one sink: its mass,
centre of mass, mean velocity, and its angular momentum about the centre of mass as the sink's
spin.

Accretion (BBP95 Section 2.2.3).  A gas particle whose step ends inside r_acc of a sink is
accreted by it when it is bound to it, 1/2 |dv|^2 < G M / |dr|, and its specific angular momentum
|dr x dv| is below that of a circular orbit at r_acc, sqrt(G M r_acc); inside the radii of two
sinks it goes to the one it is bound to most.  Mass, momentum and angular momentum (the sinks'
orbital plus their spin) are conserved to round-off: the sink moves to the centre of mass.

Motion.  Sinks feel the gas (through the gravity tree), one another and the external field, and
pull the gas, all softened by the M4 kernel of length `sink_softening` (default r_acc/2, so
Newtonian beyond r_acc) against the gas's h, as in `galsph.gravity.softening`.  All sinks move
together by velocity Verlet, x = x_b + dt v_b + dt^2/2 a_b, v = v_b + dt/2 (a_b + a): at every
evaluation of the gas, and at least as often as the force criterion f sqrt(eps/|a|) asks of the
most accelerated sink (evaluations are then made for the sinks alone).
"""
import numpy as np
from numba import njit, prange

from ..gravity.direct import pair_sum
from ..gravity.softening import pair_terms
from .neighbours import SLICE_COLS, walk

NEVER = np.iinfo(np.int64).max  # next_due while there is no sink
# per-sink arrays, in the order they are checkpointed (prefixed "sink_")
SINK_ARRAYS = ("id", "mass", "x", "v", "a", "xb", "vb", "ab", "spin", "t_form", "n_accreted",
               "ext_rate")


@njit(cache=True, error_model="numpy", parallel=True)
def sink_pull(idx, x, h, sx, sm, seps, g, acc):
    """acc[i] += the sinks' softened pull on each listed gas particle i."""
    for k in prange(idx.shape[0]):
        i = idx[k]
        ax, ay, az, _ = pair_sum(sx, sm, seps, x[i, 0], x[i, 1], x[i, 2], h[i], -1, 0,
                                 sx.shape[0])
        acc[i, 0] += g * ax
        acc[i, 1] += g * ay
        acc[i, 2] += g * az


@njit(cache=True, error_model="numpy")
def sink_potential(x, h, m, sx, sm, seps, g):
    """(sum over gas of m_i phi_sinks(x_i), 1/2 sum over sink pairs): the sinks' potential
    energy with the gas and among themselves."""
    e_gas = 0.0
    for i in range(x.shape[0]):
        e_gas += m[i] * g * pair_sum(sx, sm, seps, x[i, 0], x[i, 1], x[i, 2], h[i], -1, 0,
                                     sx.shape[0])[3]
    e_sinks = 0.0
    for s in range(sx.shape[0]):
        e_sinks += 0.5 * sm[s] * g * pair_sum(sx, sm, seps, sx[s, 0], sx[s, 1], sx[s, 2],
                                              seps[s], s, 0, sx.shape[0])[3]
    return e_gas, e_sinks


@njit(cache=True, error_model="numpy", parallel=True)
def _accretion_choice(idx, x, v, sx, sv, sm, radius, g):
    """For each listed gas particle, the sink that accretes it (-1: none): inside the radius,
    bound (1/2 |dv|^2 < G M / |dr|), with |dr x dv|^2 < G M r_acc, the most bound of those."""
    out = np.full(idx.shape[0], -1, dtype=np.int64)
    for k in prange(idx.shape[0]):
        i = idx[k]
        best = 0.0  # bound: energy < 0
        for s in range(sx.shape[0]):
            dx = x[i, 0] - sx[s, 0]
            dy = x[i, 1] - sx[s, 1]
            dz = x[i, 2] - sx[s, 2]
            r2 = dx * dx + dy * dy + dz * dz
            if not r2 < radius * radius:
                continue
            ux = v[i, 0] - sv[s, 0]
            uy = v[i, 1] - sv[s, 1]
            uz = v[i, 2] - sv[s, 2]
            energy = 0.5 * (ux * ux + uy * uy + uz * uz) - g * sm[s] / r2 ** 0.5
            jx = dy * uz - dz * uy
            jy = dz * ux - dx * uz
            jz = dx * uy - dy * ux
            if energy < best and jx * jx + jy * jy + jz * jz < g * sm[s] * radius:
                best = energy
                out[k] = s
    return out


@njit(cache=True, error_model="numpy")
def within(x, centre, radius, depth, start, end, box_lo, box_hi, hmax):
    """Indices of the particles within `radius` of `centre`, in index order, found through the
    engine's kd-tree (`neighbours.KDTree.arrays()`; its boxes must bound the positions `x`):
    the leaves a walk keeps are in index order, and only their particles are tested."""
    out = np.empty((64, SLICE_COLS), dtype=np.int64)
    stack = np.empty(2 * depth + 4, dtype=np.int64)
    nleaf = walk(centre, centre, radius, False, 0, depth, start, end, box_lo, box_hi, hmax, out,
                 0, stack)
    while nleaf < 0:
        out = np.empty((2 * out.shape[0], SLICE_COLS), dtype=np.int64)
        nleaf = walk(centre, centre, radius, False, 0, depth, start, end, box_lo, box_hi, hmax,
                     out, 0, stack)
    r2 = radius * radius
    total = 0
    for r in range(nleaf):
        total += end[out[r, 0]] - start[out[r, 0]]
    found = np.empty(total, dtype=np.int64)
    n = 0
    for r in range(nleaf):
        for i in range(start[out[r, 0]], end[out[r, 0]]):
            d2 = 0.0
            for a in range(3):
                d = x[i, a] - centre[a]
                d2 += d * d
            if d2 < r2:
                found[n] = i
                n += 1
    return found[:n]


@njit(cache=True, error_model="numpy")
def group_energies(members, x, v, m, h, u_thermal, g):
    """(E_kin, E_th, E_rot, E_grav) of the listed particles in their centre-of-mass frame
    (E_grav by softened direct summation over the pairs, with their h)."""
    mt = 0.0
    xc = np.zeros(3)
    vc = np.zeros(3)
    for i in members:
        mt += m[i]
        for a in range(3):
            xc[a] += m[i] * x[i, a]
            vc[a] += m[i] * v[i, a]
    xc /= mt
    vc /= mt
    e_kin = 0.0
    e_th = 0.0
    e_rot = 0.0
    for i in members:
        r = x[i] - xc
        w = v[i] - vc
        e_kin += 0.5 * m[i] * (w[0] ** 2 + w[1] ** 2 + w[2] ** 2)
        e_th += m[i] * u_thermal[i]
        r2 = r[0] ** 2 + r[1] ** 2 + r[2] ** 2
        if r2 > 0.0:
            lx = r[1] * w[2] - r[2] * w[1]
            ly = r[2] * w[0] - r[0] * w[2]
            lz = r[0] * w[1] - r[1] * w[0]
            e_rot += 0.5 * m[i] * (lx * lx + ly * ly + lz * lz) / r2
    e_grav = 0.0
    nm = members.shape[0]
    for p in range(nm):
        i = members[p]
        for q in range(p + 1, nm):
            j = members[q]
            d2 = 0.0
            for a in range(3):
                d2 += (x[i, a] - x[j, a]) ** 2
            e_grav += g * m[i] * m[j] * pair_terms(d2, h[i], h[j])[1]
    return e_kin, e_th, e_rot, e_grav


def _merge(m, x, v, acc, rate, spin):
    """(mass, centre of mass, its velocity, mean acceleration, spin, mean ext_rate) of bodies
    merged into one: the spin is `spin` plus their angular momentum about the centre of mass,
    so that mass, momentum and angular momentum are conserved."""
    mt = m.sum()
    xc = (m[:, None] * x).sum(0) / mt
    vc = (m[:, None] * v).sum(0) / mt
    spin = spin + (m[:, None] * np.cross(x - xc, v - vc)).sum(0)
    return (mt, xc, vc, (m[:, None] * acc).sum(0) / mt, spin,
            (m[:, None] * rate).sum(0) / mt)


def failed_energy_test(e_kin, e_th, e_rot, e_grav):
    """The first of BBP95's energy tests (criterion 4 of the module docstring) that a group with
    these energies fails: "bound" (E_grav < 0), "alpha", "alpha+beta" or "energy"; "" if it
    passes them all."""
    if not e_grav < 0.0:
        return "bound"
    alpha = e_th / -e_grav
    beta = e_rot / -e_grav
    if not alpha <= 0.5:
        return "alpha"
    if not alpha + beta <= 1.0:
        return "alpha+beta"
    if not e_kin + e_th + e_grav < 0.0:
        return "energy"
    return ""


def forms_sink(e_kin, e_th, e_rot, e_grav):
    """Whether a group with these energies passes BBP95's energy tests (`failed_energy_test`)."""
    return failed_energy_test(e_kin, e_th, e_rot, e_grav) == ""


class Sinks:
    """The sink particles of a run: arrays of length S (sink_* in checkpoints and snapshots).

    x, v: position and velocity now; a: the acceleration at the last update; xb, vb, ab, tb: the
    state of that update, from which positions are predicted; spin: angular momentum about the
    sink's centre (Msun kpc km/s in disk units); t_form: the time it formed; n_accreted: gas
    particles it holds; ext_rate: (a_ext, torque_z) per unit mass at the last update.
    `ext_impulse` (4,): what the external field gave the sinks (momentum, L_z), and
    `gas_impulse` (4,) what it had given the gas particles they took, before they were taken.
    """

    def __init__(self, density, radius, softening):
        self.density = float(density)
        self.radius = float(radius)
        self.softening = float(softening)
        self.id = np.zeros(0, dtype=np.int64)
        self.n_accreted = np.zeros(0, dtype=np.int64)
        self.mass = np.zeros(0)
        self.t_form = np.zeros(0)
        self.x, self.v, self.a, self.xb, self.vb, self.ab, self.spin = (
            np.zeros((0, 3)) for _ in range(7))
        self.ext_rate = np.zeros((0, 4))
        self.tb = 0
        self.next_due = NEVER
        self.n_formed = 0
        self.ext_impulse = np.zeros(4)
        self.gas_impulse = np.zeros(4)

    @property
    def n(self):
        return self.id.shape[0]

    def eps(self):
        return np.full(self.n, self.softening)

    # ------------------------------------------------------------------ motion
    def predict(self, tick, tick_dt):
        """Positions at `tick` from the last update (the velocities follow in `kick`, which
        comes at every evaluation)."""
        dt = (tick - self.tb) * tick_dt
        self.x = self.xb + dt * self.vb + 0.5 * dt * dt * self.ab

    def kick(self, tick, tick_dt, acc, ext_rate, ticks_per_dtmax, force_factor, max_bin):
        """Close the step at `tick` with the new accelerations `acc` (external field included,
        its part `ext_rate` as (a, torque_z) per unit mass) and set when the sinks are next due:
        within f sqrt(eps/|a|) of the most accelerated one, on a step that divides `tick`."""
        dt = (tick - self.tb) * tick_dt
        self.v = self.vb + 0.5 * dt * (self.ab + acc)
        self.ext_impulse += 0.5 * dt * (self.mass[:, None] * (self.ext_rate + ext_rate)).sum(0)
        self.a = acc
        self.ext_rate = ext_rate
        self.rebase(tick)
        self.schedule(tick, tick_dt, ticks_per_dtmax, force_factor, max_bin)

    def schedule(self, tick, tick_dt, ticks_per_dtmax, force_factor, max_bin):
        """Set when the sinks are next due: within f sqrt(eps/|a|) of the most accelerated one,
        on a step that divides `tick` (so that every sync point is met)."""
        amax = float(np.sqrt((self.a ** 2).sum(1)).max()) if self.n else 0.0
        length = ticks_per_dtmax
        if amax > 0.0:
            want = force_factor * np.sqrt(self.softening / amax) / tick_dt
            if want < ticks_per_dtmax:
                length = ticks_per_dtmax >> min(max_bin, int(np.ceil(
                    np.log2(ticks_per_dtmax / want))))
        while tick % length:
            length //= 2
        self.next_due = tick + length if self.n else NEVER

    def rebase(self, tick):
        """Make the state now the base of the next prediction."""
        self.xb = self.x.copy()
        self.vb = self.v.copy()
        self.ab = self.a.copy()
        self.tb = tick

    # ------------------------------------------------------------------ accretion
    def accretion_targets(self, idx, x, v, g):
        """(gas indices, sink of each) among the listed particles that the sinks accrete."""
        choice = _accretion_choice(idx, x, v, self.x, self.v, self.mass, self.radius, g)
        take = np.flatnonzero(choice >= 0)
        return idx[take], choice[take]

    def accrete(self, s, members, x, v, m, acc, ext_rate):
        """Add the gas particles `members` to sink s."""
        merged = _merge(np.append(m[members], self.mass[s]), np.vstack([x[members], self.x[s]]),
                        np.vstack([v[members], self.v[s]]), np.vstack([acc[members], self.a[s]]),
                        np.vstack([ext_rate[members], self.ext_rate[s]]), self.spin[s])
        self.mass[s], self.x[s], self.v[s], self.a[s], self.spin[s], self.ext_rate[s] = merged
        self.n_accreted[s] += members.size

    def form(self, sink_id, t_form, members, x, v, m, acc, ext_rate):
        """Make the gas particles `members` a new sink."""
        mt, xc, vc, a, spin, rate = _merge(m[members], x[members], v[members], acc[members],
                                           ext_rate[members], np.zeros(3))
        self.id = np.append(self.id, sink_id)
        self.mass = np.append(self.mass, mt)
        for name, value in (("x", xc), ("v", vc), ("a", a), ("spin", spin), ("ext_rate", rate)):
            setattr(self, name, np.vstack([getattr(self, name), value[None]]))
        self.t_form = np.append(self.t_form, t_form)
        self.n_accreted = np.append(self.n_accreted, members.size)
        self.n_formed += 1

    # ------------------------------------------------------------------ totals
    def momentum(self):
        return (self.mass[:, None] * self.v).sum(0)

    def angular_momentum_z(self):
        """Orbital plus spin L_z of the sinks."""
        return float(np.sum(self.mass * (self.x[:, 0] * self.v[:, 1] - self.x[:, 1] * self.v[:, 0])
                            + self.spin[:, 2]))

    def kinetic_energy(self):
        return 0.5 * float(np.sum(self.mass * (self.v ** 2).sum(1)))

    # ------------------------------------------------------------------ checkpoints
    def state(self):
        arrays = {f"sink_{name}": getattr(self, name) for name in SINK_ARRAYS}
        arrays["sink_ext_impulse"] = self.ext_impulse
        arrays["sink_gas_impulse"] = self.gas_impulse
        attrs = {"sink_tb": self.tb, "sink_next_due": self.next_due,
                 "sink_n_formed": self.n_formed}
        return arrays, attrs

    @classmethod
    def from_state(cls, params, arrays, attrs):
        sinks = cls(params.sink_density, params.sink_radius, params.sink_eps())
        for name in SINK_ARRAYS:
            setattr(sinks, name, np.ascontiguousarray(arrays[f"sink_{name}"]))
        sinks.ext_impulse = np.array(arrays["sink_ext_impulse"], dtype=np.float64)
        sinks.gas_impulse = np.array(arrays["sink_gas_impulse"], dtype=np.float64)
        sinks.tb = int(attrs["sink_tb"])
        sinks.next_due = int(attrs["sink_next_due"])
        sinks.n_formed = int(attrs["sink_n_formed"])
        return sinks
