"""Tasks run each in a fresh fork of this process, a few at once, their results in order.

Every task's child is forked from the parent as it stands when the tasks are started,
and the parent computes nothing meanwhile: each task sees the same process (its modules,
its caches), whichever child runs it and however many run at once, so its result does
not depend on ``jobs`` (``cli/sweep_segments.py`` relies on it). A result comes back
pickled through a pipe; a task that raises raises in the parent (the first one, in the
tasks' order), after the other children are stopped. Files the parent opened before
(``tempfile.TemporaryFile``: unnamed, gone once closed) are shared with the children:
a child writes its bulk output there, the parent reads it back.

Without ``os.fork`` (not POSIX), or for one task, the tasks run in this process, one
after the other: the same results but for what a task leaves in the process for the next.
"""

from __future__ import annotations

import os
import pickle
import selectors
import signal
import sys
from collections.abc import Callable, Generator, Sequence
from typing import Any

__all__ = ["Forked", "can_fork", "default_jobs", "run_forked"]


def can_fork() -> bool:
    """Tasks are forked here (POSIX ``os.fork``; not on macOS, where system libraries
    are not safe to use in a forked child)."""
    return hasattr(os, "fork") and sys.platform != "darwin"


def default_jobs() -> int:
    """The cores this process may run on."""
    try:
        return max(1, len(os.sched_getaffinity(0)))
    except AttributeError:  # not Linux
        return max(1, os.cpu_count() or 1)


def run_forked(
    tasks: Sequence[Callable[[], Any]],
    jobs: int,
    ahead: int | None = None,
    meanwhile: Callable[[], None] | None = None,
) -> Generator[Any, None, None]:
    """Each task's result, in the tasks' order, up to ``jobs`` children at a time (a
    result is given once it and those before it are done). ``ahead``: no task is started
    more than this many places beyond the first whose result is not given yet (tasks
    begun on speculation, whose results a caller that stops early never takes).
    ``meanwhile``: called here once the first children are started (work for this
    process while they run; the children started after it see what it did)."""
    if not can_fork() or len(tasks) <= 1:  # here, one after the other
        if meanwhile is not None:
            meanwhile()
        for task in tasks:
            yield task()
        return
    for stream in (sys.stdout, sys.stderr):  # nothing buffered is written twice
        stream.flush()
    jobs = max(1, min(jobs, len(tasks)))
    results: dict[int, tuple[bool, Any]] = {}
    running: dict[int, tuple[int, int, bytearray]] = {}  # read fd -> (task, pid, bytes)
    selector = selectors.DefaultSelector()
    started = given = 0
    try:
        while given < len(tasks):
            limit = len(tasks) if ahead is None else min(len(tasks), given + ahead)
            while started < limit and len(running) < jobs:
                read, pid = _start(tasks[started])
                running[read] = (started, pid, bytearray())
                selector.register(read, selectors.EVENT_READ)
                started += 1
            if meanwhile is not None:
                work, meanwhile = meanwhile, None
                work()
            for key, _ in selector.select():
                fd = int(key.fd)  # type: ignore[call-overload]
                index, pid, data = running[fd]
                block = os.read(fd, 1 << 20)
                if block:
                    data += block
                    continue
                selector.unregister(fd)
                os.close(fd)
                del running[fd]
                results[index] = _finished(pid, data)
            while given in results:
                done, value = results.pop(given)
                if not done:
                    raise value
                yield value
                given += 1
    finally:
        for fd, (_, pid, _) in running.items():  # stopped early: by an error or the caller
            _stop(pid)
            selector.unregister(fd)
            os.close(fd)
        selector.close()


class Forked:
    """One task begun now in a forked child (where ``can_fork``; else run here and now),
    its result when asked (:meth:`result`: raised if the task raised), or let go
    (:meth:`stop`). For work of its own alongside what this process does meanwhile."""

    def __init__(self, task: Callable[[], Any]) -> None:
        self._child: tuple[int, int] | None = None
        self._done: tuple[bool, Any] | None = None
        if not can_fork():
            try:
                self._done = (True, task())
            except Exception as error:  # raised when the result is asked, as a child's
                self._done = (False, error)
            return
        for stream in (sys.stdout, sys.stderr):  # nothing buffered is written twice
            stream.flush()
        self._child = _start(task)

    def result(self) -> Any:
        if self._done is None and self._child is not None:
            read, pid = self._child
            data = bytearray()
            try:
                while block := os.read(read, 1 << 20):
                    data += block
            finally:
                os.close(read)
                self._child = None
            self._done = _finished(pid, data)
        assert self._done is not None
        done, value = self._done
        if not done:
            raise value
        return value

    def stop(self) -> None:
        if self._child is not None:
            read, pid = self._child
            self._child = None
            _stop(pid)
            os.close(read)


def _start(task: Callable[[], Any]) -> tuple[int, int]:
    """(the pipe's read end, the child's pid) of ``task`` forked."""
    read, write = os.pipe()
    pid = os.fork()
    if pid == 0:  # the child: never returns
        os.close(read)
        _child(task, write)
    os.close(write)
    return read, pid


def _child(task: Callable[[], Any], write: int) -> None:
    """Run ``task``, send (done, result or error) pickled, and exit without running the
    parent's exit handlers (its buffers, temporary files and atexit belong to it)."""
    status = 1
    try:
        # ^C reaches the whole process group: the parent stops the children (run_forked's
        # finally), so that it, not a child's death, tells what happened
        signal.signal(signal.SIGINT, signal.SIG_IGN)
        sys.stdout, sys.stderr = sys.__stdout__, sys.__stderr__  # not a progress bar's
        try:
            message = pickle.dumps((True, task()), protocol=pickle.HIGHEST_PROTOCOL)
            status = 0
        except BaseException as error:  # every error goes to the parent
            message = _pickled_error(error)
        view = memoryview(message)
        while view:
            view = view[os.write(write, view) :]
        os.close(write)
    finally:
        os._exit(status)


def _pickled_error(error: BaseException) -> bytes:
    try:
        return pickle.dumps((False, error), protocol=pickle.HIGHEST_PROTOCOL)
    except Exception:  # an error that does not pickle: its text
        failed = RuntimeError(f"{type(error).__name__}: {error}")
        return pickle.dumps((False, failed), protocol=pickle.HIGHEST_PROTOCOL)


def _finished(pid: int, data: bytearray) -> tuple[bool, Any]:
    """The child's (done, result or error), once its pipe is closed and it is reaped."""
    _, status = os.waitpid(pid, 0)
    if data:
        try:
            return pickle.loads(bytes(data))  # type: ignore[no-any-return]
        except Exception:  # cut short: the child died while sending
            pass
    code = os.waitstatus_to_exitcode(status)
    how = f"signal {-code}" if code < 0 else f"exit status {code}"
    return False, RuntimeError(f"a worker process ended without a result ({how})")


def _stop(pid: int) -> None:
    try:
        os.kill(pid, signal.SIGKILL)
        os.waitpid(pid, 0)
    except (ProcessLookupError, ChildProcessError):
        pass
