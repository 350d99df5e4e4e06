"""The direct curve's paths of issue 24, direct3, against the code they replace.

A curve turned into sections as it is solved (``sections_along``), a bounded set of kept
free systems, and the solver's records written out instead of ``@dataclass``: each must
give what the code before gave, to the bit.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest

from tubenet_cli.physics import section_curve
from tubenet_cli.physics.rods import assembly
from tubenet_cli.physics.rods.collocation import BATCH, Grading, Mesh, NewtonResult
from tubenet_cli.physics.rods.continuation import Solution, continue_each, continue_to
from tubenet_cli.physics.rods.linear import LinearLimit, linear_limit
from tubenet_cli.physics.rods.section import sections_along, sections_of


def _bits(section) -> tuple:
    """Every field of a CrossSection, floats by their bits (NaN and -0.0 told apart)."""
    out = []
    for field in dataclasses.fields(section):
        value = getattr(section, field.name)
        if isinstance(value, float):
            value = np.float64(value).tobytes()
        elif field.name == "profile" and value is not None:
            value = tuple(getattr(value, f.name).tobytes() for f in dataclasses.fields(value))
        out.append(value)
    return tuple(out)


@pytest.mark.parametrize(
    "p_stars",
    [
        list(np.geomspace(1e-3, 1e4, 40)),  # increasing, several runs of BATCH nodes
        [30.0, 0.01, 900.0, 0.01, 5.0, 1e4, 2.0],  # any order, a point twice
        [0.2],
    ],
)
@pytest.mark.parametrize(("profile", "margin"), [(False, False), (False, True), (True, True)])
def test_a_curve_turned_into_sections_as_solved_is_the_curve_solved_first(p_stars, profile, margin):
    ratio = 3.0
    before = sections_of(continue_to(p_stars, ratio), with_profile=profile, margin=margin)
    along = sections_along(
        continue_each(p_stars, ratio), len(p_stars), with_profile=profile, margin=margin
    )
    assert [_bits(s) for s in along] == [_bits(s) for s in before]
    assert [s.p_star for s in along] == [float(p) for p in p_stars]  # the order given
    # and section_curve is that path
    curve = section_curve(p_stars, ratio, profile=profile, margin=margin)
    assert [_bits(s) for s in curve] == [_bits(s) for s in before]


def test_continue_each_gives_every_point_once_along_the_path():
    p_stars = [5.0, 0.1, 5.0, 50.0]
    pairs = list(continue_each(p_stars, 2.0))
    assert [k for k, _ in pairs] == [1, 0, 2, 3]  # increasing P*, ties in the given order
    assert pairs[1][1] is pairs[2][1]  # the same point once solved
    solved = continue_to(p_stars, 2.0)
    for (k, sol), again in zip(sorted(pairs, key=lambda kv: kv[0]), solved, strict=True):
        assert sol.p_star == again.p_star == p_stars[k]
        assert np.array_equal(sol.y, again.y)
    assert list(continue_each([], 2.0)) == []


def test_sections_along_sends_runs_of_batch_nodes_to_the_residual_pass(monkeypatch):
    import tubenet_cli.physics.rods.section as section_module

    runs = []
    real = section_module.fill_residuals

    def counting(results):
        runs.append(sum(r.y.shape[1] for r in results))
        real(results)

    monkeypatch.setattr(section_module, "fill_residuals", counting)
    p_stars = list(np.geomspace(1e-3, 1e3, 30))
    sections_along(continue_each(p_stars, 2.0), len(p_stars), with_profile=False)
    assert len(runs) > 2 and all(n >= BATCH for n in runs[:-1]) and runs[-1] > 0


def test_the_kept_free_systems_are_bounded_and_reused_most_recent_first(monkeypatch):
    monkeypatch.setattr(assembly._KEPT, "systems", {})
    meshes = [np.linspace(0.0, 0.5, n) for n in (20, 21, 22, 23, 24, 25)]
    for s in meshes:
        s.setflags(write=False)
    first = assembly.free_system(meshes[0], 1.0, 2.0, 0.0)
    for s in meshes[1:4]:
        assembly.free_system(s, 1.0, 2.0, 0.0)
    assert assembly.free_system(meshes[0], 3.0, 2.0, 0.0) is first  # kept, and used last
    assembly.free_system(meshes[4], 1.0, 2.0, 0.0)  # drops the least recently used (21)
    kept = assembly._KEPT.systems
    assert len(kept) == assembly._KEEP
    assert [key[0] for key in kept] == [22, 23, 20, 24]
    # a system dropped and made again assembles what the kept one did
    y = np.random.default_rng(3).standard_normal((12, 21))
    res_a, band_a = (
        a.copy() for a in assembly.FreeSystem(21, 2.0, 0.0).at(meshes[1], 1.0).assemble(y)
    )
    res_b, band_b = assembly.free_system(meshes[1], 1.0, 2.0, 0.0).assemble(y)
    assert np.array_equal(res_a, res_b) and np.array_equal(band_a, band_b)


def test_the_written_out_records_behave_as_the_dataclasses_they_replace():
    g = Grading(32.0, 2.0)
    assert repr(g) == "Grading(per=32.0, decay=2.0)"
    assert g == Grading(32.0, 2.0) and g != Grading(32.0, 3.0) and hash(g) == hash((32.0, 2.0))
    with pytest.raises(AttributeError):
        g.per = 1.0  # frozen
    with pytest.raises(AttributeError):
        del g.decay
    lim = linear_limit(2.0)
    assert lim == LinearLimit(lim.ratio, lim.m, lim.a_coef, lim.c_coef)
    assert repr(lim).startswith("LinearLimit(ratio=2.0, m=")
    s = np.linspace(0.0, 0.5, 9)
    mesh = Mesh(s, (0.1, 0.2), 1.0)
    assert mesh.s is s and mesh.layers == (0.1, 0.2) and mesh.refine == 1.0
    with pytest.raises(AttributeError):
        mesh.refine = 2.0
    sol = continue_to([0.5], 2.0)[0]
    assert isinstance(sol, Solution) and isinstance(sol.newton, NewtonResult)
    with pytest.raises(TypeError):
        hash(sol)  # mutable with equality: unhashable, as a dataclass
    sol.steps += 1  # mutable
    res = sol.newton
    again = NewtonResult(res.y, res.dy_dlogp, res.dy_dtorque, res.iterations, res.step, res.at)
    assert again.history == () and again._final is None
    assert "_final" not in repr(res) and repr(res).startswith("NewtonResult(y=array(")
    assert math.isfinite(res.residual)  # the lazy final pass still runs


@pytest.mark.parametrize("name", ["CrossSection", "SectionProfile", "ContactOnset"])
def test_the_public_results_are_still_the_frozen_dataclasses_they_were(name):
    from tubenet_cli.physics import ContactOnset, CrossSection, SectionProfile

    cls = {"CrossSection": CrossSection, "SectionProfile": SectionProfile,
           "ContactOnset": ContactOnset}[name]  # fmt: skip
    fields = dataclasses.fields(cls)
    assert cls.FIELDS == tuple(f.name for f in fields)
    # the dataclass the module declared before (frozen=True, every method generated)
    reference = dataclasses.make_dataclass(
        name,
        [
            (f.name, f.type, f) if f.default is not dataclasses.MISSING else (f.name, f.type)
            for f in fields
        ],  # fmt: skip
        frozen=True,
    )
    sol = continue_to([3.0], 2.0)[0]
    from tubenet_cli.physics.rods.section import from_solution

    section = from_solution(sol, with_profile=False)  # (no arrays: hashable)
    source = {"CrossSection": section,
              "SectionProfile": from_solution(sol, with_profile=True).profile,
              "ContactOnset": ContactOnset(0.5, 0.25)}[name]  # fmt: skip
    values = {f.name: getattr(source, f.name) for f in fields}
    ours, theirs = cls(**values), reference(**values)
    assert repr(ours) == repr(theirs)
    assert dataclasses.asdict(ours).keys() == dataclasses.asdict(theirs).keys()
    first = fields[0].name
    with pytest.raises(AttributeError):
        setattr(ours, first, 1.0)  # frozen
    changed = dataclasses.replace(ours, **{first: values[first]})
    assert type(changed) is cls
    assert all(getattr(changed, f.name) is getattr(ours, f.name) for f in fields)
    assert ours.__eq__(theirs) is NotImplemented  # another class: not equal, as dataclasses
    if name != "SectionProfile":  # (arrays: neither compares nor hashes, as before)
        twin = cls(**values)
        assert twin == ours and hash(twin) == hash(ours) == hash(theirs)
        assert twin != dataclasses.replace(ours, **{first: 7.0})
    # positional construction in the declared order, defaults as declared
    positional = cls(*[values[f.name] for f in fields if f.default is dataclasses.MISSING])
    for f in fields:
        expected = values[f.name] if f.default is dataclasses.MISSING else f.default
        got = getattr(positional, f.name)
        assert got is expected or (
            isinstance(got, float) and math.isnan(got) and math.isnan(expected)
        )


def test_the_pressure_column_of_the_tangents_is_the_formula_it_replaces():
    # FreeSystem.at writes -P* (-h f_P) on the dp rows from a product kept per mesh
    from tubenet_cli.physics.rods.collocation import make_mesh

    for ratio in (1.0, 7.0):
        mesh, other = make_mesh(50.0, ratio), make_mesh(0.01, ratio)
        system = assembly.FreeSystem(mesh.s.size, ratio, 0.0)
        for s, p_star in ((mesh.s, 50.0), (mesh.s, 3e3), (other.s, 0.01), (mesh.s, 1e-6)):
            if s.size != mesh.s.size:
                continue
            system.at(s, p_star)
            lay = system.lay
            expected = -p_star * (-np.diff(s)[None, :] * lay.dp_values[:, None])
            got = system.rhs_cols[lay.dp_rows, 1]
            assert np.array_equal(got, expected)
            assert np.array_equal(np.signbit(got), np.signbit(expected))
            others = np.ones(system.rhs_cols.shape[0], dtype=bool)
            others[lay.dp_rows.ravel()] = False
            assert not system.rhs_cols[others, 1].any()  # nothing else in that column
