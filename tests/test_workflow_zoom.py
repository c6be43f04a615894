"""The zoom rules: a zoom is a run by its name, so H2 and the section figures take it (its H2
starting from its global run's), and config mistakes stop the plan with one message."""
import yaml
from snakemake_runs import REPO, planned, snakemake

SMOKE = REPO / "config" / "smoke.yaml"


def _write(tmp_path, config):
    path = tmp_path / "zoom.yaml"
    path.write_text(yaml.safe_dump(config))
    return path


def _config():
    config = yaml.safe_load(SMOKE.read_text())
    config["h2"]["runs"] = config["h2"]["runs"] + ["smoke-zoom"]
    config["clumps"]["section_runs"] = {"single": "smoke-zoom"}
    return config


def test_a_zoom_feeds_h2_and_the_section_figure(tmp_path):
    """Fig 6.8 from the zoom of config clumps.section_runs: the plan post-processes the zoom
    with --initial its global run's H2 at the same factors, builds its CF1 catalogue, and the
    run makes the figure from them."""
    work = tmp_path / "work"
    configfile = _write(tmp_path, _config())
    target = "results/figures/fig6_8.png"
    dry = snakemake(work, configfile, "-n", "-p", target)
    assert dry.returncode == 0, dry.stderr[-3000:]
    jobs = planned(dry)
    point = "disk_mass_factor~1.0_photodissociation_factor~1.0.nc"
    assert f"results/h2/smoke-zoom/{point}" in jobs["h2"]
    assert f"--initial results/h2/smoke-T50/{point}" in dry.stdout
    assert "results/clumps/smoke-zoom/cf1_t2.nc" in jobs["clumps"]
    assert "zoom_smoke-zoom" in jobs
    result = snakemake(work, configfile, "--cores", "2", target, timeout=900)
    assert result.returncode == 0, result.stderr[-3000:]
    for f in ("results/figures/fig6_8.png", "results/figures/fig6_8_numbers.csv",
              "results/clumps/smoke-zoom/cf1_t2.nc", "results/disk/smoke-zoom/zoom_report.csv"):
        assert (work / f).is_file(), f


def test_a_section_run_that_is_no_run_stops_the_plan(tmp_path):
    config = _config()
    config["clumps"]["section_runs"] = {"single": "no-such-zoom"}
    result = snakemake(tmp_path / "work", _write(tmp_path, config), "-n")
    assert result.returncode != 0
    assert "clumps.section_runs.single: 'no-such-zoom' is not a run" in result.stdout + result.stderr


def test_a_zoom_named_like_a_disk_run_stops_the_plan(tmp_path):
    config = yaml.safe_load(SMOKE.read_text())
    config["zoom"]["runs"][0]["name"] = "smoke-two-phase"
    config["zoom"]["fig7_3"] = "smoke-two-phase"
    config["zoom"].pop("convergence")
    result = snakemake(tmp_path / "work", _write(tmp_path, config), "-n")
    assert result.returncode != 0
    assert "also the name of a disk run" in result.stdout + result.stderr


def test_the_convergence_zooms_rerun_one_section_at_each_factor(tmp_path):
    """config zoom.convergence: one zoom per factor, named <zoom>-K<factor>, of the same
    section, times and global run; the figure reads the global run's catalogue (K = 1) and
    every zoom's with its report."""
    result = snakemake(tmp_path / "work", SMOKE, "-n", "-p", "results/figures/zoom_convergence.png")
    assert result.returncode == 0, result.stderr[-3000:]
    jobs = planned(result)
    assert "zoom_smoke-zoom-K8" in jobs and "zoom_smoke-zoom" in jobs
    assert "--factor 8" in result.stdout and "--centre 7.5 0.0" in result.stdout
    assert "results/clumps/smoke-zoom-K8/cf1_t4.nc" in jobs["clumps"]
    line = next(l for l in result.stdout.splitlines() if "zoom_convergence --global" in l)
    assert "--global results/clumps/smoke-T50/cf1_t4.nc" in line
    assert ("--zooms results/clumps/smoke-zoom/cf1_t4.nc results/clumps/smoke-zoom-K8/cf1_t4.nc"
            in line)
    assert "--extent 7.0 8.0 -0.5 0.5" in line


def test_a_convergence_of_no_zoom_stops_the_plan(tmp_path):
    config = yaml.safe_load(SMOKE.read_text())
    config["zoom"]["convergence"]["of"] = "smoke-T50"
    result = snakemake(tmp_path / "work", _write(tmp_path, config), "-n")
    assert result.returncode != 0
    assert "zoom.convergence.of: 'smoke-T50' is not in zoom.runs" in result.stdout + result.stderr
