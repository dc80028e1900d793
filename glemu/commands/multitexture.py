"""Texture unit selection (GL 2.1 specification, sections 2.7, 2.8 and 3.8.16): the server's
active texture unit and the client's active texture coordinate array."""
from __future__ import annotations

from glemu import _enums as E
from glemu.commands.errors import invalid_enum
from glemu.state.texture import MAX_TEXTURE_UNITS

GL_TEXTURE0 = int(E.GL_TEXTURE0)


def unit_of(texture, what: str) -> int:
    """The unit index of GL_TEXTUREi; INVALID_ENUM unless 0 <= i < MAX_TEXTURE_UNITS (glemu
    has as many texture image units as units, so this is the spec's bound for
    ActiveTexture, max(MAX_TEXTURE_COORDS, MAX_COMBINED_TEXTURE_IMAGE_UNITS), too)."""
    unit = int(texture) - GL_TEXTURE0
    if not 0 <= unit < MAX_TEXTURE_UNITS:
        raise invalid_enum(f"{what}(0x{int(texture):X}): not GL_TEXTURE0 .. "
                           f"GL_TEXTURE{MAX_TEXTURE_UNITS - 1}")
    return unit


def active_texture(ctx, texture) -> None:
    """glActiveTexture: the unit glTexEnv, glTexGen, glBindTexture, the texture enables,
    glMatrixMode(GL_TEXTURE) and their queries address from now on (section 3.8.16)."""
    ctx.state.texture.active = unit_of(texture, "glActiveTexture")


def client_active_texture(ctx, texture) -> None:
    """glClientActiveTexture (section 2.8): the coordinate set glTexCoordPointer,
    glEnable/DisableClientState(GL_TEXTURE_COORD_ARRAY) and glInterleavedArrays address."""
    from glemu.geometry.client_arrays import ClientArrays

    unit = unit_of(texture, "glClientActiveTexture")
    if ctx.client is None:
        ctx.client = ClientArrays()
    ctx.client.client_active = unit
