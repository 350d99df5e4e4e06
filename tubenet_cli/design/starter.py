"""The commented starter design written by ``tubenet init``."""

from __future__ import annotations

import re
from importlib import resources

from tubenet_cli.design.schema import NAME_PATTERN

__all__ = ["starter_text", "valid_name"]


def valid_name(name: str) -> bool:
    """Whether ``name`` is a valid design name."""
    return re.match(NAME_PATTERN, name) is not None and len(name) <= 80


def starter_text(name: str, file: str) -> str:
    """The starter YAML for design ``name`` saved as ``file``."""
    template = resources.files("tubenet_cli.design").joinpath("data/starter.yaml").read_text()
    return template.format(name=name, file=file)
