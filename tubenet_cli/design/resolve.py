"""From the validated file (DesignSpec) to the Design used by every stage.

Resolves library materials, computes the laminate B of every patched face
(``tubenet_cli.design.laminate``), expands zones into tubes and builds the
pressure list. Problems are returned as ``(key path, message, severity)``
so the loader can point them at lines of the file.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from tubenet_cli.design.laminate import laminate_stiffness, plate_modulus_from_b
from tubenet_cli.design.layout import Design, Inlet, Network, Patch, Rig, Sheet, Tube, Zone
from tubenet_cli.design.materials import LibraryMaterial, library
from tubenet_cli.design.schema import DesignSpec, MaterialSpec, PatchSpec

__all__ = ["Finding", "resolve", "INLETS"]

# Luer connectors: channel width and length (paper Supp. H: 6.75 mm x 7.5 mm
# for 3/32 in; 1/8 in scaled by the barb diameter ratio 4/3).
INLETS = {"luer-3/32": (6.75e-3, 7.5e-3), "luer-1/8": (9.0e-3, 7.5e-3)}


@dataclass(frozen=True)
class Finding:
    """A problem found while resolving: key path, message, severity, and the code of its
    rule where a caller decides on it (``notices.OUTSIDE_MODEL``), else None."""

    path: tuple[Any, ...]
    message: str
    severity: str = "error"
    code: str | None = None


@dataclass(frozen=True)
class _Layer:
    sheet: Sheet
    plate_modulus: float | None


class _Resolver:
    def __init__(self, catalog: dict[str, LibraryMaterial]) -> None:
        self.findings: list[Finding] = []
        self.catalog = catalog

    def fail(self, path: tuple[Any, ...], message: str, severity: str = "error") -> None:
        self.findings.append(Finding(path, message, severity))

    def material(self, spec: MaterialSpec, path: tuple[Any, ...]) -> _Layer | None:
        """B, thickness and plate modulus of a sheet or patch material."""
        b = t = e_plate = rho = None
        name = spec.material or "custom"
        if spec.material is not None:
            entry = self.catalog.get(spec.material)
            if entry is None:
                import difflib  # only for an unknown material (1 ms of every start-up)

                close = difflib.get_close_matches(spec.material, sorted(self.catalog), n=3)
                hint = f"; did you mean {', '.join(close)}?" if close else ""
                self.fail(
                    (*path, "material"),
                    f"unknown material {spec.material!r}{hint} "
                    "(`tubenet materials` lists the library; a design can add its own "
                    "under `materials:`)",
                )
                return None
            b, t, e_plate = entry.bending_stiffness, entry.thickness, entry.plate_modulus
            rho = entry.areal_density
        if spec.thickness is not None:
            if rho is not None and t is not None:  # same material, other gauge: same volume density
                rho *= spec.thickness / t
            t = spec.thickness
        if spec.areal_density is not None:
            rho = spec.areal_density
        if spec.youngs_modulus is not None:
            nu = spec.poisson_ratio if spec.poisson_ratio is not None else 0.35
            e_plate = spec.youngs_modulus / (1 - nu**2)
        if spec.bending_stiffness is not None:
            b = spec.bending_stiffness
            e_plate = plate_modulus_from_b(b, t) if t is not None else None
        elif e_plate is not None and t is not None:
            b = e_plate * t**3 / 12.0  # plate stiffness E t^3 / (12 (1 - nu^2))
        if b is None:
            self.fail(path, "`youngs_modulus` needs a `thickness`")
            return None
        if b <= 0:
            self.fail(path, "bending stiffness must be positive")
            return None
        return _Layer(Sheet(name, b, t, rho), e_plate)

    def patch(
        self, spec: PatchSpec, base: _Layer, face: str, path: tuple[Any, ...]
    ) -> Patch | None:
        """The patch on a face of sheet ``base``, with the laminate B."""
        layer = self.material(spec, path)
        if layer is None:
            return None
        if spec.measured_stiffness is not None:
            laminate = spec.measured_stiffness
            if laminate < base.sheet.bending_stiffness:
                self.fail(
                    (*path, "measured_stiffness"),
                    f"measured B of sheet + patch ({laminate * 1e3:.4g} mN*m) is below "
                    f"the bare {face} sheet's ({base.sheet.bending_stiffness * 1e3:.4g} "
                    "mN*m): a patch cannot soften a face",
                )
        elif None in (
            base.plate_modulus,
            layer.plate_modulus,
            base.sheet.thickness,
            layer.sheet.thickness,
        ):
            self.fail(
                path,
                f"the laminate B needs the thickness of the {face} sheet and of the "
                "patch; give them, or a `measured_stiffness`",
            )
            return None
        else:
            laminate = laminate_stiffness(
                [
                    (base.plate_modulus, base.sheet.thickness),  # type: ignore[list-item]
                    (layer.plate_modulus, layer.sheet.thickness),  # type: ignore[list-item]
                ]
            )
        measured = spec.measured_stiffness is not None
        return Patch(layer.sheet, face, spec.margin, laminate, str(path[-1]), measured)  # type: ignore[arg-type]


def _pressures(spec: DesignSpec) -> tuple[float, ...]:
    if spec.pressures is None:
        return ()
    values = list(spec.pressures.values)
    sweep = spec.pressures.sweep
    if sweep is not None:
        space = np.geomspace if sweep.spacing == "log" else np.linspace
        values += [float(p) for p in space(sweep.start, sweep.stop, sweep.steps)]
    return tuple(sorted(set(values)))


def resolve(
    spec: DesignSpec, source: str, catalog: dict[str, LibraryMaterial] | None = None
) -> tuple[Design | None, list[Finding]]:
    """Build the Design; return it (None on errors) and every finding.

    ``catalog``: the materials by name (default: the library alone; the loader
    passes the library merged with the design's ``materials_file`` and ``materials:``).
    """
    r = _Resolver(library() if catalog is None else catalog)
    recto = r.material(spec.sheets.recto, ("sheets", "recto"))
    verso = r.material(spec.sheets.verso, ("sheets", "verso"))
    tubes: list[Tube] = []
    zones: list[Zone] = []
    zone_key = ("network", "zones") if spec.network.zones is not None else ("network",)
    for zi, zone in enumerate(spec.network.zone_list()):
        zpath = (*zone_key, zi) if spec.network.zones is not None else zone_key
        if abs(zone.pitch_angle) > math.radians(80) + 1e-12:
            r.fail(
                (*zpath, "pitch_angle"),
                f"pitch angle {math.degrees(zone.pitch_angle):.1f} deg is outside -80..80 deg",
            )
        zones.append(Zone(zone.name, len(tubes), len(zone.tubes.widths()), zone.pitch_angle))
        stiff = zone.stiffening
        if stiff is not None and stiff.patch not in spec.patches:
            known = ", ".join(sorted(spec.patches)) or "none defined"
            r.fail(
                (*zpath, "stiffening", "patch"), f"unknown patch {stiff.patch!r} (patches: {known})"
            )
            stiff = None
        for i, width in enumerate(zone.tubes.widths()):
            if recto is None or verso is None:
                break
            face = stiff.face_of(i) if stiff is not None else "none"
            patch = None
            if face != "none" and stiff is not None:
                base = recto if face == "recto" else verso
                patch = r.patch(spec.patches[stiff.patch], base, face, ("patches", stiff.patch))
            b_r, b_v = recto.sheet.bending_stiffness, verso.sheet.bending_stiffness
            if patch is not None:
                b_r = patch.laminate_stiffness if face == "recto" else b_r
                b_v = patch.laminate_stiffness if face == "verso" else b_v
            tubes.append(
                Tube(
                    len(tubes),
                    zone.name,
                    width,
                    zone.pitch_angle,
                    b_r,
                    b_v,
                    recto.sheet.thickness,
                    verso.sheet.thickness,
                    patch,
                )
            )
    names = [z.name for z in zones]
    for name in {n for n in names if names.count(n) > 1}:
        r.fail(("network", "zones"), f"zone name {name!r} is used twice")
    if any(f.severity == "error" for f in r.findings) or recto is None or verso is None:
        return None, r.findings
    rig_spec = spec.rig
    rig = Rig(
        **{k: getattr(rig_spec, k) for k in Rig.__dataclass_fields__ if k != "given"},
        given=frozenset(rig_spec.model_fields_set),
    )
    if spec.inlet.connector == "custom":
        assert spec.inlet.width is not None  # enforced by InletSpec
        width, length = spec.inlet.width, 7.5e-3
    else:
        width, length = INLETS[spec.inlet.connector]
    inlet = Inlet(spec.inlet.connector, width, spec.inlet.length or length, spec.inlet.side)
    net = spec.network
    network = Network(
        length=net.length,
        seam_width=net.seam_width,
        connection=net.connection,
        tubes=tuple(tubes),
        zones=tuple(zones),
        min_channel=net.min_channel or rig.tip_diameter,
        registration_marks=net.registration_marks,
        extra_seams=tuple((s.start, s.end) for s in net.extra_seams),
    )
    design = Design(
        spec.name,
        spec.description,
        source,
        recto.sheet,
        verso.sheet,
        network,
        inlet,
        _pressures(spec),
        rig,
    )
    return design, r.findings
