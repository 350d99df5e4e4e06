"""Design files: format, loading, validation and the resolved Design."""

from tubenet_cli.design.errors import DesignError, Problem
from tubenet_cli.design.layout import Design
from tubenet_cli.design.loader import load_design, load_design_text, load_design_with_warnings

__all__ = [
    "Design",
    "DesignError",
    "Problem",
    "load_design",
    "load_design_text",
    "load_design_with_warnings",
]
