"""Trap tests of issue 25, replayed on a model of RRF (``rrf_replay``).

- heater: never heating before the operator confirms the cold-iron prompt,
  with ``T0`` selected by ``config.g`` (at a remembered 450 C or at 0 C) and
  without; off after a cancel at that prompt and at the end; never heated
  while the board simulates; the old order (set-point before the prompt)
  heats at the prompt in the same model;
- machine limits: the job aborts before any move that leaves
  ``move.axes[].min/max``, cold, with the extent and the limits in the
  message; with room it runs without one move outside;
- zero modes: the first weld lands where the fabrication SVG draws a seam,
  measured from the SVG's zero mark, by hand and homed.
"""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np
import pytest
import shapely
from shapely.geometry import LineString, MultiLineString

from tests.fabrication.rrf_replay import Replay, replay
from tests.factories import default_rig, make_design
from tubenet_cli.design.loader import load_design
from tubenet_cli.fabrication.gcode import gcode_text
from tubenet_cli.fabrication.seams import seam_pattern
from tubenet_cli.fabrication.svg import write_svg
from tubenet_cli.fabrication.toolpath import plan_toolpath

ROOT = Path(__file__).resolve().parents[2]
MM = 1e-3
WIDE = ((0, 800), (0, 750), (0, 200))


def job(design) -> str:
    return gcode_text(design, plan_toolpath(seam_pattern(design), design.rig))


def shipped(name: str):
    return load_design(ROOT / "designs" / f"{name}.yaml")


FIRMWARE = {
    "homed-firmware": lambda: shipped("homed-firmware"),
    "manifold-strip": lambda: shipped("manifold-strip"),
    "factory-tool-1": lambda: make_design(
        n=4, rig=default_rig(temperature_control="firmware", tool=1, lead=2 * MM)
    ),
}


def _consent(r: Replay) -> int:
    """Index in ``r.events`` of the cold-iron prompt (the last S3 box before a wait)."""
    wait = next(i for i, (kind, _) in enumerate(r.events) if kind == "wait")
    return max(i for i, (kind, v) in enumerate(r.events[:wait]) if kind == "prompt" and v[0] == "3")


@pytest.mark.parametrize("key", sorted(FIRMWARE))
@pytest.mark.parametrize(("selected", "remembered"), [(True, 450.0), (True, 0.0), (False, 450.0)])
def test_the_iron_heats_only_after_the_cold_iron_prompt(key, selected, remembered):
    text = job(FIRMWARE[key]())
    r = replay(text, Replay(limits=WIDE, selected=selected, tool_setpoint=remembered))
    assert r.aborted is None and not r.outside
    consent = _consent(r)
    before = r.events[: consent + 1]
    assert not any(v[1] for kind, v in before if kind in ("prompt", "move")), before
    assert [v for kind, v in r.events if kind == "wait"] == [True]  # M116 waits on a hot iron
    prompts_hot = [v for kind, v in r.events[consent + 1 :] if kind == "prompt" and v[1]]
    assert prompts_hot == []  # no prompt waits while the iron is hot
    assert not r.hot  # off at the end


@pytest.mark.parametrize("selected", [True, False])
def test_cancel_at_the_cold_iron_prompt_leaves_a_cold_iron(selected):
    text = job(FIRMWARE["homed-firmware"]())
    full = replay(text, Replay(limits=WIDE, selected=selected, tool_setpoint=450.0))
    n = sum(1 for kind, v in full.events[: _consent(full) + 1] if kind == "prompt")
    r = replay(text, Replay(limits=WIDE, selected=selected, tool_setpoint=450.0, cancel_at=n - 1))
    assert r.cancelled and not r.hot  # StopPrint leaves heaters as they are: they are off


def test_the_old_order_heats_during_the_prompt_in_the_same_model():
    """The issue's bug, reproduced by the model: set-point first, on a selected tool."""
    text = job(FIRMWARE["homed-firmware"]())
    safe = text.index("M568 P0 A0 ; iron heater off")
    old = text[:safe] + text[text.index("G10 L2 P1", safe) :]  # no heater-off block
    setpoint = "M568 P0 S450 ; set-point only: the heater is off and stays off\n"
    old = old.replace(setpoint, "").replace("M220 S100", setpoint + "M220 S100", 1)
    r = replay(old, Replay(limits=WIDE, selected=True, tool_setpoint=0.0))
    assert r.events[_consent(r)][1][1] is True  # hot while the operator loads the weights


def test_a_heater_that_stays_on_after_a0_aborts_the_job_at_once():
    text = job(FIRMWARE["homed-firmware"]())
    r = replay(text, Replay(limits=WIDE, selected=True, tool_setpoint=450.0, shared=True))
    assert r.aborted.startswith("tubenet: the heater of tool 0 is not off after M568 A0")
    assert r.moves == [] and r.prompts == 0 and "home" not in [k for k, _ in r.events]


def test_a_simulation_runs_through_and_never_heats():
    text = job(FIRMWARE["homed-firmware"]())
    r = replay(text, Replay(limits=WIDE, status="simulating", tool_setpoint=0.0))
    assert r.aborted is None and not r.outside
    assert not any(kind == "wait" for kind, _ in r.events)
    assert not any(v[1] for kind, v in r.events if kind in ("prompt", "move"))
    real = replay(text, Replay(limits=WIDE, tool_setpoint=0.0))  # not simulating: it does check
    refused = replay(text, Replay(limits=WIDE, heater_limit=300.0))
    assert (
        real.aborted is None
        and refused.aborted == "tubenet: 450 C refused for tool 0 (M143 limit?)"
    )
    assert not refused.hot and refused.moves[-1][2] == real.moves[0][2]  # parked, cold


