"""The states of a sweep made a batch at a time (``predict._states``, issue 24) against the
former code, which made each pressure's alone (kept below as the reference, with the
former one-chain ``chain_shape``): the same states, field by field, to the bit.

The shipped designs cover identical neighbours in contact (grab-release, swept past first
contact), differing neighbours (graded-widths), opposite faces (alternating-lifter),
zones at a pitch angle (helix) and one kind of tube per zone (j-finger, gripper); each
with the rod model with contact and with the reduced model.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Sequence
from pathlib import Path

import pytest

from tests.network.test_chain_shapes import old_chain_shape
from tests.network.test_prediction_stream import _same
from tubenet_cli.design.layout import Design, Tube
from tubenet_cli.design.loader import load_design
from tubenet_cli.network import predict as predict_module
from tubenet_cli.network.chain import ChainShape, helix_figures
from tubenet_cli.network.contact_model import JunctionContact
from tubenet_cli.network.neighbour_contact import SeamContact, junction_phi
from tubenet_cli.network.predict import (
    PressureState,
    SeamState,
    TubeState,
    _prefetch,
    _tube_kind,
    _tube_values,
    predict_stream,
)
from tubenet_cli.network.validity import SheetLimit, pressure_notices

DESIGNS = Path(__file__).resolve().parents[2] / "designs"
chain_shape = old_chain_shape
_TUBE_FIELDS = tuple(f.name for f in dataclasses.fields(TubeState))


# ---- the former code (main at 6d9acc4), the reference ---------------------------------
def _tube_states(tubes: Sequence[Tube], kinds: Sequence[tuple], pressure: float) -> list[TubeState]:
    """The state of every tube at ``pressure``, computed once per kind of tube (issue 24)."""
    values: dict[tuple, tuple] = {}
    out = []
    for tube, kind in zip(tubes, kinds, strict=True):
        found = values.get(kind)
        if found is None:
            found = values[kind] = _tube_values(tube, pressure)
        out.append(TubeState(tube.index, tube.zone, *found))
    return out


def _series(k_a: float, k_b: float) -> float:
    return 1.0 / (1.0 / k_a + 1.0 / k_b) if k_a > 0 and k_b > 0 else 0.0


def _sub_chain(tubes: Sequence[TubeState], widths: Sequence[float]) -> ChainShape:
    turns = [
        a.curl * a.phi_top + b.curl * b.phi_bottom
        for a, b in zip(tubes[:-1], tubes[1:], strict=True)
    ]
    ends = (tubes[0].curl * tubes[0].phi_bottom, tubes[-1].curl * tubes[-1].phi_top)
    return chain_shape([t.w_eff_used for t in tubes], turns, widths, ends)


def old_state(
    design: Design,
    pressure: float,
    contacts: tuple[SeamContact, ...],
    limits: tuple[SheetLimit, ...],
    joints: dict[tuple[int, int, float], JunctionContact] | None = None,
    kinds: Sequence[tuple] | None = None,
    fetched: bool = False,
) -> PressureState:
    """The network at ``pressure`` (``fetched``: its sections are in ``_SECTIONS`` already)."""
    tubes = design.network.tubes
    if not fetched:
        _prefetch(tubes, [pressure])
    states = _tube_states(tubes, kinds or [_tube_kind(t) for t in tubes], pressure)
    free_k = [s.stiffness for s in states]
    k_junction = {}  # (seam, tube index) -> junction stiffness as it is now, N m/rad per m
    opening: dict[int, list[float | None]] = {}
    sides: dict[int, list[tuple[float, float]]] = {}  # tube -> (w_eff, h_eff) per side, m
    touching = []
    changes: dict[int, dict[str, float]] = {}  # tube -> its fields as the contacts set them
    for c in contacts:
        if c.pressure is None or pressure < c.pressure:
            continue
        touching.append(c.seam)
        lo, hi = states[c.seam - 1], states[c.seam]
        if joints is None:  # the paper's reduced model
            changes.setdefault(c.seam - 1, {})["phi_top"] = junction_phi(
                lo.phi, lo.p_star, c.phi_below, c.p_star_below, True
            )
            changes.setdefault(c.seam, {})["phi_bottom"] = junction_phi(
                hi.phi, hi.p_star, c.phi_above, c.p_star_above, True
            )
            continue
        for tube, key in ((tubes[c.seam - 1], "phi_top"), (tubes[c.seam], "phi_bottom")):
            joint = joints[(c.seam, tube.index, pressure)]
            changes.setdefault(tube.index, {})[key] = joint.phi
            sides.setdefault(tube.index, []).append(
                (joint.w_eff * tube.width, joint.h_eff * tube.width)
            )
            k_junction[(c.seam, tube.index)] = joint.k_star * tube.b_plus / tube.width
            opening.setdefault(c.seam, []).append(joint.opening_angle if joint.in_contact else None)
    for i, found in sides.items():  # mean of both junctions; a free one (no contact, or the
        free = [(states[i].w_eff, states[i].h_eff)] * (2 - len(found))  # network edge) is free
        vals = found + free
        changes[i]["w_eff_used"] = sum(v[0] for v in vals) / len(vals)
        changes[i]["h_eff_used"] = sum(v[1] for v in vals) / len(vals)
    for i, fields_set in changes.items():  # one copy of each tube's state, all changes at once
        states[i] = _replace(states[i], **fields_set)
    widths = [t.width for t in tubes]
    chain = _sub_chain(states, widths)
    seams = []
    for k in range(1, len(tubes)):
        k_lo = k_junction.get((k, k - 1), free_k[k - 1])
        k_hi = k_junction.get((k, k), free_k[k])
        angles = opening.get(k, [None])
        turn_open = None if None in angles or len(angles) < 2 else sum(a for a in angles if a)
        seams.append(
            SeamState(
                k,
                chain.turns[k - 1],
                chain.local_curvature[k - 1],
                k in touching,
                _series(k_lo, k_hi),
                _series(free_k[k - 1], free_k[k]),
                turn_open,
            )
        )
    helices = []
    for zone in design.network.zones:
        if zone.pitch_angle != 0.0:
            part = slice(zone.first_tube, zone.first_tube + zone.count)
            shape = _sub_chain(states[part], widths[part])
            helices.append((zone.name, helix_figures(shape, widths[part], zone.pitch_angle)))
    first_touch = min(
        (c.pressure for c in contacts if c.seam in touching and c.pressure is not None),
        default=None,
    )
    warnings = pressure_notices(pressure, limits, touching, chain.closed, first_touch)
    return PressureState(pressure, tuple(states), tuple(seams), chain, tuple(helices), warnings)


def _replace(state: TubeState, **changes) -> TubeState:
    """``dataclasses.replace`` for a TubeState (all its fields are init fields), faster."""
    return TubeState(**{**{name: getattr(state, name) for name in _TUBE_FIELDS}, **changes})


# ---- the checks ---------------------------------------------------------------------


def _design(name: str, steps: int | None = None) -> Design:
    design = load_design(DESIGNS / f"{name}.yaml")
    if steps is None:
        return design
    top = 400e3  # grab-release: through first contact (129.4 kPa)
    pressures = tuple(5e3 * (top / 5e3) ** (k / (steps - 1)) for k in range(steps))
    return dataclasses.replace(design, pressures=pressures)


@pytest.mark.parametrize(
    ("name", "steps"),
    [("grab-release", 61), ("graded-widths", None), ("alternating-lifter", None),
     ("helix", None), ("j-finger", None), ("gripper", None)],
)  # fmt: skip
@pytest.mark.parametrize("model", ["rod", "reduced"])
def test_the_batch_states_are_the_former_states_to_the_bit(name, steps, model, monkeypatch):
    monkeypatch.setattr(predict_module, "CHUNK", 7)  # several batches, the last one short
    design = _design(name, steps)
    stream = predict_stream(design, contact_model=model)
    new = list(stream.states())
    tubes = design.network.tubes
    kinds = [_tube_kind(t) for t in tubes]
    _prefetch(tubes, stream.head.pressures)
    old = [
        old_state(design, p, stream.head.contacts, stream.limits, stream.joints, kinds, True)
        for p in stream.head.pressures
    ]
    assert len(new) == len(old) == len(design.pressures)
    for a, b in zip(new, old, strict=True):
        _same(a, b)
    if name == "grab-release":  # the sweep reaches first contact
        assert any(s.seams[0].in_contact for s in new) and not new[0].seams[0].in_contact
    if name == "helix":
        assert all(s.helices for s in new)


def test_one_tube_and_a_batch_of_one_are_the_former_states():
    design = _design("grab-release", 9)
    network = dataclasses.replace(design.network, tubes=design.network.tubes[:1])
    design = dataclasses.replace(design, network=network)
    stream = predict_stream(design)
    _prefetch(design.network.tubes, stream.head.pressures)
    for state in stream.states():
        old = old_state(design, state.pressure, stream.head.contacts, stream.limits, stream.joints)
        _same(state, old)
        assert state.seams == () and math.isfinite(state.chain.mean_curvature)
    single = predict_module._state(design, 20e3, stream.head.contacts, stream.limits, stream.joints)
    _same(single, old_state(design, 20e3, stream.head.contacts, stream.limits, stream.joints))


def test_the_warnings_shared_in_a_batch_are_those_of_each_pressure():
    stream = predict_stream(_design("grab-release", 61))
    states = list(stream.states())
    assert len({s.warnings for s in states}) >= 3  # none, slender, contact and closure
    for s in states:
        touching = [k.seam for k in s.seams if k.in_contact]
        first = min((c.pressure for c in stream.head.contacts if c.seam in touching), default=None)
        assert s.warnings == pressure_notices(
            s.pressure, stream.limits, touching, s.chain.closed, first
        )
