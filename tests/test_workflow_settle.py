"""The settle, ics and Chapter 4 figure rules: the tiny run of config/smoke.yaml (the shared smoke
run of tests/conftest.py), checked against the stage functions called directly."""
import xarray as xr
import yaml

from galsph.experiments.disk_ics import make_disk_ics
from galsph.experiments.settle import run_settle
from galsph.io import read_dataset
from snakemake_runs import REPO

VOLATILE = {"created", "wall_time_s"}


def test_smoke_settle_and_ics_match_direct_calls(smoke_workflow):
    work = smoke_workflow
    configfile = REPO / "config" / "smoke.yaml"
    config = yaml.safe_load(configfile.read_text())
    sets = config["ics"]["sets"]
    targets = [f"results/ics/{s['name']}.nc" for s in sets] + [
        "results/figures/fig4_1.png", "results/figures/fig4_2.png",
        "results/tables/potential.csv"]
    for target in targets:
        assert (work / target).is_file()
    assert (work / "results/figures/fig4_1.csv").is_file()
    assert (work / "results/figures/fig4_2.csv").is_file()
    stable = lambda attrs: {k: v for k, v in attrs.items() if k not in VOLATILE}  # noqa: E731
    settled = {}
    for s in sets:
        key = n, spiral = s["n"], s.get("spiral", True)
        if key not in settled:
            settled[key] = run_settle(n, seed=1, t_settle=config["settle"]["t_settle"],
                                      potential={"n_arms": s.get("n_arms", 4), "spiral": spiral})
            tail = "" if spiral else "_axisymmetric"
            ran = read_dataset(work / f"results/settle/n{n}_arms4{tail}.nc")
            xr.testing.assert_allclose(ran, settled[key])
            assert stable(ran.attrs) == stable(settled[key].attrs)
        options = {"two_phase": True} if s.get("two_phase") else {"temperature": s["temperature"]}
        direct = make_disk_ics(settled[key], seed=1, **options)
        ran = read_dataset(work / f"results/ics/{s['name']}.nc")
        xr.testing.assert_allclose(ran, direct)
        assert stable(ran.attrs) == stable(direct.attrs)
