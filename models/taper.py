"""A straight taper: a flat bar whose width grows from 1 to 3 along its 40 mm (a tapered flange, a wedge).

Run it: ``python models/taper.py`` meshes it and writes taper_model.png. Four straight edges: its
columns are found in closed form at one element length (no bubbles needed); ``width_threshold`` adds
layers where it widens.
"""

import build123d as bd

LENGTH = 40.0  #: (mm)
START = 1.0  #: the width at x = 0 (mm), the minimum width
END = 3.0  #: the width at x = LENGTH (mm)
MIN_WIDTH = START
SIZE = MIN_WIDTH


def model(length: float = LENGTH, start: float = START, end: float = END):
    """The taper as a build123d Face (XY plane, mm): its straight side on the x axis."""
    return bd.Face(bd.Wire.make_polygon([(0, 0), (length, 0), (length, end), (0, start)]))


face = model()

if __name__ == "__main__":
    import quadlayer_cad as ql

    mesh = ql.mesh_face(face, size=SIZE)
    print(mesh, mesh.quality())
    mesh.plot("taper_model.png")
