"""Faces drawn the everyday build123d way, as users draw them (not our own filleted models).

Each function returns a build123d Face or Sketch. ``BRANCHES``, ``SHARP``, ``BENDS`` and
``MESHES`` say what quadlayer_cad does with each today: mesh it piece by piece where it branches or steps in thickness,
refuse it for a sharp corner inside a long side that is not a bend's, mesh it with sharp bends,
or mesh it.
"""

from __future__ import annotations

import build123d as bd
import numpy as np

from quadlayer_cad.cad.profiles import bent_strip


def t_joint():
    """Two 2-wide strips as a T."""
    return bd.Rectangle(60, 2) + bd.Pos(0, -15) * bd.Rectangle(2, 30)


def y_joint():
    """Three straight arms 1.5 wide, 120° apart."""
    arms = [bd.Rot(0, 0, a) * bd.Pos(10, 0) * bd.Rectangle(20, 1.5) for a in (0, 120, 240)]
    return arms[0] + arms[1] + arms[2]


def i_beam():
    """build123d's introductory example 8: an I-beam drawn with Polyline and mirror."""
    height, width, thickness = 15.0, 10.0, 1.0
    with bd.BuildSketch() as sketch:
        with bd.BuildLine() as line:
            bd.Polyline(
                (0, height / 2), (width / 2, height / 2), (width / 2, height / 2 - thickness),
                (thickness / 2, height / 2 - thickness), (thickness / 2, -height / 2 + thickness),
                (width / 2, -height / 2 + thickness), (width / 2, -height / 2), (0, -height / 2),
            )
            bd.mirror(line.line, about=bd.Plane.YZ)
        bd.make_face()
    return sketch.sketch


def disc_with_arms():
    """A disc of radius 5 with two 1.2-wide arms."""
    return bd.Circle(5) + bd.Pos(10, 0) * bd.Rectangle(20, 1.2) + bd.Pos(-10, 0) * bd.Rectangle(20, 1.2)


def disc_with_arms_filleted():
    """The same with every corner rounded (r = 0.5)."""
    with bd.BuildSketch() as sketch:
        bd.insert(disc_with_arms())
        bd.fillet(sketch.vertices(), 0.5)
    return sketch.sketch


def l_bracket():
    """An L bracket drawn as a polygon with sharp corners: sheet 2, legs 30 and 20."""
    return bd.Face(bd.Wire.make_polygon([(0, 0), (30, 0), (30, 20), (28, 20), (28, 2), (0, 2)]))


def l_bracket_filleted():
    """The L bracket with its bend rounded on both sides (inner radius 1, outer 1 + 2)."""
    with bd.BuildSketch() as sketch:
        bd.insert(l_bracket())
        bd.fillet(sketch.vertices().filter_by(lambda v: abs(v.X - 28) < 1e-9 and abs(v.Y - 2) < 1e-9), 1.0)
        bd.fillet(sketch.vertices().filter_by(lambda v: abs(v.X - 30) < 1e-9 and abs(v.Y) < 1e-9), 3.0)
    return sketch.sketch


def z_sharp():
    """A Z profile the build123d way: a polyline offset with sharp bends and round end caps."""
    wire = bd.Wire(bd.Polyline((0, 0), (20, 0), (20, 18), (40, 18)).edges())
    return bd.Face(wire.offset_2d(0.75, kind=bd.Kind.INTERSECTION, side=bd.Side.BOTH, closed=False))


def lip_profile():
    """A lip profile with a 45° and a 120° sharp turn, made the same way."""
    c, s = np.cos(np.radians(45)), np.sin(np.radians(45))
    wire = bd.Wire(bd.Polyline((0, 0), (30, 0), (30 + 10 * c, 10 * s), (20, 20)).edges())
    return bd.Face(wire.offset_2d(0.75, kind=bd.Kind.INTERSECTION, side=bd.Side.BOTH, closed=False))


def hat_sharp():
    """A hat channel: a polyline offset with sharp bends."""
    wire = bd.Wire(bd.Polyline((0, 0), (10, 0), (10, 15), (30, 15), (30, 0), (40, 0)).edges())
    return bd.Face(wire.offset_2d(1.0, kind=bd.Kind.INTERSECTION, side=bd.Side.BOTH, closed=False))


def z_purlin():
    """A Z purlin whose inner bend radius equals the thickness: FilletPolyline + offset_2d, round caps."""
    t = 2.0
    line = bd.FilletPolyline((0, 0), (30, 0), (30, 60), (60, 60), radius=t + t / 2)
    return bd.Face(bd.Wire(line.edges()).offset_2d(t / 2, side=bd.Side.BOTH, closed=False))


def round_cap():
    """A strip with half-round ends: a line offset to both sides."""
    return bd.Face(bd.Wire([bd.Line((0, 0), (30, 0))]).offset_2d(1.0, side=bd.Side.BOTH))


def slot():
    """build123d's SlotCenterToCenter."""
    return bd.SlotCenterToCenter(30, 2)


def quarter_caps():
    """A strip whose right end is two quarter arcs and whose left end is a semicircle."""
    return bd.Face(bd.Wire([
        bd.Line((0, 0), (30, 0)), bd.CenterArc((30, 1), 1, -90, 90), bd.CenterArc((30, 1), 1, 0, 90),
        bd.Line((30, 2), (0, 2)), bd.CenterArc((0, 1), 1, 90, 180),
    ]))


def mitred():
    """A strip with one oblique (mitred) end."""
    return bd.Face(bd.Wire.make_polygon([(0, 0), (30, 0), (32, 2), (0, 2)]))


def polyline_sine():
    """A wavy strip drawn as a polygon of 120 line edges: every vertex a corner of 0.3° to 1.8°."""
    x = np.linspace(0, 30, 61)
    return bd.Face(bd.Wire.make_polygon([(a, np.sin(a / 4) + 1) for a in x] + [(a, np.sin(a / 4)) for a in x[::-1]]))


def split_end():
    """A strip whose right end is split into two collinear edges (common in STEP files)."""
    return bd.Face(bd.Wire.make_polygon([(0, 0), (30, 0), (30, 1), (30, 2), (0, 2)]))


def chamfered_end():
    """A strip whose right end is chamfered: three edges, with two 45° corners inside the end."""
    return bd.Face(bd.Wire.make_polygon([(0, 0), (30, 0), (30.5, 0.5), (30.5, 1.5), (30, 2), (0, 2)]))


def small_fillets():
    """A Z of sheet 0.5 whose inner bend radius (0.26) is half the element length users ask for."""
    return bent_strip(np.array([(0, 0), (20, 0), (20, 10), (40, 10)], float), 0.51, 0.5)


def t_joint_welded():
    """The T with its two inner corners filleted (r = 1), as a welded or extruded T is drawn."""
    face = t_joint().face()
    return face.fillet_2d(1.0, [v for v in face.vertices() if abs(v.Y + 1) < 1e-6 and abs(abs(v.X) - 1) < 1e-6])


