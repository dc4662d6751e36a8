"""Pictures of the element length distributions, made by the code itself (for docs/sizing.md)."""

from __future__ import annotations

import os
from pathlib import Path

from ..core.mesh import QuadMesh
from .plot import draw_quads, new_figure, save_figure

__all__ = ["plot_element_lengths"]


def plot_element_lengths(mesh: QuadMesh, path: str | os.PathLike, title: str) -> Path:
    """Draw ``mesh`` coloured by element length (relative to its longest element) to a PNG."""
    lengths = mesh.element_lengths()
    fig, ax = new_figure(mesh.nodes, f"{title}: {len(mesh.quads)} quads, lengths {lengths.min():.3g} to {lengths.max():.3g}")
    draw_quads(ax, mesh.nodes, mesh.quads, lengths / lengths.max(), label="element length / longest")
    save_figure(fig, path)
    return Path(path)
