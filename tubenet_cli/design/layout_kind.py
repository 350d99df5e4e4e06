"""Which loader a design file needs: ``network.layout: radial`` or the strips.

Kept apart from ``radial_spec`` and ``radial`` (their pydantic models and checks): every
``predict``, ``validate``, ``svg`` and ``gcode`` of a strip design asks this first, and
the radial models' build (about 4 ms) is paid only by a radial design (issue 24).
"""

from __future__ import annotations

from tubenet_cli.design.errors import DesignError
from tubenet_cli.design.yaml_source import read_yaml

__all__ = ["is_radial", "is_radial_file"]


def is_radial(data: object) -> bool:
    """True when parsed YAML ``data`` declares ``network.layout: radial``."""
    network = data.get("network") if isinstance(data, dict) else None
    return isinstance(network, dict) and network.get("layout") == "radial"


def is_radial_file(path: str) -> bool:
    """True when the file at ``path`` parses as YAML with ``network.layout: radial``.

    Any reading or parsing problem gives False: the strip loader then reports it.
    """
    if path == "-":
        return False
    try:
        with open(path, encoding="utf-8-sig") as handle:
            text = handle.read(2_000_001)
        return is_radial(read_yaml(text, path)[0])
    except (OSError, UnicodeDecodeError, DesignError):
        return False
