"""Prints every input callback it gets (for the window tests, driven by xdotool); 'q' quits.
A right-button menu has entries Red (1) and Blue (2)."""
import sys

from OpenGL.GL import *
from OpenGL.GLUT import *


def p(*args):
    print(*args, flush=True)


def display():
    glClear(GL_COLOR_BUFFER_BIT)
    glutSwapBuffers()


def key(k, x, y):
    p("key", k, x, y, glutGetModifiers())
    if k == b"q":
        sys.exit(0)


def menu(value):
    p("menu", value)
    return 0


glutInit(sys.argv)
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB)
glutInitWindowSize(200, 150)
glutInitWindowPosition(0, 0)
glutCreateWindow(b"glemu-input-test")
glutDisplayFunc(display)
glutReshapeFunc(lambda w, h: p("reshape", w, h))
glutKeyboardFunc(key)
glutKeyboardUpFunc(lambda k, x, y: p("keyup", k))
glutSpecialFunc(lambda k, x, y: p("special", k, x, y, glutGetModifiers()))
glutSpecialUpFunc(lambda k, x, y: p("specialup", k))
glutMouseFunc(lambda b, s, x, y: p("mouse", b, s, x, y, glutGetModifiers()))
glutMotionFunc(lambda x, y: p("motion", x, y))
glutPassiveMotionFunc(lambda x, y: p("passive", x, y))
glutCreateMenu(menu)
glutAddMenuEntry(b"Red", 1)
glutAddMenuEntry(b"Blue", 2)
glutAttachMenu(GLUT_MIDDLE_BUTTON)
p("ready")
glutMainLoop()
