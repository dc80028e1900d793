"""GLU NURBS (GLU 1.3 specification, chapter 7): NURBS objects, their properties and
callbacks, and untrimmed NURBS curves and surfaces drawn the way Mesa's libGLU draws them.

libGLU converts each NURBS to Bezier pieces (:mod:`glemu.GLU._nurbs_bezier`), decides a
sampling density per piece (:mod:`glemu.GLU._nurbs_sampling`) and hands every piece to the GL
evaluators: glMap1f / glMap2f, then glMapGrid + glEvalMesh and, for surfaces, triangle fans of
glEvalCoord2f around the grid (:mod:`glemu.GLU._nurbs_tess`).  glemu issues the very same GL
calls through :mod:`glemu.GL`, so the frames are those of libGLU on the same GL, display lists
and feedback mode included.  The calls are bracketed as libGLU brackets them:
glPushAttrib(GL_EVAL_BIT) ... glPopAttrib, and for surfaces glPolygonMode (GL_FILL, or GL_LINE
for the outline modes) with the previous polygon modes put back afterwards.  GLU_OUTLINE_PATCH
draws each patch's four sampled edges as line strips.

PyOpenGL's conventions: gluNurbsCurve(nurb, knots, control[n][dim], type) and
gluNurbsSurface(nurb, sKnots, tKnots, control[ns][nt][dim], type) derive counts, strides and
orders from the arrays and raise GLUError for an order outside 1 .. 8, too few knots or a
decreasing knot (below the first one: PyOpenGL's test), before GLU sees them;
gluGetNurbsProperty returns the value.

GLU_NURBS_TESSELLATOR mode hands the same primitives, evaluated, to the callbacks
(:mod:`glemu.GLU._nurbs_callbacks`).

Not emulated (NotEmulatedError): trimming (gluBeginTrim, gluPwlCurve, GLU_MAP1_TRIM_*
curves), GLU_NURBS_TESSELLATOR mode with the outline display modes, knot vectors that differ
between the maps of one surface or curve, two maps of one kind, a surface begun inside a curve,
and pieces libGLU would subdivide further (more than GLU_U_STEP samples per piece in s under
the error-bound methods; libGLU never subdivides for t).
"""
from __future__ import annotations

from typing import Callable

import numpy as np

import glemu.GL as GL
from glemu.commands import evaluators as EV
from glemu.error import GLUError, NotEmulatedError
from glemu.GL._immediate import _ctx
from glemu.GLU import _nurbs_bezier as BZ
from glemu.GLU import _nurbs_callbacks as CB
from glemu.GLU import _nurbs_sampling as SM
from glemu.GLU import _nurbs_tess as TS
from glemu.GLU._constants import (
    GLU_AUTO_LOAD_MATRIX,
    GLU_CULLING,
    GLU_DISPLAY_MODE,
    GLU_DOMAIN_DISTANCE,
    GLU_FILL,
    GLU_INVALID_ENUM,
    GLU_INVALID_VALUE,
    GLU_MAP1_TRIM_2,
    GLU_MAP1_TRIM_3,
    GLU_NURBS_ERROR,
    GLU_NURBS_MODE,
    GLU_NURBS_RENDERER,
    GLU_NURBS_TESSELLATOR,
    GLU_OBJECT_PARAMETRIC_ERROR,
    GLU_OBJECT_PATH_LENGTH,
    GLU_OUTLINE_PATCH,
    GLU_OUTLINE_POLYGON,
    GLU_PARAMETRIC_ERROR,
    GLU_PARAMETRIC_TOLERANCE,
    GLU_PATH_LENGTH,
    GLU_SAMPLING_METHOD,
    GLU_SAMPLING_TOLERANCE,
    GLU_U_STEP,
    GLU_V_STEP,
)
from glemu.GLU._objects import live

