"""`predict` refuses stiffness outside the model by the warning's code, not its words."""

from __future__ import annotations

import pytest

from tubenet_cli.cli.common import warn_or_refuse
from tubenet_cli.design.errors import Problem
from tubenet_cli.notices import OUTSIDE_MODEL

WORDS = "tube 0: B+/B- = 1500 from the two sheets is beyond the cross-section model's range"


def test_a_coded_warning_is_refused_and_the_same_words_without_the_code_are_not(capsys):
    plain = Problem("d.yaml", "network.tubes", WORDS, 3, 5, "warning")
    warn_or_refuse("d.yaml", [plain], refuse_outside=True)  # no code: a warning
    assert capsys.readouterr().err == f"d.yaml:3:5: warning: network.tubes: {WORDS}\n"
    coded = Problem("d.yaml", "network.tubes", WORDS, 3, 5, "warning", OUTSIDE_MODEL)
    warn_or_refuse("d.yaml", [coded], refuse_outside=False)  # validate: still a warning
    assert "warning:" in capsys.readouterr().err
    with pytest.raises(SystemExit) as stop:
        warn_or_refuse("d.yaml", [plain, coded], refuse_outside=True)
    assert stop.value.code == 1
    err = capsys.readouterr().err.splitlines()
    assert err == [
        f"d.yaml:3:5: warning: network.tubes: {WORDS}",
        f"d.yaml:3:5: network.tubes: {WORDS}",
        "d.yaml: outside the cross-section model; nothing predicted",
    ]


def test_the_loaded_model_range_warnings_carry_the_code():
    from pathlib import Path

    from tubenet_cli.design.loader import load_design_with_warnings

    hostile = Path(__file__).resolve().parent.parent / "hostile" / "ratio-1500.yaml"
    _, warnings = load_design_with_warnings(hostile)
    coded = [w for w in warnings if w.code == OUTSIDE_MODEL]
    assert coded and all("B+/B-" in w.message and w.line is not None for w in coded)
    assert all(w.code is None for w in warnings if w not in coded)