def y_joint_filleted():
    """The Y with its three inner corners filleted (r = 0.5)."""
    face = y_joint().face()
    return face.fillet_2d(0.5, [v for v in face.vertices() if v.X ** 2 + v.Y ** 2 < 1.0])


def stiffened_panel():
    """A 140 x 2 plate with three 2-wide stiffeners 15 high, 40 apart: three T's in one face."""
    plate = bd.Rectangle(140, 2)
    for x in (-40, 0, 40):
        plate += bd.Pos(x, 8.5) * bd.Rectangle(2, 15)
    return plate


def t_joint_xz():
    """The T drawn on the XZ plane."""
    return bd.Plane.XZ * t_joint()


def cross():
    """Two 1.5-wide bars crossing: four arms from one place (two branch points side by side)."""
    return bd.Rectangle(24, 1.5) + bd.Rectangle(1.5, 24)


def i_beam_rolled():
    """The I-beam with root radii (r = 1) where the web meets the flanges, as rolled sections are."""
    face = i_beam().face()
    return face.fillet_2d(1.0, [v for v in face.vertices() if abs(abs(v.X) - 0.5) < 1e-6 and abs(abs(v.Y) - 6.5) < 1e-6])


def y_thick_arm():
    """A Y whose arm at 120° is 2.5 wide and the others 1.5: its crotches either side of a thin arm are out of line."""
    arms = [bd.Rot(0, 0, a) * bd.Pos(10, 0) * bd.Rectangle(20, w) for a, w in ((0, 1.5), (120, 2.5), (240, 1.5))]
    return arms[0] + arms[1] + arms[2]


def bracket_with_stiffener():
    """An L bracket with a stiffener standing on its flange, all inner corners filleted (r = 0.8)."""
    face = bd.Face(bd.Wire.make_polygon([(0, 0), (30, 0), (30, 20), (28, 20), (28, 2), (16, 2), (16, 12), (14, 12), (14, 2), (0, 2)]))
    return face.fillet_2d(0.8, [v for v in face.vertices() if abs(v.Y - 2) < 1e-6 and 10 < v.X < 29])


def stepped_t():
    """A T whose bar is 3 thick left of the stem and 2 right of it."""
    return bd.Face(bd.Wire.make_polygon([(-20, 0), (20, 0), (20, 2), (1, 2), (1, 15), (-1, 15), (-1, 3), (-20, 3)]))


def staggered_stems():
    """A bar with a stem up and another down, 10 apart."""
    return bd.Rectangle(40, 2) + bd.Pos(-5, 8) * bd.Rectangle(2, 14) + bd.Pos(5, -8) * bd.Rectangle(2, 14)


def y_arc_lips():
    """A stem 1.4 wide with two arc-shaped lips leaving its top 50° apart (offset_2d of arcs, sharp crotch)."""
    def lip(start: float, sweep: float):
        centre = (10 * np.cos(np.radians(start + 180)), 10 * np.sin(np.radians(start + 180)))
        arc = bd.Wire([bd.CenterArc(centre, 10, start, sweep)])
        return bd.Face(arc.offset_2d(0.7, side=bd.Side.BOTH, kind=bd.Kind.INTERSECTION))
    return (bd.Pos(0, -6) * bd.Rectangle(1.4, 12) + lip(0, 50) + lip(180, -50)).face()


def window_frame():
    """A 30 x 20 frame of 2-wide walls with a 2-wide bar down its middle: two holes, two T's."""
    return bd.Rectangle(30, 20) - bd.Pos(-7, 0) * bd.Rectangle(12, 16) - bd.Pos(7, 0) * bd.Rectangle(12, 16)


def ladder():
    """Two 1.5-wide rails and four 1.5-wide rungs: three holes, a network of arms and T's."""
    face = bd.Rectangle(40, 10)
    for x in (-12.75, 0.0, 12.75):
        face -= bd.Pos(x, 0) * bd.Rectangle(11.25, 7)
    return face


def spoked_wheel():
    """A rim 1.5 thick, a hub of radius 2.5 and three spokes 1.5 wide: three holes."""
    face = bd.Circle(12) - bd.Circle(10.5) + bd.Circle(2.5)
    for angle in (0, 120, 240):
        face += bd.Rot(0, 0, angle) * bd.Pos(6.5, 0) * bd.Rectangle(9, 1.5)
    return face


def ring_with_bar():
    """A ring 1.5 thick with a 1.5-wide bar across it: two holes, two T's whose bars are arcs."""
    return bd.Circle(12) - bd.Circle(10.5) + bd.Rectangle(21.5, 1.5)


def star_of_five():
    """Five 1.5-wide arms 72° apart, 16 long, from one point: a junction of five arms."""
    arm = bd.Rectangle(16, 1.5, align=(bd.Align.MIN, bd.Align.CENTER))
    face = arm
    for angle in range(72, 360, 72):
        face += bd.Rot(0, 0, angle) * arm
    return face


def k_joint():
    """A 2-wide upright with two 1.5-wide arms leaving its right side at one place, ±45° (a K): four arms, no cross."""
    arm = bd.Pos(8, 0) * bd.Rectangle(16, 1.5)
    return bd.Rectangle(2, 30) + bd.Rot(0, 0, 45) * arm + bd.Rot(0, 0, -45) * arm


def oblique_t():
    """A 2-wide stem leaving a 2-wide bar at 45°."""
    return bd.Rectangle(40, 2) + bd.Rot(0, 0, 45) * bd.Pos(8, 0) * bd.Rectangle(16, 2)


def fin_standing_on_a_bar(angle: float = 60.0):
    """A fin 6 x 1 drawn as a rectangle standing on the top side of a 20 x 1.5 bar at ``angle`` degrees, its base's
    middle on the side: one base corner pokes out above the side, leaving a V notch 180° - ``angle`` wide."""
    return (bd.Rectangle(20, 1.5) + bd.Pos(0, 0.75) * bd.Rot(0, 0, angle) * bd.Pos(3, 0) * bd.Rectangle(6, 1)).face()


def t_thick_stem():
    """A 1-thick bar on a 4-wide stem 16 long: the stem is wide against the bar, but an arm, not a hub."""
    return bd.Rectangle(40, 1) + bd.Pos(0, -8.5) * bd.Rectangle(4, 16)


def y_unequal_widths():
    """A Y whose arms, 120° apart, are 2, 1 and 1.5 wide."""
    arms = [bd.Rot(0, 0, a) * bd.Rectangle(16, w, align=(bd.Align.MIN, bd.Align.CENTER)) for a, w in ((0, 2.0), (120, 1.0), (240, 1.5))]
    return arms[0] + arms[1] + arms[2]


def k_wide_arms():
    """A 2.57-wide upright with two 2.16-wide arms leaving it at 57.4° and -64° from one point: its two branch points
    lie a sliver (0.18) apart, one junction."""
    arm = bd.Rectangle(14, 2.16, align=(bd.Align.MIN, bd.Align.CENTER))
    return bd.Rectangle(2.57, 30) + bd.Rot(0, 0, 57.4) * arm + bd.Rot(0, 0, -64.0) * arm


