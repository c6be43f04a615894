"""The zoom re-simulation stage (thesis Section 7.2, Fig 7.3): split, run, contamination, bad
input."""
import math
import re

import numpy as np
import pandas as pd
import pytest
import xarray as xr

from galsph import cli
from galsph.experiments import zoom as zoom_module
from galsph.experiments.disk import run_disk
from galsph.experiments.zoom import ZOOM_VARIABLES, contamination, zoom_ics
from galsph.io import read_dataset

from test_disk import tiny_ics

SIZE, FACTOR, BUFFER = 1.0, 4, 0.5


@pytest.fixture(scope="module")
def global_run(tmp_path_factory):
    """A 1500-particle 50 K disk run to 4 Myr, snapshots every 2 Myr, and the section's centre
    (the position of a particle at 4 Myr)."""
    run_dir = tmp_path_factory.mktemp("global")
    paths = run_disk(tiny_ics(), run_dir, t_end=4.0, snapshot_every=2.0, temperature=50.0)
    final = read_dataset(paths[-1])
    return run_dir, (float(final.x.values[0]), float(final.y.values[0]))


def _snapshots(run_dir):
    return [read_dataset(run_dir / f"snapshot_{t:07.2f}Myr.nc") for t in (0.0, 2.0, 4.0)]


def _lz(ds):
    return math.fsum(ds.mass.values * (ds.x.values * ds.vy.values - ds.y.values * ds.vx.values))


def test_split_keeps_mass_momentum_and_lz(global_run):
    """Splitting at T0 keeps the totals to round-off, gives each parent K children with its
    id as `parent`, new unique ids, and leaves every other particle as it was."""
    run_dir, centre = global_run
    _, first, final = _snapshots(run_dir)
    ics, n_split = zoom_ics(first, final, centre, SIZE, FACTOR, BUFFER)
    n = first.sizes["particle"]
    assert 0 < n_split < n and ics.sizes["particle"] == n + (FACTOR - 1) * n_split
    assert np.unique(ics.particle.values).size == ics.sizes["particle"]
    fine = ics.refinement.values == FACTOR
    assert fine.sum() == FACTOR * n_split
    assert np.all(np.bincount(ics.parent.values[fine]).max() == FACTOR)
    coarse = ics.where(~xr.DataArray(fine, dims="particle"), drop=True)
    kept = first.sel(particle=coarse.particle.values)
    for name in ("x", "y", "z", "vx", "vy", "vz", "mass", "h"):
        np.testing.assert_array_equal(coarse[name].values, kept[name].values)
    assert math.fsum(ics.mass.values) == pytest.approx(math.fsum(first.mass.values), rel=1e-14)
    for a in ("vx", "vy", "vz"):
        scale = math.fsum(first.mass.values * np.abs(first[a].values))
        assert abs(math.fsum(ics.mass.values * ics[a].values)
                   - math.fsum(first.mass.values * first[a].values)) < 1e-13 * scale
    assert _lz(ics) == pytest.approx(_lz(first), rel=1e-12)
    assert ics.attrs["time"] == pytest.approx(2.0)


@pytest.fixture(scope="module")
def zoom_run(global_run, tmp_path_factory):
    """`galsph zoom` of the global run's section from 2 to 4 Myr; its folder and exit status."""
    run_dir, centre = global_run
    out = tmp_path_factory.mktemp("zoom") / "zoom"
    status = cli.main(["zoom", "--run-dir", str(run_dir), "--time", "4", "--start", "2",
                       "--centre", str(centre[0]), str(centre[1]), "--size", str(SIZE),
                       "--factor", str(FACTOR), "--out-dir", str(out), "--no-progress"])
    return out, status


