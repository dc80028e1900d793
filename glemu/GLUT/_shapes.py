"""freeglut's geometric shapes (glutSolidSphere ... glutWireTeapot), with PyOpenGL's names.

The geometry is freeglut 3's, bit for bit (:mod:`glemu.shapes.glut_shapes`), built once per
parameter set and drawn from GPU buffers (:mod:`glemu.geometry.shape_cache`).  What freeglut's
drawing leaves behind is reproduced too:

* freeglut draws with client vertex arrays (glDrawArrays / glDrawElements, GL 2.1 section 2.8),
  so the current normal and texture coordinates are unchanged afterwards - and it disables
  GL_VERTEX_ARRAY and GL_NORMAL_ARRAY (and, after the solid teapot, GL_TEXTURE_COORD_ARRAY)
  when it is done, whatever the program had enabled.  (The array pointers it leaves pointing
  at its own memory are not reproduced: a program cannot use them.)  Shapes freeglut draws
  nothing for (slices == 0 ...) change no state;
* the teapot's normals are computed on freeglut's first teapot of the process (solid and wire
  separately) and reused for every later size: glemu remembers that first size the same way.
"""
from __future__ import annotations

from glemu import _enums as E
from glemu.geometry import shape_cache
from glemu.GL import glDisableClientState
from glemu.shapes import glut_shapes as G

__all__ = [
    "glutSolidCone", "glutSolidCube", "glutSolidCylinder", "glutSolidDodecahedron",
    "glutSolidIcosahedron", "glutSolidOctahedron", "glutSolidRhombicDodecahedron",
    "glutSolidSierpinskiSponge", "glutSolidSphere", "glutSolidTeapot", "glutSolidTetrahedron",
    "glutSolidTorus", "glutWireCone", "glutWireCube", "glutWireCylinder",
    "glutWireDodecahedron", "glutWireIcosahedron", "glutWireOctahedron",
    "glutWireRhombicDodecahedron", "glutWireSierpinskiSponge", "glutWireSphere",
    "glutWireTeapot", "glutWireTetrahedron", "glutWireTorus",
]

#: The size of the process's first solid / wire teapot (freeglut's teapot normal cache).
_teapot_first_size: dict[str, float] = {}


def _draw(name: str, generator, args: tuple = (), key_extra: tuple = (),
          texcoord_array: bool = False, **kwargs) -> None:
    entry = shape_cache.draw(name, (name, args, key_extra),
                             lambda: generator(*args, **kwargs), set_current=False)
    if entry is None or not entry.geometry.count:
        return  # GL_INVALID_OPERATION, or nothing to draw: freeglut touches no state
    glDisableClientState(E.GL_VERTEX_ARRAY)
    glDisableClientState(E.GL_NORMAL_ARRAY)
    if texcoord_array:
        glDisableClientState(E.GL_TEXTURE_COORD_ARRAY)


def glutSolidSphere(radius, slices, stacks):
    _draw("glutSolidSphere", G.solid_sphere, (float(radius), int(slices), int(stacks)))


def glutWireSphere(radius, slices, stacks):
    _draw("glutWireSphere", G.wire_sphere, (float(radius), int(slices), int(stacks)))


def glutSolidCone(base, height, slices, stacks):
    _draw("glutSolidCone", G.solid_cone, (float(base), float(height), int(slices), int(stacks)))


def glutWireCone(base, height, slices, stacks):
    _draw("glutWireCone", G.wire_cone, (float(base), float(height), int(slices), int(stacks)))


def glutSolidCylinder(radius, height, slices, stacks):
    _draw("glutSolidCylinder", G.solid_cylinder,
          (float(radius), float(height), int(slices), int(stacks)))


def glutWireCylinder(radius, height, slices, stacks):
    _draw("glutWireCylinder", G.wire_cylinder,
          (float(radius), float(height), int(slices), int(stacks)))


def glutSolidTorus(innerRadius, outerRadius, nsides, rings):
    _draw("glutSolidTorus", G.solid_torus,
          (float(innerRadius), float(outerRadius), int(nsides), int(rings)))


def glutWireTorus(innerRadius, outerRadius, nsides, rings):
    _draw("glutWireTorus", G.wire_torus,
          (float(innerRadius), float(outerRadius), int(nsides), int(rings)))


def glutSolidCube(size=1.0):
    _draw("glutSolidCube", G.solid_cube, (float(size),))


def glutWireCube(size=1.0):
    _draw("glutWireCube", G.wire_cube, (float(size),))


def glutSolidDodecahedron():
    _draw("glutSolidDodecahedron", G.solid_dodecahedron)


def glutWireDodecahedron():
    _draw("glutWireDodecahedron", G.wire_dodecahedron)


def glutSolidIcosahedron():
    _draw("glutSolidIcosahedron", G.solid_icosahedron)


def glutWireIcosahedron():
    _draw("glutWireIcosahedron", G.wire_icosahedron)


def glutSolidOctahedron():
    _draw("glutSolidOctahedron", G.solid_octahedron)


def glutWireOctahedron():
    _draw("glutWireOctahedron", G.wire_octahedron)


def glutSolidTetrahedron():
    _draw("glutSolidTetrahedron", G.solid_tetrahedron)


def glutWireTetrahedron():
    _draw("glutWireTetrahedron", G.wire_tetrahedron)


def glutSolidRhombicDodecahedron():
    _draw("glutSolidRhombicDodecahedron", G.solid_rhombic_dodecahedron)


def glutWireRhombicDodecahedron():
    _draw("glutWireRhombicDodecahedron", G.wire_rhombic_dodecahedron)


def _sponge_args(num_levels, offset, scale) -> tuple:
    off = tuple(float(v) for v in offset)
    if len(off) != 3:
        raise ValueError(f"the sponge offset needs 3 values, got {len(off)}")
    return int(num_levels), off, float(scale)


def glutSolidSierpinskiSponge(num_levels, offset, scale):
    _draw("glutSolidSierpinskiSponge", G.solid_sierpinski_sponge,
          _sponge_args(num_levels, offset, scale))


def glutWireSierpinskiSponge(num_levels, offset, scale):
    _draw("glutWireSierpinskiSponge", G.wire_sierpinski_sponge,
          _sponge_args(num_levels, offset, scale))


def _teapot(kind: str, size, generator, texcoord_array: bool) -> None:
    size = float(size)
    first = _teapot_first_size.setdefault(kind, size)
    _draw(f"glut{kind}Teapot", generator, (size,), key_extra=(first,),
          texcoord_array=texcoord_array, normal_size=first)


def glutSolidTeapot(size=1.0):
    _teapot("Solid", size, G.solid_teapot, True)


def glutWireTeapot(size=1.0):
    _teapot("Wire", size, G.wire_teapot, False)


for _name in __all__:
    _fn = globals()[_name]
    _fn.__doc__ = (f"freeglut's {_name}: the geometry of glemu.shapes.glut_shapes, drawn from the "
                   "shape cache (client-array drawing, GL 2.1 section 2.8; see the module).")
