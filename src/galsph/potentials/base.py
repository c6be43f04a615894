"""What every external potential provides, and how a dataset records the one it was made in.

A potential gives phi and -grad phi at arrays of positions and a time, and the keyword arguments
that rebuild it (`parameters`).  Datasets made in a potential carry its class name in the
`potential_class` attribute and its parameters beside it, so that a reader rebuilds the same
potential (`potential_from`) or refuses a dataset made in another kind.
"""
import inspect
from abc import ABC, abstractmethod

# `potential_class` of a dataset made in no external potential (the shock tubes)
NO_POTENTIAL = "none"


class Potential(ABC):
    """Base class of the external potentials: `phi(x, y, z, t)` per unit mass and
    `acceleration(x, y, z, t)` = -grad phi, on arrays (or scalars) of positions, and
    `parameters()`, plain keyword arguments with which `type(self)(**parameters())` is the same
    potential."""

    @abstractmethod
    def phi(self, x, y, z, t=0.0):
        """The potential per unit mass at the positions and time t."""

    @abstractmethod
    def acceleration(self, x, y, z, t=0.0):
        """(ax, ay, az) = -grad phi at the positions and time t."""

    @abstractmethod
    def parameters(self):
        """Keyword arguments (plain types) that rebuild this potential."""

    @property
    def class_name(self):
        """What a dataset's `potential_class` attribute says for this potential."""
        return type(self).__name__


def _subclasses(cls):
    for sub in cls.__subclasses__():
        yield sub
        yield from _subclasses(sub)


def potential_from(class_name, parameters):
    """The potential a dataset records: its class (by name, any concrete subclass of
    `Potential`) built with its parameters.  Raises ValueError for a class that is not a
    potential or parameters it does not take."""
    from . import galactic, live, sinusoid  # noqa: F401  (every potential class is defined)

    classes = {c.__name__: c for c in _subclasses(Potential)
               if not c.__name__.startswith("_") and not inspect.isabstract(c)}
    if class_name not in classes:
        raise ValueError(f"unknown potential class {class_name!r}; known: "
                         f"{', '.join(sorted(classes))}")
    try:
        return classes[class_name](**parameters)
    except TypeError as exc:
        raise ValueError(f"{class_name}: {exc}") from None
