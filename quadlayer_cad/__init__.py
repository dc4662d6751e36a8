"""quadlayer_cad: layered quadrilateral meshes of narrow CAD faces (the Quad-Layer method).

    import build123d as bd, quadlayer_cad as ql
    mesh = ql.mesh_face(face, size=1.5)
    mesh.quality()["min_scaled_jacobian"]
    mesh.write("part.inp"); mesh.plot("part.png")
"""

from importlib import metadata as _metadata

from .cad.face import axis_graph, face_edges, face_sides, mesh_face, mesh_faces, pick_face
from .core.bspline import BSplineCurve
from .core.bubbles import BubbleSettings, Integrator
from .core.conventional import uniform_node_mesh
from .core.curve import Curve, CurveChain, PolylineCurve
from .core.layers import Toward
from .core.mesh import QuadMesh
from .core.options import MeshOptions
from .core.sizing import CurvatureBased, FromField, FromPoints, SizeField, Stations, Uniform, UniformAspect
from .core.solid_mesh import SolidMesh
from .core.strip import mesh_strip
from .errors import (
    BranchingError,
    GeometryError,
    InvertedElementError,
    MeshCheckError,
    MeshIOError,
    ModelError,
    NotNarrowError,
    OptionError,
    QuadLayerError,
    QuadLayerWarning,
    SizeFieldError,
    SweepError,
    TaperedError,
    TooManyElementsError,
)
from .io.element_types import Analysis, ElementType, element_type
from .parametric import full_grid, latin_hypercube, sweep

try:
    __version__ = _metadata.version("quadlayer_cad")  # the one version, pyproject.toml's
except _metadata.PackageNotFoundError:  # pragma: no cover - a source tree that was never installed
    __version__ = "0+unknown"

__all__ = [
    "mesh_face",
    "mesh_faces",
    "mesh_strip",
    "sweep",
    "full_grid",
    "latin_hypercube",
    "face_edges",
    "face_sides",
    "axis_graph",
    "pick_face",
    "MeshOptions",
    "QuadMesh",
    "SolidMesh",
    "Analysis",
    "ElementType",
    "element_type",
    "Toward",
    "Curve",
    "PolylineCurve",
    "CurveChain",
    "BSplineCurve",
    "SizeField",
    "Stations",
    "Uniform",
    "UniformAspect",
    "CurvatureBased",
    "FromField",
    "FromPoints",
    "BubbleSettings",
    "Integrator",
    "uniform_node_mesh",
    "QuadLayerError",
    "QuadLayerWarning",
    "GeometryError",
    "NotNarrowError",
    "BranchingError",
    "TaperedError",
    "SizeFieldError",
    "SweepError",
    "TooManyElementsError",
    "InvertedElementError",
    "MeshCheckError",
    "ModelError",
    "MeshIOError",
    "OptionError",
]
