"""The report layer read back: every JSON/CSV value against the prediction it came from.

The reference is the ``NetworkPrediction`` object itself (SI, radians), converted by
hand here (Pa -> kPa, m -> mm, rad -> deg); the table specs are checked against the
JSON keys' units and the cell rounding against ``float(f"{x:.4g}")``.
"""

from __future__ import annotations

import csv
import io
import json
import math

import pytest

from tests.factories import MM, make_design, make_tubes
from tests.network.test_predict_cli import TUBE_KEYS  # the table's tube columns, in order
from tubenet_cli.design.layout import Zone
from tubenet_cli.network.predict import predict_network
from tubenet_cli.network.prediction_report import (
    cell,
    contact_lines,
    tables,
    to_csv,
    to_dict,
    to_json,
)
from tubenet_cli.notices import as_dict

# four unequal tubes (one curling the other way) and three pressures; seam 1 touches at
# about 1.55 MPa, so the last pressure has one seam in contact and reduced seam angles
PRESSURES = (5e3, 60e3, 2.0e6)


@pytest.fixture(scope="module")
def prediction():
    tubes = make_tubes(
        [15 * MM, 12 * MM, 15 * MM, 18 * MM],
        patch_faces=["verso", "verso", "recto", "verso"],
        patch_b=10e-3,
    )
    return predict_network(make_design(tubes=tubes, pressures=PRESSURES))


@pytest.fixture
def data(prediction):
    """Rendered anew for every test (mutmut maps a function to the tests that call it)."""
    return json.loads(to_json(prediction))


def _deg(x):
    return None if x is None else x * 180.0 / math.pi


def _mm(x):
    return None if x is None or not math.isfinite(x) else x * 1000.0


def test_the_case_has_contact_and_reduced_seam_angles(prediction):
    last = prediction.states[-1]
    assert [s.in_contact for s in last.seams] == [True, False, False]
    tube = last.tubes[1]  # below: the contact seam 1, above: the free seam 2
    assert tube.phi_bottom < tube.phi < tube.phi_top + 1e-15 or tube.phi_bottom != tube.phi_top
    assert prediction.first_contact is not None and prediction.first_contact < PRESSURES[-1]


def test_run_level_keys(prediction, data):
    assert data["design"] == prediction.design
    assert data["slender_pressure_kpa"] == pytest.approx(prediction.slender_pressure / 1e3, 1e-15)
    assert math.isfinite(prediction.slender_pressure)  # so the key is a number, not null
    assert data["first_contact_kpa"] == pytest.approx(prediction.first_contact / 1e3, rel=1e-15)
    assert [e["pressure_kpa"] for e in data["pressures"]] == [5.0, 60.0, 2000.0]  # exact
    assert set(data) == {
        "design",
        "slender_pressure_kpa",
        "first_contact_kpa",
        "contacts",
        "warnings",
        "pressures",
    }


def test_contacts_round_trip(prediction, data):
    assert len(data["contacts"]) == len(prediction.contacts) == 3
    for got, c in zip(data["contacts"], prediction.contacts, strict=True):
        assert got["seam"] == c.seam and got["method"] == c.method
        assert got["searched_up_to_kpa"] == pytest.approx(c.searched_up_to / 1e3, rel=1e-15)
        if c.pressure is None:
            assert [got[k] for k in ("pressure_kpa", "p_star_below", "p_star_above")] == [None] * 3
            assert got["phi_below_deg"] is None and got["phi_above_deg"] is None
            continue
        assert got["pressure_kpa"] == pytest.approx(c.pressure / 1e3, rel=1e-15)
        assert got["p_star_below"] == c.p_star_below and got["p_star_above"] == c.p_star_above
        assert got["phi_below_deg"] == pytest.approx(_deg(c.phi_below), rel=1e-15)
        assert got["phi_above_deg"] == pytest.approx(_deg(c.phi_above), rel=1e-15)
        assert got["phi_below_deg"] != got["phi_above_deg"]  # unequal neighbours
    assert data["contacts"][0]["pressure_kpa"] is not None


