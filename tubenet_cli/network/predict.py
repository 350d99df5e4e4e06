"""Design x pressures -> NetworkPrediction: the inflated shape of a whole network (SI).

Pipeline per pressure P (one table look-up per tube, no direct solve):

1. every tube i: P*_i = P W_i^3 / B+_i (paper eq. 1), cross-section (phi_i,
   W_eff,i, H_eff,i, K*_i) at (P*_i, r_i);
2. every interior seam: contact state (``neighbour_contact.py``) and, past first
   contact, the junction states from the rod model with contact
   (``contact_model.py``, default ``contact_model="rod"``; from the contact
   table inside its range, solved directly outside it or with ``direct``): junction angles,
   W_eff and H_eff (a tube's W_eff/H_eff is the mean of its two sides, each
   side with or without contact) and the junction stiffness with contact.
   ``contact_model="reduced"`` keeps the paper's reduced model (held, then
   reduced angles; contact-free W_eff, H_eff and stiffness) for comparison;
3. the chain of chords (``chain.py``): profile, curvature, L/L0, closure,
   and for zones with a pitch angle the helix figures;
4. rotational stiffness at every seam. A tube junction has
   K_i = K*_i B+_i / W_i (Supp. F: K* in units of B+/W), in N*m/rad per metre
   of seam. The two junctions at a seam carry the same torque and their
   rotations add, so they act in series: K_seam = 1 / (1/K_below + 1/K_above).
   With the rod model, a junction in contact has K_contact (stiffer);
   ``stiffness_free`` keeps the contact-free series value and
   ``opening_turn`` the seam-turn change at which a torque opens the contact.
"""

from __future__ import annotations

import dataclasses
import math
from bisect import bisect_left
from collections import deque
from collections.abc import Callable, Iterator, Sequence
from dataclasses import dataclass
from itertools import pairwise
from typing import Any, NamedTuple

import numpy as np

from tubenet_cli.design.layout import Design, Tube
from tubenet_cli.network.chain import ChainShape, HelixFigures, chain_shapes, helix_figures
from tubenet_cli.network.contact_model import JunctionContact, junction_contacts
from tubenet_cli.network.makers import maker
from tubenet_cli.network.neighbour_contact import (
    SeamContact,
    curl_sign,
    junction_phi,
    seam_contacts,
)
from tubenet_cli.network.rolled import SelfContact
from tubenet_cli.network.validity import SheetLimit, design_notices, pressure_notices, sheet_limits
from tubenet_cli.notices import Notice

__all__ = [
    "TubeState",
    "SeamState",
    "PressureState",
    "NetworkPrediction",
    "PredictionStream",
    "predict_network",
    "predict_stream",
    "CONTACT_MODELS",
]

CONTACT_MODELS = ("rod", "reduced")
"""Post-contact models: the rod model with contact (default) or the paper's reduced model."""


@dataclass(frozen=True, slots=True)
class TubeState:
    """One tube at one pressure.

    Attributes:
        index, zone: the tube's position and zone.
        p_star: P W^3 / B+.
        phi: single-tube junction angle, rad (> 0; the tube curls to its soft sheet).
        phi_bottom, phi_top: junction angles used at its lower / upper seam after
            the contact rule, rad.
        curl: +1 towards recto, -1 towards verso, 0 for identical faces.
        w_eff, h_eff: single-tube effective width and height, m.
        kappa0: 2 sin(phi) / W_eff, curvature of a uniform network of this tube, 1/m.
        w_eff_used, h_eff_used: W_eff and H_eff as met in the network, m: with the
            rod model past contact, the mean of its two junctions' values (each with or
            without contact); equal to w_eff, h_eff otherwise. The chain uses w_eff_used.
        stiffness: junction stiffness K = K* B+ / W, N*m/rad per m of seam.
        regime: cross-section regime name.
    """

    index: int
    zone: str
    p_star: float
    phi: float
    phi_bottom: float
    phi_top: float
    curl: int
    w_eff: float
    h_eff: float
    kappa0: float
    stiffness: float
    regime: str
    w_eff_used: float = math.nan
    h_eff_used: float = math.nan

    def __post_init__(self) -> None:
        if math.isnan(self.w_eff_used):
            object.__setattr__(self, "w_eff_used", self.w_eff)
        if math.isnan(self.h_eff_used):
            object.__setattr__(self, "h_eff_used", self.h_eff)


