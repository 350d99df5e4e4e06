"""Input and output paths of every command: one checker, one message shape, one output rule.

Inputs (``InputPath``): a missing, unreadable or directory input is one line,
exit 1, in the loader's shape::

    nope.yaml: cannot read the design file: No such file or directory

Outputs (``OutputPath``): the extension decides the format. An extension that
names a format the option does not write (``svg -o o.png``, ``predict -o s.stl``)
is a usage error (exit 2); an output whose folder is missing or read-only is
one line, exit 1::

    /sys/x.png: cannot write the plot: Read-only file system

``CheckedCommand`` runs :func:`check_paths` before the command's body: no
output may be an input file or another output of the same command. Writing
itself (temporary file + rename, all outputs or none) is ``tubenet_cli.io``.
"""

from __future__ import annotations

import errno
import os
from collections.abc import Iterator

import click

__all__ = [
    "FORMATS",
    "CheckedCommand",
    "InputPath",
    "OutputPath",
    "PathError",
    "check_paths",
    "extension_format",
]

FORMATS: dict[str, str] = {
    ".json": "json",
    ".csv": "csv",
    ".txt": "text",
    ".text": "text",
    ".yaml": "yaml",
    ".yml": "yaml",
    ".svg": "svg",
    ".png": "png",
    ".pdf": "pdf",
    ".jpg": "jpeg",
    ".jpeg": "jpeg",
    ".glb": "glb",
    ".gltf": "gltf",
    ".stl": "stl",
    ".obj": "obj",
    ".ply": "ply",
    ".gcode": "gcode",
    ".gco": "gcode",
    ".nc": "gcode",
    ".html": "html",
}
"""Extensions tubenet recognises, and the format each one names."""


def extension_format(path: str) -> str | None:
    """The format ``path``'s extension names (``FORMATS``), or None for an unknown one."""
    return FORMATS.get(os.path.splitext(path)[1].lower())


class PathError(click.ClickException):
    """A file that cannot be read or written: printed as one line, exit 1."""

    exit_code = 1

    def show(self, file=None) -> None:  # type: ignore[no-untyped-def]
        click.echo(self.message, err=True)


def _reason(code: int) -> str:
    return os.strerror(code)


class InputPath(click.ParamType):
    """A file to read: missing, directory or unreadable -> :class:`PathError` (exit 1).

    Args:
        what: the noun of messages ("design file", "data file").
        allow_dash: ``-`` means stdin.
    """

    name = "file"

    def __init__(self, what: str, allow_dash: bool = False) -> None:
        self.what = what
        self.allow_dash = allow_dash

    def convert(self, value, param, ctx):  # type: ignore[no-untyped-def]
        path = os.fsdecode(value)
        if self.allow_dash and path == "-":
            return path
        problem = None
        if not os.path.exists(path):
            problem = _reason(errno.ENOENT)
        elif os.path.isdir(path):
            problem = _reason(errno.EISDIR)
        elif not os.access(path, os.R_OK):
            problem = _reason(errno.EACCES)
        if problem:
            raise PathError(f"{path}: cannot read the {self.what}: {problem}")
        return path


class OutputPath(click.ParamType):
    """A file to write, whose extension decides the format.

    Args:
        what: the noun of messages ("plot", "G-code").
        formats: the formats this option writes (values of ``FORMATS``).
        other: what an unknown extension (or none) gives: a format, or None to refuse it.
        allow_dash: ``-`` means stdout.
        names: the files that work, in words (default: ``.svg or .png``).
    """

    name = "file"

    def __init__(
        self,
        what: str,
        formats: tuple[str, ...],
        other: str | None,
        allow_dash: bool = True,
        names: str | None = None,
    ) -> None:
        self.what = what
        self.names = names
        self.formats = formats
        self.other = other
        self.allow_dash = allow_dash

    def _names(self) -> str:
        """``.glb, .stl or .obj`` (the first extension of each format), or ``names``."""
        if self.names:
            return self.names
        exts = [next(e for e, f in FORMATS.items() if f == fmt) for fmt in self.formats]
        return (", ".join(exts[:-1]) + " or " if len(exts) > 1 else "") + exts[-1]

    def convert(self, value, param, ctx):  # type: ignore[no-untyped-def]
        path = os.fsdecode(value)
        if self.allow_dash and path == "-":
            return path
        fmt = extension_format(path)
        if fmt is None and self.other is None:
            self.fail(f"{path!r}: the format comes from the extension: the {self.what} is "
                      f"written as {self._names()}", param, ctx)  # fmt: skip
        if fmt is not None and fmt not in self.formats:
            ext = os.path.splitext(path)[1]
            self.fail(f"{path!r}: a {ext} name promises {fmt.upper()}, but the {self.what} is "
                      f"written as {self._names()}", param, ctx)  # fmt: skip
        if os.path.isdir(path):
            raise PathError(f"{path}: cannot write the {self.what}: {_reason(errno.EISDIR)}")
        if not (os.path.exists(path) and not os.path.isfile(path)):  # devices are written in place
            problem = _cannot_create_in(os.path.dirname(os.path.abspath(path)))
            if problem:
                raise PathError(f"{path}: cannot write the {self.what}: {problem}")
        return path


def _cannot_create_in(folder: str) -> str | None:
    """Why no file can be created in ``folder`` (tried with a temporary file), or None."""
    import tempfile

    try:
        fd, probe = tempfile.mkstemp(prefix=".tubenet-probe.", dir=folder)
    except OSError as error:
        return error.strerror or str(error)
    os.close(fd)
    os.unlink(probe)
    return None


def _values(ctx: click.Context, kind: type) -> Iterator[tuple[str, str]]:
    """(option name, path) of every parameter of type ``kind`` given to the command."""
    for param in ctx.command.params:
        if not isinstance(param.type, kind):
            continue
        value = ctx.params.get(param.name or "")
        for item in value if isinstance(value, (tuple, list)) else (value,):
            if item is not None and item != "-":
                name = (
                    param.opts[0] if isinstance(param, click.Option) else param.human_readable_name
                )
                yield name, str(item)


def _same(a: str, b: str) -> bool:
    try:
        return os.path.samefile(a, b)
    except OSError:
        return os.path.abspath(a) == os.path.abspath(b)


def check_paths(ctx: click.Context) -> None:
    """Refuse an output that is an input (or another output) of the same command (exit 2)."""
    inputs = list(_values(ctx, InputPath))
    outputs = list(_values(ctx, OutputPath))
    for k, (option, path) in enumerate(outputs):
        for name, source in inputs:
            if _same(path, source):
                raise click.UsageError(
                    f"{option} {path} is the input {name}: tubenet never writes over an "
                    "input file; choose another name"
                )
        for other, earlier in outputs[:k]:
            if _same(path, earlier):
                raise click.UsageError(f"{other} and {option} both name {path}: choose two names")


class CheckedCommand(click.Command):
    """A command whose paths pass :func:`check_paths` before its body runs."""

    def invoke(self, ctx: click.Context):  # type: ignore[no-untyped-def]
        from tubenet_cli.io import OutputWriteError, all_or_nothing

        check_paths(ctx)
        try:
            with all_or_nothing():
                return super().invoke(ctx)
        except OutputWriteError as error:  # the final write failed: nothing was written
            from tubenet_cli.cli.common import written_error

            raise PathError(written_error(error)) from None
