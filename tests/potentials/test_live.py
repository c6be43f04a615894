"""The live stellar disk's potential (galsph.potentials.live): at a snapshot's time it is the rigid
part plus the tree of that snapshot's stars; between snapshots the stars follow the run to the
Hermite interpolation's accuracy; outside the run it refuses; a dataset's record rebuilds it."""
import shutil

import numpy as np
import pytest

from galsph.experiments.stellar_disk import run_stellar_disk
from galsph.gravity.tree import GravityTree
from galsph.ics.stellar_disk import StellarDiskModel, make_stellar_disk
from galsph.io import read_dataset
from galsph.names import star_snapshot_name
from galsph.potentials import LiveStellarDisk, potential_from


@pytest.fixture(scope="module")
def run(tmp_path_factory):
    """Snapshots every 1 Myr of a 3000-star disk (10 Myr), and a copy with every 5th only."""
    fine = tmp_path_factory.mktemp("fine")
    ics = make_stellar_disk(StellarDiskModel(), 3000, seed=6)
    paths = run_stellar_disk(ics, fine, 10.0, dt=0.5, snapshot_every=1.0, threads=1)
    coarse = tmp_path_factory.mktemp("coarse")
    for t in (0.0, 5.0, 10.0):
        shutil.copy(fine / star_snapshot_name(t), coarse / star_snapshot_name(t))
    return fine, coarse, paths


def _positions(path):
    ds = read_dataset(path)
    return np.stack([ds[a].values for a in ("x", "y", "z")], axis=1), ds


def test_at_a_snapshot_it_is_rigid_plus_the_stars_tree(run):
    fine, _, paths = run
    pot = LiveStellarDisk(fine)
    x, ds = _positions(paths[3])
    assert np.array_equal(pot.star_positions(3.0), x)
    pts = np.array([[8.0, 0.0, 0.0], [0.0, -6.5, 0.1], [3.0, 4.0, -0.2]])
    tree = GravityTree(x, ds["mass"].values, pot.softening)
    star_acc, star_phi = tree.at_points(pts, pot.softening, pot.theta)
    rigid = pot.rigid.acceleration(pts[:, 0], pts[:, 1], pts[:, 2], 3.0)
    got = pot.acceleration(pts[:, 0], pts[:, 1], pts[:, 2], 3.0)
    for k in range(3):
        assert np.allclose(got[k], rigid[k] + star_acc[:, k], rtol=1e-13, atol=0)
    phi = pot.phi(pts[:, 0], pts[:, 1], pts[:, 2], 3.0)
    assert np.allclose(phi, pot.rigid.phi(pts[:, 0], pts[:, 1], pts[:, 2], 3.0) + star_phi,
                       rtol=1e-13)


def test_hermite_interpolation_follows_the_stars(run):
    """From snapshots 5 Myr apart, the stars' positions at 1-4 Myr lie within 5e-3 kpc of the run
    for 99% of them (median 1-2.4e-4; the worst, 8e-3, within 0.3 kpc of the centre), against
    a softening of 0.1 kpc; a straight line between the ends is about 100 times worse."""
    fine, coarse, _ = run
    pot = LiveStellarDisk(coarse)
    x0, _ = _positions(fine / star_snapshot_name(0.0))
    x5, _ = _positions(fine / star_snapshot_name(5.0))
    for t in (1.0, 2.0, 3.0, 4.0):
        truth, _ = _positions(fine / star_snapshot_name(t))
        err = np.linalg.norm(pot.star_positions(t) - truth, axis=1)
        linear = np.linalg.norm(x0 + (x5 - x0) * t / 5.0 - truth, axis=1)
        assert np.percentile(err, 99) < 5e-3 and np.median(err) < 5e-4
        assert np.max(err) < 0.02
        assert np.median(linear) > 50 * np.median(err)


def test_outside_the_run_it_refuses(run):
    fine, _, _ = run
    pot = LiveStellarDisk(fine)
    with pytest.raises(ValueError, match="outside the stellar disk's run"):
        pot.acceleration(np.array([8.0]), np.array([0.0]), np.array([0.0]), 10.5)
    with pytest.raises(ValueError, match="at least two"):
        LiveStellarDisk(fine / "nothing-here")


def test_a_dataset_record_rebuilds_it(run):
    fine, _, _ = run
    pot = LiveStellarDisk(fine)
    again = potential_from(pot.class_name, pot.parameters())
    args = (np.array([7.0, -5.0]), np.array([1.0, 2.0]), np.array([0.0, 0.05]), 6.3)
    assert np.array_equal(np.array(pot.acceleration(*args)), np.array(again.acceleration(*args)))
