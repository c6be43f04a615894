"""The live stellar disk's initial conditions (galsph.ics.stellar_disk): the drawn particles have
the model's surface density, heights, dispersions, Toomre Q and rotation; the model's rotation
curve is the thesis's at r_match and its stars' pull is the particles' own."""
import math

import numpy as np
import pytest
from scipy.integrate import quad

from galsph.errors import ParameterError
from galsph.gravity.tree import GravityTree
from galsph.ics.stellar_disk import StellarDiskModel, make_stellar_disk, model_of
from galsph.potentials import GalacticPotential


@pytest.fixture(scope="module")
def drawn():
    model = StellarDiskModel()
    ds = make_stellar_disk(model, 200_000, seed=3)
    x, y = ds["x"].values, ds["y"].values
    r = np.hypot(x, y)
    cos_t, sin_t = x / r, y / r
    v_r = ds["vx"].values * cos_t + ds["vy"].values * sin_t
    v_theta = -ds["vx"].values * sin_t + ds["vy"].values * cos_t
    return model, ds, r, v_r, v_theta


def test_surface_density_holds_the_disk_mass():
    model = StellarDiskModel(disk_mass=2e10, scale_length=2.5, r_max=12.0)
    mass, _ = quad(lambda r: 2 * math.pi * r * float(model.surface_density(r)), 0.0, model.r_max)
    assert mass == pytest.approx(2e10, rel=1e-9)


def test_total_circular_speed_is_the_thesis_one_at_r_match():
    model = StellarDiskModel()
    thesis = GalacticPotential(spiral=False).circular_velocity(model.r_match)
    assert math.sqrt(model.circular_velocity2(model.r_match)) == pytest.approx(thesis, rel=1e-12)
    assert model.rigid_parameters()["spiral"] is False
    assert model.rigid_parameters()["v0"] < 220.0


def test_drawn_profile_heights_and_mass(drawn):
    model, ds, r, _, _ = drawn
    assert float(ds["mass"].sum()) == pytest.approx(model.disk_mass, rel=1e-12)
    edges = np.arange(1.0, 13.0, 2.0)
    counts, _ = np.histogram(r, edges)
    sigma = counts * (model.disk_mass / r.size) / (math.pi * np.diff(edges ** 2))
    expected = [quad(lambda s: 2 * math.pi * s * float(model.surface_density(s)), a, b)[0]
                / (math.pi * (b * b - a * a)) for a, b in zip(edges[:-1], edges[1:])]
    assert np.allclose(sigma, expected, rtol=4 / np.sqrt(counts.min()))
    assert r.max() <= model.r_max
    # sech^2(z/z0) has variance z0^2 pi^2 / 12
    assert np.std(ds["z"].values) == pytest.approx(model.scale_height * math.pi / math.sqrt(12),
                                                   rel=0.01)


def test_drawn_dispersions_give_the_toomre_q(drawn):
    model, ds, r, v_r, v_theta = drawn
    for lo, hi in ((2.0, 2.5), (4.0, 4.5), (6.0, 6.5), (8.0, 8.5)):
        k = (r >= lo) & (r < hi)
        rm = float(np.mean(r[k]))
        n = int(k.sum())
        assert np.std(v_r[k]) == pytest.approx(float(model.sigma_r(rm)), rel=0.03 + 3 / n ** 0.5)
        assert model.toomre_q(rm, np.std(v_r[k])) == pytest.approx(model.q_toomre,
                                                                   rel=0.03 + 3 / n ** 0.5)
        assert np.std(ds["vz"].values[k]) == pytest.approx(float(model.sigma_z(rm)), rel=0.04)
        # clockwise rotation at the Jeans equation's mean speed, below the circular speed
        assert -np.mean(v_theta[k]) == pytest.approx(float(model.mean_rotation(rm)), rel=0.01)
        assert float(model.mean_rotation(rm)) < math.sqrt(float(model.circular_velocity2(rm)))


def test_freeman_pull_is_the_particles_own():
    """The thin exponential disk's circular speed (Freeman 1970) against the tree pull of a
    thin realisation of it (2e5 particles), averaged round rings: within 4% at 3-9 kpc, where
    the particles' noise is about 1% and the softening and thickness take about 1% off."""
    model = StellarDiskModel(scale_height=0.02, softening=0.1)
    ds = make_stellar_disk(model, 200_000, seed=5)
    tree = GravityTree(np.stack([ds[a].values for a in ("x", "y", "z")], axis=1),
                       ds["mass"].values, model.softening)
    radii = np.array([3.0, 5.0, 7.0, 9.0])
    phi = np.linspace(0, 2 * np.pi, 96, endpoint=False)
    pts = np.stack([np.outer(radii, np.cos(phi)).ravel(), np.outer(radii, np.sin(phi)).ravel(),
                    np.zeros(radii.size * phi.size)], axis=1)
    acc, _ = tree.at_points(pts, model.softening)
    a_r = (acc[:, 0] * pts[:, 0] + acc[:, 1] * pts[:, 1]) / np.hypot(pts[:, 0], pts[:, 1])
    vc2 = -(a_r.reshape(radii.size, phi.size).mean(axis=1)) * radii
    assert np.allclose(vc2, model.stars_vc2(radii), rtol=0.04)


def test_same_seed_same_disk_and_model_round_trip():
    model = StellarDiskModel(q_toomre=1.7)
    a, b = make_stellar_disk(model, 500, seed=9), make_stellar_disk(model, 500, seed=9)
    assert all(np.array_equal(a[v].values, b[v].values) for v in ("x", "vy", "z"))
    assert model_of(a) == model
    assert not np.array_equal(a["x"].values, make_stellar_disk(model, 500, seed=8)["x"].values)


@pytest.mark.parametrize("field, value", [("disk_mass", -1.0), ("q_toomre", 0.0),
                                          ("softening", float("nan")), ("r_max", 2.0),
                                          ("disk_mass", 3e11)])
def test_bad_models_name_the_field(field, value):
    with pytest.raises(ParameterError) as err:
        StellarDiskModel(**{field: value})
    assert err.value.field == field


def test_units_of_the_drawn_disk(drawn):
    _, ds, _, _, _ = drawn
    assert ds["x"].attrs["units"] == "kpc" and ds["vz"].attrs["units"] == "km s-1"
    assert ds["mass"].attrs["units"] == "Msun"
