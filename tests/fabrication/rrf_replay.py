"""A small model of RepRapFirmware running a tubenet job or macro, for trap tests.

It follows what RRF does (tags 3.3 and 3.5.0; see ``rrf_dialect``) for the
commands tubenet writes, and no more:

- heater: ``mode`` ``off`` or ``active`` and a set-point. A selected tool
  (``config.g``'s ``T0``) starts with its heater active at the tool's
  set-point (``Tool::Activate``); ``M568 S`` stores the tool's set-point and,
  when the tool is selected or no tool is, the heater's, which heats at once
  if the heater is active (``Heater::SetTemperature``: ``mode >
  suspended``); ``M568 A0``/``A2`` switch off / on at the tool's set-point;
  a set-point at or above the heater limit is refused (the old one stays);
  ``M568 S`` is skipped while simulating (``SetOrReportOffsets``);
- position: machine coordinates, ``G92`` redefines them, ``G10 L2`` clears
  and ``G10 L20`` sets the G54 offset (machine = user + offset), ``G28``
  homes to ``home``, ``G1`` absolute in user coordinates, ``G1 R1`` relative
  to restore point 1; a target outside ``move.axes[].min/max`` is recorded
  (RRF would clamp or refuse it);
- meta commands: ``if`` blocks by indentation, conditions and ``abort``
  messages evaluated on the model's object model; ``global``/``set``;
- the operator: ``M291`` boxes are answered OK, or Cancel at prompt
  ``cancel_at`` (0-based); a box with jog controls moves the tip to ``jog_to``
  (physical mm) first.

The *physical* frame is the bed's real one: ``physical = machine + shift``,
``shift`` changed only by ``G92`` (a by-hand job starts at ``start``).
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field

__all__ = ["Replay", "replay"]

_WORD = re.compile(r"([A-Z])(\"(?:[^\"]|\"\")*\"|[-+]?[\d.]+)")
_OM = re.compile(
    r"move\.axes\[(\d)\]\.(machinePosition|min|max)|tools\[(\d+)\]\.active\[0\]"
    r"|heat\.heaters\[tools\[(\d+)\]\.heaters\[0\]\]\.state|state\.status"
    r"|exists\(global\.(\w+)\)|global\.(\w+)"
)


@dataclass
class Replay:
    """Everything the model saw; see the module docstring for the inputs."""

    limits: tuple[tuple[float, float], ...] = ((0, 800), (0, 750), (0, 200))
    selected: bool = True
    tool_setpoint: float = 0.0
    heater_on: bool = False
    heater_limit: float = 500.0
    shared: bool = False  # another selected tool uses the heater: A0 leaves it on
    status: str = "processing"
    start: tuple[float, float, float] = (123.0, 45.0, 0.0)
    home: tuple[float, float, float] = (0.0, 0.0, 150.0)
    jog_to: tuple[float, float, float] = (151.5, 82.25, 7.5)
    cancel_at: int | None = None
    globals: dict[str, object] = field(default_factory=dict)
    restore: tuple[float, float, float] | None = None
    # results
    machine: list[float] = field(default_factory=list)
    shift: list[float] = field(default_factory=lambda: [0.0, 0.0, 0.0])
    offset: list[float] = field(default_factory=lambda: [0.0, 0.0, 0.0])
    heater_setpoint: float = 0.0
    events: list[tuple[str, object]] = field(default_factory=list)
    moves: list[tuple[float, float, float]] = field(default_factory=list)
    outside: list[str] = field(default_factory=list)
    aborted: str | None = None
    cancelled: bool = False
    prompts: int = 0

    @property
    def hot(self) -> bool:
        """The iron is being heated (an active heater at a set-point above 40 C)."""
        return self.heater_on and self.heater_setpoint > 40

    def physical(self) -> tuple[float, float, float]:
        """Where the tip really is, mm."""
        return tuple(m + s for m, s in zip(self.machine, self.shift, strict=True))  # type: ignore[return-value]

    # -- object model ---------------------------------------------------------------
    def _om(self, m: re.Match) -> str:
        if m[1] is not None:
            i = int(m[1])
            value = {
                "machinePosition": self.machine[i],
                "min": self.limits[i][0],
                "max": self.limits[i][1],
            }[m[2]]
            return repr(float(value))
        if m[3] is not None:
            return repr(float(self.tool_setpoint))
        if m[4] is not None:
            return repr("active" if self.heater_on else "off")
        if m[0] == "state.status":
            return repr(self.status)
        if m[5] is not None:
            return repr(m[5] in self.globals)
        return repr(self.globals[m[6]])

    def evaluate(self, expr: str) -> object:
        """An RRF expression of the kinds tubenet writes, on this model."""
        parts = _split_concat(expr)
        if len(parts) > 1:
            return "".join(_text(self.evaluate(p)) for p in parts)
        py = _OM.sub(self._om, expr.strip())
        py = py.replace("||", " or ").replace("&&", " and ")
        py = re.sub(r"!(?!=)", " not ", py)
        py = re.sub(r"\bfalse\b", "False", re.sub(r"\btrue\b", "True", py))
        return eval(py, {"__builtins__": {}}, {})  # noqa: S307 - our own generated text

    # -- commands -------------------------------------------------------------------
    def _m568(self, w: dict[str, str]) -> None:
        if "S" in w and self.status != "simulating":
            t = float(w["S"])
            if t >= self.heater_limit:
                self.events.append(("refused", t))
            else:
                self.tool_setpoint = t  # our tool is the current one, or none is: the heater's too
                self.heater_setpoint = t
        if w.get("A") == "0" and not self.shared:  # HeatersToOff skips a shared heater
            self.heater_on = False
        elif w.get("A") == "2":
            self.heater_on, self.heater_setpoint = True, self.tool_setpoint

    def _g1(self, w: dict[str, str]) -> None:
        target = list(self.machine)
        for i, axis in enumerate("XYZ"):
            if axis in w:
                v = float(w[axis])
                if "R" in w:
                    assert self.restore is not None, "G1 R1 without a restore point"
                    target[i] = self.restore[i] + v + self.offset[i]
                else:
                    target[i] = v + self.offset[i]
        for i, axis in enumerate("XYZ"):
            lo, hi = self.limits[i]
            if not lo - 1e-9 <= target[i] <= hi + 1e-9:
                self.outside.append(f"{axis}{target[i]:.3f} outside {lo}..{hi}")
        self.machine = target
        self.moves.append(self.physical())
        self.events.append(("move", (self.physical(), self.hot)))

    def command(self, line: str) -> None:
        """Run one (non-meta) command line."""
        code = line.split(";")[0].strip()
        if not code:
            return
        head, _, rest = code.partition(" ")
        w = {m[1]: m[2] for m in _WORD.finditer(rest)}
        if head == "G1":
            self._g1(w)
        elif head == "G92":
            for i, axis in enumerate("XYZ"):
                if axis in w:
                    phys = self.machine[i] + self.shift[i]
                    self.machine[i] = float(w[axis]) + self.offset[i]
                    self.shift[i] = phys - self.machine[i]
        elif head == "G10" and w.get("L") == "2":
            self.offset = [float(w.get(a, 0.0)) for a in "XYZ"]
        elif head == "G10" and w.get("L") == "20":
            for i, axis in enumerate("XYZ"):
                if axis in w:
                    self.offset[i] = self.machine[i] - float(w[axis])
        elif head == "G28":
            self.events.append(("home", tuple(self.offset)))
            self.machine, self.shift = list(self.home), [0.0, 0.0, 0.0]
        elif head == "M568":
            self._m568(w)
        elif head == "M116":
            self.events.append(("wait", self.hot))
        elif head == "M291":
            if any(k in w for k in "XYZ"):
                self.machine = [p - s for p, s in zip(self.jog_to, self.shift, strict=True)]
            self.events.append(("prompt", (w.get("S"), self.hot, self.physical())))
            if self.cancel_at == self.prompts and w.get("S") == "3":
                self.cancelled = True
            self.prompts += 1


def _split_concat(expr: str) -> list[str]:
    """``a ^ b ^ c`` at the top level (outside quotes and brackets)."""
    parts, depth, quoted, cur = [], 0, False, ""
    for ch in expr:
        if ch == '"':
            quoted = not quoted
        elif not quoted and ch in "([":
            depth += 1
        elif not quoted and ch in ")]":
            depth -= 1
        if ch == "^" and not quoted and depth == 0:
            parts.append(cur)
            cur = ""
        else:
            cur += ch
    return [*parts, cur]


def _text(value: object) -> str:
    if isinstance(value, float):
        return f"{value:g}"
    return str(value)


def replay(text: str, model: Replay | None = None) -> Replay:
    """Run ``text`` (a job or a macro) on ``model`` (a default one if None)."""
    r = model or Replay()
    if not r.machine:
        r.machine = list(r.start)
    r.heater_on = r.heater_on or r.selected  # config.g's T0: Tool::Activate, heater active
    r.heater_setpoint = r.tool_setpoint if r.heater_on else 0.0
    skip_deeper: int | None = None  # indentation under a false ``if``
    for raw in text.splitlines():
        if not raw.strip() or raw.lstrip().startswith(";"):
            continue
        indent = len(raw) - len(raw.lstrip())
        if skip_deeper is not None:
            if indent > skip_deeper:
                continue
            skip_deeper = None
        line = raw.strip().split(" ;")[0]
        if line.startswith("if "):
            if not r.evaluate(line[3:]):
                skip_deeper = indent
            continue
        if line.startswith("abort"):
            r.aborted = _text(r.evaluate(line[5:].strip()))
            r.events.append(("abort", (r.aborted, r.hot, r.physical())))
            break
        if line.startswith("global "):
            name, _, expr = line[7:].partition("=")
            r.globals[name.strip()] = r.evaluate(expr)
            continue
        if line.startswith("set global."):
            name, _, expr = line[11:].partition("=")
            r.globals[name.strip()] = r.evaluate(expr)
            continue
        r.command(line)
        if r.cancelled:
            break
    return r