__all__ = ["GLUnurbs", "GLUnurbsObj", "gluBeginCurve", "gluBeginSurface", "gluBeginTrim",
           "gluDeleteNurbsRenderer", "gluEndCurve", "gluEndSurface", "gluEndTrim",
           "gluGetNurbsProperty", "gluLoadSamplingMatrices", "gluNewNurbsRenderer",
           "gluNurbsCallback", "gluNurbsCallbackData", "gluNurbsCallbackDataEXT",
           "gluNurbsCurve", "gluNurbsProperty", "gluNurbsSurface", "gluPwlCurve"]

_GLU_NURBS_ERROR1 = 100251

# map type -> (number of coordinates, rational); libGLU's defineMap table
_MAP2 = {0xDB0: (4, False), 0xDB1: (1, False), 0xDB2: (3, False), 0xDB3: (1, False),
         0xDB4: (2, False), 0xDB5: (3, False), 0xDB6: (4, True), 0xDB7: (3, False),
         0xDB8: (4, True)}
_MAP1 = {t - 0x20: v for t, v in _MAP2.items()}
_VERTEX2 = (0xDB7, 0xDB8)
_VERTEX1 = (0xD97, 0xD98)

_SAMPLING = {int(GLU_PATH_LENGTH): SM.PATH_LENGTH, int(GLU_PARAMETRIC_ERROR): SM.PARAMETRIC_ERROR,
             int(GLU_DOMAIN_DISTANCE): SM.DOMAIN_DISTANCE,
             int(GLU_OBJECT_PATH_LENGTH): SM.OBJECT_PATH,
             int(GLU_OBJECT_PARAMETRIC_ERROR): SM.OBJECT_PARAMETRIC}
_SAMPLING_BACK = {v: k for k, v in _SAMPLING.items()}


_GL_EVAL_BIT = 0x00010000
_GL_FRONT, _GL_BACK, _GL_FRONT_AND_BACK = 0x0404, 0x0405, 0x0408
_GL_LINE, _GL_FILL = 0x1B01, 0x1B02
_PRIMITIVES = {"strip": 3, "fan": 6, "qstrip": 8}  # GL_LINE_STRIP, GL_TRIANGLE_FAN, ...
_IDENTITY = np.eye(4, dtype=np.float32)


class GLUnurbs:
    """A NURBS object with libGLU's defaults: GLU_PATH_LENGTH sampling at a 50-pixel
    tolerance, parametric tolerance 0.5, 100 u / v steps, no culling, GLU_FILL, matrices loaded
    from GL at each draw, GLU_NURBS_RENDERER mode."""

    def __init__(self) -> None:
        self.md = SM.Mapdesc()
        self.display = int(GLU_FILL)
        self.autoload = True
        self.tessellator = False
        # libGLU's untrimmed-surface shortcut, switched on by GLU_DOMAIN_DISTANCE and never
        # switched off again (set_is_domain_distance_sampling)
        self.domain_shortcut = False
        self.u_rate = self.v_rate = 100.0
        self.callbacks: dict[int, Callable] = {}
        self.user_data = None
        self.error_callback: Callable[[int], object] | None = None
        self.deleted = False
        self.kind: str | None = None  # "curve" / "surface" while one is being defined
        self.pieces: list = []
        self.curve_error = False  # the curve being defined had an error (GLU_NURBS_ERROR9)

    def error(self, code: int) -> None:
        """Post a GLU error (GLU_INVALID_ENUM ...) to the GLU_NURBS_ERROR callback."""
        if self.error_callback is not None:
            self.error_callback(int(code))

    def nurbs_error(self, n: int) -> None:
        """Post GLU_NURBS_ERRORn."""
        self.error(_GLU_NURBS_ERROR1 + n - 1)


GLUnurbsObj = GLUnurbs


def _live(nurb) -> GLUnurbs:
    return live(nurb, GLUnurbs, "NURBS object", "gluNewNurbsRenderer", "gluDeleteNurbsRenderer")


def gluNewNurbsRenderer() -> GLUnurbs:
    """GLU 1.3, section 7.1: a new NURBS object."""
    return GLUnurbs()


