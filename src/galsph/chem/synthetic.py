"""A synthetic snapshot series of a gas disk, for the tests and the benchmark of the H2
post-processing (no SPH: particles on circular orbits through a rotating four-armed density
pattern).

Particles lie uniformly in area between 5 and 10 kpc and turn clockwise at 220 km/s through a
logarithmic four-armed pattern (pitch angle 15 degrees) turning at 20 km/s/kpc.  A particle's
density is rho0 (0.01 Msun pc^-3, the thesis's mean, Section 4.5) times a fixed lognormal clump
factor times 1 + `contrast` exp(-d^2 / 2 w^2), d the phase distance to the nearest arm; its
height is a fixed normal deviate times `sigma_z`; h = 1.2 (m / rho)^(1/3).  The files follow the
disk snapshot schema (`galsph disk`) so that `galsph h2` reads them as it reads a run.  They
record the thesis's potential (`potential: {}` in their config) as the one they stand in for:
its four arms and pitch angle, and its pattern speed to 2% (19.6 km/s/kpc); no force of it
moves the particles, and the arms' azimuth is not tied to its r0.
"""
from pathlib import Path

import numpy as np
import xarray as xr
import yaml

from .. import units
from ..io import write_dataset
from ..names import snapshot_name


def synthetic_frame(n, t_myr, seed=1, temperature=50.0, disk_mass=5e8, rho0=0.01,
                    contrast=30.0, width=0.12, clump_sigma=1.0, sigma_z=0.1, two_phase=False):
    """One synthetic snapshot (xarray Dataset, the disk snapshot schema) at t_myr."""
    rng = np.random.default_rng(seed)
    r = np.sqrt(rng.uniform(25.0, 100.0, n))
    theta0 = rng.uniform(0.0, 2.0 * np.pi, n)
    clump = np.exp(clump_sigma * rng.standard_normal(n) - 0.5 * clump_sigma ** 2)
    zeta = rng.standard_normal(n)
    phase = (rng.uniform(size=n) < 0.5).astype(np.int8) if two_phase else np.zeros(n, np.int8)
    temp = np.where(phase == 1, 100.0, 1e4) if two_phase else np.full(n, float(temperature))
    v_c = 220.0
    omega = v_c / r * units.KMS_MYR_IN_KPC  # rad/Myr
    omega_p = 20.0 * units.KMS_MYR_IN_KPC
    theta = theta0 - omega * t_myr  # clockwise
    pattern = theta + omega_p * t_myr
    pitch = np.radians(15.0)
    arm_phase = 4.0 * (pattern - np.log(r) / np.tan(pitch))
    d = np.angle(np.exp(1j * arm_phase)) / 4.0  # phase distance to the nearest arm (rad)
    warm = 0.1 if two_phase else 1.0
    rho = rho0 * clump * (1.0 + contrast * np.exp(-0.5 * (d / width) ** 2))
    rho = np.where(phase == 1, 2.0 * rho, np.where(two_phase, warm * rho0 * clump, rho))
    mass = np.full(n, disk_mass / n)
    h = 1.2 * (mass / (rho / units.MSUN_KPC3_IN_MSUN_PC3)) ** (1.0 / 3.0)
    x, y = r * np.cos(theta), r * np.sin(theta)
    vx, vy = v_c * np.sin(theta), -v_c * np.cos(theta)
    z = sigma_z * zeta * (1.0 + 0.2 * np.sin(0.05 * t_myr + theta0))
    spec = {"x": (x, "kpc"), "y": (y, "kpc"), "z": (z, "kpc"), "vx": (vx, "km s-1"),
            "vy": (vy, "km s-1"), "vz": (np.zeros(n), "km s-1"), "mass": (mass, "Msun"),
            "rho": (rho, "Msun pc-3"), "h": (h, "kpc"), "alpha": (np.ones(n), "1"),
            "temperature": (temp, "K"), "phase": (phase, "1")}
    ds = xr.Dataset({k: ("particle", v, {"units": u, "long_name": k})
                     for k, (v, u) in spec.items()},
                    coords={"particle": ("particle", np.arange(n), {"units": "1"})})
    config = {"experiment": "synthetic-disk", "n": n, "seed": seed, "temperature": temperature,
              "two_phase": two_phase, "contrast": contrast, "potential": {}}
    ds.attrs.update({"time": float(t_myr), "time_units": "Myr", "experiment": "synthetic-disk",
                     "potential_class": "GalacticPotential",
                     "config": yaml.safe_dump(config)})
    return ds


def write_synthetic_run(out_dir, n=2000, t_end=100.0, every=10.0, shuffle=True, **options):
    """Write a synthetic snapshot series snapshot_<t>Myr.nc into out_dir; returns the paths.

    With `shuffle` each file stores its particles in a different order (as the engine, which
    keeps them spatially sorted, does), so readers must align them by id.
    """
    out_dir = Path(out_dir)
    paths = []
    times = np.arange(0.0, t_end + 0.5 * every, every)
    for k, t in enumerate(times):
        ds = synthetic_frame(n, t, **options)
        if shuffle:
            order = np.random.default_rng(1000 + k).permutation(n)
            ds = ds.isel(particle=order)
        paths.append(write_dataset(ds, out_dir / snapshot_name(t)))
    return paths
