"""glemu.GLUT: freeglut's API and behaviour, with PyOpenGL's names (``from OpenGL.GLUT import *``).

Windows and the main loop run on glfw (or headless on EGL/OSMesa); the shapes are freeglut's.
"""
from glemu._submodules import star_import

star_import(globals(), "glemu.GLUT", ("_constants", "_window", "_shapes", "_text"))
