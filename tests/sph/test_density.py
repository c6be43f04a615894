"""Density by summation (eq 2.5), h consistent with it (eq 2.7), div v and neighbour counts."""
from pathlib import Path

import numpy as np
import pytest

from particles import clumpy, lattice, periodic_box
from galsph.sph import Box, Simulation, SPHParameters
from galsph.sph.kernel import kernel_array


def evaluated(x, box, ndim=3, v=None, h=None, **params):
    n = x.shape[0]
    sim = Simulation(x, np.zeros_like(x) if v is None else v, np.full(n, 1.0 / n),
                     SPHParameters(ndim=ndim, **params), box=box, h=h, cs=1.0)
    sim.advance_to(0.0)
    return sim


@pytest.mark.parametrize("ndim,n_side", [(1, 64), (2, 32), (3, 14)])
def test_uniform_lattice_density_within_one_percent(ndim, n_side):
    sim = evaluated(lattice(n_side, ndim), periodic_box(ndim), ndim=ndim)
    assert np.allclose(sim.rho, 1.0, rtol=0.01)
    assert sim.rho.std() < 1e-5  # sites are equivalent; h converges to ~h_tolerance^2


def test_neighbour_count_3d():
    """hfact = 1.2 gives (4 pi / 3)(2.4)^3 - 1 ~ 57 neighbours on a jittered lattice."""
    sim = evaluated(lattice(16, jitter=0.1), periodic_box())
    stats = sim.neighbour_stats()
    assert 52 < stats["mean"] < 62


@pytest.mark.parametrize("tolerance,rtol", [(1e-3, 1e-4), (1e-7, 1e-12)])
def test_h_and_rho_consistent_on_clumpy_distribution(tolerance, rtol):
    """h_i = hfact (m_i/rho_i)^(1/3) exactly, and rho_i equals the direct sum over all particles
    with the particle's own h (eq 2.5) to O(h_tolerance^2), where the density varies by 10^4."""
    x = clumpy(3000)
    sim = evaluated(x, Box(), h_tolerance=tolerance)  # open box; h starts from a crude estimate
    order = sim.sorted_by_id()
    h, rho, xs = sim.h[order], sim.rho[order], sim.x[order]
    m = 1.0 / x.shape[0]
    assert rho.max() / rho.min() > 1e4
    assert np.allclose(h, 1.2 * (m / rho) ** (1 / 3), rtol=1e-14)
    direct = np.array([m * kernel_array(np.linalg.norm(xs - xs[i], axis=1), h[i], 3).sum()
                       for i in range(0, x.shape[0], 7)])
    assert np.allclose(rho[::7], direct, rtol=rtol)


@pytest.mark.parametrize("box_kind", ["open", "reflective"])
def test_divergence_of_linear_field(box_kind):
    """v = A (x - x0) gives div v = trace(A) at interior particles.  On a cubic lattice with
    hfact = 1.2 the SPH gradient carries a discretisation error of about 2%, the same at every
    site and for every A (cubic symmetry), so the estimate is c trace(A) with c ~ 0.98."""
    x = lattice(14)
    box = Box(("reflective",) * 3, (0, 0, 0), (1, 1, 1)) if box_kind == "reflective" else Box()
    ratios = []
    for a in (np.array([[0.3, 0.1, 0.0], [0.0, -0.5, 0.2], [0.1, 0.0, 0.4]]),
              np.diag([1.0, 0.0, 0.0])):
        sim = evaluated(x, box, v=(x - 0.5) @ a.T, h=1.2 / 14, h_tolerance=1e-8)
        inner = np.all(np.abs(sim.x - 0.5) < 0.25, axis=1)
        ratios.append(sim.divv[inner] / np.trace(a))
    assert np.allclose(ratios[0], ratios[0][0], rtol=1e-9)
    assert np.allclose(ratios[1], ratios[0][0], rtol=1e-9)
    assert ratios[0][0] == pytest.approx(1.0, abs=0.03)


def test_reflective_walls_complete_the_density():
    """Mirror images give wall particles the density of the interior (without them a face
    particle would have ~60% of it).  On a perfect lattice the h equation is nearly flat where a
    neighbour shell enters, so particles starting from different guesses agree to ~1e-8."""
    sim = evaluated(lattice(12), Box(("reflective",) * 3, (0, 0, 0), (1, 1, 1)),
                    h_tolerance=1e-8)
    assert np.allclose(sim.rho, sim.rho.mean(), rtol=1e-7)


def test_h_solve_from_a_flat_start_converges():
    """Where f(h) is nearly flat at the starting h, an unlimited Newton step lands near h = 0
    and 60 iterations do not climb back (status FAILED before the steps were limited); with
    the factor-2 limit the solve converges, and to a root of eq 2.7 with the summed density."""
    from galsph.sph.density import OK, _solve_h
    from galsph.sph.kernel import kernel_array

    data = np.loadtxt(Path(__file__).parent / "data" / "h_plateau_separations.txt")
    h0, r = data[0], data[1:]
    n = r.size
    h, rho, _, nn, status = _solve_h(1.0, h0, np.inf, n, r, np.ones(n), np.zeros(n),
                                     np.empty((3, n)), 3, 1.2, 1e-3, 0, False)
    assert status == OK
    rho_sum = kernel_array(np.concatenate([[0.0], r]), h, 3).sum()
    assert rho == pytest.approx(rho_sum, rel=1e-4)
    assert rho == pytest.approx((1.2 / h) ** 3, rel=1e-12)
    assert nn == np.count_nonzero(r < 2.0 * h)


