"""Reading YAML with positions: every key path mapped to its line and column.

``read_yaml`` returns the plain data (as ``yaml.safe_load`` would) and a
``Positions`` map from key paths (tuples of keys and list indices) to
1-based (line, column), so that schema errors point into the file.
Duplicate keys, which ``safe_load`` silently merges, are reported.
"""

from __future__ import annotations

import copy
from dataclasses import dataclass, field
from typing import Any

import yaml

from tubenet_cli.design.errors import DesignError, Problem

__all__ = ["Positions", "read_yaml", "MAX_BYTES"]

MAX_BYTES = 2_000_000
Path = tuple[Any, ...]


@dataclass
class Positions:
    """Key path -> (line, column) of the value (and of the key itself)."""

    values: dict[Path, tuple[int, int]] = field(default_factory=dict)
    keys: dict[Path, tuple[int, int]] = field(default_factory=dict)

    def locate(self, path: Path, *, key: bool = False) -> tuple[int | None, int | None]:
        """Position of ``path``, or of its nearest known ancestor."""
        table = self.keys if key else self.values
        probe = tuple(path)
        while probe:
            if probe in table:
                return table[probe]
            if probe in self.values:
                return self.values[probe]
            probe = probe[:-1]
        return self.values.get((), (None, None))


def _mark(node: yaml.Node) -> tuple[int, int]:
    return node.start_mark.line + 1, node.start_mark.column + 1


MAX_NODES = 200_000
MAX_DEPTH = 40


class _TooBig(Exception):
    pass


_TOO_BIG = (
    f"document too large or too deep (over {MAX_NODES} nodes or {MAX_DEPTH} levels,"
    " anchors expanded)"
)


_TAGS = {"str", "int", "float", "bool", "null", "map", "seq", "merge", "timestamp"}
"""Standard YAML tags a design may use (implicitly or as ``!!int`` and friends)."""


def _tag_problem(node: yaml.Node) -> str | None:
    tag = node.tag or ""
    if tag.startswith("tag:yaml.org,2002:") and tag.rsplit(":", 1)[-1] in _TAGS:
        return None
    shown = "!!" + tag.removeprefix("tag:yaml.org,2002:") if tag.startswith("tag:") else tag
    return f"the YAML tag {shown} is not allowed: a design is plain data (no tags)"


class _Loader(yaml.SafeLoader):
    """SafeLoader whose value errors (``!!int abc``, huge dates) carry the node's position,
    and whose composer stops at ``MAX_DEPTH`` levels (``[[[...]]]`` 20 000 deep would
    otherwise exhaust Python's recursion before ``_walk`` could locate it)."""

    _depth = 0

    def compose_node(self, parent: yaml.Node | None, index: Any) -> yaml.Node | None:
        self._depth += 1
        try:
            if self._depth > MAX_DEPTH + 1:
                raise _TooBig(*_mark(self.peek_event()))
            return super().compose_node(parent, index)  # type: ignore[misc]
        finally:
            self._depth -= 1

    def construct_object(self, node: yaml.Node, deep: bool = False) -> Any:
        try:
            return super().construct_object(node, deep=deep)
        except (ValueError, OverflowError, TypeError) as error:
            raise yaml.constructor.ConstructorError(
                None, None, f"unusable value: {error}", node.start_mark
            ) from None


def _walk(node: yaml.Node, path: Path, pos: Positions, problems: list[Problem], src: str) -> None:
    if len(pos.values) >= MAX_NODES or len(path) > MAX_DEPTH:
        raise _TooBig(*_mark(node))
    pos.values[path] = _mark(node)
    bad_tag = _tag_problem(node)
    if bad_tag is not None:
        problems.append(Problem(src, _dotted(path), bad_tag, *_mark(node)))
        return
    if isinstance(node, yaml.MappingNode):
        seen: set[Any] = set()
        for key_node, value_node in node.value:
            if not isinstance(key_node, yaml.ScalarNode):
                line, col = _mark(key_node)
                problems.append(
                    Problem(
                        src,
                        _dotted(path),
                        "a complex key (a list or mapping used as a key, `? ...`) is not"
                        " allowed: keys are plain names",
                        line,
                        col,
                    )
                )
                continue
            key = key_node.value
            child = (*path, key)
            if key in seen:
                line, col = _mark(key_node)
                problems.append(
                    Problem(
                        src, _dotted(child), "duplicate key (the later value would win)", line, col
                    )
                )
            seen.add(key)
            pos.keys[child] = _mark(key_node)
            _walk(value_node, child, pos, problems, src)
    elif isinstance(node, yaml.SequenceNode):
        for index, item in enumerate(node.value):
            _walk(item, (*path, index), pos, problems, src)


