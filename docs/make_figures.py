"""Regenerate the pictures of docs/ (``make docs``): every picture is made by the code itself.

    python docs/make_figures.py [OUTPUT_FOLDER]
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent


def demo_strip():
    """The strip of docs/pipeline.md: a short S-bend whose width swells from 1 to 1.6."""
    from quadlayer_cad import BSplineCurve

    t = np.linspace(0.0, 1.0, 200)
    centre = np.column_stack([12 * t, 2.2 * np.sin(2 * np.pi * t)])
    d = np.gradient(centre, axis=0)
    normal = np.column_stack([-d[:, 1], d[:, 0]]) / np.linalg.norm(d, axis=1)[:, None]
    half = 0.5 * (1.0 + 0.6 * np.sin(np.pi * t) ** 2)
    return BSplineCurve.interpolate(centre + half[:, None] * normal), BSplineCurve.interpolate(centre - half[:, None] * normal)


def main(folder: Path) -> list[Path]:
    import runpy

    import quadlayer_cad as ql
    from quadlayer_cad.io.stages import plot_stages

    folder.mkdir(parents=True, exist_ok=True)
    paths = plot_stages(*demo_strip(), size=1.0, folder=folder)
    models = HERE.parent / "models"
    for name in ("tire", "hat", "wavy", "hem"):
        model = runpy.run_path(str(models / f"{name}.py"), run_name="docs")
        path = folder / f"model_{name}.png"
        ql.mesh_face(model["face"], size=model["SIZE"]).plot(path)
        paths.append(path)
    tire = runpy.run_path(str(models / "tire.py"), run_name="docs")
    path = folder / "model_tire_layers4.png"
    ql.mesh_face(tire["face"], size=tire["SIZE"], layers=4).plot(path, axis=False)
    paths.append(path)
    path = folder / "model_hat_bias.png"
    hat = runpy.run_path(str(models / "hat.py"), run_name="docs")
    ql.mesh_face(hat["face"], size=1.5, layers=5, bias=1.6, toward=ql.Toward.BOTH).plot(path, axis=False)
    paths.append(path)
    widening = runpy.run_path(str(models / "widening.py"), run_name="docs")
    for name, options in (("two_layers", dict(width_threshold=2.0)), ("many_layers", dict(width_threshold=1.2, max_layers=6))):
        path = folder / f"model_widening_{name}.png"
        ql.mesh_face(widening["face"], size=1.0, **options).plot(path, axis=False)
        paths.append(path)
    paths.append(transitions_figure(folder / "transitions.png"))
    laminate = runpy.run_path(str(models / "laminate.py"), run_name="docs")
    path = folder / "model_laminate.png"
    ql.mesh_faces(laminate["faces"], size=2.0, layers=2, names=["INNER", "CORE", "OUTER"]).plot(path, axis=False)
    paths.append(path)
    paths += size_figures(folder, models)
    paths.append(bend_figure(folder / "bends.png", models))
    paths.append(ring_figure(folder / "rings.png", models))
    paths.append(axis_graph_figure(folder / "axis_graph.png"))
    paths.append(branching_figure(folder / "branching.png", models))
    paths.append(corners_figure(folder / "junction_corners.png"))
    paths.append(steps_figure(folder / "steps_and_nubs.png"))
    paths.append(sweep_figure(folder / "sweep_bracket.png", models))
    paths.append(surfaces_figure(folder / "fe_surfaces.png", models))
    paths.append(solid_figure(folder / "tire_3d.png", models))
    paths.append(inflation_figure(folder / "tire_inflation.png"))
    return paths


def inflation_figure(path: Path) -> Path:
    """The load case of docs/examples/tire_inflation.py: the tire section inflated, solved by scikit-fem."""
    import runpy

    runpy.run_path(str(HERE / "examples" / "tire_inflation.py"), run_name="docs")["main"](str(path))
    return path


def surfaces_figure(path: Path, models: Path) -> Path:
    """The tire section's element-based surfaces (INNER, OUTER, PI1, PI2), each side with its outward normal, over its
    second-order mesh (curved sides through their midside nodes)."""
    import runpy

    import quadlayer_cad as ql
    from quadlayer_cad.core.surfaces import outward_normals
    from quadlayer_cad.io.plot import draw_quads, new_figure, save_figure

    tire = runpy.run_path(str(models / "tire.py"), run_name="docs")
    mesh = ql.mesh_face(tire["face"], size=tire["SIZE"], layers=2, order=2)
    points, elements, _ = mesh.element_nodes()
    fig, ax = new_figure(mesh.nodes, "element-based surfaces of the tire section (8-node quads): SURF_INNER, SURF_OUTER, SURF_PI1, SURF_PI2")
    draw_quads(ax, points, elements[:, [0, 4, 1, 5, 2, 6, 3, 7]])
    colours = {"INNER": "tab:red", "OUTER": "tab:blue", "PI1": "tab:green", "PI2": "tab:orange"}
    span = float(np.ptp(mesh.nodes, axis=0).max())
    for name, colour in colours.items():
        e, s = mesh.surfaces[name]
        a, b = mesh.nodes[mesh.quads[e, s]], mesh.nodes[mesh.quads[e, (s + 1) % 4]]
        middle = points[len(mesh.nodes) + mesh.midside.of_element[e, s]]
        for p, q, m in zip(a, b, middle):
            ax.plot([p[0], m[0], q[0]], [p[1], m[1], q[1]], "-", color=colour, lw=2.5)
        normal = outward_normals(mesh.nodes, mesh.quads, e, s)
        ax.quiver(middle[:, 0], middle[:, 1], normal[:, 0], normal[:, 1], color=colour, scale=40, width=0.002)
        ax.plot([], [], "-", color=colour, lw=2.5, label=f"SURF_{name} ({len(e)} sides)")
    ax.legend(loc="center", fontsize=8, frameon=False)
    ax.set_xlim(mesh.nodes[:, 0].min() - 0.05 * span, mesh.nodes[:, 0].max() + 0.05 * span)
    save_figure(fig, path)
    return path


def solid_figure(path: Path, models: Path) -> Path:
    """The tire section revolved by 120 degrees in 24 steps about an axis 300 mm below it: the hexahedra's faces on the
    inner and outer surfaces and the section at the start, shaded by their normals."""
    import runpy

    from mpl_toolkits.mplot3d.art3d import Poly3DCollection

    import quadlayer_cad as ql
    from quadlayer_cad.core.solid_mesh import HEX_FACES
    from quadlayer_cad.io.plot import pyplot, save_figure

    tire = runpy.run_path(str(models / "tire.py"), run_name="docs")
    mesh = ql.mesh_face(tire["face"], size=tire["SIZE"], layers=2)
    solid = mesh.revolve(120.0, 24, axis=((0.0, -300.0), (1.0, -300.0)))
    plt = pyplot()
    fig = plt.figure(figsize=(9, 7), dpi=110)
    ax = fig.add_subplot(projection="3d")
    light = np.array([0.4, -0.5, 0.8]) / np.linalg.norm([0.4, -0.5, 0.8])
    for name, base in (("OUTER", np.array([0.35, 0.45, 0.6])), ("INNER", np.array([0.7, 0.55, 0.35])), ("START", np.array([0.5, 0.75, 0.5]))):
        elements, faces = solid.surfaces[name]
        quads = np.array([solid.hexes[m][list(HEX_FACES[f])] for m, f in zip(elements, faces)])
        corners = solid.nodes[quads]
        normal = np.cross(corners[:, 2] - corners[:, 0], corners[:, 3] - corners[:, 1])
        normal /= np.linalg.norm(normal, axis=1)[:, None]
        shade = 0.35 + 0.65 * np.abs(normal @ light)[:, None]
        ax.add_collection3d(Poly3DCollection(corners, facecolors=np.clip(base * shade, 0, 1), edgecolors="k", linewidths=0.15))
    low, high = solid.nodes.min(axis=0), solid.nodes.max(axis=0)
    ax.set_xlim(low[0], high[0])
    ax.set_ylim(low[1], high[1])
    ax.set_zlim(low[2], high[2])
    ax.set_box_aspect(tuple(high - low), zoom=1.3)
    ax.view_init(elev=20, azim=-50)
    ax.set_axis_off()
    ax.set_title(f"models/tire.py revolved 120° in 24 steps: {len(solid.hexes)} hexahedra, all positively oriented")
    save_figure(fig, path)
    return path


def sweep_figure(path: Path, models: Path) -> Path:
    """A small parametric study of the L bracket (inner bend radius x sheet thickness) on two workers: its sweep.png."""
    import shutil
    import tempfile

    import quadlayer_cad as ql

    with tempfile.TemporaryDirectory() as out:
        grid = {"inner_radius": [0.0, 1.0, 2.0, 3.0], "thickness": [1.5, 2.0, 2.5]}
        ql.sweep(models / "bracket.py", grid, out, workers=2, layers=2, progress=False)
        shutil.copy(Path(out) / "sweep.png", path)
    return path


def branching_figure(path: Path, models: Path) -> Path:
    """Faces that branch (docs/pipeline.md), coloured by piece: arms blue, junctions orange, a wide patch green."""
    import runpy

    import build123d as bd

    t_joint = runpy.run_path(str(models / "t_joint.py"), run_name="docs")["model"]
    y_seal = runpy.run_path(str(models / "y_seal.py"), run_name="docs")["face"]
    weatherstrip = runpy.run_path(str(models / "weatherstrip.py"), run_name="docs")["face"]
    arm = bd.Rectangle(9, 1.5, align=(bd.Align.MIN, bd.Align.CENTER))
    y_joint = arm + bd.Rot(0, 0, 120) * arm + bd.Rot(0, 0, 240) * arm
    cross = (bd.Rectangle(18, 1.5) + bd.Rectangle(1.5, 18)).face()
    cross = cross.fillet_2d(0.5, [v for v in cross.vertices() if abs(v.X) < 1 and abs(v.Y) < 1])
    hub = bd.Circle(4) + bd.Pos(7, 0) * bd.Rectangle(8, 1.2) + bd.Rot(0, 0, 120) * bd.Pos(7, 0) * bd.Rectangle(8, 1.2) \
        + bd.Rot(0, 0, 240) * bd.Pos(7, 0) * bd.Rectangle(8, 1.2)
    panels = [
        ("a T, 1 layer: the junction mapped", t_joint(bar_length=20, stem_height=8), dict(size=2.0)),
        ("a welded T (r = 1), 3 layers", t_joint(bar_length=20, stem_height=8, weld_radius=1.0), dict(size=0.7, layers=3)),
        ("a Y: three kites round one node", y_joint, dict(size=1.5)),
        ("models/y_seal.py", y_seal, dict(size=1.5)),
        ("a welded cross: four arms", cross, dict(size=1.5)),
        ("a hub: a wide patch", hub, dict(size=1.0)),
        ("models/weatherstrip.py: a ring with branches", weatherstrip, dict(size=1.2)),
    ]
    return _piece_panels(path, panels)


def transitions_figure(path: Path) -> Path:
    """A straight taper (width 1 to 6) at width_threshold=1.5: layers step from 1 to 4, each step a transition template
    placed by the max-min search; close-ups of the worst elements below (docs/pipeline.md)."""
    import build123d as bd

    import quadlayer_cad as ql

    taper = bd.Face(bd.Wire.make_polygon([(0.0, 0.0), (40.0, 0.0), (40.0, 6.0), (0.0, 1.0)], close=True))
    ql.mesh_face(taper, size=1.0, width_threshold=1.5, max_layers=5).plot(path, axis=False, insets=3)
    return path


def corners_figure(path: Path) -> Path:
    """Junctions that choose their corners, faces with several holes, and junctions whose first plan did not fit
    (docs/pipeline.md), coloured by piece."""
    import build123d as bd

    arm = bd.Rectangle(10, 1.5, align=(bd.Align.MIN, bd.Align.CENTER))
    star = arm
    for angle in range(72, 360, 72):
        star += bd.Rot(0, 0, angle) * arm
    k_arm = bd.Pos(8, 0) * bd.Rectangle(16, 1.5)
    frame = bd.Rectangle(30, 20) - bd.Pos(-7, 0) * bd.Rectangle(12, 16) - bd.Pos(7, 0) * bd.Rectangle(12, 16)
    def rectangles(widths, angles):  # arms 10 long from one point, as a user unions them
        arms = [bd.Rot(0, 0, a) * bd.Rectangle(10, w, align=(bd.Align.MIN, bd.Align.CENTER)) for a, w in zip(angles, widths)]
        total = arms[0]
        for other in arms[1:]:
            total = total + other
        return total.face()

    panels = [
        ("a stem at 45°: a triangle on the far corners", bd.Rectangle(24, 2) + bd.Rot(0, 0, 45) * bd.Pos(6, 0) * bd.Rectangle(12, 2),
         dict(size=1.0)),
        ("a K: four arms, no cross", bd.Rectangle(2, 20) + bd.Rot(0, 0, 45) * k_arm + bd.Rot(0, 0, -45) * k_arm, dict(size=1.5)),
        ("five arms round one node", star, dict(size=1.5)),
        ("a window frame: two holes", frame, dict(size=1.0)),
        ("a thin arm off two wide ones:\nthe next plan, the first inverted", rectangles((0.98, 2.68, 2.69), (0.0, 161.0, 269.0)), dict(size=0.98)),
        ("an uneven cross: corners by its angles\n(its mapped patch left 0.08)", rectangles((2.58, 1.14, 2.37, 2.66), (0.0, 93.0, 179.0, 293.0)),
         dict(size=1.14)),
    ]
    return _piece_panels(path, panels)


def steps_figure(path: Path) -> Path:
    """Stubs lower than they are wide (a round bead too), and steps in a strip's thickness (docs/pipeline.md), coloured by piece."""
    import build123d as bd

    strip = bd.Rectangle(12, 1.5)
    web, h = 1.97, 19.4
    i_beam = (bd.Pos(0, h / 2 - 0.71) * bd.Rectangle(8.9, 1.42) + bd.Pos(0, -h / 2 + 0.59) * bd.Rectangle(10.2, 1.18)
              + bd.Pos(-2.4, 0) * bd.Rectangle(web, h - 1.3))
    panels = [
        ("a rib lower than it is wide:\npart of its junction", strip + bd.Pos(0, 0.99) * bd.Rectangle(1.0, 0.52), dict(size=0.5, layers=3)),
        ("a flange 1.07 past its web,\n1.42 thick", i_beam, dict(size=1.0)),
        ("a step in the thickness:\na block, one layer more", bd.Pos(-3, 0.25) * bd.Rectangle(6, 2) + bd.Pos(3, 0) * bd.Rectangle(6, 1.5),
         dict(size=0.5, layers=3)),
        ("a notch: two steps, one block", strip - bd.Pos(0, 0.5) * bd.Rectangle(2, 0.52), dict(size=0.5, layers=3)),
        ("a lip at the end:\na block of one cut", bd.Rectangle(8, 1.5) + bd.Pos(3.25, 0.99) * bd.Rectangle(1.5, 0.52), dict(size=0.5, layers=3)),
        ("a round bead: a block and\na cap on the chord across it", strip + bd.Pos(0, 0.75) * bd.Circle(0.9), dict(size=0.3, layers=3)),
    ]
    return _piece_panels(path, panels)


