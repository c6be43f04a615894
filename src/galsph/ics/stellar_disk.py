"""A live stellar disk for thesis Section 7.2 (Fig 7.2): star particles of an exponential disk
with a chosen Toomre Q, in a rigid halo.

Fig 7.2 applies to the two-phase gas "a time-dependent spiral potential taken from an N-body
calculation" of a stellar disk (Sellwood & Carlberg 1984).  galsph makes that calculation itself:
this module draws the disk, `experiments.stellar_disk` evolves it and
`potentials.live.LiveStellarDisk` gives its pull to a gas run.

The model (`StellarDiskModel`):
- Surface density Sigma(R) = Sigma_0 exp(-R/R_d) out to r_max, the particles' total mass M_d, so
  Sigma_0 = M_d / (2 pi R_d^2 [1 - (1 + r_max/R_d) exp(-r_max/R_d)]); heights of the isothermal
  sheet, rho ~ sech^2(z/z0) (Spitzer 1942), whose vertical dispersion is sigma_z^2 = pi G Sigma z0.
- The rigid part is the thesis's potential of Section 4.3 without its spiral, the halo as it is,
  the logarithmic disk's v0 lowered so that the total circular speed at `r_match` (the spiral's
  r0, 8 kpc) is the thesis's: v0'^2 R^2/(R^2 + Rc^2) = v_c,thesis^2 - v_halo^2 - v_stars^2 there.
  (Sellwood & Carlberg 1984 likewise hold part of the disk's mass rigid; the live fraction sets
  the arm count, m ~ 2 v_c^2 / (X v_stars^2) with X ~ 2 for swing amplification.)
- The stars' pull in the velocities is that of the thin exponential disk (Freeman 1970),
  v^2 = 4 pi G Sigma_0 R_d y^2 [I0(y) K0(y) - I1(y) K1(y)], y = R / (2 R_d): its thickness, the
  truncation and the softening are left out of the equilibrium, so the disk relaxes a little at
  the start (`tests/experiments/test_stellar_disk.py` bounds it: a hot disk keeps its ring
  counts within 4 Poisson errors over 100 Myr).
- Velocities in the epicyclic approximation (Hernquist 1993): sigma_R = Q 3.36 G Sigma / kappa
  (Toomre 1964), sigma_phi^2 = sigma_R^2 kappa^2 / (4 Omega^2), and the mean rotation from the
  radial Jeans equation without the tilt term (Binney & Tremaine 2008, eq 4.228),
  vbar^2 = v_c^2 - sigma_R^2 [kappa^2/(4 Omega^2) - 1 - dln(Sigma sigma_R^2)/dln R] (at least 0),
  each component drawn from a Gaussian.

Orientation as the gas (`potentials.galactic`): the stars turn clockwise seen from +z, v_theta
= -vbar.  Units: kpc, km/s, Msun.
"""
import math
from dataclasses import asdict, dataclass
from functools import cached_property

import numpy as np

from .. import units
from ..errors import InputError, ParameterError

STAR_UNITS = {"x": "kpc", "y": "kpc", "z": "kpc", "vx": "km s-1", "vy": "km s-1",
              "vz": "km s-1", "mass": "Msun"}
STAR_KIND = "stellar disk (galsph stellar-disk)"
# Toomre's (1964) constant of a stellar disk's Q = sigma_R kappa / (3.36 G Sigma)
TOOMRE_STARS = 3.36


def _thesis_axisymmetric():
    """The thesis's potential of Section 4.3 without its spiral (imported here, so that the
    command line reads StellarDiskModel's options without loading numba)."""
    from ..potentials import GalacticPotential

    return GalacticPotential(spiral=False)


