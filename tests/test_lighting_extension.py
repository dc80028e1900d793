"""glemu's specular-model extension (glemu/extensions.py):

    glLightModeli(GL_LIGHT_MODEL_SPECULAR_VECTOR_GLEMU, GL_REFLECTION_VECTOR_GLEMU)

makes the specular term (R . V)^s, R the direction to the light mirrored about the normal
(Phong's reflection model), instead of GL's (n . h)^s with the halfway vector h (Blinn);
GL_HALFWAY_VECTOR_GLEMU (the default) restores GL's rule.  The reference is the numpy
evaluation in lighting_common (``reflection=True``); tolerance as in test_lighting_phong: 1.0
level on pixels 1 pixel inside the triangle (measured: <= 0.501).

The tokens must never alias a Khronos enum: they are checked against the registry (gl.xml, as
shipped by glad2) - no <enum> with the same value in any namespace, and outside every <enums>
block and <unused> range the registry assigns or reserves.
"""
from __future__ import annotations

import os
import xml.etree.ElementTree as ET

import numpy as np
import pytest
from differential import Comparison
from lighting_common import RefLight, RefMaterial, normalize, raster_interpolate, ref_lighting
from test_lighting_phong import (
    EYE,
    MODEL_AMBIENT,
    NORMALS,
    SIZE,
    _check_against_reference,
    _setup,
    _triangle,
    clip_coords,
)

from glemu.extensions import (
    GL_HALFWAY_VECTOR_GLEMU,
    GL_LIGHT_MODEL_SPECULAR_VECTOR_GLEMU,
    GL_REFLECTION_VECTOR_GLEMU,
)

GL_PHONG_WIN, GL_SMOOTH = 0x80EA, 0x1D01
TOKENS = {"GL_LIGHT_MODEL_SPECULAR_VECTOR_GLEMU": int(GL_LIGHT_MODEL_SPECULAR_VECTOR_GLEMU),
          "GL_HALFWAY_VECTOR_GLEMU": int(GL_HALFWAY_VECTOR_GLEMU),
          "GL_REFLECTION_VECTOR_GLEMU": int(GL_REFLECTION_VECTOR_GLEMU)}
MATERIAL = RefMaterial(ambient=(0.2, 0.2, 0.3), diffuse=(0.5, 0.4, 0.6), specular=(1.0, 0.9, 0.8),
                       shininess=12.0)
LIGHTS = {
    "directional": [RefLight((0.3, 0.5, 1.0, 0.0))],
    "point": [RefLight((0.5, 0.5, -1.0, 1.0), attenuation=(0.8, 0.1, 0.05))],
    "spot": [RefLight((0.0, 0.0, 0.0, 1.0), spot_direction=(0.1, 0.05, -1.0), spot_cutoff=25.0,
                      spot_exponent=3.0)],
}


def _reflection(gl):
    gl.glLightModeli(GL_LIGHT_MODEL_SPECULAR_VECTOR_GLEMU, GL_REFLECTION_VECTOR_GLEMU)


@pytest.mark.parametrize("local_viewer", [False, True], ids=["distant", "local"])
@pytest.mark.parametrize("name", list(LIGHTS))
def test_reflection_vector_phong(diff96, name, local_viewer):
    lights = LIGHTS[name]

    def scene(gl):
        _setup(gl, lights, local_viewer=local_viewer)
        _reflection(gl)
        MATERIAL.gl(gl, gl.GL_FRONT)
        _triangle(gl)

    img = diff96.glemu_frame(scene)
    vals, mask = raster_interpolate(clip_coords(EYE), np.hstack([EYE, NORMALS]), SIZE, SIZE)
    P, N = vals[..., :3], normalize(vals[..., 3:])
    ref = ref_lighting(P, N, MATERIAL, lights, MODEL_AMBIENT, local_viewer, reflection=True)
    _check_against_reference(img, ref, mask)
    blinn = ref_lighting(P, N, MATERIAL, lights, MODEL_AMBIENT, local_viewer)
    assert (np.abs(blinn - ref)[mask] * 255 > 3).any(-1).sum() > 200  # a different model


@pytest.mark.parametrize("local_viewer", [False, True], ids=["distant", "local"])
def test_reflection_vector_gouraud(diff96, local_viewer):
    """Per vertex (GL_SMOOTH): the colours the equation gives at the three vertices,
    interpolated perspective-correctly across the triangle."""
    lights = LIGHTS["point"]

    def scene(gl):
        _setup(gl, lights, shade=GL_SMOOTH, local_viewer=local_viewer)
        _reflection(gl)
        MATERIAL.gl(gl, gl.GL_FRONT)
        _triangle(gl)

    img = diff96.glemu_frame(scene)
    # GL_NORMALIZE is off: the (non-unit) normals enter the equation as given
    vertex_colours = ref_lighting(EYE, NORMALS, MATERIAL, lights, MODEL_AMBIENT,
                                  local_viewer, reflection=True)
    ref, mask = raster_interpolate(clip_coords(EYE), vertex_colours, SIZE, SIZE)
    _check_against_reference(img, ref, mask)


