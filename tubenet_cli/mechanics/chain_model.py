"""The chain of a design at one pressure, as ``predict_network`` builds it (SI).

One rigid chord of length W_eff,i per tube and, at every interior seam k, a
rotational spring K_seam,k (N*m/rad per metre of seam, ``SeamState``) times
the tube length, at rest at the predicted turn. Touching seams are piecewise
(``springs.py``): ``stiffness`` until the turn has opened by
``opening_turn``, then ``stiffness_free``; a touching seam without an
opening turn uses K_eff (``stiffness_free``) and a note says so. Self-weight:
each tube's mass is both sheets' areal density over W plus the patch's over
W - 2 margin, times the tube length.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from tubenet_cli.design.layout import Design
from tubenet_cli.mechanics.chain_equations import Chain
from tubenet_cli.mechanics.springs import SeamSprings
from tubenet_cli.network.predict import SeamState
from tubenet_cli.notices import CHAIN_CLOSED, CONTACT_NO_OPENING, PITCH_IN_PLANE, Notice

__all__ = [
    "G",
    "LoadError",
    "SeamSpringInfo",
    "seam_springs",
    "seam_spring_arrays",
    "network_chain",
]

G = 9.80665  # standard gravity, m/s^2


class LoadError(ValueError):
    """A load case that cannot be computed (missing data, undefined geometry).

    ``problems`` lists (design key path, message) pairs when the design lacks data.
    """

    def __init__(self, message: str, problems: Sequence[tuple[str, str]] = ()) -> None:
        super().__init__(message)
        self.problems = tuple(problems)


@dataclass(frozen=True)
class SeamSpringInfo:
    """The spring of one interior seam (k), per metre of seam as in ``SeamState``.

    Attributes:
        seam: k. rest_turn: rad. stiffness, stiffness_free: N*m/rad per m.
        opening_turn: rad or None. model: ``"linear"``, ``"contact"`` (piecewise)
        or ``"contact-k-eff"`` (touching, no opening angle known: K_eff used).
    """

    seam: int
    rest_turn: float
    stiffness: float
    stiffness_free: float
    opening_turn: float | None
    model: str


def _masses(design: Design) -> np.ndarray:
    """Mass of every tube, kg: both sheets over W and the patch over W - 2 margin."""
    missing: list[tuple[str, str]] = []
    for face, sheet in (("recto", design.recto), ("verso", design.verso)):
        if sheet.areal_density is None:
            missing.append(
                (f"sheets.{face}", f"no areal density for {sheet.name!r}: give `areal_density`")
            )
    length, out = design.network.length, []
    for tube in design.network.tubes:
        rho = (design.recto.areal_density or 0.0) + (design.verso.areal_density or 0.0)
        mass = rho * tube.width
        if tube.patch is not None:
            p_rho = tube.patch.material.areal_density
            if p_rho is None:
                item = (
                    "patches",
                    f"no areal density for the {tube.patch.material.name!r} patch: "
                    "give `areal_density`",
                )
                if item not in missing:
                    missing.append(item)
                p_rho = 0.0
            mass += p_rho * max(tube.width - 2.0 * tube.patch.margin, 0.0)
        out.append(mass * length)
    if missing:
        text = "; ".join(f"{path}: {message}" for path, message in missing)
        raise LoadError(f"self-weight needs the areal densities: {text}", missing)
    return np.asarray(out)


def seam_springs(seams: Sequence[SeamState], tube_length: float):
    """Springs of the interior seams (N*m/rad: per-metre stiffness x tube length).

    Returns (SeamSprings, infos, seams in contact without an opening turn).
    """
    infos, k_eff_only = [], []
    rest, k_c, k_f, opening, sign = [], [], [], [], []
    for seam in seams:
        model, k1, k2, d_o, s = _law(seam)
        if model == "contact-k-eff":
            k_eff_only.append(seam.seam)
        infos.append(
            SeamSpringInfo(
                seam.seam, seam.turn, seam.stiffness, seam.stiffness_free, seam.opening_turn, model
            )
        )
        rest.append(seam.turn)
        k_c.append(k1 * tube_length)
        k_f.append(k2 * tube_length)
        opening.append(d_o)
        sign.append(s)
    springs = SeamSprings(
        np.asarray(rest, float),
        np.asarray(k_c, float),
        np.asarray(k_f, float),
        np.asarray(opening, float),
        np.asarray(sign, float),
    )
    return springs, tuple(infos), k_eff_only


def _law(seam: SeamState) -> tuple[str, float, float, float, float]:
    """(model, k_contact, k_free, opening turn, opening sign) of a seam, per metre."""
    if seam.in_contact and seam.opening_turn is not None and seam.turn != 0.0:
        s = -math.copysign(1.0, seam.turn)  # opening = uncurling the seam
        return "contact", seam.stiffness, seam.stiffness_free, seam.opening_turn, s
    if seam.in_contact:
        return "contact-k-eff", seam.stiffness_free, seam.stiffness_free, math.inf, 0.0
    return "linear", seam.stiffness, seam.stiffness, math.inf, 0.0


def seam_spring_arrays(seams: Sequence[SeamState], tube_length: float) -> SeamSprings:
    """``seam_springs(seams, tube_length)[0]`` alone: the same arrays, no infos."""
    rest: list[float] = []
    k_contact: list[float] = []
    k_free: list[float] = []
    opening: list[float] = []
    sign: list[float] = []
    inf = math.inf
    for seam in seams:  # _law of each, written out, as floats
        turn = seam.turn
        if not seam.in_contact:  # linear
            k = float(seam.stiffness * tube_length)
            k_contact.append(k)
            k_free.append(k)
            opening.append(inf)
            sign.append(0.0)
        elif seam.opening_turn is not None and turn != 0.0:  # contact
            k_contact.append(float(seam.stiffness * tube_length))
            k_free.append(float(seam.stiffness_free * tube_length))
            opening.append(float(seam.opening_turn))
            sign.append(-math.copysign(1.0, turn))
        else:  # contact-k-eff
            k = float(seam.stiffness_free * tube_length)
            k_contact.append(k)
            k_free.append(k)
            opening.append(inf)
            sign.append(0.0)
        rest.append(float(turn))
    lists = (rest, k_contact, k_free, opening, sign)
    rows = np.array(lists, float).reshape(5, len(rest))  # one array, a row each
    springs = SeamSprings(rows[0], rows[1], rows[2], rows[3], rows[4])
    springs.__dict__["floats"] = lists  # SeamSprings.floats, made here (the same floats)
    return springs


def network_chain(design: Design, pressure: float, *, self_weight: bool = False):
    """The chain at a pressure: (Chain, PressureState, seam infos, notes as coded notices).

    Springs are the ``SeamState`` stiffnesses times the tube length (N*m/rad).
    """
    from tubenet_cli.network.predict import predict_network

    state = predict_network(design, [pressure]).states[0]
    springs, infos, k_eff_only = seam_springs(state.seams, design.network.length)
    notes: list[Notice] = []
    if k_eff_only:
        notes.append(Notice(CONTACT_NO_OPENING, seams=tuple(k_eff_only)))
    if any(z.pitch_angle != 0.0 for z in design.network.zones):
        notes.append(Notice(PITCH_IN_PLANE))
    if state.chain.closed:
        notes.append(Notice(CHAIN_CLOSED))
    chords = np.asarray([t.w_eff for t in state.tubes], float)
    masses = _masses(design) if self_weight else None
    return Chain(chords, springs, masses), state, tuple(infos), notes
