"""freeglut 3.x's geometric shapes (fg_geometry.c, fg_teapot.c) as pure-numpy generators.

freeglut 3 builds vertex/normal (and, for the teapot, texture coordinate) arrays and draws them
with ``glDrawArrays`` / ``glDrawElements`` (one call per strip, loop or face).  Each such call is
one :class:`~glemu.shapes.primitive.Primitive` here, with the index buffer expanded, in
freeglut's call order.  All values are computed in freeglut's precision (GLfloat, with double
``sin``/``cos``/``sqrt`` where the C code calls them), so the streams are bit-identical.

Every ``solid_X``/``wire_X`` takes the arguments of ``glutSolidX``/``glutWireX`` (``double``
arguments are converted to GLfloat exactly as freeglut converts them).  Where freeglut draws
nothing (e.g. ``slices == 0``) the result is an empty list.

Indices are GLushort in freeglut, so meshes of more than 65535 vertices wrap around there
("indices will wrap" warning); that wrap is reproduced.
"""
from __future__ import annotations

import math
from collections.abc import Sequence
from fractions import Fraction
from functools import cache, lru_cache

import numpy as np

from glemu.shapes import _glut_data as D
from glemu.shapes.primitive import (
    GL_LINE_LOOP,
    GL_LINE_STRIP,
    GL_LINES,
    GL_TRIANGLE_STRIP,
    GL_TRIANGLES,
    Primitive,
    make_primitive,
)

__all__ = [
    "solid_cone",
    "solid_cube",
    "solid_cylinder",
    "solid_dodecahedron",
    "solid_icosahedron",
    "solid_octahedron",
    "solid_rhombic_dodecahedron",
    "solid_sierpinski_sponge",
    "solid_sphere",
    "solid_teapot",
    "solid_tetrahedron",
    "solid_torus",
    "wire_cone",
    "wire_cube",
    "wire_cylinder",
    "wire_dodecahedron",
    "wire_icosahedron",
    "wire_octahedron",
    "wire_rhombic_dodecahedron",
    "wire_sierpinski_sponge",
    "wire_sphere",
    "wire_teapot",
    "wire_tetrahedron",
    "wire_torus",
]

_f32 = np.float32
_f64 = np.float64
_M_PI_F = _f32(math.pi)  # (GLfloat)M_PI


# --- helpers ------------------------------------------------------------------------------------


def _literal_f32(text) -> np.float32:
    """The GLfloat a C float literal denotes: the float32 nearest the decimal value (ties to
    even), with no detour through double (which could round twice)."""
    exact = Fraction(str(text))
    f = _f32(float(exact))
    best, best_err = f, abs(Fraction(float(f)) - exact)
    for g in (np.nextafter(f, _f32(-np.inf)), np.nextafter(f, _f32(np.inf))):
        err = abs(Fraction(float(g)) - exact)
        if err < best_err or (err == best_err and int(g.view(np.uint32)) % 2 == 0):
            best, best_err = g, err
    return best


def _table(rows) -> np.ndarray:
    return np.array([[_literal_f32(v) for v in row] for row in rows], dtype=_f32)


def _gl_float(x: float) -> np.float32:
    """``(GLfloat) x`` for a C double argument."""
    return _f32(float(x))


def _circle_table(n: int, half_circle: bool) -> tuple[np.ndarray, np.ndarray]:
    """fghCircleTable: sin/cos at |n|+1 points around a (half) circle; negative n reverses."""
    size = abs(n)
    angle = _f32(_f32(1 if half_circle else 2) * _M_PI_F) / _f32(n if n != 0 else 1)
    sint = np.zeros(size + 1, dtype=_f32)
    cost = np.zeros(size + 1, dtype=_f32)
    sint[0], cost[0] = 0.0, 1.0
    if size > 1:
        a = (angle * np.arange(1, size, dtype=_f32)).astype(_f64).tolist()  # float angle*i
        sint[1:size] = [math.sin(x) for x in a]
        cost[1:size] = [math.cos(x) for x in a]
    if half_circle:
        sint[size], cost[size] = 0.0, -1.0
    else:
        sint[size], cost[size] = sint[0], cost[0]
    return sint, cost


