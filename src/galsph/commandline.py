"""What every galsph command line shares: a parser whose errors are one line on stderr with
exit status 2, and the checks of a command's outputs and numbers made before anything is
computed (`galsph ...` in galsph.cli, `python -m galsph.plots.*`, `python -m galsph.report`)."""
import argparse
import math
from pathlib import Path


class Parser(argparse.ArgumentParser):
    """An argument parser whose errors are one line on stderr and exit status 2."""

    def error(self, message):
        self.exit(2, f"galsph: error: {message}\n")


KINDS = {".nc": "a netCDF file", ".csv": "a CSV table", ".png": "a PNG figure",
         ".html": "an HTML page"}


def checked_output(parser, path, suffix=".nc", flag="--out"):
    """Fail unless `path` ends in `suffix` and a file can be created there (tried: `probe`)."""
    out = Path(path)
    if out.suffix != suffix:
        parser.error(f"{flag} {path}: the output must be {KINDS[suffix]} ending in {suffix}")
    if out.is_dir():
        parser.error(f"{flag} {path}: is a directory")
    probe(parser, flag, out)
    return out


def checked_out_dir(parser, path, flag="--out-dir"):
    """Fail unless `path` is a folder, or can be made one, in which files can be created."""
    out = Path(path)
    if out.exists() and not out.is_dir():
        parser.error(f"{flag} {path}: exists and is not a folder")
    probe(parser, flag, out)
    return out


def probe(parser, flag, path):
    """Create and remove a temporary file where `path` will be written, or fail with one line."""
    from galsph.errors import InputError
    from galsph.io import probe_writable

    try:
        probe_writable(path)
    except InputError as err:
        parser.error(f"{flag} {err}")


def finite_number(parser, flag, value, minimum=None, strict=True, maximum=None):
    """Fail unless value is finite, (strictly) above minimum and at most maximum."""
    ok = math.isfinite(value) and (minimum is None or (value > minimum if strict
                                                        else value >= minimum))
    ok = ok and (maximum is None or value <= maximum)
    if not ok:
        bound = "" if minimum is None else f" {'>' if strict else '>='} {minimum:g}"
        if maximum is not None:
            bound += f"{' and' if bound else ''} <= {maximum:g}"
        parser.error(f"{flag} {value}: must be a finite number{bound}")
