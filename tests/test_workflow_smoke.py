"""The smoke workflow end to end (config/smoke.yaml: every product and the report, run once in
tests/conftest.py), and what a change reruns: dry runs against that finished run, after changing
one sweep value, one temperature or one figure's option, plan exactly the jobs that depend on
the change. A killed Snakemake, started again, redoes only the jobs it had not finished."""
import os
import signal
import subprocess
import time

import pytest
import yaml

from galsph.report import load_manifest
from snakemake_runs import REPO, SNAKEMAKE, planned, snakemake

SMOKE = REPO / "config" / "smoke.yaml"
CHAPTERS_1_TO_3 = ("shocktube", "chapter2_", "ch3_", "settle", "ics")


def _config():
    return yaml.safe_load(SMOKE.read_text())


def _dry_run(workdir, tmp_path, config):
    path = tmp_path / "changed.yaml"
    path.write_text(yaml.safe_dump(config))
    result = snakemake(workdir, path, "-n")
    assert result.returncode == 0, result.stderr[-3000:]
    return planned(result)


def test_the_report_names_every_manifest_entry(smoke_workflow):
    page = (smoke_workflow / "results" / "index.html").read_text()
    figures, extras = load_manifest(REPO / "config" / "figures.yaml")
    for entry in figures + extras:
        assert f"id='{entry['id']}'" in page, entry["id"]
    built = [e for e in figures if e.get("status") == "reproduced"
             and (smoke_workflow / e["output"]).is_file()]
    built_extras = [e for e in extras if (smoke_workflow / e["output"]).is_file()]
    assert page.count("class='status reproduced'") == len(built) + len(built_extras)
    assert len(built) >= 60  # of 84: the smoke config has no runs for Figs 2.9, 2.11, 4.4, ...
    missing = [e for e in figures if e.get("status") == "reproduced" and e not in built]
    missing += [e for e in extras if e not in built_extras]
    assert page.count("class='status missing'") == len(missing)
    not_reproduced = [e for e in figures if e.get("status") != "reproduced"]
    assert page.count("class='status not-reproduced'") == len(not_reproduced) == 6
    assert "<code>smoke</code>" in page


def test_every_output_carries_its_provenance(smoke_workflow):
    from PIL import Image

    csv = smoke_workflow / "results" / "tables" / "table2_1.csv"
    head = csv.read_text().splitlines()[:2]
    assert head[0].startswith("# galsph ") and " commit " in head[0]
    assert head[1].startswith("# made by: python -m galsph") or head[1].startswith(
        "# made by: galsph")
    png = Image.open(smoke_workflow / "results" / "figures" / "fig4_16.png")
    assert png.info["Source"].startswith("galsph ") and "fig4_16" in png.info["Comment"]


def test_chapter3_measures_every_selection_and_table3_1_gives_each(smoke_workflow):
    """Each Chapter 3 run is measured on every configured shocked-gas rule, at the same sizes;
    the dense rule keeps the denser half of the energy rule's gas; Table 3.1 has a slope
    column per rule."""
    import pandas as pd

    rules = ["energy", "dense", "density"]
    tables = sorted((smoke_workflow / "results" / "ch3" / "dispersion").glob("*.csv"))
    assert tables
    for path in tables:
        d = pd.read_csv(path, comment="#")
        assert sorted(d.selection.unique()) == sorted(rules), path.name
        for _, g in d.groupby(["time", "component"]):
            sizes = {r: g[g.selection == r]["size"].tolist() for r in rules}
            assert sizes["dense"] == sizes["energy"] == sizes["density"]
            n = g.groupby("selection").n_shocked.first()
            assert n["energy"] // 2 <= n["dense"] <= n["energy"] // 2 + 1
    table = pd.read_csv(smoke_workflow / "results" / "tables" / "table3_1.csv", comment="#")
    for rule in rules[1:]:
        assert {f"alpha_{rule}", f"fit_lo_{rule}", f"fit_hi_{rule}"} <= set(table.columns)


def test_nothing_is_left_to_do(smoke_workflow, tmp_path):
    assert _dry_run(smoke_workflow, tmp_path, _config()) == {}


