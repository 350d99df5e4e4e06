"""The design file format, version 1, as strict frozen pydantic models.

The models mirror the YAML one to one (see ``designs/`` and ``tubenet init``
for commented examples); quantities are validated into SI floats. Semantic
checks that need several fields (laminates, widths against the iron tip,
model validity) live in ``tubenet_cli.design.checks``; geometry checks in
``tubenet_cli.fabrication.airtight``. ``tubenet schema`` prints
``DesignSpec.model_json_schema()``.
"""

from __future__ import annotations

from typing import Annotated, Any, Literal

from pydantic import BaseModel, ConfigDict, Field, Strict, field_validator, model_validator

from tubenet_cli.design.material_entry import MaterialEntrySpec
from tubenet_cli.design.quantities import (
    Angle,
    ArealDensity,
    BendingStiffness,
    Duration,
    Length,
    Mass,
    Modulus,
    Pressure,
    Speed,
    Temperature,
)
from tubenet_cli.design.target_spec import HelixTargetSpec, TargetSpec

__all__ = [
    "MaterialSpec",
    "PatchSpec",
    "SheetsSpec",
    "TubesSpec",
    "StiffeningSpec",
    "ZoneSpec",
    "SeamSpec",
    "NetworkSpec",
    "InletSpec",
    "SweepSpec",
    "PressuresSpec",
    "RigSpec",
    "DesignSpec",
    "design_json_schema",
]

FaceName = Literal["recto", "verso"]
FaceOrNone = Literal["recto", "verso", "none"]
NAME_PATTERN = r"^[A-Za-z0-9][A-Za-z0-9 _.+/()-]*$"
Int = Annotated[int, Strict()]
"""An integer written as one: ``true`` or ``3.0`` is refused (YAML booleans are not counts)."""
Bool = Annotated[bool, Strict()]
"""``true`` / ``false`` only (not 1, "yes")."""
PositivePressure = Annotated[Pressure, Field(gt=0)]
"""A gauge pressure to predict; the CLI's ``--pressure`` uses the same type."""
PositiveLength = Annotated[Length, Field(gt=0)]


def _no_items() -> list[Any]:
    """A new empty list: the default of a list field (not ``list`` itself: pydantic reads a
    builtin factory's signature from its text, through ``tokenize``, 1.5 ms at start-up)."""
    return []


def _no_entries() -> dict[str, Any]:
    """A new empty mapping: the default of a mapping field (as :func:`_no_items`)."""
    return {}


class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True, populate_by_name=True)


class MaterialSpec(_Strict):
    """A sheet: a library ``material`` name, or explicit properties.

    Explicit properties: ``bending_stiffness`` (B per unit length) or
    ``youngs_modulus`` + ``poisson_ratio``; ``thickness`` is needed for the
    slenderness check and for laminates; ``areal_density`` (mass per unit
    area) for self-weight under load. Explicit values override the library's.
    """

    material: str | None = Field(None, description="name from `tubenet materials`")
    bending_stiffness: BendingStiffness | None = None
    youngs_modulus: Modulus | None = None
    poisson_ratio: float | None = Field(None, ge=0.0, lt=0.5)
    thickness: Length | None = Field(None, gt=0)
    areal_density: ArealDensity | None = Field(
        None,
        gt=0,
        description="mass per unit area, e.g. '220 g/m2' (self-weight in `tubenet load`)",
    )

    @model_validator(mode="after")
    def _enough_to_know_b(self) -> MaterialSpec:
        if (
            self.material is None
            and self.bending_stiffness is None
            and (self.youngs_modulus is None or self.thickness is None)
        ):
            raise ValueError(
                "give a library `material`, or `bending_stiffness`, or "
                "`youngs_modulus` with `thickness`"
            )
        return self


def _name_to_material(value: Any) -> Any:
    return {"material": value} if isinstance(value, str) else value


class PatchSpec(MaterialSpec):
    """A stiffening patch kind: its material, margin and measured override."""

    margin: Length = Field(1.5e-3, ge=0, description="inset of the patch from the seams")
    measured_stiffness: BendingStiffness | None = Field(
        None, gt=0, description="measured B of sheet + patch; replaces the laminate estimate"
    )


class SheetsSpec(_Strict):
    """The two welded sheets: ``recto`` on top (facing the iron), ``verso`` below."""

    recto: MaterialSpec
    verso: MaterialSpec

    @field_validator("recto", "verso", mode="before")
    @classmethod
    def _names(cls, value: Any) -> Any:
        return _name_to_material(value)