@dataclass(frozen=True, slots=True)
class SeamState:
    """One interior seam k (between tube k - 1 and tube k) at one pressure.

    Attributes:
        seam: k.
        turn: turn of the centre line, rad (> 0 towards recto).
        curvature: local curvature of the centre line, 1/m.
        in_contact: the neighbours touch.
        stiffness: series stiffness of its two junctions as the seam is now (with
            contact where the neighbours touch and the contact model gives one),
            N*m/rad per m of seam.
        stiffness_free: series stiffness of the two contact-free junctions (K_eff),
            N*m/rad per m; the seam's stiffness once a torque has opened the contact.
        opening_turn: while in contact, the change of the seam turn (rad, > 0, in the
            opening direction) at which a torque breaks the contact; None when the
            seam is not in contact or the contact model gives no opening angle.
    """

    seam: int
    turn: float
    curvature: float
    in_contact: bool
    stiffness: float
    stiffness_free: float
    opening_turn: float | None = None


@dataclass(frozen=True, slots=True)
class PressureState:
    """The network at one pressure.

    Attributes:
        pressure: gauge pressure, Pa.
        tubes, seams: per tube and per interior seam.
        chain: centre line and global figures.
        helices: (zone name, helix figures) for zones with alpha != 0.
        warnings: validity warnings at this pressure, as codes with data
            (worded by ``tubenet_cli.notices.describe``).
        self_contact: the rolled shape's contacts (``network.rolled``), or None when
            self-contact was not computed (``mechanics.roll_up`` computes it).
    """

    pressure: float
    tubes: tuple[TubeState, ...]
    seams: tuple[SeamState, ...]
    chain: ChainShape
    helices: tuple[tuple[str, HelixFigures], ...]
    warnings: tuple[Notice, ...]
    self_contact: SelfContact | None = None


@dataclass(frozen=True)
class NetworkPrediction:
    """Prediction for a design over a list of pressures.

    Attributes:
        design: design name.
        pressures: the pressures, Pa, ascending.
        states: one :class:`PressureState` per pressure.
        contacts: first contact at every interior seam.
        slender_pressure: lowest slenderness threshold over the tubes, Pa (inf
            when sheet thicknesses are unknown).
        warnings: warnings that hold for the whole run (codes with data).
        contact_model: "rod" (rod model with contact) or "reduced" (Supp. E(3)).
    """

    design: str
    pressures: tuple[float, ...]
    states: tuple[PressureState, ...]
    contacts: tuple[SeamContact, ...]
    slender_pressure: float
    warnings: tuple[Notice, ...]
    contact_model: str = "rod"

    @property
    def first_contact(self) -> float | None:
        """Lowest pressure of first contact over all seams, Pa."""
        found = [c.pressure for c in self.contacts if c.pressure is not None]
        return min(found) if found else None


# the states made by the ten thousand, every field given (``makers``: 5-8x faster)
_tube = maker(TubeState)
_seam = maker(SeamState)
_pressure = maker(PressureState)

_SECTIONS: dict[tuple[float, float], Any] = {}  # (p_star_key(P*), r) -> section, per run
_MAX_TABLE_SECTIONS = 16_384
"""Sections read from the table kept in ``_SECTIONS`` (about 0.5 kB each); beyond, the
oldest half of them is forgotten between chunks of a sweep (:data:`CHUNK`). A forgotten
one is read again to the bit (the vectorised query answers a point the same in any
batch); sections solved directly (outside the table) are always kept."""
CHUNK = 1000
"""Pressures whose sections are read from the table in one query (:meth:`PredictionStream.states`)."""
KEEP = 80_000
"""Tube states the first of several passes keeps for the next, in the states of whole
pressures (:meth:`PredictionStream.passes`): 20 000 pressures of 4 tubes, about 3 kB
each (60 MB); fewer of more tubes."""


def _section(p_star: float, ratio: float, one: bool = False):
    """The section at (P* key, r): cached, else read as :func:`_prefetch` reads it (the
    vectorised query; ``one``: the one-point query, the flat sheet's)."""
    from tubenet_cli.physics import cross_section, cross_sections

    key = (p_star, ratio)
    if key not in _SECTIONS:
        _SECTIONS[key] = (
            cross_section(p_star, ratio) if one else cross_sections([p_star], [ratio])[0]
        )
    return _SECTIONS[key]