def test_tubes_round_trip(prediction, data):
    for entry, state in zip(data["pressures"], prediction.states, strict=True):
        n = len(state.tubes)
        for i, (got, t) in enumerate(zip(entry["tubes"], state.tubes, strict=True)):
            # the seams a tube really has: none below tube 0, none above the last one
            sides = ([t.phi_bottom] if i > 0 else []) + ([t.phi_top] if i < n - 1 else [])
            assert got["tube"] == t.index == i and got["zone"] == t.zone
            assert got["p_star"] == t.p_star
            assert got["phi_deg"] == pytest.approx(_deg(t.phi), rel=1e-15)
            assert got["phi_used_deg"] == pytest.approx(_deg(min(sides)), rel=1e-15)
            assert got["curls_to"] == {1: "recto", -1: "verso"}[t.curl]
            for key, value in (
                ("w_eff_mm", t.w_eff),
                ("h_eff_mm", t.h_eff),
                ("w_eff_used_mm", t.w_eff_used),
                ("h_eff_used_mm", t.h_eff_used),
            ):
                assert got[key] == pytest.approx(_mm(value), rel=1e-15), key
            assert got["curvature_per_m"] == pytest.approx(t.curl * abs(t.kappa0), rel=1e-15)
            assert got["k_junction_n_m_per_rad_m"] == pytest.approx(t.stiffness, rel=1e-15)
            assert got["kappa0_per_m"] == pytest.approx(t.kappa0, rel=1e-15)  # old key
            assert got["k_junction_nm_per_rad_m"] == got["k_junction_n_m_per_rad_m"]
            assert got["regime"] == t.regime
    assert [t["curls_to"] for t in data["pressures"][0]["tubes"]] == [
        "recto",
        "recto",
        "verso",
        "recto",
    ]


def test_seam_angles_used_at_contact(prediction, data):
    """At 2 MPa seam 1 touches: tubes 0 and 1 use its reduced angle, tube 3 only seam 3's."""
    state, entry = prediction.states[-1], data["pressures"][-1]["tubes"]
    t0, t1, t2, t3 = state.tubes
    assert entry[0]["phi_used_deg"] == pytest.approx(_deg(t0.phi_top), rel=1e-15)
    assert entry[1]["phi_used_deg"] == pytest.approx(_deg(min(t1.phi_bottom, t1.phi_top)))
    assert entry[3]["phi_used_deg"] == pytest.approx(_deg(t3.phi_bottom), rel=1e-15)
    assert entry[0]["phi_used_deg"] < entry[0]["phi_deg"]  # the contact reduces it


def test_network_and_seams_round_trip(prediction, data):
    for entry, state in zip(data["pressures"], prediction.states, strict=True):
        net, chain = entry["network"], state.chain
        assert net["curvature_per_m"] == pytest.approx(chain.mean_curvature, rel=1e-15)
        assert net["radius_mm"] == pytest.approx(_mm(chain.radius), rel=1e-15)
        curv = max(abs(s.curvature) for s in state.seams)
        assert net["max_curvature_per_m"] == pytest.approx(curv, rel=1e-15)
        assert net["shrink_ratio"] == pytest.approx(chain.shrink_ratio, rel=1e-15)
        assert net["end_to_end_mm"] == pytest.approx(_mm(chain.end_to_end), rel=1e-15)
        assert net["wrap_deg"] == pytest.approx(_deg(chain.wrap), rel=1e-15)
        assert net["closes_on_itself"] is chain.closed
        assert net["seams_in_contact"] == sum(s.in_contact for s in state.seams)
        assert net["seams"] == len(state.seams) == 3
        k_min = min(s.stiffness for s in state.seams)
        assert net["k_seam_min_n_m_per_rad_m"] == pytest.approx(k_min, rel=1e-15)
        assert net["k_seam_min_nm_per_rad_m"] == net["k_seam_min_n_m_per_rad_m"]  # old key
        flat = [x for point in net["centre_line_mm"] for x in point]
        assert len(flat) == 2 * len(chain.vertices)
        assert flat == pytest.approx([float(x) * 1000.0 for x in chain.vertices.ravel()], 1e-15)
        for got, s in zip(entry["seams"], state.seams, strict=True):
            assert got["seam"] == s.seam
            assert got["turn_deg"] == pytest.approx(_deg(s.turn), rel=1e-15)
            assert got["curvature_per_m"] == pytest.approx(s.curvature, rel=1e-15)
            assert got["in_contact"] is s.in_contact
            assert got["k_seam_n_m_per_rad_m"] == pytest.approx(s.stiffness, rel=1e-15)
            assert got["k_seam_free_n_m_per_rad_m"] == pytest.approx(s.stiffness_free, rel=1e-15)
            assert got["k_seam_nm_per_rad_m"] == got["k_seam_n_m_per_rad_m"]  # old keys
            assert got["k_seam_free_nm_per_rad_m"] == got["k_seam_free_n_m_per_rad_m"]
            if s.opening_turn is None:
                assert got["opening_turn_deg"] is None
            else:
                assert got["opening_turn_deg"] == pytest.approx(_deg(s.opening_turn), rel=1e-15)
    assert data["pressures"][-1]["network"]["seams_in_contact"] == 1
    assert data["pressures"][-1]["seams"][0]["opening_turn_deg"] is not None


