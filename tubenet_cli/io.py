"""Writing outputs safely: all or nothing."""

from __future__ import annotations

import io
import os
from collections.abc import Callable, Iterable, Iterator, Sequence
from contextlib import contextmanager
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:  # imported where used: pathlib is 2 ms of start-up (`section` needs none)
    from pathlib import Path

__all__ = [
    "Data",
    "Made",
    "OutputWriteError",
    "all_or_nothing",
    "after_commit",
    "figure_bytes",
    "save_figure",
    "write_all",
    "write_atomic",
    "write_chunks",
    "write_stdout",
]


Data = str | bytes | Iterable[str]
"""What an output holds: text, bytes, or text in chunks (made as they are written: a
large JSON document streamed row by row by ``json_text.iter_json``, never one string).
Chunks for a file go to its temporary file, renamed into place once the last chunk is
written; chunks for stdout go to a spool first (memory, then a temporary file), copied
to stdout only once complete (text already complete, :class:`Made`, is copied as it is). Either way a stream that fails half-way (an error while a
row is made) leaves no output at all, and the error is reported as any other."""


def write_chunks(handle: Any, data: Data) -> None:
    """``data`` (text, bytes or text chunks) written to ``handle``, chunks joined into 64 kB writes."""
    if isinstance(data, (str, bytes)):
        handle.write(data)
        return
    pending: list[str] = []  # chunks joined into 64 kB writes (an encoder yields tiny ones)
    size = 0
    for chunk in data:
        pending.append(chunk)
        size += len(chunk)
        if size >= 1 << 16:
            handle.write("".join(pending))
            pending.clear()
            size = 0
    handle.write("".join(pending))


def _mode(data: Data) -> str:
    return "wb" if isinstance(data, bytes) else "w"


class _Pending:
    """What a command has produced so far: files, stdout text, messages for after the write."""

    def __init__(self) -> None:
        self.files: list[tuple[str | os.PathLike[str], Data]] = []
        self.stdout: list[Data] = []
        self.after: list[Callable[[], None]] = []


_PENDING: list[_Pending] = []


@contextmanager
def all_or_nothing() -> Iterator[None]:
    """Hold every output produced inside (files, stdout) and write them all at the end.

    Leaving normally (or by ``sys.exit(0)``) writes every held file (:func:`write_all`:
    all or none), then the stdout text, then runs the :func:`after_commit` callbacks.
    Leaving by an exception (an error, ``sys.exit(1)``) writes nothing at all: no
    output of a failed command exists, not even the first of several.
    """
    pending = _Pending()
    _PENDING.append(pending)
    try:
        yield
    except SystemExit as done:
        _PENDING.remove(pending)
        if done.code in (0, None):
            _commit(pending)
        raise
    except BaseException:
        _PENDING.remove(pending)
        raise
    else:
        _PENDING.remove(pending)
        _commit(pending)


class OutputWriteError(OSError):
    """An output of :func:`all_or_nothing` that could not be written (none was)."""


SPOOL = 1 << 24
"""Bytes of streamed stdout text held in memory before the rest goes to a temporary file."""


def _commit(pending: _Pending) -> None:
    spools: list[Any] = []
    try:
        for text in pending.stdout:  # stdout's chunks made in full before any file is written
            spools.append(_spooled(text))
        try:
            write_all(pending.files)
        except OSError as error:
            raise OutputWriteError(error.errno, error.strerror, error.filename) from None
        for spool in spools:
            _to_stdout(spool)
    finally:
        for spool in spools:
            if not isinstance(spool, (str, bytes)):
                spool.close()
    for callback in pending.after:
        callback()


class Made:
    """Text made in full before it is written: strings and rewound text files (spools), in
    their order. Its chunks are theirs (each file read in 1 MB blocks, then closed); for
    stdout it needs no spool of its own (:func:`_spooled`), its parts are copied out."""

    def __init__(self, parts: Sequence[Any]) -> None:
        self.parts = parts

    def __iter__(self) -> Iterator[str]:
        try:
            for part in self.parts:
                if isinstance(part, str):
                    yield part
                else:
                    while block := part.read(1 << 20):
                        yield block
        finally:
            self.close()

    def close(self) -> None:
        """Close its files."""
        for part in self.parts:
            if not isinstance(part, str):
                part.close()


