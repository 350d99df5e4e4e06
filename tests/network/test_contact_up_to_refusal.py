"""``contact_up_to`` below the highest pressure asked is refused, with the reason."""

from __future__ import annotations

import pytest

from tests.network.test_predict import p_of, r10_design
from tubenet_cli.network.predict import predict_network


def test_a_contact_search_below_the_pressures_is_refused():
    design = r10_design(n=2)
    top = p_of(300.0)
    with pytest.raises(ValueError, match="^contact_up_to is below the highest pressure asked$"):
        predict_network(design, [p_of(10.0), top], contact_up_to=0.999 * top)
    equal = predict_network(design, [top], opening=False, contact_up_to=top)  # at the top: fine
    assert equal.pressures == (top,)
