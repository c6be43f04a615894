"""What every figure module shares: a headless pyplot, the atomic PNG write with the figure's
caption and provenance in its metadata, and the atomic write of the CSV a figure plots."""
from .. import __version__
from ..io import atomic_write, command_line, git_commit, write_csv  # noqa: F401 (re-exported)


def pyplot():
    """matplotlib.pyplot on the Agg backend (no display needed)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def save_png(fig, path, title, description, dpi=130):
    """Write `fig` to `path` atomically, with its title, caption, the galsph version and commit
    and the command (every option) that made it in the PNG metadata, and close it."""
    with atomic_write(path) as tmp:
        fig.savefig(tmp, format="png", dpi=dpi,
                    metadata={"Title": title, "Description": description, "Software": "galsph",
                              "Source": f"galsph {__version__} {git_commit()}",
                              "Comment": f"made by: {command_line()}"})
    pyplot().close(fig)
