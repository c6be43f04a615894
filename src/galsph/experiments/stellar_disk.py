"""The N-body run of a live stellar disk (thesis Section 7.2, Fig 7.2): collisionless star
particles (`ics.stellar_disk`) under their own softened gravity and the rigid halo.

The stars feel the Barnes-Hut tree of `galsph.gravity` (monopole + quadrupole, opening angle
theta, the M4-kernel softening of fixed length eps) plus the rigid part of the potential, and
move by the kick-drift-kick leapfrog with one global step dt:
    v += dt/2 a(x);  x += dt v;  v += dt/2 a(x).
No pressure, no viscosity.  The gas does not pull the stars: as in the thesis, whose gas felt
"a time-dependent spiral potential taken from an N-body calculation", the coupling is one way
(`potentials.live.LiveStellarDisk` gives the stars' pull to a gas run).

Every `snapshot_every` Myr the run writes `stars_<t>Myr.nc` (positions and velocities at that
synchronised time, float64, with the total energy and L_z).  A snapshot is a complete state: a run
started again in the same folder with the same configuration continues from the last one, bit for
bit (the acceleration at the start of a step is computed from the positions alone, as the
uninterrupted run computed it).  As `galsph disk` does, it keeps a hard link of each snapshot in
`checkpoints/delivered/` until it completes, so that the snapshots Snakemake deletes before
running a failed job again are restored and the run resumes.
"""
import logging
import math
import shutil
from pathlib import Path

import numpy as np
import yaml

from .. import units
from ..errors import InputError
from ..gravity.tree import GravityTree
from ..ics.stellar_disk import STAR_KIND, STAR_UNITS, model_of
from ..io import (link_file, provenance, read_dataset, remove_stale_temporaries, require,
                  run_lock, write_dataset)
from ..names import STAR_SNAPSHOT_GLOB, star_snapshot_name
from ..parallel import set_threads
from ..potentials import GalacticPotential
from .disk import snapshot_times

log = logging.getLogger(__name__)

STAR_VARIABLES = ("x", "y", "z", "vx", "vy", "vz", "mass")


def star_accelerations(x, mass, soft, rigid, theta):
    """(acceleration (N, 3) in (km/s)^2/kpc, self-potential (N,) in (km/s)^2) of star particles
    at positions x (N, 3) kpc."""
    acc, phi_self, _ = GravityTree(x, mass, soft).gravity(theta)
    ax, ay, az = rigid.acceleration(x[:, 0], x[:, 1], x[:, 2], 0.0)
    acc += np.stack([ax, ay, az], axis=1)
    return acc, phi_self


def energy_and_lz(x, v, mass, phi_self, rigid):
    """Total energy (Msun (km/s)^2: kinetic + 1/2 sum m phi_self + sum m phi_rigid) and L_z
    (Msun kpc km/s) of the stars."""
    kinetic = 0.5 * math.fsum(mass * np.einsum("ij,ij->i", v, v))
    phi_rigid = rigid.phi(x[:, 0], x[:, 1], x[:, 2], 0.0)
    potential = 0.5 * math.fsum(mass * phi_self) + math.fsum(mass * phi_rigid)
    lz = math.fsum(mass * (x[:, 0] * v[:, 1] - x[:, 1] * v[:, 0]))
    return kinetic + potential, lz


def _state(ds):
    x = np.stack([ds[a].values for a in ("x", "y", "z")], axis=1).astype(np.float64)
    v = np.stack([ds[a].values for a in ("vx", "vy", "vz")], axis=1).astype(np.float64)
    return x, v


def _snapshot(template, x, v, t_myr, energy, lz, energy0, prov):
    ds = template[["mass"]].copy()
    for k, a in enumerate(("x", "y", "z")):
        ds[a] = ("particle", x[:, k], {"units": STAR_UNITS[a], "long_name": f"position {a}"})
    for k, a in enumerate(("vx", "vy", "vz")):
        ds[a] = ("particle", v[:, k], {"units": STAR_UNITS[a], "long_name": f"velocity {a[1]}"})
    ds.attrs = {**template.attrs, "experiment": "stellar-disk", "time": float(t_myr),
                "time_units": "Myr", "energy_total": energy, "lz_total": lz,
                "energy_drift": (energy - energy0) / abs(energy0), **prov}
    return ds


