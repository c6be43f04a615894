"""Uniform and clumpy distributions of thesis Sections 3.2.1-3.2.2."""
import numpy as np
import pytest

from galsph.analysis.filling import filling_factor
from galsph.ics.clumps import (clump_count_for_filling, lattice_in_box, nested_clumps,
                               uniform_clumps)

LO, HI, PER = (-1.5, -1.0, -1.0), (1.5, 1.0, 1.0), (False, True, True)


def test_lattice_fills_the_box_periodically():
    x, d = lattice_in_box(LO, HI, 5000, PER)
    assert abs(x.shape[0] - 5000) < 0.2 * 5000
    assert np.isclose(2.0 / d, round(2.0 / d))
    assert filling_factor(x, LO, HI, grid=8) == 1.0


def test_clumps_do_not_overlap_and_have_density_one():
    x, m, centres = uniform_clumps(0.1, 20000, LO, HI, PER, seed=2, n_clumps=40)
    d = centres[:, None, :] - centres[None, :, :]
    for a in (1, 2):
        d[..., a] -= 2.0 * np.rint(d[..., a] / 2.0)
    dist = np.sqrt((d ** 2).sum(axis=2)) + np.eye(40) * 10
    assert dist.min() >= 0.2
    assert np.all(centres[:, 0] - 0.1 >= LO[0]) and np.all(centres[:, 0] + 0.1 <= HI[0])
    # density 1: mass per clump over its volume
    assert x.shape[0] * m / (40 * 4 / 3 * np.pi * 0.1 ** 3) == pytest.approx(1.0, rel=0.03)


def test_clump_count_reproduces_the_filling_factor():
    n = clump_count_for_filling(0.1, 0.12, LO, HI, PER, seed=1, n_particles=50000)
    x, _, _ = uniform_clumps(0.1, 50000, LO, HI, PER, seed=1, n_clumps=n)
    below, _, _ = uniform_clumps(0.1, 50000, LO, HI, PER, seed=1, n_clumps=n - 1)
    assert filling_factor(x, LO, HI) >= 0.12 > filling_factor(below, LO, HI)


def test_nested_clumps_levels():
    x, m, level, n_large = nested_clumps(30000, LO, HI, PER, seed=4, n_large=10)
    frac = np.bincount(level) / level.size
    np.testing.assert_allclose(frac, [0.25, 0.25, 0.5], atol=0.03)
    assert n_large == 10 and m == pytest.approx(1 / 30000)


def test_too_many_clumps_is_refused():
    with pytest.raises(ValueError, match="cannot reach|could not place"):
        clump_count_for_filling(0.4, 0.99, LO, HI, PER, seed=1, n_particles=2000)
