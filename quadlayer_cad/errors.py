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
    "BranchingError",
    "TaperedError",
    "SizeFieldError",
    "TooManyElementsError",
    "InvertedElementError",
    "ModelError",
    "MeshIOError",
    "OptionError",
    "MeshCheckError",
    "SweepError",
    "QuadLayerWarning",
]


class QuadLayerError(Exception):
    """Base class of every error raised by quadlayer_cad."""


class GeometryError(QuadLayerError):
    """The input geometry is unusable: open, degenerate, non-planar, holed, ..."""


class NotNarrowError(GeometryError):
    """The domain is not a narrow four-sided strip (Γ1, Γ2 long; Π1, Π2 short)."""


class BranchingError(NotNarrowError):
    """The face's chordal axis branches (a T, a Y, a web between flanges): not one strip."""


class TaperedError(NotNarrowError):
    """The face, or a piece of it beyond a branch point, tapers to a point where a strip needs a short end (a wedge, a
    knife-edge lip, a hook's barb): the message says where, and how to give it one."""


class SizeFieldError(QuadLayerError):
    """The element length distribution d(x) is invalid somewhere on the domain."""


class TooManyElementsError(SizeFieldError):
    """The size field asks for more elements than the cap (``max_elements``) allows."""


class InvertedElementError(QuadLayerError):
    """An element stayed inverted after smoothing; the mesh is not returned."""


class ModelError(QuadLayerError):
    """A model script or CAD file could not be read or defines no face."""


class MeshIOError(QuadLayerError):
    """A mesh could not be written (unknown format, missing optional package, ...)."""


class OptionError(QuadLayerError):
    """A meshing option is out of range (layers < 1, ...)."""


class MeshCheckError(QuadLayerError):
    """The finished mesh does not cover its face exactly (a part left out, a corner cut off, a node
    off its edge, a hole or an overlap); it is neither returned nor written."""


class SweepError(QuadLayerError):
    """A parametric sweep cannot run: dask is not installed, the scheduler cannot be reached, the result
    directory cannot be used."""


class QuadLayerWarning(UserWarning):
    """A mesh was made, but something in the input makes part of it poor (a CAD edge far shorter than the elements):
    the message says where and what to change."""
