"""The rules of a radial layout (issue 26), as located findings.

- spokes and spoke angle agree and close the circle (no overlap, no gap);
- the spokes leave a channel at least ``min_channel`` (default: the iron
  tip) wide at their inner end, and their seams do not overlap there;
- the hub ring and the manifold ring are at least as wide as the tip;
- something feeds every spoke: a hub, or a manifold whose span reaches
  every spoke (the inlet alone reaches spoke 0 only);
- the faces alternate with zero net curl: a stiffening that does not
  alternate (or sheets that differ) curls every spoke the same way, which
  is not a cone; concentric rings are not modelled.
"""

from __future__ import annotations

import math
from typing import Any

from tubenet_cli.design.layout import Design
from tubenet_cli.design.radial import TWO_PI, RadialNetwork, spoke_count
from tubenet_cli.design.radial_spec import RadialDesignSpec
from tubenet_cli.design.resolve import Finding
from tubenet_cli.design.schema import Alternate
from tubenet_cli.notices import span

__all__ = ["radial_findings"]

WIDE_SPOKE = math.radians(15.0)
"""Spoke angle above which the locally-uniform-tube model (dtheta << 1) is warned about."""
_NOT_A_CONE = (
    "curls every spoke the same way (towards its softer sheet): the surface rolls up,"
    " it is not a cone"
)


def _count_findings(spec: RadialDesignSpec) -> list[Finding]:
    net = spec.network
    out = []
    if net.spokes is not None and net.spoke_angle is not None:
        total = math.degrees(net.spokes * net.spoke_angle)
        if total > 360.0 + 1e-6:
            out.append(
                Finding(
                    ("network", "spoke_angle"),
                    f"the spokes overlap: {net.spokes} x {math.degrees(net.spoke_angle):.4g} deg"
                    f" = {total:.4g} deg, more than 360 deg (drop `spoke_angle` or use"
                    f" {360.0 / net.spokes:.4g} deg)",
                )
            )
        elif total < 360.0 - 1e-6:
            out.append(
                Finding(
                    ("network", "spoke_angle"),
                    f"the spokes leave a {360.0 - total:.4g} deg gap ({net.spokes} x"
                    f" {math.degrees(net.spoke_angle):.4g} deg): a cone closes the full circle",
                )
            )
    elif net.spoke_angle is not None:
        count = TWO_PI / net.spoke_angle
        if abs(count - round(count)) > 1e-6 or round(count) < 3:
            out.append(
                Finding(
                    ("network", "spoke_angle"),
                    f"360 deg / {math.degrees(net.spoke_angle):.4g} deg = {count:.4g} is not a"
                    " whole number of spokes (at least 3): the spokes must close the circle",
                )
            )
    return out


def _width_findings(spec: RadialDesignSpec, net: RadialNetwork, tip: float) -> list[Finding]:
    out = []
    key = ("network", "spokes" if spec.network.spokes is not None else "spoke_angle")
    if net.rho_out <= net.rho_in:
        return [Finding(("network", "outer_radius"), "the outer radius must exceed the inner one")]
    if net.rho_b - net.rho_a < net.min_channel:
        return [
            Finding(
                ("network",),
                f"no room for the spokes: they would run from {net.rho_a * 1e3:.2f} to"
                f" {net.rho_b * 1e3:.2f} mm (hub and manifold rings take the rest)",
            )
        ]
    if net.dtheta > WIDE_SPOKE:
        out.append(
            Finding(
                key,
                f"spokes of {math.degrees(net.dtheta):.4g} deg: the model treats each spoke as a"
                f" locally uniform tube, valid while the spoke angle is small (below about"
                f" {math.degrees(WIDE_SPOKE):.0f} deg); expect a different cone",
                "warning",
            )
        )
    pitch = 2.0 * net.rho_a * math.sin(0.5 * net.dtheta)  # seam centre lines at rho_a
    clear = net.width(net.rho_a)
    if pitch <= net.seam_width:
        out.append(
            Finding(
                key,
                f"the spoke seams overlap at their inner end (rho = {net.rho_a * 1e3:.2f} mm):"
                f" {pitch * 1e3:.2f} mm apart, less than the {net.seam_width * 1e3:.2f} mm seam;"
                " use fewer spokes or a larger inner radius",
            )
        )
    elif clear < net.min_channel - 1e-9:
        out.append(
            Finding(
                key,
                f"the {net.spokes} spokes leave a {clear * 1e3:.2f} mm channel at their inner end"
                f" (rho = {net.rho_a * 1e3:.2f} mm: rho dtheta minus the"
                f" {net.seam_width * 1e3:.2f} mm seam), narrower than the iron tip /"
                f" network.min_channel ({net.min_channel * 1e3:.2f} mm); use fewer spokes or a"
                " larger inner radius",
            )
        )
    for name, value in (("hub", net.hub), ("manifold", net.manifold)):
        if value is not None and value < tip - 1e-9:
            where = ("network", "hub") if name == "hub" else ("network", "manifold", "width")
            out.append(
                Finding(
                    where,
                    f"the {name} ring ({value * 1e3:.2f} mm clear) is narrower than the iron tip"
                    f" (rig.tip_diameter {tip * 1e3:.2f} mm): the iron cannot leave it open",
                )
            )
    return out