def gluDeleteNurbsRenderer(nurb) -> None:
    """GLU 1.3, section 7.1: delete ``nurb``; using it afterwards raises GLUError."""
    _live(nurb).deleted = True


# -- properties ----------------------------------------------------------------------------------
def gluNurbsProperty(nurb, property, value) -> None:
    """GLU 1.3, section 7.6, with libGLU's handling: an unknown property or GLU_NURBS_MODE
    value is GLU_INVALID_ENUM, an unknown sampling method or display mode GLU_INVALID_VALUE
    (through the GLU_NURBS_ERROR callback); the object-space sampling methods also switch
    GLU_AUTO_LOAD_MATRIX off and sample in object coordinates."""
    n = _live(nurb)
    p, v = int(property), float(value)
    md = n.md
    if p == GLU_AUTO_LOAD_MATRIX:
        n.autoload = v != 0.0
    elif p == GLU_CULLING:
        md.culling = v != 0.0
    elif p == GLU_SAMPLING_METHOD:
        method = _SAMPLING.get(int(v)) if v == int(v) else None
        if method is None:
            return n.error(GLU_INVALID_VALUE)
        if method == SM.DOMAIN_DISTANCE:
            n.domain_shortcut = True
        if method in (SM.OBJECT_PATH, SM.OBJECT_PARAMETRIC):
            n.autoload = False
            md.smat = _IDENTITY.copy()
        md.method = method
    elif p == GLU_SAMPLING_TOLERANCE:
        md.pixel_tolerance = float(np.float32(v))
    elif p == GLU_PARAMETRIC_TOLERANCE:
        md.error_tolerance = float(np.float32(v))
    elif p == GLU_DISPLAY_MODE:
        if v not in (GLU_FILL, GLU_OUTLINE_POLYGON, GLU_OUTLINE_PATCH):
            return n.error(GLU_INVALID_VALUE)
        n.display = int(v)
    elif p in (GLU_U_STEP, GLU_V_STEP):
        steps = float(np.float32(max(v, 0.0)))
        if p == GLU_U_STEP:
            md.s_steps, n.u_rate = steps, float(np.float32(v))
        else:
            md.t_steps, n.v_rate = steps, float(np.float32(v))
    elif p == GLU_NURBS_MODE:
        if v == GLU_NURBS_RENDERER:
            n.tessellator = False
        elif v == GLU_NURBS_TESSELLATOR:
            n.tessellator = True
        else:
            n.error(GLU_INVALID_ENUM)
    else:
        n.error(GLU_INVALID_ENUM)


def gluGetNurbsProperty(nurb, property, value=None):
    """GLU 1.3, section 7.6: the property's value as a float (PyOpenGL's form; also written
    into ``value[0]`` when an array is passed).  An unknown property is GLU_INVALID_ENUM and
    returns 0.0."""
    n = _live(nurb)
    p = int(property)
    md = n.md
    table = {
        int(GLU_AUTO_LOAD_MATRIX): lambda: 1.0 if n.autoload else 0.0,
        int(GLU_CULLING): lambda: 1.0 if md.culling else 0.0,
        int(GLU_SAMPLING_METHOD): lambda: float(_SAMPLING_BACK[md.method]),
        int(GLU_SAMPLING_TOLERANCE): lambda: md.pixel_tolerance,
        int(GLU_PARAMETRIC_TOLERANCE): lambda: md.error_tolerance,
        int(GLU_U_STEP): lambda: md.s_steps,
        int(GLU_V_STEP): lambda: md.t_steps,
        int(GLU_DISPLAY_MODE): lambda: float(n.display),
        int(GLU_NURBS_MODE): lambda: float(GLU_NURBS_TESSELLATOR if n.tessellator
                                           else GLU_NURBS_RENDERER),
    }
    get = table.get(p)
    if get is None:
        n.error(GLU_INVALID_ENUM)
        result = 0.0
    else:
        result = float(np.float32(get()))
    if value is not None:
        np.asarray(value).reshape(-1)[0] = result
    return result


