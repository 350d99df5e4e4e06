"""`predict --json` / `--csv` of a dense sweep made in segments, several at once (issue 24).

A dense sweep (``mechanics.roll_up.dense_sweep``) of at least two :data:`SEGMENT_FROM`
pressures is cut into about :data:`SEGMENTS` segments of whole ``predict.CHUNK``\\ s of
pressures (:func:`segment_bounds`: fixed by the number of pressures alone), each made in
a fresh fork of this process (``forked.run_forked``, up to ``jobs`` at once), in two
rounds:

1. the search for the first self-contact (``roll_up.search_segment``), segment by
   segment in order: a segment where no state touches has nothing to roll, and its rows
   are written there and then; the first where one touches ends the round (with the
   bisection's pressure, and the states tested), the searches begun above it stopped;
2. that segment and those above it, rolled up from cold (``roll_up.roll_segment``:
   nothing carried in from the segment below) with that pressure.

Each segment's states are marked, tallied and written as rows to a temporary file; the
files are given back in order between the document's head and tail, the tallies merged.
Every segment starts from the same process, so the text does not depend on ``jobs``
(``--jobs 1`` makes the same bytes, one segment after the other). It is that of the
sweep made in one piece but for the segments' cold starts: within the tolerance of the
dense path (the solves' round-off), never a different active set or contact.
"""

from __future__ import annotations

import importlib
import math
import tempfile
from collections.abc import Callable, Iterable, Iterator
from typing import Any

__all__ = ["SEGMENTS", "SEGMENT_FROM", "segment_bounds", "in_segments", "segmented_text"]

SEGMENTS = 16
"""A dense sweep is cut into about this many segments (more than the cores of most
machines, so that the segments of few rolled states and of many even out)."""
WARM_SEARCH = ("numpy.ma", "tubenet_cli.network.plot", "tubenet_cli.physics.rods.warm")
"""Modules the searches import when first used (``np.unique``'s, the drawn sheets', the
knots'; ``tests/cli/test_sweep_segments.py`` checks that no segment imports more),
imported here once before they are forked rather than in each; the knots' LAPACK is
loaded here too (:func:`_warm_search`)."""
SEGMENT_FROM = 1000
"""Pressures of a segment at least (``network.predict.CHUNK``: a segment's states are made
as in the whole pass); a sweep of fewer than two segments is made in one piece."""


def segment_bounds(count: int) -> list[tuple[int, int]]:
    """The segments of a sweep of ``count`` pressures: (first, end) places, in order, each
    a whole number of :data:`SEGMENT_FROM` pressures but the last."""
    size = SEGMENT_FROM * max(1, math.ceil(count / (SEGMENTS * SEGMENT_FROM)))
    return [(first, min(first + size, count)) for first in range(0, count, size)]


def in_segments(count: int, dense: bool) -> bool:
    """A sweep of ``count`` pressures is made in segments: dense, and two at least."""
    return dense and count >= 2 * SEGMENT_FROM


def segmented_text(
    stream: Any,
    design: Any,
    fmt: str,
    contact_model: str,
    jobs: int,
    advance: Callable[[int], None] | None = None,
) -> tuple[list[Any], Any]:
    """(the rows' text as rewound temporary files in order, the merged ``WarningTally``)
    of the states of ``stream`` (``network.predict.predict_stream``), made in segments.
    ``advance(n)``: told the pressures of each segment done. JSON: the text of the
    document's ``pressures`` list; CSV: the whole CSV. Nothing is left if it fails.

    Two rounds: the search for the first self-contact, segment by segment in order (a
    segment where nothing touches is written there and then: no state of it rolls), up
    to the first segment where a state touches; then that segment and those above it,
    rolled up with the pressure the search found."""
    from tubenet_cli.forked import run_forked
    from tubenet_cli.network.prediction_report import measured_marker
    from tubenet_cli.network.warning_report import WarningTally

    _warm_search()
    head = measured_marker(design)(stream.head)
    pressures = stream.head.pressures
    bounds = segment_bounds(len(pressures))
    job = _Job(stream, design, fmt, contact_model, head, bounds)
    files: list[Any] = []
    tally = WarningTally(head.warnings)
    try:
        files.extend(_temporary() for _ in bounds)
        touching, start, found = len(bounds), None, {}
        # no more searches at once than jobs, counted from the first not yet done (the
        # search may end there; those begun above it are then let go), however soon
        # those above it end
        tasks = [job.search(k, files[k]) for k in range(len(bounds))]
        searches = run_forked(tasks, jobs, ahead=jobs, meanwhile=_warm_roll)
        try:
            for k, (first, end) in enumerate(bounds):
                start, found, part = next(searches)
                if part is None:  # a state of this segment touches: the search is over
                    touching = k
                    break
                tally.merge(part)
                if advance is not None:
                    advance(end - first)
        finally:
            searches.close()  # the searches begun above it stopped
        for k in range(touching, len(bounds)):  # what a stopped search wrote is let go
            files[k].close()
            files[k] = _temporary()
        order = _most_rolled_first(bounds, touching, found)
        rolls = run_forked([job.roll(k, files[k], start, found) for k in order], jobs)
        parts = {}
        try:
            for k in order:
                parts[k] = next(rolls)
                if advance is not None:
                    advance(bounds[k][1] - bounds[k][0])
        finally:
            rolls.close()
        for k in sorted(parts):  # in the sweep's order
            tally.merge(parts[k])
        for handle in files:
            handle.seek(0)
    except BaseException:
        for handle in files:
            handle.close()
        raise
    return files, tally


