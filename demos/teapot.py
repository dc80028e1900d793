"""The Utah teapot under two coloured lights, with gluPerspective / gluLookAt, rotated with
the arrow keys and the mouse (drag), wireframe with 'w'.  Uses GLU and freeglut's
glutSolidTeapot.

Runs unchanged on PyOpenGL + freeglut, or on glemu:  glemu run demos/teapot.py
"""
import sys

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

yaw, pitch = 30.0, 20.0
wire = False
drag = None


def init():
    glClearColor(0.05, 0.05, 0.08, 1.0)
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glEnable(GL_LIGHT1)
    glEnable(GL_NORMALIZE)
    glLightfv(GL_LIGHT0, GL_POSITION, (3.0, 4.0, 5.0, 1.0))
    glLightfv(GL_LIGHT0, GL_DIFFUSE, (1.0, 0.9, 0.8, 1.0))
    glLightfv(GL_LIGHT0, GL_SPECULAR, (1.0, 1.0, 1.0, 1.0))
    glLightfv(GL_LIGHT1, GL_POSITION, (-4.0, 1.0, -2.0, 1.0))
    glLightfv(GL_LIGHT1, GL_DIFFUSE, (0.2, 0.3, 0.7, 1.0))
    glMaterialfv(GL_FRONT, GL_AMBIENT, (0.2, 0.1, 0.05, 1.0))
    glMaterialfv(GL_FRONT, GL_DIFFUSE, (0.8, 0.5, 0.2, 1.0))
    glMaterialfv(GL_FRONT, GL_SPECULAR, (0.9, 0.9, 0.9, 1.0))
    glMaterialf(GL_FRONT, GL_SHININESS, 60.0)


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    gluLookAt(0.0, 1.0, 5.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0)
    glRotatef(pitch, 1.0, 0.0, 0.0)
    glRotatef(yaw, 0.0, 1.0, 0.0)
    if wire:
        glutWireTeapot(1.2)
    else:
        glutSolidTeapot(1.2)
    glutSwapBuffers()


def reshape(width, height):
    glViewport(0, 0, width, height)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(40.0, width / max(height, 1), 1.0, 20.0)
    glMatrixMode(GL_MODELVIEW)


def special(key, x, y):
    global yaw, pitch
    if key == GLUT_KEY_LEFT:
        yaw -= 10.0
    elif key == GLUT_KEY_RIGHT:
        yaw += 10.0
    elif key == GLUT_KEY_UP:
        pitch -= 10.0
    elif key == GLUT_KEY_DOWN:
        pitch += 10.0
    glutPostRedisplay()


def keyboard(key, x, y):
    global wire
    if key in (b"q", b"\x1b"):
        sys.exit(0)
    if key == b"w":
        wire = not wire
        glutPostRedisplay()


def mouse(button, state, x, y):
    global drag
    drag = (x, y) if button == GLUT_LEFT_BUTTON and state == GLUT_DOWN else None


def motion(x, y):
    global yaw, pitch, drag
    if drag is not None:
        yaw += (x - drag[0]) * 0.5
        pitch += (y - drag[1]) * 0.5
        drag = (x, y)
        glutPostRedisplay()


def main():
    glutInit(sys.argv)
    glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE | GLUT_DEPTH)
    glutInitWindowSize(256, 256)
    glutCreateWindow(b"Teapot")
    init()
    glutDisplayFunc(display)
    glutReshapeFunc(reshape)
    glutSpecialFunc(special)
    glutKeyboardFunc(keyboard)
    glutMouseFunc(mouse)
    glutMotionFunc(motion)
    glutMainLoop()


if __name__ == "__main__":
    main()
