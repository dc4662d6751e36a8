"""The cases of a parametric study: parameter values from the command line, the full grid of them, or a
Latin hypercube sample.

    crown=6:10:5     five values from 6 to 10, evenly spaced (start:stop:count)
    radius=2,3,4     these values
    plies=3          one value

A value that reads as an integer stays one (a ply count); the others are floats. The full grid is
every combination, in the order the parameters were given (the last one varying fastest). A Latin
hypercube of N samples (seeded, so a rerun makes the same cases) draws each range parameter as a
real number from N strata of its span [start, stop], and each list parameter from its values, every
value about equally often: give a parameter that must stay whole (a ply count) as a list.
"""

from __future__ import annotations

import itertools
import math
from typing import Mapping, Sequence

import numpy as np

from ..errors import OptionError

__all__ = ["ParameterValues", "parse_parameter", "full_grid", "latin_hypercube"]


class ParameterValues:
    """One parameter's values: ``values`` (a list), and for a range ``start:stop:count`` its ``span`` (start, stop)."""

    def __init__(self, name: str, values: Sequence, span: tuple[float, float] | None = None):
        if not name.isidentifier():
            raise OptionError(f"a parameter name must be a Python identifier (a keyword of model()); got {name!r}")
        if not len(values):
            raise OptionError(f"parameter {name} has no values")
        self.name, self.values, self.span = name, list(values), span

    def __repr__(self) -> str:
        return f"ParameterValues({self.name!r}, {self.values!r})"


def _number(text: str, where: str) -> int | float:
    """A value: an int if it reads as one, else a finite float; OptionError naming ``where``."""
    text = text.strip()
    try:
        return int(text)
    except ValueError:
        pass
    try:
        value = float(text)
    except ValueError:
        raise OptionError(f"{where}: {text!r} is not a number") from None
    if not math.isfinite(value):
        raise OptionError(f"{where}: {text!r} is not a finite number")
    return value


def parse_parameter(text: str) -> ParameterValues:
    """``NAME=START:STOP:COUNT``, ``NAME=V1,V2,...`` or ``NAME=V`` -> its values (OptionError saying what was expected)."""
    name, sep, spec = text.partition("=")
    name = name.strip()
    if not sep or not name or not spec.strip():
        raise OptionError(f"--param {text!r}: expected NAME=START:STOP:COUNT, NAME=V1,V2,... or NAME=V")
    where = f"--param {name}"
    if ":" in spec:
        parts = spec.split(":")
        if len(parts) != 3:
            raise OptionError(f"{where}: a range is START:STOP:COUNT; got {spec!r}")
        start, stop, count = (_number(p, where) for p in parts)
        if not isinstance(count, int) or count < 1:
            raise OptionError(f"{where}: COUNT must be a whole number >= 1; got {parts[2]!r}")
        values = np.linspace(float(start), float(stop), count)
        as_int = isinstance(start, int) and isinstance(stop, int) and np.allclose(values, np.round(values))
        return ParameterValues(name, [int(round(v)) if as_int else float(v) for v in values], (float(start), float(stop)))
    return ParameterValues(name, [_number(v, where) for v in spec.split(",")])


def _checked(parameters: Sequence[ParameterValues]) -> None:
    names = [p.name for p in parameters]
    twice = sorted({n for n in names if names.count(n) > 1})
    if twice:
        raise OptionError(f"parameter {twice[0]} is given twice; give each parameter once")


def full_grid(parameters: Sequence[ParameterValues] | Mapping[str, Sequence]) -> list[dict]:
    """Every combination of the parameters' values, as keyword dicts (the last parameter varying fastest).
    ``parameters``: ParameterValues (:func:`parse_parameter`), or a mapping of name -> a list of values or a range
    tuple (start, stop, count)."""
    parameters = _as_values(parameters)
    _checked(parameters)
    names = [p.name for p in parameters]
    return [dict(zip(names, combination)) for combination in itertools.product(*(p.values for p in parameters))]


def latin_hypercube(parameters: Sequence[ParameterValues] | Mapping[str, Sequence], samples: int, seed: int = 0) -> list[dict]:
    """``samples`` cases by Latin hypercube sampling (scipy.stats.qmc, seeded): a range parameter (``start:stop:count``,
    or in a mapping a tuple (start, stop)) is drawn from its span, a list parameter from its values (a parameter of
    one value keeps it)."""
    from scipy.stats import qmc

    parameters = _as_values(parameters)
    _checked(parameters)
    if samples < 1:
        raise OptionError(f"--samples must be at least 1; got {samples}")
    unit = qmc.LatinHypercube(d=len(parameters), seed=seed).random(samples)  # (samples, d) in [0, 1)
    cases = [{} for _ in range(samples)]
    for j, p in enumerate(parameters):
        if p.span is not None and len(p.values) > 1:
            start, stop = p.span
            column = [float(v) for v in start + unit[:, j] * (stop - start)]
        else:
            column = [p.values[min(int(u * len(p.values)), len(p.values) - 1)] for u in unit[:, j]]
        for case, value in zip(cases, column):
            case[p.name] = value
    return cases


def _as_values(parameters) -> list[ParameterValues]:
    """ParameterValues from a mapping of name -> values (a list of values; a tuple (start, stop) or (start, stop, count):
    a range, of its two ends or count values in the grid, its span in a Latin hypercube), or a list of them, as given."""
    if not isinstance(parameters, Mapping):
        return list(parameters)
    made = []
    for name, values in parameters.items():
        if isinstance(values, tuple) and len(values) in (2, 3):
            start, stop = float(values[0]), float(values[1])
            count = int(values[2]) if len(values) == 3 else 2
            made.append(ParameterValues(name, [float(v) for v in np.linspace(start, stop, count)], (start, stop)))
        else:
            made.append(ParameterValues(name, list(np.atleast_1d(values).tolist()) if not isinstance(values, list) else values))
    return made
