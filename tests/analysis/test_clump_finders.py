"""The grid clump finders CF1 and CF2 (thesis Section 6.2.1; Williams et al. 1994) and the
properties of their clumps (galsph.analysis.clumps)."""
import math

import numpy as np
import pytest

from galsph.analysis.clumps import cf1, cf2, clump_properties
from galsph.errors import InputError

FINDERS = [cf1, cf2]


def blobs(shape, centres, sigma_cells=2.0, amplitude=10.0):
    """Sum of Gaussians with peaks on cell centres (iy, ix); one amplitude or one per blob."""
    iy, ix = np.indices(shape)
    amps = np.broadcast_to(amplitude, len(centres))
    return sum(a * np.exp(-((iy - cy) ** 2 + (ix - cx) ** 2) / (2 * sigma_cells ** 2))
               for a, (cy, cx) in zip(amps, centres))


def assert_consecutive(labels):
    found = np.unique(labels[labels > 0])
    np.testing.assert_array_equal(found, np.arange(1, found.size + 1))


@pytest.mark.parametrize("finder", FINDERS)
def test_separated_blobs_give_one_clump_each_with_the_mass_above_threshold(finder):
    centres = [(8, 8), (8, 30), (28, 18)]
    grid = blobs((40, 40), centres, amplitude=[10.0, 6.0, 3.0])
    threshold = 1.0
    labels = finder(grid, threshold)
    assert labels.shape == grid.shape and labels.max() == 3
    assert_consecutive(labels)
    props = clump_properties(labels, grid, 0.005, -1.0, 2.0)
    assert len(props) == 3
    for cy, cx in centres:
        lab = labels[cy, cx]
        near = (np.indices(grid.shape) - np.array([cy, cx])[:, None, None]) ** 2
        region = (near.sum(axis=0) < 12 ** 2) & (grid >= threshold)
        np.testing.assert_array_equal(labels == lab, region)
        row = props.set_index("label").loc[lab]
        assert row["mass"] == pytest.approx(grid[region].sum(), rel=1e-12)
        assert row["peak"] == grid[cy, cx]
        assert not row["touches_edge"]
        # a symmetric blob is centred on its peak cell
        assert row["x_centre_kpc"] == pytest.approx(-1.0 + (cx + 0.5) * 0.005, abs=1e-12)
        assert row["y_centre_kpc"] == pytest.approx(2.0 + (cy + 0.5) * 0.005, abs=1e-12)


def test_touching_blobs_merge_in_cf1_and_split_in_cf2():
    # peaks 10 cells apart on row 15; the saddle between them, (15, 19), has 4.49
    grid = blobs((30, 40), [(15, 14), (15, 24)], amplitude=[10.0, 8.0], sigma_cells=3.0)
    threshold = 0.5
    one = cf1(grid, threshold)
    assert one.max() == 1
    above_saddle = cf1(grid, 4.5)
    assert above_saddle.max() == 2
    split = {}
    for rule in ("highest", "nearest"):
        two = cf2(grid, threshold, rule=rule)
        assert two.max() == 2
        assert two[15, 14] == 1 and two[15, 24] == 2  # label 1 holds the highest peak
        np.testing.assert_array_equal(two > 0, one > 0)  # every selected cell is assigned
        # above the saddle the two clumps are CF1's two islands
        np.testing.assert_array_equal(two[above_saddle > 0], above_saddle[above_saddle > 0])
        split[rule] = two
    # "nearest" cuts at the saddle's column (ties there go to the higher peak); "highest" lets
    # the higher clump wrap round the lower one at low levels
    ix = np.indices(grid.shape)[1]
    np.testing.assert_array_equal(split["nearest"], np.where(ix <= 19, 1, 2) * (one > 0))
    assert np.count_nonzero(split["highest"] == 1) > np.count_nonzero(split["nearest"] == 1)
    assert np.any(split["highest"][:, 20:] == 1)


def test_saddle_cell_goes_to_the_highest_or_to_the_nearest_peak():
    # row 1: a high peak (10) falling to 7 over four cells, a saddle (1), a low peak (5);
    # the saddle is 4 cells from the high peak and 1 cell from the low one
    grid = np.zeros((3, 8))
    grid[1, :6] = [10.0, 9.0, 8.0, 7.0, 1.0, 5.0]
    highest = cf2(grid, 0.5, rule="highest")
    nearest = cf2(grid, 0.5, rule="nearest")
    np.testing.assert_array_equal(highest[1], [1, 1, 1, 1, 1, 2, 0, 0])
    np.testing.assert_array_equal(nearest[1], [1, 1, 1, 1, 2, 2, 0, 0])
    assert not highest[[0, 2]].any() and not nearest[[0, 2]].any()
    np.testing.assert_array_equal(cf2(grid, 0.5), highest)  # "highest" is the default