def test_warnings_round_trip(prediction, data):
    for entry, state in zip(data["pressures"], prediction.states, strict=True):
        assert [w["code"] for w in entry["warnings"]] == [n.code for n in state.warnings]

    def key(w):
        return (w["code"], tuple(w["tubes"]), tuple(w["seams"]), w["sheet"])

    for w in data["warnings"]:
        at = [
            s.pressure / 1e3
            for s in prediction.states
            if any(key(as_dict(n)) == key(w) for n in s.warnings + prediction.warnings)
        ]
        assert w["pressures_kpa"] == at, key(w)
    held = {w["code"]: w["pressures_kpa"] for w in data["warnings"]}
    assert "slender-sheet" in held and held["slender-sheet"] == [2000.0]


def _cell(x):
    return "-" if x is None else f"{float(f'{x:.4g}'):.4g}" if isinstance(x, float) else str(x)


def test_table_specs(prediction, data):
    tube_spec, net_spec = tables(prediction)  # no helix zone: alpha = 0
    assert tube_spec.title == f"{prediction.design}: tubes"
    assert net_spec.title == f"{prediction.design}: network"
    assert tube_spec.headers == (
        "P\n(kPa)",
        "tubes",
        "P*",
        "φ\n(deg)",
        "φ seams\n(deg)",
        "curls\nto",
        "W_eff\n(mm)",
        "H_eff\n(mm)",
        "κ0\n(1/m)",
        "K junct.\n(N·m/rad/m)",
    )
    assert net_spec.headers == (
        "P\n(kPa)",
        "κ mean\n(1/m)",
        "R\n(mm)",
        "|κ| max\n(1/m)",
        "L/L0",
        "L\n(mm)",
        "K seam min\n(N·m/rad/m)",
        "seams in\ncontact",
        "closes",
    )
    # the left-aligned columns are the text ones: tube label, curl side; yes/no
    assert (tube_spec.keys, tube_spec.left) == (2, (1, 5))
    assert (net_spec.keys, net_spec.left) == (1, (8,))
    rows = {(r[0], r[1]): r for r in tube_spec.rows}
    for entry in data["pressures"]:
        p = _cell(entry["pressure_kpa"])
        for t in entry["tubes"]:  # no two neighbours read the same here: one row per tube
            row = rows[(p, str(t["tube"]))]
            assert row[2:] == tuple(_cell(t[k]) for k in TUBE_KEYS)
    assert len(tube_spec.rows) == 12
    last = net_spec.rows[-1]
    assert last[0] == "2000" and last[-2:] == ("1/3", "no")
    net = data["pressures"][-1]["network"]
    assert last[2] == _cell(net["radius_mm"]) and last[6] == _cell(net["k_seam_min_n_m_per_rad_m"])