def test_one_sweep_value_reruns_that_run_and_its_table(smoke_workflow, tmp_path):
    config = _config()
    sweep = next(s for s in config["shocktube"]["sweeps"] if s["name"] == "table2.3")
    sweep["v0"] = [6]
    jobs = _dry_run(smoke_workflow, tmp_path, config)
    run = ("scheme~xsph_lattice~offset_eos~isothermal_v0~6.0_resolution~4_t_end~"
           f"{2 / 6!r}_alpha~0.0_epsilon~1.0_half_length~auto.nc")
    assert sorted(jobs["shocktube"]) == [f"results/shocktube/table2.3/history/{run}",
                                         f"results/shocktube/table2.3/{run}"]
    assert sorted(jobs["chapter2_table"]) == ["results/tables/table2_3.csv",
                                              "results/tables/table2_3_cells.csv"]
    # Fig 2.1 draws its lattices from the first run of table2.3 in this config
    assert set(jobs) == {"shocktube", "chapter2_table", "chapter2_figure", "report"}, jobs
    assert all(p.startswith("results/figures/fig2_1") for p in jobs["chapter2_figure"])


def test_one_temperature_reruns_that_disk_and_what_reads_it(smoke_workflow, tmp_path):
    config = _config()
    run = config["disk"]["runs"][0]
    run["temperature"] = 60
    jobs = _dry_run(smoke_workflow, tmp_path, config)
    assert f"disk_{run['name']}" in jobs
    assert [r for r in jobs if r.startswith("disk_")] == [f"disk_{run['name']}"]
    assert not [r for r in jobs if r.startswith(CHAPTERS_1_TO_3)], jobs
    # per-run jobs: this run and its zooms only (a convergence zoom <zoom>-K<factor> too)
    mine = [f"/{run['name']}/"] + [f"/{z['name']}" for z in config["zoom"]["runs"]
                                   if z["run"] == run["name"]]
    for rule in ("h2", "h2_variant", "clumps", "clumps_lv"):
        assert all(any(m in p for m in mine) for p in jobs[rule]), (rule, jobs[rule])
    assert "h2_parcel" not in jobs  # the parcel models read no disk


def test_one_figure_option_reruns_that_figure(smoke_workflow, tmp_path):
    config = _config()
    config["chapter4"]["fig4_18_extent"] = [-9.0, -4.0, -5.0, 0.0]
    jobs = _dry_run(smoke_workflow, tmp_path, config)
    assert jobs == {"ch4_fig4_18": ["results/figures/fig4_18.png",
                                    "results/figures/fig4_18.csv"],
                    "report": ["results/index.html"]}


def test_a_killed_run_redoes_only_its_unfinished_jobs(tmp_path):
    """Two shock tubes one after the other; Snakemake is killed once the first is written;
    started again it plans the second only."""
    runs = [f"results/shocktube/smoke/scheme~{s}_lattice~unaligned_eos~isothermal_v0~1.0"
            "_resolution~4_t_end~0.2.nc" for s in ("sph", "axsph")]
    log = tmp_path / "snakemake.log"
    with open(log, "w") as out:
        proc = subprocess.Popen([str(SNAKEMAKE), *runs, "-s", str(REPO / "Snakefile"), "-d",
                                 str(tmp_path), "--cores", "1", "--configfile", str(SMOKE)],
                                stdout=out, stderr=subprocess.STDOUT, start_new_session=True)
    try:
        deadline = time.time() + 300
        while "1 of 2 steps (50%) done" not in log.read_text():
            assert time.time() < deadline and proc.poll() is None, log.read_text()[-2000:]
            time.sleep(0.1)
        os.killpg(proc.pid, signal.SIGKILL)
        proc.wait(timeout=30)
    finally:
        if proc.poll() is None:
            os.killpg(proc.pid, signal.SIGKILL)
    done = [r for r in runs if (tmp_path / r).exists()]
    if len(done) == 2:
        pytest.skip("the second run finished before the kill reached it")
    assert len(done) == 1
    result = snakemake(tmp_path, SMOKE, "-n", *runs)
    assert result.returncode == 0, result.stderr[-3000:]
    jobs = planned(result)
    assert set(jobs) == {"shocktube"}
    left = [r for r in runs if r not in done]
    assert [p for p in jobs["shocktube"] if p.endswith(".nc") and "/history/" not in p] == left
