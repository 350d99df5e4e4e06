"""The junctions of a network after contact, from the rod model with contact (issue 9).

For every interior seam past first contact and each of its two tubes, the
junction state (angle, W_eff, H_eff, stiffness with contact, opening angle)
comes from :func:`tubenet_cli.physics.contact.curve.contact_curve`: the tube
between mirror walls (Supp. E, exact for identical neighbours).

Neighbours that differ (width, r, B+, stiff face): both half sections solved
as one problem (:func:`tubenet_cli.physics.contact.sites_curve.sites_curve`:
a shared contact point, then a shared arc; each half a free body), B mapped
into A's seam frame by the reflection across the seam's perpendicular
bisector when their soft sheets are on the same face, by the rotation by pi
about its midpoint when the stiff faces are on opposite sheets (alternating
patterns: A's soft rod against B's stiff one, or the reverse). Started from
the pair's first contact found by :mod:`.contact`, cached per pair type (the
dimensionless :class:`~tubenet_cli.physics.contact.pair.PairKey`), side and
P*; stiffness with contact and opening angles come from the same solution.
Measured on designs/graded-widths.yaml (bench/pair_graded_widths.py): its
sweep (10-80 kPa) stays below every first contact (256 kPa and up), so
nothing changes there; past contact (to 8 MPa) the former per-tube
approximation below was off by up to 0.015, 0.024, 0.029, 0.033 rad at seams
1, 2, 3, 5 (the wider tube turned too far, the narrower not far enough). No
opposite-face seam of the shipped designs touches (alternating-lifter,
lifter, graded-widths: searched to 5.79, 1.17, 0.99 MPa; bench/RESULTS.md,
"Issue 20, opposite faces").

Any pair the solvers cannot follow (a contact that would pull, a second
site closing later, a stalled continuation) keeps the former approximation,
and says so in :attr:`JunctionContact.source` ("approximation"): each tube
against its *own* mirror wall, with an effective seam ratio e_eff/W chosen
so that this mirror problem touches exactly at the tube's P* at the pair's
first contact (:func:`effective_seam_ratio`); the contact starts from zero
force at the right pressure on both sides, but the two tubes share neither
the contact nor its moment. If even e_eff = 0 touches later than the pair,
e_eff = 0 is used.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import lru_cache
from typing import Any, Literal, NamedTuple

from tubenet_cli.design.layout import Tube
from tubenet_cli.network.neighbour_contact import SeamContact, curl_sign

__all__ = [
    "JunctionContact",
    "ContactSource",
    "junction_contacts",
    "effective_seam_ratio",
    "pair_key",
]

ContactSource = Literal["mirror", "pair", "sites", "approximation"]
"""The model behind a junction with contact (:attr:`JunctionContact.source`)."""


@dataclass(frozen=True)
class JunctionContact:
    """One tube's junction at one seam and one pressure, with contact.

    Attributes:
        in_contact: the rod model with contact finds a positive contact force.
        phi: junction angle, rad.  w_eff, h_eff: over W (dimensionless).
        k_star: K* with contact (B+/W per unit length).
        opening_angle: phi(0) - phi(M*_open), rad, or None.
        source: the model behind it: "mirror" (identical neighbours), "pair" (same-side
            pair solver), "sites" (opposite-face solver), "approximation" (per-tube
            mirror wall with an effective seam: the fallback where a solver raises).
    """

    in_contact: bool
    phi: float
    w_eff: float
    h_eff: float
    k_star: float
    opening_angle: float | None
    source: ContactSource = "mirror"


@lru_cache(maxsize=256)
def effective_seam_ratio(ratio: float, p_star_contact: float) -> float:
    """e_eff/W >= 0 such that mirror neighbours of r = ``ratio`` first touch at P*_contact."""
    from tubenet_cli.physics import contact_onset
    from tubenet_cli.physics.rods.roots import brentq

    def late(e: float) -> float:
        onset = contact_onset(ratio, e)
        return math.log((onset.p_star if onset else 1e5) / p_star_contact)

    if late(0.0) >= 0.0:
        return 0.0
    hi = 0.05
    while late(hi) < 0.0 and hi < 1.0:
        hi *= 2.0
    return float(brentq(late, 0.0, hi, xtol=1e-9))


_SOLVED: dict[tuple[float, float, float, str], Any] = {}  # (P* key, r, e/W, source), per run
_OPENING: dict[tuple[float, float, float], float | None] = {}  # (P* key, r, e/W), per run


def _curve(ratio: float, seam_ratio: float, p_stars: tuple[float, ...], opening: bool,
           direct: bool) -> list[Any]:  # fmt: skip
    """Contact sections at every P*, each (p_star_key(P*), r, e/W) solved once per run.

    Policy (as the free table's): the contact table answers inside its range (phi,
    W_eff, H_eff, K_contact, F_c); points it cannot answer, and all with ``direct``,
    are solved directly in one continuation per (r, e/W). With ``opening`` the
    opening angles are phi - phi_open: for tabulated points phi_open from the
    opening table (:mod:`...physics.tables.opening_table`) where it answers, else from one
    direct continuation of the opening branch per (r, e/W)
    (:mod:`...physics.contact.opening`); for points solved directly, solved directly.
    """
    from tubenet_cli.physics.contact import tabled
    from tubenet_cli.physics.rods.warm import p_star_key

    keys = [p_star_key(p) for p in p_stars]
    chosen: dict[float, Any] = {}
    if not direct:  # the table first, wherever it answers (deterministic within a run)
        chosen = {k: _SOLVED[(k, ratio, seam_ratio, "table")] for k in keys
                  if (k, ratio, seam_ratio, "table") in _SOLVED}  # fmt: skip
        asked = sorted({k for k in keys if k not in chosen})
        answers = [(k, v) for k, v in zip(asked, tabled.branches(asked, ratio, seam_ratio),
                                          strict=True) if v is not None]  # fmt: skip
        if answers:
            for k, sec in _tabled(answers, ratio, seam_ratio):
                chosen[k] = _SOLVED[(k, ratio, seam_ratio, "table")] = sec
    for k in keys:
        if k not in chosen and (k, ratio, seam_ratio, "direct") in _SOLVED:
            chosen[k] = _SOLVED[(k, ratio, seam_ratio, "direct")]
    todo = sorted({k for k in keys if k not in chosen})
    if todo:  # outside the table, or asked for: solved directly, one continuation
        from tubenet_cli.physics.contact.curve import contact_curve

        for k, sec in zip(todo, contact_curve(todo, ratio, seam_ratio, opening=opening),
                          strict=True):  # fmt: skip
            chosen[k] = _SOLVED[(k, ratio, seam_ratio, "direct")] = sec
            if opening:
                _OPENING[(k, ratio, seam_ratio)] = sec.opening_angle
    if opening:
        _open(chosen, ratio, seam_ratio)
    return [chosen[k] for k in keys]


class _Branch(NamedTuple):
    """What a junction reads of a contact section the table answers (:func:`_tabled`)."""

    in_contact: bool
    phi: float
    w_eff: float
    h_eff: float
    stiffness: float
    opening_angle: float | None


def _tabled(
    answers: list[tuple[float, dict[str, float]]], ratio: float, seam_ratio: float
) -> list[tuple[float, Any]]:
    """(P*, section) of ``answers``, the contact table's (:func:`.tabled.branches`), with the
    fields ``contact_curve(..., table=True)`` gives them (``physics.contact.curve``: on the
    branch the table's values, before the onset the free section's, ``table_sections``) and
    only those a junction reads (:class:`_Branch`; the rest was 5 us a point for nothing)."""
    from tubenet_cli.physics import SolverError
    from tubenet_cli.physics.api import table_sections

    if not (math.isfinite(seam_ratio) and seam_ratio >= 0):  # as contact_curve refuses it
        raise SolverError(math.nan, ratio, "e_seam/W must be a number >= 0")
    before = [k for k, v in answers if "phi" not in v]
    free = dict(zip(before, table_sections(before, ratio), strict=True)) if before else {}
    out = []
    for k, v in answers:
        if "phi" in v:
            out.append((k, _Branch(True, v["phi"], v["w_eff"], v["h_eff"], v["stiffness"], None)))
        else:
            sec = free[k]
            out.append((k, _Branch(False, sec.phi, sec.w_eff, sec.h_eff, sec.stiffness, None)))
    return out


def _open(chosen: dict[float, Any], ratio: float, seam_ratio: float) -> None:
    """Put the opening angle into each section of ``chosen`` {P* key: section} in contact."""
    from tubenet_cli.physics.contact import tabled

    need = sorted(k for k, sec in chosen.items()
                  if sec.in_contact and (k, ratio, seam_ratio) not in _OPENING)  # fmt: skip
    rows = tabled.openings(need, ratio, seam_ratio)  # tabulated points: from the opening
    for k, row in zip(need, rows, strict=True):  # table where it answers
        if row is not None:
            _OPENING[(k, ratio, seam_ratio)] = chosen[k].phi - row["phi_open"]
    need = [k for k in need if (k, ratio, seam_ratio) not in _OPENING]
    if need:  # the rest: one direct continuation of the opening branch (per run)
        from tubenet_cli.physics.contact.curve import opening_angles

        angles = opening_angles(need, ratio, seam_ratio, [chosen[k].phi for k in need])
        for k, opened in zip(need, angles, strict=True):
            _OPENING[(k, ratio, seam_ratio)] = None if opened is None else opened[1]
    for k, sec in chosen.items():
        if sec.in_contact:
            chosen[k] = _with_opening(sec, _OPENING.get((k, ratio, seam_ratio)))


def _with_opening(sec: Any, angle: float | None) -> Any:
    """``dataclasses.replace(sec, opening_angle=angle)`` for a ContactSection (a frozen
    dataclass of plain fields, no ``__post_init__``): its fields copied, faster; a
    :class:`_Branch` with its own ``_replace``."""
    if isinstance(sec, _Branch):
        return sec._replace(opening_angle=angle)
    out = object.__new__(type(sec))
    out.__dict__.update(sec.__dict__)
    out.__dict__["opening_angle"] = angle
    return out


def pair_key(below: Tube, above: Tube, seam_width: float) -> Any:
    """The dimensionless pair type of two neighbours (A below, B above)."""
    from tubenet_cli.physics.contact.pair import PairKey

    def key(x: float) -> float:
        return float(f"{x:.12g}")

    return PairKey(key(below.ratio), key(above.ratio), key(above.width / below.width),
                   key(above.b_plus / below.b_plus), key(seam_width / below.width))  # fmt: skip


_PAIRS: dict[tuple[Any, bool, float, bool], Any] = {}  # (PairKey, same side, P*_A, opening)


def _pair_sections(
    key: Any, same_side: bool, stars: tuple[float, ...], onset: float, opening: bool
) -> list[Any]:
    """Pair sections at every P*_A, each (key, side, P* key, opening) solved once per run."""
    from tubenet_cli.physics.contact.sites_curve import sites_curve
    from tubenet_cli.physics.rods.warm import p_star_key

    keys = [p_star_key(p) for p in stars]
    todo = sorted({k for k in keys if (key, same_side, k, opening) not in _PAIRS})
    if todo:
        found = sites_curve(todo, key, same_side=same_side, onset_guess=onset, opening=opening)
        for k, sec in zip(todo, found, strict=True):
            _PAIRS[(key, same_side, k, opening)] = sec
    return [_PAIRS[(key, same_side, k, opening)] for k in keys]


def _pair_joints(c: SeamContact, tubes: tuple[Tube, ...], seam_width: float,
                 after: list[float], opening: bool) -> dict | None:  # fmt: skip
    """JunctionContacts of both tubes at seam ``c`` from the pair solution, or None (fallback)."""
    from tubenet_cli.physics import SolverError

    below, above = tubes[c.seam - 1], tubes[c.seam]
    if c.p_star_below is None:
        return None
    key = pair_key(below, above, seam_width)
    stars = tuple(below.p_star(p) for p in after)
    opposite = curl_sign(below) * curl_sign(above) < 0
    try:
        secs = _pair_sections(key, not opposite, stars, c.p_star_below, opening)
    except SolverError:
        return None
    out = {}
    for p, sec in zip(after, secs, strict=True):
        for tube, side in ((below, sec.a), (above, sec.b)):
            out[(c.seam, tube.index, p)] = JunctionContact(
                in_contact=sec.in_contact, phi=side.phi, w_eff=side.w_eff, h_eff=side.h_eff,
                k_star=side.stiffness, opening_angle=side.opening_angle if opening else None,
                source="sites" if opposite else "pair",
            )  # fmt: skip
    return out


def junction_contacts(
    tubes: tuple[Tube, ...],
    seam_width: float,
    contacts: tuple[SeamContact, ...],
    pressures: tuple[float, ...],
    *,
    opening: bool = True,
    direct: bool = False,
) -> dict[tuple[int, int, float], JunctionContact]:
    """{(seam k, tube index, pressure): JunctionContact} at every seam past first contact.

    Args:
        tubes: the design's tubes.  seam_width: e_seam, m.
        contacts: first contact per seam (:func:`.contact.seam_contacts`).
        pressures: gauge pressures, Pa.
        opening: also compute the opening angles (a direct solve per distinct
            (P*, r, e/W) in contact, cached per run); else they are None.
        direct: solve every point directly instead of reading the contact table.
    """
    out: dict[tuple[int, int, float], JunctionContact] = {}
    # identical junctions (same r, e/W and P* along the sweep) are built once: a network
    # of 3000 identical tubes has 5998 junctions in contact and one kind of them
    built: dict[tuple[float, float, tuple[float, ...], str], list[JunctionContact]] = {}
    past: dict[float, list[float]] = {}  # first contact -> the pressures from it on
    stars_at: dict[tuple[float, float, float], tuple[float, ...]] = {}  # (W, B+, contact)
    for c in contacts:
        if c.pressure is None:
            continue
        after = past.get(c.pressure)
        if after is None:
            after = past[c.pressure] = [p for p in pressures if p >= c.pressure]
        if not after:
            continue
        if c.method != "identical":
            joints = _pair_joints(c, tubes, seam_width, after, opening)
            if joints is not None:
                out.update(joints)
                continue
        for tube, star_c in ((tubes[c.seam - 1], c.p_star_below), (tubes[c.seam], c.p_star_above)):
            if c.method == "identical" or star_c is None:
                e_ratio = seam_width / tube.width
            else:
                e_ratio = effective_seam_ratio(tube.ratio, float(f"{star_c:.9g}"))
            width, b_plus = tube.width, tube.b_plus
            stars = stars_at.get((width, b_plus, c.pressure))  # P* of each, as Tube.p_star
            if stars is None:
                cube = width**3
                stars = stars_at[(width, b_plus, c.pressure)] = tuple(
                    p * cube / b_plus for p in after
                )
            source: ContactSource = "mirror" if c.method == "identical" else "approximation"
            kind = (tube.ratio, e_ratio, stars, source)
            if kind not in built:
                built[kind] = [
                    JunctionContact(
                        in_contact=sec.in_contact,
                        phi=sec.phi,
                        w_eff=sec.w_eff,
                        h_eff=sec.h_eff,
                        k_star=sec.stiffness,
                        opening_angle=sec.opening_angle,
                        source=source,
                    )
                    for sec in _curve(tube.ratio, e_ratio, stars, opening, direct)
                ]
            seam, index = c.seam, tube.index
            out.update(zip([(seam, index, p) for p in after], built[kind], strict=True))
    return out