def test_zoom_runs_the_mixed_disk_and_reports_contamination(global_run, zoom_run):
    """`galsph zoom` runs from --start to --time: snapshots with `refinement` and `parent`,
    the total mass unchanged, and a section free of coarse gas at --time (zoom_report.csv)."""
    _, centre = global_run
    out, status = zoom_run
    assert status == 0
    snaps = [read_dataset(out / f"snapshot_{t:07.2f}Myr.nc") for t in (2.0, 4.0)]
    for ds in snaps:
        assert all(name in ds for name in ZOOM_VARIABLES)
        assert math.fsum(ds.mass.values) == pytest.approx(math.fsum(snaps[0].mass.values),
                                                          rel=1e-14)
    fraction, n_fine, n_coarse = contamination(snaps[-1], centre, SIZE)
    assert n_fine > 0 and fraction <= zoom_module.CONTAMINATION_LIMIT
    report = pd.read_csv(out / "zoom_report.csv", comment="#")
    assert list(report.time_myr) == [4.0] and bool(report.passed.iloc[0])
    assert report.coarse_mass_fraction.iloc[0] == pytest.approx(fraction)
    assert report.fine_in_section.iloc[0] == n_fine
    row = report.iloc[0]
    n_global = snaps[0].sizes["particle"] - (FACTOR - 1) * int(row.parents_split)
    assert row.factor == FACTOR and row.start_myr == 2.0
    assert row.n_particles == snaps[0].sizes["particle"] and row.n_particles_global == n_global
    assert row.fine_particle_mass_msun == pytest.approx(row.coarse_particle_mass_msun / FACTOR,
                                                        rel=1e-12)
    assert row.wall_s > 0 and row.global_wall_s > 0  # each run's own log, 2 -> 4 Myr
    config = snaps[-1].attrs["config"]
    assert "zoom:" in config and f"factor: {FACTOR}" in config


def test_fig7_3_draws_the_section_and_its_zoom(global_run, zoom_run, tmp_path):
    """Fig 7.3 from the global run's snapshot and the zoom's at the same time: the numbers
    table gives the factor, the particle masses (m and m/K) and the particles in the section
    (about K times more in the zoom), the thesis's beside; a snapshot that is not a zoom's is
    refused."""
    from galsph.errors import InputError
    from galsph.plots.ch4 import Snap, fig7_3

    run_dir, _ = global_run
    out, _ = zoom_run
    coarse = Snap(run_dir / "snapshot_0004.00Myr.nc")
    fine = Snap(out / "snapshot_0004.00Myr.nc")
    fig7_3([coarse, fine], tmp_path / "fig7_3.png")
    numbers = pd.read_csv(tmp_path / "fig7_3_numbers.csv", comment="#").set_index("quantity")
    assert numbers.loc["resolution_factor", "ours"] == FACTOR
    assert numbers.loc["resolution_factor", "thesis"] == 80
    m = numbers.loc["particle_mass_global_msun", "ours"]
    assert numbers.loc["particle_mass_zoom_msun", "ours"] == pytest.approx(m / FACTOR, rel=1e-5)
    ratio = (numbers.loc["particles_in_section_zoom", "ours"]
             / numbers.loc["particles_in_section_global", "ours"])
    assert 0.5 * FACTOR < ratio < 2 * FACTOR
    assert numbers.loc["coarse_mass_fraction_zoom", "ours"] <= 0.01
    assert (tmp_path / "fig7_3.png").stat().st_size > 0
    with pytest.raises(InputError, match="not a snapshot of a zoom run"):
        fig7_3([coarse, coarse], tmp_path / "bad.png")


def test_interval_wall_sums_the_logged_cost_of_each_interval(tmp_path):
    """The wall time from start to time is the sum of each snapshot interval's logged cost
    (not the difference of the cumulative wall_s, which restarts when a run resumes); NaN
    where the log lacks either time or is missing."""
    pd.DataFrame({"time_myr": [0.0, 2.0, 4.0, 6.0], "wall_s": [0.0, 3.0, 1.0, 4.0],
                  "wall_per_myr_s": [0.0, 1.5, 2.5, 1.5]}).to_csv(tmp_path / "run_log.csv",
                                                                 index=False)
    assert zoom_module.interval_wall_s(tmp_path, 2.0, 6.0) == pytest.approx(2 * 2.5 + 2 * 1.5)
    assert zoom_module.interval_wall_s(tmp_path, 0.0, 2.0) == pytest.approx(3.0)
    assert math.isnan(zoom_module.interval_wall_s(tmp_path, 1.0, 6.0))
    assert math.isnan(zoom_module.interval_wall_s(tmp_path / "none", 0.0, 2.0))


