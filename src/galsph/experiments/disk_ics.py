"""3D SPH initial conditions of the galactic disk from settled test particles (Section 4.5).

The settled in-plane positions and velocities (`galsph.experiments.settle`) get
- heights z from a Gaussian of standard deviation `scale_height` (0.1 kpc; the thesis's
  "disk scale height z ~ 100 pc", Section 4.5; the half-thickness holding 2/3 of the mass is
  0.967 of it),
- Gaussian velocities of `dispersion` (2.5 %) of each particle's orbital speed added in z and to
  each in-plane component ("the same magnitude velocity dispersion is applied in the plane"),
- equal masses, disk_mass / N (5e8 Msun, Section 4.5; 1e9 Msun for the two-phase disk of
  Section 6.1),
- a temperature: one value for every particle, or the two-phase medium of Section 6.1, half the
  particles (so half the mass) at 100 K and half at 1e4 K, chosen at random, each keeping its
  temperature (`phase` 0 cold, 1 warm),
- starting smoothing lengths from the 58th-neighbour distance and the density eq 2.7 gives them.
"""
import logging
import math

import numpy as np
import xarray as xr
import yaml

from ..analysis.pattern import snapshot_potential
from ..errors import InputError, check
from ..ics.disk import add_dispersion, gaussian_heights, smoothing_lengths, two_phase_split
from ..io import describe_dataset, provenance
from ..units import MSUN_KPC3_IN_MSUN_PC3

log = logging.getLogger(__name__)

DISK_MASS = 5e8  # Msun, Section 4.5
TWO_PHASE_DISK_MASS = 1e9  # Msun, Section 6.1
SCALE_HEIGHT = 0.1  # kpc
DISPERSION = 0.025  # of the orbital speed
COLD_TEMPERATURE, WARM_TEMPERATURE = 100.0, 1e4  # K, Section 6.1
HFACT = 1.2  # eq 2.7, as the engine's default
RNG_STREAM = 1  # default_rng((seed, RNG_STREAM)): independent of the settle stage's draws
SETTLED_VARIABLES = ("x", "y", "vx", "vy")


def _positive(name, value, what):
    ok = (isinstance(value, (int, float, np.integer, np.floating)) and not isinstance(value, bool)
          and math.isfinite(value) and value > 0)
    check(name, value, ok, f"must be a finite {what} > 0")


def check_settled(settled):
    """The potential `settled` was settled in (`snapshot_potential`); InputError unless it is a
    settle-stage dataset usable for initial conditions."""
    if not isinstance(settled, xr.Dataset):
        raise InputError(f"the settled dataset is a {type(settled).__name__}, not a Dataset")
    looks = f"it looks like {describe_dataset(settled)}"
    if "particle" not in settled.dims:
        raise InputError(f"the settled dataset has no `particle` dimension ({looks})")
    if settled.attrs.get("experiment") != "settle":
        raise InputError("the settled dataset was not written by the settle stage "
                         f"(experiment={settled.attrs.get('experiment')!r}: {looks})")
    for name in SETTLED_VARIABLES:
        if name not in settled:
            raise InputError(f"the settled dataset lacks the variable {name!r} ({looks})")
        values = settled[name].values
        if values.shape != (settled.sizes["particle"],) or not np.all(np.isfinite(values)):
            raise InputError(f"the settled variable {name!r} is not a finite value per particle")
    if settled.sizes["particle"] < 2:
        raise InputError("the settled dataset has fewer than two particles")
    if np.any(np.hypot(settled["vx"].values, settled["vy"].values) == 0):
        raise InputError("the settled dataset has particles at rest")
    return snapshot_potential(settled, "the settled dataset")