def _piece_panels(path: Path, panels: list) -> Path:
    """One row of meshes, each (title, face, mesh_face options), coloured by piece: arms blue, junctions orange,
    wide patches green."""
    from matplotlib.collections import PolyCollection

    import quadlayer_cad as ql
    from quadlayer_cad.io.plot import pyplot, save_figure

    colours = {"ARM": "#cfe0f3", "JUNCTION": "#f6c48f", "PATCH": "#bfe3b4"}
    plt = pyplot()
    fig, axes = plt.subplots(1, len(panels), figsize=(3.6 * len(panels), 4.0), dpi=100)
    for ax, (title, face, options) in zip(axes, panels):
        mesh = ql.mesh_face(face, **options)
        for name, ids in mesh.element_sets.items():  # FACE_ARM_0, FACE_JUNCTION_1, FACE_PATCH_0
            kind = name.split("_")[1] if name.count("_") >= 2 else None
            if kind in colours:
                ax.add_collection(PolyCollection(mesh.nodes[mesh.quads[ids]], facecolors=colours[kind], edgecolors="#1f3b5c", linewidths=0.5))
        ax.autoscale_view()
        ax.set_aspect("equal")
        ax.set_axis_off()
        ax.set_title(f"{title}\nmin scaled Jacobian {mesh.quality()['min_scaled_jacobian']:.2f}", fontsize=9)
    save_figure(fig, path)
    return path


