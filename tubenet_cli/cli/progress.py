"""A rich progress bar on stderr for long work (terminals only; stdout stays the output)."""

from __future__ import annotations

import sys
from collections.abc import Callable, Iterator
from contextlib import contextmanager

__all__ = ["progress"]


@contextmanager
def progress(label: str, total: int, show_from: int) -> Iterator[Callable[[int], None]]:
    """Yield ``update(done)``; draws a transient bar when ``total >= show_from`` on a terminal.

    ``total=0`` draws a spinner (work whose steps are not counted from here).
    """
    if total < show_from or not sys.stderr.isatty():
        yield lambda done: None
        return
    from rich.console import Console
    from rich.progress import Progress

    with Progress(console=Console(stderr=True), transient=True) as bar:
        task = bar.add_task(label, total=total or None)
        yield lambda done: bar.update(task, completed=done)
