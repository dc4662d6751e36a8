"""A sweep's results on disk, with no server: one directory per case, named by its key.

    OUT/cases/<key>/mesh.inp      the mesh (any format quadlayer writes)
    OUT/cases/<key>/record.json   parameters, element count, quality, timings, error if any

The record is written last and atomically (a temporary file renamed onto it): a case whose record
is there is done, one without is redone, so a sweep killed at any moment loses only the cases it
had not finished. ``OUT/cases.csv`` (and ``cases.parquet`` with pyarrow) tabulate all cases.
"""

from __future__ import annotations

import csv
import json
from pathlib import Path

from ..io.atomic import atomic_path

__all__ = ["case_directory", "write_record", "read_record", "finished_keys", "write_table", "TABLE_COLUMNS"]

RECORD = "record.json"
TABLE_COLUMNS = ("key", "elements", "nodes", "layers", "min_scaled_jacobian", "mean_scaled_jacobian", "max_aspect_ratio", "inverted",
                 "model_s", "mesh_s", "write_s", "total_s", "error_type", "error", "mesh_file")
"""The table's columns after the parameters (one column each, in the order they were given)."""


def case_directory(out: str | Path, key: str) -> Path:
    """Where case ``key``'s files go."""
    return Path(out) / "cases" / key


def write_record(folder: Path, record: dict) -> None:
    """Write a case's record (JSON) atomically: its presence means the case is done."""
    folder.mkdir(parents=True, exist_ok=True)
    with atomic_path(folder / RECORD) as temporary:
        temporary.write_text(json.dumps(record, indent=1, sort_keys=True))


def read_record(folder: Path) -> dict | None:
    """A case's record, or None if it is not done (or its record is unreadable: then it is redone)."""
    try:
        return json.loads((folder / RECORD).read_text())
    except (OSError, ValueError):
        return None


def finished_keys(out: str | Path) -> set[str]:
    """The keys of the cases done in ``out``."""
    folder = Path(out) / "cases"
    return {p.parent.name for p in folder.glob(f"*/{RECORD}")} if folder.is_dir() else set()


_TIMINGS = ("model_s", "mesh_s", "write_s", "total_s")


def _row(record: dict, names: list[str]) -> dict:
    """A record as a table row: its parameters ``names``, then :data:`TABLE_COLUMNS`."""
    timings, error = record.get("timings", {}), record.get("error") or {}
    row = {name: record["parameters"].get(name) for name in names}
    row.update({c: timings.get(c) if c in _TIMINGS else record.get(c) for c in TABLE_COLUMNS})
    row.update(error_type=error.get("type"), error=error.get("message"))
    return row


def write_table(out: str | Path, rows: list[dict], names: list[str]) -> list[Path]:
    """``cases.csv`` (and ``cases.parquet`` where pyarrow is installed) of the records, a row each: the parameters
    ``names``, then :data:`TABLE_COLUMNS`. Returns the files written."""
    table = [_row(r, names) for r in rows]
    columns = list(names) + [c for c in TABLE_COLUMNS if c not in names]
    written = []
    with atomic_path(Path(out) / "cases.csv") as temporary:
        with open(temporary, "w", newline="") as handle:
            writer = csv.DictWriter(handle, fieldnames=columns)
            writer.writeheader()
            writer.writerows(table)
    written.append(Path(out) / "cases.csv")
    try:
        import pyarrow as pa
        import pyarrow.parquet as pq
    except ImportError:
        return written
    with atomic_path(Path(out) / "cases.parquet") as temporary:
        pq.write_table(pa.Table.from_pylist(table), temporary)
    written.append(Path(out) / "cases.parquet")
    return written
