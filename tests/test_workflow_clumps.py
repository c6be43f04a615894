"""The cloud rules (workflow/rules/clumps.smk): the dry runs of the default and thesis configs
plan every catalogue and cloud figure; changing one catalogue's time builds that catalogue and
reruns only what reads it; the resolution table reads one run at several N. Dry runs only: nothing here needs the figure modules."""
import os
import re

import pytest
import yaml

from snakemake_runs import REPO, planned, snakemake

CLOUD_FIGURES = ["fig6_7", "fig6_8", "fig6_9", "fig6_10", "fig6_11", "fig6_12"]
LV_FIGURES = ["fig5_11", "fig5_12", "fig5_13", "fig5_14", "fig6_13"]
TABLES = ["results/tables/cloud_spectra.csv", "results/tables/clumps_summary.csv"]


def tm(t):
    return f"{float(t):g}"


def catalogues(config):
    c = config["clumps"]
    items = [(x["run"], x["method"], float(x["time"])) for x in c["catalogues"]]
    items += [(c["two_phase_run"], "cf1", float(c["time"])), (c["single_run"], "cf1",
                                                               float(c["time"]))]
    items += [(r, "cf1", float(c["time"])) for r in c.get("section_runs", {}).values()]
    items += [(r, m, float(c["time"])) for r in c["resolution_runs"] for m in ("cf1", "cf2")]
    items += [(r, "cf1", t) for r, t in convergence_zooms(config)]
    return [f"results/clumps/{r}/{m}_t{tm(t)}.nc" for r, m, t in dict.fromkeys(items)]


def convergence_zooms(config):
    """(zoom, time) of the zooms of config zoom.convergence: its zoom and one per factor."""
    zc = config.get("zoom", {}).get("convergence")
    if not zc:
        return []
    of = next(z for z in config["zoom"]["runs"] if z["name"] == zc["of"])
    names = [of["name"]] + [f"{of['name']}-K{k}" for k in zc["factors"] if k != of["factor"]]
    return [(n, float(of["time"])) for n in names]


def lv_catalogues(config):
    lv = config["clumps"]["lv"]
    runs = list(dict.fromkeys(lv["runs"] + [lv["two_phase_run"]]))
    return [f"results/clumps/{r}/lv_t{tm(lv['time'])}.nc" for r in runs]


def targets(config):
    return (catalogues(config) + lv_catalogues(config) + TABLES
            + [f"results/figures/{f}.png" for f in CLOUD_FIGURES + LV_FIGURES])


@pytest.mark.parametrize("name", ["config", "thesis"])
def test_dry_run_plans_catalogues_and_figures(tmp_path, name):
    configfile = REPO / "config" / f"{name}.yaml"
    config = yaml.safe_load(configfile.read_text())
    result = snakemake(tmp_path, configfile, "-n")
    assert result.returncode == 0, result.stderr[-3000:]
    jobs = planned(result)
    assert sorted(o for o in jobs["clumps"] if o.endswith(".nc")) == sorted(catalogues(config))
    # two-phase, T50 at 100 Myr and two-phase at 200, cf1/2, the other resolution runs, and
    # CF1 of the zooms of the section figures and of the convergence figure
    c = config["clumps"]
    zooms = ({*c.get("section_runs", {}).values(), *(n for n, _ in convergence_zooms(config))}
             - {c["two_phase_run"], c["single_run"]})
    own = [x for x in c["catalogues"] if x["run"] in (c["two_phase_run"], c["single_run"])]
    assert len(own) == 6  # the thesis's: cf1/2 of both runs at 100 Myr, of two-phase at 200
    others = len(c["catalogues"]) - len(own)  # the default's: CF2 of its section zooms
    assert len(catalogues(config)) == (6 + 2 * (len(c["resolution_runs"]) - 1) + len(zooms)
                                       + others)
    assert sorted(o for o in jobs["clumps_lv"] if o.endswith(".nc")) == sorted(
        lv_catalogues(config))
    for figure in CLOUD_FIGURES + LV_FIGURES:
        assert set(jobs[figure]) == {f"results/figures/{figure}{e}" for e in
                                     (".png", ".csv", "_numbers.csv")}, figure
    assert jobs["cloud_slopes"] == [TABLES[0]] and jobs["clumps_summary"] == [TABLES[1]]
    assert jobs["clumps_resolution"] == ["results/tables/clumps_resolution.csv"]
    # the catalogue job reads the H2 of its run and passes the snapshot of its time
    shell = snakemake(tmp_path, configfile, "-n", "-p", "results/clumps/T50/cf2_t100.nc")
    assert shell.returncode == 0, shell.stderr[-3000:]
    assert ("--snapshot results/disk/T50/snapshot_0100.00Myr.nc --time 100 --method cf2"
            in shell.stdout)
    assert "--threshold 0.001" in shell.stdout and "--cell-pc 5" in shell.stdout


