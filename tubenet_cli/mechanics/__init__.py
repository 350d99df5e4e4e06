"""Networks under load (paper Supp. F traction test, Supp. G lifter): chain + seam springs.

Above ``network`` (it reads ``predict_network``), below the CLI. SI units.
"""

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
