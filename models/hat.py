"""A roll-formed hat channel: sheet of constant thickness with four filleted bends (20 edges).

Run it: ``python models/hat.py`` meshes it and writes hat_model.png.
"""

import numpy as np

from quadlayer_cad.cad.profiles import bent_strip

THICKNESS = 1.5  #: sheet thickness (mm), the minimum width
BEND_RADIUS = 4.0  #: centerline radius of every bend (mm); inner radius 3.25
MIN_WIDTH = THICKNESS
SIZE = MIN_WIDTH


def model(thickness: float = THICKNESS, bend_radius: float = BEND_RADIUS, depth: float = 25.0):
    """The hat profile as a build123d Face (XY plane, mm)."""
    points = np.array([[0.0, 0.0], [20.0, 0.0], [30.0, depth], [60.0, depth], [70.0, 0.0], [90.0, 0.0]])
    return bent_strip(points, bend_radius, thickness)


face = model()

if __name__ == "__main__":
    import quadlayer_cad as ql

    mesh = ql.mesh_face(face, size=SIZE)
    print(mesh, mesh.quality())
    mesh.plot("hat_model.png")
