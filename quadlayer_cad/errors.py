"""The exceptions quadlayer_cad raises.

Every error the library raises on purpose is a :class:`QuadLayerError`, so a
parametric study can catch one class and record the message. Each message
names the bad value and says what was expected.
"""

from __future__ import annotations

__all__ = [
    "QuadLayerError",
    "GeometryError",
    "NotNarrowError",
    "SizeFieldError",
    "InvertedElementError",
    "ModelError",
    "MeshIOError",
    "OptionError",
]


class QuadLayerError(Exception):
    """Base class of every error raised by quadlayer_cad."""


class GeometryError(QuadLayerError):
    """The input geometry is unusable: open, degenerate, non-planar, holed, ..."""


class NotNarrowError(GeometryError):
    """The domain is not a narrow four-sided strip (Γ1, Γ2 long; Π1, Π2 short)."""


class SizeFieldError(QuadLayerError):
    """The element length distribution d(x) is invalid somewhere on the domain."""


class InvertedElementError(QuadLayerError):
    """An element stayed inverted after smoothing; the mesh is not returned."""


class ModelError(QuadLayerError):
    """A model script or CAD file could not be read or defines no face."""


class MeshIOError(QuadLayerError):
    """A mesh could not be written (unknown format, missing optional package, ...)."""


class OptionError(QuadLayerError):
    """A meshing option is out of range (layers < 1, ...)."""