def gluLoadSamplingMatrices(nurb, model, perspective, view) -> None:
    """GLU 1.3, section 7.6: the matrices libGLU samples and culls with when
    GLU_AUTO_LOAD_MATRIX is GL_FALSE (column-major, as glGetFloatv returns them)."""
    _load_matrices(_live(nurb), np.asarray(model, np.float32).reshape(4, 4),
                   np.asarray(perspective, np.float32).reshape(4, 4),
                   np.asarray(view, np.int32).reshape(4))


def _load_matrices(n: GLUnurbs, model, proj, viewport) -> None:
    # libGLU multiplies the column-major arrays read as row-major 4x4: the row-vector form
    vmat = (model.astype(np.float32) @ proj.astype(np.float32)).astype(np.float32)
    n.md.cmat = vmat
    n.md.smat = SM.sampling_matrix(vmat, viewport)


def _autoload(n: GLUnurbs) -> None:
    if n.autoload:
        _load_matrices(n, np.asarray(GL.glGetFloatv(GL.GL_MODELVIEW_MATRIX), np.float32)
                       .reshape(4, 4),
                       np.asarray(GL.glGetFloatv(GL.GL_PROJECTION_MATRIX), np.float32)
                       .reshape(4, 4),
                       np.asarray(GL.glGetIntegerv(GL.GL_VIEWPORT)).reshape(4))
    if n.md.smat is None:  # never loaded: libGLU's identity matrices
        n.md.smat, n.md.cmat = _IDENTITY.copy(), _IDENTITY.copy()
    if n.md.cmat is None:
        n.md.cmat = _IDENTITY.copy()


# -- callbacks -----------------------------------------------------------------------------------
def gluNurbsCallback(nurb, which, CallBackFunc):
    """GLU 1.3, section 7.7: GLU_NURBS_ERROR (``function(error_code)``) and the
    GLU_NURBS_TESSELLATOR mode callbacks (see :mod:`glemu.GLU._nurbs_callbacks`).  ``None``
    removes a callback; another ``which`` raises ValueError, as PyOpenGL does before libGLU sees it."""
    n = _live(nurb)
    w = int(which)
    if CallBackFunc is not None and not callable(CallBackFunc):
        raise TypeError("a NURBS callback must be callable")
    if w == GLU_NURBS_ERROR:
        n.error_callback = CallBackFunc
    elif w in CB.CALLBACKS:
        if CallBackFunc is None:
            n.callbacks.pop(w, None)
        else:
            n.callbacks[w] = CallBackFunc
    else:
        raise ValueError(f"Don't have a registered callback type for {which!r}")
    return CallBackFunc


def gluNurbsCallbackData(nurb, userData) -> None:
    """GLU 1.3, section 7.7: the object passed to the *_DATA callbacks."""
    _live(nurb).user_data = userData


gluNurbsCallbackDataEXT = gluNurbsCallbackData


# -- definition ----------------------------------------------------------------------------------
def _knots(knots) -> np.ndarray:
    return np.ascontiguousarray(np.asarray(knots, dtype=np.float32).reshape(-1))


def _check_pyopengl(order: int, knots: np.ndarray, name: str, knots_name: str) -> None:
    """PyOpenGL's own checks before it calls libGLU (OpenGL.GLU.glunurbs), messages and
    quirks included: its "decreasing knot" test compares every knot with the first one only."""
    if order < 1:
        raise GLUError(f"{name} should be 1 or more, is {order}")
    if order > BZ.MAX_ORDER:
        raise GLUError(f"{name} should be {BZ.MAX_ORDER} or less, is {order}")
    if len(knots) < 2 * order:
        raise GLUError(f"Knotcount must be at least 2x {name} is {len(knots)} should be at "
                       f"least {2 * order}")
    for b in knots[1:]:
        if b < knots[0]:
            raise GLUError(f"{knots_name} has decreasing knot {b} after {knots[0]}")


