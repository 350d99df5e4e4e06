import pytest
from hypothesis import given
from hypothesis import strategies as st

from tubenet_cli.design.laminate import laminate_stiffness


def plate_stiffness(youngs_modulus: float, poisson_ratio: float, thickness: float) -> float:
    """B = E t^3 / (12 (1 - nu^2)), N*m (E in Pa, t in m): a plate's bending stiffness."""
    return youngs_modulus * thickness**3 / (12.0 * (1.0 - poisson_ratio**2))


def test_single_layer_is_plate():
    e, t = 4e9 / (1 - 0.38**2), 100e-6
    assert laminate_stiffness([(e, t)]) == pytest.approx(plate_stiffness(4e9, 0.38, 100e-6))


def test_two_identical_layers_are_one_of_double_thickness():
    # bonded halves bend as one plate: B(2t) = 8 B(t)
    e, t = 3e9, 50e-6
    assert laminate_stiffness([(e, t), (e, t)]) == pytest.approx(8 * e * t**3 / 12)


def test_offset_neutral_axis_closed_form():
    # two layers E1 t1, E2 t2: B = sum E_i t_i^3/12 + E1 t1 E2 t2 (t1+t2)^2 / (4 (E1 t1 + E2 t2))
    e1, t1, e2, t2 = 0.6e9, 160e-6, 4.7e9, 100e-6
    parallel_axis = e1 * t1 * e2 * t2 * (t1 + t2) ** 2 / (4 * (e1 * t1 + e2 * t2))
    expected = e1 * t1**3 / 12 + e2 * t2**3 / 12 + parallel_axis
    assert laminate_stiffness([(e1, t1), (e2, t2)]) == pytest.approx(expected, rel=1e-12)


@given(st.floats(1e6, 1e12), st.floats(1e-6, 1e-2), st.floats(1e6, 1e12), st.floats(1e-6, 1e-2))
def test_laminate_stiffer_than_its_layers_and_symmetric(e1, t1, e2, t2):
    b = laminate_stiffness([(e1, t1), (e2, t2)])
    assert b >= max(e1 * t1**3, e2 * t2**3) / 12 * (1 - 1e-12)
    assert b == pytest.approx(laminate_stiffness([(e2, t2), (e1, t1)]), rel=1e-9)
