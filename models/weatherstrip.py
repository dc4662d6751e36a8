"""A door weatherstrip seal: a hollow bulb on a neck above a base strip, with two fins standing off the base: a
ring and branches in one face (a face with one hole).

Run it: ``python models/weatherstrip.py`` meshes it and writes weatherstrip_model.png.
"""

import build123d as bd

WALL = 1.2  #: the bulb's wall at its sides (mm), the minimum width
BULB = (12.0, 9.0)  #: the bulb's outer width and height (mm)
TOP_WALL = 1.4  #: the bulb's wall at top and bottom (mm)
BASE = (26.0, 1.6)  #: the base strip's length and thickness (mm)
FIN = (1.2, 6.0)  #: each fin's thickness and height below the base (mm)
FIN_OFFSET = 9.0  #: the fins' distance either side of the middle (mm)
NECK = (2.0, 2.5)  #: the neck's thickness and height from the base to the bulb (mm)
MIN_WIDTH = WALL
SIZE = MIN_WIDTH


def model(wall: float = WALL, bulb=BULB, top_wall: float = TOP_WALL, base=BASE, fin=FIN, fin_offset: float = FIN_OFFSET,
          neck=NECK):
    """The seal as a build123d Face (XY plane, mm): the base along x with its top at y = 0, the neck up from its
    middle to the bulb, the fins down from it."""
    width, height = bulb
    ring = bd.Pos(0, neck[1] + height / 2) * (bd.Ellipse(width / 2, height / 2) - bd.Ellipse(width / 2 - wall, height / 2 - top_wall))
    stem = bd.Pos(0, (neck[1] + top_wall / 2) / 2) * bd.Rectangle(neck[0], neck[1] + top_wall / 2)
    strip = bd.Pos(0, -base[1] / 2) * bd.Rectangle(*base)
    fins = [bd.Pos(side * fin_offset, -base[1] - fin[1] / 2 + 0.01) * bd.Rectangle(*fin) for side in (-1, 1)]
    return (ring + stem + strip + fins[0] + fins[1]).face()


face = model()

if __name__ == "__main__":
    import quadlayer_cad as ql

    mesh = ql.mesh_face(face, size=SIZE)
    print(mesh, mesh.quality())
    mesh.plot("weatherstrip_model.png")
