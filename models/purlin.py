"""A roll-formed C purlin with lips: web, two flanges and two stiffening lips, four bends.

Run it: ``python models/purlin.py`` meshes it and writes purlin_model.png. The inner bend radius
may be 0 (sharp inner corners inside outer arcs of radius ``thickness``).
"""

import numpy as np

from quadlayer_cad.cad.profiles import bent_strip

THICKNESS = 2.0  #: sheet thickness (mm), the minimum width
WEB, FLANGE, LIP = 100.0, 50.0, 15.0  #: lengths along the sheet's middle (mm)
INNER_RADIUS = 2.0  #: inner bend radius (mm), here equal to the thickness
MIN_WIDTH = THICKNESS
SIZE = MIN_WIDTH


def model(thickness: float = THICKNESS, web: float = WEB, flange: float = FLANGE, lip: float = LIP,
          inner_radius: float = INNER_RADIUS):
    """The C purlin as a build123d Face (XY plane, mm): the lips point inwards."""
    points = np.array([[flange, web - lip], [flange, web], [0.0, web], [0.0, 0.0], [flange, 0.0], [flange, lip]])
    return bent_strip(points, inner_radius + thickness / 2, thickness)


face = model()

if __name__ == "__main__":
    import quadlayer_cad as ql

    mesh = ql.mesh_face(face, size=SIZE)
    print(mesh, mesh.quality())
    mesh.plot("purlin_model.png")