def _begin(n: GLUnurbs, kind: str, name: str) -> None:
    if n.kind == kind:
        # libGLU: GLU_NURBS_ERROR6 / 27, the definition under way goes on
        n.nurbs_error(6 if kind == "curve" else 27)
        n.curve_error = n.curve_error or kind == "curve"
        return
    if n.kind is not None:
        if n.kind == "surface" and kind == "curve":
            return  # libGLU ignores a gluBeginCurve inside a surface
        raise NotEmulatedError(name, "a NURBS surface inside a curve definition")
    n.kind, n.pieces, n.curve_error = kind, [], False


def gluBeginCurve(nurb) -> None:
    """GLU 1.3, section 7.2: start a NURBS curve (one gluNurbsCurve per map type)."""
    _begin(_live(nurb), "curve", "gluBeginCurve")


def gluBeginSurface(nurb) -> None:
    """GLU 1.3, section 7.3: start a NURBS surface (one gluNurbsSurface per map type)."""
    _begin(_live(nurb), "surface", "gluBeginSurface")


def _add(n: GLUnurbs, kind: str, name: str, t: int, table: dict, knot_sets, piece,
         end) -> None:
    """Add one map to the curve / surface being defined, as libGLU does: outside
    gluBegin/End the map is a whole curve / surface of its own, drawn at once; an unknown map
    type is GLU_NURBS_ERROR35 and a bad knot vector its GLU_NURBS_ERRORn, the map being left
    out (a curve reports GLU_NURBS_ERROR9 at its end as well)."""
    implicit = n.kind is None
    if implicit:
        _begin(n, kind, name)
    elif n.kind != kind:
        raise NotEmulatedError(name, "a NURBS surface inside a curve definition")
    if t not in table:
        n.nurbs_error(35)
    else:
        try:
            for k, order in knot_sets:
                BZ.check_knots(k, order)
        except BZ.KnotError as exc:
            n.nurbs_error(exc.code)
            n.curve_error = True
        else:
            if any(p[0] == t or (p[0] in _VERTEX1 + _VERTEX2 and t in _VERTEX1 + _VERTEX2)
                   for p in n.pieces):
                raise NotEmulatedError(name, "two maps of one kind in one NURBS")
            n.pieces.append(piece)
    if implicit:
        end(n)


def gluNurbsCurve(nurb, knots, control, type) -> None:
    """GLU 1.3, section 7.2: a NURBS curve of one map type; order = knot count - point
    count (PyOpenGL's form)."""
    n = _live(nurb)
    k = _knots(knots)
    ctl = np.asarray(control, dtype=np.float32)
    if ctl.ndim != 2:
        raise GLUError("Need a 2-dimensional control array")
    order = len(k) - ctl.shape[0]
    _check_pyopengl(order, k, "order of NURBS curve", "knots of NURBS curve")
    t = int(type)
    if t in (GLU_MAP1_TRIM_2, GLU_MAP1_TRIM_3):
        raise NotEmulatedError("gluNurbsCurve", "trimming curves (GLU_MAP1_TRIM_2/3) are "
                                                "not emulated")
    dim = _MAP1.get(t, (1, False))[0]
    if ctl.shape[1] < dim:
        raise GLUError(f"{ctl.shape[1]} coordinates per control point for a {dim}-coordinate map")
    _add(n, "curve", "gluNurbsCurve", t, _MAP1, [(k, order)], (t, k, order, ctl[:, :dim]),
         _end_curve)


def gluNurbsSurface(nurb, sKnots, tKnots, control, type) -> None:
    """GLU 1.3, section 7.3: a NURBS surface of one map type, control[s][t][coordinates];
    orders = knot counts - point counts (PyOpenGL's form)."""
    n = _live(nurb)
    sk, tk = _knots(sKnots), _knots(tKnots)
    ctl = np.asarray(control, dtype=np.float32)
    if ctl.ndim != 3:
        raise GLUError("Need a 3-dimensional control array")
    sorder, torder = len(sk) - ctl.shape[0], len(tk) - ctl.shape[1]
    _check_pyopengl(sorder, sk, "sOrder of NURBS surface", "sKnots of NURBS surface")
    _check_pyopengl(torder, tk, "tOrder of NURBS surface", "tKnots of NURBS surface")
    t = int(type)
    dim = _MAP2.get(t, (1, False))[0]
    if ctl.shape[2] < dim:
        raise GLUError(f"{ctl.shape[2]} coordinates per control point for a {dim}-coordinate map")
    _add(n, "surface", "gluNurbsSurface", t, _MAP2, [(sk, sorder), (tk, torder)],
         (t, sk, tk, sorder, torder, ctl[:, :, :dim]), _end_surface)


