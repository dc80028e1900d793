"""The plain-moderngl baseline: the same geometry, prebuilt in GPU buffers once, drawn with a
hand-written one-light Gouraud program on a standalone moderngl context of the same size.

It is the upper bound on what any Python layer over moderngl can reach for a workload: no per
vertex Python work, no state tracking, one ``vao.render`` per draw.
"""
from __future__ import annotations

from pathlib import Path

from glemu._glm import glm
import moderngl
import numpy as np

_HERE = Path(__file__).resolve().parent / "shaders"


class PlainContext:
    def __init__(self, width: int, height: int) -> None:
        self.ctx = moderngl.create_standalone_context(backend="egl", require=330)
        self.size = (width, height)
        self.fbo = self.ctx.simple_framebuffer((width, height), components=4)
        self.prog = self.ctx.program(
            vertex_shader=(_HERE / "plain_lit.vert").read_text(),
            fragment_shader=(_HERE / "plain_lit.frag").read_text())
        self._objects: list = []
        self._view = glm.mat4(1.0)
        self.make_current()
        self.set_material((0.2, 0.2, 0.2, 1.0), (0.7, 0.6, 0.5, 1.0), (0.5, 0.5, 0.5, 1.0), 32.0)

    def make_current(self) -> None:
        self.ctx.__enter__()
        self.fbo.use()
        self.ctx.enable_only(moderngl.DEPTH_TEST)

    def mesh_vao(self, positions: np.ndarray, normals: np.ndarray, *, distance: float = 4.0,
                 ortho: bool = False, light=(1.0, 1.0, 1.0, 0.0)):
        """A vertex array of (position, normal) float32 rows; sets the matrices the GL
        workloads use (glFrustum(-.5, .5, -.5, .5, 1, 20) and a translation, or the identity
        for glOrtho(-1, 1, -1, 1, -1, 1) scenes) and the light."""
        data = np.hstack([positions, normals]).astype(np.float32)
        vbo = self.ctx.buffer(data.tobytes())
        vao = self.ctx.vertex_array(self.prog, [(vbo, "3f 3f", "in_position", "in_normal")])
        self._objects += [vao, vbo]
        if ortho:
            proj = glm.ortho(-1.0, 1.0, -1.0, 1.0, -1.0, 1.0)
            self._view = glm.mat4(1.0)
            self.ctx.disable(moderngl.DEPTH_TEST)
        else:
            proj = glm.frustum(-0.5, 0.5, -0.5, 0.5, 1.0, 20.0)
            self._view = glm.translate(glm.mat4(1.0), glm.vec3(0.0, 0.0, -distance))
        self.prog["u_projection"].write(proj.to_bytes())
        self.prog["u_modelview"].write(self._view.to_bytes())
        self.prog["u_light_position"].value = tuple(float(v) for v in light)
        return vao, len(data)

    def set_model(self, translate=(0.0, 0.0, 0.0)) -> None:
        m = glm.translate(self._view, glm.vec3(*translate))
        self.prog["u_modelview"].write(m.to_bytes())

    def set_material(self, ambient, diffuse, specular, shininess: float) -> None:
        p = self.prog
        p["u_mat_ambient"].value = tuple(ambient)
        p["u_mat_diffuse"].value = tuple(diffuse)
        p["u_mat_specular"].value = tuple(specular)
        p["u_mat_shininess"].value = float(shininess)

    def clear(self) -> None:
        self.fbo.clear(0.0, 0.0, 0.0, 0.0, depth=1.0)

    def finish(self) -> None:
        self.ctx.finish()

    def release(self) -> None:
        for o in self._objects:
            o.release()
        self.fbo.release()
        self.prog.release()
        self.ctx.release()