def _dotted(path: Path) -> str:
    out = ""
    for part in path:
        out += f"[{part}]" if isinstance(part, int) else (f".{part}" if out else str(part))
    return out


def _line_col(text: str, position: int) -> tuple[int, int]:
    before = text[:position]
    return before.count("\n") + 1, position - (before.rfind("\n") + 1) + 1


def _marked(error: yaml.MarkedYAMLError, source: str) -> Problem:
    """One located line for a scanner, parser or constructor error."""
    mark = error.problem_mark or error.context_mark
    line = mark.line + 1 if mark else None
    col = mark.column + 1 if mark else None
    words = [w for w in (error.context, error.problem) if w]
    text = " ".join(": ".join(words).split()) or "unreadable"
    if "could not determine a constructor" in text:
        text = "a YAML tag is not allowed here: a design is plain data (no tags)"
    syntax = isinstance(error, (yaml.scanner.ScannerError, yaml.parser.ParserError))
    kind = "YAML syntax error" if syntax else "YAML error"
    return Problem(source, "", f"{kind}: {text}", line, col)


_LAST: list[tuple[str, str, Any, Positions]] = []  # the last (text, source) read, parsed


def read_yaml(text: str, source: str) -> tuple[Any, Positions]:
    """Parse ``text``; return (data, positions).

    The last document read is kept, keyed by its text and source (issue 24: a command
    reads a design up to three times: the radial dispatch, the loader, the location
    of later problems; pure-Python YAML of a 3000-tube design is 0.3 s a read); the
    data returned is always a fresh copy.

    Raises:
        DesignError: YAML syntax errors (with line), duplicate keys, anchors
            that expand into huge documents, or an empty document.
    """
    for known, known_source, data, positions in _LAST:
        if known == text and known_source == source:
            return copy.deepcopy(data), positions
    data, positions = _read_yaml(text, source)
    _LAST[:] = [(text, source, copy.deepcopy(data), positions)]
    return data, positions


def _read_yaml(text: str, source: str) -> tuple[Any, Positions]:
    if len(text) > MAX_BYTES:
        raise DesignError([Problem(source, "", f"file is larger than {MAX_BYTES} bytes")])
    try:
        loader = _Loader(text)
        node = loader.get_single_node()
    except _TooBig as where:
        raise DesignError([Problem(source, "", _TOO_BIG, *where.args)]) from None
    except yaml.MarkedYAMLError as error:
        raise DesignError([_marked(error, source)]) from None
    except yaml.reader.ReaderError as error:
        line, col = _line_col(text, error.position)
        code = error.character if isinstance(error.character, int) else ord(error.character)
        message = f"not readable as YAML: the control character U+{code:04X} is not allowed"
        raise DesignError([Problem(source, "", message, line, col)]) from None
    except (yaml.YAMLError, ValueError, RecursionError) as error:
        message = f"not readable as YAML: {' '.join(str(error).split())}"
        raise DesignError([Problem(source, "", message)]) from None
    if node is None:
        raise DesignError([Problem(source, "", "the file is empty; start from `tubenet init`")])
    positions = Positions()
    problems: list[Problem] = []
    try:
        _walk(node, (), positions, problems, source)
    except _TooBig as where:
        raise DesignError([Problem(source, "", _TOO_BIG, *where.args)]) from None
    if problems:
        raise DesignError(problems)
    try:
        data = loader.construct_document(node)  # the same node tree: parsed once
    except yaml.MarkedYAMLError as error:
        raise DesignError([_marked(error, source)]) from None
    except (yaml.YAMLError, ValueError, RecursionError) as error:
        message = f"not readable as YAML: {' '.join(str(error).split())}"
        raise DesignError([Problem(source, "", message)]) from None
    finally:
        loader.dispose()
    return data, positions


dotted = _dotted
