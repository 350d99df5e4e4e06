import math

import pytest
from hypothesis import given
from hypothesis import strategies as st

from tubenet_cli.units import QuantityError, parse_quantity


@pytest.mark.parametrize(
    ("text", "kind", "si"),
    [
        ("15 mm", "length", 0.015),
        ("160um", "length", 160e-6),
        ("0.5 in", "length", 0.0127),
        ("1.2 bar", "pressure", 1.2e5),
        ("80 kPa", "pressure", 8e4),
        ("14.5 psi", "pressure", 14.5 * 6894.757293168),
        ("4 mN*m", "bending_stiffness", 4e-3),
        ("4 mN.m", "bending_stiffness", 4e-3),
        ("4 mN m", "bending_stiffness", None),
        ("300 g", "mass", 0.3),
        ("300 mm/min", "speed", 0.005),
        ("30 deg", "angle", math.pi / 6),
        ("0.5 s", "time", 0.5),
        ("450 C", "temperature", 450.0),
        ("723.15 K", "temperature", 450.0),
        ("4 GPa", "modulus", 4e9),
    ],
)
def test_known_quantities(text, kind, si):
    if si is None:
        with pytest.raises(QuantityError):
            parse_quantity(text, kind)
    else:
        assert parse_quantity(text, kind) == pytest.approx(si, rel=1e-12)


@pytest.mark.parametrize("bare", [15, 15.0, "15", " 2.5 "])
def test_bare_number_suggests_unit(bare):
    with pytest.raises(QuantityError, match=r"with its unit, such as '15 mm'"):
        parse_quantity(bare, "length")


@pytest.mark.parametrize("text", ["nan mm", "inf kPa", "1e400 mm", "wide", "", "mm", None, True])
def test_garbage_is_refused(text):
    with pytest.raises(QuantityError):
        parse_quantity(text, "length")


def test_wrong_kind_lists_units():
    with pytest.raises(QuantityError, match="use one of: Pa, kPa"):
        parse_quantity("15 mm", "pressure")


@given(st.floats(min_value=-1e9, max_value=1e9, allow_nan=False))
def test_round_trip_mm(value):
    assert parse_quantity(f"{value!r} mm", "length") == pytest.approx(value * 1e-3, rel=1e-12)


@given(st.text(max_size=30))
def test_never_crashes(text):
    try:
        result = parse_quantity(text, "pressure")
    except QuantityError:
        return
    assert math.isfinite(result)


def test_si_to_display_divides_by_the_whole_number_of_a_small_factor():
    from fractions import Fraction

    from tubenet_cli.units import display, scaled

    # the correctly rounded quotient: the double nearest the exact x / 1000
    for x in (30000.0, 12345.678, 0.1, 64712.34567, 1e-7, 98765.4321e3):
        assert Fraction(scaled(x, 1e-3)) == min(
            (Fraction(x / 1000), Fraction(x * 1e-3)), key=lambda q: abs(q - Fraction(x) / 1000)
        )
    assert scaled(30000.0, 1e-3) == 30.0
    assert any(scaled(x, 1e-3) != x * 1e-3 for x in (12345.678 + k for k in range(50)))
    assert scaled(0.0123, 1e3) == 0.0123 * 1e3  # an exact whole factor multiplies
    assert scaled(1.0, 180 / 3.141592653589793) == 180 / 3.141592653589793
    assert display(None, 1e3) is None and display(float("nan")) is None
    assert display(float("inf"), 1e-3) is None and display(2.5, 1e-3) == 0.0025


def test_the_schemas_kept_quantities_are_the_parsed_ones_and_refusals_are_not_kept():
    """``design.quantities`` keeps each kind's parsed strings (a goal's candidates share
    them): a kept value is parse_quantity's, a refused string is refused every time."""
    from pydantic import TypeAdapter, ValidationError

    from tubenet_cli.design.quantities import Length

    length = TypeAdapter(Length)
    for text in ("15 mm", "0.5 in", "15 mm"):  # the second 15 mm: the kept value
        assert length.validate_python(text) == parse_quantity(text, "length")
    for _ in range(2):
        with pytest.raises(ValidationError, match="unknown unit 'mmm'"):
            length.validate_python("15 mmm")
        with pytest.raises(ValidationError, match="bare number"):
            length.validate_python(15)
