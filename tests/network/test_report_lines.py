"""Contact lines grouped over identical seams; CSV lines end in a bare newline."""

from __future__ import annotations

from tests.factories import MM, make_design, make_tubes
from tubenet_cli.network.predict import predict_network
from tubenet_cli.network.prediction_report import cell, contact_lines, to_csv


def test_identical_seams_share_one_contact_line():
    """Four identical tubes: seams 1-3 touch at one pressure, reported once as 'seams 1-3'."""
    tubes = make_tubes([15 * MM] * 4, patch_faces=["verso"], patch_b=10e-3)
    prediction = predict_network(make_design(tubes=tubes, pressures=(30e3,)), opening=False)
    pressures = {c.pressure for c in prediction.contacts}
    assert len(prediction.contacts) == 3 and len(pressures) == 1 and None not in pressures
    (line,) = contact_lines(prediction)
    (p,) = pressures
    assert line.startswith(f"seams 1-3: neighbours first touch at {cell(p / 1e3)} kPa (P* = ")


def test_csv_lines_end_in_a_bare_newline():
    tubes = make_tubes([15 * MM] * 2, patch_faces=["verso"], patch_b=10e-3)
    text = to_csv(predict_network(make_design(tubes=tubes, pressures=(30e3,)), contact=False))
    assert "\r" not in text and text.endswith("\n")
    assert len(text.splitlines()) == 1 + 2  # header, one row per tube
