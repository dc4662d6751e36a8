"""Pictures of meshes and of the pipeline's stages (matplotlib, Agg backend, PNG)."""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np

from ..core.mesh import QuadMesh
from ..core.quality import scaled_jacobian
from ..errors import MeshIOError
from .atomic import atomic_path

__all__ = ["plot_mesh", "pyplot", "new_figure", "save_figure", "draw_quads"]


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


def draw_quads(ax, nodes: np.ndarray, quads: np.ndarray, values: np.ndarray | None = None, label: str = "scaled Jacobian"):
    """Quads (M, 4) on ``ax``, filled by ``values`` (M,) on a 0..1 colour scale when given."""
    from matplotlib.collections import PolyCollection

    polygons = nodes[quads]
    if values is None:
        collection = PolyCollection(polygons, facecolors="#dde8f5", edgecolors="#1f3b5c", linewidths=0.6)
        ax.add_collection(collection)
    else:
        collection = PolyCollection(polygons, array=values, cmap="viridis", edgecolors="k", linewidths=0.5)
        collection.set_clim(0.0, 1.0)
        ax.add_collection(collection)
        ax.figure.colorbar(collection, ax=ax, shrink=0.6, label=label)
    ax.autoscale_view()
    return collection


def plot_mesh(mesh: QuadMesh, path: str | os.PathLike, *, axis: bool = True, bubbles: bool = False, colour_by_quality: bool = True) -> None:
    """Draw ``mesh`` to a PNG: quads coloured by scaled Jacobian, optionally the axis and the bubbles."""
    q = mesh.quality()
    fig, ax = new_figure(
        mesh.nodes,
        f"{q['elements']} quads, min scaled Jacobian {q['min_scaled_jacobian']:.3f}, max aspect {q['max_aspect_ratio']:.2f}",
    )
    values = scaled_jacobian(mesh.nodes, mesh.quads) if colour_by_quality else None
    draw_quads(ax, mesh.nodes, mesh.quads, values)
    if axis and mesh.axis is not None:
        ax.plot(mesh.axis[:, 0], mesh.axis[:, 1], "r-", lw=0.8, label="chordal axis")
    if bubbles and mesh.stations is not None:
        ax.plot(mesh.stations[:, 0], mesh.stations[:, 1], "o", ms=3, mfc="none", mec="orange", label="axis bubbles")
    if bubbles and mesh.boundary_bubbles is not None:
        ax.plot(mesh.boundary_bubbles[:, 0], mesh.boundary_bubbles[:, 1], ".", ms=2, color="grey", label="boundary bubbles")
    if ax.get_legend_handles_labels()[0]:  # a face with no axis drawn (one that branches) has nothing to label
        ax.legend(loc="upper center", bbox_to_anchor=(0.5, 0.0), ncol=3, fontsize=8, frameon=False)
    save_figure(fig, path)
