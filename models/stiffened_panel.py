"""A stiffened panel: a plate with flat-bar stiffeners on one side, welded (fillets in every inner corner)
or not: several T-joints in one face.

Run it: ``python models/stiffened_panel.py`` meshes it in two layers and writes stiffened_panel_model.png.
"""

import build123d as bd

PLATE_THICKNESS = 2.0  #: (mm), the minimum width
PLATE_LENGTH = 160.0  #: (mm)
STIFFENERS = 3  #: how many, evenly spaced
PITCH = 45.0  #: their spacing (mm)
STIFFENER_HEIGHT = 18.0  #: above the plate (mm)
STIFFENER_THICKNESS = 2.5  #: (mm)
WELD_RADIUS = 1.0  #: fillet radius in the inner corners (mm); 0 for none
MIN_WIDTH = PLATE_THICKNESS
SIZE = MIN_WIDTH


def model(plate_thickness: float = PLATE_THICKNESS, plate_length: float = PLATE_LENGTH, stiffeners: int = STIFFENERS,
          pitch: float = PITCH, stiffener_height: float = STIFFENER_HEIGHT, stiffener_thickness: float = STIFFENER_THICKNESS,
          weld_radius: float = WELD_RADIUS):
    """The panel as a build123d Face (XY plane, mm): the plate along x with its underside at y = 0, the
    stiffeners up from its top, centred on x = 0."""
    a, t, h = plate_length / 2, plate_thickness, stiffener_height
    points = [(-a, 0.0), (a, 0.0), (a, t)]
    for k in reversed(range(stiffeners)):  # along the top from right to left
        x, s = (k - (stiffeners - 1) / 2) * pitch, stiffener_thickness / 2
        points += [(x + s, t), (x + s, t + h), (x - s, t + h), (x - s, t)]
    points.append((-a, t))
    face = bd.Face(bd.Wire.make_polygon(points, close=True))
    if weld_radius > 0:
        inner = [v for v in face.vertices() if abs(v.Y - t) < 1e-9 and abs(abs(v.X) - a) > 1e-9]
        face = face.fillet_2d(weld_radius, inner)
    return face


face = model()

if __name__ == "__main__":
    import quadlayer_cad as ql

    mesh = ql.mesh_face(face, size=SIZE / 2, layers=2)
    print(mesh, mesh.quality())
    mesh.plot("stiffened_panel_model.png")
