"""Every numeric key of a JSON warning names its unit; the unit-less ones stay for one release."""

from __future__ import annotations

import pytest

from tubenet_cli.notices import CONTACT, SHORT, SLENDER, Notice, as_dict


@pytest.mark.parametrize("code", [SLENDER, CONTACT])
def test_pressure_thresholds_in_kpa(code):
    out = as_dict(Notice(code, tubes=(0,), threshold=18553.5, value=20000.0))
    assert out["threshold_kpa"] == pytest.approx(18.5535) and out["value_kpa"] == 20.0
    assert (out["threshold"], out["value"]) == (18553.5, 20000.0)  # old, in Pa


def test_short_tubes_as_a_length_over_width():
    out = as_dict(Notice(SHORT, tubes=(0, 1), threshold=10.0, value=6.5))
    assert out["threshold_length_over_width"] == 10.0
    assert out["value_length_over_width"] == 6.5
    assert "threshold_kpa" not in out


def test_a_missing_value_gets_no_unit_key():
    out = as_dict(Notice(SLENDER, threshold=1e4))
    assert out["value"] is None and "value_kpa" not in out
