"""The chapter-2 options of `galsph shocktube` and the `galsph chapter2` command: bad input exits
2 with one line and writes nothing; a run writes its history; products are written."""
import subprocess
import sys
from pathlib import Path

import pytest

from galsph.io import read_dataset

GALSPH = Path(sys.executable).parent / "galsph"
RUN = ["--scheme", "sph", "--lattice", "offset", "--eos", "isothermal", "--v0", "5",
       "--resolution", "4", "--t-end", "0.1"]


def galsph(*args, cwd):
    return subprocess.run([str(GALSPH), *args], cwd=cwd, capture_output=True, text=True,
                          timeout=300)


def one_line_exit_2(result, named, tmp_path, keep=()):
    assert result.returncode == 2, result.stderr
    lines = result.stderr.splitlines()
    assert len(lines) == 1 and lines[0].startswith("galsph: error:"), result.stderr
    assert named in lines[0]
    assert sorted(p.name for p in tmp_path.iterdir()) == sorted(keep)


@pytest.mark.parametrize("change, named", [
    (["--half-length", "long"], "'long'"),
    (["--half-length", "-3"], "'-3'"),
    (["--half-length", "1"], "half_length=1"),  # refused by setup_shocktube (InputError)
    (["--half-width", "0"], "--half-width 0"),
    (["--half-width", "0.5"], "too narrow"),  # for the kernel at resolution 4
    (["--on-guard", "record"], "--on-guard record"),
    (["--history", "h.nc", "--checkpoint-dir", "ck"], "--checkpoint-dir"),
    (["--history", "h.txt"], "--history h.txt"),
    (["--history", "out/run.nc"], "same file"),
    (["--history", "h.nc", "--history-samples", "0"], "--history-samples 0"),
    (["--pressure-free", "--eos", "adiabatic"], "pressure_free"),
])
def test_shocktube_bad_input(tmp_path, change, named):
    result = galsph("shocktube", *RUN, *change, "--out", "out/run.nc", cwd=tmp_path)
    one_line_exit_2(result, named, tmp_path)


def test_shocktube_writes_its_history(tmp_path):
    result = galsph("shocktube", *RUN, "--half-length", "auto", "--history", "h/run.nc",
                    "--history-samples", "5", "--out", "run.nc", cwd=tmp_path)
    assert result.returncode == 0, result.stderr
    snap, hist = read_dataset(tmp_path / "run.nc"), read_dataset(tmp_path / "h/run.nc")
    assert hist.sizes["time"] == 6 and hist.attrs["status"] == snap.attrs["status"]
    assert snap.attrs["half_length"] == hist.attrs["half_length"] > 4.0 - 1e-9


@pytest.mark.parametrize("args, named", [
    (["table9_9", "--out", "t.csv"], "'table9_9'"),
    (["table2_1", "--out", "t.png"], "ending in .csv"),
    (["fig2_8", "--out", "f.csv"], "ending in .png"),
    (["fig2_1", "--out", "f.png", "--resolution", "1"], "--resolution 1"),
    (["ch2_courant", "--out", "f.png", "--window", "nan"], "--window nan"),
    (["table2_1", "--out", "t.csv", "--histories", "missing.nc"], "missing.nc"),
    (["table2_1", "--out", "t.csv"], "table2.1: none of the histories"),
    (["fig2_8", "--out", "f.png"], "Fig 2.8: no run"),
])
def test_chapter2_bad_input(tmp_path, args, named):
    one_line_exit_2(galsph("chapter2", *args, cwd=tmp_path), named, tmp_path)


def test_chapter2_figure_with_its_csvs(tmp_path):
    result = galsph("chapter2", "fig2_1", "--resolution", "4", "--out", "figs/fig2_1.png",
                    cwd=tmp_path)
    assert result.returncode == 0, result.stderr
    names = sorted(p.name for p in (tmp_path / "figs").iterdir())
    assert names == ["fig2_1.csv", "fig2_1.png", "fig2_1_numbers.csv"]
    from PIL import Image

    description = Image.open(tmp_path / "figs/fig2_1.png").info["Description"]
    assert "thesis Fig 2.1" in description and "4 particles per unit length" in description