def arrow_head():
    """A 2-wide bar whose end stands 1 past two 2-wide barbs leaving it at ±150°: a Y with a nub in its junction."""
    barb = bd.Pos(9, 0) * bd.Rot(0, 0, 150) * bd.Pos(4, 0) * bd.Rectangle(8, 2)
    return bd.Rectangle(20, 2) + barb + bd.Pos(9, 0) * bd.Rot(0, 0, 210) * bd.Pos(4, 0) * bd.Rectangle(8, 2)


def cell_grid():
    """A 30 x 30 extrusion of four square cells, walls 1.5 thick: a cross in the middle, T's round it."""
    face = bd.Rectangle(30, 30)
    for x in (-7.25, 7.25):
        for y in (-7.25, 7.25):
            face -= bd.Pos(x, y) * bd.Rectangle(12.5, 12.5)
    return face


def filleted_cells():
    """A 40 x 20 extrusion of two 17 x 17 cells whose corners are filleted (r = 1.5)."""
    face = bd.Rectangle(40, 20)
    for x in (-10, 10):
        cell = bd.Pos(x, 0) * bd.Rectangle(17, 17)
        face -= cell.face().fillet_2d(1.5, cell.vertices())
    return face


def y_stepped_foot():
    """A seal drawn as a union: a 2-wide foot and two 1.6-wide lips, offset_2d of splines with round caps, starting
    on the foot's top: the foot's corners stand out past the lips (a step either side)."""
    foot = bd.Pos(0, -6) * bd.Rectangle(2, 12)
    lips = []
    for side in (-1, 1):
        middle = bd.Wire([bd.Edge.make_spline([bd.Vector(0, 0), bd.Vector(3 * side, 5), bd.Vector(9 * side, 8)])])
        lips.append(bd.Face(middle.offset_2d(0.8, kind=bd.Kind.ARC, side=bd.Side.BOTH)))
    return (foot + lips[0] + lips[1]).face()


def y_thick_foot():
    """A lip seal drawn as a union: a 3-wide foot and two 1-wide straight lips leaving its top at ±41°: the foot's
    shoulders stand out past the lips by most of a lip's width (longer than half the cut between the crotches)."""
    foot = bd.Pos(0, -6) * bd.Rectangle(3, 12)
    lips = [bd.Rot(0, 0, 41 * side) * bd.Pos(0, 5) * bd.Rectangle(1, 10) for side in (-1, 1)]
    return (foot + lips[0] + lips[1]).face()


def y_thick_foot_filleted():
    """:func:`y_thick_foot` with its three crotches filleted (radius 0.3): each foot shoulder is the rest of a fillet
    running smoothly into a short straight edge."""
    foot = bd.Pos(0, -6) * bd.Rectangle(3, 12)
    lips = [bd.Rot(0, 0, 41 * side) * bd.Pos(0, 5) * bd.Rectangle(1, 10) for side in (-1, 1)]
    seal = foot + lips[0] + lips[1]
    return bd.fillet([v for v in seal.vertices() if abs(v.X) < 1.0 and abs(v.Y) < 1.0], 0.3).face()


def y_one_thick_lip():
    """A Y of 16-long arms: a 1-wide foot and lip, and a 4-wide lip at -45°: its cut takes four times the others'."""
    arms = [bd.Pos(0, -8) * bd.Rectangle(1, 16), bd.Rot(0, 0, 45) * bd.Pos(0, 8) * bd.Rectangle(1, 16),
            bd.Rot(0, 0, -45) * bd.Pos(0, 8) * bd.Rectangle(4, 16)]
    return (arms[0] + arms[1] + arms[2]).face()


def _chamfered(face, at, distance: float):
    """``face`` (a Sketch) with its vertices for which ``at(vertex)`` holds chamfered by ``distance`` (build123d's chamfer)."""
    return bd.chamfer([v for v in face.vertices() if at(v)], distance).face()


def t_chamfered():
    """A T of two 2-thick plates whose crotches are welded with 0.5 chamfers (a fillet weld drawn as a chamfer):
    each crotch is a straight edge between two re-entrant corners."""
    t = bd.Rectangle(30, 2) + bd.Pos(0, -8) * bd.Rectangle(2, 14)
    return _chamfered(t, lambda v: abs(v.Y + 1) < 1e-6 and abs(abs(v.X) - 1) < 1e-6, 0.5)


def y_chamfered():
    """Three 1.5-thick arms, two of them at ±45° from the third's line, their crotches chamfered by 0.3."""
    arms = [bd.Pos(0, -6) * bd.Rectangle(1.5, 12)] + [bd.Rot(0, 0, a) * bd.Pos(0, 6) * bd.Rectangle(1.5, 12) for a in (45, -45)]
    return _chamfered(arms[0] + arms[1] + arms[2], lambda v: np.hypot(v.X, v.Y) < 1.2, 0.3)


def ply_split():
    """A 2-thick ply whose end splits into two 1.2-thick plies at ±20° (a bead's turn-up): their union leaves the
    thick ply's end standing out past the thin ones."""
    main = bd.Rectangle(30, 2)
    plies = [bd.Pos(15, 0) * bd.Rot(0, 0, a) * bd.Pos(8, 0) * bd.Rectangle(16, 1.2) for a in (20, -20)]
    return (main + plies[0] + plies[1]).face()


def y_of_rectangles(widths=(2.46, 1.77, 2.09), angles=(0.0, 145.0, 235.0)):
    """A Y drawn as three rectangles 15 long from one point, of unequal widths: where a wider arm's end corner is not
    covered by the arm beside it, it stands out in a short step beside the cut (on one side, or on both)."""
    arms = [bd.Rot(0, 0, a) * bd.Rectangle(15, w, align=(bd.Align.MIN, bd.Align.CENTER)) for a, w in zip(angles, widths)]
    return (arms[0] + arms[1] + arms[2]).face()


def cross_of_rectangles(widths=(2.58, 1.14, 2.37, 2.66), angles=(0.0, 93.0, 179.0, 293.0)):
    """Four rectangles 14 long from one point, of unequal widths, not quite at right angles: a cross as it is drawn."""
    arms = [bd.Rot(0, 0, a) * bd.Rectangle(14, w, align=(bd.Align.MIN, bd.Align.CENTER)) for a, w in zip(angles, widths)]
    return (arms[0] + arms[1] + arms[2] + arms[3]).face()


def stems_crossing_below_a_bar(angles=(51.0, 118.0), width: float = 1.05):
    """A 40 x 1.37 bar with two stems ``width`` wide, 12 long, leaving its middle line at x = -5 and 0 at ``angles``
    (degrees) below it: they cross about 3.6 below the bar, an X beside the triangular hole they close with it, whose
    corner stands 1 along the stems from the X's crotches outside (the cut from those was taken straight past it)."""
    stems = [bd.Pos(x, 0) * bd.Rot(0, 0, -a) * bd.Rectangle(12, width, align=(bd.Align.MIN, bd.Align.CENTER))
             for x, a in zip((-5.0, 0.0), angles)]
    return (bd.Rectangle(40, 1.37) + stems[0] + stems[1]).face()


