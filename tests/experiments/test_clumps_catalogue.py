"""Cloud catalogues of a snapshot with its H2 (galsph.experiments.clumps, Sections 6.2.1-6.2.2).

A synthetic snapshot: two square H2 blobs of 8 x 8 cells of 5 pc (particles on a 1 pc lattice,
25 per cell, H2 fraction falling linearly from the blob centre so that CF2 sees one peak each),
in a sparse background of particles with almost no H2, away from the blobs.
"""
import math

import numpy as np
import pytest
import xarray as xr

from galsph import cli
from galsph.errors import InputError
from galsph.experiments.clumps import (arm_flags, cloud_catalogue, radius_enclosing,
                                       velocity_dispersion_1d, virial_parameter)
from galsph.experiments.disk import snapshot_path
from galsph.io import write_dataset

T = 100.0
EXTENT = (7.6, 8.0, -0.2, 0.2)  # kpc: 80 x 80 cells of 5 pc
CELL = 0.005
M = 20.0  # Msun per particle
SIGMA_V = 3.0  # km/s, blob A's velocity dispersion per component
BLOBS = {"A": (7.70, -0.10), "B": (7.85, 0.05)}  # lower-left corners (kpc), on cell edges
SIDE = 8 * CELL
RUN = "synthrun"


def _blob(x0, y0):
    s = (np.arange(40) + 0.5) * 1e-3  # 1 pc lattice, 5 x 5 per cell
    gx, gy = np.meshgrid(x0 + s, y0 + s)
    gx, gy = gx.ravel(), gy.ravel()
    r = np.hypot(gx - (x0 + SIDE / 2), gy - (y0 + SIDE / 2))
    f = 0.8 * (1.0 - 0.5 * r / (SIDE / math.sqrt(2)))
    return gx, gy, f


def make_data(factor=1.0):
    rng = np.random.default_rng(7)
    xs, ys, fs, tags = [], [], [], []
    for name, (x0, y0) in BLOBS.items():
        x, y, f = _blob(x0, y0)
        xs.append(x), ys.append(y), fs.append(f), tags.append(np.full(x.size, name))
    # background: uniform, no closer than 10 pc to a blob
    bx = rng.uniform(EXTENT[0], EXTENT[1], 4000)
    by = rng.uniform(EXTENT[2], EXTENT[3], 4000)
    keep = np.ones(bx.size, bool)
    for x0, y0 in BLOBS.values():
        keep &= ~((bx > x0 - 0.01) & (bx < x0 + SIDE + 0.01) & (by > y0 - 0.01)
                  & (by < y0 + SIDE + 0.01))
    xs.append(bx[keep]), ys.append(by[keep]), fs.append(np.full(keep.sum(), 0.01))
    tags.append(np.full(keep.sum(), "-"))
    x, y, f, tag = (np.concatenate(a) for a in (xs, ys, fs, tags))
    n = x.size
    h = np.where(tag == "-", 0.01, 0.001)
    vx = np.full(n, 5.0)
    vy = np.full(n, -210.0)
    vz = np.zeros(n)
    a = tag == "A"
    vx[a] += SIGMA_V * rng.standard_normal(a.sum())
    vy[a] += SIGMA_V * rng.standard_normal(a.sum())
    vz[a] += SIGMA_V * rng.standard_normal(a.sum())
    ids = rng.permutation(n) + 100  # ids not 0..n-1, the arrays not in id order
    spec = {"x": (x, "kpc"), "y": (y, "kpc"), "z": (np.zeros(n), "kpc"), "vx": (vx, "km s-1"),
            "vy": (vy, "km s-1"), "vz": (vz, "km s-1"), "mass": (np.full(n, M), "Msun"),
            "rho": (np.full(n, 1.0), "Msun pc-3"), "h": (h, "kpc"),
            "temperature": (np.full(n, 100.0), "K")}
    snap = xr.Dataset({k: ("particle", v, {"units": u, "long_name": k})
                       for k, (v, u) in spec.items()},
                      coords={"particle": ("particle", ids, {"units": "1"})},
                      attrs={"time": T, "time_units": "Myr", "config": "potential: {}\n"})
    times = np.array([0.0, 50.0, T])
    frac = np.zeros((3, n), np.float32)
    frac[2] = f
    order = np.argsort(ids)  # the H2 dataset in id order, as `galsph h2` writes it
    h2 = xr.Dataset({"h2_fraction": (("time", "particle"), frac[:, order], {"units": "1"})},
                    coords={"time": ("time", times, {"units": "Myr"}),
                            "particle": ("particle", ids[order], {"units": "1"}),
                            "disk_mass_factor": ((), factor, {"units": "1"}),
                            "photodissociation_factor": ((), 1.0, {"units": "1"})},
                    attrs={"run": RUN})
    truth = {name: {"ids": np.sort(ids[tag == name]),
                    "h2": float(np.sum(M * factor * f.astype(np.float32)[tag == name])),
                    "x": x[tag == name], "y": y[tag == name],
                    "m_h2": M * factor * f.astype(np.float32)[tag == name],
                    "v": (vx[tag == name], vy[tag == name], vz[tag == name])}
             for name in BLOBS}
    return snap, h2, truth


