"""Geometry the workloads draw: plain numpy, built once, handed to every implementation alike."""
from __future__ import annotations

import math

import numpy as np


def sphere_triangles(vertices: int, radius: float = 1.0, texcoords: bool = False):
    """A UV sphere as non-indexed GL_TRIANGLES with about ``vertices`` vertices (a multiple of
    6 per slice and stack; 60,000 gives exactly 100 x 100 cells).

    Returns (positions (N, 3), normals (N, 3), texcoords (N, 2) or None), float32.
    """
    cells = max(1, vertices // 6)
    n = max(2, round(math.sqrt(cells)))
    slices, stacks = n, max(1, cells // n)
    u = np.linspace(0.0, 2.0 * math.pi, slices + 1)
    v = np.linspace(0.0, math.pi, stacks + 1)
    uu, vv = np.meshgrid(u, v, indexing="xy")  # (stacks + 1, slices + 1)
    nrm = np.stack([np.sin(vv) * np.cos(uu), np.cos(vv), np.sin(vv) * np.sin(uu)], axis=-1)
    tex = np.stack([uu / (2.0 * math.pi), vv / math.pi], axis=-1)
    a = nrm[:-1, :-1]
    b = nrm[1:, :-1]
    c = nrm[1:, 1:]
    d = nrm[:-1, 1:]
    # two counter-clockwise (seen from outside) triangles per cell: a b c, a c d
    tris = np.stack([a, c, b, a, d, c], axis=2).reshape(-1, 3)
    ta, tb, tc, td = tex[:-1, :-1], tex[1:, :-1], tex[1:, 1:], tex[:-1, 1:]
    ttex = np.stack([ta, tc, tb, ta, td, tc], axis=2).reshape(-1, 2)
    normals = tris.astype(np.float32)
    positions = (tris * radius).astype(np.float32)
    return positions, normals, (ttex.astype(np.float32) if texcoords else None)


def interleaved_rows(positions: np.ndarray, normals: np.ndarray,
                     texcoords: np.ndarray | None = None) -> list[tuple]:
    """Python tuples (nx, ny, nz, [s, t,] x, y, z) per vertex, for immediate-mode loops."""
    parts = [normals] + ([texcoords] if texcoords is not None else []) + [positions]
    return [tuple(r) for r in np.hstack(parts).astype(np.float64).tolist()]


def fullscreen_quad_rows() -> list[tuple]:
    """One screen-filling quad (glOrtho(-1, 1, -1, 1, -1, 1)) with normals tilted towards the
    corners, as (nx, ny, nz, x, y, z): lighting varies over the whole quad."""
    rows = []
    for x, y in ((-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)):
        n = np.array([0.6 * x, 0.6 * y, 1.0])
        n /= np.linalg.norm(n)
        rows.append((*n.tolist(), x, y, 0.0))
    return rows
