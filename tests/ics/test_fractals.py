"""Elmegreen (1997) fractals of thesis Section 3.2.2."""
import numpy as np
import pytest

from galsph.analysis.filling import box_counting_dimension, filling_factor
from galsph.ics.fractals import (THESIS_FRACTALS, elmegreen_fractal, fractal_dimension,
                                 fractal_particles, scale_into_cube)


def test_thesis_dimensions():
    assert fractal_dimension(2.1, 5) == pytest.approx(2.17, abs=0.01)
    assert fractal_dimension(2.5, 12) == pytest.approx(2.71, abs=0.01)


@pytest.mark.parametrize("name,levels,tol", [("2.2D", 7, 0.1), ("2.7D", 6, 0.35)])
def test_box_counting_recovers_the_dimension(name, levels, tol):
    """N(eps) over the middle scales (cube sides 3 L^-k, k = 2 .. H-2) grows as eps^-D with
    D = log N / log L: within 0.1 for the 2.2D fractal; the 2.7D one counts lower (~2.45),
    since its 12 sub-cubes of side 1/2.5 fill 77% of their parent and overlap."""
    p = THESIS_FRACTALS[name]
    x = fractal_particles(p["L"], p["N"], levels, None, seed=3)
    assert x.shape[0] == p["N"] ** levels
    sides = 3.0 * p["L"] ** -np.arange(2.0, levels - 1.0)
    d = box_counting_dimension(x, (-1.5,) * 3, (1.5,) * 3, sides)
    assert d == pytest.approx(fractal_dimension(p["L"], p["N"]), abs=tol)
    # a uniform random cloud of as many points is three-dimensional
    u = np.random.default_rng(0).uniform(-1.5, 1.5, x.shape)
    assert box_counting_dimension(u, (-1.5,) * 3, (1.5,) * 3, [3 / 8, 3 / 16]) > 2.95


def test_the_2_7d_fractal_is_the_more_space_filling():
    d = {}
    for name, levels in (("2.2D", 7), ("2.7D", 5)):
        p = THESIS_FRACTALS[name]
        x = fractal_particles(p["L"], p["N"], levels, None, seed=4)
        sides = 3.0 * p["L"] ** -np.arange(2.0, levels - 1.0)
        d[name] = box_counting_dimension(x, (-1.5,) * 3, (1.5,) * 3, sides)
    assert d["2.7D"] > d["2.2D"] + 0.2


def test_scaled_into_the_thesis_cube_and_seeded():
    x = fractal_particles(2.5, 12, 3, None, seed=5)
    assert x.min() >= -1.5 - 1e-12 and x.max() <= 1.5 + 1e-12
    assert np.isclose(np.ptp(x, axis=0).max(), 3.0)
    np.testing.assert_array_equal(x, fractal_particles(2.5, 12, 3, None, seed=5))
    sub = fractal_particles(2.5, 12, 3, 500, seed=5)
    assert sub.shape == (500, 3)
    assert {tuple(r) for r in sub} <= {tuple(r) for r in x}


def test_thesis_2_7d_filling_factor():
    """Table 3.1: F = 23% for the 2.7D fractal of 12^6 points (32^3 grid)."""
    x = fractal_particles(2.5, 12, 6, None, seed=1)
    assert 100 * filling_factor(x, (-1.5,) * 3, (1.5,) * 3) == pytest.approx(23, abs=4)


def test_bad_parameters():
    with pytest.raises(ValueError, match="L="):
        elmegreen_fractal(1.0, 5, 3, 1)
    with pytest.raises(ValueError, match="N="):
        elmegreen_fractal(2.0, 1, 3, 1)


def test_scale_into_cube_keeps_shape():
    x = np.array([[0.0, 0.0, 0.0], [1.0, 0.5, 0.25]])
    y = scale_into_cube(x, -1.5, 1.5)
    np.testing.assert_allclose(y[1] - y[0], [3.0, 1.5, 0.75])
