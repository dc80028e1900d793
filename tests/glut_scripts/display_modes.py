"""Draws what depends on the framebuffer a display mode gives (argv[1]): a translucent clear
colour (alpha reads back as 1 without GLUT_ALPHA), a near red quad then a far green one with
depth testing on (the green one covers the red where there is no depth buffer), a stencilled
blue stripe (only with stencil bits) and a tilted triangle (antialiased with GLUT_MULTISAMPLE).
"""
import sys

from OpenGL.GL import *
from OpenGL.GLUT import *

mode = int(sys.argv[1])


def quad(x0, y0, x1, y1, z):
    glBegin(GL_QUADS)
    glVertex3f(x0, y0, z)
    glVertex3f(x1, y0, z)
    glVertex3f(x1, y1, z)
    glVertex3f(x0, y1, z)
    glEnd()


def display():
    glClearColor(0.2, 0.4, 0.6, 0.5)
    glClearStencil(0)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT)
    glEnable(GL_DEPTH_TEST)
    glColor4f(1.0, 0.0, 0.0, 1.0)
    quad(-0.9, -0.9, 0.3, 0.9, -0.5)
    glColor4f(0.0, 1.0, 0.0, 1.0)
    quad(-0.3, -0.6, 0.9, 0.6, 0.5)
    glDisable(GL_DEPTH_TEST)
    glEnable(GL_STENCIL_TEST)
    glStencilFunc(GL_ALWAYS, 1, 0xFF)
    glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE)
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE)
    quad(-1.0, -0.2, 1.0, 0.2, 0.0)
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE)
    glStencilFunc(GL_EQUAL, 1, 0xFF)
    glColor4f(0.0, 0.0, 1.0, 1.0)
    quad(-0.1, -1.0, 0.1, 1.0, 0.0)
    glDisable(GL_STENCIL_TEST)
    glColor4f(1.0, 1.0, 1.0, 1.0)
    glBegin(GL_TRIANGLES)
    glVertex2f(-0.8, 0.75)
    glVertex2f(-0.2, 0.95)
    glVertex2f(-0.65, 0.35)
    glEnd()
    if mode & GLUT_DOUBLE:
        glutSwapBuffers()
    else:
        glFlush()


glutInit(sys.argv)
glutInitDisplayMode(mode)
glutInitWindowSize(64, 48)
glutCreateWindow(b"display modes")
glutDisplayFunc(display)
glutMainLoop()
