"""Timing helpers of the issue-12 benchmarks: cold whole processes, medians, scaling.

Each run is a fresh process (``subprocess.Popen`` + ``os.wait4``), so start-up is
included and nothing is cached between runs; ``wait4`` gives that child's own CPU
time (user + sys, with that of the children it waited for: a sweep's segments) and
peak resident memory (of the largest single process; never below the benchmark process's
own peak at the time: Linux carries the peak of the process a child was forked from through
its exec, about 117 MiB in ``issue24_bench.py`` once its inputs are written, far below the
memory targets). With ``tree_memory`` the memory
of the whole process tree is sampled too (:func:`tree_pss_kib`, every 25 ms: the sum of
the proportional set sizes of the process and its children, which share the pages
they were forked with), and the peak is the larger of the two. Wall time is what the
targets are stated in; CPU time is printed next to it because the machine is shared
(load from other jobs stretches wall time, not CPU time).
"""

from __future__ import annotations

import math
import os
import statistics
import subprocess
import threading
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass

__all__ = ["Runs", "run_process", "tree_pss_kib", "exponent", "row", "timed", "HEADER"]


@dataclass(frozen=True)
class Runs:
    """Wall and CPU seconds of n runs, and the largest peak RSS (KiB)."""

    wall: tuple[float, ...]
    cpu: tuple[float, ...]
    peak_kib: int

    @property
    def median(self) -> float:
        return statistics.median(self.wall)

    @property
    def cpu_median(self) -> float:
        return statistics.median(self.cpu)

    def merged(self, other: Runs) -> Runs:
        """These runs and ``other``'s together."""
        return Runs(
            self.wall + other.wall, self.cpu + other.cpu, max(self.peak_kib, other.peak_kib)
        )


def run_process(
    argv: Sequence[str], n: int = 5, *, cwd: str | None = None, tree_memory: bool = False
) -> Runs:
    """Run ``argv`` ``n`` times as a cold process (stdout/stderr discarded)."""
    walls, cpus, peak = [], [], 0
    for _ in range(n):
        start = time.perf_counter()
        proc = subprocess.Popen(
            list(argv), stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, cwd=cwd
        )
        sampled = _TreeSampler(proc.pid) if tree_memory else None
        _, status, usage = os.wait4(proc.pid, 0)
        walls.append(time.perf_counter() - start)
        proc.returncode = os.waitstatus_to_exitcode(status)
        if proc.returncode != 0:
            raise RuntimeError(f"{' '.join(argv)} exited {proc.returncode}")
        cpus.append(usage.ru_utime + usage.ru_stime)
        peak = max(peak, usage.ru_maxrss, sampled.stop() if sampled else 0)
    return Runs(tuple(walls), tuple(cpus), peak)


def tree_pss_kib(pid: int) -> int:
    """The summed PSS (KiB) of process ``pid`` and its descendants (Linux), 0 if gone."""
    total, stack = 0, [pid]
    while stack:
        at = stack.pop()
        try:
            with open(f"/proc/{at}/smaps_rollup") as rollup:
                for line in rollup:
                    if line.startswith("Pss:"):
                        total += int(line.split()[1])
                        break
            with open(f"/proc/{at}/task/{at}/children") as children:
                stack.extend(int(c) for c in children.read().split())
        except (FileNotFoundError, ProcessLookupError, PermissionError, ValueError):
            continue
    return total


class _TreeSampler:
    """The largest :func:`tree_pss_kib` of a running process, sampled in a thread."""

    def __init__(self, pid: int, every: float = 0.025) -> None:
        self.pid, self.every, self.peak = pid, every, 0
        self._done = threading.Event()
        self._thread = threading.Thread(target=self._run, daemon=True)
        self._thread.start()

    def _run(self) -> None:
        while not self._done.wait(self.every):
            self.peak = max(self.peak, tree_pss_kib(self.pid))

    def stop(self) -> int:
        self._done.set()
        self._thread.join()
        return self.peak


def exponent(size_a: float, time_a: float, size_b: float, time_b: float) -> float:
    """Scaling exponent k of t ~ size^k between two sizes."""
    return math.log(time_b / time_a) / math.log(size_b / size_a)


HEADER = (
    f"{'what':<46} {'median':>9} {'min-max':>17} {'n':>2} {'cpu med':>8} "
    f"{'peak MiB':>8}  {'target':<18} {'wall':<4} {'cpu':<3}"
)


def row(what: str, runs: Runs, target: str, limit: float | None = None) -> str:
    """One table line of a process benchmark; ``limit`` (s) judged on wall and CPU medians."""
    lo, hi = min(runs.wall), max(runs.wall)
    wall_ok = "" if limit is None else ("yes" if runs.median < limit else "NO")
    cpu_ok = "" if limit is None else ("yes" if runs.cpu_median < limit else "NO")
    return (
        f"{what:<46} {runs.median:>8.3f}s {lo:>8.3f}-{hi:<8.3f} {len(runs.wall):>2} "
        f"{runs.cpu_median:>7.3f}s {runs.peak_kib / 1024:>8.0f}  {target:<18} "
        f"{wall_ok:<4} {cpu_ok:<3}"
    )


def timed(totals: dict[str, float], label: str, fn: Callable) -> Callable:
    """``fn`` wrapped to add its CPU seconds (``time.process_time``) to ``totals[label]``
    (the stage benchmarks patch module functions with it)."""

    def run(*args, **kwargs):
        start = time.process_time()
        try:
            return fn(*args, **kwargs)
        finally:
            totals[label] = totals.get(label, 0.0) + time.process_time() - start

    return run