def gluBeginTrim(nurb=None):
    """GLU 1.3, section 7.4: not emulated (trimming); raises NotEmulatedError."""
    raise NotEmulatedError("gluBeginTrim", "NURBS trimming is not emulated")


def gluEndTrim(nurb=None):
    """GLU 1.3, section 7.4: not emulated (trimming); raises NotEmulatedError."""
    raise NotEmulatedError("gluEndTrim", "NURBS trimming is not emulated")


def gluPwlCurve(nurb=None, data=None, type=None):
    """GLU 1.3, section 7.4: not emulated (trimming); raises NotEmulatedError."""
    raise NotEmulatedError("gluPwlCurve", "NURBS trimming is not emulated")


def _take(n: GLUnurbs, kind: str, vertex_types, name: str):
    """End the curve / surface being defined: its maps and its vertex map, or None: with
    GLU_NURBS_ERROR7 / 13 when none was begun, silently without a vertex map (libGLU draws
    nothing then); a curve that had an error reports GLU_NURBS_ERROR9 (libGLU's order)."""
    if n.kind != kind:
        if n.kind is not None:
            raise NotEmulatedError(name, "ending a NURBS curve with gluEndSurface or the "
                                         "reverse")
        n.nurbs_error(7 if kind == "curve" else 13)
        return None
    pieces, n.kind, n.pieces = n.pieces, None, []
    if kind == "curve" and n.curve_error:
        n.nurbs_error(9)
    vertex = [p for p in pieces if p[0] in vertex_types]
    if not vertex:
        return None
    return pieces, vertex[0]


def _same_breakpoints(bps: list, name: str) -> None:
    if any(len(b) != len(bps[0]) or np.any(b != bps[0]) for b in bps):
        raise NotEmulatedError(name, "maps with different knot breakpoints")


# -- drawing -------------------------------------------------------------------------------------
def gluEndCurve(nurb) -> None:
    """GLU 1.3, section 7.2: draw the curve: for each Bezier segment, glMap1f of every map,
    then glMapGrid1f + glEvalMesh1(GL_LINE) at the segment's sampling density."""
    _end_curve(_live(nurb))


def _end_curve(n: GLUnurbs) -> None:
    taken = _take(n, "curve", _VERTEX1, "gluEndCurve")
    if taken is None:
        return
    pieces, (vt, *_) = taken
    bps = [BZ.breakpoints(p[1], p[2]) for p in pieces]
    _same_breakpoints(bps, "gluEndCurve")
    _autoload(n)
    rational = _MAP1[vt][1]
    segs = {p[0]: BZ.curve_pieces(p[1], p[2], p[3]) for p in pieces}
    plan = []
    for i in range(len(bps[0]) - 1):
        vseg = segs[vt][i]
        if SM.culled(n.md, vseg.points, rational):
            plan.append((i, None))
            continue
        step, smin = SM.curve_step(n.md, vseg.points, rational, vseg.hi - vseg.lo)
        if step < smin:
            raise NotEmulatedError("gluEndCurve", "a segment libGLU would subdivide further")
        step = min(step, float(np.float32(vseg.hi - vseg.lo)))  # Curvelist: at most the range
        plan.append((i, 1 + int(np.float32(np.float32(vseg.hi - vseg.lo) / np.float32(step)))))
    if n.tessellator:
        # GLU_NURBS_TESSELLATOR: libGLU still enables the maps, without loading them
        sink = CB.Sink(n.callbacks, n.user_data)
        for i, nu in plan:
            for t, *_ in reversed(pieces):
                GL.glEnable(t)
            if nu is not None:
                seg = segs[vt][i]
                vals = CB.evaluate_curve({t: segs[t][i] for t, *_ in pieces},
                                         CB.curve_points(seg.lo, seg.hi, nu))
                sink.primitive(_PRIMITIVES["strip"], vals)
        return
    maps = _Maps()
    GL.glPushAttrib(_GL_EVAL_BIT)
    try:
        for i, nu in plan:
            for t, *_ in reversed(pieces):
                seg = segs[t][i]
                maps.load(t, seg.lo, seg.hi, seg.points)
            if nu is not None:
                GL.glMapGrid1f(nu, segs[vt][i].lo, segs[vt][i].hi)
                GL.glEvalMesh1(_GL_LINE, 0, nu)
    finally:
        maps.restore()
        GL.glPopAttrib()