def hub_with_arms(radius: float = 4.5, widths=(1.52, 1.3), angles=(45.0, 225.0)):
    """A disc hub of ``radius`` with arms ``widths`` wide and 9 long at ``angles`` (degrees), each starting 0.5 inside
    the rim. Meshed at one layer of the narrowest arm's width, the hub's coarsest triangulation had one point inside
    joined to every corner (ten or eleven quads round one node: 0.588, 0.541)."""
    arms = [bd.Rot(0, 0, a) * bd.Pos(radius - 0.5, 0) * bd.Rectangle(9, w, align=(bd.Align.MIN, bd.Align.CENTER))
            for w, a in zip(widths, angles)]
    face = bd.Circle(radius)
    for arm in arms:
        face = face + arm
    return face.face()


def y_thin_arm_off_a_wide_corner():
    """A thin arm (0.98) leaving where two wide ones (2.68, 2.69) meet at 108°: the wide arm's end corner stands past
    the thin one's side, and the junction's best plan by its angles alone left inverted elements (refused)."""
    return y_of_rectangles((0.98, 2.68, 2.69), (0.0, 161.0, 269.0))


def y_wide_arms_far_apart():
    """Arms 1.94, 1.05 and 2.17 wide at 0°, 154° and 273°: refused at element length 1 and 0.5 (one layer)."""
    return y_of_rectangles((1.94, 1.05, 2.17), (0.0, 154.0, 273.0))


def cross_with_a_nub():
    """An uneven cross whose wide arm's end corner stands 0.24 past a thin arm's side beside a crotch: a corner inside
    a crotch run, which the cross's mapped patch had no node for (the guard refused it: a corner cut off)."""
    return cross_of_rectangles((2.85, 0.99, 2.66, 1.61), (0.0, 85.0, 202.0, 273.0))


def t_stem_near_the_end():
    """A 2-wide stem whose side is 2 from the end of a 2-thick bar: the bar's stub past it is as long as it is wide
    (refused before: "not a narrow strip", its long sides only as long as its ends)."""
    return (bd.Rectangle(40, 2) + bd.Pos(17, -8) * bd.Rectangle(2, 16)).face()


def comb_stem_near_the_end():
    """A bar with two leaning stems, one 3 from the bar's end (its stub 1.85 times as long as wide)."""
    face = bd.Rectangle(40, 2.13)
    for x, width, angle in ((0.0, 0.95, 128.0), (15.0, 1.87, 84.0)):
        face = face + bd.Pos(x, 0) * bd.Rot(0, 0, -angle) * bd.Rectangle(12, width, align=(bd.Align.MIN, bd.Align.CENTER))
    return face.face()


def i_beam_short_flange_filleted():
    """An I-beam whose narrow top flange (5.7 wide, 1.09 thick) stands only 1.3 past its web's side (the web 1.83 thick,
    0.6 off centre, root fillets r = 0.55): the flange's stub past the fillet was taken for a step, and its cut leant
    across the web's (refused: "branches twice within one arm's width")."""
    h, width, thickness, web, off = 19.9, (5.7, 10.1), (1.09, 1.59), 1.83, -0.6
    face = (bd.Pos(0, h / 2 - thickness[0] / 2) * bd.Rectangle(width[0], thickness[0])
            + bd.Pos(0, -h / 2 + thickness[1] / 2) * bd.Rectangle(width[1], thickness[1])
            + bd.Pos(off, 0) * bd.Rectangle(web, h - 0.5 * sum(thickness))).face()
    roots = [v for v in face.vertices() if abs(v.X - off) < web and abs(abs(v.Y) - (h / 2 - max(thickness))) < 2.1]
    return face.fillet_2d(0.55, roots)


def t_all_corners_filleted_xz():
    """A T drawn on Plane.XZ with every corner near the stem filleted (r = 0.6): its crotches and the stem's end."""
    with bd.BuildSketch(bd.Plane.XZ) as sketch:
        bd.Rectangle(40, 2)
        with bd.Locations((0, -8)):
            bd.Rectangle(2, 16)
        bd.fillet(sketch.vertices().filter_by_position(bd.Axis.X, -1.5, 1.5), 0.6)
    return sketch.sketch.face()


def notched_strip():
    """A 30 x 2 strip with a 2 x 0.5 notch cut into its top side: two steps in its thickness facing each other."""
    return bd.Rectangle(30, 2) - bd.Pos(0, 0.75) * bd.Rectangle(2, 0.5)


def lap_joint(thicknesses=(1.0, 1.5), overlap: float = 1.0):
    """Two plates 20 long, ``thicknesses`` thick, one on the other overlapping by ``overlap``, unioned (a welded lap joint;
    a joggle where the overlap is short): a step on each side, facing each other over the overlap."""
    t1, t2 = thicknesses
    return (bd.Pos(-10 + overlap / 2, t1 / 2) * bd.Rectangle(20, t1) + bd.Pos(10 - overlap / 2, t1 + t2 / 2) * bd.Rectangle(20, t2)).face()


def welded_lap_joint(overlap: float = 6.0, leg: float = 0.8, thicknesses=(1.0, 1.0)):
    """A lap joint (two plates 20 long overlapping by ``overlap``) with a fillet weld of legs ``leg`` drawn as a triangle
    in each re-entrant corner, the whole drawn as one polygon: each step's corner chamfered by the weld's face."""
    (t1, t2), a, b, run = thicknesses, -overlap / 2, overlap / 2, 20.0 - overlap
    return bd.Polygon((a - run, 0), (b, 0), (b, t1 - leg), (b + leg, t1), (b + run, t1), (b + run, t1 + t2), (a, t1 + t2),
                      (a, t1 + leg), (a - leg, t1), (a - run, t1), align=None).face()


def double_lap_joint(thickness: float = 1.0, middle: float = 1.5, overlap: float = 6.0):
    """A double lap joint: a plate ``middle`` thick ending between two plates ``thickness`` thick that overlap it by
    ``overlap`` and run on the other way, a slot between them, unioned."""
    return (bd.Pos(-10 + overlap / 2, 0) * bd.Rectangle(20, middle) + bd.Pos(10 - overlap / 2, (middle + thickness) / 2) * bd.Rectangle(20, thickness)
            + bd.Pos(10 - overlap / 2, -(middle + thickness) / 2) * bd.Rectangle(20, thickness)).face()


def stepped_strip():
    """A strip 2 thick for 10, then 1.5 thick for 10, its bottom side straight: one step in its thickness."""
    return (bd.Pos(-5, 0) * bd.Rectangle(10, 2) + bd.Pos(5, -0.25) * bd.Rectangle(10, 1.5)).face()


def thinned_both_sides():
    """A strip 2 thick for 10, then 1.2 thick for 10, centred: a step on each side at one place."""
    return (bd.Pos(-5, 0) * bd.Rectangle(10, 2) + bd.Pos(5, 0) * bd.Rectangle(10, 1.2)).face()


def groove_near_the_end():
    """A 30 x 1.91 strip with a 1.82 x 0.65 groove in its bottom whose far side is 2.09 from the strip's end: the stub
    beyond it is about as long as it is thick."""
    return (bd.Rectangle(30, 1.91) - bd.Pos(12, -0.64) * bd.Rectangle(1.82, 0.67)).face()