def axis_graph_figure(path: Path) -> Path:
    """The chordal axis of faces that branch, as a graph (docs/pipeline.md): the triangulation, the arms,
    the branch points (red) and the arms' tips (blue)."""
    import build123d as bd

    from quadlayer_cad.cad.face import face_loops
    from quadlayer_cad.core.axis_graph import loops_graph
    from quadlayer_cad.io.plot import pyplot, save_figure

    t_joint = bd.Rectangle(30, 2) + bd.Pos(0, -8) * bd.Rectangle(2, 16)
    y_joint = bd.Rectangle(14, 1.5, align=(bd.Align.MIN, bd.Align.CENTER))
    y_joint = y_joint + bd.Rot(0, 0, 120) * y_joint + bd.Rot(0, 0, 240) * y_joint
    beam = bd.Rectangle(10, 1) + bd.Pos(0, -13) * bd.Rectangle(10, 1) + bd.Pos(0, -6.5) * bd.Rectangle(1, 12)
    cross = bd.Rectangle(24, 1.5) + bd.Rectangle(1.5, 24)
    panels = [("a T", t_joint, 0.4), ("a Y", y_joint, 0.3), ("an I-beam", beam, 0.25), ("a cross", cross, 0.3),
              ("a ring", bd.Circle(11.5) - bd.Circle(10), 0.4)]
    plt = pyplot()
    fig, axes = plt.subplots(1, len(panels), figsize=(4 * len(panels), 4.2), dpi=100)
    for ax, (title, face, spacing) in zip(axes, panels):
        graph, vertices, triangles = loops_graph(face_loops(face, spacing))
        ax.triplot(vertices[:, 0], vertices[:, 1], triangles, color="0.8", lw=0.4)
        for arm in graph.arms:
            ax.plot(arm[:, 0], arm[:, 1], "-", color="tab:green", lw=1.5)
        ax.plot(graph.branch_points[:, 0], graph.branch_points[:, 1], "o", color="tab:red", ms=6)
        ax.plot(graph.tips[:, 0], graph.tips[:, 1], "o", color="tab:blue", ms=4)
        ax.set_title(f"{title}: {len(graph.branch_points)} branch point(s), {len(graph.arms)} arm(s)", fontsize=9)
        ax.set_aspect("equal")
        ax.set_axis_off()
    save_figure(fig, path)
    return path