def gluEndSurface(nurb) -> None:
    """GLU 1.3, section 7.3: draw the surface, Bezier patch by patch (s outer, t inner)."""
    _end_surface(_live(nurb))


def _end_surface(n: GLUnurbs) -> None:
    taken = _take(n, "surface", _VERTEX2, "gluEndSurface")
    if taken is None:
        return
    pieces, (vt, _sk, _tk, _so, _to, vctl) = taken
    sb = [BZ.breakpoints(p[1], p[3]) for p in pieces]
    tb = [BZ.breakpoints(p[2], p[4]) for p in pieces]
    _same_breakpoints(sb, "gluEndSurface")
    _same_breakpoints(tb, "gluEndSurface")
    _autoload(n)
    rational = _MAP2[vt][1]
    if SM.culled(n.md, vctl, rational):
        return  # the whole surface is outside the view volume: libGLU draws nothing
    patches = {p[0]: BZ.surface_pieces(p[1], p[2], p[3], p[4], p[5]) for p in pieces}
    head = pieces[-1]  # libGLU's patch list starts with the last map given
    ulinear, vlinear = head[3] == 2, head[4] == 2
    mode = _GL_FILL if n.display == GLU_FILL else _GL_LINE
    outline = n.display == GLU_OUTLINE_PATCH
    plan = []
    for i in range(len(sb[0]) - 1):
        for j in range(len(tb[0]) - 1):
            vp = patches[vt][i][j]
            if n.domain_shortcut and not outline:
                nu = max(1, int(np.float32(n.u_rate * np.float32(vp.s_hi - vp.s_lo))))
                nv = max(1, int(np.float32(n.v_rate * np.float32(vp.t_hi - vp.t_lo))))
                ops = [("grid", nu, vp.s_lo, vp.s_hi, nv, vp.t_hi, vp.t_lo),
                       ("mesh", 0, nu, 0, nv)]
            elif SM.culled(n.md, vp.points, rational):
                ops = []
            else:
                steps = SM.patch_steps(n.md, vp.points, rational, vp.s_hi - vp.s_lo,
                                       vp.t_hi - vp.t_lo)
                if outline:  # drawn before libGLU would consider subdividing
                    left = TS.outline_starts_left(len(tb[0]) - 1, j)
                    plan.append((i, j, TS.outline_patch(vp.s_lo, vp.s_hi, vp.t_lo, vp.t_hi,
                                                        steps, left)))
                    continue
                # libGLU's Patchlist::needsSamplingSubdivision reads the s direction's flag
                # for both directions: only a too-small s step makes it subdivide the patch
                if steps.s < steps.s_min:
                    raise NotEmulatedError("gluEndSurface", "a patch libGLU would subdivide "
                                           "(more than GLU_U_STEP samples per patch in s)")
                ops = TS.tessellate_patch(vp.s_lo, vp.s_hi, vp.t_lo, vp.t_hi, steps,
                                          ulinear, vlinear)
            plan.append((i, j, ops))
    if n.tessellator:
        if n.display != GLU_FILL:
            raise NotEmulatedError("gluEndSurface", "GLU_NURBS_TESSELLATOR mode with a "
                                                    "GLU_DISPLAY_MODE other than GLU_FILL")
        _callback_surface(n, pieces, patches, plan)
    else:
        _draw_surface(pieces, patches, plan, mode)


