"""Build the shipped tables of ``tubenet_cli/physics/tables/data/`` (offline, slow).

::

    python tools/build_tables.py section [--output F]            # section_table.npz, ~1 min
    python tools/build_tables.py slenderness [--output F]        # slender_table.npz, ~10 s
    python tools/build_tables.py contact [--output F] [--jobs N]  # contact_table.npz, ~16 min CPU
    python tools/build_tables.py opening [--output F] [--jobs N]  # opening_table.npz, ~14 min CPU

``make table`` builds the first two, ``make contact-table`` and ``make opening-table``
the others (the opening table after the contact table: it follows the same onsets).
The library only reads the tables (:mod:`tubenet_cli.physics.tables`); the grids,
the solves that fill them and the process pool live here. Each table's axes and
fields are described in the docstring of the module that reads it. Progress goes
to stderr, the path written to stdout.
"""

from __future__ import annotations

import argparse
import math
import sys
import time
from collections.abc import Callable, Sequence
from pathlib import Path

import numpy as np

from tubenet_cli.physics.tables import contact_table, opening_table, section_table, slender_table

__all__ = [
    "build_section",
    "build_slenderness",
    "contact_grid",
    "contact_row",
    "build_contact",
    "opening_grid",
    "opening_row",
    "build_opening",
    "build_grid",
    "main",
]

Row = Callable[[float], tuple[np.ndarray, np.ndarray]]
Axes = tuple[np.ndarray, np.ndarray, np.ndarray]

# section table: nodes per decade in P* and r, and the mesh refinement of its solves
_P_PER_DECADE, _R_PER_DECADE, _REFINE = 25, 16, 2.0
# slenderness table: a (P*, r) grid over the section table's range
_SLENDER_NODES = (57, 19)
# contact table (contact_table's docstring): ln r per decade, sqrt(e/W) nodes up to e/W = 0.25,
# u nodes along the branch
_CONTACT_R_PER_DECADE, _E_NODES, _E_MAX, _U_NODES = 16, 16, 0.25, 41
# phi_open varies faster in e/W than phi near e = 0 at high P* (like sqrt(e + e0), e0 of
# order the boundary layer): on the contact table's 16 sqrt(e) nodes it was off by up
# to 2e-5 rad between nodes; the opening table has twice as many
_SEAM_REFINE = 2


def build_section(path: Path | None = None, *, verbose: bool = True) -> Path:
    """Solve the (ln P*, ln r) grid by continuation and write the section table."""
    from tubenet_cli.physics.rods.continuation import continue_to
    from tubenet_cli.physics.rods.section import from_solution

    lo, hi = (math.log10(v) for v in section_table.TABLE_P_RANGE)
    log_p = np.log(np.logspace(lo, hi, int(round((hi - lo) * _P_PER_DECADE)) + 1))
    r_hi = math.log10(section_table.TABLE_R_RANGE[1])
    log_r = np.log(np.logspace(0.0, r_hi, int(round(r_hi * _R_PER_DECADE)) + 1))
    values = {name: np.empty((log_p.size, log_r.size)) for name in section_table.FIELDS}
    start = time.perf_counter()
    for j, lr in enumerate(log_r):
        ratio = float(np.exp(lr))
        for i, sol in enumerate(continue_to(np.exp(log_p), ratio, refine=_REFINE)):
            sec = from_solution(sol, with_profile=False)
            values["phi"][i, j] = sec.phi
            values["w_eff"][i, j] = sec.w_eff
            values["h_eff"][i, j] = sec.h_eff
            values["log_stiffness"][i, j] = math.log(sec.stiffness)
            values["contact_margin"][i, j] = sec.contact_margin
        if verbose:
            print(f"r = {ratio:8.3f}  ({time.perf_counter() - start:5.1f} s)", file=sys.stderr)
    path = section_table.table_path() if path is None else path
    path.parent.mkdir(parents=True, exist_ok=True)
    # stored uncompressed (np.savez): float data barely compresses (349 -> 306 kB) and
    # inflating it cost 1 ms of every start-up that reads it (issue 24)
    np.savez(path, log_p=log_p, log_r=log_r, **values)  # type: ignore[arg-type]
    section_table._spline.cache_clear()
    return path


