"""The inflated network as a 3-D surface: one closed triangle mesh per tube (SI, m).

Construction (the models of ``predict``, nothing new):

- *Cross-section plane* (u across the tubes, z towards recto, as in
  :mod:`.chain`): the chain of chords gives the seam positions; tube i's
  section outline (the rod model's profile at its (P*, r), perimeter 2W) is
  placed on its chord, junctions on the seams, its soft sheet on the side
  the tube curls to::

      P = m_i + W (x t_i + (y - y_j) c_i n_i)

  with m_i the chord's midpoint, t_i its direction, n_i the normal towards
  +z for a flat chain, c_i = +1 when the soft sheet is recto (curl towards
  recto), -1 when verso. At every seam the outward tangents of the two
  outlines then coincide (the chain turns by phi_a + phi_b there).
- *Along the tubes* (X, the tube axis): each tube is swept straight over its
  length L (the chain model keeps the tubes parallel to one axis). In a zone
  with pitch angle alpha, tube k starts W tan(alpha) further along the axis
  than tube k - 1 (its ends lie on the pattern's edges), so the zone's edges
  wind as helices around the curl axis (``chain.helix_figures``); offsets
  carry on across zone boundaries so that zones stay joined.
- *Ends*: each tube is closed by two flat caps (fans from the outline's
  centroid): the real ends flatten over about one width, which the mesh does
  not model. After contact the outlines are the contact-free ones, stretched
  along their chords to end on the seams (the chain uses the contact W_eff),
  and may overlap their neighbours slightly.

Coordinates: X along the tubes (from the first tube's start), Y = u, Z = z.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import lru_cache
from typing import TYPE_CHECKING

import numpy as np

from tubenet_cli.design.layout import Design
from tubenet_cli.network.predict import PressureState

if TYPE_CHECKING:
    from tubenet_cli.network.watertight import NetworkSurface

__all__ = [
    "TubeMesh",
    "PlacedRing",
    "placed_rings",
    "tube_meshes",
    "section_outline",
    "export_bytes",
    "EXPORT_FORMATS",
    "EXPORT_UNITS",
    "OUTLINE_POINTS",
]

OUTLINE_POINTS = 96  # points on a section outline
_ROUND = 6  # significant digits of (P*, r) in the profile cache


@dataclass(frozen=True)
class TubeMesh:
    """One tube's closed surface: vertices (n, 3) in m, faces (m, 3) indices, outward."""

    index: int
    zone: str
    vertices: np.ndarray
    faces: np.ndarray


@lru_cache(maxsize=256)
def _outline(p_star: float, ratio: float, points: int) -> tuple[np.ndarray, float]:
    from tubenet_cli.physics import cross_section

    sec = cross_section(p_star, ratio, profile=True)
    prof = sec.profile
    assert prof is not None
    quarter = points // 4
    u = np.linspace(0.0, 0.5, quarter, endpoint=False)  # arc length from an arc's start
    end = float(prof.s[-1])

    def along(xs: np.ndarray, ys: np.ndarray, s: np.ndarray) -> np.ndarray:
        return np.column_stack([np.interp(s, prof.s, xs), np.interp(s, prof.s, ys)])

    stiff = along(prof.x_plus, prof.y_plus, u * end / 0.5)  # mid -> right junction
    soft = along(prof.x_minus, prof.y_minus, end - u * end / 0.5)  # right junction -> mid
    mirror = np.array([-1.0, 1.0])
    ring = np.vstack(
        [
            stiff,
            soft,
            along(prof.x_minus, prof.y_minus, u * end / 0.5) * mirror,  # mid -> left junction
            along(prof.x_plus, prof.y_plus, end - u * end / 0.5) * mirror,  # left junction -> mid
        ]
    )
    return ring, float(prof.y_plus[-1])


def section_outline(
    p_star: float, ratio: float, points: int = OUTLINE_POINTS
) -> tuple[np.ndarray, float]:
    """Closed section outline (points, 2) in units of W, and the junctions' height y_j.

    From the rod model's profile (direct solve, cached per (P*, r) to 6 digits),
    each of the four half-rods resampled uniformly in arc length (``points``
    a multiple of 4), so that both junctions are vertices; counter-clockwise,
    stiff rod below, soft rod above.
    """
    key = (float(f"{p_star:.{_ROUND}g}"), float(f"{ratio:.{_ROUND}g}"))
    return _outline(key[0], key[1], points)


def _flat_outline(points: int) -> tuple[np.ndarray, float]:
    """A deflated tube: a thin lens of perimeter 2 (units of W), for P* = 0."""
    t = np.linspace(0.0, 2.0 * math.pi, points, endpoint=False)
    return np.column_stack([0.5 * np.cos(t), 1e-3 * np.sin(t)]), 0.0