def ring_figure(path: Path, models: Path) -> Path:
    """Rings (docs/pipeline.md): a tube, an eccentric one in layers and a seal's bulb, coloured by scaled Jacobian."""
    import runpy


    tube = runpy.run_path(str(models / "tube.py"), run_name="docs")
    bulb = runpy.run_path(str(models / "seal_bulb.py"), run_name="docs")
    panels = [
        ("tube (radii 10, 11.5), 1 layer", tube["face"], dict(size=1.5)),
        ("eccentric bore (walls 0.75 to 2.25), width_threshold=1", tube["eccentric"], dict(size=1.0, width_threshold=1.0, max_layers=3)),
        ("seal bulb, 2 layers", bulb["face"], dict(size=1.2, layers=2)),
    ]
    return _panels(path, panels, width=5.0)


def _panels(path: Path, panels: list, width: float) -> Path:
    """One row of meshes, each (title, face, mesh_face options), coloured by scaled Jacobian, to ``path``."""
    import quadlayer_cad as ql
    from quadlayer_cad.core.quality import scaled_jacobian
    from quadlayer_cad.io.plot import draw_quads, pyplot, save_figure

    plt = pyplot()
    fig, axes = plt.subplots(1, len(panels), figsize=(width * len(panels), 4.6), dpi=100)
    for ax, (title, face, options) in zip(axes, panels):
        mesh = ql.mesh_face(face, **options)
        sj = scaled_jacobian(mesh.nodes, mesh.quads)
        ax.set_aspect("equal")
        ax.set_axis_off()
        ax.set_title(f"{title}\nmin scaled Jacobian {sj.min():.2f}", fontsize=9)
        draw_quads(ax, mesh.nodes, mesh.quads, sj)
    save_figure(fig, path)
    return path


