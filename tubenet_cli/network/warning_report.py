"""A prediction's warnings, each once per run with the pressures where it holds.

``tubenet_cli.network.validity`` emits :class:`~tubenet_cli.notices.Notice`
codes per pressure and for the whole run; this module gathers equal notices
over the pressures and words them (``notices.describe``) for stderr and JSON.
Units: pressures kPa in the output.
"""

from __future__ import annotations

from tubenet_cli.network.predict import NetworkPrediction, PressureState
from tubenet_cli.notices import CODES, Notice, as_dict, describe

__all__ = ["WarningTally", "tally", "run_warnings", "warning_lines", "pressure_span"]


def pressure_span(at: list[float], every: list[float]) -> str:
    """Where a warning holds, in words: 'at every pressure asked (10 to 50 kPa)', 'at 20 to 50 kPa'.

    Args:
        at: the pressures (kPa, ascending) where it holds.
        every: all pressures of the run (kPa, ascending).
    """

    def fmt(x: float) -> str:
        return f"{x:.4g}"

    if at == every:
        if len(every) == 1:
            return f"at {fmt(every[0])} kPa"
        return f"at every pressure asked ({fmt(every[0])} to {fmt(every[-1])} kPa)"
    runs: list[list[float]] = []
    position = {p: i for i, p in enumerate(every)}
    for p in at:
        if runs and position[p] == position[runs[-1][-1]] + 1:
            runs[-1].append(p)
        else:
            runs.append([p])
    parts = [fmt(r[0]) if len(r) == 1 else f"{fmt(r[0])} to {fmt(r[-1])}" for r in runs]
    return f"at {', '.join(parts)} kPa"


class WarningTally:
    """A run's warnings gathered state by state (a sweep streamed: no state is kept).

    ``run_wide``: the warnings of the whole run (``NetworkPrediction.warnings``), which
    hold at every pressure. :meth:`add` each state in the order of the prediction, then
    :meth:`entries` is :func:`run_warnings`.
    """

    def __init__(self, run_wide: tuple[Notice, ...]) -> None:
        self.every: list[float] = []  # every pressure, kPa
        self._wide = set(run_wide)
        # where each notice holds beyond every pressure (run-wide) or at all (the others),
        # in the order first met: the run-wide ones first
        self._where: dict[Notice, list[float]] = {n: [] for n in run_wide}
        self._seen: dict[int, tuple[Notice, list[float]]] = {}  # id -> (notice, _where's)

    def add(self, state: PressureState) -> None:
        """Count the warnings of ``state`` (the next pressure of the run; a notice met
        again, as a sweep's states share them, found by identity)."""
        kpa = state.pressure / 1e3
        self.every.append(kpa)
        seen = self._seen
        for notice in state.warnings:
            known = seen.get(id(notice))
            if known is None or known[0] is not notice:
                if len(seen) >= 4096:
                    seen.clear()
                known = seen[id(notice)] = (notice, self._where.setdefault(notice, []))
            known[1].append(kpa)

    def merge(self, other: WarningTally) -> None:
        """Count the states ``other`` counted, as if added here after these (the next
        pressures of the run: a sweep's next segment, ``cli/sweep_segments.py``; ``other``
        made with the same run-wide warnings)."""
        self.every.extend(other.every)
        for notice, at in other._where.items():
            self._where.setdefault(notice, []).extend(at)

    def __getstate__(self) -> dict:
        """Pickled without the notices met by identity (ids are this process's)."""
        return {**self.__dict__, "_seen": {}}

    def entries(self) -> list[dict]:
        """:func:`run_warnings` of the states added so far."""
        every = self.every
        where = {n: (every + at if n in self._wide else at) for n, at in self._where.items()}

        def order(item: tuple[Notice, list[float]]) -> tuple:
            notice, at = item
            rank = CODES.index(notice.code) if notice.code in CODES else len(CODES)
            return (rank, at[0] if at else 0.0, notice.sheet or "", notice.tubes, notice.seams)

        out = []
        for notice, at in sorted(where.items(), key=order):
            entry = as_dict(notice)
            entry["pressures_kpa"] = at
            span = pressure_span(at, every) if every else "for this design"
            entry["message"] = f"{span}: {describe(notice)}"
            out.append(entry)
        return out

    def lines(self, skip: tuple[str, ...] = ()) -> list[str]:
        """:func:`warning_lines` of the states added so far."""
        return _lines(self.entries(), skip)


def tally(prediction: NetworkPrediction) -> WarningTally:
    """The :class:`WarningTally` of every state of ``prediction``."""
    out = WarningTally(prediction.warnings)
    for state in prediction.states:
        out.add(state)
    return out


def run_warnings(prediction: NetworkPrediction) -> list[dict]:
    """Every warning of the run once: code, fields, ``pressures_kpa`` where it holds, message.

    Run-wide warnings (short tubes, unknown thickness...) hold at every pressure.
    """
    return tally(prediction).entries()


def _lines(entries: list[dict], skip: tuple[str, ...]) -> list[str]:
    return [f"warning [{w['code']}] {w['message']}" for w in entries if w["code"] not in skip]


def warning_lines(prediction: NetworkPrediction, skip: tuple[str, ...] = ()) -> list[str]:
    """One line per warning: ``warning [code] at ...: tubes ..., sheet: what, limit, what to do``.

    Args:
        prediction: the prediction.
        skip: codes already reported elsewhere (the design checks' ``short-tubes``).
    """
    return _lines(run_warnings(prediction), skip)
