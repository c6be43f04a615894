"""The report a user reads: one HTML page (results/index.html) of every entry of the manifest
(config/figures.yaml) in thesis order.

For each figure or table the page shows the thesis's caption, what galsph made (the PNG, or the
table) with our own caption (the PNG's `Description`, which states the run, particle number or
resolution and time), the table of the thesis's quoted numbers beside ours (the entry's
`numbers` CSV) and the provenance (galsph version, commit and the command that made it); for an
entry galsph does not reproduce, the reason; for one the configuration did not build, that it
did not. The extras (speed/accuracy charts, convergence checks, summary tables) follow.

    python -m galsph.report --manifest config/figures.yaml --out results/index.html

Paths in the manifest are relative to the work folder (`--root`, default the current one); the
page links its figures relative to its own folder, so results/ can be copied elsewhere whole.
"""
import datetime
import html
import os
import re
import sys
from pathlib import Path

import yaml

from . import __version__
from .errors import InputError
from .io import atomic_write, git_commit, read_table

MAX_ROWS = 40  # rows of a numbers table shown on the page (the CSV holds them all)
TEX = {r"\alpha": "α", r"\beta": "β", r"\sigma": "σ", r"\Sigma": "Σ", r"\odot": "☉",
       r"\mu": "μ", r"\rho": "ρ", r"\lambda": "λ", r"\pi": "π", r"\sim": "~", r"\times": "×",
       r"\approx": "≈", r"\propto": "∝", r"\le": "≤", r"\ge": "≥", r"\,": " ", r"\%": "%"}
STYLE = """
body { font-family: sans-serif; max-width: 70em; margin: 1em auto; padding: 0 1em; color: #222; }
h1 { font-size: 1.6em; } h2 { font-size: 1.25em; margin-top: 2em; border-bottom: 1px solid #ccc; }
.entry { margin: 1.5em 0; padding-bottom: 1em; border-bottom: 1px dotted #ddd; }
.status { font-size: 0.85em; padding: 0.1em 0.5em; border-radius: 0.3em; }
.reproduced { background: #d8f0d8; } .missing { background: #f6e3c4; }
.not-reproduced { background: #e4e4e4; }
img { max-width: 100%; border: 1px solid #eee; }
table { border-collapse: collapse; font-size: 0.8em; margin: 0.5em 0; }
td, th { border: 1px solid #ccc; padding: 0.15em 0.4em; text-align: left; }
th { background: #f2f2f2; } .caption { margin: 0.3em 0; } .ours { color: #333; }
.prov { font-size: 0.75em; color: #777; font-family: monospace; word-break: break-all; }
.wide { overflow-x: auto; }
nav a { margin-right: 0.6em; font-size: 0.85em; }
"""


def tex_to_html(text):
    """A caption as HTML: escaped, with the thesis's <sub>/<sup> kept and simple TeX ($\\alpha$,
    ^{..}, _{..}, \\text{..}) turned into characters and tags."""
    out = html.escape(str(text), quote=False)
    out = re.sub(r"&lt;(/?)(sub|sup)&gt;", r"<\1\2>", out)

    def maths(m):
        s = m.group(1)
        s = re.sub(r"\\(?:text|mathrm|rm)\{([^}]*)\}", r"\1", s)
        for k, v in TEX.items():
            s = s.replace(k, v)
        s = re.sub(r"\^\{([^}]*)\}", r"<sup>\1</sup>", s)
        s = re.sub(r"_\{([^}]*)\}", r"<sub>\1</sub>", s)
        s = re.sub(r"\^(\S)", r"<sup>\1</sup>", s)
        s = re.sub(r"_(\S)", r"<sub>\1</sub>", s)
        return s.replace("{", "").replace("}", "").replace("\\", "")

    return re.sub(r"\$([^$]*)\$", maths, out)


