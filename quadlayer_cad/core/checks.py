"""Checks of option values, one place for each kind: a positive finite number, a whole number >= 1."""

from __future__ import annotations

import math

import numpy as np

from ..errors import OptionError, QuadLayerError

__all__ = ["positive_number", "whole_number"]


def positive_number(value, message: str, error: type[QuadLayerError] = OptionError) -> float:
    """``value`` as a positive finite float, or ``error`` with ``message`` (formatted with ``value=``) where it is not one."""
    try:
        number = float(value)
    except (TypeError, ValueError):
        raise error(message.format(value=value)) from None
    if not math.isfinite(number) or number <= 0:
        raise error(message.format(value=value))
    return number


def whole_number(value, name: str) -> int:
    """``value`` as an int >= 1, or OptionError naming ``name`` and the bad value."""
    if isinstance(value, bool) or not isinstance(value, (int, np.integer)) or value < 1:
        raise OptionError(f"{name} must be a whole number >= 1; got {value!r}")
    return int(value)
