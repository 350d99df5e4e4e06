"""``row_csv.csv_text``: a pressure's CSV lines written from a template per shape
(``_CSV_ROWS``) must be what ``csv.DictWriter`` writes for the records of its
``pressure_row``, the way ``iter_csv`` wrote them before (the reference below), for every
state and every change of a field the template is keyed by."""

from __future__ import annotations

import csv
import dataclasses
import io
import math

import numpy as np
import pytest

from tests.network.test_row_caches import CHANGES
from tests.network.test_row_text import STATES
from tubenet_cli.network import prediction_report, row_text
from tubenet_cli.network import row_csv as report


def _reference(states) -> str:
    """The CSV text of ``states`` as ``iter_csv`` wrote it from the rows' dicts."""
    out = io.StringIO()
    writer = None
    for state in states:
        entry = report.pressure_row(state)
        net = {k: v for k, v in entry["network"].items() if k != "centre_line_mm"}
        line = entry["network"]["centre_line_mm"]
        for i, row in enumerate(entry["tubes"]):
            edges = {
                "edge_u0_mm": line[i][0],
                "edge_z0_mm": line[i][1],
                "edge_u1_mm": line[i + 1][0],
                "edge_z1_mm": line[i + 1][1],
            }
            own = {(f"tube_{k}" if k in net else k): v for k, v in row.items()}
            record = {"pressure_kpa": entry["pressure_kpa"], **own, **edges, **net}
            if writer is None:
                writer = csv.DictWriter(out, fieldnames=list(record), lineterminator="\n")
                writer.writeheader()
            writer.writerow({k: ("" if v is None else v) for k, v in record.items()})
    return out.getvalue()


def _lines(state) -> str:
    """The reference's lines of one state (its header cut off)."""
    return _reference([state]).split("\n", 1)[1]


def test_the_header_is_the_records_keys():
    assert report.CSV_HEADER == _reference(STATES[:1]).split("\n", 1)[0] + "\n"


@pytest.mark.parametrize("index", range(len(STATES)))
def test_csv_text_is_the_written_records(index):
    state = STATES[index]
    assert report._fast_csv(state) is not None  # an ordinary state: the fast path
    assert report.csv_text(state) == _lines(state)
    assert report._general_csv(state) == _lines(state)


def test_iter_csv_is_the_written_records():
    for states in (STATES, STATES[:1], []):
        assert "".join(prediction_report.iter_csv(states)) == _reference(states)


def _odd(state):
    """The state with NaN, infinities, -0.0 and a numpy scalar (its centre line's points
    as many: each tube has its edges)."""
    vertices = np.array(state.chain.vertices, dtype=float)
    vertices[0, 0], vertices[1, 1], vertices[-1, 0] = math.nan, math.inf, -0.0
    chain = dataclasses.replace(state.chain, vertices=vertices, end_to_end=math.inf)
    tubes = list(state.tubes)
    tubes[0] = dataclasses.replace(tubes[0], p_star=np.float64(3.25), w_eff=math.nan)
    return dataclasses.replace(state, chain=chain, tubes=tuple(tubes))


@pytest.mark.parametrize("index", [0, 5, len(STATES) // 2, len(STATES) - 1])
def test_odd_values_are_written_as_before(index):
    state = _odd(STATES[index])
    assert report._fast_csv(state) is None  # NaN, infinities: the general path
    assert report.csv_text(state) == _lines(state)
    assert "nan" in _lines(state) or "inf" in _lines(state)


CSV_CHANGES = [c for c in CHANGES if c[0].split()[0] in ("tube", "zone", "curl", "regime")] + [
    c
    for c in CHANGES
    if c[0] in ("in contact", "closes", "radius null")  # seams: not in CSV
]


@pytest.mark.parametrize("name, base, changed", CSV_CHANGES, ids=[c[0] for c in CSV_CHANGES])
def test_a_change_of_a_keyed_field_changes_the_lines(name, base, changed):
    before = report.csv_text(base)
    assert before == _lines(base)
    after = report.csv_text(changed)
    assert after == _lines(changed)
    assert after != before
    assert report._fast_csv(changed) is not None
    assert report.csv_text(base) == before


def test_a_zone_the_writer_quotes():
    state = STATES[0]
    tubes = (dataclasses.replace(state.tubes[0], zone='arm, "left"\n100%'), *state.tubes[1:])
    changed = dataclasses.replace(state, tubes=tubes)
    assert '"arm, ""left""\n100%"' in report.csv_text(changed)
    assert report.csv_text(changed) == _lines(changed)


def test_negative_zero_and_numpy_scalars():
    state = STATES[3]
    tubes = list(state.tubes)
    tubes[0] = dataclasses.replace(tubes[0], kappa0=-0.0, curl=1)
    changed = dataclasses.replace(state, tubes=tuple(tubes))
    assert ",-0.0," in _lines(changed)
    assert report.csv_text(changed) == _lines(changed)
    tubes[0] = dataclasses.replace(tubes[0], p_star=np.float64(3.25), w_eff=math.nan)
    odd = dataclasses.replace(state, tubes=tuple(tubes))
    assert report.csv_text(odd) == _lines(odd)


def test_the_templates_are_bounded(monkeypatch):
    monkeypatch.setattr(report, "_CSV_ROWS", report._Templates())
    monkeypatch.setattr(row_text, "_LIMIT", 2)  # the bound of every _Templates
    state = STATES[0]
    for k in range(5):
        tubes = (dataclasses.replace(state.tubes[0], zone=f"zone {k}"), *state.tubes[1:])
        changed = dataclasses.replace(state, tubes=tubes)
        assert report.csv_text(changed) == _lines(changed)
        assert len(report._CSV_ROWS.made) <= 2
