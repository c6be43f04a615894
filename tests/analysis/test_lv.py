"""Longitude-velocity view from an LSR (galsph.analysis.lv, galsph.plots.lv; thesis Section 5.4)."""
import numpy as np
import pytest
import xarray as xr

from galsph.analysis import lv
from galsph.errors import InputError
from galsph.io import read_csv
from galsph.potentials import GalacticPotential


class PowerCurve:
    """v_c = v0 (r / r0)^p: flat (p = 0), rising (p > 0), falling (p < 0)."""

    def __init__(self, p, v0=200.0, r0=6.5):
        self.p, self.v0, self.r0 = p, v0, r0

    def circular_velocity(self, r):
        return self.v0 * (np.asarray(r, dtype=float) / self.r0) ** self.p


def circular(x, y, pot):
    r = np.hypot(x, y)
    vc = pot.circular_velocity(r)
    return vc * y / r, -vc * x / r


def test_longitude_convention_from_the_sun():
    pot = PowerCurve(0.0)
    x = np.array([0.0, 3.0, 0.0, -3.0, 1.0])
    y = np.array([0.0, 6.5, 10.0, 6.5, 5.5])
    lon, _, dist = lv.lsr_view(x, y, 0 * x, 0 * x, (0.0, 6.5), pot)
    np.testing.assert_allclose(lon, [0.0, 90.0, 180.0, 270.0, 45.0], atol=1e-12)
    np.testing.assert_allclose(dist, [6.5, 3.0, 3.5, 3.0, np.sqrt(2)])
    # the LSR moves towards l = 90: +x at (0, 6.5) for the clockwise disk
    np.testing.assert_allclose(lv.lsr_velocity((0.0, 6.5), pot), (200.0, 0.0), atol=1e-12)


def test_longitude_convention_any_lsr():
    pot = PowerCurve(0.0)
    lsr = (5.0, 0.0)  # moves along -y (clockwise)
    vx, vy = lv.lsr_velocity(lsr, pot)
    np.testing.assert_allclose((vx, vy), (0.0, -200.0), atol=1e-12)
    lon, _, _ = lv.lsr_view([0.0, 5.0, 5.0], [0.0, -2.0, 2.0], 0, 0, lsr, pot)
    np.testing.assert_allclose(lon, [0.0, 90.0, 270.0], atol=1e-12)


def test_corotating_clouds_have_zero_vlsr():
    rng = np.random.default_rng(1)
    phi = rng.uniform(0, 2 * np.pi, 500)
    for pot in (PowerCurve(0.0), GalacticPotential()):
        x, y = 6.5 * np.cos(phi), 6.5 * np.sin(phi)
        vx, vy = circular(x, y, pot)
        _, v, _ = lv.lsr_view(x, y, vx, vy, (0.0, 6.5), pot)
        ok = np.isfinite(v)
        assert ok.sum() >= 499
        np.testing.assert_allclose(v[ok], 0.0, atol=1e-9)
    # flat curve: co-rotation at every radius gives V = 0 only on the LSR's circle, but the
    # whole flat disk gives V = v0 (R0/R - 1) sin l
    pot = PowerCurve(0.0)
    x, y = rng.uniform(-10, 10, (2, 300))
    vx, vy = circular(x, y, pot)
    lon, v, _ = lv.lsr_view(x, y, vx, vy, (0.0, 6.5), pot)
    r = np.hypot(x, y)
    np.testing.assert_allclose(v, 200.0 * (6.5 / r - 1) * np.sin(np.radians(lon)), atol=1e-9)


def test_cloud_at_rest_at_l90():
    for pot in (PowerCurve(0.0), GalacticPotential()):
        lon, v, _ = lv.lsr_view([2.0], [6.5], [0.0], [0.0], (0.0, 6.5), pot)
        np.testing.assert_allclose(lon, 90.0)
        np.testing.assert_allclose(v, -pot.circular_velocity(6.5), rtol=1e-12)


