"""Problems found in a design file, located by file, key path, line and column."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

__all__ = ["Problem", "DesignError"]


@dataclass(frozen=True)
class Problem:
    """One error or warning about a design file.

    Attributes:
        file: path as given by the user.
        path: key path such as ``network.tubes.width`` or ``zones[1].count``
            (empty for whole-file problems).
        message: what is wrong and, where possible, how to fix it.
        line, column: 1-based position in the file, when known.
        severity: ``"error"`` or ``"warning"``.
        code: the code of the rule (``notices.OUTSIDE_MODEL``) where a command decides
            on it, else None; not printed.
    """

    file: str
    path: str
    message: str
    line: int | None = None
    column: int | None = None
    severity: Literal["error", "warning"] = "error"
    code: str | None = None

    def __str__(self) -> str:
        where = self.file
        if self.line is not None:
            where += f":{self.line}"
            if self.column is not None:
                where += f":{self.column}"
        key = f" {self.path}:" if self.path else ""
        tag = " warning:" if self.severity == "warning" else ""
        return f"{where}:{tag}{key} {self.message}"


class DesignError(Exception):
    """A design that cannot be used; ``problems`` lists every error found."""

    def __init__(self, problems: list[Problem]):
        self.problems = problems
        super().__init__("\n".join(str(p) for p in problems))
