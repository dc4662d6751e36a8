"""Parametric studies: a model meshed for every case of a grid of its parameters, on dask.distributed,
into a result store that needs no server and survives being killed (see :func:`sweep`)."""

from .engine import SweepResult, sweep
from .grid import ParameterValues, full_grid, latin_hypercube, parse_parameter

__all__ = ["sweep", "SweepResult", "full_grid", "latin_hypercube", "parse_parameter", "ParameterValues"]