def run_stellar_disk(ics, out_dir, t_end, dt=0.5, snapshot_every=5.0, theta=0.5, threads=None,
                     progress=False):
    """Evolve the stellar disk `ics` (a Dataset or path, `galsph stellar-disk` output) from t = 0
    to `t_end` Myr with steps of `dt` Myr, writing `stars_<t>Myr.nc` every `snapshot_every` Myr
    into `out_dir` (t = 0 included).  Resumes from the last snapshot of an earlier run of the
    same configuration in `out_dir`.  Returns the snapshot paths."""
    set_threads(threads)
    ds0 = ics if not isinstance(ics, (str, Path)) else read_dataset(ics)
    require(ds0, "the stellar disk", STAR_KIND, STAR_VARIABLES, ("model", "potential"))
    model = model_of(ds0)
    for name, value in (("dt", dt), ("snapshot_every", snapshot_every), ("t_end", t_end)):
        if not (math.isfinite(value) and value > 0):
            raise InputError(f"{name}={value!r}: must be a positive number of Myr")
    if not 0.0 < theta <= 1.5:
        raise InputError(f"theta={theta!r}: must lie in (0, 1.5]")
    steps = round(snapshot_every / dt)
    if steps < 1 or not math.isclose(steps * dt, snapshot_every, rel_tol=1e-9):
        raise InputError(f"snapshot_every={snapshot_every} Myr is not a whole number of steps "
                         f"dt={dt} Myr")
    times = snapshot_times(t_end, snapshot_every)
    rigid = GalacticPotential(**yaml.safe_load(ds0.attrs["potential"]))
    config = {"experiment": "stellar-disk", "thesis_section": "7.2", "dt_myr": float(dt),
              "snapshot_every_myr": float(snapshot_every), "theta": float(theta),
              "n_stars": int(ds0.sizes["particle"]), "seed": int(ds0.attrs.get("seed", 0)),
              "model": yaml.safe_load(ds0.attrs["model"])}
    prov = provenance(config)
    out_dir = Path(out_dir)
    paths = [out_dir / star_snapshot_name(t) for t in times]
    delivered = out_dir / "checkpoints" / "delivered"
    with run_lock(out_dir):
        remove_stale_temporaries(out_dir)
        for kept in sorted(delivered.glob(STAR_SNAPSHOT_GLOB)):
            link_file(kept, out_dir / kept.name, replace=False)
        first = _resume_point(paths, prov["config"])
        if first is None:
            x, v = _state(ds0)
            k0 = 0
        else:
            x, v = _state(read_dataset(paths[first]))
            k0 = first
            log.info("resuming from %s", paths[first])
        mass = ds0["mass"].values.astype(np.float64)
        soft = model.softening
        acc, phi_self = star_accelerations(x, mass, soft, rigid, theta)

        def deliver(ds, path):
            write_dataset(ds, path)
            link_file(path, delivered / path.name, replace=True)

        if first is None:
            e0, lz0 = energy_and_lz(x, v, mass, phi_self, rigid)
            deliver(_snapshot(ds0, x, v, 0.0, e0, lz0, e0, prov), paths[0])
        else:
            e0 = float(read_dataset(paths[0]).attrs["energy_total"])
        h = dt / units.KPC_PER_KMS_IN_MYR  # the step in kpc / (km/s)
        bar = None
        if progress:
            from tqdm import tqdm

            bar = tqdm(initial=k0 * steps, total=(len(times) - 1) * steps, unit="step",
                       desc="stellar disk")
        try:
            for k in range(k0 + 1, len(times)):
                for _ in range(steps):
                    v += 0.5 * h * acc
                    x += h * v
                    acc, phi_self = star_accelerations(x, mass, soft, rigid, theta)
                    v += 0.5 * h * acc
                    if bar is not None:
                        bar.update(1)
                energy, lz = energy_and_lz(x, v, mass, phi_self, rigid)
                deliver(_snapshot(ds0, x, v, times[k], energy, lz, e0, prov), paths[k])
                log.info("t = %.2f Myr: energy drift %.3g", times[k], (energy - e0) / abs(e0))
        finally:
            if bar is not None:
                bar.close()
    shutil.rmtree(out_dir / "checkpoints", ignore_errors=True)
    return paths


def _resume_point(paths, config_text):
    """Index of the last of `paths`, in order without a gap from the first, that an earlier run
    of the same configuration wrote (None: start afresh)."""
    last = None
    for k, path in enumerate(paths):
        if not path.is_file():
            break
        try:
            ds = read_dataset(path)
        except InputError:
            break
        if ds.attrs.get("config") != config_text:
            if k == 0:
                raise InputError(f"{path.parent} holds a stellar-disk run of another "
                                 "configuration; give another --out-dir or remove it")
            break
        last = k
    return last