class TubesSpec(_Strict):
    """Tube widths: one value with ``count``, a list (one per tube), or ``repeat``."""

    count: Int | None = Field(None, ge=1, le=10000)  # issue 12: 5000-tube networks are benchmarked
    width: Length | list[Length] | None = None
    repeat: list[Length] | None = Field(None, min_length=1)

    @model_validator(mode="after")
    def _one_form(self) -> TubesSpec:
        given = self.width if isinstance(self.width, list) else [self.width]
        if any(w is not None and w <= 0 for w in [*given, *(self.repeat or [])]):
            raise ValueError("tube widths must be positive")
        if (self.width is None) == (self.repeat is None):
            raise ValueError("give either `width` (one value or a list) or `repeat` (a list)")
        if isinstance(self.width, list):
            if not self.width:
                raise ValueError("`width` list is empty")
            if self.count is not None and self.count != len(self.width):
                raise ValueError(
                    f"`count` is {self.count} but `width` lists {len(self.width)} widths"
                )
        elif self.count is None:
            raise ValueError("`count` is required with a single `width` or with `repeat`")
        return self

    def widths(self) -> list[float]:
        """The width of every tube, m."""
        if isinstance(self.width, list):
            return list(self.width)
        pattern = self.repeat if self.repeat is not None else [self.width]
        assert self.count is not None
        return [pattern[i % len(pattern)] for i in range(self.count)]  # type: ignore[misc]


class Alternate(_Strict):
    """Blocks of ``period`` tubes patched on one face, then the other."""

    alternate: Int = Field(ge=1)
    start: FaceName = "recto"


