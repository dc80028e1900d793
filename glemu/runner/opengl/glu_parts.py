"""``OpenGL.GLU.projection``, ``.quadrics``, ``.tess``, ``.glunurbs``: PyOpenGL splits its GLU
module into these; glemu's names are all in :mod:`glemu.GLU` (the tessellator and NURBS
functions raise NotEmulatedError naming themselves)."""
from glemu.GLU import *
from glemu.GLU import __all__  # noqa: F401