def _ushort(idx: np.ndarray) -> np.ndarray:
    """Indices as freeglut stores them: GLushort, wrapping modulo 65536."""
    return np.asarray(idx, dtype=np.int64) % 65536


def _draw_parts(mode: int, verts: np.ndarray, norms: np.ndarray, idx: np.ndarray,
                texcs: np.ndarray | None = None) -> list[Primitive]:
    """One glDrawElements(mode) per row of ``idx`` (2-D: parts x indices-per-part)."""
    idx = _ushort(idx)
    return [make_primitive(mode, verts[row], norms[row], None if texcs is None else texcs[row])
            for row in idx]


def _check_count(name: str, **counts: int) -> None:
    for k, v in counts.items():
        if int(v) < 0:
            raise ValueError(f"{name}: negative {k} ({v}) is not supported")


# --- polyhedra ----------------------------------------------------------------------------------

# vertex index decomposition of a quad / pentagon into triangles (fg_geometry.c)
_DECOMP = {4: (0, 1, 2, 0, 2, 3), 5: (0, 1, 2, 0, 2, 4, 4, 2, 3)}


@cache
def _polyhedron(name: str) -> tuple[np.ndarray, np.ndarray, int]:
    """fghGenerateGeometry: per-face copies of the face's vertices with the face normal.
    Returns (verts (F*E, 3), norms (F*E, 3), edges-per-face)."""
    v = _table(getattr(D, name + "_V"))
    n = _table(getattr(D, name + "_N"))
    vi = np.array(getattr(D, name + "_VI"), dtype=np.int64)
    edges = vi.shape[1]
    verts = v[vi.reshape(-1)]
    norms = np.repeat(n, edges, axis=0)
    verts.setflags(write=False)
    norms.setflags(write=False)
    return verts, norms, edges


def _solid_faces(verts: np.ndarray, norms: np.ndarray, edges: int) -> list[Primitive]:
    if edges == 3:  # glDrawArrays(GL_TRIANGLES, 0, numVertices)
        return [make_primitive(GL_TRIANGLES, verts, norms)]
    faces = len(verts) // edges
    idx = (np.arange(faces)[:, None] * edges + np.array(_DECOMP[edges])[None, :]).reshape(-1)
    return [make_primitive(GL_TRIANGLES, verts[idx], norms[idx])]


def _wire_faces(verts: np.ndarray, norms: np.ndarray, edges: int) -> list[Primitive]:
    # glDrawArrays(GL_LINE_LOOP, i * edges, edges) per face
    return [make_primitive(GL_LINE_LOOP, verts[k:k + edges], norms[k:k + edges])
            for k in range(0, len(verts), edges)]


def _cube_verts(size: float) -> tuple[np.ndarray, np.ndarray, int]:
    verts, norms, edges = _polyhedron("CUBE")
    s = _gl_float(size)
    if s != 1.0:
        verts = (s * verts).astype(_f32)  # dSize * cube_verts[i], in float
    return verts, norms, edges


def solid_cube(size: float = 1.0) -> list[Primitive]:
    """glutSolidCube(size)."""
    return _solid_faces(*_cube_verts(size))


def wire_cube(size: float = 1.0) -> list[Primitive]:
    """glutWireCube(size)."""
    return _wire_faces(*_cube_verts(size))


def solid_dodecahedron() -> list[Primitive]:
    """glutSolidDodecahedron()."""
    return _solid_faces(*_polyhedron("DODECAHEDRON"))


def wire_dodecahedron() -> list[Primitive]:
    """glutWireDodecahedron()."""
    return _wire_faces(*_polyhedron("DODECAHEDRON"))