def _feed_findings(net: RadialNetwork) -> list[Finding]:
    if net.hub is not None:
        return []
    if net.manifold is None:
        return [
            Finding(
                ("network",),
                "nothing feeds the spokes: the inlet opens into spoke 0 only; add a `manifold`"
                " (a ring by the outer seal) or a `hub` (a ring inside the spokes)",
            )
        ]
    short = set(net.manifold_seams())
    fed = [j for j in range(net.spokes) if j == 0 or j in short or (j + 1) % net.spokes in short]
    unfed = [j for j in range(net.spokes) if j not in fed]
    if not unfed:
        return []
    return [
        Finding(
            ("network", "manifold", "span"),
            f"the manifold ({math.degrees(net.manifold_span):.4g} deg) does not reach"
            f" {span(unfed, 'spoke')}: they would stay flat; widen `span` to 360 deg or add a"
            " `hub`",
        )
    ]


def _face_findings(spec: RadialDesignSpec, strip: Design) -> tuple[list[Finding], int]:
    stiff = spec.network.stiffening
    n = len(strip.network.tubes)
    faces = stiff.faces if stiff is not None else "none"
    if strip.recto.bending_stiffness != strip.verso.bending_stiffness:
        return [
            Finding(
                ("sheets",),
                f"the sheets differ (B recto {strip.recto.bending_stiffness * 1e3:.4g}, B verso"
                f" {strip.verso.bending_stiffness * 1e3:.4g} mN*m): this {_NOT_A_CONE}, or curls"
                " the faces unequally; a radial layout needs equal sheets",
            )
        ], 1
    if faces == "none":
        return [], 1
    path = ("network", "stiffening", "faces")
    if not isinstance(faces, Alternate):
        what = f"`{faces}` on every spoke" if isinstance(faces, str) else "a list of faces"
        return [
            Finding(
                path,
                f"{what}: a stiffening that does not alternate {_NOT_A_CONE}; use {{alternate: n}}",
            )
        ], 1
    period = 2 * faces.alternate
    if n % period:
        return [
            Finding(
                path,
                f"alternating every {faces.alternate} spokes (period {period}) does not close"
                f" around {n} spokes: the net curl would not vanish; use a spoke count that is a"
                f" multiple of {period}",
            )
        ], period
    return [], period


def radial_findings(
    spec: RadialDesignSpec, strip: Design
) -> tuple[RadialNetwork | None, list[Any]]:
    """The radial network of ``spec`` (None on errors) and every finding of its rules."""
    net_spec = spec.network
    out = _count_findings(spec)
    if net_spec.rings is not None:
        out.append(
            Finding(
                ("network", "rings"),
                "concentric rings are not modelled: azimuthal channels lengthen their circles"
                " beyond 2 pi rho and buckle (see docs/radial.md)",
            )
        )
    faces, period = _face_findings(spec, strip)
    out += faces
    n, dtheta = spoke_count(net_spec)
    manifold = net_spec.manifold
    net = RadialNetwork(
        rho_in=net_spec.rho_in,
        rho_out=net_spec.rho_out,
        spokes=n,
        dtheta=dtheta,
        seam_width=net_spec.seam_width,
        hub=net_spec.hub,
        manifold=manifold.width if manifold is not None else None,
        manifold_span=min(manifold.span, TWO_PI) if manifold is not None else TWO_PI,
        min_channel=strip.network.min_channel,
        period=period,
    )
    out += _width_findings(spec, net, strip.rig.tip_diameter)
    out += _feed_findings(net)
    if net.manifold is None:
        room = 2.0 * net.rho_out * math.sin(0.5 * dtheta) - net.seam_width
        if strip.inlet.width > room:
            out.append(
                Finding(
                    ("inlet",),
                    f"the inlet ({strip.inlet.width * 1e3:.2f} mm) is wider than spoke 0 at the"
                    f" outer seal ({room * 1e3:.2f} mm clear): add a `manifold` or a smaller"
                    " connector",
                )
            )
    return (None if any(f.severity == "error" for f in out) else net), out