def test_contaminated_section_fails_with_a_report(global_run, tmp_path, monkeypatch, capsys):
    """Above the contamination limit the command exits with status 1, one line naming the
    fraction, and the report says it did not pass."""
    run_dir, centre = global_run
    monkeypatch.setattr(zoom_module, "CONTAMINATION_LIMIT", -1.0)
    out = tmp_path / "zoom"
    status = cli.main(["zoom", "--run-dir", str(run_dir), "--time", "4", "--start", "2",
                       "--centre", str(centre[0]), str(centre[1]), "--size", str(SIZE),
                       "--factor", "2", "--out-dir", str(out), "--no-progress"])
    assert status == 1
    assert "contaminated" in capsys.readouterr().err
    assert not bool(pd.read_csv(out / "zoom_report.csv", comment="#").passed.iloc[0])


@pytest.mark.parametrize("change,match", [
    ({"--time": "3"}, "--time 3: .* has no snapshot at 3 Myr"),
    ({"--start": "1"}, "--start 1: .* has no snapshot at 1 Myr"),
    ({"--start": "4"}, "--start 4: must be before --time 4"),
    ({"--centre": ["50", "50"]}, "the section holds no gas"),
    ({"--factor": "1"}, "--factor 1: must be at least 2"),
    ({"--size": "-1"}, "--size -1.0: must be a finite number > 0"),
    ({"--run-dir": "EMPTY"}, "holds no snapshot"),
])
def test_bad_input_is_one_line_and_writes_nothing(global_run, tmp_path, capsys, change, match):
    run_dir, centre = global_run
    (tmp_path / "EMPTY").mkdir()
    options = {"--run-dir": str(run_dir), "--time": "4", "--start": "2",
               "--centre": [str(c) for c in centre], "--size": str(SIZE),
               "--factor": str(FACTOR), "--out-dir": str(tmp_path / "zoom")}
    options.update({k: (str(tmp_path / v) if v == "EMPTY" else v) for k, v in change.items()})
    argv = ["zoom"]
    for flag, value in options.items():
        argv += [flag, *value] if isinstance(value, list) else [flag, value]
    with pytest.raises(SystemExit) as exc:
        cli.main(argv)
    assert exc.value.code == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1
    assert re.search(match, err), err
    out = tmp_path / "zoom"
    assert not out.exists() or not any(out.iterdir())


def test_h2_of_a_zoom_starts_from_its_parents(global_run, zoom_run):
    """H2 post-processed over a zoom starts from the global run's H2 at --start: each particle
    has its parent's fraction, so the H2 mass there is the global run's to round-off; a global
    H2 made with other factors is refused; without `initial` the zoom starts at 0."""
    from galsph.errors import InputError
    from galsph.experiments.h2 import post_process

    run_dir, _ = global_run
    out, _ = zoom_run
    glob = post_process(run_dir)
    zoomed = post_process(out, initial=glob)
    k = int(np.flatnonzero(glob.time.values == 2.0)[0])
    assert glob.h2_mass.values[k] > 0
    assert zoomed.h2_mass.values[0] == pytest.approx(glob.h2_mass.values[k], rel=1e-6)
    parents = read_dataset(out / "snapshot_0002.00Myr.nc").sortby("particle").parent.values
    np.testing.assert_array_equal(zoomed.h2_fraction.values[0],
                                  glob.h2_fraction.sel(particle=parents).values[k])
    assert zoomed.h2_mass.values[-1] > 0
    assert post_process(out).h2_mass.values[0] == 0.0
    with pytest.raises(InputError, match="made with disk_mass_factor"):
        post_process(out, disk_mass_factor=10.0, initial=glob)
