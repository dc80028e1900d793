"""The workloads.  Each is written once against a GL module (``OpenGL.GL`` for Mesa, ``glemu.GL``
for glemu), so both run the very same calls; some also have a plain-moderngl counterpart that
draws prebuilt buffers with a hand-written shader (``benchmarks/plain.py``).

A workload's ``scene(gl, glu, p)`` makes its one-time setup calls in the current context and
returns ``frame()``, which draws one frame (the harness ends each frame with glFinish).
``p`` holds the sizes (``Params``: full sizes, or the small ones the tests use).
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Callable

import numpy as np

from benchmarks import meshes

GL_PHONG_WIN = 0x80EA


@dataclass
class Params:
    """Sizes of one run.  ``scale`` multiplies every vertex / draw count."""

    scale: float = 1.0
    size: int | None = None  # frame edge in pixels; None: each workload's own
    soak_frames: int = 10_000
    soak_check_at: int = 100

    def n(self, full: int, minimum: int = 1) -> int:
        return max(minimum, round(full * self.scale))


@dataclass
class Workload:
    name: str
    title: str
    scene: Callable  # (gl, glu, Params) -> frame()
    size: int = 256
    plain: Callable | None = None  # (plain.PlainContext, Params) -> frame()
    mesa: bool = True  # False where Mesa cannot run it (GL_PHONG_WIN is a glemu extension)
    note: str = ""
    #: draws per frame, for the per-draw figure (Python time of issuing / draws)
    draws: Callable[[Params], int] | None = None
    #: the unit of ``rate`` in the table (vertices per frame), when meaningful
    vertices: Callable[[Params], int] | None = None
    tags: set = field(default_factory=set)
    #: another workload whose glemu scene runs in the same rounds, as implementation "ref"
    #: (Phong against Gouraud: a ratio of two glemu scenes, taken interleaved)
    reference: str | None = None

    def frame_size(self, p: Params) -> int:
        return p.size or self.size


# -- shared setup ----------------------------------------------------------------------------
def perspective(gl, w: int, h: int, distance: float = 4.0) -> None:
    gl.glViewport(0, 0, w, h)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glFrustum(-0.5, 0.5, -0.5, 0.5, 1.0, 20.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glTranslatef(0.0, 0.0, -distance)


def one_light(gl, position=(1.0, 1.0, 1.0, 0.0)) -> None:
    """GL_LIGHT0 (white, its default colours) at ``position``, a grey shiny material."""
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, position)
    gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_DIFFUSE, (0.7, 0.6, 0.5, 1.0))
    gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_SPECULAR, (0.5, 0.5, 0.5, 1.0))
    gl.glMaterialf(gl.GL_FRONT_AND_BACK, gl.GL_SHININESS, 32.0)


def clear(gl) -> None:
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)


def immediate_triangles(gl, rows) -> None:
    """glBegin(GL_TRIANGLES), glNormal3f + glVertex3f per vertex, glEnd."""
    n3, v3 = gl.glNormal3f, gl.glVertex3f
    gl.glBegin(gl.GL_TRIANGLES)
    for nx, ny, nz, x, y, z in rows:
        n3(nx, ny, nz)
        v3(x, y, z)
    gl.glEnd()


_MESH_CACHE: dict = {}


def mesh(n: int, texcoords: bool = False):
    key = (n, texcoords)
    if key not in _MESH_CACHE:
        pos, nrm, tex = meshes.sphere_triangles(n, 1.0, texcoords)
        _MESH_CACHE[key] = (pos, nrm, tex, meshes.interleaved_rows(pos, nrm, tex))
    return _MESH_CACHE[key]


# -- 1. immediate mode -------------------------------------------------------------------------
def immediate_scene(gl, glu, p: Params):
    s = p.size or 256
    perspective(gl, s, s)
    one_light(gl)
    rows = mesh(p.n(60_000, 6))[3]

    def frame():
        clear(gl)
        immediate_triangles(gl, rows)
    return frame


def immediate_plain(pc, p: Params):
    pos, nrm, _tex, _rows = mesh(p.n(60_000, 6))
    vao, n = pc.mesh_vao(pos, nrm)

    def frame():
        pc.clear()
        vao.render(vertices=n)
    return frame


# -- 2. display list replay -------------------------------------------------------------------
def _calls(p: Params) -> int:
    return p.n(20, 2)


def display_list_scene(gl, glu, p: Params):
    s = p.size or 256
    perspective(gl, s, s)
    one_light(gl)
    rows = mesh(p.n(60_000, 6))[3]
    lst = gl.glGenLists(1)
    gl.glNewList(lst, gl.GL_COMPILE)
    immediate_triangles(gl, rows)
    gl.glEndList()
    calls = _calls(p)

    def frame():
        clear(gl)
        for _ in range(calls):
            gl.glCallList(lst)
    return frame


def _render_times(pc, vao, n: int, times: int):
    def frame():
        pc.clear()
        for _ in range(times):
            vao.render(vertices=n)
    return frame


def repeated_plain(pc, p: Params):
    pos, nrm, _tex, _rows = mesh(p.n(60_000, 6))
    vao, n = pc.mesh_vao(pos, nrm)
    return _render_times(pc, vao, n, _calls(p))


# -- 3. client vertex arrays ------------------------------------------------------------------
def vertex_arrays_scene(gl, glu, p: Params):
    s = p.size or 256
    perspective(gl, s, s)
    one_light(gl)
    pos, nrm, _tex, _rows = mesh(p.n(60_000, 6))
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glEnableClientState(gl.GL_NORMAL_ARRAY)
    gl.glVertexPointer(3, gl.GL_FLOAT, 0, pos)
    gl.glNormalPointer(gl.GL_FLOAT, 0, nrm)
    calls, n = _calls(p), len(pos)

    def frame():
        clear(gl)
        for _ in range(calls):
            gl.glDrawArrays(gl.GL_TRIANGLES, 0, n)
    return frame


# -- 4. state churn: the teapot-material-chart pattern with spheres -------------------------------
def _chart(count: int):
    """(x, y, ambient, diffuse, specular, shininess) for each sphere of a 6-column chart."""
    out = []
    cols = 6
    rows = (count + cols - 1) // cols
    for i in range(count):
        c, r = i % cols, i // cols
        x = (c - (cols - 1) / 2) * 0.36
        y = ((rows - 1) / 2 - r) * 0.36
        h = i / max(1, count - 1)
        amb = (0.05 + 0.1 * h, 0.05, 0.1 - 0.05 * h, 1.0)
        dif = (0.3 + 0.6 * h, 0.6 - 0.4 * h, 0.2 + 0.3 * math.sin(3 * h), 1.0)
        spe = (0.2 + 0.7 * (1 - h), 0.5, 0.5, 1.0)
        out.append((x, y, amb, dif, spe, 4.0 + 120.0 * h))
    return out


def _sphere_drawer(gl, glu, radius: float, slices: int, stacks: int):
    """gluSphere on both sides when glemu.GLU has it (libGLU's C code issues the vertices on
    Mesa), else on both sides glemu.shapes.quadrics' identical geometry issued through
    immediate mode from Python - so that both run the same kind of code."""
    if sphere_source() == "gluSphere":
        q = glu.gluNewQuadric()
        return lambda: glu.gluSphere(q, radius, slices, stacks)
    from glemu.shapes import quadrics

    prims = [(pr.mode, meshes.interleaved_rows(pr.positions, pr.normals))
             for pr in quadrics.sphere(radius, slices, stacks)]
    n3, v3 = gl.glNormal3f, gl.glVertex3f

    def draw():
        for mode, rows in prims:
            gl.glBegin(mode)
            for nx, ny, nz, x, y, z in rows:
                n3(nx, ny, nz)
                v3(x, y, z)
            gl.glEnd()
    return draw


def sphere_source() -> str:
    import glemu.GLU

    if hasattr(glemu.GLU, "gluSphere") and hasattr(glemu.GLU, "gluNewQuadric"):
        return "gluSphere"
    return "glemu.shapes.quadrics.sphere issued through immediate mode"


def _churn_count(p: Params) -> int:
    return p.n(24, 2)


def _churn_slices(p: Params) -> int:
    return max(4, round(32 * min(1.0, p.scale * 8)))


def state_churn_scene(gl, glu, p: Params):
    s = p.size or 256
    perspective(gl, s, s, distance=3.0)
    one_light(gl, (-1.0, 1.0, 2.0, 0.0))
    k = _churn_slices(p)
    sphere = _sphere_drawer(gl, glu, 0.15, k, k)
    chart = _chart(_churn_count(p))
    F = gl.GL_FRONT

    def frame():
        clear(gl)
        for x, y, amb, dif, spe, shin in chart:
            gl.glPushMatrix()
            gl.glTranslatef(x, y, 0.0)
            gl.glMaterialfv(F, gl.GL_AMBIENT, amb)
            gl.glMaterialfv(F, gl.GL_DIFFUSE, dif)
            gl.glMaterialfv(F, gl.GL_SPECULAR, spe)
            gl.glMaterialf(F, gl.GL_SHININESS, shin)
            sphere()
            gl.glPopMatrix()
    return frame


def state_churn_plain(pc, p: Params):
    k = _churn_slices(p)
    pos, nrm, _t = meshes.sphere_triangles(6 * k * k, 0.15)
    vao, n = pc.mesh_vao(pos, nrm, distance=3.0, light=(-1.0, 1.0, 2.0, 0.0))
    chart = _chart(_churn_count(p))

    def frame():
        pc.clear()
        for x, y, amb, dif, spe, shin in chart:
            pc.set_model(translate=(x, y, 0.0))
            pc.set_material(amb, dif, spe, shin)
            vao.render(vertices=n)
    return frame


# -- 5. fill rate: full-screen lit quads, Gouraud and Phong ----------------------------------------
def _fill_quads(p: Params) -> int:
    return p.n(8, 2)


def _fill_scene(phong: bool):
    def scene(gl, glu, p: Params):
        s = p.size or 512
        gl.glViewport(0, 0, s, s)
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glLoadIdentity()
        gl.glOrtho(-1, 1, -1, 1, -1, 1)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glLoadIdentity()
        one_light(gl, (0.3, 0.2, 0.8, 1.0))
        gl.glDisable(gl.GL_DEPTH_TEST)
        if phong:
            gl.glShadeModel(GL_PHONG_WIN)
        rows = meshes.fullscreen_quad_rows()
        quads = _fill_quads(p)
        n3, v3 = gl.glNormal3f, gl.glVertex3f

        def frame():
            clear(gl)
            for _ in range(quads):
                gl.glBegin(gl.GL_QUADS)
                for nx, ny, nz, x, y, z in rows:
                    n3(nx, ny, nz)
                    v3(x, y, z)
                gl.glEnd()
        return frame
    return scene


def fill_plain(pc, p: Params):
    rows = np.array(meshes.fullscreen_quad_rows(), dtype=np.float32)
    tri = rows[[0, 1, 2, 0, 2, 3]]
    vao, n = pc.mesh_vao(tri[:, 3:], tri[:, :3], ortho=True, light=(0.3, 0.2, 0.8, 1.0))
    return _render_times(pc, vao, n, _fill_quads(p))


# -- 6. eight positional spot lights ---------------------------------------------------------------
def _lights8_scene(phong: bool):
    def scene(gl, glu, p: Params):
        s = p.size or 256
        perspective(gl, s, s)
        one_light(gl)
        for i in range(8):
            a = 2 * math.pi * i / 8
            L = gl.GL_LIGHT0 + i
            gl.glEnable(L)
            c = (0.5 + 0.5 * math.cos(a), 0.5 + 0.5 * math.sin(a), 0.6, 1.0)
            gl.glLightfv(L, gl.GL_DIFFUSE, c)
            gl.glLightfv(L, gl.GL_SPECULAR, (0.6, 0.6, 0.6, 1.0))
            pos = (2.0 * math.cos(a), 2.0 * math.sin(a), 2.0, 1.0)
            gl.glLightfv(L, gl.GL_POSITION, pos)
            gl.glLightfv(L, gl.GL_SPOT_DIRECTION, (-pos[0], -pos[1], -pos[2]))
            gl.glLightf(L, gl.GL_SPOT_CUTOFF, 35.0)
            gl.glLightf(L, gl.GL_SPOT_EXPONENT, 8.0)
            gl.glLightf(L, gl.GL_LINEAR_ATTENUATION, 0.1)
        if phong:
            gl.glShadeModel(GL_PHONG_WIN)
        rows = mesh(p.n(60_000, 6))[3]
        lst = gl.glGenLists(1)
        gl.glNewList(lst, gl.GL_COMPILE)
        immediate_triangles(gl, rows)
        gl.glEndList()

        def frame():
            clear(gl)
            gl.glCallList(lst)
        return frame
    return scene


# -- 7. lit, textured, fogged scene in a display list --------------------------------------------
def textured_fog_scene(gl, glu, p: Params):
    s = p.size or 256
    perspective(gl, s, s, distance=3.0)
    one_light(gl)
    gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_DIFFUSE, (1.0, 1.0, 1.0, 1.0))
    size = 64
    yy, xx = np.mgrid[0:size, 0:size]
    checker = (((xx // 8) + (yy // 8)) % 2).astype(np.uint8)
    img = np.stack([checker * 200 + 55, 128 + checker * 0, 255 - checker * 200], -1).astype(
        np.uint8)
    tex = gl.glGenTextures(1)
    gl.glBindTexture(gl.GL_TEXTURE_2D, tex)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_LINEAR)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, gl.GL_LINEAR)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGB, size, size, 0, gl.GL_RGB,
                    gl.GL_UNSIGNED_BYTE, img.tobytes())
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_MODULATE)
    gl.glEnable(gl.GL_TEXTURE_2D)
    gl.glEnable(gl.GL_FOG)
    gl.glFogi(gl.GL_FOG_MODE, gl.GL_LINEAR)
    gl.glFogf(gl.GL_FOG_START, 2.0)
    gl.glFogf(gl.GL_FOG_END, 6.0)
    gl.glFogfv(gl.GL_FOG_COLOR, (0.5, 0.5, 0.6, 1.0))
    _pos, _nrm, _tex, rows = mesh(p.n(20_000, 6), texcoords=True)
    n3, t2, v3 = gl.glNormal3f, gl.glTexCoord2f, gl.glVertex3f
    lst = gl.glGenLists(1)
    gl.glNewList(lst, gl.GL_COMPILE)
    gl.glBegin(gl.GL_TRIANGLES)
    for nx, ny, nz, s_, t_, x, y, z in rows:
        n3(nx, ny, nz)
        t2(s_, t_)
        v3(x, y, z)
    gl.glEnd()
    gl.glEndList()
    depths = [(-0.9, 0.0, 0.0), (0.9, 0.0, -1.5), (0.0, 0.9, -3.0), (0.0, -0.9, -1.0)]

    def frame():
        clear(gl)
        for d in depths:
            gl.glPushMatrix()
            gl.glTranslatef(*d)
            gl.glScalef(0.5, 0.5, 0.5)
            gl.glCallList(lst)
            gl.glPopMatrix()
    return frame


# -- 8. soak: a small immediate-mode scene, many frames ----------------------------------------------
def soak_scene(gl, glu, p: Params):
    s = p.size or 128
    perspective(gl, s, s)
    one_light(gl)
    rows = mesh(p.n(600, 6) if p.scale < 1 else 600)[3]
    state = {"frame": 0}

    def frame():
        clear(gl)
        gl.glPushMatrix()
        gl.glRotatef(state["frame"] % 360, 0.0, 1.0, 0.0)
        state["frame"] += 1
        gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, (0.2, 0.7, 0.3, 1.0))
        immediate_triangles(gl, rows)
        gl.glDisable(gl.GL_LIGHTING)
        gl.glBegin(gl.GL_LINES)
        gl.glColor3f(1.0, 1.0, 0.0)
        gl.glVertex3f(-1.2, 0.0, 0.0)
        gl.glVertex3f(1.2, 0.0, 0.0)
        gl.glEnd()
        gl.glEnable(gl.GL_LIGHTING)
        gl.glPopMatrix()
    return frame


# -- 9. per-draw overhead: small lit draws with a state change between each ------------------------
_PALETTE = [(0.2 + 0.1 * i, 0.8 - 0.1 * i, 0.5, 1.0) for i in range(8)]


def _small_draws(p: Params) -> int:
    return p.n(1000, 4)


def _small_triangles(count: int):
    out = []
    for i in range(count):
        x = -0.9 + 1.8 * ((i * 37) % 97) / 97.0
        y = -0.9 + 1.8 * ((i * 61) % 89) / 89.0
        out.append(((0.0, 0.0, 1.0, x, y, 0.0), (0.0, 0.0, 1.0, x + 0.05, y, 0.0),
                    (0.0, 0.0, 1.0, x, y + 0.05, 0.0)))
    return out


def per_draw_scene(gl, glu, p: Params):
    s = p.size or 256
    gl.glViewport(0, 0, s, s)
    one_light(gl, (0.0, 0.0, 1.0, 0.0))
    tris = _small_triangles(_small_draws(p))
    n3, v3, mat = gl.glNormal3f, gl.glVertex3f, gl.glMaterialfv
    F, D, TRI = gl.GL_FRONT, gl.GL_DIFFUSE, gl.GL_TRIANGLES
    begin, end = gl.glBegin, gl.glEnd
    palette = _PALETTE

    def frame():
        clear(gl)
        for i, tri in enumerate(tris):
            mat(F, D, palette[i & 7])
            begin(TRI)
            for nx, ny, nz, x, y, z in tri:
                n3(nx, ny, nz)
                v3(x, y, z)
            end()
    return frame


def per_draw_plain(pc, p: Params):
    tris = np.array(_small_triangles(_small_draws(p)), dtype=np.float32).reshape(-1, 6)
    vao, _n = pc.mesh_vao(tris[:, 3:], tris[:, :3], ortho=True, light=(0.0, 0.0, 1.0, 0.0))
    spec = (0.5, 0.5, 0.5, 1.0)
    amb = (0.2, 0.2, 0.2, 1.0)
    count = len(tris) // 3

    def frame():
        pc.clear()
        for i in range(count):
            pc.set_material(amb, _PALETTE[i & 7], spec, 32.0)
            vao.render(vertices=3, first=3 * i)
    return frame


def per_draw_matrix_scene(gl, glu, p: Params):
    """The same small draws, each under its own glPushMatrix / glTranslatef / glPopMatrix: a
    transform change between draws, which no batching can absorb."""
    s = p.size or 256
    gl.glViewport(0, 0, s, s)
    one_light(gl, (0.0, 0.0, 1.0, 0.0))
    tris = _small_triangles(_small_draws(p))
    n3, v3 = gl.glNormal3f, gl.glVertex3f
    TRI = gl.GL_TRIANGLES
    begin, end, push, pop, tr = (gl.glBegin, gl.glEnd, gl.glPushMatrix, gl.glPopMatrix,
                                 gl.glTranslatef)
    local = [(tri[0][3:5], [(nx, ny, nz, x - tri[0][3], y - tri[0][4], z)
                            for nx, ny, nz, x, y, z in tri]) for tri in tris]

    def frame():
        clear(gl)
        for (ox, oy), tri in local:
            push()
            tr(ox, oy, 0.0)
            begin(TRI)
            for nx, ny, nz, x, y, z in tri:
                n3(nx, ny, nz)
                v3(x, y, z)
            end()
            pop()
    return frame


def per_draw_matrix_plain(pc, p: Params):
    tris = np.array(_small_triangles(_small_draws(p)), dtype=np.float32)
    origin = tris[:, 0, 3:6].copy()
    local = tris.copy()
    local[:, :, 3:6] -= origin[:, None, :]
    flat = local.reshape(-1, 6)
    vao, _n = pc.mesh_vao(flat[:, 3:], flat[:, :3], ortho=True, light=(0.0, 0.0, 1.0, 0.0))
    offsets = [tuple(o) for o in origin.tolist()]

    def frame():
        pc.clear()
        for i, o in enumerate(offsets):
            pc.set_model(translate=o)
            vao.render(vertices=3, first=3 * i)
    return frame


_CUBE_FACES = (((0, 0, 1), ((-1, -1, 1), (1, -1, 1), (1, 1, 1), (-1, 1, 1))),
               ((0, 0, -1), ((-1, -1, -1), (-1, 1, -1), (1, 1, -1), (1, -1, -1))),
               ((1, 0, 0), ((1, -1, -1), (1, 1, -1), (1, 1, 1), (1, -1, 1))),
               ((-1, 0, 0), ((-1, -1, -1), (-1, -1, 1), (-1, 1, 1), (-1, 1, -1))),
               ((0, 1, 0), ((-1, 1, -1), (-1, 1, 1), (1, 1, 1), (1, 1, -1))),
               ((0, -1, 0), ((-1, -1, -1), (1, -1, -1), (1, -1, 1), (-1, -1, 1))))


def _cube_places(count: int):
    """(x, y, angle) of each cube: a 40-column grid."""
    cols = 40
    rows = max(1, (count + cols - 1) // cols)
    return [(-1.2 + 2.4 * (i % cols) / (cols - 1), -1.2 + 2.4 * (i // cols) / max(1, rows - 1),
             3.0 * i) for i in range(count)]


def per_draw_lists_scene(gl, glu, p: Params):
    """A cube display list called once per object, each under glPushMatrix, glTranslatef,
    glRotatef, glScalef, glPopMatrix: the classic "many objects from one list" frame."""
    s = p.size or 256
    perspective(gl, s, s, distance=3.0)
    one_light(gl, (-1.0, 1.0, 2.0, 0.0))
    lst = gl.glGenLists(1)
    gl.glNewList(lst, gl.GL_COMPILE)
    gl.glBegin(gl.GL_QUADS)
    for n, quad in _CUBE_FACES:
        gl.glNormal3f(*n)
        for v in quad:
            gl.glVertex3f(*v)
    gl.glEnd()
    gl.glEndList()
    places = _cube_places(_small_draws(p))
    push, pop, tr, rot, sc, call = (gl.glPushMatrix, gl.glPopMatrix, gl.glTranslatef,
                                    gl.glRotatef, gl.glScalef, gl.glCallList)

    def frame():
        clear(gl)
        for x, y, angle in places:
            push()
            tr(x, y, 0.0)
            rot(angle, 1.0, 1.0, 0.0)
            sc(0.03, 0.03, 0.03)
            call(lst)
            pop()
    return frame


def per_draw_lists_plain(pc, p: Params):
    from glemu._glm import glm

    tris = []
    for n, (a, b, c, d) in _CUBE_FACES:
        for v in (a, b, d, b, c, d):  # the quads as GL splits them (v1-v3)
            tris.append((*v, *n))
    data = np.array(tris, dtype=np.float32)
    vao, count = pc.mesh_vao(data[:, :3], data[:, 3:], distance=3.0, light=(-1.0, 1.0, 2.0, 0.0))
    view = glm.translate(glm.mat4(1.0), glm.vec3(0.0, 0.0, -3.0))
    models = []
    for x, y, angle in _cube_places(_small_draws(p)):
        m = glm.translate(view, glm.vec3(x, y, 0.0))
        m = glm.rotate(m, glm.radians(angle), glm.normalize(glm.vec3(1.0, 1.0, 0.0)))
        models.append(glm.scale(m, glm.vec3(0.03)).to_bytes())
    uniform = pc.prog["u_modelview"]

    def frame():
        pc.clear()
        for m in models:
            uniform.write(m)
            vao.render(vertices=count)
    return frame


WORKLOADS = [
    Workload("immediate", "1. immediate mode, 60k lit vertices / frame", immediate_scene,
             plain=immediate_plain, vertices=lambda p: p.n(60_000, 6)),
    Workload("display_list", "2. display list (60k vertices) x 20 / frame", display_list_scene,
             plain=repeated_plain, vertices=lambda p: p.n(60_000, 6) * _calls(p)),
    Workload("vertex_arrays", "3. glDrawArrays (60k vertices) x 20 / frame", vertex_arrays_scene,
             plain=repeated_plain, vertices=lambda p: p.n(60_000, 6) * _calls(p)),
    Workload("state_churn", "4. state churn: 24 lit 32x32 spheres, 4 glMaterial each",
             state_churn_scene, plain=state_churn_plain),
    Workload("fill_gouraud", "5a. fill: 8 full-screen lit quads at 512x512, Gouraud",
             _fill_scene(False), size=512, plain=fill_plain),
    Workload("fill_phong", "5b. fill: the same, glShadeModel(GL_PHONG_WIN)", _fill_scene(True),
             size=512, mesa=False, reference="fill_gouraud",
             note="GL_PHONG_WIN is glemu's (Mesa has no per-pixel path); ref = the Gouraud scene"),
    Workload("lights8_gouraud", "6a. 8 positional spot lights, 60k-vertex list, Gouraud",
             _lights8_scene(False)),
    Workload("lights8_phong", "6b. 8 positional spot lights, 60k-vertex list, Phong",
             _lights8_scene(True), mesa=False, reference="lights8_gouraud",
             note="GL_PHONG_WIN is glemu's (Mesa has no per-pixel path); ref = the Gouraud scene"),
    Workload("textured_fog", "7. lit, textured, fogged 20k-vertex list x 4", textured_fog_scene,
             tags={"texture"}),
    Workload("soak", "8. soak: small immediate scene, many frames", soak_scene, size=128,
             tags={"soak"}),
    Workload("per_draw", "9a. per-draw: 1000 small lit draws, glMaterial between each",
             per_draw_scene, plain=per_draw_plain, draws=_small_draws),
    Workload("per_draw_matrix", "9b. per-draw: 1000 small lit draws, each glPushMatrix / "
             "glTranslatef / glPopMatrix", per_draw_matrix_scene, plain=per_draw_matrix_plain,
             draws=_small_draws),
    Workload("per_draw_lists", "9c. per-draw: 1000 glCallList of a lit cube, each under its "
             "own glPushMatrix / glTranslatef / glRotatef / glScalef / glPopMatrix",
             per_draw_lists_scene, plain=per_draw_lists_plain, draws=_small_draws),
]


def by_name(names) -> list[Workload]:
    if not names:
        return list(WORKLOADS)
    known = {w.name: w for w in WORKLOADS}
    missing = [n for n in names if n not in known]
    if missing:
        raise SystemExit(f"unknown workload(s) {missing}; choose from {sorted(known)}")
    return [known[n] for n in names]
