"""config/figures.yaml, the manifest of every thesis figure and table: it parses, its entries are
well formed and cover each chapter without gaps, and it agrees with what the default workflow
plans (a dry run of the default config in an empty working directory)."""
import re
import subprocess
import sys
from collections import defaultdict
from pathlib import Path

import pytest
import yaml

REPO = Path(__file__).resolve().parents[1]
SNAKEMAKE = Path(sys.executable).parent / "snakemake"
MANIFEST = REPO / "config" / "figures.yaml"
STATUSES = {"reproduced", "not reproduced"}
ID = re.compile(r"^(fig|table)(\d+)_(\d+)$")


@pytest.fixture(scope="module")
def manifest():
    return yaml.safe_load(MANIFEST.read_text(encoding="utf-8"))


def planned_products(workdir, config):
    """Every results/figures and results/tables file a config plans (a dry run)."""
    result = subprocess.run(
        [str(SNAKEMAKE), "-s", str(REPO / "Snakefile"), "-d", str(workdir), "-n",
         "--configfile", str(REPO / "config" / config)],
        capture_output=True, text=True, timeout=120)
    assert result.returncode == 0, result.stderr[-3000:]
    text = result.stdout + result.stderr
    return set(re.findall(r"results/(?:figures|tables)/[A-Za-z0-9_.]+\.(?:png|csv)", text))


@pytest.fixture(scope="module")
def planned(tmp_path_factory):
    """Every results/figures and results/tables file the default config plans."""
    return planned_products(tmp_path_factory.mktemp("dry"), "config.yaml")


def test_manifest_entries(manifest):
    entries = manifest["figures"]
    ids = [e["id"] for e in entries] + [e["id"] for e in manifest["extras"]]
    assert len(ids) == len(set(ids)), "ids are not unique"
    for e in entries:
        m = ID.match(e["id"])
        assert m, e["id"]
        kind, chapter, number = m.groups()
        assert e["thesis"] == f"{'Fig' if kind == 'fig' else 'Table'} {chapter}.{number}"
        assert e["caption"].strip()
        assert e["status"] in STATUSES, e
        if e["status"] == "reproduced":
            folder, suffix = ("figures", "png") if kind == "fig" else ("tables", "csv")
            assert e["output"] == f"results/{folder}/{e['id']}.{suffix}", e
            assert "reason" not in e
        else:
            assert e.get("reason", "").strip(), e
            assert "output" not in e and "numbers" not in e, e
    for e in manifest["extras"]:
        assert e["output"].startswith("results/") and e["description"].strip(), e


def test_manifest_covers_each_chapter_in_order(manifest):
    """Figures (and tables) are numbered 1..max in each chapter with no gap, and listed in
    chapter order, figures of a chapter in their own order."""
    numbers = defaultdict(list)
    chapters = []
    for e in manifest["figures"]:
        kind, chapter, number = ID.match(e["id"]).groups()
        numbers[kind, int(chapter)].append(int(number))
        chapters.append(int(chapter))
    assert chapters == sorted(chapters)
    for (kind, chapter), got in numbers.items():
        assert got == list(range(1, len(got) + 1)), (kind, chapter, got)
    assert sorted(ch for kind, ch in numbers if kind == "fig") == list(range(1, 8))
    assert {ch for kind, ch in numbers if kind == "table"} == {1, 2, 3}


def test_manifest_matches_the_workflow(manifest, planned):
    reproduced = [e for e in manifest["figures"] if e["status"] == "reproduced"
                  and e.get("profile") != "thesis"]
    for e in reproduced:
        assert e["output"] in planned, f"{e['id']}: {e['output']} is not planned"
        if "numbers" in e:
            assert e["numbers"] in planned, f"{e['id']}: {e['numbers']} is not planned"
    extras = [e for e in manifest["extras"] if e.get("profile") != "thesis"]
    for e in extras:
        assert e["output"] in planned, f"extra {e['id']}: {e['output']} is not planned"
    listed = ({e["output"] for e in reproduced} | {e["numbers"] for e in reproduced if "numbers" in e}
              | {e["output"] for e in extras})
    products = {p for p in planned
                if p.endswith(".png") or p.startswith("results/tables/")}
    assert products, "the dry run planned no figures or tables"
    assert products <= listed, f"planned but not in the manifest: {sorted(products - listed)}"


def test_thesis_profile_products_are_built_there_only(manifest, planned, tmp_path):
    """A figure or extra marked `profile: thesis` is planned by config/thesis.yaml and not by
    the default (so the mark cannot go stale either way)."""
    marked = [e for e in manifest["figures"] + manifest["extras"] if e.get("profile") is not None]
    assert marked and all(e["profile"] == "thesis" for e in marked)
    thesis = planned_products(tmp_path, "thesis.yaml")
    for e in marked:
        assert e["output"] not in planned, f"{e['id']} is built by the default: unmark it"
        assert e["output"] in thesis, f"{e['id']}: config/thesis.yaml does not plan it"