def grooved_ring():
    """A ring 1.5 thick (outer radius 10) with a 1.5 x 1 groove in its outer side: two steps facing each other."""
    return ((bd.Circle(10) - bd.Circle(8.5)) - bd.Pos(0, 10) * bd.Rectangle(1.5, 1.0)).face()


def lip_at_the_end(height: float = 0.5):
    """A 20 x 1.5 strip with a 1.5-long lip ``height`` high at its right end, flush with it: the end stands up, lower
    than it is long (an L whose short leg is shorter than the strip is thick)."""
    return (bd.Rectangle(20, 1.5) + bd.Pos(9.25, 0.74 + height / 2) * bd.Rectangle(1.5, height + 0.02)).face()


def chamfered_step():
    """A strip stepping from 2 to 1.5 thick with its step's face leaning 45° (a chamfered step)."""
    return bd.Polygon((-10, -0.75), (10, -0.75), (10, 0.75), (0.5, 0.75), (0, 1.25), (-10, 1.25), align=None).face()


def leaning_step():
    """A strip stepping from 2 to 1.5 thick with its step's face leaning 25° from square (its corners turn by 65°,
    a side along the side across: a step, no lone corner)."""
    lean = 0.5 * np.tan(np.radians(25.0))
    return bd.Polygon((-10, -0.75), (10, -0.75), (10, 0.75), (lean, 0.75), (0, 1.25), (-10, 1.25), align=None).face()


def ramp(degrees: float = 30.0):
    """A 30-long strip thinning from 2 to 1.2 on one side by a ramp ``degrees`` steep: two lone corners, no step."""
    run = 0.8 / np.tan(np.radians(degrees))
    return bd.Polygon((-15, -1), (15, -1), (15, 0.2), (run, 0.2), (0, 1), (-15, 1), align=None).face()


def taper_both_sides():
    """A strip thinning from 2 to 1.2 over 1.4, on both sides: two lone corners facing each other."""
    return bd.Polygon((-15, -1), (0, -1), (1.4, -0.6), (15, -0.6), (15, 0.6), (1.4, 0.6), (0, 1), (-15, 1), align=None).face()


def shallow_v_groove():
    """A 30 x 2 strip with a V groove 0.4 deep and 2 wide in its top: three lone corners."""
    return bd.Polygon((-15, -1), (15, -1), (15, 1), (1, 1), (0, 0.6), (-1, 1), (-15, 1), align=None).face()


def trapezoid_groove():
    """A 30 x 2 strip with a groove 0.6 deep, 2.4 wide at the top and 1.2 at the bottom, its walls at 45°."""
    return bd.Polygon((-15, -1), (15, -1), (15, 1), (1.2, 1), (0.6, 0.4), (-0.6, 0.4), (-1.2, 1), (-15, 1), align=None).face()


def plateau_strip():
    """A 20 x 1.5 strip 0.5 thicker over 4 of its length: a step up and a step down."""
    return (bd.Rectangle(20, 1.5) + bd.Pos(0, 1.0) * bd.Rectangle(4.0, 0.5)).face()


def rib_on_a_strip():
    """A 20 x 1.5 strip with a 1 x 0.5 rib on its top side: a stub lower than it is wide (no arm of the axis)."""
    return (bd.Rectangle(20, 1.5) + bd.Pos(0, 0.99) * bd.Rectangle(1.0, 0.52)).face()


def rib_beside_a_deep_groove(gap: float = 1.39, depth: float = 0.73):
    """A 30 x 1.84 strip with a 1.9 x 0.53 rib on its top side and, ``gap`` along, a 1.32-wide groove ``depth`` deep in
    the same side: the strip between them is shorter than twice the groove is deep (a groove's wall was taken for a
    bend's leg there), and the groove's wall is over half as long as the groove's floor is thick."""
    face = bd.Rectangle(30, 1.84) + bd.Pos(-9.0, 0.92 + 0.265 - 0.01) * bd.Rectangle(1.9, 0.55)
    return (face - bd.Pos(-8.05 + gap + 0.66, 0.92 - depth / 2 + 0.01) * bd.Rectangle(1.32, depth + 0.02)).face()


def groove_under_a_step(width: float = 1.1, depth: float = 0.36, offset: float = 0.0):
    """A 30 x 1.45 strip stepping up by 0.51 on its top side at x = 0, with a groove ``width`` wide and ``depth`` deep
    in its bottom side centred ``offset`` from the step: the step's cut from its corner lands on the groove's floor,
    inside the notch's block (the two blocks' cuts nested: refused)."""
    face = bd.Rectangle(30, 1.45) + bd.Pos(7.5, 0.725 + 0.255 - 0.01) * bd.Rectangle(15, 0.53)
    return (face - bd.Pos(offset, -0.725 + depth / 2 - 0.01) * bd.Rectangle(width, depth + 0.02)).face()


def trapezoid_rib():
    """A strip with a trapezoid rib (a seal's sealing bead drawn as a polygon): its corners turn 56° each."""
    return (bd.Rectangle(20, 1.5) + bd.Polygon((-1, 0.7), (1, 0.7), (0.6, 1.3), (-0.6, 1.3), align=None)).face()


def ribs_off_both_sides():
    """A strip with a 1 x 0.5 rib on each side, 2 apart along it."""
    return (bd.Rectangle(20, 1.5) + bd.Pos(-1, 1.0) * bd.Rectangle(1.0, 0.5) + bd.Pos(1, -1.0) * bd.Rectangle(1.0, 0.5)).face()


def t_stem_at_the_end():
    """A 2-wide stem whose side is 0.5 from the end of a 2-thick bar: the bar's end stands past it, lower than wide."""
    return (bd.Rectangle(20, 2) + bd.Pos(8.5 - 1, -6) * bd.Rectangle(2, 12)).face()


def i_beam_offset_web():
    """An I-beam (h 19.4) whose 1.97-thick web stands 2.4 off the middle: the top flange (8.9 x 1.42) stands only
    1.07 past the web on one side, a stub lower than the flange is thick."""
    h, web, off = 19.4, 1.97, -2.4
    return (bd.Pos(0, h / 2 - 0.71) * bd.Rectangle(8.9, 1.42) + bd.Pos(0, -h / 2 + 0.59) * bd.Rectangle(10.2, 1.18)
            + bd.Pos(off, 0) * bd.Rectangle(web, h - 1.3)).face()


def i_beam_stubby_head(root: float = 1.4):
    """An I-beam (h 8.2) with a stubby top flange, a rail's head (5.2 wide, 1.99 thick, standing 1.93 past the 1.34 web),
    and root fillets of ``root`` where the web meets the flanges: past a fillet of 1.0 or more, the head's stubs are no
    longer than they are thick, and their cuts were taken for fans along a side (refused: "a long side has a sharp
    corner")."""
    h, width, thickness, web = 8.2, (5.2, 10.7), (1.99, 1.43), 1.34
    face = (bd.Pos(0, h / 2 - thickness[0] / 2) * bd.Rectangle(width[0], thickness[0])
            + bd.Pos(0, -h / 2 + thickness[1] / 2) * bd.Rectangle(width[1], thickness[1])
            + bd.Rectangle(web, h - 0.5 * sum(thickness))).face()
    roots = [v for v in face.vertices() if abs(v.X) < web and abs(abs(v.Y) - (h / 2 - max(thickness))) < 2.1]
    return face.fillet_2d(root, roots)


