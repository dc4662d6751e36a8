"""A sweep's pictures: min scaled Jacobian and element count against each parameter (``OUT/sweep.png``)."""

from __future__ import annotations

from pathlib import Path

__all__ = ["plot_sweep"]


def plot_sweep(out: str | Path, records: list[dict], names: list[str]) -> list[Path]:
    """One row per parameter: the min scaled Jacobian and the element count of each meshed case against it, the
    failed cases as red crosses on the axis. Needs matplotlib (the ``plot`` extra); returns the files written
    (none without it, or without a case that meshed)."""
    try:
        from ..io.plot import pyplot, save_figure

        plt = pyplot()
    except Exception:  # no matplotlib: the table says it all
        return []
    varied = [n for n in names if len({repr(r["parameters"].get(n)) for r in records}) > 1] or names
    meshed = [r for r in records if r.get("error") is None]
    failed = [r for r in records if r.get("error") is not None]
    if not meshed or not varied:
        return []
    fig, axes = plt.subplots(len(varied), 2, figsize=(9, 2.6 * len(varied)), squeeze=False)
    for row, name in zip(axes, varied):
        numeric = all(isinstance(r["parameters"].get(name), (int, float)) for r in records)
        def at(rs, name=name, numeric=numeric):
            return [r["parameters"].get(name) if numeric else str(r["parameters"].get(name)) for r in rs]
        for ax, column, label in ((row[0], "min_scaled_jacobian", "min scaled Jacobian"), (row[1], "elements", "elements")):
            ax.plot(at(meshed), [r[column] for r in meshed], "o", color="#1f5c99", ms=4, label="meshed")
            if failed:
                ax.plot(at(failed), [0] * len(failed), "x", color="#c0392b", ms=6, label="failed")
                ax.legend(fontsize=7)
            ax.set_xlabel(name)
            ax.set_ylabel(label)
            ax.grid(alpha=0.3)
        row[0].set_ylim(min(0.0, min(r["min_scaled_jacobian"] for r in meshed)), 1.02)
    fig.suptitle(f"{len(meshed)} cases meshed, {len(failed)} failed")
    fig.tight_layout()
    path = Path(out) / "sweep.png"
    save_figure(fig, path)
    return [path]