def _most_rolled_first(bounds: list[tuple[int, int]], touching: int, found: dict) -> list[int]:
    """The segments from ``touching`` up, those with the most states to roll first (the
    longest first: the last round of a few jobs is a short one; the segment where the
    search ended rolls from the state it found touching, the last of ``found``)."""
    touch = max(found, default=bounds[touching][0]) if touching < len(bounds) else 0

    def rolled(k: int) -> int:
        first, end = bounds[k]
        return end - (touch if k == touching else first)

    return sorted(range(touching, len(bounds)), key=lambda k: -rolled(k))


def _warm_search() -> None:
    """What every search would load when first used, loaded here before they are forked:
    :data:`WARM_SEARCH` and scipy's ``dgbsv`` (``physics.rods.lapack``: without the
    ``scipy.linalg`` package, which no segment imports)."""
    from tubenet_cli.physics.rods.lapack import gbsv

    for name in WARM_SEARCH:
        importlib.import_module(name)
    gbsv()


def _warm_roll() -> None:
    """What the rolled segments would load, loaded here while the first searches run
    (``run_forked``'s ``meanwhile``): the compiled SLSQP the roll-up calls
    (``mechanics.slsqp``: on its own for the scipy versions it knows, else through the
    part of ``scipy.optimize`` it needs), not ``scipy.optimize`` whole (0.1-0.2 s)."""
    from tubenet_cli.mechanics import slsqp

    slsqp.direct_available()


def _temporary() -> Any:
    return tempfile.TemporaryFile(mode="w+", encoding="utf-8", newline="")


class _Job:
    """The segments' tasks of one sweep (each run in a fork: ``forked.run_forked``)."""

    def __init__(self, stream, design, fmt: str, contact_model: str, head, bounds) -> None:
        self.stream, self.design, self.fmt = stream, design, fmt
        self.contact_model, self.head, self.bounds = contact_model, head, bounds

    def search(self, k: int, handle: Any) -> Callable[[], tuple]:
        """Segment ``k`` searched: (start, found, None) if a state of it touches (its
        pressure of first self-contact; the states tested), else (None, {}, its tally)
        with its rows written to ``handle``."""

        def task() -> tuple:
            from tubenet_cli.mechanics.roll_up import search_segment

            first, end = self.bounds[k]
            batches = list(self.stream.segment_batches(first, end))
            below = self.stream.head.pressures[first - 1] if first else 0.0
            start, found = search_segment(batches, self.design, self.contact_model, below, first)
            if start is not None:
                return start, found, None
            return None, {}, self._write(k, handle, batches, None, found)

        return task

    def roll(self, k: int, handle: Any, start: float | None, found: dict) -> Callable[[], Any]:
        """Segment ``k`` rolled up, its rows written to ``handle``: its tally."""

        def task() -> Any:
            first, end = self.bounds[k]
            return self._write(k, handle, self.stream.segment_batches(first, end), start, found)

        return task

    def _write(self, k: int, handle: Any, batches, start, found) -> Any:
        from tubenet_cli.io import write_chunks
        from tubenet_cli.mechanics.roll_up import roll_segment
        from tubenet_cli.network import prediction_report as report
        from tubenet_cli.network.warning_report import WarningTally

        first = self.bounds[k][0]
        mark = report.measured_marker(self.design)
        tally = WarningTally(self.head.warnings)
        rolled = roll_segment(batches, self.design, self.contact_model, start, found, first)

        def states() -> Iterator[Any]:
            for state in rolled:
                state = mark(state)
                tally.add(state)
                yield state

        last = k == len(self.bounds) - 1
        if self.fmt == "json":
            chunks = _rows_part(report.iter_rows(states()), k == 0, last)
        else:
            chunks = _csv_part(report.iter_csv(states()), k == 0)
        write_chunks(handle, chunks)
        handle.flush()
        return tally


def _rows_part(chunks: Iterable[str], first: bool, last: bool) -> Iterator[str]:
    """``prediction_report.iter_rows``'s text of a segment's states as a part of the whole
    list's: its opening bracket only in the first, its closing one only in the last, the
    others' rows joined to the part before by the list's separator."""
    from tubenet_cli.network.row_text import NEW_LINE

    opening, between, closing = "[" + NEW_LINE[2], "," + NEW_LINE[2], NEW_LINE[1] + "]"
    it = iter(chunks)
    held = next(it)
    if not first:
        if not held.startswith(opening):
            raise RuntimeError("sweep segments: the rows' text does not open as expected")
        held = between + held[len(opening) :]
    for chunk in it:
        yield held
        held = chunk
    if last:
        yield held
    elif held != closing:
        raise RuntimeError("sweep segments: the rows' text does not close as expected")


def _csv_part(chunks: Iterable[str], first: bool) -> Iterator[str]:
    """``prediction_report.iter_csv``'s text of a segment's states without the header but
    in the first segment."""
    from tubenet_cli.network.row_csv import CSV_HEADER

    header = not first
    for chunk in chunks:
        if header and chunk:
            if not chunk.startswith(CSV_HEADER):
                raise RuntimeError("sweep segments: the CSV does not start with its header")
            chunk, header = chunk[len(CSV_HEADER) :], False
        yield chunk