@pytest.fixture(scope="module")
def data():
    return make_data()


@pytest.fixture(scope="module")
def catalogues(data):
    snap, h2, _ = data
    return {m: cloud_catalogue(h2, snap, m, time_myr=T, extent=EXTENT) for m in ("cf1", "cf2")}


def _match(cat, truth):
    """The catalogue's clump label of each blob, by its centre."""
    out = {}
    for name, (x0, y0) in BLOBS.items():
        k = np.flatnonzero((np.abs(cat["x_centre"].values - (x0 + SIDE / 2)) < 0.01)
                           & (np.abs(cat["y_centre"].values - (y0 + SIDE / 2)) < 0.01))
        assert k.size == 1
        out[name] = int(k[0])
    return out


@pytest.mark.parametrize("method", ["cf1", "cf2"])
def test_two_blobs_two_clumps_with_their_particles(catalogues, data, method):
    _, _, truth = data
    cat = catalogues[method]
    assert cat.sizes["clump"] == 2
    where = _match(cat, truth)
    for name, k in where.items():
        label = int(cat["clump"].values[k])
        members = np.sort(cat["particle"].values[cat["member_clump"].values == label])
        np.testing.assert_array_equal(members, truth[name]["ids"])
        assert int(cat["n_particles"][k]) == truth[name]["ids"].size
        np.testing.assert_allclose(float(cat["mass_gas"][k]), M * truth[name]["ids"].size)
        rtol = 1e-6 if method == "cf1" else 0.05  # CF1: exactly the binned cells
        np.testing.assert_allclose(float(cat["mass_h2"][k]), truth[name]["h2"], rtol=rtol)
        assert int(cat["n_cells"][k]) == 64
        np.testing.assert_allclose(float(cat["r_eff_pc"][k]), math.sqrt(64 * 25 / math.pi))
        assert not bool(cat["touches_edge"][k])


def test_catalogue_units_and_attrs(catalogues):
    for method, cat in catalogues.items():
        for name, var in cat.variables.items():
            assert "units" in var.attrs, name
        for name in cat.data_vars:
            assert "long_name" in cat[name].attrs, name
        a = cat.attrs
        assert a["method"] == method and a["time_myr"] == T and a["run"] == RUN
        assert a["cell_pc"] == 5.0 and a["n_particles"] == cat.sizes["particle"]
        assert a["threshold_units"] == {"cf1": "Msun", "cf2": "g cm-2"}[method]
        assert a["threshold"] == {"cf1": 100.0, "cf2": 1e-3}[method]
        assert "galsph_version" in a and "git_commit" in a
    # 0.001 g cm^-2 on a 5 pc cell is about 120 Msun (4.79 Msun pc^-2)
    np.testing.assert_allclose(catalogues["cf2"].attrs["threshold_msun_per_cell"], 119.7,
                               rtol=2e-3)


def test_particle_mass_is_the_grids_among_mixed_masses(data):
    """A zoom's catalogue: the particles inside the grid are light, the many outside it heavy;
    the catalogue's particle mass is the one inside (its mass resolution)."""
    snap, h2, _ = data
    mass = snap["mass"].values.copy()
    outside = snap["x"].values >= 7.75  # more than half the particles, outside the grid below
    mass[outside] *= 15.0
    heavy = snap.assign(mass=("particle", mass, snap["mass"].attrs))
    assert np.median(mass) == 15 * M
    cat = cloud_catalogue(h2, heavy, "cf1", time_myr=T, extent=(7.6, 7.75, -0.2, 0.2))
    assert cat.attrs["particle_mass_msun"] == M


