"""A live progress line for a sweep on a terminal: done, failed, rate, time left. Quiet when the output is
not a terminal (a log file, a pipe, a test), where only the summary at the end is printed."""

from __future__ import annotations

import sys
import time
from typing import TextIO

__all__ = ["Progress"]

_WIDTH = 30  #: characters of the bar
_EVERY = 0.2  #: seconds between redraws, at most


class Progress:
    """Counts finished cases (``step``) and draws ``[#####     ] 12/200 done, 1 failed, 8.1/s, 23 s left``."""

    def __init__(self, total: int, skipped: int = 0, stream: TextIO | None = None, live: bool | None = None):
        self.stream = sys.stderr if stream is None else stream
        self.live = self.stream.isatty() if live is None else live
        self.total, self.skipped, self.done, self.failed = total, skipped, 0, 0
        self.started, self._drawn = time.perf_counter(), 0.0

    def step(self, failed: bool = False) -> None:
        """One more case finished (``failed``: with an error)."""
        self.done += 1
        self.failed += int(failed)
        if self.live and (time.perf_counter() - self._drawn >= _EVERY or self.done == self.total):
            self._draw()

    def line(self) -> str:
        """The progress line as text."""
        elapsed = max(time.perf_counter() - self.started, 1e-9)
        rate = self.done / elapsed
        left = (self.total - self.done) / rate if rate > 0 else float("inf")
        filled = int(_WIDTH * self.done / max(self.total, 1))
        eta = "?" if left == float("inf") else f"{left:.0f} s"
        skipped = f" ({self.skipped} done before)" if self.skipped else ""
        return (f"[{'#' * filled}{' ' * (_WIDTH - filled)}] {self.done}/{self.total} done{skipped}, {self.failed} failed, "
                f"{rate:.1f}/s, {eta} left")

    def _draw(self) -> None:
        self.stream.write("\r" + self.line())
        self.stream.flush()
        self._drawn = time.perf_counter()

    def close(self) -> None:
        """End the live line."""
        if self.live:
            self._draw()
            self.stream.write("\n")
            self.stream.flush()
