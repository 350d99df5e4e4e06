"""The prediction's per-pressure objects carry no instance dict (issue 24: a 100 000-pressure
sweep holds about 20 of them a pressure), and replacing their fields still works."""

from __future__ import annotations

import dataclasses
from pathlib import Path

from tubenet_cli.design import load_design
from tubenet_cli.mechanics.roll_up import roll_up
from tubenet_cli.network.predict import predict_network

DESIGNS = Path(__file__).resolve().parents[2] / "designs"


def test_every_object_of_a_rolled_state_is_slotted():
    design = load_design(DESIGNS / "grab-release.yaml")
    prediction = roll_up(predict_network(design, [60e3, 400e3]), design)
    state = prediction.states[-1]
    sc = state.self_contact
    assert sc is not None and sc.rolled and sc.contacts
    objects = [state, state.chain, sc, sc.unrolled, *state.tubes, *state.seams, *sc.contacts]
    objects += list(state.warnings)
    for obj in objects:
        assert not hasattr(obj, "__dict__"), type(obj).__name__
    tube = state.tubes[1]
    changed = dataclasses.replace(tube, phi_top=0.5)
    assert changed.phi_top == 0.5 and not hasattr(changed, "__dict__")
    assert dataclasses.replace(changed, phi_top=tube.phi_top) == tube
    top = state.tubes[0]  # a state made past first contact keeps its junction fields
    assert (top.w_eff_used, top.phi_top) != (top.w_eff, top.phi)