def solid_icosahedron() -> list[Primitive]:
    """glutSolidIcosahedron()."""
    return _solid_faces(*_polyhedron("ICOSAHEDRON"))


def wire_icosahedron() -> list[Primitive]:
    """glutWireIcosahedron()."""
    return _wire_faces(*_polyhedron("ICOSAHEDRON"))


def solid_octahedron() -> list[Primitive]:
    """glutSolidOctahedron()."""
    return _solid_faces(*_polyhedron("OCTAHEDRON"))


def wire_octahedron() -> list[Primitive]:
    """glutWireOctahedron()."""
    return _wire_faces(*_polyhedron("OCTAHEDRON"))


def solid_tetrahedron() -> list[Primitive]:
    """glutSolidTetrahedron()."""
    return _solid_faces(*_polyhedron("TETRAHEDRON"))


def wire_tetrahedron() -> list[Primitive]:
    """glutWireTetrahedron()."""
    return _wire_faces(*_polyhedron("TETRAHEDRON"))


def solid_rhombic_dodecahedron() -> list[Primitive]:
    """glutSolidRhombicDodecahedron()."""
    return _solid_faces(*_polyhedron("RHOMBICDODECAHEDRON"))


def wire_rhombic_dodecahedron() -> list[Primitive]:
    """glutWireRhombicDodecahedron()."""
    return _wire_faces(*_polyhedron("RHOMBICDODECAHEDRON"))


def _sponge(levels: int, offset: Sequence[float], scale: float
            ) -> tuple[np.ndarray, np.ndarray] | None:
    """fghSierpinskiSpongeGenerate: 4**levels tetrahedra, depth first."""
    levels = int(levels)
    if levels < 0:
        return None
    tv, tn, _ = _polyhedron("TETRAHEDRON")  # per-face vertex copies and normals
    corners = _table(D.TETRAHEDRON_V)       # the 4 corners (tetrahedron_v)
    offs = np.asarray(offset, dtype=_f64).reshape(1, 3)  # double offsets
    s = _gl_float(scale)
    for _ in range(levels):
        s = _f32(_f64(s) / 2.0)                          # scale /= 2.0 (GLfloat)
        step = (s * corners).astype(_f64)                # float product, then double sum
        offs = (offs[:, None, :] + step[None, :, :]).reshape(-1, 3)
    # level 0: (GLfloat)offset + scale * tetrahedron_v, in float
    verts = (offs.astype(_f32)[:, None, :] + (s * tv).astype(_f32)[None, :, :]).reshape(-1, 3)
    norms = np.tile(tn, (len(offs), 1))
    return verts.astype(_f32), norms


def solid_sierpinski_sponge(levels: int, offset: Sequence[float] = (0.0, 0.0, 0.0),
                            scale: float = 1.0) -> list[Primitive]:
    """glutSolidSierpinskiSponge(levels, offset, scale)."""
    g = _sponge(levels, offset, scale)
    if g is None:
        return []
    return [make_primitive(GL_TRIANGLES, g[0], g[1])]


def wire_sierpinski_sponge(levels: int, offset: Sequence[float] = (0.0, 0.0, 0.0),
                           scale: float = 1.0) -> list[Primitive]:
    """glutWireSierpinskiSponge(levels, offset, scale)."""
    g = _sponge(levels, offset, scale)
    if g is None:
        return []
    return _wire_faces(g[0], g[1], 3)


# --- sphere -------------------------------------------------------------------------------------


def _sphere_geometry(radius: np.float32, slices: int, stacks: int):
    n_vert = slices * (stacks - 1) + 2
    sint1, cost1 = _circle_table(-slices, False)
    sint2, cost2 = _circle_table(stacks, True)
    x = cost1[None, :slices] * sint2[1:stacks, None]
    y = sint1[None, :slices] * sint2[1:stacks, None]
    z = np.broadcast_to(cost2[1:stacks, None], x.shape)
    ring_n = np.stack([x, y, z], axis=-1).reshape(-1, 3)
    norms = np.concatenate([[[0, 0, 1]], ring_n, [[0, 0, -1]]]).astype(_f32)
    verts = np.concatenate([[[0, 0, radius]], ring_n * radius, [[0, 0, -radius]]]).astype(_f32)
    return verts, norms, n_vert


