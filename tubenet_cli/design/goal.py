"""A goal: a design file with free parameters, and the designs it stands for.

``read_goal`` parses the file once and finds its free parameters
(``tubenet_cli.design.free``); ``goal_design`` substitutes candidate values
and runs the same strict loader as every design (schema, resolve, checks),
so a candidate is valid exactly when the design file written with those
values would be; ``solved_text`` is that file.
"""

from __future__ import annotations

import os
from dataclasses import dataclass
from typing import Any

from tubenet_cli.design.errors import DesignError, Problem
from tubenet_cli.design.free import FreeParameter, find_free, replace_in_text, substitute
from tubenet_cli.design.layout import Design
from tubenet_cli.design.loader import _read, load_design_data
from tubenet_cli.design.yaml_source import Positions, read_yaml

__all__ = ["Goal", "read_goal", "read_goal_text", "goal_design", "solved_text", "default_values"]


@dataclass(frozen=True)
class Goal:
    """A parsed goal file.

    Attributes:
        source: path as given.
        text: the file's text.
        data: the parsed YAML.
        positions: key path -> (line, column).
        free: its free parameters, in file order (empty for a plain design).
    """

    source: str
    text: str
    data: Any
    positions: Positions
    free: tuple[FreeParameter, ...]


def read_goal_text(text: str, source: str = "<string>") -> Goal:
    """Parse a goal (or a design) from text.

    Raises:
        DesignError: YAML errors, misplaced or malformed free parameters.
    """
    data, pos = read_yaml(text, source)
    free, problems = find_free(data, pos, source)
    if problems:
        raise DesignError(problems)
    return Goal(source, text, data, pos, free)


def read_goal(path: str | os.PathLike[str]) -> Goal:
    """Read and parse a goal file (see :func:`read_goal_text`)."""
    source = os.fspath(path)
    return read_goal_text(_read(source), source)


def default_values(goal: Goal) -> list[Any]:
    """A representative value of every free parameter: mid-range, or the first choice (SI)."""
    out: list[Any] = []
    for p in goal.free:
        if p.mode == "choose":
            out.append(p.choices[0])
        elif p.kind == "integer":
            assert p.low is not None and p.high is not None
            out.append(int((p.low + p.high) // 2))
        else:
            assert p.low is not None and p.high is not None
            out.append(0.5 * (p.low + p.high))
    return out


def goal_design(goal: Goal, values: list[Any]) -> tuple[Design, list[Problem]]:
    """The design with every free parameter set (SI values or choices), strictly loaded.

    Raises:
        DesignError: the candidate is not a valid design (errors located in the goal).
    """
    data = substitute(goal.data, goal.free, values)
    return load_design_data(data, goal.positions, goal.source)


def solved_text(goal: Goal, values: list[Any], header: str = "") -> str:
    """The goal's text with the values written in (comments kept), after ``header``.

    A leading ``# yaml-language-server`` line stays the first line.
    """
    text = replace_in_text(goal.text, goal.free, values)
    first, sep, rest = text.partition("\n")
    if first.startswith("# yaml-language-server"):
        return first + sep + header + rest
    return header + text
