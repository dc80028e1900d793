"""A lit, spinning cube: the classic first-week GLUT program.

Double-buffered with a depth buffer, one light, materials, a display list for the cube, an
idle function that turns it by elapsed time, and keyboard control:

    l  lighting on/off        space  pause / resume
    s  smooth / flat shading  q, Esc quit

Runs unchanged on PyOpenGL + freeglut, or on glemu:  glemu run demos/spinning_cube.py
"""
import sys
import time

from OpenGL.GL import *
from OpenGL.GLUT import *

WIDTH, HEIGHT = 320, 240
cube_list = 0
angle = 0.0
speed = 90.0          # degrees per second
paused = False
lighting = True
smooth = True
last_time = None

FACES = (
    ((0, 0, 1), ((-1, -1, 1), (1, -1, 1), (1, 1, 1), (-1, 1, 1))),
    ((0, 0, -1), ((1, -1, -1), (-1, -1, -1), (-1, 1, -1), (1, 1, -1))),
    ((1, 0, 0), ((1, -1, 1), (1, -1, -1), (1, 1, -1), (1, 1, 1))),
    ((-1, 0, 0), ((-1, -1, -1), (-1, -1, 1), (-1, 1, 1), (-1, 1, -1))),
    ((0, 1, 0), ((-1, 1, 1), (1, 1, 1), (1, 1, -1), (-1, 1, -1))),
    ((0, -1, 0), ((-1, -1, -1), (1, -1, -1), (1, -1, 1), (-1, -1, 1))),
)
COLORS = ((0.9, 0.2, 0.2), (0.2, 0.9, 0.2), (0.2, 0.3, 0.9),
          (0.9, 0.9, 0.2), (0.9, 0.3, 0.9), (0.2, 0.9, 0.9))


def make_cube():
    """Compile the cube into a display list: six coloured quads with face normals."""
    name = glGenLists(1)
    glNewList(name, GL_COMPILE)
    glBegin(GL_QUADS)
    for (normal, corners), color in zip(FACES, COLORS):
        glColor3f(*color)
        glNormal3f(*normal)
        for corner in corners:
            glVertex3f(*corner)
    glEnd()
    glEndList()
    return name


def init():
    global cube_list
    glClearColor(0.1, 0.1, 0.15, 1.0)
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_LIGHT0)
    glLightfv(GL_LIGHT0, GL_POSITION, (2.0, 3.0, 4.0, 0.0))
    glLightfv(GL_LIGHT0, GL_DIFFUSE, (1.0, 1.0, 1.0, 1.0))
    glLightfv(GL_LIGHT0, GL_SPECULAR, (0.6, 0.6, 0.6, 1.0))
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, (0.25, 0.25, 0.25, 1.0))
    glEnable(GL_COLOR_MATERIAL)
    glColorMaterial(GL_FRONT, GL_AMBIENT_AND_DIFFUSE)
    glMaterialfv(GL_FRONT, GL_SPECULAR, (0.5, 0.5, 0.5, 1.0))
    glMaterialf(GL_FRONT, GL_SHININESS, 32.0)
    cube_list = make_cube()


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    if lighting:
        glEnable(GL_LIGHTING)
    else:
        glDisable(GL_LIGHTING)
    glShadeModel(GL_SMOOTH if smooth else GL_FLAT)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glTranslatef(0.0, 0.0, -6.0)
    glRotatef(25.0, 1.0, 0.0, 0.0)
    glRotatef(angle, 0.0, 1.0, 0.0)
    glCallList(cube_list)
    glutSwapBuffers()


def reshape(width, height):
    height = max(height, 1)
    glViewport(0, 0, width, height)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    aspect = width / height
    glFrustum(-0.5 * aspect, 0.5 * aspect, -0.5, 0.5, 1.0, 20.0)
    glMatrixMode(GL_MODELVIEW)


def idle():
    global angle, last_time
    now = time.time()
    if last_time is None:
        last_time = now
    if not paused:
        angle = (angle + speed * (now - last_time)) % 360.0
    last_time = now
    glutPostRedisplay()


def keyboard(key, x, y):
    global lighting, paused, smooth
    if key in (b"q", b"\x1b"):
        sys.exit(0)
    elif key == b"l":
        lighting = not lighting
    elif key == b"s":
        smooth = not smooth
    elif key == b" ":
        paused = not paused
    glutPostRedisplay()


def main():
    glutInit(sys.argv)
    glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE | GLUT_DEPTH)
    glutInitWindowSize(WIDTH, HEIGHT)
    glutInitWindowPosition(100, 100)
    glutCreateWindow(b"Spinning cube")
    init()
    glutDisplayFunc(display)
    glutReshapeFunc(reshape)
    glutKeyboardFunc(keyboard)
    glutIdleFunc(idle)
    glutMainLoop()


if __name__ == "__main__":
    main()
