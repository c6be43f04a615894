"""The Chapter 4 and Section 6.2 disk products on small synthetic snapshots: what they plot,
their CSV and metadata, and one-line refusals of bad input with nothing written."""
import math

import numpy as np
import pandas as pd
import pytest
import xarray as xr
import yaml
from PIL import Image

from galsph.analysis.pattern import arm_phase, to_pattern_frame
from galsph.io import read_csv, write_dataset
from galsph.plots import ch4, ch6
from galsph.potentials import GalacticPotential

POT = GalacticPotential()


def synthetic_snapshot(t, n=6000, seed=0, two_phase=False, temperature=50.0, arm=0.3):
    """A disk between 5 and 10 kpc whose density is `1 + 30` on the arms (arm phase within
    +-3 degrees of `arm` rad past the minimum), on clockwise circular orbits."""
    rng = np.random.default_rng(seed)
    r = np.sqrt(rng.uniform(25, 100, n))
    th = rng.uniform(0, 2 * np.pi, n)
    xp, yp = r * np.cos(-th), r * np.sin(-th)  # pattern frame
    ph = arm_phase(POT.spiral, xp, yp)
    rho = np.where(np.abs(ph - arm) < math.radians(3), 0.3, 0.01)
    # back to the fixed frame at time t
    x, y = to_pattern_frame(xp, yp, t, -POT.spiral.pattern_speed * 1e6)
    vc = POT.circular_velocity(r)
    phi = np.arctan2(y, x)
    ds = xr.Dataset(
        {"x": ("particle", x), "y": ("particle", y), "z": ("particle", rng.normal(0, 0.1, n)),
         "vx": ("particle", vc * np.sin(phi) + rng.normal(0, 2, n)),
         "vy": ("particle", -vc * np.cos(phi) + rng.normal(0, 2, n)),
         "vz": ("particle", rng.normal(0, 2, n)), "mass": ("particle", np.full(n, 5e8 / n)),
         "rho": ("particle", rho), "h": ("particle", np.full(n, 0.15)),
         "temperature": ("particle", np.where(rng.random(n) < 0.5, 100.0, 1e4) if two_phase
                         else np.full(n, temperature)),
         "phase": ("particle", np.zeros(n, np.int8))},
        coords={"particle": np.arange(n)},
        attrs={"time": float(t), "time_units": "Myr", "two_phase": int(two_phase),
               "temperature_k": -1.0 if two_phase else temperature,
               "config": yaml.safe_dump({"potential": POT.parameters()})})
    return ds


def write_run(folder, times, **kw):
    folder.mkdir(parents=True, exist_ok=True)
    paths = []
    for t in times:
        p = folder / f"snapshot_{t:07.2f}Myr.nc"
        write_dataset(synthetic_snapshot(t, **kw), p)
        paths.append(str(p))
    pd.DataFrame({"time_myr": times, "wall_s": [1.0 + 2 * t for t in times],
                  "wall_per_myr_s": [0.0] + [2.0] * (len(times) - 1)}) \
        .to_csv(folder / "run_log.csv", index=False)
    return paths


def test_ring_profile_figure_finds_the_synthetic_arm(tmp_path):
    paths = write_run(tmp_path / "disk" / "T50", [100.0])
    out = tmp_path / "fig4_5.png"
    assert ch4.main(["fig4_5", "--snapshots", paths[0], paths[0], paths[0], "--out", str(out),
                     "--thesis-times", "100", "100", "100"]) == 0
    frame = read_csv(out.with_suffix(".csv"))
    assert len(frame) == 300 and set(frame["run"]) == {"T50"}
    assert frame["shock_offset_deg"].iloc[0] == pytest.approx(math.degrees(0.3), abs=3.6)
    assert frame["contrast"].iloc[0] == pytest.approx(30.0, rel=0.2)
    meta = Image.open(out).text["Description"]
    assert "Fig 4.5" in meta and "N = 6,000" in meta