_KEYS: dict[tuple[float, float, float], dict[float, float]] = {}
"""The P* keys of the pressures :func:`_prefetch` was last given, per kind of tube
(W, B+, r): {pressure: p_star_key(P*)}, which :func:`_states` reads instead of making
them again (1 us each: a string formatted and parsed)."""


def _prefetch(tubes: Sequence[Tube], pressures: Sequence[float]) -> None:
    """Cache the sections of every distinct tube at every pressure: one vectorised table query.

    The key is the section's own (``p_star_key(P*)``, r): identical tubes share it, and
    a 10 000-step sweep makes one query of all its points instead of one per pressure.
    """
    from tubenet_cli.physics.rods.warm import p_star_key

    kinds = {(t.width, t.b_plus, t.ratio) for t in tubes}  # P* = P W^3 / B+ (Tube.p_star)
    keys: set[tuple[float, float]] = set()
    _KEYS.clear()
    for width, b_plus, ratio in kinds:
        cube = width**3
        stars = [(p, p * cube / b_plus) for p in pressures]
        known = _KEYS[(width, b_plus, ratio)] = {
            p: p_star_key(p_star) for p, p_star in stars if p_star > 0.0
        }
        keys.update((key, ratio) for key in known.values())
    missing = sorted(k for k in keys if k not in _SECTIONS)
    if missing:
        _SECTIONS.update(zip(missing, _read_sections(missing), strict=True))


class _Tabled(NamedTuple):
    """What a state reads of a section read from the table (:func:`_read_sections`)."""

    phi: float
    w_eff: float
    h_eff: float
    stiffness: float
    regime: str
    source: str


def _read_sections(keys: list[tuple[float, float]]) -> list[Any]:
    """The sections at (P*, r) of ``keys``: ``physics.cross_sections``' values (its one
    vectorised query of the points inside the table, each to the bit as it reads it) as
    the few fields a state reads (:class:`_Tabled`: a 10 000-step sweep made 10 000
    ``CrossSection`` objects, 30 ms); the points outside the table solved by it."""
    from tubenet_cli.physics import cross_sections
    from tubenet_cli.physics.rods.section import regime
    from tubenet_cli.physics.tables import section_table as table

    p = np.array([k[0] for k in keys], dtype=float)
    r = np.array([k[1] for k in keys], dtype=float)
    inside = table.in_table_arrays(p, r)
    out: list[Any] = [None] * len(keys)
    if np.any(inside):
        v = table.query_arrays(p[inside], r[inside])
        phi, w_eff, h_eff, stiffness = (v[name].tolist() for name in _READ)
        for j, k in enumerate(np.nonzero(inside)[0].tolist()):
            pk, rk = float(p[k]), float(r[k])
            out[k] = _Tabled(phi[j], w_eff[j], h_eff[j], stiffness[j], regime(pk, rk), "table")
    rest = [k for k, sec in enumerate(out) if sec is None]
    if rest:
        found = cross_sections([keys[k][0] for k in rest], [keys[k][1] for k in rest])
        for k, sec in zip(rest, found, strict=True):
            out[k] = sec
    return out


_READ = ("phi", "w_eff", "h_eff", "stiffness")


