"""The one geometric tolerance the library promises.

A node said to be on a CAD edge is on it, two points said to coincide do, to
:data:`MODEL_TOLERANCE` times the model size (the size of the face or curve at hand).
"""

__all__ = ["MODEL_TOLERANCE"]

MODEL_TOLERANCE = 1e-9
"""Relative to the model size: how far a point may be from where the library says it is."""
