"""Pictures of meshes and of the pipeline's stages (matplotlib, Agg backend, PNG)."""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np

from ..core.mesh import QuadMesh
from ..errors import MeshIOError
from .atomic import atomic_path

__all__ = ["plot_mesh", "pyplot", "new_figure", "save_figure", "draw_quads", "METRICS"]


def pyplot():
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:  # pragma: no cover - exercised only without the extra
        raise MeshIOError("pictures need matplotlib: pip install 'quadlayer_cad[plot]'") from None
    return plt


def new_figure(extent: np.ndarray, title: str = ""):
    """A figure and axes sized to the aspect of points ``extent`` (n, 2)."""
    plt = pyplot()
    span = np.ptp(extent, axis=0) + 1e-12
    ratio = float(np.clip(span[1] / span[0], 0.15, 2.0))
    fig, ax = plt.subplots(figsize=(10, max(2.5, 10 * ratio)), dpi=110)
    ax.set_aspect("equal")
    ax.set_title(title)
    ax.set_axis_off()
    return fig, ax


def save_figure(fig, path: str | os.PathLike) -> None:
    """Save ``fig`` to ``path`` as PNG atomically and close it."""
    plt = pyplot()
    try:
        with atomic_path(Path(path)) as temporary:
            fig.savefig(temporary, format="png", bbox_inches="tight")
    finally:
        plt.close(fig)


_METRICS = {  # colour limits, and whether a higher value is better
    "scaled_jacobian": (0.0, 1.0, True),
    "aspect_ratio": (1.0, 4.0, False),
    "skew": (0.0, 1.0, False),
    "min_angle": (0.0, 90.0, True),
    "max_angle": (90.0, 180.0, False),
}
METRICS = tuple(_METRICS)
"""What a mesh picture can be coloured by: :meth:`QuadMesh.element_quality`'s metrics."""


def draw_quads(ax, nodes: np.ndarray, quads: np.ndarray, values: np.ndarray | None = None, label: str = "scaled Jacobian",
               limits: tuple[float, float] = (0.0, 1.0), colour_bar: bool = True, cmap: str = "viridis"):
    """Quads (M, 4), or polygons (M, k) through more points, on ``ax``, filled by ``values`` (M,) within ``limits``."""
    from matplotlib.collections import PolyCollection

    polygons = nodes[quads]
    if values is None:
        collection = PolyCollection(polygons, facecolors="#dde8f5", edgecolors="#1f3b5c", linewidths=0.6)
        ax.add_collection(collection)
    else:
        collection = PolyCollection(polygons, array=values, cmap=cmap, edgecolors="k", linewidths=0.5)
        collection.set_clim(*limits)
        ax.add_collection(collection)
        if colour_bar:
            ax.figure.colorbar(collection, ax=ax, shrink=0.6, label=label)
    ax.autoscale_view()
    return collection


def _outlines(mesh: QuadMesh, outline) -> list[np.ndarray]:
    """The face's wires (closed polylines (n, 2) in the mesh's plane) to draw over the mesh, from a face (build123d,
    cadquery or TopoDS) or from polylines given as they are."""
    if outline is None:
        return []
    if isinstance(outline, (list, tuple)) and all(isinstance(p, np.ndarray) for p in outline):
        return list(outline)
    from ..cad.face import face_loops

    span = float(np.ptp(mesh.nodes, axis=0).max())
    return face_loops(outline, span / 2000.0)


def _element_outlines(mesh: QuadMesh) -> tuple[np.ndarray, np.ndarray]:
    """Points and polygons (M, 4) or, second order, (M, 8) through the midside nodes (curved sides drawn as two chords)."""
    if mesh.midside is None:
        return mesh.nodes, mesh.quads
    points, elements, _ = mesh.element_nodes()
    return points, elements[:, [0, 4, 1, 5, 2, 6, 3, 7]]


def _worst_places(mesh: QuadMesh, values: np.ndarray, better_high: bool, count: int) -> list[int]:
    """The worst ``count`` elements by ``values``, each at least a few element sizes from the ones chosen before."""
    order = np.argsort(values if better_high else -values)
    centres = mesh.nodes[mesh.quads].mean(axis=1)
    size = float(np.median(np.linalg.norm(mesh.nodes[mesh.quads[:, 2]] - mesh.nodes[mesh.quads[:, 0]], axis=1)))
    chosen: list[int] = []
    for m in order:
        if all(np.linalg.norm(centres[m] - centres[c]) > 6 * size for c in chosen):
            chosen.append(int(m))
        if len(chosen) == count:
            break
    return chosen


