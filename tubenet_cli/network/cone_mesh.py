"""The inflated cone as a closed 3-D mesh, its fitted apex angle, and a profile plot.

The mesh revolves the meridian (R, z) about the z axis, thickened along its
normal by the inflated spoke height H_eff(rho) (at least ``MIN_WALL``): a
closed, watertight solid (SI metres, as ``network.surface.TubeMesh``;
written with ``network.surface.export_bytes``).
"""

from __future__ import annotations

import numpy as np

from tubenet_cli.io import figure_bytes
from tubenet_cli.network.cone import ConeState
from tubenet_cli.network.surface import TubeMesh

__all__ = [
    "cone_mesh",
    "cone_export",
    "write_profile_plot",
    "MIN_WALL",
    "SEGMENTS",
]

MIN_WALL = 0.2e-3
"""Thinnest wall of the exported solid, m (a flat sheet still has a volume)."""
SEGMENTS = 180
"""Segments around the axis."""


def _profile(state: ConeState) -> np.ndarray:
    """Closed (R, z) loop: the meridian offset by +- H_eff / 2 along its normal."""
    r, z = state.radius, state.z
    tangent = np.gradient(np.column_stack([r, z]), axis=0)
    tangent /= np.linalg.norm(tangent, axis=1, keepdims=True)
    normal = np.column_stack([-tangent[:, 1], tangent[:, 0]])
    half = 0.5 * np.maximum(state.h_eff, MIN_WALL)[:, None]
    mid = np.column_stack([r, z])
    return np.vstack([mid + half * normal, (mid - half * normal)[::-1]])


def cone_mesh(state: ConeState, segments: int = SEGMENTS) -> TubeMesh:
    """The closed surface of revolution at ``state`` (vertices in m, faces outward)."""
    loop = _profile(state)
    nxt = np.roll(loop, -1, axis=0)
    if np.sum(loop[:, 0] * nxt[:, 1] - nxt[:, 0] * loop[:, 1]) < 0:  # counter-clockwise: outward
        loop = loop[::-1]
    n, m = len(loop), segments
    t = np.linspace(0.0, 2.0 * np.pi, m, endpoint=False)
    vertices = np.column_stack(
        [
            (loop[None, :, 0] * np.cos(t)[:, None]).ravel(),
            (loop[None, :, 0] * np.sin(t)[:, None]).ravel(),
            np.tile(loop[:, 1], m),
        ]
    )
    i, j = np.meshgrid(np.arange(m), np.arange(n), indexing="ij")
    a = i * n + j
    b = ((i + 1) % m) * n + j
    c = ((i + 1) % m) * n + (j + 1) % n
    d = i * n + (j + 1) % n
    faces = np.vstack(
        [
            np.column_stack([a.ravel(), b.ravel(), c.ravel()]),
            np.column_stack([a.ravel(), c.ravel(), d.ravel()]),
        ]
    )
    return TubeMesh(0, "cone", vertices, faces)


def cone_export(mesh: TubeMesh, file_type: str) -> bytes:
    """The cone (one closed mesh, vertices in m) as ``glb`` (glTF's unit, metres, one node
    ``cone``), or ``stl`` / ``obj`` in mm (``surface.EXPORT_UNITS``)."""
    import trimesh

    from tubenet_cli.network.surface import EXPORT_FORMATS, EXPORT_UNITS

    if file_type not in EXPORT_FORMATS.values():
        raise ValueError(f"unsupported 3-D format {file_type!r} (use .glb, .stl or .obj)")
    scale = 1.0 if EXPORT_UNITS[file_type] == "m" else 1e3
    solid = trimesh.Trimesh(vertices=mesh.vertices * scale, faces=mesh.faces, process=False)
    if file_type == "glb":
        scene = trimesh.Scene()
        scene.add_geometry(solid, node_name="cone", geom_name="cone")
        return bytes(scene.export(file_type="glb"))
    data = solid.export(file_type=file_type)
    return data.encode() if isinstance(data, str) else bytes(data)


def write_profile_plot(states: list[ConeState], title: str, file_type: str) -> bytes:
    """The meridians (z against R, mm, equal scales) at every pressure, as png or svg bytes."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(7.0, 4.5), dpi=130)
    for s in states:
        label = f"{s.pressure / 1e3:.4g} kPa: apex {s.apex_deg:.1f} deg"
        ax.plot(s.radius * 1e3, s.z * 1e3, marker=".", label=label)
    ax.set_aspect("equal")
    ax.set_xlabel("R (mm)")
    ax.set_ylabel("z (mm)")
    ax.set_title(title, fontsize=10)
    ax.legend(fontsize=8)
    try:
        return figure_bytes(fig, file_type, bbox_inches="tight")
    finally:
        plt.close(fig)