def _touch(wd, paths, when):
    for p in paths:
        path = wd / p
        path.parent.mkdir(parents=True, exist_ok=True)
        path.touch()
        os.utime(path, (when, when))


@pytest.fixture(scope="module")
def smoke(tmp_path_factory):
    """A work folder where every clump product of config/smoke.yaml and its upstream exist, in
    order (nothing to do)."""
    wd = tmp_path_factory.mktemp("clumpswf")
    config = yaml.safe_load((REPO / "config" / "smoke.yaml").read_text())
    upstream = ["results/settle/n2000_arms4.nc"]
    for run in config["disk"]["runs"]:
        upstream.append(f"results/ics/{run['ics']}.nc")
        n = round(run["t_end"] / run["snapshot_every"])
        upstream += [f"results/disk/{run['name']}/snapshot_{k * run['snapshot_every']:07.2f}Myr.nc"
                     for k in range(n + 1)]
    _touch(wd, upstream, 1e9)
    _touch(wd, [f"results/h2/{r['name']}/disk_mass_factor~1.0_photodissociation_factor~1.0.nc"
                for r in config["disk"]["runs"]], 1e9 + 100)
    cats = catalogues(config) + lv_catalogues(config)
    _touch(wd, cats + [c.replace(".nc", ".csv") for c in cats], 1e9 + 200)
    figures = [f"results/figures/{f}{e}" for f in CLOUD_FIGURES + LV_FIGURES
               for e in (".png", ".csv", "_numbers.csv")]
    _touch(wd, figures + TABLES[:1], 1e9 + 300)
    _touch(wd, TABLES[1:], 1e9 + 400)
    return wd, config


def _write(tmp_path, config, name):
    path = tmp_path / name
    path.write_text(yaml.safe_dump(config))
    return path


def test_smoke_products_are_up_to_date(smoke, tmp_path):
    wd, config = smoke
    result = snakemake(wd, _write(tmp_path, config, "same.yaml"), "-n", *targets(config))
    assert result.returncode == 0, result.stderr[-3000:]
    assert planned(result) == {}, result.stdout


def test_changing_one_catalogue_time_plans_that_catalogue_only(smoke, tmp_path):
    wd, config = smoke
    changed = yaml.safe_load(yaml.safe_dump(config))
    entry = next(c for c in changed["clumps"]["catalogues"]
                 if c["run"] == "smoke-T50" and c["time"] == 4)
    entry["time"] = 0
    result = snakemake(wd, _write(tmp_path, changed, "changed.yaml"), "-n", *targets(changed))
    assert result.returncode == 0, result.stderr[-3000:]
    jobs = planned(result)
    assert set(jobs) == {"clumps", "cloud_slopes", "clumps_summary"}, jobs
    assert sorted(jobs["clumps"]) == ["results/clumps/smoke-T50/cf1_t0.csv",
                                      "results/clumps/smoke-T50/cf1_t0.nc"]
    assert jobs["cloud_slopes"] == [TABLES[0]] and jobs["clumps_summary"] == [TABLES[1]]


def test_a_time_without_snapshot_is_one_clear_error(smoke, tmp_path):
    wd, config = smoke
    bad = yaml.safe_load(yaml.safe_dump(config))
    bad["clumps"]["catalogues"][0]["time"] = 3
    result = snakemake(wd, _write(tmp_path, bad, "bad.yaml"), "-n")
    assert result.returncode != 0
    assert "config clumps: run smoke-two-phase has no snapshot at 3" in result.stdout + result.stderr