def solid_sphere(radius: float, slices: int, stacks: int) -> list[Primitive]:
    """glutSolidSphere(radius, slices, stacks): one triangle strip per stack."""
    _check_count("solid_sphere", slices=slices, stacks=stacks)
    if slices == 0 or stacks < 2:
        return []
    verts, norms, n_vert = _sphere_geometry(_gl_float(radius), slices, stacks)
    j = np.arange(slices + 1) % slices  # the strip closes on the first slice again
    top = np.stack([j + 1, np.zeros_like(j)], axis=-1).reshape(1, -1)
    off = 1 + np.arange(stacks - 2)[:, None] * slices
    mid = np.stack([off + j[None, :] + slices, off + j[None, :]], axis=-1)
    mid = mid.reshape(stacks - 2, 2 * (slices + 1))
    off = 1 + (stacks - 2) * slices
    bot = np.stack([np.full_like(j, n_vert - 1), off + j], axis=-1).reshape(1, -1)
    return _draw_parts(GL_TRIANGLE_STRIP, verts, norms, np.concatenate([top, mid, bot]))


def wire_sphere(radius: float, slices: int, stacks: int) -> list[Primitive]:
    """glutWireSphere(radius, slices, stacks): a line strip per slice, then a loop per stack."""
    _check_count("wire_sphere", slices=slices, stacks=stacks)
    if slices == 0 or stacks < 2:
        return []
    verts, norms, n_vert = _sphere_geometry(_gl_float(radius), slices, stacks)
    i = np.arange(slices)[:, None]
    inner = 1 + i + np.arange(stacks - 1)[None, :] * slices
    slice_idx = np.concatenate([np.zeros((slices, 1), np.int64), inner,
                                np.full((slices, 1), n_vert - 1)], axis=1)
    stack_idx = 1 + np.arange(stacks - 1)[:, None] * slices + np.arange(slices)[None, :]
    return (_draw_parts(GL_LINE_STRIP, verts, norms, slice_idx)
            + _draw_parts(GL_LINE_LOOP, verts, norms, stack_idx))


# --- cone -----------------------------------------------------------------------------------------


def _cone_geometry(base: np.float32, height: np.float32, slices: int, stacks: int):
    z_step = height / _f32(stacks if stacks > 0 else 1)
    r_step = base / _f32(stacks if stacks > 0 else 1)
    hyp = math.sqrt(float(height * height + base * base))   # float sum, double sqrt
    cosn = _f32(float(height) / hyp)
    sinn = _f32(float(base) / hyp)
    n_vert = slices * (stacks + 2) + 1
    sint, cost = _circle_table(-slices, False)
    sint, cost = sint[:slices], cost[:slices]
    # z and r are accumulated in float, stack by stack
    zs = np.zeros(stacks + 1, dtype=_f32)
    rs = np.zeros(stacks + 1, dtype=_f32)
    z, r = _f32(0.0), base
    for k in range(stacks + 1):
        zs[k], rs[k] = z, r
        z = _f32(z + z_step)
        r = _f32(r - r_step)
    ring = lambda rr, zz: np.stack(
        [cost * rr, sint * rr, np.full(slices, zz, _f32)], axis=-1)
    verts = [np.zeros((1, 3), _f32), ring(base, _f32(0.0))]
    norms = [np.array([[0, 0, -1]], _f32), np.tile(np.array([0, 0, -1], _f32), (slices, 1))]
    side_n = np.stack([cost * cosn, sint * cosn, np.full(slices, sinn, _f32)], axis=-1)
    for k in range(stacks + 1):
        verts.append(ring(rs[k], zs[k]))
        norms.append(side_n)
    return np.concatenate(verts).astype(_f32), np.concatenate(norms).astype(_f32), n_vert