def test_column_density_figure_writes_every_nonzero_cell(tmp_path):
    paths = write_run(tmp_path / "disk" / "T50", [50.0, 100.0, 150.0])
    out = tmp_path / "fig4_6.png"
    assert ch4.main(["fig4_6", "--snapshots", *paths, "--out", str(out)]) == 0
    frame = read_csv(out.with_suffix(".csv"))
    assert sorted(frame["panel"].unique()) == [0, 1, 2]
    assert frame["x_kpc"].between(-9, -4).all() and frame["y_kpc"].between(-5, 0).all()
    assert (frame["sigma_msun_pc2"] > 0).all()
    assert "Fig 4.6" in Image.open(out).text["Description"]


def test_summary_and_comparison_tables(tmp_path):
    a = write_run(tmp_path / "disk" / "T50", [0.0, 100.0, 160.0])
    b = write_run(tmp_path / "disk" / "T10000", [0.0, 100.0, 160.0], temperature=1e4, seed=1)
    summary = tmp_path / "disk_summary.csv"
    assert ch4.main(["disk_summary", "--ring-snapshots", a[1], b[1], "--spur-snapshots", a[2],
                     b[2], "--run-threads", "2", "--out", str(summary)]) == 0
    table = read_csv(summary).set_index("run")
    assert list(table.index) == ["T50", "T10000"]
    assert table.loc["T50", "n_particles"] == 6000
    assert table.loc["T50", "simulated_myr"] == 160.0
    assert table.loc["T50", "wall_s_to_t_ring"] == pytest.approx(201.0)  # log: 1 + 2 t
    assert table.loc["T50", "cpu_s_to_t_ring"] == pytest.approx(402.0)  # x 2 threads
    assert table.loc["T50", "shock_offset_deg"] == pytest.approx(math.degrees(0.3), abs=3.6)
    out = tmp_path / "comparison.csv"
    assert ch4.main(["ch4_comparison", "--summary", str(summary), "--roles", "t50=T50",
                     "t10000=T10000", "--out", str(out)]) == 0
    comp = read_csv(out).set_index("quantity")
    row = comp.loc["shock offset from the potential minimum at 7.5 kpc, N = 4, 50 K"]
    assert row["agrees"] == "yes" and row["galsph_n"] == 6000
    assert float(comp.loc["contrast ratio 50 K / 10^4 K", "galsph"]) == pytest.approx(1.0, rel=0.3)


def test_two_phase_table(tmp_path):
    tp = write_run(tmp_path / "disk" / "two-phase", [100.0], two_phase=True)
    sp = write_run(tmp_path / "disk" / "T50", [100.0])
    out = tmp_path / "t.csv"
    assert ch6.main(["ch6_two_phase", "--two-phase", tp[0], "--single-phase", sp[0],
                     "--out", str(out)]) == 0
    t = read_csv(out).set_index("quantity")
    assert "cold minus warm shock offset" in t.index
    assert (t["n_particles"] == 6000).all()


@pytest.mark.parametrize("args, message", [
    (["fig4_5", "--snapshots", "A", "--out", "X.png"], "takes 3 snapshots"),
    (["fig4_16", "--snapshots", "missing.nc", "--out", "X.png"], "no such file"),
    (["fig4_16", "--snapshots", "SNAP", "--out", "X.csv"], "must be a PNG"),
])
def test_bad_input_exits_2_with_one_line_and_writes_nothing(tmp_path, capsys, args, message):
    snap = write_run(tmp_path / "disk" / "T50", [100.0])[0]
    args = [snap if a in ("SNAP", "A") else str(tmp_path / a) if a.startswith("X") else a
            for a in args]
    with pytest.raises(SystemExit) as exc:
        ch4.main(args)
    assert exc.value.code == 2
    err = capsys.readouterr().err.strip()
    assert message in err and len(err.splitlines()) == 1
    assert not list(tmp_path.glob("X*"))


def test_a_single_phase_snapshot_is_refused_by_the_two_phase_figures(tmp_path, capsys):
    snap = write_run(tmp_path / "disk" / "T50", [100.0])[0]
    with pytest.raises(SystemExit) as exc:
        ch6.main(["fig6_2", "--snapshots", snap, "--out", str(tmp_path / "f.png")])
    assert exc.value.code == 2 and "not a two-phase snapshot" in capsys.readouterr().err
    assert not (tmp_path / "f.png").exists()
