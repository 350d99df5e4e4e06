"""``prediction_report.row_text``: a pressure's JSON row written from the state, without
its dicts, must be the text ``json.dumps(indent=2)`` gives for ``pressure_row`` there."""

from __future__ import annotations

import dataclasses
import json
import math
from pathlib import Path

import numpy as np
import pytest

from tests.factories import MM, make_design, make_tubes
from tubenet_cli.design.loader import load_design
from tubenet_cli.json_text import value_text
from tubenet_cli.mechanics.roll_up import roll_up
from tubenet_cli.network import prediction_report as report
from tubenet_cli.network.predict import predict_network
from tubenet_cli.notices import CLOSED, Notice

ROOT = Path(__file__).resolve().parents[2]
SWEEP = tuple(5e3 * (80.0 ** (k / 11)) for k in range(12))  # 5 -> 400 kPa, log


def _reference(state) -> str:
    """The row's text cut out of ``json.dumps`` of a document holding it alone."""
    text = json.dumps({"pressures": [report.pressure_row(state)]}, indent=2, ensure_ascii=False)
    head, tail = '{\n  "pressures": [\n    ', "\n  ]\n}"
    assert text.startswith(head) and text.endswith(tail)
    return text[len(head) : -len(tail)]


def _states():
    grab = load_design(ROOT / "designs" / "grab-release.yaml")
    helix = load_design(ROOT / "designs" / "helix.yaml")
    five = make_design(
        tubes=make_tubes([15 * MM] * 5, patch_faces=["verso"], patch_b=10e-3), pressures=SWEEP
    )
    one = make_design(tubes=make_tubes([15 * MM]), pressures=SWEEP[:3])
    two = make_design(tubes=make_tubes([15 * MM, 20 * MM]), pressures=SWEEP[:3])
    out = []
    for design in (grab, five, one, two):
        out += roll_up(predict_network(design), design).states  # rolled and not
    out += predict_network(five, SWEEP[::3], contact_model="reduced").states  # no roll-up
    out += predict_network(helix).states
    return out


STATES = _states()


def _odd(state):
    """The same state with values the fast path must not take for granted: infinities,
    NaN, negative zero, None where a number may be missing, numpy scalars."""
    chain = dataclasses.replace(
        state.chain,
        mean_curvature=-0.0,
        end_to_end=math.inf,
        vertices=np.array([[math.nan, 1.0], [-0.0, math.inf], [2.5e-320, -1e300]]),
    )
    tubes = list(state.tubes)
    tubes[0] = dataclasses.replace(tubes[0], p_star=np.float64(3.25), w_eff=math.nan)
    seams = list(state.seams)
    if seams:
        seams[0] = dataclasses.replace(seams[0], stiffness=math.inf, opening_turn=0.1)
    warnings = (*state.warnings, Notice(CLOSED, tubes=(1,), threshold=1e5))
    return dataclasses.replace(
        state, chain=chain, tubes=tuple(tubes), seams=tuple(seams), warnings=warnings
    )


def test_the_states_cover_every_branch():
    rolled = [s for s in STATES if s.self_contact is not None and s.self_contact.rolled]
    assert rolled and any(s.self_contact.contacts for s in rolled)
    assert any(s.self_contact is not None and not s.self_contact.rolled for s in STATES)
    assert any(s.self_contact is None for s in STATES)
    assert any(s.helices for s in STATES)
    assert any(not s.seams for s in STATES)  # one tube: no seams, no maximum curvature
    assert any(any(m.opening_turn is not None for m in s.seams) for s in STATES)
    assert any(s.seams and all(m.opening_turn is None for m in s.seams) for s in STATES)
    assert any(len(s.warnings) > 1 for s in STATES)


@pytest.mark.parametrize("index", range(len(STATES)))
def test_row_text_is_the_encoded_row(index):
    state = STATES[index]
    assert report.row_text(state) == _reference(state)
    assert report.row_text(state) == value_text(report.pressure_row(state), 2)


@pytest.mark.parametrize("index", [0, 5, len(STATES) // 2, len(STATES) - 1])
def test_row_text_of_odd_values(index):
    state = _odd(STATES[index])
    assert "NaN" in _reference(state) and "Infinity" in _reference(state)
    assert report.row_text(state) == _reference(state)
    assert report.row_text(state) == report.row_text(state)  # the notices' cache: the same


def test_equal_notices_of_other_number_types_are_written_as_their_own():
    state = STATES[0]
    whole = dataclasses.replace(state, warnings=(Notice(CLOSED, tubes=(1,), threshold=200),))
    real = dataclasses.replace(state, warnings=(Notice(CLOSED, tubes=(1,), threshold=200.0),))
    assert whole.warnings == real.warnings  # equal notices ...
    assert report.row_text(whole) == _reference(whole)  # ... "threshold": 200
    assert report.row_text(real) == _reference(real)  # ... "threshold": 200.0
    assert report.row_text(whole) != report.row_text(real)


def test_iter_rows_is_the_list_of_rows():
    for states in (STATES, STATES[:1], []):
        text = "".join(report.iter_rows(states))
        rows = [report.pressure_row(s) for s in states]
        assert text == value_text(rows, 1)
        assert '{\n  "pressures": ' + text + "\n}" == json.dumps({"pressures": rows}, indent=2)