def test_identical_neighbours_share_a_row_and_helices_get_a_table():
    tubes = make_tubes([15 * MM] * 3, patch_faces=["verso"], patch_b=10e-3, alpha=0.3)
    zones = (Zone("main", 0, 3, 0.3),)
    design = make_design(tubes=tubes, zones=zones, pressures=(30e3,))
    prediction = predict_network(design, contact=False)
    specs = tables(prediction)
    assert len(specs) == 3
    (row,) = specs[0].rows  # three identical tubes, cells alike: one row "0-2"
    assert row[:2] == ("30", "0-2")
    helix = specs[2]
    assert helix.title == f"{prediction.design}: helix zones" and (helix.keys, helix.left) == (
        2,
        (1,),
    )
    assert helix.headers == (
        "P\n(kPa)",
        "zone",
        "α\n(deg)",
        "radius\n(mm)",
        "pitch\n(mm)",
        "contraction",
    )
    (name, h) = prediction.states[0].helices[0]
    got = to_dict(prediction)["pressures"][0]["helices"][0]
    assert got["zone"] == name
    assert got["alpha_deg"] == pytest.approx(_deg(h.alpha), rel=1e-15)
    assert got["alpha_deg"] == pytest.approx(_deg(0.3), rel=1e-12)
    assert got["radius_mm"] == pytest.approx(_mm(h.radius), rel=1e-15)
    assert got["pitch_mm"] == pytest.approx(_mm(h.pitch), rel=1e-15)
    assert got["contraction"] == pytest.approx(h.contraction, rel=1e-15)
    assert helix.rows == ((
        "30",
        name,
        _cell(got["alpha_deg"]),
        _cell(got["radius_mm"]),
        _cell(got["pitch_mm"]),
        _cell(got["contraction"]),
    ),)  # fmt: skip


def test_contact_lines(prediction, data):
    lines = contact_lines(prediction)
    c = data["contacts"][0]
    assert lines[0] == (
        f"seam 1: neighbours first touch at {_cell(c['pressure_kpa'])} kPa "
        f"(P* = {_cell(c['p_star_below'])}/{_cell(c['p_star_above'])}, "
        f"φ = {_cell(c['phi_below_deg'])}/{_cell(c['phi_above_deg'])} deg)"
    )
    limits = [_cell(x["searched_up_to_kpa"]) for x in data["contacts"][1:]]
    assert lines[1:] == (
        f"seam 2: no contact between neighbours up to {limits[0]} kPa",
        f"seam 3: no contact between neighbours up to {limits[1]} kPa",
    )
    assert limits[0] != limits[1]  # so they are not grouped


def test_cell_rounds_to_four_digits_and_marks_missing():
    assert cell(None) == "-"
    assert cell(123456.0) == "1.235e+05" and cell(0.000123456) == "0.0001235"
    assert cell(3) == "3" and cell("verso") == "verso" and cell(2.5) == "2.5"


def test_csv_round_trips_json(prediction, data):
    rows = list(csv.DictReader(io.StringIO(to_csv(prediction))))
    assert len(rows) == 3 * 4
    for k, row in enumerate(rows):
        entry = data["pressures"][k // 4]
        i = k % 4
        tube, net, line = entry["tubes"][i], entry["network"], entry["network"]["centre_line_mm"]
        assert float(row["pressure_kpa"]) == entry["pressure_kpa"]
        assert int(row["tube"]) == i and float(row["phi_deg"]) == tube["phi_deg"]
        assert float(row["phi_used_deg"]) == tube["phi_used_deg"]
        assert [
            float(row[c]) for c in ("edge_u0_mm", "edge_z0_mm", "edge_u1_mm", "edge_z1_mm")
        ] == [
            line[i][0],
            line[i][1],
            line[i + 1][0],
            line[i + 1][1],
        ]
        assert float(row["curvature_per_m"]) == net["curvature_per_m"]
        assert float(row["k_seam_min_nm_per_rad_m"]) == net["k_seam_min_nm_per_rad_m"]
        assert row["closes_on_itself"] == str(net["closes_on_itself"])
        assert "centre_line_mm" not in row
