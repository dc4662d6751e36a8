"""cadquery objects -> OCP shapes (the rest goes through :mod:`quadlayer_cad.cad.occ`)."""

from __future__ import annotations

from ..errors import GeometryError

__all__ = ["to_shape"]


def to_shape(obj):
    """The TopoDS_Shape of a cadquery Face, Wire, Workplane or Sketch (a Sketch by its faces, whatever
    it has selected)."""
    import cadquery as cq

    if isinstance(obj, cq.Sketch):
        obj = obj._faces
    elif isinstance(obj, cq.Workplane):  # the objects on its stack
        values = [v for v in obj.vals() if hasattr(v, "wrapped")]
        if len(values) != 1:
            raise GeometryError(
                f"the Workplane holds {len(values)} shapes; expected exactly one face (select it with .faces(...))"
            )
        obj = values[0]
    wrapped = getattr(obj, "wrapped", None)
    if wrapped is None:
        raise GeometryError(f"cannot mesh a cadquery {type(obj).__name__}; expected a Face, a Workplane or a Sketch")
    return wrapped