def solid_cone(base: float, height: float, slices: int, stacks: int) -> list[Primitive]:
    """glutSolidCone(base, height, slices, stacks): base cap strip, then one strip per stack."""
    _check_count("solid_cone", slices=slices, stacks=stacks)
    if slices == 0 or stacks < 1:
        return []
    verts, norms, _ = _cone_geometry(_gl_float(base), _gl_float(height), slices, stacks)
    j = np.arange(slices + 1) % slices
    cap = np.stack([np.zeros_like(j), j + 1], axis=-1).reshape(1, -1)
    off = 1 + (np.arange(stacks)[:, None] + 1) * slices
    side = np.stack([off + j[None, :], off + j[None, :] + slices], axis=-1)
    side = side.reshape(stacks, 2 * (slices + 1))
    return _draw_parts(GL_TRIANGLE_STRIP, verts, norms, np.concatenate([cap, side]))


def wire_cone(base: float, height: float, slices: int, stacks: int) -> list[Primitive]:
    """glutWireCone(base, height, slices, stacks): one GL_LINES call for the slices, then a
    loop per stack."""
    _check_count("wire_cone", slices=slices, stacks=stacks)
    if slices == 0 or stacks < 1:
        return []
    verts, norms, _ = _cone_geometry(_gl_float(base), _gl_float(height), slices, stacks)
    i = np.arange(slices)
    slice_idx = np.stack([1 + i + slices, 1 + i + (stacks + 1) * slices], axis=-1).reshape(1, -1)
    stack_idx = 1 + (np.arange(stacks)[:, None] + 1) * slices + i[None, :]
    return (_draw_parts(GL_LINES, verts, norms, slice_idx)
            + _draw_parts(GL_LINE_LOOP, verts, norms, stack_idx))


# --- cylinder -------------------------------------------------------------------------------------


def _cylinder_geometry(radius: np.float32, height: np.float32, slices: int, stacks: int):
    z_step = height / _f32(stacks if stacks > 0 else 1)
    n_vert = slices * (stacks + 3) + 2
    sint, cost = _circle_table(-slices, False)
    sint, cost = sint[:slices], cost[:slices]
    xs, ys = cost * radius, sint * radius
    zcol = lambda zz: np.full(slices, zz, _f32)
    const_n = lambda nz: np.tile(np.array([0, 0, nz], _f32), (slices, 1))
    side_n = np.stack([cost, sint, np.zeros(slices, _f32)], axis=-1)
    verts = [np.zeros((1, 3), _f32), np.stack([xs, ys, zcol(0.0)], axis=-1)]
    norms = [np.array([[0, 0, -1]], _f32), const_n(-1)]
    z = _f32(0.0)
    for _ in range(stacks + 1):
        verts.append(np.stack([xs, ys, zcol(z)], axis=-1))
        norms.append(side_n)
        z = _f32(z + z_step)
    z = _f32(z - z_step)
    verts.append(np.stack([xs, ys, zcol(z)], axis=-1))
    norms.append(const_n(1))
    verts.append(np.array([[0, 0, height]], _f32))
    norms.append(np.array([[0, 0, 1]], _f32))
    return np.concatenate(verts).astype(_f32), np.concatenate(norms).astype(_f32), n_vert


def solid_cylinder(radius: float, height: float, slices: int, stacks: int) -> list[Primitive]:
    """glutSolidCylinder(radius, height, slices, stacks): bottom cap, stacks, top cap, each a
    triangle strip."""
    _check_count("solid_cylinder", slices=slices, stacks=stacks)
    if slices == 0 or stacks < 1:
        return []
    verts, norms, n_vert = _cylinder_geometry(_gl_float(radius), _gl_float(height),
                                              slices, stacks)
    j = np.arange(slices + 1) % slices
    cap = np.stack([np.zeros_like(j), j + 1], axis=-1).reshape(1, -1)
    off = 1 + (np.arange(stacks)[:, None] + 1) * slices
    side = np.stack([off + j[None, :], off + j[None, :] + slices], axis=-1)
    side = side.reshape(stacks, 2 * (slices + 1))
    off = 1 + (stacks + 2) * slices
    top = np.stack([off + j, np.full_like(j, n_vert - 1)], axis=-1).reshape(1, -1)
    return _draw_parts(GL_TRIANGLE_STRIP, verts, norms, np.concatenate([cap, side, top]))


