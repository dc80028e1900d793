"""``OpenGL.GLUT.freeglut``, ``OpenGL.GLUT.special``, ``OpenGL.GLUT.fonts``: PyOpenGL splits
its GLUT module into these; glemu's names are all in :mod:`glemu.GLUT`."""
from glemu.GLUT import *
from glemu.GLUT import __all__  # noqa: F401