def plot_mesh(mesh: QuadMesh, path: str | os.PathLike, *, axis: bool = True, bubbles: bool = False, colour_by_quality: bool = True,
              colour_by: str = "scaled_jacobian", outline=None, insets: int | None = None) -> None:
    """Draw ``mesh`` to a PNG: quads coloured by ``colour_by`` (one of :data:`METRICS`; ``colour_by_quality=False``: plain),
    optionally the axis and the bubbles. ``outline``: the CAD face (or its wires as closed polylines in the mesh's
    plane), drawn over the mesh in magenta, so that a part left out or a corner cut off shows. ``insets``: that many
    close-ups of the worst elements below the picture (by default 3 for a mesh over 8 times as long as it is wide,
    such as a roof sheet, where the elements are too small to see whole)."""
    if colour_by not in _METRICS:
        raise MeshIOError(f"colour_by must be one of {', '.join(METRICS)}; got {colour_by!r}")
    low, high, better_high = _METRICS[colour_by]
    values = mesh.element_quality()[colour_by]
    label = colour_by.replace("_", " ")
    span = np.ptp(mesh.nodes, axis=0)
    if insets is None:
        insets = 3 if span.max() > 8 * max(span.min(), 1e-300) else 0
    q = mesh.quality()
    title = f"{q['elements']} quads, min scaled Jacobian {q['min_scaled_jacobian']:.3f}, max aspect {q['max_aspect_ratio']:.2f}"
    points, polygons = _element_outlines(mesh)
    loops = _outlines(mesh, outline)
    plt = pyplot()
    if insets:
        fig = plt.figure(figsize=(12, 7), dpi=110)
        grid = fig.add_gridspec(2, insets, height_ratios=[1, 1.4])
        ax = fig.add_subplot(grid[0, :])
        zooms = [fig.add_subplot(grid[1, k]) for k in range(insets)]
        ax.set_aspect("equal")
        ax.set_axis_off()
        ax.set_title(title)
    else:
        fig, ax = new_figure(mesh.nodes, title)
        zooms = []
    cmap = "viridis" if better_high else "viridis_r"
    draw_quads(ax, points, polygons, values if colour_by_quality else None, label, (low, high), cmap=cmap)
    for loop in loops:
        closed = np.vstack([loop, loop[:1]])
        ax.plot(closed[:, 0], closed[:, 1], "-", color="magenta", lw=0.9, label="CAD face" if loop is loops[0] else None)
    if axis and mesh.axis is not None:
        ax.plot(mesh.axis[:, 0], mesh.axis[:, 1], "r-", lw=0.8, label="chordal axis")
    if bubbles and mesh.stations is not None:
        ax.plot(mesh.stations[:, 0], mesh.stations[:, 1], "o", ms=3, mfc="none", mec="orange", label="axis bubbles")
    if bubbles and mesh.boundary_bubbles is not None:
        ax.plot(mesh.boundary_bubbles[:, 0], mesh.boundary_bubbles[:, 1], ".", ms=2, color="grey", label="boundary bubbles")
    if ax.get_legend_handles_labels()[0]:  # a face with no axis drawn (one that branches) has nothing to label
        ax.legend(loc="upper center", bbox_to_anchor=(0.5, 0.0), ncol=3, fontsize=8, frameon=False)
    places = _worst_places(mesh, values, better_high, len(zooms))
    for zoom in zooms[len(places):]:  # fewer places apart than close-ups (a small mesh): the rest left blank
        zoom.set_axis_off()
    for zoom, m in zip(zooms, places):
        centre = mesh.nodes[mesh.quads[m]].mean(axis=0)
        reach = 2.5 * float(np.ptp(mesh.nodes[mesh.quads[m]], axis=0).max())
        draw_quads(zoom, points, polygons, values if colour_by_quality else None, label, (low, high), colour_bar=False, cmap=cmap)
        for loop in loops:
            closed = np.vstack([loop, loop[:1]])
            zoom.plot(closed[:, 0], closed[:, 1], "-", color="magenta", lw=0.9)
        zoom.set_xlim(centre[0] - reach, centre[0] + reach)
        zoom.set_ylim(centre[1] - reach, centre[1] + reach)
        zoom.set_aspect("equal")
        zoom.set_xticks([])
        zoom.set_yticks([])
        zoom.set_title(f"{label} {values[m]:.3g} at ({centre[0]:.4g}, {centre[1]:.4g})", fontsize=8)
    save_figure(fig, path)