def test_disabled_plans_no_clump_job(smoke, tmp_path):
    wd, config = smoke
    off = yaml.safe_load(yaml.safe_dump(config))
    off["clumps"]["enabled"] = False
    result = snakemake(wd, _write(tmp_path, off, "off.yaml"), "-n", "--quiet", "rules")
    assert result.returncode == 0, result.stderr[-3000:]
    assert not re.search(r"^(clumps|clumps_lv|fig6_7|fig5_11|cloud_slopes)\s", result.stdout,
                         re.M)


def test_catalogue_and_cloud_figures_run_on_a_synthetic_disk(tmp_path):
    """The catalogue rule and the galsph.plots.clouds figure rules, run for real on two
    synthetic 400-particle runs (the catalogue equals `galsph clumps` called directly)."""
    import numpy as np
    import xarray as xr

    from galsph.chem.synthetic import write_synthetic_run
    from galsph.experiments.clumps import cloud_catalogue
    from galsph.io import read_dataset

    wd = tmp_path
    for name, two_phase in (("syn1", False), ("syn2", True)):
        for p in ("results/settle/n400_arms4.nc", f"results/ics/{name}.nc"):
            _touch(wd, [p], 1e9)
        write_synthetic_run(wd / "results/disk" / name, n=400, t_end=20.0, every=10.0,
                            two_phase=two_phase)
    config = yaml.safe_load((REPO / "config" / "smoke.yaml").read_text())
    config["ics"]["sets"] = [{"name": "syn1", "n": 400, "temperature": 50},
                             {"name": "syn2", "n": 400, "two_phase": True}]
    config["disk"]["runs"] = [
        {"name": "syn1", "ics": "syn1", "temperature": 50, "t_end": 20, "snapshot_every": 10},
        {"name": "syn2", "ics": "syn2", "two_phase": True, "t_end": 20, "snapshot_every": 10}]
    config["zoom"] = {"runs": []}
    config["gravity"] = {}
    config["stellar_disk"] = {}
    config["h2"] = {"threads": 1, "runs": ["syn1", "syn2"], "sweeps": [],
                    "variants": {"runs": ["syn1"], "list": []}, "resolution_runs": ["syn1"],
                    "figures": {"single_run": "syn1", "two_phase_run": "syn2",
                                "fig5_3_run": "syn1", "fig5_4_runs": ["syn1"],
                                "fig5_5_runs": ["syn1"], "fig5_2_time": 20, "fig5_5_time": 20,
                                "fig5_6_time": 20, "fig5_7_times": [10, 20],
                                "fig5_10_times": [10, 20], "fig6_4_time": 20,
                                "fig6_5_time": 20}}
    config["clumps"].update(catalogues=[{"run": "syn2", "time": 20, "method": "cf2"}],
                            two_phase_run="syn2", single_run="syn1", time=20, late_time=20,
                            section=[-10, 10, -10, 10], min_particles=1, section_runs={})
    config["clumps"]["lv"].update(runs=["syn1"], two_phase_run="syn2", time=20)
    configfile = _write(tmp_path, config, "syn.yaml")
    figures = [f"results/figures/{f}.png" for f in ("fig6_7", "fig6_8", "fig6_9", "fig6_11")]
    result = snakemake(wd, configfile, "--cores", "2", *figures,
                       "results/clumps/syn2/cf2_t20.nc")
    assert result.returncode == 0, result.stderr[-3000:]
    for f in figures:
        for suffix in (".png", ".csv", "_numbers.csv"):
            assert (wd / f.replace(".png", suffix)).is_file(), f
    ran = read_dataset(wd / "results/clumps/syn2/cf2_t20.nc")
    direct = cloud_catalogue(
        read_dataset(wd / "results/h2/syn2/disk_mass_factor~1.0_photodissociation_factor~1.0.nc"),
        wd / "results/disk/syn2/snapshot_0020.00Myr.nc", "cf2", time_myr=20.0,
        threshold=config["clumps"]["thresholds"]["cf2"], cell_pc=config["clumps"]["cell_pc"])
    assert ran.sizes["clump"] == direct.sizes["clump"]
    numeric = [v for v in direct.data_vars if np.issubdtype(direct[v].dtype, np.number)]
    xr.testing.assert_allclose(ran[numeric], direct[numeric])
