"""The Red Book's tess.c as a course-style GLUT program: display lists compiled in init from
the GLU tessellator (a rectangle with a triangular hole; a self-intersecting star whose
crossings the combine callback makes, coloured per vertex), called each frame under a turning
modelview, and a third polygon tessellated every frame in boundary-only mode.  Written for
PyOpenGL + freeglut; the tests run it unchanged on glemu (glemu run) and on Mesa."""
import sys

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

angle = 0.0
lists = 0


def colour_at(x, y):
    # affine in position: any triangulation interpolates it alike
    return (0.2 + x / 500.0, 0.9 - y / 300.0, 0.3 + (x + y) / 900.0)


def vertex(data):
    glColor3dv(data[3:6])
    glVertex3dv(data[:3])


def combine(coords, vertex_data, weights):
    xyz = (coords[0], coords[1], coords[2])
    if all(d is None or len(d) == 3 for d in vertex_data):
        return xyz
    rgb = [0.0, 0.0, 0.0]
    for d, w in zip(vertex_data, weights):
        if d is not None:
            for k in range(3):
                rgb[k] += w * d[3 + k]
    return xyz + tuple(rgb)


def new_tess(vertex_callback):
    tess = gluNewTess()
    gluTessCallback(tess, GLU_TESS_BEGIN, glBegin)
    gluTessCallback(tess, GLU_TESS_VERTEX, vertex_callback)
    gluTessCallback(tess, GLU_TESS_END, glEnd)
    gluTessCallback(tess, GLU_TESS_COMBINE, combine)
    return tess


def polygon(tess, contours, coloured):
    gluTessBeginPolygon(tess, None)
    for contour in contours:
        gluTessBeginContour(tess)
        for x, y in contour:
            data = (x, y, 0.0) + (colour_at(x, y) if coloured else ())
            gluTessVertex(tess, data[:3], data)
        gluTessEndContour(tess)
    gluTessEndPolygon(tess)


def init():
    global lists
    lists = glGenLists(2)
    tess = new_tess(glVertex3dv)
    glNewList(lists, GL_COMPILE)
    glColor3f(0.9, 0.6, 0.2)
    polygon(tess, [[(50, 50), (200, 50), (200, 200), (50, 200)],
                   [(75, 75), (125, 175), (175, 75)]], False)
    glEndList()
    gluDeleteTess(tess)
    tess = new_tess(vertex)
    gluTessProperty(tess, GLU_TESS_WINDING_RULE, GLU_TESS_WINDING_POSITIVE)
    glNewList(lists + 1, GL_COMPILE)
    glShadeModel(GL_SMOOTH)
    polygon(tess, [[(250, 50), (325, 200), (400, 50), (250, 150), (400, 150)]], True)
    glEndList()
    gluDeleteTess(tess)


def display():
    glClear(GL_COLOR_BUFFER_BIT)
    glPushMatrix()
    glTranslatef(225.0, 125.0, 0.0)
    glRotatef(angle, 0.0, 0.0, 1.0)
    glTranslatef(-225.0, -125.0, 0.0)
    glCallList(lists)
    glCallList(lists + 1)
    glPopMatrix()
    tess = new_tess(glVertex3dv)
    gluTessProperty(tess, GLU_TESS_BOUNDARY_ONLY, GL_TRUE)
    gluTessProperty(tess, GLU_TESS_WINDING_RULE, GLU_TESS_WINDING_NONZERO)
    glColor3f(1.0, 1.0, 1.0)
    polygon(tess, [[(20, 20), (120, 20), (120, 90)], [(60, 10), (100, 60), (20, 60)]], False)
    gluDeleteTess(tess)
    glutSwapBuffers()


def idle():
    global angle
    angle = (angle + 7.0) % 360.0
    glutPostRedisplay()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluOrtho2D(0.0, 450.0, 0.0, 250.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB)
glutInitWindowSize(225, 125)
glutCreateWindow(b"tess")
init()
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutIdleFunc(idle)
glutMainLoop()