def wire_cylinder(radius: float, height: float, slices: int, stacks: int) -> list[Primitive]:
    """glutWireCylinder(radius, height, slices, stacks)."""
    _check_count("wire_cylinder", slices=slices, stacks=stacks)
    if slices == 0 or stacks < 1:
        return []
    verts, norms, _ = _cylinder_geometry(_gl_float(radius), _gl_float(height), slices, stacks)
    i = np.arange(slices)
    slice_idx = np.stack([1 + i + slices, 1 + i + (stacks + 1) * slices], axis=-1).reshape(1, -1)
    stack_idx = 1 + (np.arange(stacks + 1)[:, None] + 1) * slices + i[None, :]
    return (_draw_parts(GL_LINES, verts, norms, slice_idx)
            + _draw_parts(GL_LINE_LOOP, verts, norms, stack_idx))


# --- torus ----------------------------------------------------------------------------------------


def _torus_geometry(inner: np.float32, outer: np.float32, sides: int, rings: int):
    spsi, cpsi = _circle_table(rings, False)
    sphi, cphi = _circle_table(-sides, False)
    spsi, cpsi = spsi[:rings, None], cpsi[:rings, None]
    sphi, cphi = sphi[None, :sides], cphi[None, :sides]
    rad = outer + cphi * inner                       # ( oradius + cphi[i] * iradius ), float
    verts = np.stack(np.broadcast_arrays(cpsi * rad, spsi * rad, sphi * inner), axis=-1)
    norms = np.stack(np.broadcast_arrays(cpsi * cphi, spsi * cphi, sphi), axis=-1)
    return verts.reshape(-1, 3).astype(_f32), norms.reshape(-1, 3).astype(_f32)


def solid_torus(inner_radius: float, outer_radius: float, sides: int, rings: int
                ) -> list[Primitive]:
    """glutSolidTorus(innerRadius, outerRadius, nSides, nRings): one strip per side."""
    if sides < 2 or rings < 2:
        return []
    verts, norms = _torus_geometry(_gl_float(inner_radius), _gl_float(outer_radius),
                                   sides, rings)
    i = np.arange(sides)[:, None]
    ioff = np.where(i == sides - 1, -i, 1)
    off = np.concatenate([np.arange(rings), [0]])[None, :] * sides + i  # ring 0 closes it
    idx = np.stack([off, off + ioff], axis=-1).reshape(sides, -1)
    return _draw_parts(GL_TRIANGLE_STRIP, verts, norms, idx)


def wire_torus(inner_radius: float, outer_radius: float, sides: int, rings: int
               ) -> list[Primitive]:
    """glutWireTorus(innerRadius, outerRadius, nSides, nRings): a loop per ring, then a loop
    per side."""
    if sides < 2 or rings < 2:
        return []
    verts, norms = _torus_geometry(_gl_float(inner_radius), _gl_float(outer_radius),
                                   sides, rings)
    grid = np.arange(rings)[:, None] * sides + np.arange(sides)[None, :]
    return (_draw_parts(GL_LINE_LOOP, verts, norms, grid)
            + _draw_parts(GL_LINE_LOOP, verts, norms, grid.T))


# --- teapot ---------------------------------------------------------------------------------------

_SOLID_SUBDIV = 8   # GLUT_SOLID_N_SUBDIV
_WIRE_SUBDIV = 10   # GLUT_WIRE_N_SUBDIV


