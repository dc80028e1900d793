"""glemu.GLU: the OpenGL Utility library, with PyOpenGL's names (``from OpenGL.GLU import *``).

Matrix helpers, project/unproject, quadrics (geometry identical to libGLU's), the polygon
tessellator (libGLU's regions and rules), mipmaps, NURBS curves and surfaces (drawn through the
GL evaluators with libGLU's calls).
"""
from glemu._submodules import star_import

star_import(globals(), "glemu.GLU", ("_constants", "_matrix", "_quadrics", "_tess", "_errors",
                                      "_mipmap", "_nurbs"))
