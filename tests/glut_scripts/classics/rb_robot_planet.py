"""The Red Book's robot.c and planet.c in one frame: nested push/rotate/translate/scale with wire cubes and spheres. Unchanged legacy code: compared with PyOpenGL + freeglut on Mesa."""
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *
import sys
shoulder, elbow, year, day = 30, 45, 60, 100
def display():
    glClear(GL_COLOR_BUFFER_BIT)
    glColor3f(1.0, 1.0, 1.0)
    glPushMatrix()
    glTranslatef(-2.0, 0.0, 0.0)
    glRotatef(shoulder, 0.0, 0.0, 1.0)
    glTranslatef(1.0, 0.0, 0.0)
    glPushMatrix(); glScalef(2.0, 0.4, 1.0); glutWireCube(1.0); glPopMatrix()
    glTranslatef(1.0, 0.0, 0.0); glRotatef(elbow, 0.0, 0.0, 1.0); glTranslatef(1.0, 0.0, 0.0)
    glPushMatrix(); glScalef(2.0, 0.4, 1.0); glutWireCube(1.0); glPopMatrix()
    glPopMatrix()
    glPushMatrix()
    glTranslatef(2.5, 1.0, 0.0)
    glutWireSphere(0.8, 20, 16)
    glRotatef(year, 0.0, 1.0, 0.0); glTranslatef(1.6, 0.0, 0.0); glRotatef(day, 0.0, 1.0, 0.0)
    glColor3f(0.3, 0.6, 1.0)
    glutWireSphere(0.2, 10, 8)
    glPopMatrix()
    glutSwapBuffers()
def reshape(w, h):
    glViewport(0, 0, w, h); glMatrixMode(GL_PROJECTION); glLoadIdentity()
    gluPerspective(65.0, w / h, 1.0, 20.0)
    glMatrixMode(GL_MODELVIEW); glLoadIdentity(); glTranslatef(0.0, 0.0, -6.0)
glutInit(sys.argv); glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB)
glutInitWindowSize(400, 300); glutCreateWindow(b"robot")
glClearColor(0, 0, 0, 0); glShadeModel(GL_FLAT)
glutDisplayFunc(display); glutReshapeFunc(reshape); glutMainLoop()
