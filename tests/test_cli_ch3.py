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


def test_the_selection_rules_are_listed_once():
    """`galsph dispersion --selection` and the config schema offer exactly the rules of
    shocked_gas (they are written out there so that `galsph --help` loads no engine), and the
    workflow's default measures them all, the figures' rule first."""
    import yaml

    from galsph import cli
    from galsph.experiments.chapter3 import SELECTIONS

    args = cli.build_parser().parse_args(["dispersion", "--run-dir", "r", "--out", "o.csv"])
    action = next(a for a in args.parser._actions if a.dest == "selection")
    assert set(action.choices) == set(SELECTIONS) and action.default == [SELECTIONS[0]]
    schema = yaml.safe_load((Path(__file__).parents[1] / "workflow" / "schemas"
                             / "config.schema.yaml").read_text())
    rule = schema["properties"]["chapter3"]["properties"]["dispersion"]["properties"]["selections"]
    assert set(rule["items"]["enum"]) == set(SELECTIONS)
    assert tuple(rule["default"]) == SELECTIONS