def _column_neighbours(spacing=0.01, lateral=0.125, rows=3, per_row=200):
    """Separations from a particle of a column of spacing `spacing` along x to the particles of
    its own and the neighbouring columns `lateral` apart: gas compressed in x only (Fig 2.9)."""
    k = np.arange(-per_row, per_row + 1)
    pts = [(i * spacing, jy * lateral, jz * lateral) for i in k
           for jy in range(-rows, rows + 1) for jz in range(-rows, rows + 1)]
    r = np.linalg.norm(np.array(pts), axis=1)
    return np.sort(r[r > 0])


def test_neighbour_floor_holds_h_at_the_lateral_spacing():
    """Columns 0.01 apart in x and 0.125 across (a 100-fold compression in x of a lattice of
    spacing 1/8): eq 2.7 alone settles on h ~ 2 hfact^3 spacing / 3, inside the particle's own
    column, where the 3D sum sees a line and rho runs away; the floor of 50 neighbours holds h
    across the neighbouring columns, and rho is then the sum at that h (eq 2.5)."""
    from galsph.sph.density import OK, _solve_h
    from galsph.sph.kernel import kernel_array

    r = _column_neighbours()
    n = r.size
    args = (n, r, np.ones(n), np.zeros(n), np.empty((3, n)), 3, 1.2, 1e-3)
    h0, rho0, _, nn0, st0 = _solve_h(1.0, 0.05, np.inf, *args, 0, False)
    h1, rho1, _, nn1, st1 = _solve_h(1.0, 0.05, np.inf, *args, 50, False)
    assert st0 == st1 == OK
    assert 2.0 * h0 < 0.125 and nn0 < 50  # within its own column
    assert nn1 >= 50 and nn1 == np.count_nonzero(r < 2.0 * h1)
    assert np.count_nonzero(r < 2.0 * h1 * (1 - 1e-6)) < 50  # no wider than it must be
    assert 2.0 * h1 > 0.125  # reaches the next columns
    assert rho1 == pytest.approx(kernel_array(np.concatenate([[0.0], r]), h1, 3).sum(),
                                 rel=1e-12)
    mean = 1.0 / (0.01 * 0.125 ** 2)  # mass per volume of the columns
    assert abs(np.log(rho1 / mean)) < abs(np.log(rho0 / mean))
    assert 0.5 < rho1 / mean < 2.0 < rho0 / mean
    # a floor below the count eq 2.7 already has changes nothing
    assert _solve_h(1.0, 0.05, np.inf, *args, nn0, False) == (h0, rho0, *_solve_h(
        1.0, 0.05, np.inf, *args, 0, False)[2:])


@pytest.mark.parametrize("squeeze", [1.0, 0.3, 0.1, 0.01])
def test_floor_shortcut_gives_the_newton_answer(squeeze):
    """A particle the floor held at its last solve skips the Newton iterations where the floor
    certainly binds (`_floor_certain`).  Neighbours at random in a cube of side 1/2 squeezed in
    x by `squeeze`: for every floor from 1 to 150 neighbours and every starting h the answer is
    the full solve's, to the bit, and the shortcut is taken where, and only where, eq 2.7's
    root lies below FLOOR_MARGIN times the floor's h."""
    from galsph.sph.density import FLOOR_MARGIN, _floor_certain, _solve_h

    rng = np.random.default_rng(3)
    pts = rng.uniform(-0.25, 0.25, (400, 3)) * (squeeze, 1.0, 1.0)
    r = np.linalg.norm(pts, axis=1)
    n = r.size
    fm = np.full(n, 1.0 / 64.0)  # a particle per 1/64 of the cube before the squeeze
    fdvdx = rng.normal(size=n)
    args = (n, r, fm, fdvdx, np.empty((3, n)), 3, 1.2, 1e-3)
    mi = 1.0 / 64.0
    h27 = _solve_h(mi, 0.05, np.inf, *args, 0, False)[0]
    taken = certain = 0
    for n_min in range(1, 151):
        for h_start in (0.02, 0.05, 0.1, 0.2):
            full = _solve_h(mi, h_start, np.inf, *args, n_min, False)
            assert _solve_h(mi, h_start, np.inf, *args, n_min, True) == full
        taken += _floor_certain(mi, np.inf, n, r, fm, 3, 1.2, 1e-3, n_min, np.empty((2, n))) > 0
        certain += h27 < FLOOR_MARGIN * 0.5 * np.sort(r)[n_min - 1]
    assert taken == certain and 0 < taken < 150