def build_slenderness(path: Path | None = None) -> Path:
    """Solve the grid (one continuation with profiles per r) and write the slenderness table."""
    from tubenet_cli.physics.api import section_curve

    n_p, n_r = _SLENDER_NODES
    p_range, r_range = section_table.TABLE_P_RANGE, section_table.TABLE_R_RANGE
    log_p = np.linspace(math.log(p_range[0]), math.log(p_range[1]), n_p)
    log_r = np.linspace(math.log(r_range[0]), math.log(r_range[1]), n_r)
    plus = np.empty((n_p, n_r))
    minus = np.empty((n_p, n_r))
    for j, lr in enumerate(log_r):
        sections = section_curve(np.exp(log_p), math.exp(lr), profile=True)
        for i, sec in enumerate(sections):
            assert sec.profile is not None
            plus[i, j] = -math.log(float(np.abs(sec.profile.kappa_plus).max()))
            minus[i, j] = -math.log(float(np.abs(sec.profile.kappa_minus).max()))
    out = path or slender_table.slender_table_path()
    np.savez_compressed(out, log_p=log_p, log_r=log_r, log_radius_plus=plus, log_radius_minus=minus)
    slender_table._table.cache_clear()
    return out


def contact_grid() -> Axes:
    """The axes (ln r, sqrt(e/W), u) of the contact table (its module docstring)."""
    r_hi = math.log10(1000.0)
    n_r = int(round((r_hi - math.log10(2.0)) * _CONTACT_R_PER_DECADE)) + 1
    log_r = np.linspace(math.log(2.0), math.log(1000.0), n_r)
    sqrt_seam = np.linspace(0.0, math.sqrt(_E_MAX), _E_NODES)
    u = np.linspace(0.0, 1.0, _U_NODES)
    return log_r, sqrt_seam, u


def contact_row(lr: float) -> tuple[np.ndarray, np.ndarray]:
    """One ln r row of the contact table: (log_onset (e,), values (field, e, u)); NaN where
    left out (no contact below P_TOP, or a branch that does not stay in contact)."""
    from tubenet_cli.physics.contact.curve import contact_curve, onset_solution
    from tubenet_cli.physics.contact.path import observables
    from tubenet_cli.physics.errors import SolverError

    ratio = float(np.exp(lr))
    seam = np.linspace(0.0, math.sqrt(_E_MAX), _E_NODES) ** 2
    u = np.linspace(0.0, 1.0, _U_NODES)
    fields = contact_table.FIELDS
    values = np.full((len(fields), seam.size, u.size), np.nan)
    log_onset = np.full(seam.size, np.nan)
    for j, e in enumerate(seam):
        state = onset_solution(ratio, float(e), 1.0)
        if state is None or state.p_star >= contact_table.P_TOP:
            continue
        log_on = math.log(state.p_star)
        span = math.log(contact_table.P_TOP) - log_on
        try:
            curve = contact_curve(state.p_star * np.exp(span * u[1:] ** 2), ratio, float(e),
                                  opening=False)  # fmt: skip
        except SolverError as exc:
            print(f"r = {ratio:g}, e/W = {e:g}: left out ({exc})", file=sys.stderr)
            continue
        if not all(c.in_contact for c in curve):
            continue
        log_onset[j] = log_on
        at_onset = observables(state)
        rows = [(at_onset.phi, at_onset.w_eff, at_onset.h_eff, 0.0, 0.0,
                 -math.log(at_onset.compliance))]  # fmt: skip
        rows += [(c.phi, c.w_eff, c.h_eff, c.contact_length, c.contact_force,
                  math.log(c.stiffness)) for c in curve]  # fmt: skip
        values[:, j, :] = np.array(rows).T
    return log_onset, values


def build_contact(path: Path | None = None, *, verbose: bool = True, jobs: int = 1) -> Path:
    """Solve the contact branch on the whole grid by continuation and write the table.

    ``jobs`` > 1 solves the ln r rows in that many worker processes.
    """
    path = contact_table.table_path() if path is None else path
    path = build_grid(contact_row, contact_grid(), contact_table.FIELDS, path, verbose, jobs)
    contact_table._data.cache_clear()
    return path


def opening_grid() -> Axes:
    """Axes (ln r, sqrt(e/W), u): the contact table's, with sqrt(e/W) twice as fine."""
    log_r, sqrt_seam, u = contact_grid()
    return log_r, np.linspace(0.0, sqrt_seam[-1], _SEAM_REFINE * (sqrt_seam.size - 1) + 1), u


