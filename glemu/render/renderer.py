"""State -> shader variant and uniforms -> draw.  The one place glemu issues draw calls.

For each batch of base primitives: build the shader key from the state, take the program from
the cache, upload the uniform blocks whose state changed, send the per-fragment state that
changed, and draw.  Triangles under glPolygonMode(GL_LINE / GL_POINT) go through the polygon-mode
geometry program (shaders/polygon_mode.geom), filled faces through the ordinary one.
"""
from __future__ import annotations

import moderngl
import numpy as np

from glemu.geometry import primitives as P
from glemu.render import uniforms
from glemu.render.geometry_source import StaticSource, StreamSource, _Buffers
from glemu.render.pipeline_state import PipelineState
from glemu.render.pixels import PixelRenderer
from glemu.render.programs import program_cache
from glemu.render.shader_key import (
    ALPHA_CODES,
    FLAT,
    FOG_CODES,
    PHONG,
    SMOOTH,
    TEX_ENV_CODES,
    ShaderKey,
    texgen_codes,
)
from glemu.render.textures import TextureManager, clamp_code, is_complete
from glemu.state import GLState

GL_FLAT, GL_PHONG_WIN = 0x1D00, 0x80EA
GL_POINT, GL_LINE, GL_FILL = 0x1B00, 0x1B01, 0x1B02
GL_FRONT, GL_BACK, GL_FRONT_AND_BACK, GL_CCW = 0x0404, 0x0405, 0x0408, 0x0901
_FACE_BITS = {GL_FRONT: 1, GL_BACK: 2, GL_FRONT_AND_BACK: 3}
_CULL_FOR_KEEP = {3: None, 1: GL_BACK, 2: GL_FRONT}


