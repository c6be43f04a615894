"""The layer counter of Section 2.4 and its free-streaming calibration."""
import numpy as np
import pytest

from galsph.analysis.penetration import (crossed_fraction, layer_depth, penetrated_layers,
                                         penetration_count, penetration_distance)
from galsph.experiments.chapter2 import (consistent_layer_spacing, free_streaming_calibration,
                                        free_streaming_layers)
from galsph.experiments.shocktube import run_shocktube_history, shocktube_lattice


def test_depth_counts_from_the_interface():
    layer = np.arange(8)
    stream = np.where(layer < 4, 1, -1)
    assert layer_depth(layer, stream).tolist() == [3, 2, 1, 0, 0, 1, 2, 3]


def test_a_layer_counts_when_more_than_half_is_across():
    """Eight layers of four particles: 3 of 4 of layer 3 (stream +1, depth 0) past x = 0
    count, 2 of 4 of layer 4 (stream -1, depth 0) do not; boundary particles are ignored."""
    layer = np.repeat(np.arange(8), 4)
    stream = np.where(layer < 4, 1, -1)
    x = (layer - 3.5) / 4.0
    x[12:15] = 0.1  # layer 3
    x[16:18] = -0.1  # layer 4
    boundary = np.zeros(32, dtype=np.int8)
    frac = crossed_fraction(x, layer, stream, boundary, 2)
    assert frac[:, 0].tolist() == [0.75, 0.5] and frac[:, 1].tolist() == [0.0, 0.0]
    assert penetrated_layers(frac).tolist() == [1, 0]
    assert penetration_count(frac) == 1
    assert penetrated_layers(frac, 0.0).tolist() == [1, 1]  # "any particle" definition
    boundary[12:16] = 1
    assert penetration_count(crossed_fraction(x, layer, stream, boundary, 2)) == 0
    assert penetration_distance(x, stream, np.zeros(32)).tolist() == pytest.approx([0.1, 0.1])


@pytest.mark.parametrize("lattice", ["cubic", "unaligned", "offset"])
@pytest.mark.parametrize("resolution", [4, 8])
def test_free_streaming_counts_resolution_times_v0t(lattice, resolution):
    """Exact free streaming x + v t: a stream's layers start at (k + 1/2) d from x = 0, so
    floor(n v0 t + 1/2) of them have crossed: 16 at t = 2/v0 and 32 at 4/v0 for n = 8."""
    pos, lab = shocktube_lattice(lattice, resolution, 6.0)
    for v0t in (0.3, 2.0, 4.0):
        x = pos[:, 0] + lab["stream"] * v0t
        frac = crossed_fraction(x, lab["layer"], lab["stream"], lab["boundary"], 40)
        assert penetrated_layers(frac).tolist() == [free_streaming_layers(resolution, v0t)] * 2
    assert free_streaming_layers(8, 2.0) == 16 and free_streaming_layers(8, 4.0) == 32


def test_no_definition_reproduces_the_thesis_9_and_18():
    """The calibration of Section 2.4.1: none of our definitions or lattice constructions gives
    the thesis's 9 layers at t = 2/v0 and 18 at 4/v0 at resolution 8 (ours: 16 and 32, or
    about twice that counted against the moving front of the other stream)."""
    cal = free_streaming_calibration()
    ours = cal[cal.definition == "majority past x = 0 (ours)"]
    assert set(ours.ours_t2) == {16} and set(ours.ours_t4) == {32}
    assert not ((cal.ours_t2 == 9) & (cal.ours_t4 == 18)).any()


def test_the_thesis_9_and_18_need_a_lattice_of_4_25_to_4_75_layers_per_unit_length():
    """Settling Section 2.4.1: rigid layers give ceil(v0 t / s - phi) whole layers past x = 0,
    so 9 at 2/v0 and 18 at 4/v0 need 4.25 < 1/s < 4.75 layers per unit length in x, whatever
    the phase phi: not the stated 8 (and not 4 either). Our own 16 and 32 need 1/s near 8."""
    thesis = consistent_layer_spacing()
    every = thesis[thesis.phase.isna()].iloc[0]
    assert every.layers_per_length_lo == pytest.approx(4.25)
    assert every.layers_per_length_hi == pytest.approx(4.75, abs=0.01)
    assert not thesis.holds_for_8.any() and not thesis.holds_for_4.any()
    half = thesis[thesis.phase == 0.5].iloc[0]  # our lattices' phase
    assert (half.layers_per_length_lo, half.layers_per_length_hi) == pytest.approx((4.375, 4.625))
    ours = consistent_layer_spacing({2: 16, 4: 32})
    assert ours.holds_for_8.all()
    for n in np.linspace(4.26, 4.74, 13):  # inside the interval, some phase gives 9 and 18
        phi = [p for p in np.linspace(0, 0.999, 1000)
               if all(np.ceil(d * n - p) == k for d, k in ((2, 9), (4, 18)))]
        assert phi


def test_engine_streams_freely_without_pressure_and_viscosity():
    """The pressure-free, alpha = 0 engine run counts what exact free streaming counts."""
    v0, res = 5.0, 4
    _, hist = run_shocktube_history("sph", "offset", "isothermal", v0, res, 4.0 / v0,
                                    samples=4, half_length="auto", alpha=0.0,
                                    pressure_free=True)
    for k in (2, 4):
        i = int(np.argmin(np.abs(hist.time.values - k / v0)))
        assert hist.time.values[i] == pytest.approx(k / v0)
        assert hist.layers.values[i].tolist() == [free_streaming_layers(res, k)] * 2
    assert hist.alpha_max.values.max() == 0.0