def test_nearest_rule_breaks_a_distance_tie_by_the_higher_peak():
    # the saddle (index 2) is 2 cells from both peaks and meets the lower peak's clump first
    row = np.array([[5.0, 3.0, 1.0, 3.0, 9.0]])
    labels = cf2(row, 0.5, rule="nearest")
    np.testing.assert_array_equal(labels[0], [2, 2, 1, 1, 1])


@pytest.mark.parametrize("rule", ["highest", "nearest"])
def test_equal_values_are_taken_in_flat_index_order(rule):
    # two equal peaks equidistant from the saddle: the first in flat order is clump 1 and, as
    # the lower label, takes the saddle
    np.testing.assert_array_equal(cf2(np.array([[5.0, 1.0, 5.0]]), 0.5, rule=rule), [[1, 1, 2]])
    np.testing.assert_array_equal(cf2(np.array([[5.0], [1.0], [5.0]]), 0.5, rule=rule),
                                  [[1], [1], [2]])


def test_cf2_peaks_do_not_increase_with_label():
    rng = np.random.default_rng(1)
    grid = rng.uniform(0.0, 1.0, (25, 30))
    labels = cf2(grid, 0.3)
    assert labels.max() > 5
    assert_consecutive(labels)
    peaks = clump_properties(labels, grid, 0.005, 0.0, 0.0)["peak"].to_numpy()
    assert np.all(np.diff(peaks) <= 0)


@pytest.mark.parametrize("finder", FINDERS)
@pytest.mark.parametrize("connectivity", [4, 8])
def test_labels_are_consecutive_and_hold_all_the_mass_above_threshold(finder, connectivity):
    rng = np.random.default_rng(7)
    grid = rng.exponential(1.0, (30, 35))
    threshold = 1.5
    labels = finder(grid, threshold, connectivity=connectivity)
    assert labels.dtype == np.int64 and labels.max() > 10
    assert_consecutive(labels)
    np.testing.assert_array_equal(labels > 0, grid >= threshold)
    props = clump_properties(labels, grid, 0.005, 0.0, 0.0)
    assert props["mass"].sum() == pytest.approx(grid[grid >= threshold].sum(), rel=1e-12)
    assert props["n_cells"].sum() == np.count_nonzero(grid >= threshold)
    np.testing.assert_array_equal(props["label"], np.arange(1, labels.max() + 1))


def test_cf2_merges_nothing_that_cf1_keeps_apart():
    rng = np.random.default_rng(11)
    grid = rng.exponential(1.0, (30, 30))
    one, two = cf1(grid, 1.0), cf2(grid, 1.0)
    assert two.max() >= one.max()
    for lab in range(1, two.max() + 1):
        assert np.unique(one[two == lab]).size == 1


@pytest.mark.parametrize("finder", FINDERS)
def test_blobs_on_opposite_edges_are_found_flagged_and_not_wrapped(finder):
    grid = blobs((20, 30), [(10, 0), (10, 29), (0, 15)], amplitude=[10.0, 9.0, 8.0])
    grid += blobs((20, 30), [(10, 15)], amplitude=7.0)  # an interior blob that stays off
    labels = finder(grid, 3.0)
    assert labels.max() == 4
    props = clump_properties(labels, grid, 0.005, 0.0, 0.0).set_index("label")
    for cell, edge in [((10, 0), True), ((10, 29), True), ((0, 15), True), ((10, 15), False)]:
        assert props.loc[labels[cell], "touches_edge"] == edge
    assert labels[10, 0] != labels[10, 29] and labels[0, 15] != labels[10, 15]


@pytest.mark.parametrize("finder", FINDERS)
def test_empty_and_constant_maps(finder):
    assert not finder(np.zeros((6, 9)), 1.0).any()
    assert finder(np.zeros((6, 9)), 1.0).shape == (6, 9)
    const = np.full((6, 9), 2.0)
    for connectivity in (4, 8):
        np.testing.assert_array_equal(finder(const, 1.0, connectivity=connectivity), 1)
        assert not finder(const, 3.0, connectivity=connectivity).any()
    # a cell exactly at the threshold is selected ("at least", Section 6.2.2)
    np.testing.assert_array_equal(finder(const, 2.0), 1)
    props = clump_properties(finder(np.zeros((6, 9)), 1.0), np.zeros((6, 9)), 0.005, 0.0, 0.0)
    assert len(props) == 0 and "r_eff_pc" in props.columns