@pytest.mark.parametrize("pot", [PowerCurve(0.5), PowerCurve(-0.5), GalacticPotential()])
def test_sin_l_relation(pot):
    rng = np.random.default_rng(2)
    r = rng.uniform(1.0, 12.0, 400)
    phi = rng.uniform(0, 2 * np.pi, 400)
    x, y = r * np.cos(phi), r * np.sin(phi)
    vx, vy = circular(x, y, pot)
    lsr = (0.0, 6.5)
    lon, v, _ = lv.lsr_view(x, y, vx, vy, lsr, pot)
    r0 = 6.5
    omega = pot.circular_velocity(r) / r
    omega0 = pot.circular_velocity(r0) / r0
    expected = (omega - omega0) * r0 * np.sin(np.radians(lon))
    np.testing.assert_allclose(v, expected, atol=1e-9)
    # omega falls outwards for all three: inner-disk clouds in the first quadrant recede
    inner = (r < r0) & (lon > 5) & (lon < 85)
    assert inner.any() and np.all(v[inner] > 0)


def test_lsr_view_bad_lsr_and_cloud_at_lsr():
    with pytest.raises(InputError):
        lv.lsr_view([1.0], [1.0], [0.0], [0.0], (0.0, 0.0), PowerCurve(0.0))
    with pytest.raises(InputError):
        lv.lsr_view([1.0], [1.0], [0.0], [0.0], "abc", PowerCurve(0.0))
    lon, v, d = lv.lsr_view([0.0], [6.5], [1.0], [0.0], (0.0, 6.5), PowerCurve(0.0))
    assert np.isnan(lon[0]) and np.isnan(v[0]) and d[0] == 0


def synthetic(tmp_path=None, shuffle=True):
    """A catalogue of 3 clumps over 8 particles and its snapshot (particles shuffled)."""
    ids = np.arange(10, 18)
    member = np.array([1, 1, 0, 2, 2, 2, 3, 0])
    mass = np.array([1.0, 3.0, 5.0, 1.0, 1.0, 2.0, 4.0, 1.0])
    vx = np.array([10.0, 20.0, 99.0, 1.0, 2.0, 3.0, -5.0, 99.0])
    vy = np.array([0.0, 4.0, 99.0, -1.0, -2.0, -3.0, 7.0, 99.0])
    x = np.array([1.0, 1.0, 0.0, 4.0, 4.0, 4.0, -3.0, 0.0])
    y = np.array([7.0, 7.0, 0.0, 4.0, 4.0, 4.0, 6.0, 0.0])
    cat = xr.Dataset(
        {"mass_h2": ("clump", [40.0, 30.0, 20.0]),
         "x_centre": ("clump", [1.0, 4.0, -3.0]),
         "y_centre": ("clump", [7.0, 4.0, 6.0]),
         "n_particles": ("clump", [2, 3, 1]),
         "arm": ("clump", [True, False, True]),
         "member_clump": ("particle", member)},
        coords={"clump": [1, 2, 3], "particle": ids},
        attrs={"experiment": "clumps", "method": "cf1", "threshold": 10.0,
               "threshold_units": "Msun", "time_myr": 100.0, "run": "synthetic"})
    order = np.random.default_rng(3).permutation(ids.size) if shuffle else np.arange(ids.size)
    snap = xr.Dataset({"x": ("particle", x[order]), "y": ("particle", y[order]),
                       "z": ("particle", 0 * x), "vx": ("particle", vx[order]),
                       "vy": ("particle", vy[order]), "vz": ("particle", 0 * x),
                       "mass": ("particle", mass[order])},
                      coords={"particle": ids[order]},
                      attrs={"time": 100.0, "n_particles": ids.size,
                             "config": "potential: {}\n"})  # as galsph disk records it
    return cat, snap


def test_cloud_velocities_mass_weighted_paired_by_id():
    cat, snap = synthetic()
    vx, vy = lv.cloud_velocities(cat, snap)
    np.testing.assert_allclose(vx, [(10 + 60) / 4, (1 + 2 + 6) / 4, -5.0])
    np.testing.assert_allclose(vy, [12 / 4, (-1 - 2 - 6) / 4, 7.0])
    # the same from an unshuffled snapshot
    np.testing.assert_allclose(lv.cloud_velocities(cat, synthetic(shuffle=False)[1])[0], vx)