@cache
def _bernstein(n: int) -> tuple[np.ndarray, np.ndarray]:
    """pregenBernstein: cubic Bernstein basis and its derivative at n points, in float."""
    x = np.arange(n, dtype=_f32) / (_f32(n) - _f32(1.0))  # s / (nSubDivs - 1.f)
    inv = _f32(1.0) - x
    three, six = _f32(3), _f32(6)
    t_inv, t_x = inv * inv, x * x
    b0 = np.stack([inv * t_inv, three * x * t_inv, three * t_x * inv, x * t_x], axis=-1)
    b1 = np.stack([_f32(-3) * t_inv,
                   three * t_inv - six * x * inv,
                   six * x * inv - three * t_x,
                   three * t_x], axis=-1)
    return b0.astype(_f32), b1.astype(_f32)


def _teapot_cp(scale: np.float32) -> np.ndarray:
    """Control points of the 10 input patches, (10, 4, 4, 3), with freeglut's built-in
    270-degree x rotation, scale/2 and z offset folded in (all in float)."""
    cp = _table(D.TEAPOT_CP)[np.array(D.TEAPOT_PATCHES)]  # (10, 16, 3)
    z_off = _literal_f32(D.TEAPOT_Z_OFFSET)
    two = _f32(2.0)
    out = np.stack([cp[..., 0] * scale / two,
                    (cp[..., 2] - z_off) * scale / two,
                    -cp[..., 1] * scale / two], axis=-1)
    return out.reshape(-1, 4, 4, 3).astype(_f32)


def _eval_patches(cp: np.ndarray, n: int) -> tuple[np.ndarray, np.ndarray]:
    """evalBezierWithNorm for all patches at once: (P, n, n, 3) vertices and unit normals,
    indexed [patch, u, v], accumulated in freeglut's order."""
    b0, b1 = _bernstein(n)
    P = cp.shape[0]
    verts = np.zeros((P, n, n, 3), _f32)
    tan1 = np.zeros((P, n, n, 3), _f32)
    tan2 = np.zeros((P, n, n, 3), _f32)
    for i in range(4):
        v0 = np.zeros((P, n, 3), _f32)  # over v
        v1 = np.zeros((P, n, 3), _f32)
        for j in range(4):
            v0 += b0[None, :, j, None] * cp[:, None, i, j, :]
            v1 += b1[None, :, j, None] * cp[:, None, i, j, :]
        bu0 = b0[None, :, i, None, None]  # over u
        bu1 = b1[None, :, i, None, None]
        verts += bu0 * v0[:, None, :, :]
        tan1 += bu0 * v1[:, None, :, :]
        tan2 += bu1 * v0[:, None, :, :]
    t1x, t1y, t1z = tan1[..., 0], tan1[..., 1], tan1[..., 2]
    t2x, t2y, t2z = tan2[..., 0], tan2[..., 1], tan2[..., 2]
    nx = t1y * t2z - t1z * t2y
    ny = t1z * t2x - t1x * t2z
    nz = t1x * t2y - t1y * t2x
    length = np.sqrt((nx * nx + ny * ny + nz * nz).astype(_f64)).astype(_f32)
    with np.errstate(divide="ignore", invalid="ignore"):
        norms = np.stack([nx / length, ny / length, nz / length], axis=-1).astype(_f32)
    return verts, norms


def _rot_or_reflect(a: np.ndarray, rotate: bool) -> np.ndarray:
    """(n, n, 3) patch -> its copies: 4 rotations about y (0, 90, 180, 270 degrees) or itself
    and its reflection across the x-y plane (rows reversed to keep the winding)."""
    x, y, z = a[..., 0], a[..., 1], a[..., 2]
    if rotate:
        return np.stack([a,
                         np.stack([z, y, -x], axis=-1),
                         np.stack([-x, y, -z], axis=-1),
                         np.stack([-z, y, x], axis=-1)])
    flipped = np.stack([x, y, -z], axis=-1)[::-1]
    return np.stack([a, flipped])


