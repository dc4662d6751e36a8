"""A tire cross-section (paper Fig. 11): an inverted U whose thickness swells from bead to crown.

Run it: ``python models/tire.py`` meshes it (uniform length, and uniform aspect ratio) and writes
tire_model.png and tire_aspect_model.png.
Mesh it: ``quadlayer mesh models/tire.py --size 6 -o tire.inp --plot tire.png``.
"""

import numpy as np

import quadlayer_cad as ql
from quadlayer_cad.cad.profiles import offset_strip

BEAD = 6.0  #: thickness at the beads (mm), the minimum width
CROWN = 16.0  #: thickness at the crown (mm)
MIN_WIDTH = BEAD
SIZE = MIN_WIDTH  #: default element length for `quadlayer mesh`
ASPECT_SIZE = ql.UniformAspect(1.0)  #: square elements from bead to crown (paper Fig. 11a)


def model(bead: float = BEAD, crown: float = CROWN, width: float = 200.0, height: float = 120.0):
    """The tire section as a build123d Face (XY plane, mm)."""
    w, h = width / 2, height
    centerline = np.array(
        [[-0.80 * w, 0.0], [-0.97 * w, 0.30 * h], [-0.93 * w, 0.70 * h], [-0.70 * w, 0.93 * h],
         [-0.35 * w, 1.0 * h], [0.0, 1.02 * h], [0.35 * w, 1.0 * h], [0.70 * w, 0.93 * h],
         [0.93 * w, 0.70 * h], [0.97 * w, 0.30 * h], [0.80 * w, 0.0]]
    )
    return offset_strip(centerline, lambda t: bead + (crown - bead) * np.sin(np.pi * t) ** 4)


face = model()

if __name__ == "__main__":
    mesh = ql.mesh_face(face, size=SIZE)
    print(mesh, mesh.quality())
    mesh.plot("tire_model.png")
    square = ql.mesh_face(face, size=ASPECT_SIZE)
    print("uniform aspect:", square)
    square.plot("tire_aspect_model.png")