def bend_figure(path: Path, models: Path) -> Path:
    """Sharp bends and round caps (docs/pipeline.md): the corner templates, coloured by scaled Jacobian."""
    import runpy

    import build123d as bd

    from quadlayer_cad.cad.profiles import bent_polygon

    bracket = runpy.run_path(str(models / "bracket.py"), run_name="docs")
    slight = np.array([[0, 0], [8, 0], [8 + 8 * np.cos(0.7), 8 * np.sin(0.7)]])  # turning by 40°
    cap = bd.Face(bd.Wire([bd.Line((0, 0), (8, 0))]).offset_2d(1.0, side=bd.Side.BOTH))
    panels = [
        ("drawn sharp, 90°, 4 layers: a 4 x 4 block", bracket["l_bracket"](flanges=(8, 8), drawn_sharp=True), dict(layers=4)),
        ("drawn sharp, 40°: one mitre cut", bent_polygon(slight, 2.0), dict(layers=2)),
        ("press brake (inner radius 0), 1 layer", bracket["l_bracket"](flanges=(8, 8)), {}),
        ("press brake, 4 layers: three patches", bracket["l_bracket"](flanges=(8, 8)), dict(layers=4)),
        ("round cap, 4 layers: two quarter blocks", cap, dict(layers=4)),
    ]
    return _panels(path, [(title, face, {"size": 2.0, **options}) for title, face, options in panels], width=4.0)