def test_sigma_r34_and_alpha(catalogues, data):
    _, _, truth = data
    for method, cat in catalogues.items():
        where = _match(cat, truth)
        a, b = where["A"], where["B"]
        vx, vy, vz = truth["A"]["v"]
        hand = math.sqrt((np.var(vx) + np.var(vy) + np.var(vz)) / 3.0)
        np.testing.assert_allclose(float(cat["sigma_kms"][a]), hand, rtol=1e-9)
        np.testing.assert_allclose(float(cat["sigma_kms"][a]), SIGMA_V, rtol=0.06)
        assert float(cat["sigma_kms"][b]) < 1e-9  # bulk motion only
        # r_34 by hand: about the H2-weighted centre, 3/4 of the H2 mass
        t = truth["A"]
        w = t["m_h2"]
        xc, yc = np.sum(w * t["x"]) / w.sum(), np.sum(w * t["y"]) / w.sum()
        r = np.sort(np.hypot(t["x"] - xc, t["y"] - yc))
        w_sorted = w[np.argsort(np.hypot(t["x"] - xc, t["y"] - yc), kind="stable")]
        k = np.flatnonzero(np.cumsum(w_sorted) >= 0.75 * w.sum() * (1 - 1e-12))[0]
        np.testing.assert_allclose(float(cat["r_34_pc"][a]), 1e3 * r[k], rtol=1e-3)  # lattice ties
        radius = float(cat["r_34_pc"][a] if method == "cf1" else cat["r_eff_pc"][a])
        g = 6.67430e-11 * 1.98841e30 / 3.0856776e19 / 1e6  # kpc (km/s)^2 / Msun
        expect = 5 * float(cat["sigma_kms"][a]) ** 2 * radius * 1e-3 / (
            g * float(cat["mass_gas"][a]))
        np.testing.assert_allclose(float(cat["alpha_virial"][a]), expect, rtol=1e-4)
        assert cat.attrs["alpha_radius"] == {"cf1": "r_34_pc", "cf2": "r_eff_pc"}[method]


def test_r34_of_a_uniform_disk():
    rng = np.random.default_rng(3)
    n, R = 40000, 0.02
    r = R * np.sqrt(rng.uniform(size=n))
    th = rng.uniform(0, 2 * np.pi, n)
    got = radius_enclosing(1.0 + r * np.cos(th), r * np.sin(th), np.ones(n))
    np.testing.assert_allclose(got, math.sqrt(0.75) * R, rtol=0.01)
    assert math.isnan(radius_enclosing([], [], []))


def test_dispersion_and_virial_helpers():
    # two particles at +-1 km/s in x only: 3D dispersion 1, 1D 1/sqrt(3)
    s = velocity_dispersion_1d([-1.0, 1.0], [0.0, 0.0], [0.0, 0.0], [1.0, 1.0])
    np.testing.assert_allclose(s, 1 / math.sqrt(3))
    alpha = virial_parameter(2.0, 10.0, 1e4)
    np.testing.assert_allclose(alpha, 5 * 4 * 0.01 / (4.30091e-6 * 1e4), rtol=1e-4)
    assert np.isnan(virial_parameter(1.0, 1.0, 0.0))


def test_arm_flags_follow_the_gas_not_the_potential():
    """Gas in a ring whose surface density rises as 1 + 0.5 cos(4 (phi - phi_arm)): the arm
    half is within 22.5 deg of an arm (phi_arm + k 90 deg), whatever the potential; a heavy
    cloud in the interarm gap stays interarm; no arms, no arm flags."""
    rng = np.random.default_rng(3)
    n, phi_arm = 200000, 0.3
    phi = rng.uniform(-math.pi, math.pi, 4 * n)
    keep = rng.uniform(0, 1.5, phi.size) < 1 + 0.5 * np.cos(4 * (phi - phi_arm))
    phi = phi[keep][:n]
    r = rng.uniform(7.0, 8.0, phi.size)
    gx, gy, m = r * np.cos(phi), r * np.sin(phi), np.ones(phi.size)
    gap = phi_arm + math.pi / 4  # between two arms
    gx = np.r_[gx, 7.5 * math.cos(gap)]
    gy = np.r_[gy, 7.5 * math.sin(gap)]
    m = np.r_[m, 500.0]  # a dense interarm cloud: 500 times a particle
    az = phi_arm + np.array([0.0, math.pi / 2, 0.3, math.pi / 4, 0.5, -1.2])
    x, y = 7.5 * np.cos(az), 7.5 * np.sin(az)
    expected = np.cos(4 * (az - phi_arm)) > 0  # [T, T, T (17 deg), F, F (29 deg), ...]
    np.testing.assert_array_equal(arm_flags(4, gx, gy, m, x, y), expected)
    assert expected.any() and not expected.all()
    assert not arm_flags(None, gx, gy, m, x, y).any()


