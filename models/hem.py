"""A hemmed sheet edge: the sheet folded back on itself with inner bend radius half the thickness.

Run it: ``python models/hem.py`` meshes it and writes hem_model.png.
"""

import numpy as np

from quadlayer_cad.cad.profiles import bent_strip

THICKNESS = 1.0  #: sheet thickness (mm), the minimum width
INNER_RADIUS = 0.5  #: inner radius of the fold (mm)
MIN_WIDTH = THICKNESS
SIZE = MIN_WIDTH


def model(thickness: float = THICKNESS, inner_radius: float = INNER_RADIUS, length: float = 30.0, flap: float = 15.0):
    """The hem as a build123d Face: a flat sheet, a 180° fold, and the flap lying back over it."""
    radius = inner_radius + thickness / 2  # centerline radius of each quarter of the fold
    gap = 2 * radius
    points = np.array([[0.0, 0.0], [length, 0.0], [length, gap], [length - flap, gap]])
    return bent_strip(points, radius, thickness)


face = model()

if __name__ == "__main__":
    import quadlayer_cad as ql

    mesh = ql.mesh_face(face, size=SIZE)
    print(mesh, mesh.quality())
    mesh.plot("hem_model.png")
