"""The letter 'm' as one narrow stroke (paper Fig. 12): round arches, a tight U-turn, straight stems.

Meshed with a curvature-based size: short elements in the bends, long ones on the stems.
Run it: ``python models/letter_m.py`` meshes it and writes letter_m_model.png.
"""

import numpy as np

import quadlayer_cad as ql
from quadlayer_cad.cad.profiles import bent_strip

THICKNESS = 1.0
MIN_WIDTH = THICKNESS
SIZE = ql.CurvatureBased(min_length=0.25, max_length=1.5)  #: default size for `quadlayer mesh`


def model(thickness: float = THICKNESS, height: float = 10.0, arch: float = 2.5, turn: float = 1.0):
    """The 'm' as a build123d Face: stem up, arch, stem down, U-turn, stem up, arch, stem down."""
    w, u = 2 * arch, 2 * turn
    points = np.array([[0, 0], [0, height], [w, height], [w, 0], [w + u, 0], [w + u, height], [2 * w + u, height], [2 * w + u, 0]], float)
    return bent_strip(points, [arch, arch, turn, turn, arch, arch], thickness)


face = model()

if __name__ == "__main__":
    mesh = ql.mesh_face(face, size=SIZE)
    print(mesh, mesh.quality())
    mesh.plot("letter_m_model.png")