def make_disk_ics(settled, seed=1, temperature=None, two_phase=False,
                  cold_temperature=COLD_TEMPERATURE, warm_temperature=WARM_TEMPERATURE,
                  disk_mass=None, scale_height=SCALE_HEIGHT, dispersion=DISPERSION,
                  hfact=HFACT, threads=1):
    """The 3D SPH initial conditions (Section 4.5) built from a settled dataset.

    Exactly one of `temperature` (K, every particle) and `two_phase` (half the particles at
    cold_temperature, half at warm_temperature, at random). disk_mass (Msun) defaults to 5e8,
    or 1e9 for the two-phase disk. Variables x y z vx vy vz mass h rho temperature phase on
    dimension `particle` (the settled ids); attributes time 0 Myr, the parameters, the settled
    run's potential and configuration, and provenance.
    """
    potential = check_settled(settled)
    check("seed", seed, isinstance(seed, (int, np.integer)) and seed >= 0,
          "must be an integer >= 0")
    if two_phase == (temperature is not None):
        raise InputError("give exactly one of a temperature and two_phase")
    if two_phase:
        _positive("cold_temperature", cold_temperature, "temperature (K)")
        _positive("warm_temperature", warm_temperature, "temperature (K)")
    else:
        _positive("temperature", temperature, "temperature (K)")
    if disk_mass is None:
        disk_mass = TWO_PHASE_DISK_MASS if two_phase else DISK_MASS
    _positive("disk_mass", disk_mass, "mass (Msun)")
    _positive("scale_height", scale_height, "length (kpc)")
    check("dispersion", dispersion, isinstance(dispersion, (int, float)) and
          math.isfinite(dispersion) and dispersion >= 0, "must be a finite fraction >= 0")
    _positive("hfact", hfact, "number")
    check("threads", threads, isinstance(threads, int) and threads >= 1, "must be >= 1")

    n = settled.sizes["particle"]
    rng = np.random.default_rng((seed, RNG_STREAM))
    x, y = settled["x"].values, settled["y"].values
    z = gaussian_heights(rng, n, scale_height)
    vx, vy, vz = add_dispersion(rng, settled["vx"].values, settled["vy"].values, dispersion)
    if two_phase:
        phase = two_phase_split(rng, n)
        temp = np.where(phase == 0, float(cold_temperature), float(warm_temperature))
        phase_attrs = {"flag_values": np.array([0, 1], dtype=np.int8),
                       "flag_meanings": "cold warm"}
    else:
        phase = np.zeros(n, dtype=np.int8)
        temp = np.full(n, float(temperature))
        phase_attrs = {"flag_values": np.array([0], dtype=np.int8),
                       "flag_meanings": "single_phase"}
    mass = np.full(n, float(disk_mass) / n)
    pos = np.stack([x, y, z], axis=1)
    h, rho = smoothing_lengths(pos, mass, hfact=hfact, workers=threads)
    rho = rho * MSUN_KPC3_IN_MSUN_PC3

    config = {"experiment": "disk_ics", "seed": int(seed), "two_phase": bool(two_phase),
              "temperature": None if two_phase else float(temperature),
              "cold_temperature": float(cold_temperature) if two_phase else None,
              "warm_temperature": float(warm_temperature) if two_phase else None,
              "disk_mass": float(disk_mass), "scale_height": float(scale_height),
              "dispersion": float(dispersion), "hfact": float(hfact),
              "settled": yaml.safe_load(settled.attrs.get("config", "{}"))}
    attrs = {"experiment": "disk_ics", "thesis_section": "6.1" if two_phase else "4.5",
             "time": 0.0, "time_units": "Myr", "n_particles": int(n), "seed": int(seed),
             "two_phase": int(bool(two_phase)), "disk_mass": float(disk_mass),
             "disk_mass_units": "Msun", "scale_height": float(scale_height),
             "scale_height_units": "kpc", "dispersion": float(dispersion), "hfact": float(hfact),
             "potential_class": potential.class_name,
             "potential": yaml.safe_dump(potential.parameters(), sort_keys=True),
             "settled_t_settle": float(settled.attrs.get("t_settle", float("nan"))),
             "settled_seed": int(settled.attrs.get("seed", -1))}
    attrs.update(provenance(config))
    spec = {
        "x": (x, "kpc", "x position"), "y": (y, "kpc", "y position"),
        "z": (z, "kpc", "z position"),
        "vx": (vx, "km s-1", "x velocity"), "vy": (vy, "km s-1", "y velocity"),
        "vz": (vz, "km s-1", "z velocity"),
        "mass": (mass, "Msun", "particle mass"),
        "h": (h, "kpc", "starting smoothing length (half the 58th-neighbour distance)"),
        "rho": (rho, "Msun pc-3", "density estimate mass (hfact/h)^3 (eq 2.7)"),
        "temperature": (temp, "K", "gas temperature (isothermal, kept by each particle)"),
    }
    data = {k: ("particle", v, {"units": u, "long_name": ln}) for k, (v, u, ln) in spec.items()}
    data["phase"] = ("particle", phase, {"units": "1", "long_name": "thermal phase",
                                         **phase_attrs})
    return xr.Dataset(data, coords={"particle": settled["particle"]}, attrs=attrs)
