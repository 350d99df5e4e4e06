"""The validated radial design: spokes between two seal circles (paper Fig. 5e).

``load_radial_data`` validates a ``network.layout: radial`` file with the
same pipeline as a strip design (schema -> resolve -> checks, every problem
located by file:line key): the sheets, patches, inlet, rig and pressures are
resolved by :func:`tubenet_cli.design.resolve.resolve` on the *spoke strip*
-- the N spokes laid side by side as N tubes, each as wide as a spoke at its
inner end -- and the radial rules come on top (:mod:`.radial_checks`).

A spoke spanning dtheta has the local width W(rho) = rho dtheta - e_seam
(each spoke a locally uniform tube: valid while dtheta << 1).
"""

from __future__ import annotations

import dataclasses
import math
import re
from dataclasses import dataclass
from typing import Any

from pydantic import ValidationError

from tubenet_cli.design.errors import DesignError, Problem
from tubenet_cli.design.layout import Design
from tubenet_cli.design.layout_kind import is_radial_file
from tubenet_cli.design.radial_spec import RadialDesignSpec, RadialNetworkSpec
from tubenet_cli.design.schema import DesignSpec, NetworkSpec, TubesSpec
from tubenet_cli.design.yaml_source import Positions

__all__ = [
    "RadialNetwork",
    "RadialDesign",
    "load_radial",
    "load_radial_data",
    "is_radial_file",
    "spoke_count",
    "spoke_words",
]

TWO_PI = 2.0 * math.pi


@dataclass(frozen=True)
class RadialNetwork:
    """Geometry of a radial network (SI).

    Attributes:
        rho_in, rho_out: inner and outer seal circle radii (centre lines), m.
        spokes: number of spokes N.
        dtheta: angle of one spoke, rad (2 pi / N).
        seam_width: e_seam, m.
        hub: clear width of the hub ring channel, m (None: no hub).
        manifold: clear width of the outer ring manifold, m (None: none).
        manifold_span: angle of the manifold ring, centred on the inlet, rad.
        min_channel: narrowest allowed air channel, m.
        period: tubes per period of the face pattern (2 n for alternate n,
            1 for unpatched symmetric sheets).
    """

    rho_in: float
    rho_out: float
    spokes: int
    dtheta: float
    seam_width: float
    hub: float | None
    manifold: float | None
    manifold_span: float
    min_channel: float
    period: int

    @property
    def rho_a(self) -> float:
        """Radius where the spoke seams start (inner seal, or past the hub ring), m."""
        return self.rho_in + (self.hub + self.seam_width if self.hub is not None else 0.0)

    @property
    def rho_b(self) -> float:
        """Radius where the spoke seams end (outer seal, or before the manifold), m."""
        m = self.manifold
        return self.rho_out - (m + self.seam_width if m is not None else 0.0)

    def width(self, rho: float) -> float:
        """W(rho) = rho dtheta - e_seam, the spoke's local width (issue 26 model), m.

        Its seams' centre lines are rho dtheta apart; the seam takes e_seam.
        """
        return rho * self.dtheta - self.seam_width

    def manifold_seams(self) -> list[int]:
        """Spoke seams that stop short at the manifold ring (within its span)."""
        if self.manifold is None:
            return []
        inlet = 0.5 * self.dtheta
        half = 0.5 * self.manifold_span
        out = []
        for k in range(self.spokes):
            gap = abs(math.remainder(k * self.dtheta - inlet, TWO_PI))
            if gap <= half + 1e-12:
                out.append(k)
        return out


@dataclass(frozen=True)
class RadialDesign:
    """A validated radial design.

    Attributes:
        strip: the spoke strip (a strip :class:`Design` of N tubes, each as
            wide as a spoke at ``rho_a``; sheets, patches, inlet, rig,
            pressures); fabrication checks name it for file and rig.
        radial: the radial geometry.
    """

    strip: Design
    radial: RadialNetwork

    @property
    def name(self) -> str:
        """The design's name."""
        return self.strip.name

    @property
    def source(self) -> str:
        """The design file's path."""
        return self.strip.source

    @property
    def pressures(self) -> tuple[float, ...]:
        """Gauge pressures, Pa, ascending."""
        return self.strip.pressures


def spoke_count(net: RadialNetworkSpec) -> tuple[int, float]:
    """(N, dtheta) from ``spokes`` and/or ``spoke_angle`` (consistency in the checks)."""
    if net.spokes is not None:
        return net.spokes, TWO_PI / net.spokes
    assert net.spoke_angle is not None
    n = max(round(TWO_PI / net.spoke_angle), 1)
    return n, net.spoke_angle


