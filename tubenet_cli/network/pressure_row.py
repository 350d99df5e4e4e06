"""One pressure's entry of ``predict --json``'s ``pressures`` as a dict (units, keys
and sign convention: :mod:`.prediction_report`)."""

from __future__ import annotations

import math

from tubenet_cli.network.predict import PressureState
from tubenet_cli.notices import as_dict
from tubenet_cli.units import display

_r = display  # SI -> the output unit at full precision; None for missing or infinite values

__all__ = ["pressure_row"]


def _side(curl: int) -> str:
    return {1: "recto", -1: "verso", 0: "none"}[curl]


def _tube_row(state: PressureState, i: int) -> dict:
    t = state.tubes[i]
    n = len(state.tubes)
    used = [t.phi_bottom] if i > 0 else []
    used += [t.phi_top] if i < n - 1 else []
    return {
        "tube": t.index,
        "zone": t.zone,
        "p_star": _r(t.p_star),
        "phi_deg": _r(math.degrees(t.phi)),
        "phi_used_deg": _r(math.degrees(min(used) if used else t.phi)),
        "curls_to": _side(t.curl),
        "w_eff_mm": _r(t.w_eff, 1e3),
        "h_eff_mm": _r(t.h_eff, 1e3),
        "w_eff_used_mm": _r(t.w_eff_used, 1e3),
        "h_eff_used_mm": _r(t.h_eff_used, 1e3),
        "curvature_per_m": _r(t.curl * abs(t.kappa0)),  # > 0 towards recto
        "k_junction_n_m_per_rad_m": _r(t.stiffness),
        "regime": t.regime,
        "kappa0_per_m": _r(t.kappa0),  # old, unsigned: this release only
        "k_junction_nm_per_rad_m": _r(t.stiffness),  # old name: this release only
    }


def _network_row(state: PressureState) -> dict:
    chain, seams = state.chain, state.seams
    return {
        "curvature_per_m": _r(chain.mean_curvature),
        "radius_mm": _r(chain.radius, 1e3),
        "max_curvature_per_m": _r(max((abs(s.curvature) for s in seams), default=None)),
        "shrink_ratio": _r(chain.shrink_ratio),
        "end_to_end_mm": _r(chain.end_to_end, 1e3),
        "wrap_deg": _r(math.degrees(chain.wrap)),
        "closes_on_itself": chain.closed,
        "seams_in_contact": sum(s.in_contact for s in seams),
        "seams": len(seams),
        "k_seam_min_n_m_per_rad_m": _r(min((s.stiffness for s in seams), default=None)),
        "k_seam_min_nm_per_rad_m": _r(min((s.stiffness for s in seams), default=None)),  # old
        "centre_line_mm": [[float(u) * 1e3, float(z) * 1e3] for u, z in chain.vertices],
    }


def _self_contact_row(state: PressureState) -> dict | None:
    """``self_contact``: rolled or not, the touching pairs and their forces (None: not computed)."""
    sc = state.self_contact
    if sc is None:
        return None
    return {
        "rolled": sc.rolled,
        "first_self_contact_kpa": _r(sc.first_pressure, 1e-3),
        "contacts": [
            {
                "tube_a": c.tube_a,
                "tube_b": c.tube_b,
                "seam": c.seam,
                "force_n_per_m": _r(c.force),
                "gap_mm": _r(c.gap, 1e3),
                "point_a_mm": [float(x) * 1e3 for x in c.point_a],
                "point_b_mm": [float(x) * 1e3 for x in c.point_b],
            }
            for c in sc.contacts
        ],
        "capsule_radius_mm": [r * 1e3 for r in sc.radii],
        "balance_residual_n_m_per_m": _r(sc.balance_residual),
        "neighbour_moment_n_m_per_m": [_r(m) for m in sc.seam_reactions],
        "unrolled_centre_line_mm": [
            [float(u) * 1e3, float(z) * 1e3] for u, z in sc.unrolled.vertices
        ],
    }


def pressure_row(state: PressureState) -> dict:
    """One entry of ``pressures`` in the JSON (:func:`to_dict`)."""
    return {
        "pressure_kpa": _r(state.pressure, 1e-3),
        "network": _network_row(state),
        "tubes": [_tube_row(state, i) for i in range(len(state.tubes))],
        "seams": [
            {
                "seam": s.seam,
                "turn_deg": _r(math.degrees(s.turn)),
                "curvature_per_m": _r(s.curvature),
                "in_contact": s.in_contact,
                "k_seam_n_m_per_rad_m": _r(s.stiffness),
                "k_seam_free_n_m_per_rad_m": _r(s.stiffness_free),
                "opening_turn_deg": (
                    None if s.opening_turn is None else _r(math.degrees(s.opening_turn))
                ),
                "k_seam_nm_per_rad_m": _r(s.stiffness),  # old names: this release
                "k_seam_free_nm_per_rad_m": _r(s.stiffness_free),
            }
            for s in state.seams
        ],
        "helices": [
            {
                "zone": name,
                "alpha_deg": _r(math.degrees(h.alpha)),
                "radius_mm": _r(h.radius, 1e3),
                "pitch_mm": _r(h.pitch, 1e3),
                "contraction": _r(h.contraction),
            }
            for name, h in state.helices
        ],
        "warnings": [as_dict(n) for n in state.warnings],
        "self_contact": _self_contact_row(state),
    }