@lru_cache(maxsize=8)
def _teapot_patches(scale: np.float32, n: int) -> tuple[np.ndarray, np.ndarray]:
    """All 32 evaluated patches at one scale: vertices and normals, (32 * n * n, 3) each."""
    verts, norms = _eval_patches(_teapot_cp(scale), n)
    # normal fix: the first row of the lid's top (patch 3) and the bottom's centre (patch 5)
    norms[3, 0] = (0.0, 1.0, 0.0)
    norms[5, 0] = (0.0, -1.0, 0.0)
    vs = [_rot_or_reflect(verts[p], p < 6) for p in range(verts.shape[0])]
    ns = [_rot_or_reflect(norms[p], p < 6) for p in range(norms.shape[0])]
    v = np.concatenate(vs).reshape(-1, 3).astype(_f32)
    nn = np.concatenate(ns).reshape(-1, 3).astype(_f32)
    v.setflags(write=False)
    nn.setflags(write=False)
    return v, nn


def _teapot_geometry(size: float, normal_size, n: int) -> tuple[np.ndarray, np.ndarray, int]:
    verts, norms = _teapot_patches(_gl_float(size), n)
    if normal_size is not None and _gl_float(normal_size) != _gl_float(size):
        norms = _teapot_patches(_gl_float(normal_size), n)[1]
    return verts, norms, verts.shape[0] // (n * n)


def solid_teapot(size: float = 1.0, *, normal_size: float | None = None) -> list[Primitive]:
    """glutSolidTeapot(size): one GL_TRIANGLES draw of 32 evaluated 8x8 patches, with normals
    and texture coordinates (u along the patch rows, v along its columns).

    freeglut computes the teapot's normals only the first time it draws it (per process, and
    separately for solid and wire) and reuses them for every later size; they are normalised,
    but their last bits depend on that first size.  ``normal_size`` is that first size (None:
    the same as ``size``, i.e. this is the first teapot drawn).
    """
    n = _SOLID_SUBDIV
    verts, norms, patches = _teapot_geometry(size, normal_size, n)
    u = np.arange(n, dtype=_f32) / (_f32(n) - _f32(1.0))
    tex = np.stack(np.broadcast_arrays(u[:, None], u[None, :]), axis=-1).reshape(-1, 2)
    texcs = np.tile(tex, (patches, 1))
    r, c = np.meshgrid(np.arange(n - 1), np.arange(n - 1), indexing="ij")
    row1 = (r * n + c).reshape(-1)
    row2 = row1 + n
    quad = np.stack([row1, row2, row2 + 1, row1, row2 + 1, row1 + 1], axis=-1).reshape(-1)
    idx = (np.arange(patches)[:, None] * n * n + quad[None, :]).reshape(-1)
    return [make_primitive(GL_TRIANGLES, verts[idx], norms[idx], texcs[idx])]


def wire_teapot(size: float = 1.0, *, normal_size: float | None = None) -> list[Primitive]:
    """glutWireTeapot(size): line strips over 32 evaluated 10x10 patches, first along u (for
    each v) in every patch, then along v (for each u) in every patch.

    freeglut computes the teapot's normals only the first time it draws it (per process, and
    separately for solid and wire) and reuses them for every later size; they are normalised,
    but their last bits depend on that first size.  ``normal_size`` is that first size (None:
    the same as ``size``, i.e. this is the first teapot drawn).
    """
    n = _WIRE_SUBDIV
    verts, norms, patches = _teapot_geometry(size, normal_size, n)
    grid = np.arange(n * n).reshape(n, n)  # [u, v] -> index within a patch
    base = np.arange(patches)[:, None, None] * n * n
    along_u = (base + grid.T[None]).reshape(-1, n)  # for c: for r: r*n + c
    along_v = (base + grid[None]).reshape(-1, n)    # for r: for c: r*n + c
    return _draw_parts(GL_LINE_STRIP, verts, norms, np.concatenate([along_u, along_v]))