def test_disk_mass_factor_scales_masses_not_sigma():
    snap, h2, truth = make_data(factor=2.0)
    cat = cloud_catalogue(h2, snap, "cf1", extent=EXTENT)
    k = _match(cat, truth)["A"]
    np.testing.assert_allclose(float(cat["mass_h2"][k]), truth["A"]["h2"], rtol=1e-6)
    np.testing.assert_allclose(float(cat["mass_gas"][k]), 2 * M * truth["A"]["ids"].size)
    np.testing.assert_allclose(float(cat["sigma_kms"][k]), SIGMA_V, rtol=0.06)
    assert cat.attrs["disk_mass_factor"] == 2.0


@pytest.mark.parametrize("kwargs, match", [
    ({"method": "cf3"}, "method"),
    ({"method": "cf1", "time_myr": 75.0}, "not in the H2 dataset"),
    ({"method": "cf1", "time_myr": 50.0}, "snapshot time"),
    ({"method": "cf1", "extent": (1, 0, 0, 1)}, "extent"),
    ({"method": "cf1", "cell_pc": 0.0}, "cell_pc"),
    ({"method": "cf1", "threshold": -1.0}, "threshold"),
    ({"method": "cf2", "rule": "lowest"}, "rule"),
])
def test_bad_input(data, kwargs, match):
    snap, h2, _ = data
    with pytest.raises(InputError, match=match):
        cloud_catalogue(h2, snap, **{"time_myr": T, "extent": EXTENT, **kwargs})


def test_particles_must_match(data):
    snap, h2, _ = data
    with pytest.raises(InputError, match="particles"):
        cloud_catalogue(h2, snap.isel(particle=slice(1, None)), "cf1", extent=EXTENT)


# --- the command line ------------------------------------------------------------------------

@pytest.fixture(scope="module")
def files(data, tmp_path_factory):
    snap, h2, _ = data
    d = tmp_path_factory.mktemp("clumps")
    write_dataset(h2, d / "h2.nc")
    write_dataset(snap, snapshot_path(d / "results" / "disk" / RUN, T))
    return d


def _cli(args, capsys):
    try:
        rc = cli.main([str(a) for a in args])
    except SystemExit as exc:
        rc = exc.code
    return rc, capsys.readouterr().err


def test_cli_writes_the_catalogue(files, tmp_path, capsys, monkeypatch, catalogues):
    monkeypatch.chdir(files)  # the snapshot found under results/disk/<run>/
    out = tmp_path / "cat.nc"
    rc, err = _cli(["clumps", "--h2", files / "h2.nc", "--time", T, "--method", "cf1",
                    "--out", out, "--extent", *EXTENT], capsys)
    assert rc == 0, err
    with xr.open_dataset(out) as got:
        assert got.sizes["clump"] == 2
        np.testing.assert_allclose(np.sort(got["mass_h2"].values),
                                   np.sort(catalogues["cf1"]["mass_h2"].values))
        assert got["arm"].dtype == bool
    assert out.with_suffix(".csv").is_file()


@pytest.mark.parametrize("change, named", [
    (["--method", "cf3"], "'cf3'"),
    (["--time", "75"], "75 Myr"),
    (["--run-dir", "nowhere"], "nowhere"),
    (["--snapshot", "missing.nc"], "missing.nc"),
    (["--extent", "1", "0", "0", "1"], "--extent"),
    (["--cell-pc", "0"], "--cell-pc"),
])
def test_cli_bad_input_exits_2_writing_nothing(files, tmp_path, capsys, monkeypatch, change,
                                               named):
    monkeypatch.chdir(files)
    out = tmp_path / "sub" / "cat.nc"
    args = ["clumps", "--h2", files / "h2.nc", "--time", T, "--method", "cf1", "--out", out,
            "--extent", *EXTENT]
    rc, err = _cli(args + change, capsys)
    assert rc == 2
    lines = err.strip().splitlines()
    assert len(lines) == 1 and named in lines[0], err
    assert not out.exists() and not out.with_suffix(".csv").exists()
    assert not (tmp_path / "sub").exists()


def test_cli_missing_default_snapshot_names_the_path(files, tmp_path, capsys, monkeypatch):
    monkeypatch.chdir(tmp_path)  # no results/disk/<run>/ here
    out = tmp_path / "cat.nc"
    rc, err = _cli(["clumps", "--h2", files / "h2.nc", "--time", T, "--method", "cf2",
                    "--out", out], capsys)
    assert rc == 2
    assert str(snapshot_path(f"results/disk/{RUN}", T)) in err
    assert len(err.strip().splitlines()) == 1
    assert not out.exists()