def bead_on_strip(radius: float = 1.2):
    """A 30 x 1.5 strip with a round bead on its top side: a circle of ``radius`` centred on the side, unioned (a
    half-round rib with ``radius`` 0.75)."""
    return (bd.Rectangle(30, 1.5) + bd.Pos(0, 0.75) * bd.Circle(radius)).face()


def beads_facing_each_other(radius: float = 0.6, offset: float = 0.0):
    """A 30 x 1.5 strip with a round bead of ``radius`` on each side, the lower one ``offset`` along from the upper."""
    return (bd.Rectangle(30, 1.5) + bd.Pos(0, 0.75) * bd.Circle(radius) + bd.Pos(offset, -0.75) * bd.Circle(radius)).face()


def slanted_groove(angle: float = 30.0):
    """A 30 x 2 strip with a groove cut by a 0.8 x 1.4 rectangle turned ``angle`` degrees, centred on its top side: a
    slanted slot, one wall deep (0.8 at 30°) and one shallow, its floor tilted."""
    return (bd.Rectangle(30, 2) - bd.Pos(0, 1) * bd.Rot(0, 0, angle) * bd.Rectangle(0.8, 1.4)).face()


def hat_with_a_fin():
    """A hat channel with slanted walls (a polyline offset by 0.6 with sharp bends) and a 1 x 5 fin standing on the
    middle of its top: a T whose bar bends down at both ends."""
    wire = bd.Wire.make_polygon([bd.Vector(*p) for p in ((-15, 0), (-6, 0), (-4, 5), (4, 5), (6, 0), (15, 0))], close=False)
    return (bd.Face(wire.offset_2d(0.6, kind=bd.Kind.INTERSECTION)) + bd.Pos(0, 7.5) * bd.Rectangle(1, 5)).face()


def beads_close_together(radii=(1.07, 1.39), apart: float = 3.0, thickness: float = 2.44):
    """A 30 x ``thickness`` strip with two round beads of ``radii`` on its top side, their centres ``apart``: their feet
    0.54 apart (random_branches seed 65)."""
    return (bd.Rectangle(30, thickness) + bd.Pos(-apart / 2, thickness / 2) * bd.Circle(radii[0])
            + bd.Pos(apart / 2, thickness / 2) * bd.Circle(radii[1])).face()


def beads_in_a_row(radius: float = 0.6, apart: float = 1.5, thickness: float = 1.5):
    """A 30 x ``thickness`` strip with three round beads of ``radius`` on its top side, ``apart`` from centre to centre
    (a seal's sealing lips drawn as circles): their feet 0.3 apart, one junction under all three."""
    face = bd.Rectangle(30, thickness)
    for x in (-apart, 0.0, apart):
        face = face + bd.Pos(x, thickness / 2) * bd.Circle(radius)
    return face.face()


def bead_near_the_end(radius: float = 1.0, gap: float = 0.5, end: str = "square", side: float = 1.0):
    """A 30 x 1.5 strip with a round bead of ``radius`` centred on its top side (``side`` -1: its bottom side), its foot
    ``gap`` from the strip's right end (the end ``square``, or ``round``: a slot's half circle, its foot then ``gap`` from
    where the cap starts; or ``offset``: the same on a shorter slot drawn with offset_2d)."""
    bead = bd.Pos(15 - gap - radius, 0.75 * side) * bd.Circle(radius)
    if end == "round":
        return (bd.SlotOverall(31.5, 1.5) + bead).face()
    if end == "offset":  # a 20-long line offset by 0.75 with round ends (build123d's offset_2d), from x = -5 to 15
        slot = bd.Face(bd.Wire(bd.Edge.make_line((-5, 0), (15, 0))).offset_2d(0.75, kind=bd.Kind.ARC))
        return (slot + bead).face()
    return (bd.Rectangle(30, 1.5) + bead).face()


def arc_bead():
    """A 30 x 1.5 strip whose top side is drawn as a line, a three-point arc 2 wide rising 0.85, and a line."""
    with bd.BuildSketch() as sketch:
        with bd.BuildLine():
            bd.Polyline((15, 0.75), (15, -0.75), (-15, -0.75), (-15, 0.75), (-1, 0.75))
            bd.ThreePointArc((-1, 0.75), (0, 1.6), (1, 0.75))
            bd.Line((1, 0.75), (15, 0.75))
        bd.make_face()
    return sketch.sketch.face()


def bead_on_a_tube():
    """A tube (radius 12, wall 1.5) with a round bead (radius 0.75) on its outside."""
    return (bd.Circle(12) - bd.Circle(10.5) + bd.Pos(0, 12) * bd.Circle(0.75)).face()


def filleted_bead():
    """A round bead (radius 1) on a 30 x 1.5 strip, the corners at its foot filleted (r = 0.3)."""
    face = (bd.Rectangle(30, 1.5) + bd.Pos(0, 0.75) * bd.Circle(1.0)).face()
    return face.fillet_2d(0.3, [v for v in face.vertices() if abs(v.Y - 0.75) < 1e-6 and abs(v.X) < 2])


def snap_fit(taper: float = 0.0, rounded: float = 0.0):
    """A cantilever snap-fit: a 20-long beam 1.5 thick at its end (``taper`` thicker at its root, both sides sloping
    alike) whose head stands 1 below it, with a 1.5-long retention face and a ramp up to its tip at (23, 1.5), drawn as a
    polygon (the beam's top and the head's meet at (20, 1.5): an edge split there); its two corners past the retention
    face rounded by ``rounded``."""
    half = taper / 2
    with bd.BuildSketch() as sketch:
        bd.Polygon((0, -half), (20, 0), (20, -1), (21.5, -1), (23, 1.5), (20, 1.5), (0, 1.5 + half), align=None)
        if rounded:
            bd.fillet(sketch.vertices().filter_by(lambda v: (abs(v.X - 21.5) < 1e-9 and abs(v.Y + 1) < 1e-9)
                                                  or (abs(v.X - 23) < 1e-9 and abs(v.Y - 1.5) < 1e-9)), rounded)
    return sketch.sketch.face()


def arrow_clip(tip: float = 0.0, rounded: float = 0.0):
    """A 20 x 1.5 bar ending in an arrow head 4 wide and 3 long (a push-in clip), its tip cut ``tip`` wide (0: pointed)
    and its tip's corners rounded by ``rounded``."""
    head = [(10, -2), (13, 0), (10, 2)] if not tip else [(10, -2), (13, -tip / 2), (13, tip / 2), (10, 2)]
    with bd.BuildSketch() as sketch:
        bd.Rectangle(20, 1.5)
        bd.Polygon(*head, align=None)
        if rounded:
            bd.fillet(sketch.vertices().filter_by(lambda v: v.X > 12.9), rounded)
    return sketch.sketch.face()


