"""The report page (galsph.report): every manifest entry, in its state, with its numbers."""
import re

import pandas as pd
import pytest
import yaml

from galsph import report
from galsph.io import write_csv
from galsph.plots.common import pyplot, save_png


@pytest.fixture
def work(tmp_path):
    """A work folder with one built figure (and its numbers), one built table, one figure the
    configuration did not build and one the manifest lists as not reproduced."""
    plt = pyplot()
    fig, ax = plt.subplots()
    ax.plot([0, 1], [0, 1])
    save_png(fig, tmp_path / "results/figures/fig4_4.png", "thesis Fig 4.4",
             "Ours: run T10 (N = 100,000) at 100 Myr")
    write_csv(pd.DataFrame({"quantity": ["contrast"], "thesis": [40.0], "galsph": [19.5]}),
              tmp_path / "results/figures/fig4_4_numbers.csv")
    write_csv(pd.DataFrame({"v0": [1, 2], "SPH ours": [1, 3], "SPH thesis": [1, 3]}),
              tmp_path / "results/tables/table2_1.csv")
    manifest = {
        "figures": [
            {"id": "fig1_1", "thesis": "Fig 1.1", "caption": "HI and H<sub>2</sub>.",
             "status": "not reproduced", "reason": "observation: Wolfire et al."},
            {"id": "table2_1", "thesis": "Table 2.1", "caption": "Layers for $\\alpha$ SPH.",
             "status": "reproduced", "output": "results/tables/table2_1.csv",
             "numbers": "results/tables/table2_1.csv"},
            {"id": "fig4_4", "thesis": "Fig 4.4", "caption": "Column density at 100 Myr.",
             "status": "reproduced", "output": "results/figures/fig4_4.png",
             "numbers": "results/figures/fig4_4_numbers.csv"},
            {"id": "fig4_5", "thesis": "Fig 4.5", "caption": "Density PDFs.",
             "status": "reproduced", "output": "results/figures/fig4_5.png"},
        ],
        "extras": [{"id": "potential", "output": "results/tables/table2_1.csv",
                    "description": "a table beyond the thesis"}],
    }
    path = tmp_path / "figures.yaml"
    path.write_text(yaml.safe_dump(manifest))
    return tmp_path, path


def test_report_names_every_entry_in_its_state(work):
    root, manifest = work
    out = root / "results" / "index.html"
    counts = report.build_report(manifest, out, root, "smoke")
    assert counts == {"reproduced": 2, "missing": 1, "not-reproduced": 1}
    page = out.read_text()
    for ident in ("fig1_1", "table2_1", "fig4_4", "fig4_5", "potential"):
        assert f"id='{ident}'" in page
    assert "<img src='figures/fig4_4.png'" in page  # relative to the page's folder
    assert "Ours: run T10 (N = 100,000) at 100 Myr" in page  # our caption states the N
    assert re.search(r"<td>40</td>\s*<td>19.5</td>", page)  # thesis beside ours
    assert "H<sub>2</sub>" in page and "α SPH" in page  # the thesis's markup rendered
    assert "observation: Wolfire et al." in page
    assert "not built by this configuration" in page and "snakemake fig4_5" in page
    assert "made by: " in page  # the command in the PNG and CSV provenance
    assert "<code>smoke</code>" in page


@pytest.mark.parametrize("case", ["missing", "not_manifest", "bad_suffix"])
def test_bad_input_is_one_line_exit_2_nothing_written(work, capsys, case):
    root, manifest = work
    if case == "not_manifest":
        manifest.write_text("- just\n- a list\n")
    argv = {"missing": ["--manifest", str(root / "none.yaml")],
            "not_manifest": ["--manifest", str(manifest)],
            "bad_suffix": ["--manifest", str(manifest)]}[case]
    out = root / ("index.txt" if case == "bad_suffix" else "index.html")
    with pytest.raises(SystemExit) as exit_:
        report.main(argv + ["--root", str(root), "--out", str(out)])
    assert exit_.value.code == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and err.startswith("galsph: error:")
    assert not out.exists()
