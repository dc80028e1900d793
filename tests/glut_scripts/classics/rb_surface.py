"""The Red Book's surface.c: a lit NURBS surface (4x4 control points, uniform knots) drawn
through gluNurbsSurface, filled, with its control polygon. Unchanged legacy code: compared with
PyOpenGL + freeglut on Mesa."""
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *
import sys
import numpy as np
ctlpoints = np.zeros((4, 4, 3), 'f')
theNurb = None
def init_surface():
    for u in range(4):
        for v in range(4):
            ctlpoints[u][v][0] = 2.0 * (u - 1.5)
            ctlpoints[u][v][1] = 2.0 * (v - 1.5)
            if (u == 1 or u == 2) and (v == 1 or v == 2):
                ctlpoints[u][v][2] = 3.0
            else:
                ctlpoints[u][v][2] = -3.0
def init():
    global theNurb
    glClearColor(0.0, 0.0, 0.0, 0.0)
    glMaterialfv(GL_FRONT, GL_DIFFUSE, [0.7, 0.7, 0.7, 1.0])
    glMaterialfv(GL_FRONT, GL_SPECULAR, [1.0, 1.0, 1.0, 1.0])
    glMaterialfv(GL_FRONT, GL_SHININESS, [100.0])
    glEnable(GL_LIGHTING); glEnable(GL_LIGHT0); glEnable(GL_DEPTH_TEST)
    glEnable(GL_AUTO_NORMAL); glEnable(GL_NORMALIZE)
    init_surface()
    theNurb = gluNewNurbsRenderer()
    gluNurbsProperty(theNurb, GLU_SAMPLING_TOLERANCE, 25.0)
    gluNurbsProperty(theNurb, GLU_DISPLAY_MODE, GLU_FILL)
def display():
    knots = [0.0, 0.0, 0.0, 0.0, 1.0, 1.0, 1.0, 1.0]
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glPushMatrix()
    glRotatef(330.0, 1.0, 0.0, 0.0)
    glScalef(0.5, 0.5, 0.5)
    gluBeginSurface(theNurb)
    gluNurbsSurface(theNurb, knots, knots, ctlpoints, GL_MAP2_VERTEX_3)
    gluEndSurface(theNurb)
    glPointSize(5.0)
    glDisable(GL_LIGHTING)
    glColor3f(1.0, 1.0, 0.0)
    glBegin(GL_POINTS)
    for i in range(4):
        for j in range(4):
            glVertex3f(*ctlpoints[i][j])
    glEnd()
    glEnable(GL_LIGHTING)
    glPopMatrix()
    glFlush()
def reshape(w, h):
    glViewport(0, 0, w, h); glMatrixMode(GL_PROJECTION); glLoadIdentity()
    gluPerspective(45.0, w / h, 3.0, 8.0)
    glMatrixMode(GL_MODELVIEW); glLoadIdentity(); glTranslatef(0.0, 0.0, -5.0)
glutInit(sys.argv); glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(400, 400); glutCreateWindow(b"surface")
init(); glutReshapeFunc(reshape); glutDisplayFunc(display); glutMainLoop()