@dataclass(frozen=True)
class StellarDiskModel:
    """An exponential stellar disk in the rigid part of the thesis potential (module docstring).

    Attributes (the options of `galsph stellar-disk` are generated from these lines):
      disk_mass      mass of the star particles, Msun
      scale_length   R_d of Sigma ~ exp(-R/R_d), kpc
      scale_height   z0 of rho ~ sech^2(z/z0), kpc
      r_max          the disk's outer edge, kpc
      q_toomre       Toomre's Q of the stars, sigma_R kappa / (3.36 G Sigma), at every radius
      r_match        radius where the total circular speed is the thesis potential's, kpc
      softening      the stars' gravitational softening length (M4 kernel, Newtonian beyond
                     twice it), kpc
    """

    disk_mass: float = 3e10
    scale_length: float = 3.0
    scale_height: float = 0.3
    r_max: float = 15.0
    q_toomre: float = 1.3
    r_match: float = 8.0
    softening: float = 0.1

    def __post_init__(self):
        for name, value in asdict(self).items():
            if not (isinstance(value, (int, float)) and math.isfinite(value) and value > 0):
                raise ParameterError(name, value, "must be a positive finite number")
        if self.r_max <= self.scale_length:
            raise ParameterError("r_max", self.r_max, f"must exceed the scale length "
                                 f"{self.scale_length} kpc")
        if not self._rigid_vc2() > 0:
            raise ParameterError("disk_mass", self.disk_mass, f"the stars alone pull harder at "
                                 f"{self.r_match:g} kpc than the thesis potential does")

    def _rigid_vc2(self):
        """What the rigid logarithmic disk must give at r_match: v_c,thesis^2 - halo - stars."""
        thesis = _thesis_axisymmetric()
        return float(thesis.circular_velocity(self.r_match) ** 2
                     - thesis.halo.vc2(self.r_match) - self.stars_vc2(self.r_match))

    @property
    def sigma0(self):
        """Central surface density, Msun kpc^-2."""
        x = self.r_max / self.scale_length
        return self.disk_mass / (2 * math.pi * self.scale_length ** 2
                                 * (1.0 - (1.0 + x) * math.exp(-x)))

    def surface_density(self, r):
        """Sigma(R), Msun kpc^-2 (0 beyond r_max)."""
        r = np.asarray(r, dtype=np.float64)
        return np.where(r <= self.r_max, self.sigma0 * np.exp(-r / self.scale_length), 0.0)

    def stars_vc2(self, r):
        """The thin exponential disk's circular speed squared (Freeman 1970), (km/s)^2."""
        from scipy.special import i0e, i1e, k0e, k1e

        y = np.asarray(r, dtype=np.float64) / (2 * self.scale_length)
        # I_n(y) K_n(y) = i_ne(y) k_ne(y): the scaled Bessel functions do not overflow
        bessel = i0e(y) * k0e(y) - i1e(y) * k1e(y)
        return 4 * math.pi * units.G * self.sigma0 * self.scale_length * y * y * bessel

    def rigid_parameters(self):
        """GalacticPotential keywords of the rigid part: no spiral, v0 lowered (docstring)."""
        thesis = _thesis_axisymmetric()
        r2, rc2 = self.r_match ** 2, thesis.disk.parameters()["rc"] ** 2
        return {**thesis.parameters(), "v0": math.sqrt(self._rigid_vc2() * (r2 + rc2) / r2)}

    @cached_property
    def rigid_potential(self):
        """The rigid part as a GalacticPotential (built once per model)."""
        from ..potentials import GalacticPotential

        return GalacticPotential(**self.rigid_parameters())

    def circular_velocity2(self, r):
        """Total v_c^2 (rigid + stars), (km/s)^2."""
        return self.rigid_potential.circular_velocity(r) ** 2 + self.stars_vc2(r)

    def kappa2(self, r):
        """Epicyclic frequency squared, kappa^2 = dv_c^2/dR / R + 2 v_c^2 / R^2, (km/s/kpc)^2."""
        r = np.asarray(r, dtype=np.float64)
        dr = 1e-4 * r
        dv2 = (self.circular_velocity2(r + dr) - self.circular_velocity2(r - dr)) / (2 * dr)
        return dv2 / r + 2 * self.circular_velocity2(r) / r ** 2

    def sigma_r(self, r):
        """Radial dispersion giving Toomre's Q: Q 3.36 G Sigma / kappa, km/s."""
        return (self.q_toomre * TOOMRE_STARS * units.G * self.surface_density(r)
                / np.sqrt(self.kappa2(r)))

    def sigma_phi(self, r):
        """Azimuthal dispersion of the epicyclic approximation, sigma_R kappa / (2 Omega)."""
        omega2 = self.circular_velocity2(r) / np.asarray(r, dtype=np.float64) ** 2
        return self.sigma_r(r) * np.sqrt(self.kappa2(r) / (4 * omega2))

    def sigma_z(self, r):
        """Vertical dispersion of the isothermal sheet, sqrt(pi G Sigma z0), km/s."""
        return np.sqrt(math.pi * units.G * self.surface_density(r) * self.scale_height)

    def mean_rotation(self, r):
        """Mean rotation speed vbar(R) from the Jeans equation (docstring), km/s."""
        r = np.asarray(r, dtype=np.float64)
        dlnr = 1e-4

        def ln_pressure(rr):  # ln(Sigma sigma_R^2), before the truncation
            return (np.log(self.sigma0) - rr / self.scale_length
                    + 2 * np.log(self.q_toomre * TOOMRE_STARS * units.G * self.sigma0
                                 * np.exp(-rr / self.scale_length) / np.sqrt(self.kappa2(rr))))

        slope = (ln_pressure(r * math.exp(dlnr)) - ln_pressure(r * math.exp(-dlnr))) / (2 * dlnr)
        omega2 = self.circular_velocity2(r) / r ** 2
        drift = self.sigma_r(r) ** 2 * (self.kappa2(r) / (4 * omega2) - 1.0 - slope)
        return np.sqrt(np.maximum(self.circular_velocity2(r) - drift, 0.0))

    def toomre_q(self, r, sigma_r):
        """Toomre's Q of a measured radial dispersion (km/s) at radii r."""
        return (np.asarray(sigma_r) * np.sqrt(self.kappa2(r))
                / (TOOMRE_STARS * units.G * self.surface_density(r)))


