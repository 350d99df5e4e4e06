"""Writing outputs safely: all or nothing."""

from __future__ import annotations

import io
import os
from pathlib import Path
from typing import Any

__all__ = ["write_atomic", "save_figure"]


def write_atomic(path: str | os.PathLike[str], data: str | bytes) -> None:
    """Write ``data`` to ``path`` through a temporary file and a rename.

    The target is either left untouched or replaced by the complete content;
    a failure never leaves a partial file behind. A target that exists and is
    not a regular file (``/dev/null``, a FIFO, a terminal) is written in place:
    renaming over it would replace the device itself.
    """
    target = Path(path)
    mode = "wb" if isinstance(data, bytes) else "w"
    if target.exists() and not target.is_file():
        with open(target, mode) as handle:
            handle.write(data)
        return
    import tempfile  # here, not at the top: 4 ms of every command's start-up (issue 12)

    try:
        fd, tmp = tempfile.mkstemp(prefix=f".{target.name}.", dir=target.parent)
    except OSError as error:
        raise OSError(error.errno, error.strerror, str(target)) from None
    try:
        with os.fdopen(fd, mode) as handle:
            handle.write(data)
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(tmp, 0o666 & ~umask)  # as a plain open() would, not mkstemp's 0600
        os.replace(tmp, target)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise


def save_figure(figure: Any, path: str | os.PathLike[str], **options: Any) -> None:
    """Render a matplotlib figure in memory (format from the extension), then write it atomically."""
    buffer = io.BytesIO()
    figure.savefig(buffer, format=Path(path).suffix.lstrip(".").lower(), **options)
    write_atomic(path, buffer.getvalue())
