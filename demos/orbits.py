"""A 2D planetary system driven by a GLUT timer: single-buffered, orthographic, transform
hierarchy with glPushMatrix/glPopMatrix, display lists for the bodies and the orbits, a
seeded random star field, special keys and a pop-up menu.

    Up / Down     faster / slower          right mouse button  menu (colours, trails)
    +  /  -       zoom                     q, Esc              quit

Runs unchanged on PyOpenGL + freeglut, or on glemu:  glemu run demos/orbits.py
"""
import math
import random
import sys

from OpenGL.GL import *
from OpenGL.GLUT import *

TICK_MS = 16
ticks = 0
step = 1.0
zoom = 1.0
palette = 0
show_orbits = True
disc = orbit = stars = 0
PALETTES = (
    ((1.0, 0.85, 0.2), (0.3, 0.6, 1.0), (0.8, 0.8, 0.8)),
    ((1.0, 0.4, 0.1), (0.4, 1.0, 0.5), (1.0, 0.6, 0.9)),
)
MENU_WARM, MENU_COOL, MENU_ORBITS = 1, 2, 3


def circle_list(filled, segments=48):
    name = glGenLists(1)
    glNewList(name, GL_COMPILE)
    glBegin(GL_TRIANGLE_FAN if filled else GL_LINE_LOOP)
    if filled:
        glVertex2f(0.0, 0.0)
    for i in range(segments + (1 if filled else 0)):
        a = 2.0 * math.pi * i / segments
        glVertex2f(math.cos(a), math.sin(a))
    glEnd()
    glEndList()
    return name


def star_list(count=120):
    name = glGenLists(1)
    glNewList(name, GL_COMPILE)
    glBegin(GL_POINTS)
    for _ in range(count):
        shade = random.uniform(0.4, 1.0)
        glColor3f(shade, shade, shade)
        glVertex2f(random.uniform(-1.6, 1.6), random.uniform(-1.2, 1.2))
    glEnd()
    glEndList()
    return name


def init():
    global disc, orbit, stars
    glClearColor(0.0, 0.0, 0.05, 1.0)
    glPointSize(2.0)
    disc = circle_list(True)
    orbit = circle_list(False, 96)
    stars = star_list()


def display():
    sun, planet, moon = PALETTES[palette]
    t = ticks * step
    glClear(GL_COLOR_BUFFER_BIT)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glCallList(stars)
    glScalef(zoom, zoom, 1.0)
    if show_orbits:
        glColor3f(0.25, 0.25, 0.35)
        glPushMatrix()
        glScalef(0.75, 0.75, 1.0)
        glCallList(orbit)
        glPopMatrix()
    glColor3f(*sun)
    glPushMatrix()
    glScalef(0.18, 0.18, 1.0)
    glCallList(disc)
    glPopMatrix()
    glPushMatrix()
    glRotatef(t * 2.0, 0.0, 0.0, 1.0)
    glTranslatef(0.75, 0.0, 0.0)
    glColor3f(*planet)
    glPushMatrix()
    glScalef(0.08, 0.08, 1.0)
    glCallList(disc)
    glPopMatrix()
    glRotatef(t * 7.0, 0.0, 0.0, 1.0)
    glTranslatef(0.16, 0.0, 0.0)
    glColor3f(*moon)
    glScalef(0.03, 0.03, 1.0)
    glCallList(disc)
    glPopMatrix()
    glFlush()


def reshape(width, height):
    glViewport(0, 0, width, height)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    aspect = width / max(height, 1)
    glOrtho(-aspect, aspect, -1.0, 1.0, -1.0, 1.0)
    glMatrixMode(GL_MODELVIEW)


def tick(value):
    global ticks
    ticks += 1
    glutPostRedisplay()
    glutTimerFunc(TICK_MS, tick, value + 1)


def special(key, x, y):
    global step
    if key == GLUT_KEY_UP:
        step *= 2.0
    elif key == GLUT_KEY_DOWN:
        step /= 2.0
    glutPostRedisplay()


def keyboard(key, x, y):
    global zoom
    if key in (b"q", b"\x1b"):
        sys.exit(0)
    elif key == b"+":
        zoom *= 1.25
    elif key == b"-":
        zoom /= 1.25
    glutPostRedisplay()


def menu(value):
    global palette, show_orbits
    if value == MENU_WARM:
        palette = 1
    elif value == MENU_COOL:
        palette = 0
    elif value == MENU_ORBITS:
        show_orbits = not show_orbits
    glutPostRedisplay()
    return 0


def main():
    glutInit(sys.argv)
    glutInitDisplayMode(GLUT_RGB | GLUT_SINGLE)
    glutInitWindowSize(300, 225)
    glutCreateWindow(b"Orbits")
    init()
    glutDisplayFunc(display)
    glutReshapeFunc(reshape)
    glutKeyboardFunc(keyboard)
    glutSpecialFunc(special)
    colours = glutCreateMenu(menu)
    glutAddMenuEntry(b"Warm", MENU_WARM)
    glutAddMenuEntry(b"Cool", MENU_COOL)
    glutCreateMenu(menu)
    glutAddSubMenu(b"Colours", colours)
    glutAddMenuEntry(b"Toggle orbits", MENU_ORBITS)
    glutAttachMenu(GLUT_RIGHT_BUTTON)
    glutTimerFunc(TICK_MS, tick, 0)
    glutMainLoop()


if __name__ == "__main__":
    main()
