"""build123d objects -> OCP shapes (the rest goes through :mod:`quadlayer_cad.cad.occ`)."""

from __future__ import annotations

from ..errors import GeometryError

__all__ = ["to_shape"]


def to_shape(obj):
    """The TopoDS_Shape of a build123d Face, Wire, Sketch, Compound or BuildSketch builder."""
    if hasattr(obj, "sketch") and not hasattr(obj, "wrapped"):  # a BuildSketch context
        obj = obj.sketch
    wrapped = getattr(obj, "wrapped", None)
    if wrapped is None:
        raise GeometryError(f"cannot mesh a build123d {type(obj).__name__}; expected a Face, a closed Wire or a Sketch")
    return wrapped