def _prism(ring: np.ndarray, x0: float, x1: float) -> tuple[np.ndarray, np.ndarray]:
    """Closed prism over a (counter-clockwise) ring in the (Y, Z) plane, from X = x0 to x1."""
    n = len(ring)
    centre = ring.mean(axis=0)
    lower = np.column_stack([np.full(n, x0), ring])
    upper = np.column_stack([np.full(n, x1), ring])
    vertices = np.vstack([lower, upper, [[x0, *centre], [x1, *centre]]])
    i = np.arange(n)
    j = (i + 1) % n
    side = np.vstack([np.column_stack([i, j, n + j]), np.column_stack([i, n + j, n + i])])
    c0, c1 = 2 * n, 2 * n + 1
    cap0 = np.column_stack([np.full(n, c0), j, i])
    cap1 = np.column_stack([np.full(n, c1), n + i, n + j])
    return vertices, np.vstack([side, cap0, cap1])


@dataclass(frozen=True)
class PlacedRing:
    """One tube's section outline placed in the (Y, Z) plane (m, counter-clockwise), swept X0..X1."""

    index: int
    zone: str
    width: float
    ring: np.ndarray
    x0: float
    x1: float


def placed_rings(
    design: Design, state: PressureState, points: int = OUTLINE_POINTS
) -> list[PlacedRing]:
    """Every tube's outline on its chord, and where along the axis it starts and ends."""
    tubes = design.network.tubes
    verts2d = np.asarray(state.chain.vertices)
    length = design.network.length
    out = []
    offset = 0.0
    for tube, ts in zip(tubes, state.tubes, strict=True):
        if ts.p_star > 0:
            ring, y_j = section_outline(ts.p_star, tube.ratio, points)
        else:
            ring, y_j = _flat_outline(points)
        a, b = verts2d[tube.index], verts2d[tube.index + 1]
        chord = b - a
        t_hat = chord / np.linalg.norm(chord)
        n_hat = np.array([-t_hat[1], t_hat[0]])
        side = -1.0 if ts.curl < 0 else 1.0
        local = ring - np.array([0.0, y_j])
        # end on the seams: after contact the chord is the contact W_eff, the outline the free one
        stretch = float(np.linalg.norm(chord)) / (tube.width * float(np.ptp(local[:, 0])))
        placed = 0.5 * (a + b) + tube.width * (
            stretch * local[:, :1] * t_hat + side * local[:, 1:] * n_hat
        )
        if side < 0:  # mirrored: keep the ring counter-clockwise (outward normals)
            placed = placed[::-1]
        out.append(PlacedRing(tube.index, tube.zone, tube.width, placed, offset, offset + length))
        offset += tube.width * math.tan(tube.pitch_angle)
    return out


def tube_meshes(
    design: Design, state: PressureState, points: int = OUTLINE_POINTS
) -> list[TubeMesh]:
    """Closed meshes of every tube of ``design`` at the predicted ``state`` (module docstring)."""
    out = []
    for placed in placed_rings(design, state, points):
        vertices, faces = _prism(placed.ring, placed.x0, placed.x1)
        out.append(TubeMesh(placed.index, placed.zone, vertices, faces))
    return out


EXPORT_FORMATS = {".glb": "glb", ".stl": "stl", ".obj": "obj"}
EXPORT_UNITS = {"glb": "m", "stl": "mm", "obj": "mm"}  # glTF's unit is the metre


def export_bytes(surface: NetworkSurface, file_type: str) -> bytes:
    """One closed surface as ``glb`` (metres; one named node per tube's part), ``stl`` or ``obj`` (mm).

    Raises:
        ValueError: an unsupported ``file_type``.
    """
    import trimesh

    if file_type not in EXPORT_FORMATS.values():
        raise ValueError(f"unsupported 3-D format {file_type!r} (use .glb, .stl or .obj)")
    scale = 1.0 if EXPORT_UNITS[file_type] == "m" else 1e3
    if file_type == "glb":
        scene = trimesh.Scene()
        for tube in np.unique(surface.face_tube):
            faces = surface.faces[surface.face_tube == tube]
            used, local = np.unique(faces, return_inverse=True)
            part = trimesh.Trimesh(
                vertices=surface.vertices[used] * scale,
                faces=local.reshape(faces.shape),
                process=False,
            )
            name = f"tube-{int(tube)}"
            scene.add_geometry(part, node_name=name, geom_name=name)
        data = scene.export(file_type="glb")
    else:
        whole = trimesh.Trimesh(
            vertices=surface.vertices * scale, faces=surface.faces, process=False
        )
        data = whole.export(file_type=file_type)
    return data.encode() if isinstance(data, str) else bytes(data)