class Renderer:
    def __init__(self, mgl: moderngl.Context, raw, state: GLState) -> None:
        self.mgl = mgl
        self.state = state
        self.programs = program_cache(mgl)
        self.pipeline = PipelineState(raw)
        self.textures = TextureManager(mgl, raw._get)
        self.stream = StreamSource(mgl)
        self.poly_stream = StreamSource(mgl)
        self._ubo = [mgl.buffer(reserve=size, dynamic=True) for size in
                     (uniforms.TRANSFORM_SIZE, uniforms.LIGHTING_SIZE, uniforms.FRAGMENT_SIZE)]
        self.activate()
        self._uploaded: list = [None, None, None]
        self.uniform_uploads = 0
        self.draw_calls = 0
        self.texture_lookup = None  # set by the context: name -> TextureObject
        self.pixels = PixelRenderer(mgl, self)  # glBitmap, glDrawPixels, lit raster colour

    def activate(self) -> None:
        """Bind this renderer's uniform buffers (several glemu contexts can share one GL
        context) and forget the per-fragment state the driver had."""
        for binding, ubo in enumerate(self._ubo):
            ubo.bind_to_uniform_block(binding)
        self.pipeline.invalidate()

    # -- keys ----------------------------------------------------------------------------------
    def _texture_key(self):
        st = self.state
        unit = st.texture.units[0]
        if not unit.enabled_2d or self.texture_lookup is None:
            return None, None
        tex = self.texture_lookup(unit.bound_2d)
        if tex is None or not is_complete(tex):
            return None, None
        return (TEX_ENV_CODES[unit.env_mode], tex.levels[tex.base_level].base,
                clamp_code(tex)), tex

    def make_key(self, per_vertex_material: bool, poly_output: int = 0,
                 poly_faces: int = 0) -> tuple[ShaderKey, object]:
        st = self.state
        lt = st.lighting
        tex_key, tex = self._texture_key()
        texgen = texgen_codes(st.texture.units[0]) if tex_key is not None else (0, 0, 0, 0)
        # Sphere, reflection and normal maps use the eye normal, as lighting does.
        gen_normal = any(c >= 3 for c in texgen)
        clip_mask = 0
        for i, on in enumerate(st.transform.clip_enabled):
            if on:
                clip_mask |= 1 << i
        shade = SMOOTH
        if lt.shade_model == GL_FLAT:
            shade = FLAT
        if lt.enabled:
            if lt.shade_model == GL_PHONG_WIN:
                shade = PHONG
            key = ShaderKey(
                lighting=True,
                lights=tuple((L.directional, L.is_spot, L.attenuated)
                             for L in lt.lights if L.enabled),
                two_side=lt.two_side,
                local_viewer=lt.local_viewer,
                separate_specular=lt.separate_specular,
                mirror_specular=lt.mirror_specular,
                color_material=tuple(lt.color_material_targets()) if lt.color_material else (),
                normalize=st.transform.normalize,
                rescale_normal=st.transform.rescale_normal and not st.transform.normalize,
                shade=shade,
                per_vertex_material=per_vertex_material,
                texture=tex_key,
                texgen=texgen,
                fog=FOG_CODES[st.fog.mode] if st.fog.enabled else 0,
                alpha_func=ALPHA_CODES.get(st.color.alpha_func, 0) if st.color.alpha_test else 0,
                clip_mask=clip_mask,
                poly_output=poly_output,
                poly_faces=poly_faces,
            )
        else:
            key = ShaderKey(
                normalize=gen_normal and st.transform.normalize,
                rescale_normal=(gen_normal and st.transform.rescale_normal
                                and not st.transform.normalize),
                shade=shade,
                texture=tex_key,
                texgen=texgen,
                fog=FOG_CODES[st.fog.mode] if st.fog.enabled else 0,
                alpha_func=ALPHA_CODES.get(st.color.alpha_func, 0) if st.color.alpha_test else 0,
                clip_mask=clip_mask,
                poly_output=poly_output,
                poly_faces=poly_faces,
            )
        return key, tex

    # -- uniforms ------------------------------------------------------------------------------
    def _upload_blocks(self) -> None:
        st = self.state
        t = st.transform
        tkey = (t.modelview.serial, t.projection.serial, t.texture.serial, t.clip_serial,
                st.point.size, st.texture.units[0].gen_serial)
        if self._uploaded[0] != tkey:
            self._ubo[0].write(uniforms.transform_block(st))
            self._uploaded[0] = tkey
            self.uniform_uploads += 1
        if st.lighting.enabled:
            lkey = (st.lighting.serial, st.lighting.material_serial)
            if self._uploaded[1] != lkey:
                self._ubo[1].write(uniforms.lighting_block(st))
                self._uploaded[1] = lkey
                self.uniform_uploads += 1
        fkey = st.fragment_serial
        if self._uploaded[2] != fkey:
            self._ubo[2].write(uniforms.fragment_block(st))
            self._uploaded[2] = fkey
            self.uniform_uploads += 1

    # -- Mesa's quad split ----------------------------------------------------------------------
    def mesa_quad_split(self, positions: np.ndarray) -> np.ndarray | None:
        """For a GL_QUADS run of a non-indexed draw (immediate mode, glDrawArrays) with object
        coordinates ``positions`` (n, 4): per quad, whether Mesa splits it along v0-v2.

        GL leaves the split to the implementation (section 2.6.1).  Mesa's llvmpipe splits
        quads along v0-v2 where it rasterizes them itself: smooth shading (flat shading takes
        its constant-interpolation path), both polygon modes GL_FILL (else its draw module's
        unfilled stage decomposes them) and no clipping in the vertex chunk
        (primitives.mesa_pass_through_quads).  Measured against Mesa 22.3: polygon offset,
        two-sided lighting, culling, scissor and blending do not change the split.
        None: the usual v1-v3 split."""
        st = self.state
        p = st.polygon
        if (st.lighting.shade_model == GL_FLAT or p.mode_front != GL_FILL
                or p.mode_back != GL_FILL):
            return None
        t = st.transform
        pos = np.asarray(positions, dtype=np.float32)
        # glm matrices list their columns: row vectors times to_list() are M · v.
        mv = np.array(t.modelview.top.to_list(), dtype=np.float32)
        eye = pos @ mv
        clip = eye @ np.array(t.projection.top.to_list(), dtype=np.float32)
        inside = np.all(np.abs(clip[:, :3]) <= clip[:, 3:4], axis=1)
        for i, on in enumerate(t.clip_enabled):
            if on:
                inside &= eye @ np.asarray(t.clip_planes[i], dtype=np.float32) >= 0.0
        return P.mesa_pass_through_quads(inside)

    # -- drawing -------------------------------------------------------------------------------
    def _user_cull_bits(self) -> int:
        p = self.state.polygon
        return _FACE_BITS[p.cull_face_mode] if p.cull_face else 0

    def _program(self, per_vertex_material: bool, poly_output: int = 0, poly_faces: int = 0):
        key, tex = self.make_key(per_vertex_material, poly_output, poly_faces)
        prog = self.programs.get(key)
        if tex is not None:
            self.textures.sync(tex).use(0)
        self._upload_blocks()
        return key, prog

    def draw_dynamic(self, vertices: np.ndarray, materials: np.ndarray | None,
                     segments: list) -> None:
        """Draw a batch from immediate mode or client arrays (uploaded to the stream buffers)."""
        if not segments or not len(vertices):
            return
        if len(segments) == 1:
            all_idx = segments[0][1]
        else:
            all_idx = np.concatenate([s[1] for s in segments])
        self.stream.upload(vertices, np.ascontiguousarray(all_idx, dtype=np.int32), materials)
        first = 0
        for base, idx, edges in segments:
            n = len(idx)
            if n:
                self._draw(self.stream, base, first, n, materials is not None,
                           lambda idx=idx, edges=edges: (vertices, idx, materials, edges))
            first += n

    def draw_static(self, source: StaticSource, segments: list) -> None:
        """Draw a display list's geometry: ``segments`` are (base, first, count, edges)."""
        for base, first, count, edges in segments:
            if count:
                self._draw(source, base, first, count, source.has_materials,
                           lambda s=source, f=first, c=count, e=edges: s.expanded_data(f, c, e))

    def _draw(self, source: _Buffers, base: int, first: int, count: int,
              has_materials: bool, expand) -> None:
        st = self.state
        pv_mat = has_materials and st.lighting.enabled
        user_cull = self._user_cull_bits()
        poly = st.polygon
        if base == P.GL_TRIANGLES and (poly.mode_front != GL_FILL or poly.mode_back != GL_FILL):
            self._draw_polygon_modes(source, first, count, pv_mat, user_cull, expand)
            return
        if base == P.GL_TRIANGLES and user_cull == 3:
            return
        cull = _CULL_FOR_KEEP[3 & ~user_cull] if base == P.GL_TRIANGLES and user_cull else None
        _key, prog = self._program(pv_mat)
        self.pipeline.apply(st, cull=cull, clip_mask=_key.clip_mask, base_mode=base)
        source.vao(prog, materials=pv_mat).render(base, vertices=count, first=first)
        self.draw_calls += 1

    def _draw_polygon_modes(self, source, first, count, pv_mat, user_cull, expand) -> None:
        st = self.state
        p = st.polygon
        keep = 3 & ~user_cull
        faces = {GL_FILL: 0, GL_LINE: 0, GL_POINT: 0}
        faces[p.mode_front] |= 1 & keep
        faces[p.mode_back] |= 2 & keep
        if faces[GL_FILL]:
            key, prog = self._program(pv_mat)
            self.pipeline.apply(st, cull=_CULL_FOR_KEEP[faces[GL_FILL]],
                                clip_mask=key.clip_mask, base_mode=P.GL_TRIANGLES)
            source.vao(prog, materials=pv_mat).render(P.GL_TRIANGLES, vertices=count, first=first)
            self.draw_calls += 1
        vertices = idx = None
        for mode, output, base in ((GL_LINE, 1, P.GL_LINES), (GL_POINT, 2, P.GL_POINTS)):
            if not faces[mode]:
                continue
            if vertices is None:
                vertices, idx, materials, edges = expand()
                if edges is None:
                    edges = np.ones((len(idx) // 3, 3), dtype=bool)
                corner = np.ascontiguousarray(idx, dtype=np.int64)
                ex_v = vertices[corner]
                ex_m = materials[corner] if (materials is not None and pv_mat) else None
                self.poly_stream.upload(ex_v, np.arange(len(corner), dtype=np.int32), ex_m,
                                        edges.reshape(-1).astype(np.float32))
            key, prog = self._program(pv_mat, output, faces[mode])
            prog["u_poly_state"].value = (1.0 if p.front_face == GL_CCW else 0.0, 0.0, 0.0, 0.0)
            on = p.offset_line if mode == GL_LINE else p.offset_point
            # units times the resolvable difference of a 24-bit depth buffer (times 2, as
            # Mesa's draw module scales it)
            prog["u_poly_offset"].value = (p.offset_units * 2.0 / ((1 << 24) - 1),
                                           p.offset_factor, 1.0 if on else 0.0, 0.0)
            vw, vh = st.transform.viewport[2:]
            n, f = st.transform.depth_range
            prog["u_viewport_scale"].value = (vw / 2.0, vh / 2.0, (f - n) / 2.0, (f + n) / 2.0)
            self.pipeline.apply(st, cull=None, clip_mask=key.clip_mask, base_mode=base)
            self.poly_stream.vao(prog, materials=pv_mat, edges=True, indexed=False).render(
                P.GL_TRIANGLES, vertices=len(idx))
            self.draw_calls += 1

    def release(self) -> None:
        self.pixels.release()
        self.stream.release()
        self.poly_stream.release()
        for u in self._ubo:
            u.release()
