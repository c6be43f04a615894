"""The chapter 3 subcommands refuse bad input with one line, exit 2, and write nothing."""
import subprocess
import sys
from pathlib import Path

import pytest

GALSPH = Path(sys.executable).parent / "galsph"


@pytest.mark.parametrize("args,match", [
    (["ch3-run", "--scene", "sp-bubbles", "--n", "1000"], "--scene sp-bubbles"),
    (["ch3-run", "--scene", "sp-uniform", "--n", "10"], "--n 10"),
    (["ch3-run", "--scene", "sp-uniform", "--n", "1000", "--times", "-1"], "--times"),
    (["dispersion", "--run-dir", "nowhere"], "--run-dir nowhere"),
    (["mass-loading", "--distribution", "clumps0.1", "--n", "0"], "--n 0"),
])
def test_bad_input(tmp_path, args, match):
    out = ["--out-dir", str(tmp_path / "run")] if args[0] == "ch3-run" else [
        "--out", str(tmp_path / "out.csv")]
    result = subprocess.run([str(GALSPH), *args, *out], capture_output=True, text=True,
                            timeout=120)
    assert result.returncode == 2
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1 and match in lines[0]
    assert not any(tmp_path.iterdir())


def test_dispersion_needs_a_finished_run(tmp_path):
    (tmp_path / "run").mkdir()
    result = subprocess.run([str(GALSPH), "dispersion", "--run-dir", str(tmp_path / "run"),
                             "--out", str(tmp_path / "d.csv")], capture_output=True, text=True,
                            timeout=120)
    assert result.returncode == 2 and "t0.000.nc" in result.stderr
    assert not (tmp_path / "d.csv").exists()
