"""The H2 figures of Chapters 5-6 (galsph.plots.ch5, galsph.plots.ch6_h2) on a tiny synthetic
disk: each writes its PNG (with the thesis figure in its metadata), its CSV and its numbers."""
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from galsph.chem.synthetic import write_synthetic_run
from galsph.experiments.h2 import post_process, run_parcel
from galsph.io import read_csv, write_dataset
from galsph.plots import ch5, ch6_h2, common

N = 1500


@pytest.fixture(scope="module")
def data(tmp_path_factory):
    base = tmp_path_factory.mktemp("ch5")
    single = write_synthetic_run(base / "single", n=N, t_end=40.0, every=10.0)
    two = write_synthetic_run(base / "two", n=N, t_end=40.0, every=10.0, two_phase=True)
    files = {}
    for name, run, F, G in (("single", "single", 1, 1), ("two", "two", 1, 1),
                            *((f"sweep_{F}_{G}", "single", F, G) for F in (0.1, 1, 10)
                              for G in (0.1, 1))):
        path = base / f"{name}.nc"
        write_dataset(post_process(base / run, F, G), path)
        files[name] = path
    parcels = []
    for column in ("shock", "fixed"):
        for n_p, t in ch5.FIG5_1_LEFT[:0] or [(60, 20), (600, 20), (6000, 20), (1400, 10),
                                              (1400, 100), (1400, 1000)]:
            parcels.append(run_parcel(float(n_p), float(t), 10.0, column, output_every=1.0,
                                      step=0.1, reference=False))
    return {"base": base, "single": single, "two": two, "files": files, "parcels": parcels}


def _check(out, figure, numbers=True):
    out = Path(out)
    assert out.is_file() and out.with_suffix(".csv").is_file()
    meta = Image.open(out).text
    assert figure in meta["Title"] and "galsph" == meta["Software"]
    if numbers:
        table = read_csv(common.numbers_path(out))
        assert list(table.columns) == common.NUMBER_COLUMNS and len(table) > 0
        return table


def test_fig5_1(data, tmp_path):
    ch5.fig5_1(data["parcels"], tmp_path / "fig5_1.png")
    table = _check(tmp_path / "fig5_1.png", "Fig 5.1")
    assert (table.galsph.iloc[:2] == "yes").all()  # the thesis's two trends, shock column
    plotted = read_csv(tmp_path / "fig5_1.csv")
    assert plotted.h2_over_np.max() <= 0.5
    np.testing.assert_allclose(plotted.h2_fraction, 2 * plotted.h2_over_np, rtol=1e-5)


def test_single_run_figures(data, tmp_path):
    h2 = ch5.load_h2(data["files"]["single"])
    frames = [ch5.snapshot_with_h2(p, h2) for p in data["single"]]
    ch5.fig5_2(frames[-1], tmp_path / "fig5_2.png")
    _check(tmp_path / "fig5_2.png", "Fig 5.2")
    assert len(read_csv(tmp_path / "fig5_2.csv")) == N // 10
    ch5.fig5_3(h2, frames[0], tmp_path / "fig5_3.png")
    assert read_csv(tmp_path / "fig5_3.csv").shape == (5, 7)
    _check(tmp_path / "fig5_3.png", "Fig 5.3")
    ch5.fig5_4([("T50", h2)], tmp_path / "fig5_4.png")
    _check(tmp_path / "fig5_4.png", "Fig 5.4", numbers=False)
    ch5.fig5_5([("a", frames[-1]), ("b", frames[-2])], tmp_path / "fig5_5.png")
    _check(tmp_path / "fig5_5.png", "Fig 5.5", numbers=False)
    ch5.fig5_6(frames[-1], tmp_path / "fig5_6.png")
    maps = read_csv(tmp_path / "fig5_6.csv")
    assert len(maps) == 4 and (maps.h2_max_g_cm2 <= maps.total_max_g_cm2).all()
    ch5.fig5_7(frames[-2:], tmp_path / "fig5_7.png")
    table = _check(tmp_path / "fig5_7.png", "Fig 5.7")
    assert len(table) == 10


