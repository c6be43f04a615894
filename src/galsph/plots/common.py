"""What every figure module shares: a headless pyplot, the atomic PNG write with the figure's
caption and provenance in its metadata, the atomic write of the CSV a figure plots, and the
command lines' parser and checks of their inputs and outputs (`Parser`, `input_errors`,
`checked_output`, `checked_numbers`, `read_input`, `read_snapshot`/`check_snapshot`,
`read_table`)."""
from pathlib import Path

from .. import __version__
from ..commandline import (Parser, checked_output, finite_number,  # noqa: F401 (re-exported)
                           input_errors)
from ..errors import InputError
from ..io import (DATASET_KINDS, atomic_write, command_line,  # noqa: F401 (re-exported)
                  describe_dataset, git_commit, read_csv, read_dataset,
                  read_table, refuse_other_products, require, software_text,
                  write_csv)


STYLE = Path(__file__).resolve().parent.parent / "galsph.mplstyle"


def pyplot():
    """matplotlib.pyplot on the Agg backend (no display needed), in galsph's house style
    (src/galsph/galsph.mplstyle). Every figure is made after a call of this function."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    plt.style.use(STYLE)
    return plt


# the numbers CSV beside a figure (<figure>_numbers.csv): each number the thesis quotes, ours
# beside it, both with the particle number they were found at
NUMBER_COLUMNS = ["figure", "quantity", "thesis", "thesis_n", "galsph", "galsph_n", "units",
                  "note"]


def numbers_path(out):
    """<figure>_numbers.csv beside the figure `out`."""
    out = Path(out)
    return out.with_name(out.stem + "_numbers.csv")


def write_numbers(rows, out):
    """Write rows of NUMBER_COLUMNS to the numbers CSV of figure `out`; returns the frame."""
    import pandas as pd

    frame = pd.DataFrame(rows, columns=NUMBER_COLUMNS)
    write_csv(frame, numbers_path(out))
    return frame


def save_png(fig, path, title, description, dpi=None):
    """Write `fig` to `path` atomically (at the style's 130 dpi unless `dpi` is given), with its
    title, caption, the galsph version and commit, the numpy, numba and snakemake versions and
    the command (every option) that made it in the PNG metadata, and close it."""
    with atomic_write(path) as tmp:
        fig.savefig(tmp, format="png", dpi=dpi,
                    metadata={"Title": title, "Description": description, "Software": "galsph",
                              "Source": f"galsph {__version__} {git_commit()} "
                                        f"with {software_text()}",
                              "Comment": f"made by: {command_line()}"})
    import matplotlib.pyplot as plt  # not pyplot(): closing must not reset the style

    plt.close(fig)


# --- the command lines' checks of their inputs and outputs ---------------------------------------
# Every figure and table command checks what it reads and where it writes before it computes:
# bad input is one line on stderr ("galsph: error: ..."), exit status 2, and nothing written.

def checked_numbers(parser, checks):
    """Each (flag, value or values, minimum, strict) must be finite and (strictly) above its
    minimum (None: no bound); the parser's error naming the first that is not. None values
    (an option not given) pass."""
    for flag, value, minimum, strict in checks:
        if value is None:
            continue
        for v in (value if isinstance(value, (list, tuple)) else [value]):
            finite_number(parser, flag, v if isinstance(v, int) else float(v), minimum, strict)


def labelled_paths(items, parser, flag):
    """(label, path) of each LABEL=FILE item of option `flag`; the parser's error otherwise."""
    out = []
    for item in items:
        if "=" not in item:
            parser.error(f"{flag} {item}: expected LABEL=FILE")
        label, path = item.split("=", 1)
        out.append((label, path))
    return out


def read_input(flag, path, kind=None, variables=(), attrs=(), expected=None):
    """The dataset at `path` (given as option `flag`), with the variables and attributes the
    command reads; InputError naming the flag, the file and what is missing or what the file
    is. `kind` is a key of io.DATASET_KINDS: the file's `experiment` attribute must be it (and
    `expected`, the words for what is needed, defaults to its description)."""
    expected = expected or DATASET_KINDS.get(kind, kind)
    try:
        ds = read_dataset(path, expected, variables, attrs)
        if kind is not None and str(ds.attrs.get("experiment", "")) != kind:
            raise InputError(f"{path} is not {expected} (it looks like {describe_dataset(ds)})")
    except InputError as err:
        raise InputError(f"{flag}: {err}") from None
    return ds


def check_snapshot(ds, path, variables=(), attrs=()):
    """InputError unless dataset `ds` (read from `path`) is a disk snapshot with `variables`
    and `attrs`: another galsph product (a Chapter 3 or shock-tube snapshot has the same
    variables) is refused by its `experiment` attribute."""
    require(ds, path, DATASET_KINDS["disk"], variables, attrs)
    refuse_other_products(ds, path)
    return ds


def read_snapshot(flag, path, variables=(), attrs=()):
    """The disk snapshot at `path` (option `flag`) with `variables` and `attrs`; InputError
    naming the flag, the file and what is missing or what the file is."""
    try:
        return check_snapshot(read_dataset(path), path, variables, attrs)
    except InputError as err:
        raise InputError(f"{flag}: {err}") from None
