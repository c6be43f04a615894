"""Run parameters of the SPH engine, with the thesis's defaults (Chapter 2).

The four schemes of thesis Section 2.3 are combinations of two switches:

    sph    constant alpha, positions advanced with v            (eq 2.6, 2.10)
    xsph   constant alpha, positions advanced with v-hat         (eqs 2.13-2.14)
    asph   per-particle alpha of Morris & Monaghan (eq 2.12)
    axsph  both
"""
from dataclasses import asdict, dataclass, fields
from typing import ClassVar

import numpy as np

from ..errors import ParameterError

SCHEMES = {"sph": (False, False), "xsph": (True, False), "asph": (False, True),
           "axsph": (True, True)}
EOS_KINDS = ("isothermal", "adiabatic")
INTEGRATORS = ("rk2", "leapfrog")
TIMESTEPPING = ("individual", "global")
FORCE_CRITERIA = ("total", "hydro")
SIGNAL_SPEEDS = ("monaghan1989", "phantom")


@dataclass(frozen=True)
class SPHParameters:
    """Everything the engine needs besides the particles, the box and the external force.

    Attributes (the defaults are the thesis's; the command-line options of `galsph shocktube`
    and `galsph disk` are generated from these lines, galsph.commandline):
      ndim            1, 2 or 3 (kernel normalisation, h-rho relation)
      scheme          sph | xsph | asph | axsph
      eos             isothermal (P = c_s^2 rho, per-particle c_s) | adiabatic (P = (gamma-1) rho u)
      gamma           adiabatic index (5/3)
      alpha           viscosity alpha of the constant-alpha schemes
      beta            von Neumann-Richtmyer beta; unset (None): beta = 2 alpha pairwise (Sect 2.2)
      alpha_star      alpha* of eq 2.12, the value alpha decays to
      alpha_init      initial alpha of the variable schemes; unset (None): alpha_star (Sect 2.3)
      c1              decay constant C1 of eq 2.12
      source_factor   multiplies the source term max(-div v, 0) of eq 2.12 (Table 2.2: 1-10)
      epsilon         XSPH epsilon of eq 2.13 for xsph/axsph (0.5: Monaghan 1989)
      pressure_switch pressure only where div v <= 0 (Section 3.2.2)
      external_pressure  constant pressure P_ext on the gas, entering as P - P_ext (the
                      constant-pressure boundaries of Section 3.2.1; 0: none)
      hfact           h = hfact (m/rho)^(1/ndim); 1.2 gives ~57 neighbours in 3D (eq 2.7)
      h_tolerance     the h iteration stops when a Newton step changes h by less than this
                      fraction of h; the density then matches the sum to ~h_tolerance^2
      min_neighbours  neighbour-number floor: where eq 2.7's h holds fewer neighbours within 2h,
                      h grows to hold this many and rho is the sum at that h (eq 2.5), the way
                      codes that fix the neighbour number (Bate's ~50) keep h at the lateral
                      spacing of gas compressed in one direction; 0 (default): eq 2.7 alone
      courant         Courant factor C in dt = C h / v_sig
      signal_speed    v_sig of that condition: monaghan1989 (c + h |div v| + 1.2 (alpha c +
                      beta max|mu|), Monaghan 1989, the form of Benz's and Bate's codes; the
                      default) | phantom (c + beta max|mu|, the signal speed of Phantom's Courant
                      condition, Price et al. 2018, with alpha^AV = 1: for gas at rest and
                      alpha = 1 a step 2.2 times longer)
      force_factor    factor f in dt = f sqrt(h/|a|)
      force_criterion which acceleration |a| in that criterion is: total (SPH + external field,
                      the default) | hydro (the SPH acceleration only, so that a smooth external
                      field does not set the hydrodynamic step; orbits are then limited by the
                      Courant condition and dt_max alone)
      integrator      rk2 (thesis, midpoint) | leapfrog (kick-drift-kick)
      timestepping    individual (block steps dt_max/2^n) | global (one step for all)
      dt_max          largest timestep; output times must be multiples of it
      max_bin         deepest block level n (20, Section 2.1)
      limiter_levels  a particle's step is at most 2^limiter_levels times its neighbours' smallest
      wake_up         also cut short the step of a particle whose neighbour has just started a
                      step more than 2^limiter_levels times shorter (Saitoh & Makino 2009), so
                      that gas a shock reaches in mid-step does not sleep through it
      rebuild_growth  rebuild the tree once its leaf boxes have grown by this fraction on average
                      (shear spreads leaves; a bulk motion does not)
      leaf_size       particles per tree leaf
      h_min           a smoothing length below this stops the run (collapse guard); None means
                      1e-6 of the smallest initial h
      gravitational_constant  G in the run's units: self-gravity by the Barnes-Hut tree of
                      `galsph.gravity`, softened by each particle's h (None, the default: none;
                      `galsph.units.G` for kpc, Msun and km/s)
      gravity_theta   the tree's opening angle theta (0.5; 0 < theta <= 1.5)
      gravity_softening  one fixed softening length for every particle instead of its h (None,
                      the default: h, Price & Monaghan 2007, without their grad-h terms, as the
                      engine's SPH forces have none)
      sink_density    gas denser than this (run's units) may form sink particles (`sinks`,
                      Bate, Bonnell & Price 1995; None, the default: no sinks); needs
                      self-gravity and the leapfrog integrator
      sink_radius     the sinks' accretion radius r_acc (run's length unit)
      sink_softening  the sinks' gravitational softening length (None: r_acc/2, Newtonian
                      beyond r_acc)
    """

    # the allowed values of the fields that take a name (command-line choices)
    CHOICES: ClassVar[dict] = {"scheme": tuple(SCHEMES), "eos": EOS_KINDS,
                               "signal_speed": SIGNAL_SPEEDS, "force_criterion": FORCE_CRITERIA,
                               "integrator": INTEGRATORS, "timestepping": TIMESTEPPING}

    ndim: int = 3
    scheme: str = "sph"
    eos: str = "isothermal"
    gamma: float = 5.0 / 3.0
    alpha: float = 1.0
    beta: float | None = None
    alpha_star: float = 0.1
    alpha_init: float | None = None
    c1: float = 0.2
    source_factor: float = 1.0
    epsilon: float = 0.5
    pressure_switch: bool = False
    external_pressure: float = 0.0
    hfact: float = 1.2
    h_tolerance: float = 1e-3
    min_neighbours: int = 0
    courant: float = 0.3
    signal_speed: str = "monaghan1989"
    force_factor: float = 0.25
    force_criterion: str = "total"
    integrator: str = "rk2"
    timestepping: str = "individual"
    dt_max: float = 0.1
    max_bin: int = 20
    limiter_levels: int = 2
    wake_up: bool = True
    rebuild_growth: float = 0.25
    leaf_size: int = 32
    h_min: float | None = None
    gravitational_constant: float | None = None
    gravity_theta: float = 0.5
    gravity_softening: float | None = None
    sink_density: float | None = None
    sink_radius: float | None = None
    sink_softening: float | None = None

    def __post_init__(self):
        def bad(name, why):
            raise ParameterError(name, getattr(self, name), why)

        if self.scheme not in SCHEMES:
            bad("scheme", f"unknown scheme, choose from {', '.join(SCHEMES)}")
        if self.eos not in EOS_KINDS:
            bad("eos", f"choose from {', '.join(EOS_KINDS)}")
        if self.integrator not in INTEGRATORS:
            bad("integrator", f"choose from {', '.join(INTEGRATORS)}")
        if self.timestepping not in TIMESTEPPING:
            bad("timestepping", f"choose from {', '.join(TIMESTEPPING)}")
        if self.force_criterion not in FORCE_CRITERIA:
            bad("force_criterion", f"choose from {', '.join(FORCE_CRITERIA)}")
        if self.signal_speed not in SIGNAL_SPEEDS:
            bad("signal_speed", f"choose from {', '.join(SIGNAL_SPEEDS)}")
        if self.ndim not in (1, 2, 3):
            bad("ndim", "must be 1, 2 or 3")
        if not self.gamma > 1.0:
            bad("gamma", "must exceed 1 for the adiabatic equation of state")
        for name in ("alpha", "alpha_star", "c1", "source_factor", "epsilon",
                     "external_pressure"):
            if not getattr(self, name) >= 0.0:
                bad(name, "must be >= 0")
        if self.beta is not None and not self.beta >= 0.0:
            bad("beta", "must be >= 0")
        if self.alpha_init is not None and not self.alpha_init >= 0.0:
            bad("alpha_init", "must be >= 0")
        if self.epsilon > 1.0:
            bad("epsilon", "XSPH epsilon must lie in [0, 1]")
        for name in ("hfact", "h_tolerance", "courant", "force_factor", "dt_max",
                     "rebuild_growth"):
            if not getattr(self, name) > 0.0:
                bad(name, "must be > 0")
        if self.h_min is not None and not self.h_min > 0.0:
            bad("h_min", "must be > 0")
        if not 1 <= self.max_bin <= 40:
            bad("max_bin", "must lie in 1..40")
        if self.limiter_levels < 1:
            bad("limiter_levels", "must be >= 1")
        if self.leaf_size < 2:
            bad("leaf_size", "must be >= 2")
        if self.gravitational_constant is not None and not self.gravitational_constant > 0.0:
            bad("gravitational_constant", "must be > 0 (None: no self-gravity)")
        if not 0.0 < self.gravity_theta <= 1.5:
            bad("gravity_theta", "must lie in (0, 1.5]")
        if self.gravity_softening is not None and not self.gravity_softening > 0.0:
            bad("gravity_softening", "must be > 0 (None: each particle's h)")
        if self.sink_density is not None:
            if not self.sink_density > 0.0:
                bad("sink_density", "must be > 0 (None: no sinks)")
            if self.gravitational_constant is None:
                bad("sink_density", "sink particles need self-gravity "
                    "(gravitational_constant)")
            if self.integrator != "leapfrog":
                bad("sink_density", "sink particles need the leapfrog integrator")
            if self.sink_radius is None or not self.sink_radius > 0.0:
                bad("sink_radius", "must be > 0 when sinks are on")
        for name in ("sink_radius", "sink_softening"):
            if getattr(self, name) is not None and not getattr(self, name) > 0.0:
                bad(name, "must be > 0")
        if not (isinstance(self.min_neighbours, (int, np.integer)) and self.min_neighbours >= 0):
            bad("min_neighbours", "must be an integer >= 0")

    @property
    def use_xsph(self):
        return SCHEMES[self.scheme][0]

    @property
    def variable_alpha(self):
        return SCHEMES[self.scheme][1]

    @property
    def xsph_epsilon(self):
        """The epsilon actually applied: 0 for the schemes without XSPH."""
        return self.epsilon if self.use_xsph else 0.0

    @property
    def initial_alpha(self):
        if not self.variable_alpha:
            return self.alpha
        return self.alpha_star if self.alpha_init is None else self.alpha_init

    @property
    def beta_fixed(self):
        """beta as a number, or -1 meaning 'twice the pair's alpha'."""
        return -1.0 if self.beta is None else float(self.beta)

    def sink_eps(self):
        """The sinks' softening length: `sink_softening`, or half the accretion radius."""
        return self.sink_softening if self.sink_softening is not None else 0.5 * self.sink_radius

    def as_dict(self):
        return asdict(self)

    @classmethod
    def from_dict(cls, d):
        names = {f.name for f in fields(cls)}
        unknown = sorted(set(d) - names)
        if unknown:
            raise ValueError(f"unknown SPH parameter(s): {', '.join(unknown)}")
        return cls(**d)