class StiffeningSpec(_Strict):
    """Which face of which tube of a zone carries which patch."""

    patch: str = Field(description="a key of the top-level `patches`")
    faces: FaceOrNone | Annotated[list[FaceOrNone], Field(min_length=1)] | Alternate = "recto"

    def face_of(self, i: int) -> str:
        """Face ('recto', 'verso' or 'none') of the zone's i-th tube."""
        if isinstance(self.faces, str):
            return self.faces
        if isinstance(self.faces, list):
            return self.faces[i % len(self.faces)]
        block = (i // self.faces.alternate) % 2
        other = "verso" if self.faces.start == "recto" else "recto"
        return self.faces.start if block == 0 else other


class ZoneSpec(_Strict):
    """Consecutive tubes with their own widths, pitch angle and patches."""

    name: str = Field(pattern=NAME_PATTERN)
    tubes: TubesSpec
    pitch_angle: Angle = Field(0.0, description="alpha, within +-80 deg")
    stiffening: StiffeningSpec | None = None


class SeamSpec(_Strict):
    """An extra straight weld from ``from`` to ``to`` (x, y in the network frame)."""

    start: tuple[Length, Length] = Field(alias="from")
    end: tuple[Length, Length] = Field(alias="to")


class NetworkSpec(_Strict):
    """Tube network: a single zone (``tubes``...) or a list of ``zones``."""

    length: Length = Field(gt=0, description="tube length along the tube axis")
    seam_width: Length = Field(1.0e-3, gt=0)
    connection: Literal["serpentine", "manifold"] = "serpentine"
    min_channel: Length | None = Field(None, gt=0, description="default: the iron tip diameter")
    registration_marks: Bool = False
    tubes: TubesSpec | None = None
    pitch_angle: Angle | None = None
    stiffening: StiffeningSpec | None = None
    zones: list[ZoneSpec] | None = Field(None, min_length=1)
    extra_seams: list[SeamSpec] = Field(default_factory=_no_items)

    @model_validator(mode="after")
    def _tubes_or_zones(self) -> NetworkSpec:
        if self.tubes is None and self.zones is None:
            raise ValueError("one of `tubes` (one zone) or `zones` (a list) is required")
        if self.tubes is not None and self.zones is not None:
            raise ValueError("give either `tubes` (one zone) or `zones` (a list), not both")
        if self.zones is not None and (self.pitch_angle is not None or self.stiffening):
            raise ValueError("with `zones`, set `pitch_angle` and `stiffening` in each zone")
        return self

    def zone_list(self) -> list[ZoneSpec]:
        """The zones, a single one named 'main' for the shorthand form."""
        if self.zones is not None:
            return self.zones
        assert self.tubes is not None
        return [
            ZoneSpec.model_construct(
                name="main",
                tubes=self.tubes,
                pitch_angle=self.pitch_angle or 0.0,
                stiffening=self.stiffening,
            )
        ]


class InletSpec(_Strict):
    """The air inlet: a luer connector size or a custom channel width."""

    connector: Literal["luer-3/32", "luer-1/8", "custom"] = "luer-3/32"
    width: Length | None = Field(None, gt=0, description="channel width (custom only)")
    length: Length | None = Field(None, gt=0, description="default 7.5 mm (paper)")
    side: Literal["left", "right"] = "right"

    @model_validator(mode="after")
    def _width_iff_custom(self) -> InletSpec:
        if self.connector == "custom" and self.width is None:
            raise ValueError("a `custom` inlet needs a `width`")
        if self.connector != "custom" and self.width is not None:
            raise ValueError(f"`width` is set by the {self.connector} connector; use `custom`")
        return self


class SweepSpec(_Strict):
    """A pressure sweep from ``from`` to ``to`` in ``steps`` points."""

    start: Pressure = Field(alias="from", gt=0)
    stop: Pressure = Field(alias="to", gt=0)
    steps: Int = Field(ge=2, le=100_000)  # design.pressure_limits.MAX_PRESSURES
    spacing: Literal["linear", "log"] = "linear"


class PressuresSpec(_Strict):
    """Gauge pressures to predict: a list of ``values`` and/or a ``sweep``."""

    values: list[PositivePressure] = Field(default_factory=_no_items)
    sweep: SweepSpec | None = None

    @model_validator(mode="after")
    def _some(self) -> PressuresSpec:
        if not self.values and self.sweep is None:
            raise ValueError("give `values` and/or a `sweep`")
        return self


class RigSpec(_Strict):
    """The soldering rig (paper Supp. B); defaults are the paper's settings.

    Signs are checked here; plausible ranges (hard and typical, with their
    sources) in ``tubenet_cli.fabrication.rig_limits``.
    """

    seam_speed: Speed = Field(300e-3 / 60, gt=0)
    travel_speed: Speed = Field(3000e-3 / 60, gt=0)
    plunge_speed: Speed = Field(300e-3 / 60, gt=0)
    temperature: Temperature = Field(450.0, gt=20, le=600)
    weight: Mass = Field(0.300, gt=0, le=20)
    travel_height: Length = Field(5e-3, gt=0)
    seal_height: Length = Field(0.0, ge=0)
    park_height: Length = Field(
        30e-3, gt=0, description="tip height for operator prompts and at the end"
    )
    dwell: Duration = Field(0.5, ge=0, le=600)
    passes: Int = Field(1, ge=1, le=20)
    overlap: Length = Field(2e-3, ge=0)
    lead: Length = Field(0.0, ge=0)
    tip_diameter: Length = Field(1.6e-3, gt=0)
    bed_size: tuple[PositiveLength, PositiveLength] = (800e-3, 750e-3)
    origin: tuple[Length, Length] | None = Field(
        None,
        description="bed position of the design's (0, 0), the zero mark (zero: by-hand only);"
        " default: auto, 10 mm margin",
    )
    zero: Literal["by-hand", "homed"] = Field(
        "by-hand",
        description="by-hand: the cold tip is placed on the zero mark before the job, G92"
        " (paper); homed: G28, then jog the cold tip to the zero mark, G10 L20 (no rig.origin)",
    )
    temperature_control: Literal["station", "firmware"] = "station"
    tool: Int = Field(0, ge=0, le=49)
    heater_limit: Temperature = Field(
        285.0,
        gt=20,
        description="the board's heater limit (RRF M143; 285 C by default in RRF 3.3)",
    )


class DesignSpec(_Strict):
    """A tubenet design file, format version 1."""

    format: Literal[1] = Field(description="design format version")
    name: str = Field(pattern=NAME_PATTERN, max_length=80)
    description: str = ""
    sheets: SheetsSpec
    patches: dict[str, PatchSpec] = Field(default_factory=_no_entries)
    network: NetworkSpec
    inlet: InletSpec = Field(default_factory=InletSpec)
    pressures: PressuresSpec | None = Field(
        None, description="gauge pressures to predict; optional when `predict -p` gives them"
    )
    rig: RigSpec = Field(default_factory=RigSpec)
    targets: list[TargetSpec] = Field(
        default_factory=_no_items, description="what the network should do (tubenet design)"
    )
    materials: dict[str, MaterialEntrySpec] = Field(
        default_factory=_no_entries,
        description="the design's own materials (library entry format); a library name "
        "needs `override: true`",
    )
    materials_file: str | None = Field(
        None, min_length=1, description="a materials file, relative to this design file"
    )

    @field_validator("format", mode="before")
    @classmethod
    def _format_is_a_number(cls, value: Any) -> Any:
        if isinstance(value, bool):
            raise ValueError(f"format is the number 1, got {value!r}")
        return value


_MODELS: tuple[type[BaseModel], ...] = (
    MaterialSpec,
    PatchSpec,
    SheetsSpec,
    TubesSpec,
    Alternate,
    StiffeningSpec,
    ZoneSpec,
    SeamSpec,
    NetworkSpec,
    InletSpec,
    SweepSpec,
    PressuresSpec,
    RigSpec,
    TargetSpec,
    HelixTargetSpec,
    DesignSpec,
    MaterialEntrySpec,
)


def design_json_schema() -> dict[str, Any]:
    """JSON Schema (draft 2020-12) of the design format, for editors and CI.

    Standard keywords only (see ``tubenet_cli.design.json_schema``).
    """
    from tubenet_cli.design.json_schema import design_json_schema as build

    return build()