def sample_radii(model, n, rng):
    """n radii of the truncated exponential disk, by inverting its cumulative mass."""
    grid = np.linspace(0.0, model.r_max, 4097)
    s = grid / model.scale_length
    cumulative = 1.0 - (1.0 + s) * np.exp(-s)
    return np.interp(rng.random(n) * cumulative[-1], cumulative, grid)


def make_stellar_disk(model, n, seed=1):
    """n equal-mass star particles of `model`: a Dataset on `particle` (x, y, z, vx, vy, vz,
    mass, in STAR_UNITS) whose attributes hold the model, the rigid potential (YAML) and the
    seed."""
    import xarray as xr
    import yaml

    if isinstance(n, bool) or not isinstance(n, (int, np.integer)) or n < 100:
        raise InputError(f"n={n!r}: a stellar disk needs at least 100 particles")
    rng = np.random.default_rng(seed)
    r = sample_radii(model, n, rng)
    theta = rng.uniform(0.0, 2 * math.pi, n)
    z = model.scale_height * np.arctanh(rng.uniform(-1.0, 1.0, n))  # sech^2(z/z0)
    v_r = rng.normal(0.0, 1.0, n) * model.sigma_r(r)
    v_phi = model.mean_rotation(r) + rng.normal(0.0, 1.0, n) * model.sigma_phi(r)
    v_z = rng.normal(0.0, 1.0, n) * model.sigma_z(r)
    cos_t, sin_t = np.cos(theta), np.sin(theta)
    v_theta = -v_phi  # clockwise
    data = {"x": r * cos_t, "y": r * sin_t, "z": z,
            "vx": v_r * cos_t - v_theta * sin_t, "vy": v_r * sin_t + v_theta * cos_t, "vz": v_z,
            "mass": np.full(n, model.disk_mass / n)}
    names = {"x": "position x", "y": "position y", "z": "position z", "vx": "velocity x",
             "vy": "velocity y", "vz": "velocity z", "mass": "star particle mass"}
    ds = xr.Dataset({k: ("particle", v, {"units": STAR_UNITS[k], "long_name": names[k]})
                     for k, v in data.items()},
                    coords={"particle": np.arange(n, dtype=np.int64)})
    ds.attrs.update({"kind": STAR_KIND, "time": 0.0, "time_units": "Myr", "seed": int(seed),
                     "model": yaml.safe_dump(asdict(model), sort_keys=True),
                     "potential_class": "GalacticPotential",
                     "potential": yaml.safe_dump(model.rigid_parameters(), sort_keys=True),
                     "softening_kpc": model.softening})
    return ds


def model_of(ds):
    """The StellarDiskModel a stellar-disk dataset records (its `model` attribute)."""
    import yaml

    text = ds.attrs.get("model")
    if not text:
        raise InputError("the dataset records no stellar-disk model (not galsph stellar-disk "
                         "output)")
    return StellarDiskModel(**yaml.safe_load(text))