def _spooled(text: Data) -> Any:
    """Text in chunks written to a spool (memory up to :data:`SPOOL`, then a temporary
    file) and rewound: a stream that fails half-way has put nothing on stdout yet, and a
    large one is not held in memory. Text, bytes and :class:`Made` text are returned as
    they are."""
    if isinstance(text, (str, bytes, Made)):
        return text
    import tempfile

    spool = tempfile.SpooledTemporaryFile(max_size=SPOOL, mode="w+", encoding="utf-8", newline="")
    try:
        write_chunks(spool, text)
        spool.seek(0)
    except BaseException:
        spool.close()
        raise
    return spool


def _to_stdout(text: Any) -> None:
    """Write text, bytes or a rewound spool (:func:`_spooled`) to stdout."""
    import sys

    if isinstance(text, (str, bytes)):
        write_chunks(sys.stdout.buffer if isinstance(text, bytes) else sys.stdout, text)
    else:
        import shutil

        for part in text.parts if isinstance(text, Made) else [text]:
            if isinstance(part, str):
                sys.stdout.write(part)
            else:
                shutil.copyfileobj(part, sys.stdout, 1 << 16)
    sys.stdout.flush()


def write_stdout(text: Data) -> None:
    """Print the requested output on stdout (held until the end inside :func:`all_or_nothing`)."""
    if _PENDING:
        _PENDING[-1].stdout.append(text)
        return
    spool = _spooled(text)  # made in full first: a failure prints nothing
    try:
        _to_stdout(spool)
    finally:
        if not isinstance(spool, (str, bytes)):
            spool.close()


def after_commit(callback: Callable[[], None]) -> None:
    """Run ``callback`` once the outputs are written (now, outside :func:`all_or_nothing`)."""
    if _PENDING:
        _PENDING[-1].after.append(callback)
    else:
        callback()


def write_atomic(path: str | os.PathLike[str], data: Data) -> None:
    """Write ``data`` to ``path`` through a temporary file and a rename (:func:`write_all`).

    The target is either left untouched or replaced by the complete content;
    a failure never leaves a partial file behind. A target that exists and is
    not a regular file (``/dev/null``, a FIFO, a terminal) is written in place:
    renaming over it would replace the device itself.
    """
    if _PENDING:  # inside all_or_nothing: written with the command's other outputs
        _PENDING[-1].files.append((path, data))
        return
    write_all([(path, data)])


def write_all(files: Sequence[tuple[str | os.PathLike[str], Data]]) -> None:
    """Write every (path, data) or none: all to temporary files first, then every rename.

    A failure while writing (a read-only folder, a full disk) removes the
    temporary files and leaves every target untouched. Targets that are not
    regular files (``/dev/null``) are written in place, last.
    """
    if not files:  # (nothing to stage: no tempfile, 2-3 ms of imports)
        return
    import tempfile
    from pathlib import Path

    staged: list[tuple[str, Path]] = []
    devices: list[tuple[Path, Data]] = []
    try:
        for path, data in files:
            target = Path(path)
            if target.exists() and not target.is_file():
                devices.append((target, data))
                continue
            try:
                fd, tmp = tempfile.mkstemp(prefix=f".{target.name}.", dir=target.parent)
                staged.append((tmp, target))
                with os.fdopen(fd, _mode(data)) as handle:
                    write_chunks(handle, data)
            except OSError as error:  # named by its target, not by the temporary file
                raise OSError(error.errno, error.strerror, str(target)) from None
        umask = os.umask(0)
        os.umask(umask)
        for tmp, target in staged:
            os.chmod(tmp, 0o666 & ~umask)  # as a plain open() would, not mkstemp's 0600
            os.replace(tmp, target)
    except BaseException:
        for tmp, _ in staged:
            if os.path.exists(tmp):
                os.unlink(tmp)
        raise
    for target, data in devices:
        with open(target, _mode(data)) as handle:
            write_chunks(handle, data)


def figure_bytes(figure: Any, file_type: str, **options: Any) -> bytes:
    """A matplotlib figure rendered in memory as ``file_type`` (``"svg"``, ``"png"``).

    Deterministic: an SVG carries no date and its clip-path ids come from a fixed salt
    (matplotlib's default salt is random), so the same figure gives the same bytes.
    """
    import matplotlib

    buffer = io.BytesIO()
    if file_type == "svg":
        options.setdefault("metadata", {"Date": None})
    with matplotlib.rc_context({"svg.hashsalt": "tubenet"}):
        figure.savefig(buffer, format=file_type, **options)
    return buffer.getvalue()


def save_figure(figure: Any, path: str | os.PathLike[str], **options: Any) -> None:
    """Render a matplotlib figure in memory (format from the extension), then write it atomically."""
    from pathlib import Path

    write_atomic(path, figure_bytes(figure, Path(path).suffix.lstrip(".").lower(), **options))
