"""Pictures of each stage of the pipeline, made by the code itself (for docs/)."""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np

from ..core.chordal import chordal_axis
from ..core.curve import Curve
from ..core.strip import mesh_strip
from .plot import draw_quads, new_figure, save_figure

__all__ = ["plot_stages", "STAGES"]

STAGES = ("boundary_bubbles", "triangulation", "chordal_axis", "axis_bubbles", "quads")


def _outline(ax, gamma1: Curve, gamma2: Curve) -> None:
    for curve in (gamma1, gamma2):
        p = curve.point(np.linspace(0.0, 1.0, 2000))
        ax.plot(p[:, 0], p[:, 1], "-", color="0.55", lw=0.8)
    ends = np.array([0.0, 1.0])
    for k in range(2):
        a, b = gamma1.point(ends)[k], gamma2.point(ends)[k]
        ax.plot([a[0], b[0]], [a[1], b[1]], "-", color="0.55", lw=0.8)


def _circles(ax, centres: np.ndarray, diameters: np.ndarray, colour: str) -> None:
    from matplotlib.collections import EllipseCollection

    ax.add_collection(
        EllipseCollection(diameters, diameters, np.zeros(len(diameters)), units="xy", offsets=centres,
                          offset_transform=ax.transData, facecolors="none", edgecolors=colour, linewidths=0.6)
    )


def plot_stages(gamma1: Curve, gamma2: Curve, size, folder: str | os.PathLike, prefix: str = "stage") -> list[Path]:
    """Write one PNG per stage (see STAGES) of meshing the strip Γ1, Γ2; returns the paths."""
    folder = Path(folder)
    chordal = chordal_axis(gamma1, gamma2)
    mesh = mesh_strip(gamma1, gamma2, size)
    extent = np.concatenate([gamma1.polyline(), gamma2.polyline()])
    paths = []

    def figure(stage: str, title: str):
        fig, ax = new_figure(extent, title)
        _outline(ax, gamma1, gamma2)
        return fig, ax, folder / f"{prefix}_{stage}.png"

    fig, ax, path = figure("boundary_bubbles", "1. bubbles packed on Γ1 and Γ2 (diameter = local width / 3)")
    for packing, colour in ((chordal.boundary1, "tab:blue"), (chordal.boundary2, "tab:green")):
        _circles(ax, packing.points, packing.diameters, colour)
        ax.plot(packing.points[:, 0], packing.points[:, 1], ".", ms=2, color=colour)
    save_figure(fig, path)
    paths.append(path)

    fig, ax, path = figure("triangulation", "2. constrained Delaunay triangulation of the boundary nodes")
    ax.triplot(chordal.vertices[:, 0], chordal.vertices[:, 1], chordal.triangles, lw=0.4, color="tab:blue")
    save_figure(fig, path)
    paths.append(path)

    fig, ax, path = figure("chordal_axis", "3. chords joining Γ1 to Γ2, their midpoints, and the smoothed chordal axis")
    for i, j in chordal.chords:
        a, b = chordal.vertices[i], chordal.vertices[j]
        ax.plot([a[0], b[0]], [a[1], b[1]], "-", color="0.8", lw=0.4)
    ax.plot(chordal.midpoints[:, 0], chordal.midpoints[:, 1], ".", ms=2, color="tab:orange")
    axis = chordal.curve.polyline()
    ax.plot(axis[:, 0], axis[:, 1], "r-", lw=1.0)
    save_figure(fig, path)
    paths.append(path)

    fig, ax, path = figure("axis_bubbles", "4. bubbles packed on the chordal axis with diameter d(x)")
    ax.plot(axis[:, 0], axis[:, 1], "r-", lw=0.8)
    gaps = np.linalg.norm(np.diff(mesh.stations, axis=0), axis=1)
    diameters = np.concatenate([[gaps[0]], 0.5 * (gaps[1:] + gaps[:-1]), [gaps[-1]]])
    _circles(ax, mesh.stations, diameters, "tab:orange")
    save_figure(fig, path)
    paths.append(path)

    q = mesh.quality()
    fig, ax, path = figure("quads", f"5. quads from lines normal to the axis: {q['elements']} elements, "
                                    f"min scaled Jacobian {q['min_scaled_jacobian']:.3f}")
    from ..core.quality import scaled_jacobian

    draw_quads(ax, mesh.nodes, mesh.quads, scaled_jacobian(mesh.nodes, mesh.quads))
    save_figure(fig, path)
    paths.append(path)
    return paths
