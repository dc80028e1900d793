"""glemu.GLU: the OpenGL Utility library, with PyOpenGL's names (``from OpenGL.GLU import *``).

Matrix helpers, project/unproject, quadrics (geometry identical to libGLU's), the polygon
tessellator (libGLU's regions and rules), mipmaps.
"""
from glemu._submodules import star_import

star_import(globals(), "glemu.GLU", ("_constants", "_matrix", "_quadrics", "_tess", "_errors", "_mipmap"))
