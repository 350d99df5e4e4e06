"""Run warnings in a fixed order: by code (notices.CODES), then by the first pressure."""

from __future__ import annotations

from tests.factories import MM, make_design, make_tubes
from tubenet_cli.network.predict import predict_network
from tubenet_cli.network.warning_report import run_warnings
from tubenet_cli.notices import CODES


def test_codes_come_in_their_order_not_in_order_of_pressure():
    tubes = make_tubes([15 * MM] * 12, patch_faces=["verso"], patch_b=10e-3)
    design = make_design(tubes=tubes, pressures=(5e3, 60e3, 400e3, 2e6))
    warnings = run_warnings(predict_network(design, opening=False))
    codes = [w["code"] for w in warnings]
    assert codes == ["slender-sheet", "tubes-touch", "network-closes"]
    assert codes == sorted(codes, key=CODES.index)
    first = {w["code"]: w["pressures_kpa"][0] for w in warnings}
    assert first["network-closes"] < first["tubes-touch"]  # closes first, listed after


def test_one_code_is_ordered_by_the_first_pressure_where_it_holds():
    tubes = make_tubes([15 * MM] * 3, patch_faces=["recto"], patch_b=10e-3)
    design = make_design(tubes=tubes, pressures=(60e3, 400e3, 2e6, 8e6))
    warnings = run_warnings(predict_network(design, contact=False))
    assert [(w["sheet"], w["pressures_kpa"]) for w in warnings] == [
        ("verso", [60.0, 400.0, 2000.0, 8000.0]),
        ("recto", [8000.0]),  # after verso although "recto" < "verso"
    ]


def test_a_run_without_pressures_words_its_warnings_for_the_design():
    (short,) = run_warnings(predict_network(make_design(n=12, length=100 * MM), []))
    assert short["code"] == "short-tubes" and short["pressures_kpa"] == []
    assert short["message"].startswith("for this design: tubes 0-11: only 6.67 widths long")
