"""What every galsph command line shares: a parser whose errors are one line on stderr with
exit status 2, and the checks of a command's outputs and numbers made before anything is
computed (`galsph ...` in galsph.cli, `python -m galsph.plots.*`, `python -m galsph.report`);
the options of a parameter dataclass (e.g. SPHParameters) generated from its fields, so that a
parameter is documented and checked in one place."""
import argparse
import contextlib
import dataclasses
import math
import re
import types
from pathlib import Path


def _one_line(text):
    return " ".join(str(text).split())


@contextlib.contextmanager
def input_errors(parser, prefix=""):
    """Run the block; an InputError raised in it becomes the parser's one-line error (exit 2)."""
    from .errors import InputError

    try:
        yield
    except InputError as err:
        parser.error(_one_line(f"{prefix}{err}"))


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


def parameter_help(cls):
    """{field: text} from the `Attributes` block of a dataclass's docstring: a line that starts
    with a field's name gives its text, more deeply indented lines continue it."""
    names = {f.name for f in dataclasses.fields(cls)}
    lines = (cls.__doc__ or "").split("Attributes", 1)[-1].splitlines()
    out, current, indent = {}, None, 0
    for line in lines:
        m = re.match(r"^(\s+)(\w+)\s+(\S.*)$", line)
        if m and m.group(2) in names and (current is None or len(m.group(1)) <= indent):
            current, indent = m.group(2), len(m.group(1))
            out[current] = m.group(3).strip()
        elif current is not None and line.strip():
            out[current] += " " + line.strip()
    return out


def _field_type(field):
    """int, float, str or bool: the annotation of a field, with `| None` taken off."""
    kind = field.type
    if isinstance(kind, types.UnionType):
        kind = next(t for t in kind.__args__ if t is not type(None))
    return kind


def add_parameter_options(group, cls, names, help=None):
    """Options --<field> (dest: the field name, unset: None, so that the command's own default
    applies) for the fields `names` of dataclass `cls`: typed by the field's annotation (a bool
    gives --x / --no-x), with `cls.CHOICES` as choices, and the help of `parameter_help(cls)`
    with the field's default, unless `help` gives the command's own words for a field."""
    texts = parameter_help(cls)
    fields = {f.name: f for f in dataclasses.fields(cls)}
    choices = getattr(cls, "CHOICES", {})
    for name in names:
        kind = _field_type(fields[name])
        flag = "--" + name.replace("_", "-")
        if name in (help or {}):
            text = help[name]
        else:
            default = fields[name].default
            shown = f"{default:g}" if isinstance(default, float) else default
            text = texts.get(name, "") + ("" if default is None else f" (default {shown})")
        text = text.replace("%", "%%")  # argparse formats help with %
        if kind is bool:
            group.add_argument(flag, dest=name, action=argparse.BooleanOptionalAction, help=text)
        elif name in choices:
            group.add_argument(flag, dest=name, choices=list(choices[name]), help=text)
        else:
            group.add_argument(flag, dest=name, type=kind, metavar="N" if kind is int else "X",
                               help=text)


def check_parameters(parser, cls, args, names):
    """The parser's one-line error unless the options `names` that were given are finite where
    they are numbers and accepted by `cls` itself (its own checks of each value, whose error
    names the refused field as `field` and the reason as `why`, like SPHParameters'), before
    anything runs; returns {name: value} of those given."""
    given = {n: getattr(args, n) for n in names if getattr(args, n) is not None}
    for name, value in given.items():
        if isinstance(value, float):
            finite_number(parser, "--" + name.replace("_", "-"), value)
    try:
        cls(**given)
    except (TypeError, ValueError) as err:
        field = getattr(err, "field", None)  # which value the class refused, where it says
        if field in given:
            parser.error(f"--{field.replace('_', '-')} {given[field]}: {err.why}")
        parser.error(str(err))
    return given
