"""The house style: the packaged galsph.mplstyle is what every figure is made in."""
import importlib.resources

import matplotlib
from PIL import Image

from galsph.plots.common import STYLE, pyplot, save_png


def test_the_style_file_is_package_data_and_pyplot_applies_it(tmp_path):
    packaged = importlib.resources.files("galsph") / "galsph.mplstyle"
    assert packaged.is_file() and STYLE.read_text() == packaged.read_text()
    matplotlib.rcParams["savefig.dpi"] = 72  # something else set it: pyplot() restores it
    plt = pyplot()
    assert matplotlib.rcParams["savefig.dpi"] == 130
    style = matplotlib.rc_params_from_file(STYLE, use_default_template=False)
    for key, value in style.items():
        assert matplotlib.rcParams[key] == value, key
    fig, ax = plt.subplots(figsize=(2, 1))
    save_png(fig, tmp_path / "a.png", "t", "d")
    assert Image.open(tmp_path / "a.png").size == (260, 130)  # 2 x 1 inches at 130 dpi
