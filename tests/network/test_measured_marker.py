"""``prediction_report.measured_marker``: a state at a time, what
``validity.with_measured_sheets`` makes of the whole prediction (a notice met again in
another state marked as before)."""

from __future__ import annotations

import dataclasses
import math

from tests.network.test_row_text import ROOT, STATES
from tubenet_cli.design.loader import load_design
from tubenet_cli.network import prediction_report as report
from tubenet_cli.network import validity
from tubenet_cli.network.predict import NetworkPrediction
from tubenet_cli.notices import CLOSED, SLENDER, Notice


def test_the_marks_are_with_measured_sheets_s(monkeypatch):
    design = load_design(ROOT / "designs" / "grab-release.yaml")
    monkeypatch.setattr(validity, "measured_faces", lambda design: frozenset({"recto"}))
    recto = Notice(SLENDER, tubes=(0,), sheet="recto", threshold=1e4)
    verso = Notice(SLENDER, tubes=(1,), sheet="verso", threshold=1e4, measured=True)
    other = Notice(CLOSED, tubes=(1,), threshold=1e5)
    kinds = [(recto, other), (), (verso,), (other,), (recto, verso)]
    states = tuple(
        dataclasses.replace(s, warnings=kinds[k % len(kinds)]) for k, s in enumerate(STATES[:45])
    )
    mark = report.measured_marker(design)
    marked = [mark(s) for s in states]
    prediction = NetworkPrediction("x", (), states, (), math.inf, ())
    whole = validity.with_measured_sheets(prediction, design).states
    assert [m.warnings for m in marked] == [w.warnings for w in whole]
    assert marked[0].warnings[0].measured and not marked[2].warnings[0].measured
    assert marked[1] is states[1] and marked[3] is states[3]  # nothing to mark: itself
    assert marked[0].warnings[0] is marked[4].warnings[0]  # met again: the same copy
    assert marked[0].warnings[1] is other