def _callback_surface(n: GLUnurbs, pieces, patches, plan) -> None:
    """GLU_NURBS_TESSELLATOR: the renderer's primitives, evaluated, to the callbacks - patch
    by patch in the reverse order (libGLU stacks the patches' meshes, then evaluates the
    stack); libGLU still brackets them with glPushAttrib(GL_EVAL_BIT) and enables the maps per
    patch as it goes."""
    sink = CB.Sink(n.callbacks, n.user_data)
    GL.glPushAttrib(_GL_EVAL_BIT)
    try:
        for _ in plan:
            for t, *_ in reversed(pieces):
                GL.glEnable(t)
    finally:
        GL.glPopAttrib()
    for i, j, ops in reversed(plan):
        maps = {t: patches[t][i][j] for t, *_ in pieces}
        for mode, uv in CB.patch_primitives(ops):
            sink.primitive(mode, CB.evaluate_patch(maps, uv, sink.wants("normal")))



class _Maps:
    """Loads libGLU's maps (glMap + glEnable).  Compiling a display list with GL_COMPILE,
    glemu evaluates a glEvalCoord when it is compiled (glemu/GL/_eval.py), so the maps and
    enables the list sets are also put in place, for the compilation only, and the caller's
    put back afterwards: the list then holds what libGLU's would evaluate to."""

    def __init__(self) -> None:
        ctx = _ctx()
        self.ctx = ctx if ctx.compiling is not None and not ctx.compiling.executes else None
        if self.ctx is not None:
            self.saved = (dict(self.ctx.state.maps.maps), dict(self.ctx.state.eval.enabled))

    def load(self, target: int, lo, hi, points, vlo=None, vhi=None) -> None:
        if vlo is None:
            GL.glMap1f(target, lo, hi, points)
        else:
            GL.glMap2f(target, lo, hi, vlo, vhi, points)
        GL.glEnable(target)
        if self.ctx is not None:
            p = np.asarray(points, np.float32)
            if vlo is None:
                EV.map1(self.ctx, target, lo, hi, p.shape[1], p.shape[0], p)
            else:
                EV.map2(self.ctx, target, lo, hi, p.shape[1] * p.shape[2], p.shape[0], vlo,
                        vhi, p.shape[2], p.shape[1], p)
            self.ctx.state.eval.enabled[target] = True

    def restore(self) -> None:
        if self.ctx is not None:
            self.ctx.state.maps.maps.clear()
            self.ctx.state.maps.maps.update(self.saved[0])
            self.ctx.state.eval.enabled.update(self.saved[1])


def _draw_surface(pieces, patches, plan, mode: int) -> None:
    maps = _Maps()
    GL.glPushAttrib(_GL_EVAL_BIT)
    saved = [int(x) for x in np.asarray(GL.glGetIntegerv(GL.GL_POLYGON_MODE)).reshape(-1)[:2]]
    GL.glPolygonMode(_GL_FRONT_AND_BACK, mode)
    try:
        for i, j, ops in plan:
            for t, *_ in reversed(pieces):
                p = patches[t][i][j]
                maps.load(t, p.s_lo, p.s_hi, p.points, p.t_lo, p.t_hi)
            for op in ops:
                kind = op[0]
                if kind in _PRIMITIVES:
                    GL.glBegin(_PRIMITIVES[kind])
                    for u, v in op[1]:
                        GL.glEvalCoord2f(u, v)
                    GL.glEnd()
                elif kind == "grid":
                    GL.glMapGrid2d(*op[1:])
                else:
                    GL.glEvalMesh2(mode, *op[1:])
    finally:
        maps.restore()
        GL.glPopAttrib()
        GL.glPolygonMode(_GL_FRONT, saved[0])
        GL.glPolygonMode(_GL_BACK, saved[1])
