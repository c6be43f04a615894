"""Chapter 2 figures: what Fig 2.1 plots, the caption in the PNG metadata, and the refusal of
ambiguous inputs (every product is drawn from real runs in test_workflow_chapter2.py)."""
import numpy as np
import pytest
import xarray as xr
from PIL import Image

from galsph.errors import InputError
from galsph.plots.ch2 import FIGURES, fig2_1, fig2_8, save_figure


def test_fig2_1_plots_one_sheet_of_each_stream(tmp_path):
    """The offset lattice's x > 0 stream sits (d/2, d/2) off the x < 0 one; the cubic does not."""
    fig, frames = fig2_1(resolution=4)
    data, numbers = frames[""], frames["numbers"].set_index("lattice")
    d = 0.25
    for kind, offset in (("cubic", 0.0), ("offset", 0.5 * d)):
        sel = data[data.lattice == kind]
        ya = np.unique(np.round(sel[sel.stream == 1].y, 9))
        yb = np.unique(np.round(sel[sel.stream == -1].y, 9))
        assert np.allclose(np.sort(np.mod(yb - ya[0], d)), offset % d)
    assert numbers.loc["cubic", "closest_yz_offset_in_spacings"] == 0.0
    assert numbers.loc["offset", "closest_yz_offset_in_spacings"] == pytest.approx(2 ** -0.5)
    save_figure(fig, tmp_path / "fig2_1.png")
    info = Image.open(tmp_path / "fig2_1.png").info
    assert "thesis Fig 2.1" in info["Description"] and info["Title"].startswith("galsph")


def test_a_figure_refuses_ambiguous_runs():
    ds = xr.Dataset({"x": ("particle", [0.0])})
    ds.attrs.update(scheme="sph", resolution=4)
    with pytest.raises(InputError, match="Fig 2.8 sph: expected one run"):
        fig2_8([ds, ds.assign_attrs(scheme="asph"), ds])
    with pytest.raises(InputError, match="Fig 2.8: no run"):
        fig2_8([])


def test_every_thesis_figure_has_a_product():
    assert {f"fig2_{n}" for n in range(1, 12)} <= set(FIGURES)
