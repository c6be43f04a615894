"""Test-particle orbits in a `GalacticPotential`: kick-drift-kick leapfrog, no pressure.

Used for the test-particle settling of thesis Section 4.5 (Fig 4.2). Particles do not interact,
so each one is integrated over all its steps independently (numba, parallel over particles).
Positions in kpc, velocities in km/s, times in Myr.

For a pattern turning rigidly at angular velocity -Omega_p z-hat (clockwise), the Jacobi integral
E_J = v^2/2 + phi(x, t) + Omega_p L_z, L_z = x v_y - y v_x, is conserved along each orbit;
`jacobi_integral` computes it, as a check of the integration and of the potential.
"""
import math

import numpy as np
from numba import njit, prange

from .. import units
from .galactic import point_acc


SWITCH_ON_LAWS = ("linear", "quintic")


@njit(cache=True)
def switch_on(s, law):
    """The spiral's amplitude at the fraction s of its switch-on (clipped to [0, 1]).

    law 0, linear: s. law 1, quintic: Dehnen's (2000, AJ 119, 800, eq 4) smooth switch
    3/16 xi^5 - 5/8 xi^3 + 15/16 xi + 1/2, xi = 2 s - 1, whose first and second derivatives
    vanish at both ends, so that the switch-on leaves almost no free epicycles.
    """
    s = min(max(s, 0.0), 1.0)
    if law == 0:
        return s
    xi = 2.0 * s - 1.0
    return xi * (xi * xi * (0.1875 * xi * xi - 0.625) + 0.9375) + 0.5


@njit(cache=True)
def _ramped_acc(px, py, pz, t, ramp_start, ramp_time, law, flags, disk_p, halo_p, spiral_p,
                cn):
    """Acceleration with the spiral's amplitude rising from 0 at ramp_start to 1 at
    ramp_start + ramp_time by `switch_on` law `law` (full strength if ramp_time <= 0)."""
    ax, ay, az = point_acc(px, py, pz, t, flags[:3], disk_p, halo_p, spiral_p, cn)
    if flags[2] and ramp_time > 0.0:
        scale = switch_on((t - ramp_start) / ramp_time, law)
        sx, sy, sz = point_acc(px, py, pz, t, flags[3:], disk_p, halo_p, spiral_p, cn)
        ax += (scale - 1.0) * sx
        ay += (scale - 1.0) * sy
        az += (scale - 1.0) * sz
    return ax, ay, az


@njit(cache=True, parallel=True)
def _leapfrog(x, y, z, vx, vy, vz, t0, dt, nsteps, kick, ramp_start, ramp_time, law, flags,
              disk_p, halo_p, spiral_p, cn):
    """Advance every particle `nsteps` KDK steps of `dt` Myr from time t0 (in place).

    flags[:3] switch disk, halo and spiral on; flags[3:] select the spiral alone (for the ramp).
    """
    for i in prange(x.shape[0]):
        px, py, pz = x[i], y[i], z[i]
        ux, uy, uz = vx[i], vy[i], vz[i]
        t = t0
        ax, ay, az = _ramped_acc(px, py, pz, t, ramp_start, ramp_time, law, flags, disk_p,
                                 halo_p, spiral_p, cn)
        for _ in range(nsteps):
            ux += 0.5 * kick * ax
            uy += 0.5 * kick * ay
            uz += 0.5 * kick * az
            px += kick * ux
            py += kick * uy
            pz += kick * uz
            t += dt
            ax, ay, az = _ramped_acc(px, py, pz, t, ramp_start, ramp_time, law, flags,
                                     disk_p, halo_p, spiral_p, cn)
            ux += 0.5 * kick * ax
            uy += 0.5 * kick * ay
            uz += 0.5 * kick * az
        x[i], y[i], z[i] = px, py, pz
        vx[i], vy[i], vz[i] = ux, uy, uz


def integrate_orbits(potential, pos, vel, t0, t1, dt, progress=None, chunks=50,
                     spiral_ramp=0.0, switch_on_law="linear"):
    """Positions and velocities at t1 (Myr) of test particles at `pos`, `vel` (N, 3) at t0.

    Fixed steps of at most `dt` Myr (the interval is split into a whole number of equal steps);
    t1 may be before t0 (the steps are then negative). With `spiral_ramp` > 0 (Myr) the spiral
    grows from zero at t0 to full strength at t0 + spiral_ramp, by `switch_on_law` (one of
    SWITCH_ON_LAWS; see `switch_on`). `progress(t)` is called
    between chunks of steps. Returns new (N, 3) arrays.
    """
    pos = np.array(pos, dtype=np.float64).reshape(-1, 3)
    vel = np.array(vel, dtype=np.float64).reshape(-1, 3)
    if pos.shape != vel.shape:
        raise ValueError(f"pos has shape {pos.shape} but vel has shape {vel.shape}")
    if not (math.isfinite(dt) and dt > 0):
        raise ValueError(f"dt={dt!r}: must be a finite number > 0")
    if switch_on_law not in SWITCH_ON_LAWS:
        raise ValueError(f"switch_on_law={switch_on_law!r}: must be one of "
                         f"{', '.join(SWITCH_ON_LAWS)}")
    law = SWITCH_ON_LAWS.index(switch_on_law)
    span = float(t1) - float(t0)
    nsteps = max(1, math.ceil(abs(span) / dt - 1e-9)) if span != 0 else 0
    step = span / nsteps if nsteps else 0.0
    x, y, z = (np.ascontiguousarray(pos[:, a]) for a in range(3))
    vx, vy, vz = (np.ascontiguousarray(vel[:, a]) for a in range(3))
    kick = step * units.KMS_MYR_IN_KPC  # km/s * Myr -> kpc, and (km/s)^2/kpc * Myr -> km/s
    done = 0
    per_chunk = max(1, math.ceil(nsteps / chunks)) if nsteps else 0
    while done < nsteps:
        k = min(per_chunk, nsteps - done)
        flags, disk_p, halo_p, spiral_p, cn = potential.kernel_args()
        both = np.concatenate([flags, np.array([False, False, flags[2]])])
        _leapfrog(x, y, z, vx, vy, vz, t0 + done * step, step, k, kick, float(t0),
                  float(spiral_ramp), law, both, disk_p, halo_p, spiral_p, cn)
        done += k
        if progress is not None:
            progress(t0 + done * step)
    return np.stack([x, y, z], axis=1), np.stack([vx, vy, vz], axis=1)


def jacobi_integral(potential, pos, vel, t):
    """E_J = v^2/2 + phi + Omega_p L_z per particle, (km/s)^2, conserved in a rigidly turning
    (clockwise, at Omega_p) potential."""
    pos = np.asarray(pos, dtype=np.float64).reshape(-1, 3)
    vel = np.asarray(vel, dtype=np.float64).reshape(-1, 3)
    lz = pos[:, 0] * vel[:, 1] - pos[:, 1] * vel[:, 0]
    e = 0.5 * np.sum(vel ** 2, axis=1) + potential.phi(pos[:, 0], pos[:, 1], pos[:, 2], t)
    return e + potential.pattern_speed_kms_kpc * lz