def load_manifest(path):
    """The manifest's `figures` and `extras` lists; InputError if it is not one."""
    path = Path(path)
    if not path.is_file():
        raise InputError(f"{path}: no such manifest")
    try:
        data = yaml.safe_load(path.read_text())
    except yaml.YAMLError as err:
        raise InputError(f"{path}: not YAML ({err.__class__.__name__})") from None
    if not isinstance(data, dict) or not isinstance(data.get("figures"), list):
        raise InputError(f"{path}: not a figure manifest (needs a `figures` list)")
    for entry in data["figures"] + data.get("extras", []):
        if not isinstance(entry, dict) or "id" not in entry:
            raise InputError(f"{path}: every entry needs an `id`")
    return data["figures"], data.get("extras", [])


def png_metadata(path):
    """The text chunks of a PNG (Title, Description, Source, Comment), {} if unreadable."""
    from PIL import Image

    try:
        with Image.open(path) as im:
            return {k: str(v) for k, v in im.info.items() if isinstance(v, str)}
    except OSError:
        return {}


def csv_provenance(path):
    """The `#` comment lines that open a galsph CSV, without the `#`."""
    lines = []
    with open(path) as f:
        for line in f:
            if not line.startswith("#"):
                break
            lines.append(line[1:].strip())
    return lines


def table_html(path, max_rows=MAX_ROWS, what="table"):
    """A CSV as an HTML table (its first `max_rows` rows, and how many more the file holds);
    InputError (naming `what`, the manifest entry) if the file is not a readable CSV table."""
    frame = read_table(what, path)
    more = len(frame) - max_rows
    body = "<div class='wide'>" + frame.head(max_rows).to_html(
        index=False, na_rep="", escape=True, border=0, float_format=lambda v: f"{v:.4g}") + "</div>"
    if more > 0:
        body += f"<p class='prov'>… {more} more rows in {html.escape(Path(path).name)}</p>"
    return body


def _link(target, page_dir):
    return html.escape(os.path.relpath(target, page_dir))


def entry_html(entry, root, page_dir, extra=False):
    """The block of one manifest entry, and its state: built, missing or not reproduced."""
    ident = entry["id"]
    title = entry.get("thesis") or ident
    parts = [f"<div class='entry' id='{html.escape(ident)}'>"]
    status = "reproduced" if extra else entry.get("status", "reproduced")
    output = root / entry["output"] if entry.get("output") else None
    if status != "reproduced":
        state = "not-reproduced"
        label = "not reproduced"
    elif output is not None and output.is_file():
        state, label = "reproduced", "reproduced"
    else:
        state, label = "missing", "not built by this configuration"
        if entry.get("profile") == "thesis":
            label += " (config/thesis.yaml builds it)"
    parts.append(f"<h3>{html.escape(title)} <span class='status {state}'>{label}</span>"
                 f" <span class='prov'>{html.escape(ident)}</span></h3>")
    caption = entry.get("description") if extra else entry.get("caption")
    if caption:
        who = "" if extra else "<b>Thesis:</b> "
        parts.append(f"<p class='caption'>{who}{tex_to_html(caption)}</p>")
    if state == "not-reproduced":
        parts.append(f"<p class='ours'><b>Why not:</b> {html.escape(entry.get('reason', ''))}"
                     "</p></div>")
        return "\n".join(parts), state
    if state == "missing":
        parts.append(f"<p class='ours'>Expected at <code>{html.escape(entry['output'])}</code>"
                     "; run <code>snakemake " + html.escape(ident) + "</code> to build it.</p>"
                     "</div>")
        return "\n".join(parts), state
    if output.suffix == ".png":
        meta = png_metadata(output)
        parts.append(f"<a href='{_link(output, page_dir)}'><img src='{_link(output, page_dir)}'"
                     f" alt='{html.escape(title)}'></a>")
        if meta.get("Description"):
            parts.append(f"<p class='ours'><b>galsph:</b> {html.escape(meta['Description'])}"
                         "</p>")
        provenance = [meta.get("Source", ""), meta.get("Comment", "")]
    else:
        parts.append(table_html(output, what=f"manifest entry {ident}"))
        provenance = csv_provenance(output)
    numbers = root / entry["numbers"] if entry.get("numbers") else None
    if numbers is not None and numbers.is_file() and numbers != output:
        parts.append("<p class='caption'><b>The thesis's numbers beside ours</b> "
                     f"(<a href='{_link(numbers, page_dir)}'>{html.escape(numbers.name)}</a>):"
                     "</p>")
        parts.append(table_html(numbers, what=f"manifest entry {ident} (numbers)"))
    provenance = [p for p in provenance if p]
    if provenance:
        parts.append("<p class='prov'>" + "<br>".join(html.escape(p) for p in provenance)
                     + "</p>")
    parts.append("</div>")
    return "\n".join(parts), state


