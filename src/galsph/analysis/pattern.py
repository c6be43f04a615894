"""The frame of the spiral pattern and the coordinates the Chapter 4 analyses share.

The gas and the pattern turn clockwise seen from +z (galsph.potentials.galactic). The thesis
draws its maps "in the rotating frame of the potential" and measures the azimuth theta
"clockwise round the disk, i.e. in the direction of gas flow" (Figs 4.9, 4.15, 4.16). Here:

- `to_pattern_frame(x, y, t, omega)`: positions rotated by +Omega_p t (counter-clockwise), which
  undoes the pattern's clockwise turn since t = 0; the rotating frame coincides with the fixed
  one at t = 0, so the potential's minima stay where `GalacticPotential.phi(..., t=0)` has them.
- `flow_azimuth(x, y)`: theta = -atan2(y, x) mod 2 pi, clockwise from +x, in [0, 2 pi). Inside
  corotation (11-13 kpc) the gas overtakes the pattern, so in the pattern frame it moves towards
  increasing theta.
- `minimum_flow_azimuths(spiral, r)`: the potential minima at radius r in that azimuth
  (pattern frame).
- `arm_phase(spiral, x, y)`: the flow azimuth past the nearest minimum upstream, in
  [0, 2 pi / N): 0 at a minimum of the potential, growing downstream. Along an arm it is
  constant, so it separates "across the arm" from "along the arm".
- `lz(x, y, vx, vy)`: the z angular momentum per unit mass, kpc km/s, with the sign the
  thesis plots: positive for the clockwise rotation, L_z = -(x v_y - y v_x) (the inertial
  velocities of the snapshots).
"""
import math

import numpy as np


def pattern_omega(spiral):
    """The pattern speed in rad/Myr (positive; the pattern turns clockwise)."""
    return float(spiral.pattern_speed) * 1e6


def to_pattern_frame(x, y, t_myr, omega):
    """(x', y') of positions (kpc) at time t (Myr) in the frame of a pattern turning clockwise
    at omega rad/Myr (rotated by +omega t); the frame is the fixed one at t = 0."""
    a = omega * float(t_myr)
    c, s = math.cos(a), math.sin(a)
    x = np.asarray(x, dtype=np.float64)
    y = np.asarray(y, dtype=np.float64)
    return c * x - s * y, s * x + c * y


def flow_azimuth(x, y):
    """Clockwise azimuth from +x in [0, 2 pi) (radians): the direction the gas flows."""
    return np.mod(-np.arctan2(np.asarray(y, dtype=np.float64), np.asarray(x, dtype=np.float64)),
                  2.0 * np.pi)


def minimum_flow_azimuths(spiral, r):
    """The N potential minima at radius r (kpc) as clockwise azimuths in the pattern frame,
    sorted, shape r.shape + (N,)."""
    ccw = spiral.minimum_azimuths(r, t=0.0)
    return np.sort(np.mod(-ccw, 2.0 * np.pi), axis=-1)


def _past_first_minimum(spiral, x, y):
    """Clockwise azimuth of pattern-frame positions (kpc) past arm 0's potential minimum at
    their radius (unwrapped): the minimum of arm k at radius r is at ccw azimuth
    ln(r/r0)/tan(alpha) + 2 pi k/N (t = 0)."""
    x = np.asarray(x, dtype=np.float64)
    y = np.asarray(y, dtype=np.float64)
    r = np.hypot(x, y)
    first_min = np.mod(-np.log(r / spiral.r0) / math.tan(math.radians(spiral.pitch_angle)),
                       2.0 * np.pi)
    return flow_azimuth(x, y) - first_min


def arm_phase(spiral, x, y):
    """Clockwise azimuth past the nearest potential minimum upstream, in [0, 2 pi / N), of
    pattern-frame positions (kpc); constant along a (logarithmic) arm."""
    return np.mod(_past_first_minimum(spiral, x, y), 2.0 * np.pi / spiral.n_arms)


def arm_index(spiral, x, y):
    """Which of the N arms (0..N-1) a pattern-frame position has just passed (its nearest
    minimum upstream)."""
    width = 2.0 * np.pi / spiral.n_arms
    return ((np.mod(_past_first_minimum(spiral, x, y), 2.0 * np.pi) // width).astype(np.int64)
            % spiral.n_arms)


def arm_curve(spiral, r, arm, phase):
    """Pattern-frame (x, y) of the curve of constant arm phase `phase` (rad past the minimum)
    behind minimum `arm` (0..N-1), at radii r (kpc): an arm ridge, or a line parallel to it."""
    r = np.asarray(r, dtype=np.float64)
    first_min = np.mod(-np.log(r / spiral.r0) / math.tan(math.radians(spiral.pitch_angle)),
                       2.0 * np.pi)
    theta = first_min + 2.0 * np.pi * arm / spiral.n_arms + phase
    return r * np.cos(-theta), r * np.sin(-theta)


def lz(x, y, vx, vy):
    """z angular momentum per unit mass (kpc km/s), positive for clockwise rotation."""
    return -(np.asarray(x) * np.asarray(vy) - np.asarray(y) * np.asarray(vx))


def snapshot_potential(ds, name="snapshot"):
    """The GalacticPotential a disk dataset was made in: its `potential` attribute (YAML, as
    `galsph settle` and `galsph ics` write it) or the `potential` of its `config` attribute
    (as `galsph disk` writes it into every snapshot); an empty mapping means the thesis's.  A
    dataset that records neither, or whose `potential_class` names another potential, is an
    InputError (its message starting with `name`): no potential is assumed for it.  (Datasets
    written before `potential_class` was recorded are read by their parameters alone.)"""
    import yaml

    from ..errors import InputError
    from ..potentials import NO_POTENTIAL, potential_from

    kind = ds.attrs.get("potential_class", "GalacticPotential")
    if kind != "GalacticPotential":
        made_in = "no potential" if kind == NO_POTENTIAL else f"a {kind}"
        raise InputError(f"{name}: it was made in {made_in}, not the galactic potential of a "
                         "disk run")

    def mapping(text, what):
        try:
            value = yaml.safe_load(text)
        except yaml.YAMLError:
            raise InputError(f"{name}: its {what} is not YAML") from None
        if not isinstance(value, dict) and value is not None:
            raise InputError(f"{name}: its {what} is not a YAML mapping")
        return value

    options = mapping(ds.attrs.get("potential", ""), "`potential` attribute")
    if options is None:
        config = mapping(ds.attrs.get("config", ""), "`config` attribute") or {}
        options = config.get("potential")
        if options is not None and not isinstance(options, dict):
            raise InputError(f"{name}: the `potential` of its `config` is not a mapping")
    if options is None:
        raise InputError(f"{name}: it does not record the potential it was run in (no "
                         "`potential` attribute, no `potential` in its `config`)")
    try:
        return potential_from("GalacticPotential", options)
    except ValueError as exc:
        raise InputError(f"{name}: its potential: {exc}") from None


def snapshot_time(ds):
    """A snapshot's time in Myr."""
    return float(ds.attrs.get("time", 0.0))


def pattern_positions(ds, spiral=None):
    """Pattern-frame x, y (kpc) of a disk snapshot (Dataset with x, y and attribute time)."""
    if spiral is None:
        spiral = snapshot_potential(ds).spiral
    if spiral is None:
        return ds["x"].values.astype(float), ds["y"].values.astype(float)
    return to_pattern_frame(ds["x"].values, ds["y"].values, snapshot_time(ds),
                            pattern_omega(spiral))
