"""Chapter 4 figures and table: what they plot, their CSV and metadata."""
import numpy as np
import pytest
from PIL import Image

from galsph.experiments.settle import run_settle
from galsph.io import read_csv
from galsph.plots import ch4


def test_fig4_1_grid(tmp_path):
    data = ch4.plot_fig4_1(tmp_path / "fig4_1.png", spacing=0.5)
    assert len(data) == 41 * 41
    np.testing.assert_allclose(data["phi_plotted"], data["phi_disk"] + 10 * data["phi_spiral"])
    centre = data.loc[(data["x"] == 0) & (data["y"] == 0), "phi_plotted"]
    assert float(centre.iloc[0]) == pytest.approx(data["phi_plotted"].min())
    csv = read_csv(tmp_path / "fig4_1.csv")
    np.testing.assert_allclose(csv["phi_plotted"], data["phi_plotted"], rtol=1e-5)
    meta = Image.open(tmp_path / "fig4_1.png").text
    assert "Fig 4.1" in meta["Description"] and "0.5 kpc" in meta["Description"]


def test_fig4_2_shows_a_sample_of_the_settled_particles(tmp_path):
    settled = run_settle(500, t_settle=10.0)
    data = ch4.plot_fig4_2(settled, tmp_path / "fig4_2.png", shown=200)
    assert len(data) == 200
    np.testing.assert_array_equal(data["particle"], np.arange(200))
    np.testing.assert_allclose(data["x"], settled["x"].values[:200])
    assert len(read_csv(tmp_path / "fig4_2.csv")) == 200
    meta = Image.open(tmp_path / "fig4_2.png").text
    assert "Fig 4.2" in meta["Description"] and "200 of 500" in meta["Description"]


def test_potential_table_puts_ours_beside_the_thesis():
    table = ch4.potential_table().set_index("quantity")
    assert 12.5 < table.loc["corotation radius, disk + halo", "galsph"] < 13.5
    assert 10.8 < table.loc["corotation radius, disk only", "galsph"] < 11.6
    assert table.loc["corotation radius, disk only", "thesis"] == "11"
    assert 19 < table.loc["speed gained across the arm sqrt(2 (max - min))", "galsph"] < 23


def test_command_line(tmp_path, capsys):
    assert ch4.main(["potential_table", "--out", str(tmp_path / "t.csv")]) == 0
    assert (tmp_path / "t.csv").exists()
    with pytest.raises(SystemExit) as exit_:
        ch4.main(["fig4_2", "--settled", str(tmp_path / "none.nc"), "--out",
                  str(tmp_path / "f.png")])
    assert exit_.value.code == 2 and "no such file" in capsys.readouterr().err
    assert not (tmp_path / "f.png").exists()
