"""The Red Book's fog.c as Python ports write it: three-component materials and light position, GL_EXP fog. Unchanged legacy code: compared with PyOpenGL + freeglut on Mesa."""
from OpenGL.GL import *
from OpenGL.GLUT import *
import sys
def init():
    glEnable(GL_DEPTH_TEST)
    glLightfv(GL_LIGHT0, GL_POSITION, [0.5, 0.5, 3.0, 0.0])
    glEnable(GL_LIGHTING); glEnable(GL_LIGHT0)
    glMaterialfv(GL_FRONT, GL_AMBIENT, [0.1745, 0.01175, 0.01175])
    glMaterialfv(GL_FRONT, GL_DIFFUSE, [0.61424, 0.04136, 0.04136])
    glMaterialfv(GL_FRONT, GL_SPECULAR, [0.727811, 0.626959, 0.626959])
    glMaterialf(GL_FRONT, GL_SHININESS, 0.6 * 128.0)
    glEnable(GL_FOG)
    glFogi(GL_FOG_MODE, GL_EXP)
    glFogfv(GL_FOG_COLOR, [0.5, 0.5, 0.5, 1.0])
    glFogf(GL_FOG_DENSITY, 0.35)
    glHint(GL_FOG_HINT, GL_DONT_CARE)
    glFogf(GL_FOG_START, 1.0); glFogf(GL_FOG_END, 5.0)
    glClearColor(0.5, 0.5, 0.5, 1.0)
def render_sphere(x, y, z):
    glPushMatrix(); glTranslatef(x, y, z); glutSolidSphere(0.4, 16, 16); glPopMatrix()
def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    for i in range(5):
        render_sphere(-2.0 + i, -0.5, -1.0 - i)
    glFlush()
def reshape(w, h):
    glViewport(0, 0, w, h); glMatrixMode(GL_PROJECTION); glLoadIdentity()
    if w <= h: glOrtho(-2.5, 2.5, -2.5 * h / w, 2.5 * h / w, -10.0, 10.0)
    else: glOrtho(-2.5 * w / h, 2.5 * w / h, -2.5, 2.5, -10.0, 10.0)
    glMatrixMode(GL_MODELVIEW); glLoadIdentity()
glutInit(sys.argv); glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(500, 500); glutCreateWindow(b"fog")
init(); glutReshapeFunc(reshape); glutDisplayFunc(display); glutMainLoop()
