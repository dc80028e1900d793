"""A course-style GLUT program with many small objects per frame: a grid of glutSolidCubes and
glutSolidSpheres, each under its own glPushMatrix / glTranslatef / glRotatef / glPopMatrix and
glMaterial, display-list "trees" called under their own matrices, a 1D-textured contour-lined
torus (the Red Book's texgen idea) and a bitmap-text HUD.  Written for PyOpenGL + freeglut; the
tests run it unchanged on glemu (glemu run) and on Mesa."""
import sys

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

angle = 0.0
tree = 0
stripes = 0


def make_tree():
    lst = glGenLists(1)
    glNewList(lst, GL_COMPILE)
    glMaterialfv(GL_FRONT, GL_DIFFUSE, (0.45, 0.3, 0.1, 1.0))
    glBegin(GL_QUADS)  # the trunk: a box
    for n, quad in (((0, 0, 1), ((-1, 0, 1), (1, 0, 1), (1, 4, 1), (-1, 4, 1))),
                    ((1, 0, 0), ((1, 0, 1), (1, 0, -1), (1, 4, -1), (1, 4, 1))),
                    ((-1, 0, 0), ((-1, 0, -1), (-1, 0, 1), (-1, 4, 1), (-1, 4, -1)))):
        glNormal3f(*n)
        for v in quad:
            glVertex3f(*v)
    glEnd()
    glEndList()
    return lst


def init():
    global tree, stripes
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glLightfv(GL_LIGHT0, GL_POSITION, (1.0, 2.0, 3.0, 0.0))
    glMaterialfv(GL_FRONT, GL_SPECULAR, (0.5, 0.5, 0.5, 1.0))
    glMaterialf(GL_FRONT, GL_SHININESS, 40.0)
    tree = make_tree()
    stripes = glGenTextures(1)
    glBindTexture(GL_TEXTURE_1D, stripes)
    texels = []
    for i in range(32):
        texels += [255, 60, 60] if i < 5 else [240, 240, 240]
    glTexImage1D(GL_TEXTURE_1D, 0, GL_RGB, 32, 0, GL_RGB, GL_UNSIGNED_BYTE, bytes(texels))
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, GL_LINEAR)
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MAG_FILTER, GL_LINEAR)
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR)
    glTexGenfv(GL_S, GL_OBJECT_PLANE, (0.0, 2.0, 2.0, 0.0))


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(50.0, w / float(h or 1), 1.0, 30.0)
    glMatrixMode(GL_MODELVIEW)


def display():
    glClearColor(0.1, 0.12, 0.2, 1.0)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glLoadIdentity()
    gluLookAt(0.0, 6.0, 12.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0)
    glRotatef(angle, 0.0, 1.0, 0.0)
    for i in range(8):
        for j in range(8):
            glPushMatrix()
            glTranslatef(-7.0 + 2.0 * i, 0.0, -7.0 + 2.0 * j)
            glRotatef(angle * 2.0 + 11.0 * (i + j), 1.0, 1.0, 0.0)
            glMaterialfv(GL_FRONT, GL_DIFFUSE, (0.2 + 0.1 * i, 0.9 - 0.1 * j, 0.4, 1.0))
            if (i + j) % 2:
                glutSolidCube(0.8)
            else:
                glutSolidSphere(0.45, 10, 8)
            glPopMatrix()
    for k in range(6):
        glPushMatrix()
        glTranslatef(-6.0 + 2.4 * k, 0.0, 8.5)
        glScalef(0.15, 0.3, 0.15)
        glCallList(tree)
        glPopMatrix()
    glEnable(GL_TEXTURE_1D)
    glEnable(GL_TEXTURE_GEN_S)
    glMaterialfv(GL_FRONT, GL_DIFFUSE, (1.0, 1.0, 1.0, 1.0))
    glPushMatrix()
    glTranslatef(0.0, 2.5, 0.0)
    glutSolidTorus(0.4, 1.2, 12, 24)
    glPopMatrix()
    glDisable(GL_TEXTURE_GEN_S)
    glDisable(GL_TEXTURE_1D)
    glDisable(GL_LIGHTING)
    glMatrixMode(GL_PROJECTION)
    glPushMatrix()
    glLoadIdentity()
    gluOrtho2D(0, 200, 0, 150)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glColor3f(1.0, 1.0, 0.3)
    glRasterPos2i(6, 136)
    for ch in "objects: %d" % (8 * 8 + 6 + 1):
        glutBitmapCharacter(GLUT_BITMAP_8_BY_13, ord(ch))
    glMatrixMode(GL_PROJECTION)
    glPopMatrix()
    glMatrixMode(GL_MODELVIEW)
    glEnable(GL_LIGHTING)
    glutSwapBuffers()


def idle():
    global angle
    angle += 3.0
    glutPostRedisplay()


def keyboard(key, x, y):
    if key == b"\x1b":
        sys.exit(0)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(200, 150)
glutCreateWindow(b"many objects")
init()
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutIdleFunc(idle)
glutKeyboardFunc(keyboard)
glutMainLoop()