def test_cloud_velocities_errors():
    cat, snap = synthetic()
    with pytest.raises(InputError, match="lacks particles"):
        lv.cloud_velocities(cat, snap.drop_sel(particle=[11]))
    with pytest.raises(InputError, match="Myr"):
        lv.cloud_velocities(cat, snap.assign_attrs(time=120.0))
    with pytest.raises(InputError, match="lacks"):
        lv.cloud_velocities(cat.drop_vars("member_clump"), snap)
    # a snapshot whose members lie far from their clumps is not the catalogue's
    far = cat.assign(n_cells=("clump", [1, 1, 1])).assign_attrs(cell_pc=5.0)
    lv.cloud_velocities(far, snap)  # members sit on their centres
    with pytest.raises(InputError, match="outside"):
        lv.cloud_velocities(far, snap.assign(x=snap["x"] + 1.0))
    with pytest.raises(InputError, match="lacks vx"):
        lv.cloud_velocities(cat, snap.drop_vars("vx"))


def test_eighth_of_disk_fraction():
    rng = np.random.default_rng(4)
    r = 10 * np.sqrt(rng.uniform(0, 1, 200_000))
    phi = rng.uniform(0, 2 * np.pi, r.size)
    x, y = r * np.cos(phi), r * np.sin(phi)
    for centre in (lv.DEFAULT_CENTRE_DEG, 0.0, 200.0):
        frac = lv.eighth_of_disk(x, y, centre).mean()
        assert abs(frac - 1 / 8) < 0.004
    # default wedge: azimuths 45-90 deg, in front of (0, 6.5) for the clockwise disk
    m = lv.eighth_of_disk([1.0, 1.0, -0.1, 1.0], [2.0, 0.9, 5.0, -2.0])
    assert m.tolist() == [True, False, False, False]
    # a wedge through azimuth 0 wraps
    assert lv.eighth_of_disk([1.0, 1.0], [0.1, -0.1], 0.0).tolist() == [True, True]
    with pytest.raises(InputError):
        lv.eighth_of_disk(x, y, 0.0, width_deg=0.0)


def test_longitude_range():
    lon = np.array([10.0, 100.0, 200.0, 350.0, np.nan])
    assert lv.in_longitude_range(lon).tolist() == [True, True, True, True, False]
    assert lv.in_longitude_range(lon, (102.49, 141.54)).sum() == 0
    assert lv.in_longitude_range(lon, (90, 210)).tolist() == [False, True, True, False, False]
    assert lv.in_longitude_range(lon, (340, 20)).tolist() == [True, False, False, True, False]


def test_read_survey(tmp_path):
    p = tmp_path / "fcrao.csv"
    p.write_text("# a comment\nGLON, VLSR, name\n102.5, -40.0, a\n-10, 3, b\n120,, c\n")
    s = lv.read_survey(p, "GLON", "VLSR")
    assert list(s.columns) == ["l", "v"]
    np.testing.assert_allclose(s["l"], [102.5, 350.0])
    np.testing.assert_allclose(s["v"], [-40.0, 3.0])
    with pytest.raises(InputError, match="no column l"):
        lv.read_survey(p)
    with pytest.raises(InputError, match="no such file"):
        lv.read_survey(tmp_path / "none.csv")
    bad = tmp_path / "bad.csv"
    bad.write_text("l,v\n1,abc\n")
    with pytest.raises(InputError, match="not numbers"):
        lv.read_survey(bad)
    empty = tmp_path / "empty.csv"
    empty.write_text("")
    with pytest.raises(InputError, match="readable"):
        lv.read_survey(empty)


def _write(tmp_path):
    cat, snap = synthetic()
    c, s = tmp_path / "cat.nc", tmp_path / "snap.nc"
    cat.to_netcdf(c, engine="netcdf4")
    snap.to_netcdf(s, engine="netcdf4")
    return c, s


