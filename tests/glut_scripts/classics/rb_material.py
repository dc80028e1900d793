"""The Red Book's material.c: twelve spheres, each with its own ambient / diffuse / specular / shininess / emission. Unchanged legacy code: compared with PyOpenGL + freeglut on Mesa."""
from OpenGL.GL import *
from OpenGL.GLUT import *
import sys
def init():
    glClearColor(0.0, 0.1, 0.1, 0.0)
    glEnable(GL_DEPTH_TEST)
    glShadeModel(GL_SMOOTH)
    glLightfv(GL_LIGHT0, GL_AMBIENT, [0.0, 0.0, 0.0, 1.0])
    glLightfv(GL_LIGHT0, GL_DIFFUSE, [1.0, 1.0, 1.0, 1.0])
    glLightfv(GL_LIGHT0, GL_POSITION, [0.0, 3.0, 2.0, 0.0])
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, [0.4, 0.4, 0.4, 1.0])
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, 0)
    glEnable(GL_LIGHTING); glEnable(GL_LIGHT0)
def display():
    no_mat = [0.0, 0.0, 0.0, 1.0]; mat_ambient = [0.7, 0.7, 0.7, 1.0]
    mat_ambient_color = [0.8, 0.8, 0.2, 1.0]; mat_diffuse = [0.1, 0.5, 0.8, 1.0]
    mat_specular = [1.0, 1.0, 1.0, 1.0]; no_shininess = [0.0]; low_shininess = [5.0]
    high_shininess = [100.0]; mat_emission = [0.3, 0.2, 0.2, 0.0]
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    rows = [(mat_ambient if r == 1 else (mat_ambient_color if r == 2 else no_mat)) for r in range(3)]
    for r in range(3):
        for c in range(4):
            glPushMatrix()
            glTranslatef(-3.75 + 2.5 * c, 3.0 - 3.0 * r, 0.0)
            glMaterialfv(GL_FRONT, GL_AMBIENT, rows[r])
            glMaterialfv(GL_FRONT, GL_DIFFUSE, mat_diffuse)
            glMaterialfv(GL_FRONT, GL_SPECULAR, no_mat if c in (0, 3) else mat_specular)
            glMaterialfv(GL_FRONT, GL_SHININESS, [no_shininess, low_shininess, high_shininess, no_shininess][c])
            glMaterialfv(GL_FRONT, GL_EMISSION, mat_emission if c == 3 else no_mat)
            glutSolidSphere(1.0, 16, 16)
            glPopMatrix()
    glFlush()
def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION); glLoadIdentity()
    if w <= h * 2:
        glOrtho(-6.0, 6.0, -3.0 * (h * 2) / w, 3.0 * (h * 2) / w, -10.0, 10.0)
    else:
        glOrtho(-6.0 * w / (h * 2), 6.0 * w / (h * 2), -3.0, 3.0, -10.0, 10.0)
    glMatrixMode(GL_MODELVIEW); glLoadIdentity()
glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(600, 450)
glutCreateWindow(b"material")
init()
glutReshapeFunc(reshape); glutDisplayFunc(display)
glutMainLoop()
