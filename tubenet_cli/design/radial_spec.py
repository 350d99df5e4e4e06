"""The ``layout: radial`` network of a design file (paper Fig. 5e; Siefert et al. 2020).

Spokes (tubes) run radially between an inner and an outer seal circle; a hub
(a ring channel inside the spokes) and/or a ring manifold (outside them)
feeds every spoke. Seen from the iron, pattern zero at the centre::

              outer seal circle (rho_out)
           .-~~~~~~~~~~-.         manifold ring (clear width m)
         .'  \\   |   /  '.       spoke seams at theta_k = (k - 1/2) dtheta
        /  \\  \\  |  /  /  \\      hub ring (clear width h)
       |----- ( o ) -------|=== inlet (along +x, mid spoke 0)
        \\  /  /  |  \\  \\  /
         '.  /   |   \\  .'       inner seal circle (rho_in)
           '-..........-'

Semantic checks (tip widths, feeds, alternation) live in
``tubenet_cli.design.radial_checks``.
"""

from __future__ import annotations

from typing import Literal

from pydantic import Field, model_validator

from tubenet_cli.design.layout_kind import is_radial
from tubenet_cli.design.quantities import Angle, Length
from tubenet_cli.design.schema import DesignSpec, Int, StiffeningSpec, _Strict

__all__ = ["ManifoldSpec", "RadialNetworkSpec", "RadialDesignSpec", "RADIAL_MODELS", "is_radial"]


class ManifoldSpec(_Strict):
    """The ring manifold outside the spokes: an annular channel by the outer seal.

    ``span`` is the angle of the ring, centred on the inlet; spokes outside it
    reach the outer seal and are fed only by a hub.
    """

    width: Length = Field(gt=0, description="clear width of the ring channel")
    span: Angle = Field(6.283185307179586, gt=0, description="angle of the ring (default 360 deg)")


class RadialNetworkSpec(_Strict):
    """A radial network: ``spokes`` tubes between ``inner_radius`` and ``outer_radius``.

    Radii are seal-circle centre lines; give each as a radius or a diameter.
    Give ``spokes`` (count) or ``spoke_angle`` (each spoke's angle), or both
    when they agree (count x angle = 360 deg).
    """

    layout: Literal["radial"] = Field(description="'radial': spokes inflating into a cone")
    inner_radius: Length | None = Field(None, gt=0)
    inner_diameter: Length | None = Field(None, gt=0)
    outer_radius: Length | None = Field(None, gt=0)
    outer_diameter: Length | None = Field(None, gt=0)
    spokes: Int | None = Field(None, ge=3, le=2000, description="number of spokes")
    spoke_angle: Angle | None = Field(None, gt=0, description="angle of one spoke, dtheta")
    seam_width: Length = Field(1.0e-3, gt=0)
    hub: Length | None = Field(
        None, gt=0, description="clear width of the hub ring channel inside the spokes"
    )
    manifold: ManifoldSpec | None = None
    min_channel: Length | None = Field(None, gt=0, description="default: the iron tip diameter")
    stiffening: StiffeningSpec | None = None
    rings: Int | None = Field(
        None, description="concentric rings: refused (not modelled), see docs/radial.md"
    )

    @model_validator(mode="after")
    def _one_of_each(self) -> RadialNetworkSpec:
        for name in ("inner", "outer"):
            radius, diameter = getattr(self, f"{name}_radius"), getattr(self, f"{name}_diameter")
            if (radius is None) == (diameter is None):
                raise ValueError(f"give one of `{name}_radius` or `{name}_diameter`")
        if self.spokes is None and self.spoke_angle is None:
            raise ValueError("give `spokes` (a count) or `spoke_angle`")
        return self

    @property
    def rho_in(self) -> float:
        """Inner seal circle radius, m."""
        return self.inner_radius if self.inner_radius is not None else self.inner_diameter / 2  # type: ignore[operator]

    @property
    def rho_out(self) -> float:
        """Outer seal circle radius, m."""
        return self.outer_radius if self.outer_radius is not None else self.outer_diameter / 2  # type: ignore[operator]


class RadialDesignSpec(DesignSpec):
    """A design file whose network is radial (``network.layout: radial``)."""

    network: RadialNetworkSpec  # type: ignore[assignment]


RADIAL_MODELS = (ManifoldSpec, RadialNetworkSpec)