@pytest.mark.parametrize("product", ["fig5_11", "fig5_12", "fig5_14", "fig6_13"])
def test_cli_writes_figure(tmp_path, product):
    from galsph.plots import lv as plots

    c, s = _write(tmp_path)
    out = tmp_path / "figs" / f"{product}.png"
    assert plots.main([product, "--catalogue", str(c), "--snapshot", str(s),
                       "--out", str(out)]) == 0
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    table = read_csv(out.with_suffix(".csv"))
    assert list(table.columns) == ["clump", "l_deg", "v_lsr_kms", "distance_kpc",
                                   "mass_h2_msun", "x_kpc", "y_kpc"]
    nums = read_csv(out.with_name(f"{product}_numbers.csv"))
    first = nums.iloc[0]
    if product == "fig5_11":
        assert len(table) == 3
    else:
        # the default wedge (azimuth 45-90 deg) holds clumps 1 (1, 7) and 2 (4, 4)
        assert sorted(table["clump"]) == [1, 2]
        assert int(first["galsph"]) == 2
    if product == "fig5_12":
        assert int(first["thesis"]) == 5044
        assert int(nums[nums["quantity"].str.contains("FCRAO")]["thesis"].iloc[0]) == 7724


def test_cli_with_survey_and_range(tmp_path):
    from galsph.plots import lv as plots

    c, s = _write(tmp_path)
    sv = tmp_path / "yang.csv"
    sv.write_text("GLON,VLSR\n10,5\n120,-30\n130,-40\n")
    out = tmp_path / "fig5_13.png"
    assert plots.main(["fig5_13", "--catalogue", str(c), "--snapshot", str(s), "--out",
                       str(out), "--survey", str(sv), "--survey-l", "GLON", "--survey-v",
                       "VLSR", "--l-range", "0", "180"]) == 0
    nums = read_csv(out.with_name("fig5_13_numbers.csv"))
    row = nums[nums["quantity"].str.contains("Yang")].iloc[0]
    assert int(row["thesis"]) == 1331 and int(row["galsph"]) == 3


@pytest.mark.parametrize("change", ["no_member", "bad_survey_column", "bad_suffix",
                                    "missing_catalogue", "time"])
def test_cli_bad_input_exit_2_nothing_written(tmp_path, capsys, change):
    from galsph.plots import lv as plots

    cat, snap = synthetic()
    if change == "no_member":
        cat = cat.drop_vars("member_clump")
    if change == "time":
        snap = snap.assign_attrs(time=50.0)
    c, s = tmp_path / "cat.nc", tmp_path / "snap.nc"
    cat.to_netcdf(c, engine="netcdf4")
    snap.to_netcdf(s, engine="netcdf4")
    out_dir = tmp_path / "out"
    out = out_dir / ("fig.txt" if change == "bad_suffix" else "fig.png")
    argv = ["fig5_12", "--catalogue", str(tmp_path / "none.nc") if change ==
            "missing_catalogue" else str(c), "--snapshot", str(s), "--out", str(out)]
    if change == "bad_survey_column":
        sv = tmp_path / "s.csv"
        sv.write_text("a,b\n1,2\n")
        argv += ["--survey", str(sv)]
    with pytest.raises(SystemExit) as exc:
        plots.main(argv)
    assert exc.value.code == 2
    err = capsys.readouterr().err
    assert err.startswith("galsph: error:") and err.count("\n") == 1
    assert not out_dir.exists() or not any(out_dir.iterdir())


def test_a_catalogue_without_clouds_gives_an_empty_figure(tmp_path):
    """A threshold no cell reaches leaves no clouds: no velocities, and the figure is still
    drawn (with 0 clouds) rather than failing the workflow."""
    from galsph.plots import lv as plots

    cat, snap = synthetic()
    empty = cat.isel(clump=slice(0, 0))
    empty["member_clump"] = ("particle", np.zeros_like(cat.member_clump.values))
    vx, vy = lv.cloud_velocities(empty, snap)
    assert vx.size == 0 and vy.size == 0
    c, s = tmp_path / "cat.nc", tmp_path / "snap.nc"
    empty.to_netcdf(c, engine="netcdf4")
    snap.to_netcdf(s, engine="netcdf4")
    out = tmp_path / "fig5_12.png"
    assert plots.main(["fig5_12", "--catalogue", str(c), "--snapshot", str(s),
                       "--out", str(out)]) == 0
    assert len(read_csv(out.with_suffix(".csv"))) == 0