def t_slot_rail(height: float = 6.0, opening: float = 2.0, lip: float = 1.5, cavity=(6.0, 2.0)):
    """A 30 long rail with a T-slot in its top: a neck ``opening`` wide through lips ``lip`` thick over a cavity
    (width, height): two lips overhanging the cavity, each leaving a body that forks round the cavity's wall."""
    top = height / 2
    return (bd.Rectangle(30, height) - bd.Pos(0, top - lip / 2) * bd.Rectangle(opening, lip)
            - bd.Pos(0, top - lip - cavity[1] / 2) * bd.Rectangle(*cavity)).face()

def hat_on_a_panel(radius: float = 1.0):
    """A hat stiffener (sheet 1, bends of centreline radius ``radius``, 8 high) whose flanges sink 0.1 into a 60 x 1.5
    panel: bent_strip's face fused with a Rectangle, one face with a hole under the hat."""
    points = np.array([[-14, 0.4], [-8, 0.4], [-5, 8], [5, 8], [8, 0.4], [14, 0.4]])
    return (bd.Pos(0, -0.75) * bd.Rectangle(60, 1.5) + bent_strip(points, [radius] * 4, 1.0)).face()


def bulb_flat(radius: float = 2.5, fillet: float = 0.0, thickness: float = 2.0, height: float = 20.0):
    """A bulb flat (a ship's stiffener): a bar ``thickness`` wide whose end is a disc of ``radius`` flush with one side,
    bulging out on the other; its crotch filleted by ``fillet`` (0: sharp)."""
    face = (bd.Pos(0, (height - radius) / 2) * bd.Rectangle(thickness, height - radius)
            + bd.Pos(radius - thickness / 2, height - radius) * bd.Circle(radius)).face()
    if fillet:
        face = face.fillet_2d(fillet, [v for v in face.vertices() if abs(v.X - thickness / 2) < 1e-6 and v.Y > 1])
    return face


def v_ring_seal(angle: float = 40.0):
    """A V-ring seal's section: a 5 x 6 body (too wide for a strip: a wide patch) and a lip 1.2 thick and 9 long leaving its
    top near the corner, leaning ``angle`` degrees outward, drawn as a rotated rectangle unioned with the body (its foot
    sunk into the body, a short flat left between the lip and the corner)."""
    body = bd.Rectangle(5, 6, align=(bd.Align.MIN, bd.Align.MIN))
    lip = bd.Pos(3.5, 5.5) * bd.Rot(0, 0, -angle) * bd.Rectangle(1.2, 9, align=(bd.Align.CENTER, bd.Align.MIN))
    return (body + lip).face()


BRANCHES = {"t_joint": t_joint, "y_joint": y_joint, "i_beam": i_beam, "t_joint_welded": t_joint_welded,
            "y_joint_filleted": y_joint_filleted, "stiffened_panel": stiffened_panel, "t_joint_xz": t_joint_xz,
            "cross": cross, "cross_welded": lambda: cross_welded(), "disc_with_arms": disc_with_arms, "i_beam_rolled": i_beam_rolled,
            "hub_with_arms": hub_with_arms,
            "y_thick_arm": y_thick_arm, "bracket_with_stiffener": bracket_with_stiffener, "stepped_t": stepped_t,
            "staggered_stems": staggered_stems, "y_arc_lips": y_arc_lips, "window_frame": window_frame, "ladder": ladder,
            "spoked_wheel": spoked_wheel, "ring_with_bar": ring_with_bar, "star_of_five": star_of_five, "k_joint": k_joint,
            "oblique_t": oblique_t, "t_thick_stem": t_thick_stem, "y_unequal_widths": y_unequal_widths,
            "k_wide_arms": k_wide_arms, "arrow_head": arrow_head, "cell_grid": cell_grid, "filleted_cells": filleted_cells,
            "y_stepped_foot": y_stepped_foot, "y_thick_foot": y_thick_foot, "y_thick_foot_filleted": y_thick_foot_filleted, "t_chamfered": t_chamfered,
            "y_chamfered": y_chamfered, "y_one_thick_lip": y_one_thick_lip, "ply_split": ply_split, "t_all_corners_filleted_xz": t_all_corners_filleted_xz,
            "y_thin_arm_off_a_wide_corner": y_thin_arm_off_a_wide_corner, "y_wide_arms_far_apart": y_wide_arms_far_apart,
            "cross_of_rectangles": cross_of_rectangles, "snap_fit": snap_fit, "snap_fit_tapered": lambda: snap_fit(1.0),
            "snap_fit_rounded": lambda: snap_fit(rounded=0.3),
            "arrow_clip": arrow_clip, "arrow_clip_flat": lambda: arrow_clip(0.8), "arrow_clip_rounded": lambda: arrow_clip(0.8, 0.2),
            "cross_with_a_nub": cross_with_a_nub, "t_stem_near_the_end": t_stem_near_the_end,
            "comb_stem_near_the_end": comb_stem_near_the_end, "i_beam_short_flange_filleted": i_beam_short_flange_filleted,
            "rib_on_a_strip": rib_on_a_strip, "rib_beside_a_deep_groove": rib_beside_a_deep_groove, "groove_under_a_step": groove_under_a_step,
            "trapezoid_rib": trapezoid_rib, "ribs_off_both_sides": ribs_off_both_sides,
            "t_stem_at_the_end": t_stem_at_the_end, "i_beam_offset_web": i_beam_offset_web, "notched_strip": notched_strip,
            "stepped_strip": stepped_strip, "thinned_both_sides": thinned_both_sides, "plateau_strip": plateau_strip,
            "lap_joint": lap_joint, "welded_lap_joint": welded_lap_joint, "double_lap_joint": double_lap_joint,
            "groove_near_the_end": groove_near_the_end, "grooved_ring": grooved_ring, "lip_at_the_end": lip_at_the_end,
            "taller_lip_at_the_end": lambda: lip_at_the_end(1.0), "leaning_step": leaning_step,
            "bead_on_strip": bead_on_strip, "half_round_rib": lambda: bead_on_strip(0.75), "arc_bead": arc_bead,
            "bead_on_a_tube": bead_on_a_tube, "beads_facing_each_other": beads_facing_each_other,
            "bead_near_the_end": bead_near_the_end, "stems_crossing_below_a_bar": stems_crossing_below_a_bar,
            "i_beam_stubby_head": i_beam_stubby_head, "beads_close_together": beads_close_together, "hat_with_a_fin": hat_with_a_fin,
            "slanted_groove": slanted_groove, "t_slot_rail": t_slot_rail,
            "beads_in_a_row": beads_in_a_row, "fin_standing_at_60": fin_standing_on_a_bar,
            "fin_standing_at_105": lambda: fin_standing_on_a_bar(105.0), "v_ring_seal": v_ring_seal,
            "v_ring_seal_at_30": lambda: v_ring_seal(30.0), "hat_on_a_panel": hat_on_a_panel,
            "bulb_flat": bulb_flat, "bulb_flat_filleted": lambda: bulb_flat(2.0, 0.8)}
