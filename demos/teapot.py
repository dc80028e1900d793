"""A lit, spinning teapot - course code as it was written for PyOpenGL + GLUT, unchanged.

    python demos/teapot.py                      # with PyOpenGL + freeglut, where they work
    glemu run demos/teapot.py                   # the same script on glemu, in a window
    glemu run --headless --snapshot teapot.png demos/teapot.py
"""
import sys

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

angle = 0.0


def init():
    glClearColor(0.1, 0.1, 0.15, 1.0)
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glEnable(GL_LIGHT1)
    glEnable(GL_NORMALIZE)
    glShadeModel(GL_SMOOTH)
    glLightfv(GL_LIGHT0, GL_POSITION, (4.0, 4.0, 6.0, 1.0))
    glLightfv(GL_LIGHT0, GL_DIFFUSE, (1.0, 0.95, 0.9, 1.0))
    glLightfv(GL_LIGHT0, GL_SPECULAR, (1.0, 1.0, 1.0, 1.0))
    glLightfv(GL_LIGHT1, GL_POSITION, (-3.0, 1.0, 2.0, 0.0))
    glLightfv(GL_LIGHT1, GL_DIFFUSE, (0.2, 0.25, 0.4, 1.0))
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, (0.15, 0.15, 0.15, 1.0))
    glMaterialfv(GL_FRONT, GL_AMBIENT, (0.25, 0.15, 0.05, 1.0))
    glMaterialfv(GL_FRONT, GL_DIFFUSE, (0.8, 0.5, 0.2, 1.0))
    glMaterialfv(GL_FRONT, GL_SPECULAR, (0.9, 0.9, 0.8, 1.0))
    glMaterialf(GL_FRONT, GL_SHININESS, 60.0)


def reshape(width, height):
    glViewport(0, 0, width, height)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(40.0, width / float(height or 1), 1.0, 50.0)
    glMatrixMode(GL_MODELVIEW)


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glLoadIdentity()
    gluLookAt(0.0, 2.0, 6.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0)
    glRotatef(angle, 0.0, 1.0, 0.0)
    glutSolidTeapot(1.3)
    glutSwapBuffers()


def idle():
    global angle
    angle = (angle + 1.0) % 360.0
    glutPostRedisplay()


def keyboard(key, x, y):
    if key in (b"q", b"\x1b"):
        sys.exit(0)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(480, 360)
glutCreateWindow(b"glemu teapot")
init()
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutIdleFunc(idle)
glutKeyboardFunc(keyboard)
glutMainLoop()
