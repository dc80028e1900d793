"""The Red Book's varray.c, alpha.c, blendeqn.c and aargb.c: glInterleavedArrays with glArrayElement, blending, blend equations, antialiased lines. Unchanged legacy code: compared with PyOpenGL + freeglut on Mesa."""
from OpenGL.GL import *
from OpenGL.GLUT import *
import sys
import numpy as np
intertwined = np.array([1.0, 0.2, 1.0, 100.0, 100.0, 0.0,
                        1.0, 0.2, 0.2, 0.0, 200.0, 0.0,
                        1.0, 1.0, 0.2, 100.0, 300.0, 0.0,
                        0.2, 1.0, 0.2, 200.0, 300.0, 0.0,
                        0.2, 1.0, 1.0, 300.0, 200.0, 0.0,
                        0.2, 0.2, 1.0, 200.0, 100.0, 0.0], 'f')
def display():
    glClear(GL_COLOR_BUFFER_BIT)
    glInterleavedArrays(GL_C3F_V3F, 0, intertwined)
    glBegin(GL_TRIANGLES)
    glArrayElement(2); glArrayElement(3); glArrayElement(5)
    glEnd()
    glDrawArrays(GL_LINE_LOOP, 0, 6)
    glDisableClientState(GL_COLOR_ARRAY); glDisableClientState(GL_VERTEX_ARRAY)
    glEnable(GL_BLEND)
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA)
    for i, (c, x) in enumerate((((1.0, 1.0, 0.0, 0.75), 0.0), ((0.0, 1.0, 1.0, 0.75), 60.0))):
        glColor4f(*c)
        glBegin(GL_TRIANGLES); glVertex3f(80 + x, 80, 0.0); glVertex3f(250 + x, 150, 0.0); glVertex3f(80 + x, 250, 0.0); glEnd()
    glBlendEquation(GL_FUNC_REVERSE_SUBTRACT); glBlendFunc(GL_ONE, GL_ONE)
    glColor3f(0.3, 0.1, 0.0); glRectf(120, 20, 300, 90)
    glBlendEquation(GL_MAX); glColor3f(0.0, 0.0, 0.9); glRectf(20, 200, 90, 330)
    glBlendEquation(GL_FUNC_ADD); glDisable(GL_BLEND)
    glEnable(GL_LINE_SMOOTH); glEnable(GL_BLEND); glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA)
    glHint(GL_LINE_SMOOTH_HINT, GL_DONT_CARE); glLineWidth(1.5)
    glColor3f(0.0, 1.0, 0.0)
    glBegin(GL_LINES); glVertex2f(20, 30); glVertex2f(330, 310); glVertex2f(30, 320); glVertex2f(320, 40); glEnd()
    glDisable(GL_LINE_SMOOTH); glDisable(GL_BLEND)
    glFlush()
def reshape(w, h):
    glViewport(0, 0, w, h); glMatrixMode(GL_PROJECTION); glLoadIdentity()
    glOrtho(0.0, w, 0.0, h, -1.0, 1.0)
glutInit(sys.argv); glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB)
glutInitWindowSize(350, 350); glutCreateWindow(b"varray")
glClearColor(0.0, 0.0, 0.0, 0.0); glShadeModel(GL_SMOOTH)
glutDisplayFunc(display); glutReshapeFunc(reshape); glutMainLoop()