def size_figures(folder: Path, models: Path) -> list[Path]:
    """One picture per kind of element length distribution (docs/sizing.md)."""
    import runpy

    import quadlayer_cad as ql
    from quadlayer_cad.io.sizes import plot_element_lengths

    def face(name):
        return runpy.run_path(str(models / f"{name}.py"), run_name="docs")["face"]

    rng = np.random.default_rng(2)
    scattered = rng.uniform([-5, -8], [65, 8], (400, 2))
    kinds = [
        ("uniform", "tire", ql.Uniform(6.0), "Uniform(6)"),
        ("aspect", "tire", ql.UniformAspect(1.0), "UniformAspect(1.0)"),
        ("curvature", "letter_m", ql.CurvatureBased(0.25, 1.5), "CurvatureBased(0.25, 1.5, 15°)"),
        ("field", "wavy", ql.FromField(scattered, np.exp(-((scattered[:, 0] - 30) / 8) ** 2), min_length=0.6, max_length=2.5),
         "FromField: a hot spot at x = 30"),
        ("points", "hat", ql.FromPoints({(0.0, 0.0): 0.75, (90.0, 0.0): 3.0}), "FromPoints({(0, 0): 0.75, (90, 0): 3})"),
        ("callable", "hat", lambda p: 0.75 + 2.25 * np.clip(p[:, 1] / 25.0, 0, 1), "callable: 0.75 at the flanges, 3 on top"),
    ]
    return [plot_element_lengths(ql.mesh_face(face(model), size=size), folder / f"size_{name}.png", title)
            for name, model, size, title in kinds]


if __name__ == "__main__":
    out = Path(sys.argv[1]) if len(sys.argv) > 1 else HERE / "img"
    for p in main(out):
        print(p)
