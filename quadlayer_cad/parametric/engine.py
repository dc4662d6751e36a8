"""Running a sweep on dask.distributed: a LocalCluster sized to the machine, or any cluster's scheduler.

Each case is one task, keyed by the case's key (:func:`~quadlayer_cad.parametric.case.case_key`), that ships
the parameters (never a mesh) and writes its own files (:mod:`~quadlayer_cad.parametric.store`). Cases done
in an earlier run are skipped. A task whose worker dies is run again elsewhere by dask (up to its
``distributed.scheduler.allowed-failures``, 3 by default); a case dask then gives up on
(``KilledWorker``) is reported as failed but gets no record, so the next run tries it again. A case
whose model or mesh raises gets a record saying so, and the sweep goes on.
"""

from __future__ import annotations

import logging
import os
from contextlib import ExitStack
from pathlib import Path
from typing import Callable, Mapping, Sequence

from ..core.options import MeshOptions
from ..core.sizing import as_size_field
from ..errors import OptionError, SweepError
from .case import case_key, model_digest, run_case
from .grid import full_grid
from .progress import Progress
from .store import case_directory, finished_keys, read_record, write_table

__all__ = ["sweep", "SweepResult"]

_CONNECT_SECONDS = 10  #: how long to wait for a scheduler given by its address


class SweepResult(list):
    """The records of a sweep's cases (a list, in case order), with what this run did: ``ran``, ``skipped``
    (done before), ``failed`` (with an error, recorded or not) and the ``files`` of the table and plots."""

    ran: int = 0
    skipped: int = 0
    failed: int = 0
    files: list


def _cases(grid: Mapping[str, Sequence] | Sequence[Mapping]) -> list[dict]:
    """The grid as a list of keyword dicts: a mapping of name -> values is its full grid."""
    if isinstance(grid, Mapping):
        return full_grid(grid)
    cases = [dict(case) for case in grid]
    if not cases:
        raise OptionError("the sweep has no cases: give at least one parameter value")
    return cases


def _client(stack: ExitStack, client, scheduler: str | None, workers: int | None):
    """The dask client to run on: the one given, one connected to ``scheduler``, or a LocalCluster's of
    ``workers`` single-threaded worker processes (default: one per core)."""
    from distributed import Client, LocalCluster

    if client is not None:
        return client
    if scheduler:
        try:
            return stack.enter_context(Client(scheduler, timeout=_CONNECT_SECONDS))
        except (OSError, TimeoutError) as exc:
            raise SweepError(f"cannot reach the dask scheduler at {scheduler!r} ({exc}); expected the address of a running "
                             "scheduler, such as tcp://host:8786") from None
    n = workers or os.cpu_count() or 1
    cluster = stack.enter_context(LocalCluster(n_workers=n, threads_per_worker=1, processes=True, dashboard_address=None,
                                               silence_logs=logging.ERROR))
    return stack.enter_context(Client(cluster))


def sweep(model: str | os.PathLike | Callable, grid: Mapping[str, Sequence] | Sequence[Mapping], out: str | os.PathLike,
          client=None, *, scheduler: str | None = None, workers: int | None = None, file_format: str = "inp",
          element_type: str | None = None, progress: bool | None = None, plots: bool = True, **mesh_options) -> SweepResult:
    """Mesh a model for every case of ``grid`` on dask, into the result store ``out``; returns the records.
    ``element_type``: the .inp's Abaqus element by name (CPS4 by default, CPE4H, CAX4RH, ...).

    ``model``: a model script (its ``model(**parameters)`` makes the face; its SIZE is the default size) or a
    function of the parameters returning a face. ``grid``: a mapping of parameter name -> values (the full grid)
    or a list of keyword dicts (:func:`~quadlayer_cad.parametric.grid.latin_hypercube` makes one). ``client``: a dask
    Client to run on (a notebook's own); else ``scheduler`` (an address) or a LocalCluster of ``workers``
    processes. ``mesh_options``: as :func:`~quadlayer_cad.mesh_face`'s (``size``, ``layers``, ...).
    ``progress``: a live line (default: when stderr is a terminal). Rerunning skips the cases already done.
    """
    try:
        from distributed import as_completed
    except ImportError:
        raise SweepError("parametric sweeps run on dask.distributed, which is not installed: pip install 'quadlayer_cad[sweep]'") from None
    from ..io.element_types import ElementType
    from ..io.export import check_format

    check_format(f"mesh.{file_format.lstrip('.')}")
    if not callable(model):
        model = str(Path(model).resolve())
        if Path(model).suffix.lower() != ".py":
            raise SweepError(f"a sweep varies the parameters of a script's model(**params); got {Path(model).name}, not a .py script")
    cases = _cases(grid)
    digest = model_digest(model)
    options = {k: v for k, v in mesh_options.items() if v is not None}
    MeshOptions.from_keywords({k: v for k, v in options.items() if k not in ("size", "ends")}, "sweep")  # a typo fails now, not in every case
    if "size" in options:
        as_size_field(options["size"])
    if element_type is not None:
        element_type = ElementType.from_name(element_type).name  # an unknown name fails now; CPE4h and CPE4H are one case
    keys = [case_key(digest, case, {**options, "format": file_format, "element_type": element_type}) for case in cases]
    unique = list(dict.fromkeys(keys))  # a case given twice runs once
    by_key = dict(zip(keys, cases))
    done = finished_keys(out)
    todo = [k for k in unique if k not in done]
    result = SweepResult()
    lost = {}  # cases dask gave up on (their workers died): failed, but no record, to be tried again
    bar = Progress(len(todo), skipped=len(unique) - len(todo), live=progress)
    with ExitStack() as stack:
        if todo:
            dask = _client(stack, client, scheduler, workers)
            futures = [dask.submit(run_case, model, key, by_key[key], options, str(case_directory(out, key)), file_format, element_type,
                                   key=f"quadlayer-case-{key}", pure=False) for key in todo]
            for future in as_completed(futures):
                try:
                    record = future.result()
                except Exception as exc:  # KilledWorker (its workers died each time it ran), or the task itself broke
                    record = {"key": future.key.removeprefix("quadlayer-case-"), "error": {"type": type(exc).__name__, "message": str(exc)}}
                    lost[record["key"]] = record
                bar.step(failed=record.get("error") is not None)
        bar.close()
    for key in unique:
        record = lost.get(key) or read_record(case_directory(out, key))
        if record is not None:
            record.setdefault("parameters", by_key[key])
            result.append(record)
    result.ran, result.skipped = len(todo), len(unique) - len(todo)
    result.failed = sum(r.get("error") is not None for r in result)
    names = list(dict.fromkeys(name for case in cases for name in case))
    result.files = write_table(out, list(result), names)
    if plots:
        from .report import plot_sweep

        result.files += plot_sweep(out, result, names)
    return result
