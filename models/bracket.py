"""Press-braked brackets: an L and a Z of sheet metal with sharp bends (or rounded ones).

Run it: ``python models/bracket.py`` meshes both and writes bracket_model.png (the L) and
bracket_z_model.png.
``inner_radius=0`` gives a sharp inner corner inside an outer arc of radius ``thickness``, as a
press brake bends a sheet; ``drawn_sharp=True`` the polygon a sketch gives, sharp on both sides.
"""

import numpy as np

from quadlayer_cad.cad.profiles import bent_polygon, bent_strip

THICKNESS = 2.0  #: sheet thickness (mm), the minimum width
FLANGES = (30.0, 20.0)  #: the L's flange lengths along the sheet's middle (mm)
Z_FLANGES = (20.0, 30.0, 20.0)  #: the Z's: flange, web, flange
BEND_ANGLE = 90.0  #: how far each bend turns (degrees)
INNER_RADIUS = 0.0  #: inner bend radius (mm); 0 for a sharp inner corner
MIN_WIDTH = THICKNESS
SIZE = MIN_WIDTH


def _polyline(flanges, turns) -> np.ndarray:
    """The sheet's middle line: segments of lengths ``flanges`` turning by ``turns`` (degrees) between them."""
    heading, points = 0.0, [np.zeros(2)]
    for k, length in enumerate(flanges):
        if k:
            heading += np.radians(turns[k - 1])
        points.append(points[-1] + length * np.array([np.cos(heading), np.sin(heading)]))
    return np.array(points)


def _sheet(points: np.ndarray, thickness: float, inner_radius: float, drawn_sharp: bool):
    if drawn_sharp:
        return bent_polygon(points, thickness)
    return bent_strip(points, inner_radius + thickness / 2, thickness)


def l_bracket(thickness: float = THICKNESS, flanges=FLANGES, bend_angle: float = BEND_ANGLE,
              inner_radius: float = INNER_RADIUS, drawn_sharp: bool = False):
    """The L bracket as a build123d Face (XY plane, mm)."""
    return _sheet(_polyline(flanges, [bend_angle]), thickness, inner_radius, drawn_sharp)


def z_bracket(thickness: float = THICKNESS, flanges=Z_FLANGES, bend_angle: float = BEND_ANGLE,
              inner_radius: float = INNER_RADIUS, drawn_sharp: bool = False):
    """The Z bracket (two bends turning opposite ways) as a build123d Face (XY plane, mm)."""
    return _sheet(_polyline(flanges, [bend_angle, -bend_angle]), thickness, inner_radius, drawn_sharp)


def model(thickness: float = THICKNESS, leg: float = FLANGES[0], flange: float = FLANGES[1], bend_angle: float = BEND_ANGLE,
          inner_radius: float = INNER_RADIUS):
    """The L bracket for a parametric study (``quadlayer sweep models/bracket.py --param inner_radius=0:3:4 ...``):
    its keyword defaults are the nominal design."""
    return l_bracket(thickness, (leg, flange), bend_angle, inner_radius)


face = l_bracket()
z_face = z_bracket()
drawn_face = l_bracket(drawn_sharp=True)

if __name__ == "__main__":
    import quadlayer_cad as ql

    for name, shape in (("bracket", face), ("bracket_z", z_face)):
        mesh = ql.mesh_face(shape, size=SIZE)
        print(name, mesh, mesh.quality())
        mesh.plot(f"{name}_model.png")
