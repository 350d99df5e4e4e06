"""G-code writer: fills the dialect's templates with a toolpath plan.

The writer decides nothing about the machine (that is the dialect's job,
:mod:`tubenet_cli.fabrication.rrf_dialect`) nor about the path (the plan's,
:mod:`tubenet_cli.fabrication.toolpath`). Numbers are written with at most
three decimals (mm, mm/min, s), trailing zeros dropped; output is
deterministic (no dates).
"""

from __future__ import annotations

import io
import math
from typing import TextIO

from tubenet_cli import __version__
from tubenet_cli.design.errors import DesignError, Problem
from tubenet_cli.design.layout import Design, Rig
from tubenet_cli.fabrication.rrf_dialect import RRF, Dialect, quote
from tubenet_cli.fabrication.toolpath import ToolpathPlan

__all__ = ["fmt", "format_duration", "write_gcode", "gcode_text", "check_gcode"]


def fmt(value: float) -> str:
    """``value`` with at most 3 decimals, no trailing zeros, never ``-0``.

    Raises:
        ValueError: for NaN or infinity (never written to a machine).
    """
    if not math.isfinite(value):
        raise ValueError(f"refusing to write a non-finite number: {value!r}")
    text = f"{value:.3f}".rstrip("0").rstrip(".")
    return "0" if text in ("-0", "") else text


def format_duration(seconds: float) -> str:
    """``1 h 02 min 05 s`` style duration."""
    s = int(round(seconds))
    h, m, s = s // 3600, s % 3600 // 60, s % 60
    return f"{h} h {m:02d} min {s:02d} s" if h else f"{m} min {s:02d} s"


def _comment(text: str, limit: int) -> str:
    clean = "".join(c if " " <= c <= "~" else " " for c in text)
    return clean[:limit]


def _fields(design: Design, plan: ToolpathPlan, dialect: Dialect) -> dict[str, str]:
    """Every value a template may use, already formatted (all from ``plan.settings``)."""
    c, rig = plan.settings, design.rig
    f = {
        "version": __version__,
        "dialect": dialect.name,
        "name": design.name,
        "source": design.source,
        "seal_feed": fmt(c.seal_feed),
        "travel_feed": fmt(c.travel_feed),
        "plunge_feed": fmt(c.plunge_feed),
        "temperature": fmt(c.temperature),
        "control": rig.temperature_control,
        "weight": fmt(c.weight),
        "tip": fmt(c.tip),
        "dwell": fmt(c.dwell),
        "passes": str(c.passes),
        "overlap": fmt(c.overlap),
        "lead": fmt(c.lead),
        "seal_z": fmt(c.seal_z),
        "travel_z": fmt(c.travel_z),
        "park_z": fmt(c.park_z),
        "ox": fmt(plan.origin[0]),
        "oy": fmt(plan.origin[1]),
        "bed_x": fmt(c.bed[0]),
        "bed_y": fmt(c.bed[1]),
        "wxmin": fmt(plan.welds[0]),
        "wymin": fmt(plan.welds[1]),
        "wxmax": fmt(plan.welds[2]),
        "wymax": fmt(plan.welds[3]),
        "xmin": fmt(plan.bounds[0]),
        "ymin": fmt(plan.bounds[1]),
        "xmax": fmt(plan.bounds[2]),
        "ymax": fmt(plan.bounds[3]),
        "strokes": str(len(plan.strokes)),
        "seal_length": fmt(round(plan.seal_length, 1)),
        "travel_length": fmt(round(plan.travel_length, 1)),
        "time": format_duration(plan.estimated_time),
        "tool": str(int(rig.tool)),
    }
    f.update(_limit_fields(plan))
    f["zero_text"] = dialect.zero_text[rig.zero].format(**f)
    return f


def _signed(value: float) -> str:
    """`` + 3.5`` / `` - 3.5``: an offset added to an object-model value in an expression."""
    text = fmt(abs(value))
    return (" - " if value < 0 and text != "0" else " + ") + text


def _limit_fields(plan: ToolpathPlan) -> dict[str, str]:
    """``X_lo`` .. ``Z_hi``: the job's extent relative to the zero mark, per axis, signed.

    Every move (leads and the start included) in X and Y; the seal and park
    heights in Z (the zero mark is Z0).
    """
    (x0, y0, x1, y1), (ox, oy), c = plan.bounds, plan.origin, plan.settings
    span = {"X": (x0 - ox, x1 - ox), "Y": (y0 - oy, y1 - oy), "Z": (c.seal_z, c.park_z)}
    out = {}
    for axis, (lo, hi) in span.items():
        out[f"{axis}_lo"], out[f"{axis}_hi"] = _signed(lo), _signed(hi)
    return out


def _messages(dialect: Dialect, fields: dict[str, str]) -> dict[str, str]:
    short = dict(fields, name=fields["name"][:40])
    msgs = {"title": quote(dialect.messages["title"].format(**short))}
    for key, text in dialect.messages.items():
        if key != "title":
            msgs[f"msg_{key}"] = quote(text.format(**short))
    return msgs


def _too_long(design: Design, lines: list[str], limit: int) -> None:
    for n, line in enumerate(lines, start=1):
        if len(line) > limit:
            raise DesignError(
                [
                    Problem(
                        design.source,
                        "name",
                        f"G-code line {n} is longer than {limit} characters (RepRapFirmware"
                        " limit): shorten the design name",
                    )
                ]
            )