def v_grooved_strip():
    """A 30 x 2 strip with a 90° V groove 0.7 deep in its top side: three lone corners, its root's 90°."""
    return bd.Rectangle(30, 2) - bd.Pos(0, 1) * bd.Rectangle(1, 1, rotation=45)


def round_grooved_strip():
    """A 30 x 2 strip with a round groove (a circle of radius 0.6 centred on its top side, cut out): its lips are
    90° corners with a side along the side across, taken as lone corners where no step's block takes them."""
    return (bd.Rectangle(30, 2) - bd.Pos(0, 1) * bd.Circle(0.6)).face()


def sharp_v_grooved_strip():
    """A 30 x 2 strip with a 60° V groove 0.8 deep in its top side: its root turns by 120°, no bend's, step's nor
    lone corner's."""
    half = 0.8 * np.tan(np.radians(30.0))
    return bd.Polygon((-15, -1), (15, -1), (15, 1), (half, 1), (0, 0.2), (-half, 1), (-15, 1), align=None).face()


SHARP = {"sharp_v_grooved_strip": sharp_v_grooved_strip, "polyline_sine": polyline_sine}
MESHES = {"l_bracket_filleted": l_bracket_filleted, "disc_with_arms_filleted": disc_with_arms_filleted,
          "z_purlin": z_purlin, "round_cap": round_cap, "slot": slot, "quarter_caps": quarter_caps,
          "mitred": mitred, "small_fillets": small_fillets, "split_end": split_end, "filleted_bead": filleted_bead,
          "chamfered_step": chamfered_step, "ramp": ramp, "steep_ramp": lambda: ramp(55.0), "taper_both_sides": taper_both_sides,
          "shallow_v_groove": shallow_v_groove, "trapezoid_groove": trapezoid_groove, "v_grooved_strip": v_grooved_strip,
          "round_grooved_strip": round_grooved_strip}


def bent_polygon(turn: float, thickness: float = 2.0, legs: float = 20.0):
    """A strip of one sharp bend turning by ``turn`` degrees, drawn as a polygon with straight ends: the
    polyline (0, 0), (legs, 0), and on at ``turn``, offset by half the thickness to each side, the corners
    where the offset lines meet."""
    a = np.radians(turn)
    d2 = np.array([np.cos(a), np.sin(a)])
    n1, n2 = np.array([0.0, 1.0]), np.array([-np.sin(a), np.cos(a)])
    corner = np.array([legs, 0.0])
    h = thickness / 2
    mitre = (n1 + n2) / (1 + n1 @ n2)  # from the polyline's corner to where the offset lines meet, per unit offset
    end = corner + legs * d2
    left = [h * n1, corner + h * mitre, end + h * n2]
    right = [end - h * n2, corner - h * mitre, -h * n1]
    return bd.Face(bd.Wire.make_polygon([tuple(p) for p in left + right]))


def z_arc():
    """The Z profile with build123d's default offset: outer corners round (Kind.ARC), inner ones sharp."""
    wire = bd.Wire(bd.Polyline((0, 0), (20, 0), (20, 18), (40, 18)).edges())
    return bd.Face(wire.offset_2d(0.75, kind=bd.Kind.ARC, side=bd.Side.BOTH, closed=False))


def stepped_bracket():
    """An L bracket whose legs differ in thickness (2 and 4), sharp corners."""
    return bd.Face(bd.Wire.make_polygon([(0, 0), (30, 0), (30, 20), (26, 20), (26, 2), (0, 2)]))


def u_channel():
    """A U channel with sharp corners: sheet 1, base 30, flanges 10."""
    return bd.Face(bd.Wire.make_polygon([(0, 0), (30, 0), (30, 10), (29, 10), (29, 1), (1, 1), (1, 10), (0, 10)]))





def coated_l_bracket(thickness: float = 2.0, coating: float = 0.5, middle=((0.0, 0.0), (30.0, 0.0), (30.0, 20.0))):
    """An L bracket with sharp bends and a coating on its outer side (the right of the ``middle`` polyline):
    two faces sharing the interface."""
    from quadlayer_cad.cad.profiles import bent_polygon

    middle = np.asarray(middle, float)
    normals = np.array([[-(b - a)[1], (b - a)[0]] / np.linalg.norm(b - a) for a, b in zip(middle[:-1], middle[1:])])
    at_vertices = np.concatenate([normals[:1], [(n1 + n2) / (1 + n1 @ n2) for n1, n2 in zip(normals[:-1], normals[1:])], normals[-1:]])
    coat_middle = middle - (thickness / 2 + coating / 2) * at_vertices  # the sheet's middle line offset to the right, mitred
    return [bent_polygon(middle, thickness), bent_polygon(coat_middle, coating)]


def din_rail():
    """A top-hat rail (EN 60715, 35 x 7.5) of sheet 1 with inner bend radius 0.25: fillets shorter than the
    element length 0.5 users ask for."""
    points = np.array([(0, 0), (5, 0), (5, 7.5), (30, 7.5), (30, 0), (35, 0)], float)
    return bent_strip(points, 0.25 + 0.5, 1.0)


def reverse_bend(radius: float = 1.0):
    """An L bracket whose inner corner is filleted and whose outer corner is sharp."""
    with bd.BuildSketch() as sketch:
        bd.insert(l_bracket())
        bd.fillet(sketch.vertices().filter_by(lambda v: abs(v.X - 28) < 1e-9 and abs(v.Y - 2) < 1e-9), radius)
    return sketch.sketch


def snap_hook(filleted: tuple = ((20, -1.5),), radius: float = 0.3):
    """A snap-fit hook: a 20 x 1.2 beam whose end bends down into a barb tapering to its tip at (20, -1.5), its
    front meeting the top at 53° at (22, 1.2); the vertices in ``filleted`` rounded (the tip: a round cap)."""
    with bd.BuildSketch() as sketch:
        bd.Polygon((0, 0), (20, 0), (20, -1.5), (22, 1.2), (20, 1.2), (0, 1.2), align=None)
        bd.fillet(sketch.vertices().filter_by(lambda v: any(abs(v.X - x) < 1e-9 and abs(v.Y - y) < 1e-9 for x, y in filleted)), radius)
    return sketch.sketch.face()


BENDS = {"l_bracket": l_bracket, "z_sharp": z_sharp, "lip_profile": lip_profile, "hat_sharp": hat_sharp, "z_arc": z_arc,
         "stepped_bracket": stepped_bracket, "u_channel": u_channel, "din_rail": din_rail, "reverse_bend": reverse_bend,
         "snap_hook": snap_hook, "snap_hook_both_tips_round": lambda: snap_hook(((20, -1.5), (22, 1.2)))}


def cross_welded():
    """The cross with its four inner corners filleted (r = 0.5)."""
    face = cross().face()
    return face.fillet_2d(0.5, [v for v in face.vertices() if abs(v.X) < 1 and abs(v.Y) < 1])
