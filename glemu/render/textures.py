"""Texture objects -> moderngl textures, uploaded when their images or parameters changed."""
from __future__ import annotations

import moderngl
import numpy as np

from glemu.state.texture import TextureObject

GL_NEAREST, GL_LINEAR = 0x2600, 0x2601
GL_CLAMP, GL_CLAMP_TO_EDGE, GL_REPEAT, GL_CLAMP_TO_BORDER, GL_MIRRORED_REPEAT = (
    0x2900, 0x812F, 0x2901, 0x812D, 0x8370)
_MIPMAP_MIN = {0x2700, 0x2701, 0x2702, 0x2703}
GL_TEXTURE_2D = 0x0DE1
GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T, GL_TEXTURE_BORDER_COLOR = 0x2802, 0x2803, 0x1004


def is_complete(tex: TextureObject) -> bool:
    """Section 3.8.10: level 0 exists and, for a mipmapping filter, the whole chain does."""
    if 0 not in tex.levels:
        return False
    if tex.min_filter not in _MIPMAP_MIN:
        return True
    w, h = tex.levels[0][0], tex.levels[0][1]
    level = 0
    while True:
        if level not in tex.levels:
            return False
        lw, lh = tex.levels[level][0], tex.levels[level][1]
        if (lw, lh) != (w, h):
            return False
        if w == 1 and h == 1:
            return True
        w, h, level = max(1, w // 2), max(1, h // 2), level + 1


class TextureManager:
    def __init__(self, mgl: moderngl.Context) -> None:
        self.mgl = mgl
        self.uploads = 0

    def sync(self, tex: TextureObject) -> moderngl.Texture:
        if tex.gpu is not None and tex.gpu_serial == tex.serial:
            return tex.gpu
        w, h, _internal, _base, data = tex.levels[0]
        mip = tex.min_filter in _MIPMAP_MIN
        if tex.gpu is not None and (tex.gpu.size != (w, h)):
            tex.gpu.release()
            tex.gpu = None
        if tex.gpu is None:
            levels = max(tex.levels) if mip else 0
            tex.gpu = self.mgl.texture((w, h), 4, dtype="f1", levels=levels + 1 if mip else 1)
        gpu = tex.gpu
        for level, (lw, lh, _i, _b, ldata) in sorted(tex.levels.items()):
            if level > 0 and not mip:
                continue
            arr = np.ascontiguousarray(ldata, dtype=np.uint8)
            gpu.write(arr.tobytes(), level=level)
        min_f = {0x2600: moderngl.NEAREST, 0x2601: moderngl.LINEAR,
                 0x2700: moderngl.NEAREST_MIPMAP_NEAREST, 0x2701: moderngl.LINEAR_MIPMAP_NEAREST,
                 0x2702: moderngl.NEAREST_MIPMAP_LINEAR, 0x2703: moderngl.LINEAR_MIPMAP_LINEAR}
        gpu.filter = (min_f[tex.min_filter], min_f[tex.mag_filter])
        gpu.repeat_x = tex.wrap_s in (GL_REPEAT, GL_MIRRORED_REPEAT)
        gpu.repeat_y = tex.wrap_t in (GL_REPEAT, GL_MIRRORED_REPEAT)
        gpu.border_color = tex.border_color
        tex.gpu_serial = tex.serial
        self.uploads += 1
        return gpu