def test_sweep_figures(data, tmp_path):
    sweep = [ch5.load_h2(p) for k, p in data["files"].items() if k.startswith("sweep")]
    finals = [ch5.snapshot_with_h2(data["single"][-1], ds) for ds in sweep]
    table = ch5.sweep_table(sweep, finals)
    assert len(table) == 6
    # more mass, more H2; more photodissociation, less
    at_g1 = table[table.photodissociation_factor == 1.0].sort_values("disk_mass_factor")
    assert np.all(np.diff(at_g1.max_h2_fraction) > 0)
    ch5.fig5_8(table, tmp_path / "fig5_8.png")
    _check(tmp_path / "fig5_8.png", "Fig 5.8")
    ch5.fig5_9(table, tmp_path / "fig5_9.png")
    _check(tmp_path / "fig5_9.png", "Fig 5.9")
    low = ch5.load_h2(data["files"]["sweep_1_0.1"])
    ch5.fig5_10([ch5.snapshot_with_h2(p, low) for p in data["single"][2:]],
                tmp_path / "fig5_10.png", 0.1)
    _check(tmp_path / "fig5_10.png", "Fig 5.10", numbers=False)


def test_two_phase_figures(data, tmp_path):
    h2 = ch5.load_h2(data["files"]["two"])
    frame = ch5.snapshot_with_h2(data["two"][2], h2)
    ch6_h2.fig6_4(frame, h2, tmp_path / "fig6_4.png")
    _check(tmp_path / "fig6_4.png", "Fig 6.4")
    ch6_h2.fig6_5(frame, tmp_path / "fig6_5.png")
    _check(tmp_path / "fig6_5.png", "Fig 6.5")
    ch6_h2.fig6_6([("T50", ch5.load_h2(data["files"]["single"])), ("two-phase", h2)],
                  tmp_path / "fig6_6.png")
    table = read_csv(tmp_path / "fig6_6.csv")
    # the time above a fraction cannot grow with the fraction
    for _, sub in table.groupby("run"):
        assert np.all(np.diff(sub.sort_values("threshold").mean_time_myr) <= 1e-9) or \
            sub.n_exceeding.min() == 0
    _check(tmp_path / "fig6_6.png", "Fig 6.6")


def test_studies_and_summary(data, tmp_path):
    single = ch5.load_h2(data["files"]["single"])
    ch5.h2_variants([("a:default", single), ("a:x", ch5.load_h2(data["files"]["sweep_1_0.1"])),
                     ("b:default", ch5.load_h2(data["files"]["sweep_1_1"]))],
                    tmp_path / "v.png", compare_at=40.0)
    table = _check(tmp_path / "v.png", "variants")
    ratio = table[table.quantity == "x / default, run a"].galsph.iloc[0]
    assert float(ratio.split()[0]) > 1  # less photodissociation, more H2
    cadence = table[table.quantity.str.contains("snapshot cadence")].galsph.iloc[0]
    assert float(cadence.split()[0]) == pytest.approx(1.0)
    ch5.h2_resolution([("a", single), ("b", ch5.load_h2(data["files"]["two"]))],
                      tmp_path / "r.png", t_max=40)
    _check(tmp_path / "r.png", "against N")
    summary = ch5.h2_summary([common.numbers_path(tmp_path / "r.png")], [("T50", single)],
                             tmp_path / "h2_summary.csv")
    assert list(summary.columns) == common.NUMBER_COLUMNS
    assert summary.quantity.str.contains("largest H2 fraction, run T50").any()


def test_integration_study_shows_euler_unbounded():
    table = ch5.integration_study("arm", steps_list=[1, 16], euler_steps=[10, 10000])
    euler = table[table.method == "euler"].set_index("steps_per_frame")
    assert not euler.loc[10, "bounded"] and euler.loc[10000, "bounded"]
    ours = table[table.method != "euler"]
    assert ours.bounded.all()
    for _, sub in ours.groupby("method"):
        assert sub.max_error.iloc[-1] < sub.max_error.iloc[0]