@pytest.mark.parametrize("finder", FINDERS)
def test_diagonal_pair_is_one_clump_in_8_connectivity_and_two_in_4(finder):
    grid = np.zeros((5, 5))
    grid[2, 2] = grid[3, 3] = 1.0
    eight = finder(grid, 0.5, connectivity=8)
    four = finder(grid, 0.5, connectivity=4)
    assert eight[2, 2] == eight[3, 3] == 1 and eight.max() == 1
    assert {four[2, 2], four[3, 3]} == {1, 2} and four.max() == 2
    assert finder(grid, 0.5).max() == 1  # 8 is the default


def test_clump_properties_of_a_hand_made_clump():
    grid = np.zeros((4, 5))
    grid[0, 1], grid[0, 2], grid[1, 2] = 1.0, 3.0, 4.0  # top edge
    grid[2, 4] = 2.0  # right edge
    grid[3, 0] = 0.1  # below threshold
    labels = cf1(grid, 0.5)
    props = clump_properties(labels, grid, cell_kpc=0.01, x0=-0.5, y0=1.0)
    assert list(props.columns) == ["label", "n_cells", "mass", "area_pc2", "r_eff_pc",
                                   "x_centre_kpc", "y_centre_kpc", "peak", "touches_edge"]
    first = props.iloc[0]
    assert first["label"] == 1 and first["n_cells"] == 3
    assert first["mass"] == pytest.approx(8.0)
    assert first["area_pc2"] == pytest.approx(300.0)
    assert first["r_eff_pc"] == pytest.approx(math.sqrt(300.0 / math.pi))
    # x: (1 * 1.5 + 3 * 2.5 + 4 * 2.5) / 8 cells; y: (1 * 0.5 + 3 * 0.5 + 4 * 1.5) / 8 cells
    assert first["x_centre_kpc"] == pytest.approx(-0.5 + 0.01 * 19.0 / 8.0)
    assert first["y_centre_kpc"] == pytest.approx(1.0 + 0.01 * 8.0 / 8.0)
    assert first["peak"] == 4.0 and bool(first["touches_edge"])
    second = props.iloc[1]
    assert second["label"] == 2 and second["n_cells"] == 1 and second["mass"] == 2.0
    assert second["x_centre_kpc"] == pytest.approx(-0.5 + 0.045)
    assert second["y_centre_kpc"] == pytest.approx(1.0 + 0.025)
    assert bool(second["touches_edge"])


@pytest.mark.parametrize("finder", FINDERS)
@pytest.mark.parametrize("grid, threshold, connectivity, match", [
    (np.ones(5), 0.5, 8, "2D"),
    (np.ones((2, 3, 4)), 0.5, 8, "2D"),
    (np.array([[1.0, np.nan]]), 0.5, 8, "non-finite"),
    (np.array([[1.0, np.inf]]), 0.5, 8, "non-finite"),
    (np.ones((3, 3)), -1.0, 8, "threshold"),
    (np.ones((3, 3)), np.nan, 8, "threshold"),
    (np.ones((3, 3)), 0.5, 6, "connectivity"),
])
def test_bad_input_raises_input_error(finder, grid, threshold, connectivity, match):
    with pytest.raises(InputError, match=match):
        finder(grid, threshold, connectivity=connectivity)


def test_bad_rule_and_bad_properties_input_raise_input_error():
    with pytest.raises(InputError, match="rule"):
        cf2(np.ones((3, 3)), 0.5, rule="closest")
    with pytest.raises(InputError, match="shape"):
        clump_properties(np.zeros((3, 3), dtype=int), np.ones((3, 4)), 0.005, 0.0, 0.0)
    with pytest.raises(InputError, match="integers"):
        clump_properties(np.zeros((3, 3)), np.ones((3, 3)), 0.005, 0.0, 0.0)
    with pytest.raises(InputError, match="cell_kpc"):
        clump_properties(np.zeros((3, 3), dtype=int), np.ones((3, 3)), 0.0, 0.0, 0.0)