def chapter_of(entry):
    m = re.match(r"(?:fig|table)(\d+)_", entry["id"])
    return int(m.group(1)) if m else 0


def build_report(manifest, out, root=".", label=""):
    """Write the report page `out` for the manifest at `manifest` (see the module docstring);
    returns {state: number of entries}."""
    figures, extras = load_manifest(manifest)
    root, out = Path(root), Path(out)
    page_dir = out.parent.resolve() if out.parent.exists() else out.parent.absolute()
    root = root.resolve()
    counts = {"reproduced": 0, "missing": 0, "not-reproduced": 0}
    sections, chapter = [], None
    for entry in figures:
        c = chapter_of(entry)
        if c != chapter:
            chapter = c
            sections.append(f"<h2 id='chapter{c}'>Chapter {c}</h2>")
        block, state = entry_html(entry, root, page_dir)
        counts[state] += 1
        sections.append(block)
    if extras:
        sections.append("<h2 id='extras'>Beyond the thesis: speed, accuracy, convergence and "
                        "summary tables</h2>")
        for entry in extras:
            block, state = entry_html(entry, root, page_dir, extra=True)
            sections.append(block)
    chapters = sorted({chapter_of(e) for e in figures})
    nav = " ".join(f"<a href='#chapter{c}'>Chapter {c}</a>" for c in chapters)
    nav += " <a href='#extras'>Extras</a>" if extras else ""
    now = datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds")
    head = (f"<h1>galsph: the figures and tables of Dobbs (2007)</h1>"
            f"<p>{counts['reproduced']} reproduced and built, {counts['missing']} reproduced "
            f"by galsph but not built by this configuration, {counts['not-reproduced']} not "
            f"reproduced (observations, diagrams, future work). "
            f"Configuration: <code>{html.escape(label or 'not given')}</code>. "
            "Each figure's own caption gives the particle number or resolution it was run "
            "at; the thesis's are in its caption.</p>"
            f"<p class='prov'>galsph {html.escape(__version__)} commit "
            f"{html.escape(git_commit())}, page made {now}</p><nav>{nav}</nav>")
    page = ("<!DOCTYPE html>\n<html lang='en'><head><meta charset='utf-8'>"
            "<title>galsph report</title>"
            f"<style>{STYLE}</style></head><body>\n{head}\n" + "\n".join(sections)
            + "\n</body></html>\n")
    with atomic_write(out) as tmp:
        Path(tmp).write_text(page, encoding="utf-8")
    return counts


def main(argv=None):
    """Command line (see the module docstring). Bad input: one line, exit status 2."""
    from .commandline import Parser, checked_output

    parser = Parser(prog="python -m galsph.report",
                     description="The HTML report of every manifest entry.")
    parser.add_argument("--manifest", default="config/figures.yaml", metavar="FIGURES.yaml")
    parser.add_argument("--out", default="results/index.html", metavar="INDEX.html")
    parser.add_argument("--root", default=".", metavar="DIR",
                        help="the work folder the manifest's paths are relative to")
    parser.add_argument("--label", default="", help="the configuration's name (config `profile`)")
    args = parser.parse_args(argv)
    checked_output(parser, args.out, ".html")
    if not Path(args.root).is_dir():
        parser.error(f"--root {args.root}: is not a folder (the work folder of the manifest's "
                     "paths)")
    try:
        load_manifest(args.manifest)  # before anything is read or written
    except InputError as err:
        parser.error(" ".join(f"--manifest {err}".split()))
    try:  # a built table that is not a readable CSV stops the page before it is written
        counts = build_report(args.manifest, args.out, args.root, args.label)
    except InputError as err:
        parser.error(" ".join(str(err).split()))
    print(f"wrote {args.out}: {counts['reproduced']} built, {counts['missing']} not built, "
          f"{counts['not-reproduced']} not reproduced", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
