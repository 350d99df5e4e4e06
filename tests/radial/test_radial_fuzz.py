"""The radial loader and fabrication never raise anything but a located DesignError."""

from __future__ import annotations

import copy
from pathlib import Path

import yaml
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from tests.design.test_fuzz import NASTY_SCALARS
from tubenet_cli.design.errors import DesignError
from tubenet_cli.design.radial import RadialDesign, load_radial_data
from tubenet_cli.design.yaml_source import read_yaml
from tubenet_cli.fabrication.radial_preflight import radial_preflight

ROOT = Path(__file__).resolve().parents[2]
BASE = yaml.safe_load((ROOT / "designs" / "radial-cone-alternating.yaml").read_text())
KEYS = [
    "inner_radius",
    "outer_radius",
    "inner_diameter",
    "spokes",
    "spoke_angle",
    "seam_width",
    "hub",
    "manifold",
    "min_channel",
    "stiffening",
    "rings",
]
VALUES = st.one_of(
    NASTY_SCALARS,
    st.sampled_from(['"3 mm"', "12", "7", '"45 deg"', '"1 mm"', '"300 mm"', "{width: 0}"]).map(
        yaml.safe_load
    ),
    st.fixed_dictionaries({"width": NASTY_SCALARS}),
    st.fixed_dictionaries({"width": st.just("4 mm"), "span": NASTY_SCALARS}),
)


@settings(max_examples=60, deadline=None, suppress_health_check=list(HealthCheck))
@given(st.dictionaries(st.sampled_from(KEYS), VALUES, min_size=1, max_size=3))
def test_mutated_radial_networks(changes):
    data = copy.deepcopy(BASE)
    data["network"].update(changes)
    text = yaml.safe_dump(data, allow_unicode=True)
    parsed, pos = read_yaml(text, "fuzz.yaml")
    try:
        design, _ = load_radial_data(parsed, pos, "fuzz.yaml")
    except DesignError as error:
        assert error.problems and all(str(p).startswith("fuzz.yaml") for p in error.problems)
        return
    assert isinstance(design, RadialDesign)
    result = radial_preflight(design, text=False)  # problems, never an exception
    assert all(p.file == "fuzz.yaml" for p in result.problems)
