"""cadquery objects -> OCP shapes (the rest goes through :mod:`quadlayer_cad.cad.occ`)."""

from __future__ import annotations

from ..errors import GeometryError

__all__ = ["to_shape"]


def to_shape(obj):
    """The TopoDS_Shape of a cadquery Face, Wire, Workplane or Sketch."""
    if hasattr(obj, "vals") and callable(obj.vals):  # Workplane: the objects on its stack
        values = [v for v in obj.vals() if hasattr(v, "wrapped")]
        if len(values) != 1:
            raise GeometryError(
                f"the Workplane holds {len(values)} shapes; expected exactly one face (select it with .faces(...))"
            )
        obj = values[0]
    elif hasattr(obj, "_faces") and not hasattr(obj, "wrapped"):  # Sketch
        obj = obj._faces
    wrapped = getattr(obj, "wrapped", None)
    if wrapped is None:
        raise GeometryError(f"cannot mesh a cadquery {type(obj).__name__}; expected a Face, a Workplane or a Sketch")
    return wrapped
