"""Networks under load (paper Supp. F traction test, Supp. G lifter): chain + seam springs.

Above ``network`` (it reads ``predict_network``), below the CLI. SI units.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from tubenet_cli.mechanics.network_load import (
        LoadError,
        LoadResult,
        LoadRow,
        load_network,
        span_under_load,
        straight_from,
        with_straight_note,
    )

__all__ = [
    "LoadError",
    "LoadResult",
    "LoadRow",
    "load_network",
    "span_under_load",
    "straight_from",
    "with_straight_note",
]


def __getattr__(name: str) -> Any:
    """The names of ``network_load``, imported when first asked for: a ``predict`` imports
    the package for its roll-up and needs none of them (about 2 ms of its start-up)."""
    if name in __all__:
        from tubenet_cli.mechanics import network_load

        return getattr(network_load, name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