def _opening(dialect: Dialect, rig: Rig) -> tuple[str, ...]:
    """Templates before the first move of the plan, in program order (see the dialect)."""
    control = rig.temperature_control
    limits = tuple(t for axis in ("Z", "X", "Y") for t in dialect.limits[axis])
    return (
        *dialect.preamble,
        *dialect.safe[control],
        *dialect.zero[rig.zero],
        *dialect.pin,
        *limits,
        dialect.park,
        *dialect.start[control],
    )


def _closing(dialect: Dialect, rig: Rig) -> tuple[str, ...]:
    """Templates after the last move: park, end block."""
    return (dialect.park, *dialect.end[rig.temperature_control])


def write_gcode(stream: TextIO, design: Design, plan: ToolpathPlan, dialect: Dialect = RRF) -> None:
    """Write the G-code sealing ``plan`` for ``design`` to ``stream``.

    Order: header, preamble, heater off (firmware), zero block (``rig.zero``),
    speed pin, machine-limit check, park, start block
    (``rig.temperature_control``), the plan's moves, park, end block.

    Raises:
        DesignError: the plan has a move below the sealing height, or a
            line would exceed the dialect's limit (nothing is half-valid:
            write to a buffer, see :func:`gcode_text`).
        ValueError: a non-finite number reached the writer.
    """
    fields = _fields(design, plan, dialect)
    fields.update(_messages(dialect, fields))
    rig = design.rig
    seal_z = plan.settings.seal_z
    lines = [_comment(t.format(**fields), dialect.max_line) for t in dialect.header]
    lines += [t.format(**fields) for t in _opening(dialect, rig)]
    moves, templates = plan.moves, dialect.moves
    feeds: dict[float, str] = {}
    for k, m in enumerate(moves):
        if m.z < seal_z - 1e-9:
            raise DesignError(
                [Problem(design.source, "rig.seal_height", f"move {k} goes below the seal height")]
            )
        if m.stroke and m.stroke != moves[k - 1].stroke:
            st = plan.strokes[m.stroke - 1]
            seams = ",".join(str(i) for i in st.seams)
            lines.append(
                _comment(
                    dialect.stroke.format(
                        n=m.stroke,
                        total=len(plan.strokes),
                        seams=seams,
                        length=fmt(round(st.length, 1)),
                        passes=plan.settings.passes,
                    ),
                    dialect.max_line,
                )
            )
        f = feeds.get(m.feed) or feeds.setdefault(m.feed, fmt(m.feed))
        lines.append(
            templates[m.kind].format(x=fmt(m.x), y=fmt(m.y), z=fmt(m.z), f=f, s=fmt(m.seconds))
        )
    lines += [t.format(**fields) for t in _closing(dialect, rig)]
    _too_long(design, lines, dialect.max_line)
    stream.write("\n".join(lines) + "\n")


def gcode_text(design: Design, plan: ToolpathPlan, dialect: Dialect = RRF) -> str:
    """The whole program as one string (nothing is written if this raises)."""
    buffer = io.StringIO()
    write_gcode(buffer, design, plan, dialect)
    return buffer.getvalue()


def _fixed_lines(design: Design, plan: ToolpathPlan, dialect: Dialect) -> list[str]:
    """The lines of :func:`write_gcode` that are neither moves nor stroke comments."""
    fields = _fields(design, plan, dialect)
    fields.update(_messages(dialect, fields))
    blocks = (*_opening(dialect, design.rig), *_closing(dialect, design.rig))
    return [t.format(**fields) for t in blocks]


def check_gcode(design: Design, plan: ToolpathPlan, dialect: Dialect = RRF) -> None:
    """Refuse what :func:`write_gcode` refuses, without formatting every move.

    Same errors, same order: a move below the sealing height (the first one),
    then a line over ``dialect.max_line`` characters. Header and stroke
    comments are cut to the limit by the writer; the other fixed lines are
    formatted as written; a move line is at most its template's literal text
    plus, per field, the width of the largest ``|value|`` with 3 decimals and
    a sign. When that bound does not clear the limit, or a number is not
    finite, the whole text is written to a buffer and its verdict returned.

    Raises:
        DesignError, ValueError: exactly as :func:`write_gcode`.
    """
    fixed = _fixed_lines(design, plan, dialect)  # formats the settings as the writer does
    moves, limit = plan.moves, dialect.max_line
    values = [abs(v) for m in moves for v in (m.x, m.y, m.z, m.feed, m.seconds)]
    if not all(math.isfinite(v) for v in values):
        gcode_text(design, plan, dialect)  # raises ValueError where the writer does
        return
    seal_z = plan.settings.seal_z
    for k, m in enumerate(moves):
        if m.z < seal_z - 1e-9:
            raise DesignError(
                [Problem(design.source, "rig.seal_height", f"move {k} goes below the seal height")]
            )
    width = len(f"{max(values, default=0.0):.3f}") + 1
    kinds = {m.kind for m in moves}
    longest = max(
        (
            len(dialect.moves[kind].format(x="", y="", z="", f="", s=""))
            + width * dialect.moves[kind].count("{")
            for kind in kinds
        ),
        default=0,
    )
    if longest > limit or any(len(line) > limit for line in fixed):
        gcode_text(design, plan, dialect)  # the writer names the first long line
