"""``network.makers``: fast constructors of frozen slotted dataclasses (issue 24), and the
sections the states read (``predict._read_sections``) against ``physics.cross_sections``."""

from __future__ import annotations

import dataclasses
import math

import pytest

from tubenet_cli.network import predict
from tubenet_cli.network.makers import maker
from tubenet_cli.network.predict import PressureState, SeamState, TubeState
from tubenet_cli.physics import cross_sections

TUBE = (3, "main", 12.5, 0.7, 0.6, 0.65, -1, 0.018, 0.004, 71.0, 0.25, "rod-rod", 0.0175, 0.0041)


def test_a_made_state_is_the_dataclass_itself():
    made = maker(TubeState)(*TUBE)
    plain = TubeState(*TUBE)
    assert type(made) is TubeState
    assert made == plain and hash(made) == hash(plain) and repr(made) == repr(plain)
    assert dataclasses.astuple(made) == TUBE
    assert dataclasses.replace(made, phi=0.1) == dataclasses.replace(plain, phi=0.1)
    with pytest.raises(dataclasses.FrozenInstanceError):
        made.phi = 0.0  # type: ignore[misc]
    for state in (made, plain):  # a new attribute: refused alike (a slotted dataclass)
        with pytest.raises(TypeError):
            state.other = 1  # type: ignore[attr-defined]


def test_every_field_is_given_no_default_no_post_init():
    made = maker(TubeState)(*TUBE[:12], math.nan, math.nan)  # as given: no __post_init__
    assert math.isnan(made.w_eff_used)
    assert not math.isnan(TubeState(*TUBE[:12]).w_eff_used)  # the dataclass's own rule
    with pytest.raises(TypeError):
        maker(TubeState)(*TUBE[:12])  # the defaults are not applied
    seam = maker(SeamState)(2, 0.1, 3.0, True, 0.5, 0.2, None)
    assert seam == SeamState(2, 0.1, 3.0, True, 0.5, 0.2, None)


def test_only_frozen_slotted_dataclasses():
    @dataclasses.dataclass(frozen=True)
    class Loose:
        x: float

    @dataclasses.dataclass(slots=True)
    class Open:
        x: float

    for cls in (Loose, Open, predict.NetworkPrediction):
        with pytest.raises(TypeError):
            maker(cls)
    assert maker(PressureState) is not None


def test_the_read_sections_are_cross_sections_fields():
    keys = [(p, r) for r in (1.0, 25.0, 999.0) for p in (1e-3, 0.37, 12.0, 103.5, 9999.0)]
    keys += [(2e4, 25.0), (0.5, 1200.0)]  # outside the table: solved, full sections
    read = predict._read_sections(keys)
    wanted = cross_sections([k[0] for k in keys], [k[1] for k in keys])
    for got, sec in zip(read, wanted, strict=True):
        for name in ("phi", "w_eff", "h_eff", "stiffness", "regime", "source"):
            assert repr(getattr(got, name)) == repr(getattr(sec, name))
    assert {type(s).__name__ for s in read} == {"_Tabled", "CrossSection"}
