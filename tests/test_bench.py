"""The benchmark's side-by-side runs against a git revision and its scaling chart (no timings
are checked: those belong in the CSVs)."""
import argparse
import importlib.util
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pandas as pd
import pytest

from galsph import bench
from galsph.io import git_commit, read_csv

REPO = Path(bench.__file__).resolve().parents[2]


def run_bench(*args, cache, cwd):
    env = dict(os.environ, **{bench.CACHE_ENV: str(cache)})
    env.pop("PYTHONDONTWRITEBYTECODE", None)  # the baseline test looks for its bytecode
    return subprocess.run([sys.executable, "-m", "galsph.bench", *map(str, args)], cwd=cwd,
                          env=env, capture_output=True, text=True, timeout=900)


@pytest.fixture(scope="module")
def head_cache(request, tmp_path_factory):
    """A bench cache that outlives the session (pytest's cache folder, git-ignored), so that the
    exported HEAD's numba caches are compiled once, not in every test session; older exports
    are removed."""
    cache = getattr(request.config, "cache", None)
    root = Path(cache.mkdir("galsph_bench")) if cache else tmp_path_factory.mktemp("bench_cache")
    head = bench.resolve_revision("HEAD")
    for old in root.iterdir():
        if old.name != head:
            shutil.rmtree(old, ignore_errors=True)
    return root


def test_unknown_baseline_is_one_line_and_writes_nothing(tmp_path):
    out = tmp_path / "bench.csv"
    done = run_bench("--baseline", "no-such-revision", "--n", 300, "--out", out,
                     cache=tmp_path / "cache", cwd=tmp_path)
    assert done.returncode == 2
    assert done.stderr.count("\n") == 1 and done.stderr.startswith("error: ")
    assert "no-such-revision" in done.stderr
    assert sorted(p.name for p in tmp_path.iterdir()) == []


def test_export_revision_once_and_atomically(tmp_path, monkeypatch):
    monkeypatch.setenv(bench.CACHE_ENV, str(tmp_path))
    sha = bench.resolve_revision("HEAD")
    assert sha == subprocess.run(["git", "rev-parse", "HEAD"], cwd=REPO, capture_output=True,
                                 text=True, check=True).stdout.strip()
    src = bench.export_revision(sha)
    assert src == tmp_path / sha / "src"
    committed = subprocess.run(["git", "show", f"{sha}:src/galsph/bench.py"], cwd=REPO,
                               capture_output=True, text=True, check=True).stdout
    assert (src / "galsph" / "bench.py").read_text() == committed
    assert [p.name for p in tmp_path.iterdir()] == [sha]  # no temporary folder left
    (src / "marker").write_text("reused")
    assert bench.export_revision(sha) == src and (src / "marker").exists()


def test_baseline_head_side_by_side(tmp_path, head_cache):
    sha = bench.resolve_revision("HEAD")
    init = head_cache / sha / "src" / "galsph" / "__init__.py"
    if init.exists():  # its bytecode, written again only if the baseline imports this copy
        Path(importlib.util.cache_from_source(init)).unlink(missing_ok=True)
    out = tmp_path / "side.csv"
    done = run_bench("--baseline", "HEAD", "--case", "uniform", "--n", 512, "--repeats", 1,
                     "--rounds", 2, "--out", out, cache=head_cache, cwd=tmp_path)
    assert done.returncode == 0, done.stderr[-3000:]
    table = read_csv(out)
    assert tuple(table.columns) == bench.SIDE_COLUMNS + bench.COLUMNS
    assert list(table.revision) == ["baseline", "current"] * 2
    assert list(table["round"]) == [1, 1, 2, 2]
    assert set(table.commit[table.revision == "baseline"]) == {sha}
    assert set(table.commit[table.revision == "current"]) == {git_commit()}
    assert set(table.git_commit[table.revision == "baseline"]) == {sha}
    assert (table.case == "uniform").all() and (table.n == 512).all()
    assert (table.updates_per_s > 0).all() and (table.neighbours_mean > 30).all()
    assert Path(importlib.util.cache_from_source(init)).exists()
    assert list((init.parent / "sph" / "__pycache__").glob("*.nbi"))  # its engine compiled
    assert "speed-up current/baseline" in done.stdout
    assert not out.with_name(out.name + ".partial").exists()


def test_scaling_tiny_grid_csv_and_chart(tmp_path):
    out = tmp_path / "bench" / "scaling.csv"
    done = run_bench("--scaling", "--cases", "uniform,disk", "--max-n", 1000, "--repeats", 1,
                     "--warm-myr", 2, "--myr", 3, "--out", out, cache=tmp_path / "cache",
                     cwd=tmp_path)
    assert done.returncode == 0, done.stderr[-3000:]
    table = read_csv(out)
    assert tuple(table.columns) == bench.SCALING_COLUMNS
    assert list(zip(table.case, table.threads)) == [("uniform", 1), ("uniform", 2),
                                                    ("disk", 1), ("disk", 2)]
    assert (table.n <= 1000).all() and set(table.revision) == {"current"}
    assert table.us_per_update.to_numpy() == pytest.approx(1e6 / table.updates_per_s, rel=1e-4)
    png = out.with_suffix(".png")
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert sorted(p.name for p in out.parent.iterdir()) == ["scaling.csv", "scaling.png"]
    png.unlink()
    done = run_bench("--plot-only", "--out", out, cache=tmp_path / "cache", cwd=tmp_path)
    assert done.returncode == 0, done.stderr[-3000:]
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_scaling_grid_capped_at_max_n():
    full = bench.scaling_specs(bench.SCALING, None)
    assert len(full) == 2 * sum(len(ns) for ns in bench.SCALING.values())
    assert bench.scaling_specs(["clumped"], 100_000) == [
        ("clumped", 10_000, 1), ("clumped", 10_000, 2),
        ("clumped", 100_000, 1), ("clumped", 100_000, 2)]
    assert bench.scaling_specs(["uniform"], 5000) == [("uniform", 5000, 1), ("uniform", 5000, 2)]


def test_killed_run_leaves_only_the_partial_file(tmp_path, monkeypatch):
    calls = []

    def fake_row(revision, options):
        calls.append(options)
        if len(calls) == 2:
            raise RuntimeError("killed")
        return {"case": "uniform", "n": 1000, "threads": 1, "updates_per_s": 1e5}

    monkeypatch.setattr(bench, "run_row", fake_row)
    args = argparse.Namespace(repeats=1)
    out = tmp_path / "scaling.csv"
    with pytest.raises(RuntimeError):
        bench.run_rows([("uniform", 1000, 1), ("uniform", 1000, 2)],
                       [("current", "abc", tmp_path)], 1, args, out, bench.SCALING_COLUMNS)
    assert not out.exists()
    assert len(read_csv(out.with_name("scaling.csv.partial"))) == 1


def test_speed_up_is_the_median_of_rounds(capsys):
    table = pd.DataFrame({"revision": ["baseline", "current"] * 3, "round": [1, 1, 2, 2, 3, 3],
                          "case": "uniform", "n": 1000, "threads": 1,
                          "updates_per_s": [100, 150, 100, 300, 200, 200],
                          "s_per_myr": [1.0, 0.5, 1.0, 0.25, 2.0, 2.0]})
    bench.summarise(table, ("case", "n", "threads"), "updates_per_s")
    assert "baseline 100, current 200; speed-up current/baseline 1.500x" in capsys.readouterr().out
    bench.summarise(table, ("case", "n", "threads"), "s_per_myr")
    assert "speed-up current/baseline 2.000x" in capsys.readouterr().out