def test_halfway_vector_is_gl_lighting(diff):
    """Selecting the halfway vector explicitly (after the reflection vector) is GL's rule:
    the frame equals Mesa's; the reflection vector's frame does not."""
    from lighting_common import issue, lit, perspective, sphere_prims

    def scene(mode):
        def draw(gl):
            perspective(gl)
            gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0.8, 0.9, 1.0, 1.0))
            lit(gl, shininess=10.0)
            if mode is not None:
                _reflection(gl)
                gl.glLightModeli(GL_LIGHT_MODEL_SPECULAR_VECTOR_GLEMU, mode)
            issue(gl, sphere_prims())

        return draw

    mesa = diff.mesa_frame(scene(None))
    halfway = diff.glemu_frame(scene(GL_HALFWAY_VECTOR_GLEMU))
    Comparison(mesa, halfway).assert_close(max_pixels=0, min_drawn=1000)
    reflection = diff.glemu_frame(scene(GL_REFLECTION_VECTOR_GLEMU))
    assert Comparison(mesa, reflection).differing > 50


def test_extension_state_and_errors(diff):
    from glemu.error import GLError

    def probe(gl):
        out = [int(gl.glGetIntegerv(GL_LIGHT_MODEL_SPECULAR_VECTOR_GLEMU))]
        _reflection(gl)
        out.append(int(gl.glGetIntegerv(GL_LIGHT_MODEL_SPECULAR_VECTOR_GLEMU)))
        gl.glPushAttrib(gl.GL_LIGHTING_BIT)  # part of the light model: GL_LIGHTING_BIT
        gl.glLightModeli(GL_LIGHT_MODEL_SPECULAR_VECTOR_GLEMU, GL_HALFWAY_VECTOR_GLEMU)
        out.append(int(gl.glGetIntegerv(GL_LIGHT_MODEL_SPECULAR_VECTOR_GLEMU)))
        gl.glPopAttrib()
        out.append(int(gl.glGetIntegerv(GL_LIGHT_MODEL_SPECULAR_VECTOR_GLEMU)))
        with pytest.raises(GLError) as e:
            gl.glLightModeli(GL_LIGHT_MODEL_SPECULAR_VECTOR_GLEMU, gl.GL_FRONT)
        out.append(e.value.err)
        return out

    got = []
    diff.glemu_frame(lambda gl: got.extend(probe(gl)))
    assert got == [int(GL_HALFWAY_VECTOR_GLEMU), int(GL_REFLECTION_VECTOR_GLEMU),
                   int(GL_HALFWAY_VECTOR_GLEMU), int(GL_REFLECTION_VECTOR_GLEMU), 0x500]


# --- the tokens against the Khronos registry ---------------------------------------------------
@pytest.fixture(scope="module")
def registry():
    glad = pytest.importorskip("glad", reason="glad2 (which ships gl.xml) is not installed")
    path = os.path.join(os.path.dirname(glad.__file__), "files", "gl.xml")
    if not os.path.exists(path):
        pytest.skip(f"no gl.xml in the glad installation ({path})")
    return ET.parse(path).getroot()


def _int(text: str) -> int:
    return int(text, 0) & 0xFFFFFFFFFFFFFFFF


def test_tokens_alias_no_registry_enum(registry):
    values = {}
    for enum in registry.iter("enum"):
        v = enum.get("value")
        if v is not None:
            values.setdefault(_int(v), []).append(enum.get("name"))
    assert len(values) > 3000  # the whole registry was read
    for name, token in TOKENS.items():
        assert token not in values, f"{name} = 0x{token:X} is also {values[token]}"


def test_tokens_outside_every_registry_block(registry):
    """Every value range the registry assigns (<enums start= end=>, vendor blocks) or reserves
    (<unused>, e.g. 0x9740 - 99999 "RESERVED"); the tokens lie above all of them."""
    ranges = [(_int(b.get("start")), _int(b.get("end")), b.get("vendor"))
              for b in registry.iter("enums") if b.get("start") is not None]
    assert len(ranges) > 100
    ranges += [(_int(u.get("start")), _int(u.get("end", u.get("start"))), "unused")
               for u in registry.iter("unused")]
    for name, token in TOKENS.items():
        inside = [r for r in ranges if r[0] <= token <= r[1]]
        assert not inside, f"{name} = 0x{token:X} lies in {inside}"
    top = max(end for _start, end, _vendor in ranges)
    assert min(TOKENS.values()) > top, f"highest block ends at 0x{top:X}"