def opening_row(lr: float, sqrt_seam: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray]:
    """One ln r row of the opening table: (log_onset (e,), values (field, e, u)); NaN where
    left out (no contact below P_TOP, or where the opening branch stalls)."""
    from tubenet_cli.physics.contact.curve import onset_solution
    from tubenet_cli.physics.contact.opening import opening_branch

    ratio = float(np.exp(lr))
    _, all_seams, u = opening_grid()
    sqrt_seam = all_seams if sqrt_seam is None else sqrt_seam
    fields = opening_table.OPENING_FIELDS
    values = np.full((len(fields), sqrt_seam.size, u.size), np.nan)
    log_onset = np.full(sqrt_seam.size, np.nan)
    for j, e in enumerate(sqrt_seam**2):
        state = onset_solution(ratio, float(e), 1.0)
        if state is None or state.p_star >= contact_table.P_TOP:
            continue
        log_onset[j] = math.log(state.p_star)
        span = math.log(contact_table.P_TOP) - log_onset[j]
        values[:, j, 0] = (0.0, state.phi)
        for k, opened in enumerate(opening_branch(state, state.p_star * np.exp(span * u[1:] ** 2))):
            if opened is not None:
                values[:, j, k + 1] = (opened.torque, opened.phi)
    return log_onset, values


def build_opening(path: Path | None = None, *, verbose: bool = True, jobs: int = 1) -> Path:
    """Follow the opening branch at every (r, e/W) node and write the opening table.

    ``jobs`` > 1 solves the ln r rows in that many worker processes.
    """
    path = opening_table.table_path() if path is None else path
    path = build_grid(
        opening_row, opening_grid(), opening_table.OPENING_FIELDS, path, verbose, jobs
    )
    opening_table._data.cache_clear()
    return path


def build_grid(
    row: Row, axes: Axes, fields: Sequence[str], path: Path, verbose: bool, jobs: int
) -> Path:
    """Solve ``row(ln r)`` -> (ln onset (e), values (field, e, u)) for every ln r of
    ``axes`` = (ln r, sqrt(e/W), u), in ``jobs`` processes, and save the ``.npz`` table.

    Shared by the contact and the opening table.
    """
    log_r, sqrt_seam, u = axes
    start = time.process_time()
    if jobs > 1:
        from multiprocessing import Pool

        with Pool(jobs) as pool:
            rows = pool.map(row, [float(x) for x in log_r], chunksize=1)
    else:
        rows = []
        for lr in log_r:
            rows.append(row(float(lr)))
            if verbose:
                print(f"r = {math.exp(lr):8.3f}  ({time.process_time() - start:6.1f} s CPU)",
                      file=sys.stderr)  # fmt: skip
    log_onset = np.stack([r[0] for r in rows])
    stacked = np.stack([r[1] for r in rows], axis=1)  # (field, r, e, u)
    values = {name: stacked[k] for k, name in enumerate(fields)}
    path.parent.mkdir(parents=True, exist_ok=True)
    # uncompressed, as the section table (1394 kB, not 1053: read in 2.2 ms, not 5.1)
    np.savez(path, log_r=log_r, sqrt_seam=sqrt_seam, u=u, log_onset=log_onset, **values)  # type: ignore[arg-type]
    return path


_BUILDERS: dict[str, tuple[Callable[..., Path], bool, str]] = {
    # table: (builder, takes --jobs, help)
    "section": (build_section, False, "regenerate the cross-section table"),
    "slenderness": (build_slenderness, False, "regenerate the slenderness table"),
    "contact": (build_contact, True, "regenerate the contact-branch table"),
    "opening": (build_opening, True, "regenerate the opening-branch table (after contact)"),
}


def main(argv: list[str] | None = None) -> int:
    """``python tools/build_tables.py {section,slenderness,contact,opening} [--output F]
    [--jobs N]``: rebuild one shipped table, print the path written."""
    parser = argparse.ArgumentParser(
        prog="python tools/build_tables.py", description="Build a shipped table (slow)."
    )
    sub = parser.add_subparsers(dest="table", required=True, metavar="TABLE")
    for name, (_, parallel, what) in _BUILDERS.items():
        cmd = sub.add_parser(name, help=what, description=what)
        cmd.add_argument("--output", type=Path, default=None, help="write here instead")
        if parallel:
            cmd.add_argument("--jobs", type=int, default=1, help="worker processes (ln r rows)")
    args = parser.parse_args(argv)
    build, parallel, _ = _BUILDERS[args.table]
    print(build(args.output, jobs=args.jobs) if parallel else build(args.output))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
