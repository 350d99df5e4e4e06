"""One sign for curvature: > 0 when the network curls towards recto, in every output.

Reference: the chain's own geometry (its mean curvature, computed from the seam
turns) for uniform networks whose stiff face is verso (curl towards recto) or
recto (towards verso); the tube's curvature, the network's, the seams', the CSV
and the table must all carry that one sign.
"""

from __future__ import annotations

import csv
import io

import pytest

from tests.factories import MM, make_design, make_tubes
from tubenet_cli.network.predict import predict_network
from tubenet_cli.network.prediction_report import RENAMED, tables, to_csv, to_dict


@pytest.mark.parametrize("stiff, sign", [("verso", 1), ("recto", -1)])
def test_one_sign_everywhere(stiff, sign):
    tubes = make_tubes([15 * MM] * 4, patch_faces=[stiff], patch_b=10e-3)
    prediction = predict_network(make_design(tubes=tubes, pressures=(20e3,)), contact=False)
    state = prediction.states[0]
    assert sign * state.chain.mean_curvature > 0  # the geometry: soft face = the side it curls to
    entry = to_dict(prediction)["pressures"][0]
    net = entry["network"]["curvature_per_m"]
    for tube in entry["tubes"]:
        assert tube["curls_to"] == ("recto" if sign > 0 else "verso")
        assert tube["curvature_per_m"] == pytest.approx(net, rel=1e-9)  # uniform: the same
        assert tube["kappa0_per_m"] == pytest.approx(abs(net), rel=1e-9)  # the old, unsigned
    for seam in entry["seams"]:
        assert seam["curvature_per_m"] == pytest.approx(net, rel=1e-9)
    rows = list(csv.DictReader(io.StringIO(to_csv(prediction))))
    for row in rows:
        assert float(row["tube_curvature_per_m"]) == pytest.approx(net, rel=1e-9)
        assert float(row["curvature_per_m"]) == pytest.approx(net, rel=1e-9)
    tube_table, net_table = tables(prediction)[:2]
    k0 = tube_table.headers.index("κ0\n(1/m)")
    km = net_table.headers.index("κ mean\n(1/m)")
    assert float(tube_table.rows[0][k0]) * sign > 0 and float(net_table.rows[0][km]) * sign > 0


def test_every_renamed_key_is_still_written_with_its_value():
    tubes = make_tubes([15 * MM] * 3, patch_faces=["verso"], patch_b=10e-3)
    data = to_dict(predict_network(make_design(tubes=tubes, pressures=(20e3,)), contact=False))
    entry = data["pressures"][0]
    records = [*entry["tubes"], entry["network"], *entry["seams"]]
    for old, new in RENAMED.items():
        holders = [r for r in records if old in r]
        assert holders, old
        for r in holders:
            assert new in r and "nm_" not in new
            assert r[old] == (abs(r[new]) if old == "kappa0_per_m" else r[new])
