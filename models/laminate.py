"""Three plies of a curved laminate (a tire carcass, a coated sheet) sharing their interfaces.

The plies are separate faces whose common edges are the same CAD edges; ``ql.mesh_faces``
meshes them as one conforming mesh with an element set per ply.
Run it: ``python models/laminate.py`` writes laminate_model.png.
"""

import build123d as bd
import numpy as np

PLY_THICKNESSES = (1.0, 2.0, 1.0)  #: from the inner to the outer ply (mm)
MIN_WIDTH = min(PLY_THICKNESSES)
SIZE = 2.0


def model(thicknesses=PLY_THICKNESSES, radius: float = 30.0, angle: float = 120.0):
    """The plies as a list of build123d Faces: arcs of a ring, each ply one face."""
    radii = radius + np.concatenate([[0.0], np.cumsum(thicknesses)])
    start = 90 - angle / 2
    arcs = [bd.CenterArc((0, 0), r, start, angle) for r in radii]
    faces = []
    for inner, outer in zip(arcs[:-1], arcs[1:]):
        ends = [bd.Line(inner @ 0, outer @ 0), bd.Line(inner @ 1, outer @ 1)]
        faces.append(bd.Face(bd.Wire([inner, ends[1], outer, ends[0]])))
    return faces


faces = model()
face = faces[1]  # the middle ply alone, for ql.mesh_face; `quadlayer mesh models/laminate.py` meshes the whole stack `faces`

if __name__ == "__main__":
    import quadlayer_cad as ql

    mesh = ql.mesh_faces(faces, size=SIZE, names=["INNER", "CORE", "OUTER"])
    print(mesh, mesh.quality())
    mesh.plot("laminate_model.png", axis=False)
