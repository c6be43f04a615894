"""The two kinds of failure a user can meet.

InputError       bad input (unknown scheme, negative temperature, missing or corrupt file): the
                 command line prints one line and exits with status 2 before writing anything.
SimulationError  a guard of the engine tripped during a run (non-finite value, collapsing h,
                 timestep below the floor): one line naming the time and the particle.
ParameterError   a value a parameter dataclass refuses, naming the field (the command line
                 turns it into "--field value: why").
"""


class InputError(ValueError):
    """Bad user input; raised before any output is written."""


class SimulationError(RuntimeError):
    """A run cannot continue; the message names the simulation time and the particle id."""


def check(name, value, ok, why):
    """Raise InputError("name=value: why") unless `ok`: the parameter checks of the stage
    functions (settle, ics, shock tubes)."""
    if not ok:
        raise InputError(f"{name}={value!r}: {why}")


class ParameterError(ValueError):
    """A parameter value a parameter dataclass (SPHParameters, StellarDiskModel) refuses:
    `field` (its name), `why`; the message reads "field=value: why"."""

    def __init__(self, field, value, why):
        super().__init__(f"{field}={value!r}: {why}")
        self.field, self.why = field, why
