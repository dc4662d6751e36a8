"""A door seal's hollow bulb alone: an oval tube of rubber (outer 14 x 10, wall 1.2 at the sides and 1.6 at
top and bottom), a face with one hole.

Run it: ``python models/seal_bulb.py`` meshes it in two layers and writes seal_bulb_model.png.
"""

import build123d as bd

WALL = 1.2  #: wall thickness at the sides (mm), the minimum width
WIDTH, HEIGHT = 14.0, 10.0  #: the bulb's outer size (mm)
MIN_WIDTH = WALL
SIZE = MIN_WIDTH


def model(width: float = WIDTH, height: float = HEIGHT, wall: float = WALL, top: float = 1.6):
    """The bulb as a build123d Face (XY plane, mm): two ellipses, ``wall`` apart at the sides and ``top`` at
    top and bottom."""
    return bd.Ellipse(width / 2, height / 2) - bd.Ellipse(width / 2 - wall, height / 2 - top)


face = model()

if __name__ == "__main__":
    import quadlayer_cad as ql

    mesh = ql.mesh_face(face, size=SIZE, layers=2)
    print(mesh, mesh.quality())
    mesh.plot("seal_bulb_model.png")