def test_a_job_beyond_the_machine_travel_aborts_cold_and_parked():
    design = shipped("gripper")
    text = job(design)
    x_max = float(re.search(r"leads and travel: X[-\d.]+\.\.([\d.]+)", text)[1])
    assert x_max > 200  # the case: X359.6 on a 200 mm machine (no M208)
    r = replay(text, Replay(limits=((0, 200), (0, 200), (0, 200))))
    assert not r.outside  # not one move beyond the limits
    assert r.moves == [(r.moves[0][0], r.moves[0][1], 30.0)]  # only the lift to park (Z30)
    assert r.aborted is not None and not r.hot
    assert r.aborted.startswith("tubenet: X needs ") and r.aborted.endswith("M208 allows 0..200")
    needed = re.search(r"needs ([-\d.]+)\.\.([-\d.]+) mm", r.aborted).groups()
    assert float(needed[1]) == pytest.approx(x_max, abs=1e-3)
    ok = replay(text, Replay(limits=((0, 400), (0, 400), (0, 40))))
    assert ok.aborted is None and not ok.outside and ok.moves[-1][2] == 30.0


def test_a_park_height_above_the_z_travel_aborts_before_any_move():
    text = job(shipped("finger"))
    r = replay(text, Replay(limits=((0, 800), (0, 750), (0, 20))))  # park Z30 > 20
    assert r.moves == [] and r.aborted.startswith("tubenet: Z needs 0..30 mm")
    assert r.aborted.endswith("M208 allows 0..20")


def test_homed_limits_are_those_of_the_jogged_zero():
    design = shipped("homed-firmware")
    text = job(design)
    room = replay(text, Replay(limits=WIDE, jog_to=(100.0, 100.0, 5.0)))
    assert room.aborted is None and not room.outside
    stale = [12.0, -7.0, 3.0]  # a G54 offset left by the previous job
    edge = replay(text, Replay(limits=WIDE, jog_to=(700.0, 100.0, 5.0), offset=stale))
    assert edge.aborted.startswith("tubenet: X needs ") and not edge.outside
    assert [kind for kind, _ in edge.events].count("home") == 1
    (home,) = [v for kind, v in edge.events if kind == "home"]
    assert home == (0.0, 0.0, 0.0)  # the work offsets were cleared before G28


def _svg_seams_and_zero(design) -> tuple[MultiLineString, np.ndarray]:
    """The seam centre lines and the zero mark's centre as drawn in the SVG (page mm, y up)."""
    import io

    buffer = io.StringIO()
    write_svg(buffer, seam_pattern(design))
    svg = buffer.getvalue()
    lines = []
    for d in re.findall(r'<path id="seam-\d+"[^>]* d="([^"]+)"', svg):
        pts = [tuple(map(float, p.split(","))) for p in re.findall(r"[-\d.]+,[-\d.]+", d)]
        lines.append(LineString([(u, -v) for u, v in pts]))
    zero = re.search(r'<path id="zero-mark"[^>]* d="M ([-\d.]+),([-\d.]+) L ([-\d.]+),', svg)
    centre = np.array([(float(zero[1]) + float(zero[3])) / 2, -float(zero[2])])
    return MultiLineString(lines), centre


@pytest.mark.parametrize(
    ("name", "zero"),
    [("finger", "by-hand"), ("paper-12-tubes", "by-hand"), ("homed-firmware", "homed")],
)
def test_the_first_weld_lands_where_the_svg_draws_it(name, zero):
    design = shipped(name)
    assert design.rig.zero == zero
    model = Replay(limits=WIDE, start=(211.0, 137.5, 3.25), jog_to=(151.5, 82.25, 7.5))
    r = replay(job(design), model)
    assert r.aborted is None and not r.outside
    mark = np.array(model.start if zero == "by-hand" else model.jog_to)  # where the tip was put
    seal = design.rig.seal_height * 1e3
    first = next(np.array(m) for m in r.moves if abs(m[2] - (mark[2] + seal)) < 1e-9)
    seams, centre = _svg_seams_and_zero(design)
    on_sheet = centre + (first[:2] - mark[:2])  # the weld, in the SVG's page frame
    assert shapely.distance(shapely.Point(*on_sheet), seams) < 2e-3
    # and not by accident: the tip's start is not itself that point
    assert np.hypot(*(first[:2] - mark[:2])) > 1.0


def test_the_zero_mark_is_at_the_design_origin_in_the_svg_and_the_preview():
    from tubenet_cli.fabrication.preview import preview_svg
    from tubenet_cli.fabrication.svg import page_frame

    design = shipped("finger")
    pattern = seam_pattern(design)
    _, centre = _svg_seams_and_zero(design)
    x0, y1, _, _ = page_frame(pattern)
    assert centre == pytest.approx((0.0 - x0, -(y1 - 0.0)))  # page (u, -v) of design (0, 0)
    plan = plan_toolpath(pattern, design.rig)
    svg = preview_svg(plan)
    circle = re.search(
        r'<g [^>]*id="zero"[^>]*>.*?<circle cx="([-\d.]+)" cy="([-\d.]+)"', svg, re.S
    )
    xmin, _, _, ymax = plan.bounds
    cx, cy = float(circle[1]), float(circle[2])
    assert (cx + xmin - 5.0, ymax + 5.0 - cy) == pytest.approx(plan.origin, abs=1e-3)