def _strip_spec(spec: RadialDesignSpec) -> Any:
    """The spoke strip as a strip DesignSpec (constructed, the fields already valid)."""
    net = spec.network
    n, dtheta = spoke_count(net)
    rho_a = net.rho_in + ((net.hub or 0.0) + net.seam_width if net.hub else 0.0)
    rho_b = net.rho_out - (net.manifold.width + net.seam_width if net.manifold else 0.0)
    strip_net = NetworkSpec.model_construct(
        length=max(rho_b - rho_a, 1e-6),
        seam_width=net.seam_width,
        connection="manifold",
        min_channel=net.min_channel,
        tubes=TubesSpec.model_construct(count=n, width=rho_a * dtheta, repeat=None),
        stiffening=net.stiffening,
    )
    fields = {k: getattr(spec, k) for k in type(spec).model_fields if k != "network"}
    return DesignSpec.model_construct(**fields, network=strip_net)


def _widened(strip: Design, width: float) -> Design:
    """The spoke strip with every tube ``width`` wide (seam centre lines), m."""
    tubes = tuple(dataclasses.replace(t, width=width) for t in strip.network.tubes)
    return dataclasses.replace(strip, network=dataclasses.replace(strip.network, tubes=tubes))


def spoke_words(message: str) -> str:
    """A strip check's message about tubes, worded for spokes."""
    return message.replace("tubes ", "spokes ", 1).replace("tube ", "spoke ", 1)


def _to_problems(findings: list[Any], pos: Positions, source: str) -> list[Problem]:
    from tubenet_cli.design.loader import _located

    out = []
    for f in findings:
        path = tuple(f.path)
        if path[:2] == ("network", "tubes"):
            path = ("network", "spokes")
        message = spoke_words(f.message)
        out.append(_located(dataclasses.replace(f, path=path, message=message), pos, source))
    return out


def load_radial_data(data: Any, pos: Positions, source: str) -> tuple[RadialDesign, list[Problem]]:
    """Validate a radial design's parsed YAML: schema, resolve, strip and radial checks.

    Raises:
        DesignError: listing every error (and the warnings found so far).
    """
    from tubenet_cli.design.checks import check_design
    from tubenet_cli.design.loader import _schema_problems, design_catalog
    from tubenet_cli.design.radial_checks import radial_findings
    from tubenet_cli.design.resolve import resolve

    try:
        spec = RadialDesignSpec.model_validate(data)
    except ValidationError as error:
        errors = list(error.errors())
        problems = _schema_problems(errors, data, pos, source, RadialDesignSpec)  # type: ignore[arg-type]
        raise DesignError(sorted(problems, key=lambda p: (p.line or 0, p.column or 0))) from None
    except (RecursionError, OverflowError, ValueError, TypeError) as error:
        raise DesignError([Problem(source, "", f"unusable value: {error}")]) from None
    catalog = design_catalog(spec, data, pos, source)
    strip, findings = resolve(_strip_spec(spec), source, catalog)
    radial = None
    if strip is not None:
        radial, more = radial_findings(spec, strip)
        findings += more
        if radial is not None and not any(f.severity == "error" for f in findings):
            flat = "both sheets are equally stiff"  # a strip's warning; radial spokes still shrink
            kept: dict[tuple[Any, ...], Any] = {}  # the wide end's finding replaces the narrow's
            for width in (radial.width(radial.rho_a), radial.width(radial.rho_b)):
                for f in check_design(_widened(strip, width + radial.seam_width), catalog):
                    if not f.message.startswith(flat):
                        kept[(f.path, f.severity, re.sub(r"[-+.\de]+", "#", f.message))] = f
            findings += list(kept.values())
    if strip is not None:
        from tubenet_cli.design.targets import resolve_targets

        targets, target_findings = resolve_targets(spec.targets, [], layout="radial")
        findings += target_findings
        strip = dataclasses.replace(strip, targets=targets)
    problems = _to_problems(findings, pos, source)
    if any(p.severity == "error" for p in problems) or strip is None or radial is None:
        raise DesignError(problems)
    return RadialDesign(strip, radial), problems


def load_radial(path: str) -> tuple[RadialDesign, list[Problem]]:
    """Read and validate a radial design file; return (design, warnings).

    Raises:
        DesignError: every error, located (a goal with free parameters is refused).
    """
    from tubenet_cli.design.goal import read_goal

    goal = read_goal(path)
    if goal.free:
        from tubenet_cli.design.loader import _goal_error

        raise _goal_error(goal.free, goal.source)
    return load_radial_data(goal.data, goal.positions, goal.source)
