"""Radial designs written as YAML text, one key changed at a time."""

from __future__ import annotations

import pytest

BASE = """\
format: 1
name: radial-test
sheets: {recto: tpu-nylon-90, verso: tpu-nylon-90}
network:
  layout: radial
  inner_radius: "42 mm"
  outer_radius: "160 mm"
  spokes: 96
  seam_width: "1 mm"
  manifold: {width: "4 mm"}
inlet: {connector: luer-3/32}
pressures: {values: ["50 kPa"]}
"""


def radial_text(**network: str) -> str:
    """BASE with network keys replaced (value ``None`` drops the key), as YAML text."""
    lines = BASE.splitlines()
    out = []
    for line in lines:
        key = line.strip().split(":", 1)[0]
        if line.startswith("  ") and key in network:
            value = network.pop(key)
            if value is not None:
                out.append(f"  {key}: {value}")
            continue
        out.append(line)
        if line == "network:":
            at = len(out)
    out[at:at] = [f"  {k}: {v}" for k, v in network.items() if v is not None]
    return "\n".join(out) + "\n"


@pytest.fixture
def write_radial(tmp_path):
    """Write a radial design with the given network keys; return its path."""

    def write(name: str = "r.yaml", extra: str = "", **network: str) -> str:
        path = tmp_path / name
        path.write_text(radial_text(**network) + extra)
        return str(path)

    return write
