"""The Red Book's bezcurve.c, texturesurf.c and bezsurf.c: glMap1f / glEvalCoord1f with control points, a textured glEvalMesh2, a wire grid of glEvalCoord2f. Unchanged legacy code: compared with PyOpenGL + freeglut on Mesa."""
from OpenGL.GL import *
from OpenGL.GLUT import *
import math
import sys
import numpy as np
ctrl1 = np.array([[-4.0, -4.0, 0.0], [-2.0, 4.0, 0.0], [2.0, -4.0, 0.0], [4.0, 4.0, 0.0]], 'f')
grid = np.array([[[-1.5, -1.5, 4.0], [-0.5, -1.5, 2.0], [0.5, -1.5, -1.0], [1.5, -1.5, 2.0]],
                 [[-1.5, -0.5, 1.0], [-0.5, -0.5, 3.0], [0.5, -0.5, 0.0], [1.5, -0.5, -1.0]],
                 [[-1.5, 0.5, 4.0], [-0.5, 0.5, 0.0], [0.5, 0.5, 3.0], [1.5, 0.5, 4.0]],
                 [[-1.5, 1.5, -2.0], [-0.5, 1.5, -2.0], [0.5, 1.5, 0.0], [1.5, 1.5, -1.0]]], 'f')
texpts = np.array([[[0.0, 0.0], [0.0, 1.0]], [[1.0, 0.0], [1.0, 1.0]]], 'f')
def init():
    glClearColor(0.0, 0.0, 0.0, 0.0); glShadeModel(GL_FLAT)
    glMap1f(GL_MAP1_VERTEX_3, 0.0, 1.0, ctrl1)
    glEnable(GL_MAP1_VERTEX_3)
    glMap2f(GL_MAP2_VERTEX_3, 0, 1, 0, 1, grid)
    glMap2f(GL_MAP2_TEXTURE_COORD_2, 0, 1, 0, 1, texpts)
    glEnable(GL_MAP2_TEXTURE_COORD_2); glEnable(GL_MAP2_VERTEX_3)
    img = bytearray()
    for i in range(64):
        for j in range(64):
            img += bytes((int(127 * (1 + math.sin(i / 5.0))), int(127 * (1 + math.cos(j / 7.0))), 128))
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
    glTexEnvf(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_DECAL)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT); glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST); glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST)
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 64, 64, 0, GL_RGB, GL_UNSIGNED_BYTE, bytes(img))
    glEnable(GL_DEPTH_TEST)
def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glMatrixMode(GL_PROJECTION); glLoadIdentity(); glOrtho(-5.0, 5.0, -5.0, 5.0, -5.0, 5.0)
    glMatrixMode(GL_MODELVIEW); glLoadIdentity()
    glColor3f(1.0, 1.0, 1.0)
    glBegin(GL_LINE_STRIP)
    for i in range(31): glEvalCoord1f(i / 30.0)
    glEnd()
    glPointSize(5.0); glColor3f(1.0, 1.0, 0.0)
    glBegin(GL_POINTS)
    for p in ctrl1: glVertex3fv(p)
    glEnd()
    glPushMatrix(); glTranslatef(2.0, 1.5, 0); glRotatef(60.0, 1.0, 1.0, 1.0); glScalef(0.8, 0.8, 0.8)
    glEnable(GL_TEXTURE_2D)
    glMapGrid2f(20, 0.0, 1.0, 20, 0.0, 1.0)
    glEvalMesh2(GL_FILL, 0, 20, 0, 20)
    glDisable(GL_TEXTURE_2D)
    glPopMatrix()
    glPushMatrix(); glTranslatef(-2.5, -2.5, 0); glRotatef(85.0, 1.0, 1.0, 1.0); glScalef(0.6, 0.6, 0.6)
    glColor3f(0.3, 1.0, 0.6)
    for j in range(9):
        glBegin(GL_LINE_STRIP)
        for i in range(31): glEvalCoord2f(i / 30.0, j / 8.0)
        glEnd()
        glBegin(GL_LINE_STRIP)
        for i in range(31): glEvalCoord2f(j / 8.0, i / 30.0)
        glEnd()
    glPopMatrix()
    glFlush()
glutInit(sys.argv); glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(300, 300); glutCreateWindow(b"bezier")
init(); glutDisplayFunc(display); glutMainLoop()