def _forget_sections() -> None:
    """Bound ``_SECTIONS`` (:data:`_MAX_TABLE_SECTIONS`): the oldest table sections go."""
    table = [k for k, sec in _SECTIONS.items() if sec.source == "table"]
    if len(table) > _MAX_TABLE_SECTIONS:
        for key in table[: len(table) - _MAX_TABLE_SECTIONS // 2]:
            del _SECTIONS[key]


def _tube_values(tube: Tube, pressure: float) -> tuple:
    """The fields of a :class:`TubeState` after ``index`` and ``zone``, in their order."""
    from tubenet_cli.physics.derived import network_curvature
    from tubenet_cli.physics.rods.warm import p_star_key

    p_star = tube.p_star(pressure)
    if p_star <= 0.0:  # flat sheet: no look-up at zero pressure
        sec = _section(1e-3, tube.ratio, one=True)  # stiffness: a constant at low P*
        phi, w_eff, h_eff, k_star, regime = 0.0, 1.0, 0.0, sec.stiffness, "flat"
    else:
        sec = _section(p_star_key(p_star), tube.ratio)
        phi, w_eff, h_eff, k_star, regime = sec.phi, sec.w_eff, sec.h_eff, sec.stiffness, sec.regime
    return (
        p_star,
        phi,
        phi,
        phi,
        curl_sign(tube),
        w_eff * tube.width,
        h_eff * tube.width,
        network_curvature(phi, w_eff * tube.width),
        k_star * tube.b_plus / tube.width,
        str(regime),
    )


def _tube_kind(tube: Tube) -> tuple[float, float, float, int]:
    """What a tube's state depends on besides the pressure: W, B+, r and the curl side."""
    return (tube.width, tube.b_plus, tube.ratio, curl_sign(tube))


def _series(k_a: float, k_b: float) -> float:
    return 1.0 / (1.0 / k_a + 1.0 / k_b) if k_a > 0 and k_b > 0 else 0.0


BATCH = 4000
"""Tube states made together (:func:`_states`): the chains of up to ``BATCH // tubes``
pressures computed as arrays (a :data:`CHUNK` of pressures of 4 tubes, one pressure of
4000 tubes and more)."""


def _state(
    design: Design,
    pressure: float,
    contacts: tuple[SeamContact, ...],
    limits: tuple[SheetLimit, ...],
    joints: dict[tuple[int, int, float], JunctionContact] | None = None,
    kinds: Sequence[tuple] | None = None,
    fetched: bool = False,
) -> PressureState:
    """The network at ``pressure`` (``fetched``: its sections are in ``_SECTIONS`` already)."""
    if not fetched:
        _prefetch(design.network.tubes, [pressure])
    return _states(design, [pressure], contacts, limits, joints, kinds)[0]


def _states(
    design: Design,
    pressures: Sequence[float],
    contacts: tuple[SeamContact, ...],
    limits: tuple[SheetLimit, ...],
    joints: dict[tuple[int, int, float], JunctionContact] | None = None,
    kinds: Sequence[tuple] | None = None,
) -> list[PressureState]:
    """The network at every pressure (their sections in ``_SECTIONS``), made together.

    Per pressure, the state of each kind of tube once (issue 24), the contact rule at the
    seams past first contact, then the chains of all the pressures as arrays
    (:func:`.chain.chain_shapes`); the warnings once per distinct set of them.
    """
    from tubenet_cli.physics.derived import network_curvature
    from tubenet_cli.physics.rods.warm import p_star_key

    tubes = design.network.tubes
    kinds = kinds or [_tube_kind(t) for t in tubes]
    first_of: dict[tuple, Tube] = {}
    for tube, kind in zip(tubes, kinds, strict=True):
        first_of.setdefault(kind, tube)
    order = list(first_of)
    kind_of = [order.index(kind) for kind in kinds] if len(order) > 1 else [0] * len(tubes)
    pairs = sorted(set(pairwise(kind_of)))  # the kinds met at each seam
    pair_of = (
        [pairs.index(pair) for pair in pairwise(kind_of)]
        if len(pairs) > 1
        else [0] * (len(tubes) - 1)
    )
    # per kind: W, W^3 and B+ as Tube.p_star takes them, r, the curl side, its P* keys
    consts = [(t, t.width, t.width**3, t.b_plus, t.ratio, kind[3],
               _KEYS.get((t.width, t.b_plus, t.ratio), {})) for kind, t in
              first_of.items()]  # fmt: skip
    names = [(t.index, t.zone) for t in tubes]
    touched = [c for c in contacts if c.pressure is not None]
    placed = [(t.index, t.width, t.b_plus) for t in tubes]
    seam_consts = [(c, c.seam, placed[c.seam - 1], placed[c.seam]) for c in touched]
    first_touch = min((c.pressure for c in touched), default=None)  # type: ignore[type-var]
    thresholds = [limit for _, _, limit in limits]
    ordered = sorted(thresholds) if not any(math.isnan(x) for x in thresholds) else None
    widths = [t.width for t in tubes]
    zones = [
        (zone, slice(zone.first_tube, zone.first_tube + zone.count))
        for zone in design.network.zones
        if zone.pitch_angle != 0.0
    ]
    # per pressure: the tube states, then before first contact the free stiffness of each
    # seam, past it (touching seams, junction stiffnesses, opening angles: _contact_rule)
    Contact = tuple[list[int], dict[int, tuple]]
    made: list[tuple[list[TubeState], list[float] | None, Contact | None]] = []
    chords, turns, ends = [], [], []  # per pressure, the chain's rows
    count, seams_n = len(tubes), len(tubes) - 1
    single = len(consts) == 1  # one kind of tube (so one pair of kinds at the seams)
    get, tube_state = _SECTIONS.get, _tube
    for pressure in pressures:
        values = []  # per kind, the fields of its TubeState after index and zone
        for tube, width, cube, b_plus, ratio, curl, known in consts:  # as _tube_values
            p_star = pressure * cube / b_plus
            if p_star > 0.0:
                key = known.get(pressure)
                sec = get((p_star_key(p_star) if key is None else key, ratio))
            else:
                sec = None
            if sec is None:  # a flat sheet, or a section not read yet
                found = _tube_values(tube, pressure)
                values.append((*found, found[5], found[6]))
                continue
            phi, w_eff, h_eff = sec.phi, sec.w_eff * width, sec.h_eff * width
            values.append((p_star, phi, phi, phi, curl, w_eff, h_eff,
                           network_curvature(phi, w_eff), sec.stiffness * b_plus / width,
                           str(sec.regime), w_eff, h_eff))  # fmt: skip
        if first_touch is None or pressure < first_touch:  # no seam in contact: the turns
            first, last = values[kind_of[0]], values[kind_of[-1]]  # and seam stiffnesses
            if single:  # (one pair of kinds: the general rule below with a = b = 0)
                (found,) = values
                states = [tube_state(*name, *found) for name in names]
                turn = found[4] * found[3] + found[4] * found[2]
                made.append((states, [_series(found[8], found[8])] * seams_n, None))
                chords.append([found[5]] * count)
                turns.append([turn] * seams_n)
            else:  # per pair of kinds (a below, b above)
                bend = [v[4] * v[3] for v in values]
                at_pair = [(bend[a] + values[b][4] * values[b][2],
                            _series(values[a][8], values[b][8])) for a, b in pairs]  # fmt: skip
                states = [
                    tube_state(*name, *values[k]) for name, k in zip(names, kind_of, strict=True)
                ]
                made.append((states, [at_pair[k][1] for k in pair_of], None))
                chords.append([values[k][5] for k in kind_of])
                turns.append([at_pair[k][0] for k in pair_of])
            ends.append((first[4] * first[2], last[4] * last[3]))
            continue
        vals = [values[k] for k in kind_of]
        states, touching, at_seam = _contact_rule(pressure, names, vals, seam_consts, joints)
        made.append((states, None, (touching, at_seam)))
        chords.append([t.w_eff_used for t in states])
        turns.append([a.curl * a.phi_top + b.curl * b.phi_bottom for a, b in pairwise(states)])
        ends.append((states[0].curl * states[0].phi_bottom, states[-1].curl * states[-1].phi_top))
    if not made:
        return []
    chains = chain_shapes(chords, turns, widths, ends)
    helices = [
        (zone, _zone_chains([m[0][part] for m in made], widths[part]), part) for zone, part in zones
    ]
    notices: dict[tuple, tuple[Notice, ...]] = {}
    out = []
    seam_range = range(1, count)
    apart, unopened = [False] * seams_n, [None] * seams_n  # the seams of no contact
    for j, (pressure, (states, seam_free, contact), chain) in enumerate(
        zip(pressures, made, chains, strict=True)
    ):  # the seams, the helices, the warnings
        bends, curvatures = chain.turns, chain.local_curvature
        touching = []
        if seam_free is not None:  # no contact: every seam as free
            seams = tuple(
                map(_seam, seam_range, bends, curvatures, apart, seam_free, seam_free, unopened)
            )
        else:
            assert contact is not None
            touching, at_seam = contact
            stiff = [t.stiffness for t in states]
            listed = []
            for k, turn_k, curvature in zip(seam_range, bends, curvatures, strict=True):
                lo, hi = stiff[k - 1], stiff[k]
                free_k = _series(lo, hi)
                got = at_seam.get(k)
                if got is None:  # not touching
                    listed.append(_seam(k, turn_k, curvature, False, free_k, free_k, None))
                    continue
                k_lo, k_hi, turn_open = got
                with_contact = _series(lo if k_lo is None else k_lo, hi if k_hi is None else k_hi)
                listed.append(_seam(k, turn_k, curvature, True, with_contact, free_k, turn_open))
            seams = tuple(listed)
        zoned = (
            tuple(
                (zone.name, helix_figures(shapes[j], widths[part], zone.pitch_angle))
                for zone, shapes, part in helices
            )
            if helices
            else ()
        )
        # the lowest first contact of the touching seams is the lowest of all; the sheets
        # past their limits, those of the limits below the pressure
        slender = (
            bisect_left(ordered, pressure)
            if ordered is not None
            else tuple(pressure > limit for limit in thresholds)
        )
        met = (slender, tuple(touching), chain.closed)
        warnings = notices.get(met)
        if warnings is None:
            warnings = notices[met] = pressure_notices(
                pressure, limits, touching, chain.closed, first_touch if touching else None
            )
        out.append(_pressure(pressure, tuple(states), seams, chain, zoned, warnings, None))
    return out


def _contact_rule(
    pressure: float,
    names: list[tuple[int, str]],
    vals: list[tuple],
    seam_consts: list[tuple[SeamContact, int, tuple, tuple]],
    joints: dict[tuple[int, int, float], JunctionContact] | None,
) -> tuple[list[TubeState], list[int], dict[int, tuple]]:
    """The tube states at ``pressure`` past first contact at some seams (``vals``: their
    free values), the touching seams and, per touching seam, (K below, K above, opening
    turn): the junction stiffnesses with contact (None: the junction's own, the reduced
    model's) and the seam turn that opens the contact (None: no opening angle)."""
    at_seam: dict[int, tuple] = {}  # touching seam -> (K below, K above, opening turn)
    sides: dict[int, list[tuple[float, float]]] = {}  # tube -> (w_eff, h_eff) per side, m
    touching = []
    angles: dict[int, list] = {}  # tube -> [phi_bottom, phi_top] the contacts set, or None
    for c, seam, (i_lo, w_lo, b_lo), (i_hi, w_hi, b_hi) in seam_consts:
        if pressure < c.pressure:  # type: ignore[operator]
            continue
        touching.append(seam)
        if joints is None:  # the paper's reduced model (values: phi 1, p_star 0)
            lo, hi = vals[seam - 1], vals[seam]
            angles.setdefault(seam - 1, [None, None])[1] = junction_phi(
                lo[1], lo[0], c.phi_below, c.p_star_below, True
            )
            angles.setdefault(seam, [None, None])[0] = junction_phi(
                hi[1], hi[0], c.phi_above, c.p_star_above, True
            )
            at_seam[seam] = (None, None, None)
            continue
        below, above = joints[(seam, i_lo, pressure)], joints[(seam, i_hi, pressure)]
        angles.setdefault(i_lo, [None, None])[1] = below.phi  # the lower tube's top junction
        angles.setdefault(i_hi, [None, None])[0] = above.phi
        sides.setdefault(i_lo, []).append((below.w_eff * w_lo, below.h_eff * w_lo))
        sides.setdefault(i_hi, []).append((above.w_eff * w_hi, above.h_eff * w_hi))
        opened = [below.opening_angle if below.in_contact else None,
                  above.opening_angle if above.in_contact else None]  # fmt: skip
        at_seam[seam] = (
            below.k_star * b_lo / w_lo,
            above.k_star * b_hi / w_hi,
            None if None in opened else sum(a for a in opened if a),  # both junctions'
        )
    states = []
    for i, (name, found) in enumerate(zip(names, vals, strict=True)):
        set_by = angles.get(i)
        if set_by is None:
            states.append(_tube(*name, *found))
            continue
        w_used, h_used = found[5], found[6]
        side = sides.get(i)
        if side is not None:  # mean of both junctions; a free one (no contact, or the
            (w_a, h_a), (w_b, h_b) = side if len(side) == 2 else (side[0], found[5:7])
            w_used = (0.0 + w_a + w_b) / 2  # network edge) is free (as sum() / 2)
            h_used = (0.0 + h_a + h_b) / 2
        bottom, top = set_by
        states.append(
            _tube(
                *name,
                found[0],
                found[1],
                found[2] if bottom is None else bottom,
                found[3] if top is None else top,
                *found[4:10],
                found[5] if math.isnan(w_used) else w_used,  # TubeState's NaN: its w_eff
                found[6] if math.isnan(h_used) else h_used,
            )
        )
    return states, touching, at_seam


def _zone_chains(parts: list[list[TubeState]], widths: Sequence[float]) -> list[ChainShape]:
    """The chains of a zone's tubes (``parts``: their states at every pressure), as arrays."""
    count, size = len(parts), len(parts[0])
    chords = np.array([[t.w_eff_used for t in tubes] for tubes in parts])
    turns = np.array(
        [[a.curl * a.phi_top + b.curl * b.phi_bottom for a, b in pairwise(t)] for t in parts]
    ).reshape(count, size - 1)
    ends = np.array([(t[0].curl * t[0].phi_bottom, t[-1].curl * t[-1].phi_top) for t in parts])
    return chain_shapes(chords, turns, widths, ends)


@dataclass(frozen=True)
class PredictionStream:
    """A prediction whose states are made when asked (:func:`predict_stream`).

    Attributes:
        head: the :class:`NetworkPrediction` with every field but its ``states`` (empty).
    """

    head: NetworkPrediction
    design: Design
    limits: tuple[SheetLimit, ...]
    joints: dict[tuple[int, int, float], JunctionContact] | None

    def states(
        self, progress: Callable[[int, int], None] | None = None, start: int = 0
    ) -> Iterator[PressureState]:
        """Every :class:`PressureState` from the ``start``-th, ascending in pressure, made
        a batch at a time (the sections of :data:`CHUNK` pressures read in one table query,
        the states of up to :data:`BATCH` tubes made together, :func:`_states`). Each call
        makes them afresh, the same states: nothing is kept but the bounded section
        cache and the batch being given."""
        done = start
        for states in self._batches(start):
            count = len(states)
            yield from self._given(states, done, progress)
            done += count

    def _batches(self, start: int = 0) -> Iterator[list[PressureState]]:
        """:meth:`states` as the lists made together (:func:`_states`), each given once."""
        design, chosen = self.design, self.head.pressures
        tubes = design.network.tubes
        contacts = self.head.contacts
        kinds = [_tube_kind(t) for t in tubes]
        batch = max(1, min(CHUNK, BATCH // max(len(tubes), 1)))
        for first in range(start, len(chosen), CHUNK):
            chunk = chosen[first : first + CHUNK]
            _forget_sections()
            _prefetch(tubes, chunk)
            for at in range(0, len(chunk), batch):
                part = chunk[at : at + batch]
                yield _states(design, part, contacts, self.limits, self.joints, kinds)

    def segment_batches(self, start: int, stop: int) -> Iterator[list[PressureState]]:
        """The states from the ``start``-th up to the ``stop``-th (not included), as the
        lists made together (``start`` a multiple of :data:`CHUNK`: the lists of a whole
        pass, ``cli/sweep_segments.py``)."""
        done = start
        if done >= stop:
            return
        for states in self._batches(start):
            states = states[: stop - done]
            done += len(states)
            yield states
            if done >= stop:  # before the next list is made
                return

    def _given(
        self, states: list[PressureState], done: int, progress: Callable[[int, int], None] | None
    ) -> Iterator[PressureState]:
        """``states`` one at a time, each let go once given, ``progress`` told after each."""
        total = len(self.head.pressures)
        states.reverse()
        while states:
            yield states.pop()
            done += 1
            if progress is not None:
                progress(done, total)

    def passes(self, keep: int | None = None) -> Callable[[], Iterator[PressureState]]:
        """Passes over the states (``mechanics.roll_up.iter_roll_up``'s): each call gives
        every state again; the first keeps its first ``keep`` states (default: as many
        as hold :data:`KEEP` tube states), which the next gives back (and lets go)
        instead of making them again."""
        tubes = len(self.design.network.tubes)
        keep = KEEP // max(tubes, 1) if keep is None else keep
        batch = max(1, min(CHUNK, BATCH // max(tubes, 1)))
        kept: deque[PressureState] = deque()
        calls = 0

        def first() -> Iterator[list[PressureState]]:
            for states in self._batches():
                kept.extend(states[: max(keep - len(kept), 0)])
                yield states

        def again() -> Iterator[list[PressureState]]:
            count = len(kept)
            while kept:
                yield [kept.popleft() for _ in range(min(batch, len(kept)))]
            yield from self._batches(start=count)

        def passes() -> _Pass:
            nonlocal calls
            calls += 1
            return _Pass(first() if calls == 1 else again())

        return passes


class _Pass:
    """One pass of :meth:`PredictionStream.passes`: an iterator of its states, one at a
    time (each let go once given), or with :meth:`batches` the lists of them as they are
    made together (``mechanics.roll_up.iter_roll_up`` rolls them up a batch at a time)."""

    __slots__ = ("_lists", "_rest")

    def __init__(self, lists: Iterator[list[PressureState]]) -> None:
        self._lists = lists
        self._rest: list[PressureState] = []  # the batch being given, reversed

    def __iter__(self) -> _Pass:
        return self

    def __next__(self) -> PressureState:
        while not self._rest:
            states = next(self._lists)
            states.reverse()
            self._rest = states
        return self._rest.pop()

    def batches(self) -> Iterator[list[PressureState]]:
        """The rest of the pass, a list at a time."""
        if self._rest:
            rest, self._rest = self._rest[::-1], []
            yield rest
        yield from self._lists


def predict_stream(
    design: Design,
    pressures: Sequence[float] | None = None,
    *,
    contact_model: str = "rod",
    opening: bool = True,
    direct: bool = False,
    contact: bool = True,
    contact_up_to: float | None = None,
) -> PredictionStream:
    """:func:`predict_network` with its states made when asked (:class:`PredictionStream`):
    first contact and the junctions with contact are found here, for every pressure at
    once (their continuations run through the whole sweep); the states are not. The same
    arguments as :func:`predict_network`, the same states."""
    chosen = tuple(sorted(float(p) for p in (design.pressures if pressures is None else pressures)))
    tubes = design.network.tubes
    limits = sheet_limits(tubes)
    slender = min((limit for _, _, limit in limits), default=math.inf)
    if contact_model not in CONTACT_MODELS:
        raise ValueError(f"contact_model must be one of {CONTACT_MODELS}, got {contact_model!r}")
    if contact_up_to is not None and chosen and contact_up_to < chosen[-1]:
        raise ValueError("contact_up_to is below the highest pressure asked")
    contacts = (
        seam_contacts(tubes, design.network.seam_width, up_to=contact_up_to) if contact else ()
    )
    joints = (
        junction_contacts(
            tubes, design.network.seam_width, contacts, chosen, opening=opening, direct=direct
        )
        if contact_model == "rod"
        else None
    )
    failed = [c.seam for c in contacts if c.method == "failed"]
    warnings = design_notices(design, limits, failed)
    head = NetworkPrediction(design.name, chosen, (), contacts, slender, warnings, contact_model)
    return PredictionStream(head, design, limits, joints)


def predict_network(
    design: Design,
    pressures: Sequence[float] | None = None,
    *,
    progress: Callable[[int, int], None] | None = None,
    contact_model: str = "rod",
    opening: bool = True,
    direct: bool = False,
    contact: bool = True,
    contact_up_to: float | None = None,
) -> NetworkPrediction:
    """Predict the inflated network at every pressure.

    Args:
        design: the validated design (SI).
        pressures: gauge pressures, Pa; defaults to the design's.
        progress: called as progress(done, total) after each pressure.
        contact_model: "rod" (rod model with contact, default) or "reduced"
            (the paper's reduced model, Supp. E(3)).
        opening: with the rod model, also compute each seam's ``opening_turn``
            (a direct continuation in torque per distinct (P*, r, e/W) in contact,
            cached per run; the slow part); False leaves it None.
        direct: with the rod model, solve every contact point directly instead of
            reading the contact table (which answers inside its range, within 1e-5 rad).
        contact: find first contact at every seam (the only slow step for
            neighbours that differ). False gives the contact-free prediction, exact
            below first contact (``tubenet design`` uses it for its inner loop and
            then checks the result with contact).
        contact_up_to: search first contact between differing neighbours only up
            to this pressure, Pa (>= the highest pressure asked: the states are the
            same; contacts beyond it are reported as not found up to it).

    Returns:
        The :class:`NetworkPrediction` (pressures sorted ascending).
    """
    stream = predict_stream(
        design,
        pressures,
        contact_model=contact_model,
        opening=opening,
        direct=direct,
        contact=contact,
        contact_up_to=contact_up_to,
    )
    return dataclasses.replace(stream.head, states=tuple(stream.states(progress)))
