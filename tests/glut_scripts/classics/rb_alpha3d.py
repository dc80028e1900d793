"""The Red Book's alpha3D.c: an opaque sphere and a translucent cube (depth mask off, additive blend) from display lists. Unchanged legacy code: compared with PyOpenGL + freeglut on Mesa."""
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *
import sys
sphere = cube = 0
def init():
    global sphere, cube
    glMaterialfv(GL_FRONT, GL_SPECULAR, [1.0, 1.0, 1.0, 0.15])
    glMaterialfv(GL_FRONT, GL_SHININESS, [100.0])
    glLightfv(GL_LIGHT0, GL_POSITION, [0.5, 0.5, 1.0, 0.0])
    glEnable(GL_LIGHTING); glEnable(GL_LIGHT0); glEnable(GL_DEPTH_TEST)
    sphere = glGenLists(1)
    glNewList(sphere, GL_COMPILE); glutSolidSphere(0.4, 16, 16); glEndList()
    cube = glGenLists(1)
    glNewList(cube, GL_COMPILE); glutSolidCube(0.6); glEndList()
def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glPushMatrix()
    glTranslatef(-0.15, -0.15, 0.0)
    glMaterialfv(GL_FRONT, GL_EMISSION, [0.0, 0.0, 0.0, 1.0])
    glMaterialfv(GL_FRONT, GL_DIFFUSE, [0.30, 0.30, 0.30, 1.0])
    glCallList(sphere)
    glPopMatrix()
    glPushMatrix()
    glTranslatef(0.15, 0.15, 0.2)
    glRotatef(15.0, 1.0, 1.0, 0.0); glRotatef(30.0, 0.0, 1.0, 0.0)
    glMaterialfv(GL_FRONT, GL_EMISSION, [0.0, 0.3, 0.3, 0.6])
    glMaterialfv(GL_FRONT, GL_DIFFUSE, [0.6, 0.6, 0.6, 0.3])
    glEnable(GL_BLEND); glDepthMask(GL_FALSE)
    glBlendFunc(GL_SRC_ALPHA, GL_ONE)
    glCallList(cube)
    glDepthMask(GL_TRUE); glDisable(GL_BLEND)
    glPopMatrix()
    glutSwapBuffers()
def reshape(w, h):
    glViewport(0, 0, w, h); glMatrixMode(GL_PROJECTION); glLoadIdentity()
    if w <= h: glOrtho(-1.5, 1.5, -1.5 * h / w, 1.5 * h / w, -10.0, 10.0)
    else: glOrtho(-1.5 * w / h, 1.5 * w / h, -1.5, 1.5, -10.0, 10.0)
    glMatrixMode(GL_MODELVIEW); glLoadIdentity()
glutInit(sys.argv); glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(500, 500); glutCreateWindow(b"alpha3D")
init(); glutReshapeFunc(reshape); glutDisplayFunc(display); glutMainLoop()
