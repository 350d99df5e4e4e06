"""The shipped table against direct solves."""

import math

import numpy as np
import pytest

from tubenet_cli.physics import cross_section, section_curve
from tubenet_cli.physics.tables.section_table import in_table


@pytest.mark.parametrize("ratio", [1.0, 1.3, 7.7, 143.0, 870.0])
def test_table_matches_direct_off_grid(ratio):
    rng = np.random.default_rng(int(ratio * 10))
    ps = np.sort(10 ** rng.uniform(-3, 4, 12))
    for p, direct in zip(ps, section_curve(ps, ratio), strict=True):
        tab = cross_section(p, ratio)
        assert tab.source == "table" and direct.source == "direct"
        assert abs(tab.phi - direct.phi) <= 1e-5
        assert abs(tab.w_eff - direct.w_eff) <= 1e-5
        assert abs(tab.h_eff - direct.h_eff) <= 1e-5
        assert tab.stiffness == pytest.approx(direct.stiffness, rel=1e-4)


def test_outside_the_table_falls_back_to_a_direct_solve():
    assert not in_table(2e4, 10.0) and not in_table(1.0, 2000.0)
    sec = cross_section(1.0, 2000.0)
    assert sec.source == "direct" and sec.phi > cross_section(1.0, 1000.0).phi


def test_numpy_spline_is_scipys_rect_bivariate_spline():
    """The numpy evaluation (no scipy at import) is FITPACK's interpolating spline."""
    from scipy.interpolate import RectBivariateSpline

    from tubenet_cli.physics.tables.section_table import FIELDS, query, query_arrays, table_path

    data = np.load(table_path())
    rng = np.random.default_rng(12)
    lp = np.concatenate([rng.uniform(data["log_p"][0], data["log_p"][-1], 300), data["log_p"]])
    lr = np.concatenate([rng.uniform(0.0, data["log_r"][-1], 300), data["log_r"][::4][:176]])
    lr = np.resize(lr, lp.size)
    ours = query_arrays(np.exp(lp), np.exp(lr))
    for name in FIELDS:
        ref = RectBivariateSpline(data["log_p"], data["log_r"], data[name], kx=3, ky=3)
        expect = ref(lp, lr, grid=False)
        got = np.log(ours["stiffness"]) if name == "log_stiffness" else ours[name]
        assert np.max(np.abs(got - expect)) <= 1e-12 * max(1.0, np.max(np.abs(expect)))
        one = query(float(np.exp(lp[7])), float(np.exp(lr[7])))
        one_v = math.log(one["stiffness"]) if name == "log_stiffness" else one[name]
        assert one_v == pytest.approx(expect[7], abs=1e-12)
    # grid nodes are interpolated exactly
    node = query_arrays(np.exp(data["log_p"][[0, 40, -1]]), np.exp(data["log_r"][[0, 9, -1]]))
    assert np.allclose(node["phi"], data["phi"][[0, 40, -1], [0, 9, -1]], atol=1e-13, rtol=0)


def test_query_arrays_broadcasts_and_in_table_arrays():
    from tubenet_cli.physics.tables.section_table import in_table_arrays, query_arrays

    p = np.geomspace(1e-2, 1e3, 7)
    out = query_arrays(p[:, None], np.array([1.0, 10.0, 300.0])[None, :])
    assert out["phi"].shape == (7, 3)
    for i, j in ((0, 0), (3, 1), (6, 2)):
        assert out["phi"][i, j] == pytest.approx(cross_section(p[i], [1.0, 10.0, 300.0][j]).phi)
    assert in_table_arrays(np.array([1e-4, 1.0, 1e5]), 2.0).tolist() == [False, True, False]
    assert in_table_arrays(1.0, np.array([0.5, 1.0, 1000.0, 1001.0])).tolist() == [
        False,
        True,
        True,
        False,
    ]
