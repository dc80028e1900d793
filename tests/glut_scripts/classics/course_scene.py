"""A course assignment: a lit table scene (point light with attenuation, a spot light), GLUT solids, gluLookAt. Unchanged legacy code: compared with PyOpenGL + freeglut on Mesa."""
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *
import sys, math
angle = 35.0
def init():
    glClearColor(0.2, 0.2, 0.3, 1.0)
    glEnable(GL_DEPTH_TEST); glEnable(GL_LIGHTING); glEnable(GL_LIGHT0); glEnable(GL_LIGHT1)
    glEnable(GL_NORMALIZE)
    glLightfv(GL_LIGHT0, GL_POSITION, [4.0, 6.0, 3.0, 1.0])
    glLightfv(GL_LIGHT0, GL_DIFFUSE, [0.9, 0.9, 0.8, 1.0])
    glLightfv(GL_LIGHT0, GL_SPECULAR, [1.0, 1.0, 1.0, 1.0])
    glLightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, 0.01)
    glLightfv(GL_LIGHT1, GL_DIFFUSE, [0.3, 0.3, 1.0, 1.0])
    glLightfv(GL_LIGHT1, GL_POSITION, [-3.0, 4.0, 0.0, 1.0])
    glLightfv(GL_LIGHT1, GL_SPOT_DIRECTION, [1.0, -1.0, 0.0])
    glLightf(GL_LIGHT1, GL_SPOT_CUTOFF, 30.0); glLightf(GL_LIGHT1, GL_SPOT_EXPONENT, 8.0)
    glColorMaterial(GL_FRONT, GL_AMBIENT_AND_DIFFUSE); glEnable(GL_COLOR_MATERIAL)
    glMaterialfv(GL_FRONT, GL_SPECULAR, [0.5, 0.5, 0.5, 1.0]); glMateriali(GL_FRONT, GL_SHININESS, 40)
def table():
    glColor3f(0.55, 0.35, 0.2)
    glPushMatrix(); glTranslatef(0, 1.0, 0); glScalef(4.0, 0.2, 2.5); glutSolidCube(1.0); glPopMatrix()
    for x in (-1.8, 1.8):
        for z in (-1.1, 1.1):
            glPushMatrix(); glTranslatef(x, 0.45, z); glScalef(0.2, 0.9, 0.2); glutSolidCube(1.0); glPopMatrix()
def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glLoadIdentity()
    gluLookAt(6.0 * math.sin(math.radians(angle)), 4.0, 6.0 * math.cos(math.radians(angle)), 0, 1, 0, 0, 1, 0)
    glLightfv(GL_LIGHT0, GL_POSITION, [4.0, 6.0, 3.0, 1.0])
    glLightfv(GL_LIGHT1, GL_POSITION, [-3.0, 4.0, 0.0, 1.0])
    glLightfv(GL_LIGHT1, GL_SPOT_DIRECTION, [1.0, -1.0, 0.0])
    glColor3f(0.4, 0.6, 0.4)
    glBegin(GL_QUADS); glNormal3f(0, 1, 0)
    for i in range(-5, 5):
        for j in range(-5, 5):
            glVertex3f(i, 0, j); glVertex3f(i, 0, j + 1); glVertex3f(i + 1, 0, j + 1); glVertex3f(i + 1, 0, j)
    glEnd()
    table()
    glPushMatrix(); glTranslatef(-1.0, 1.45, 0.3); glColor3f(0.8, 0.1, 0.1); glutSolidTeapot(0.35); glPopMatrix()
    glPushMatrix(); glTranslatef(0.8, 1.4, -0.4); glColor3f(0.1, 0.7, 0.9); glutSolidSphere(0.3, 20, 20); glPopMatrix()
    glPushMatrix(); glTranslatef(1.5, 1.1, 0.6); glRotatef(-90, 1, 0, 0); glColor3f(0.9, 0.8, 0.1); glutSolidCone(0.25, 0.7, 16, 4); glPopMatrix()
    glPushMatrix(); glTranslatef(0.0, 1.35, 0.8); glRotatef(30, 0, 1, 0); glColor3f(0.6, 0.2, 0.8); glutSolidTorus(0.08, 0.2, 10, 20); glPopMatrix()
    glPushMatrix(); glTranslatef(-0.3, 1.5, -0.7); glScalef(0.3, 0.3, 0.3); glColor3f(0.9, 0.5, 0.1); glutSolidDodecahedron(); glPopMatrix()
    glPushMatrix(); glTranslatef(-1.6, 1.4, -0.6); glScalef(0.3, 0.3, 0.3); glColor3f(0.3, 0.9, 0.3); glutSolidIcosahedron(); glPopMatrix()
    glutSwapBuffers()
def reshape(w, h):
    glViewport(0, 0, w, h); glMatrixMode(GL_PROJECTION); glLoadIdentity()
    gluPerspective(50.0, w / max(h, 1), 0.5, 50.0); glMatrixMode(GL_MODELVIEW)
def keyboard(key, x, y):
    global angle
    if key == b'a': angle += 5
    elif key == b'q': sys.exit(0)
    glutPostRedisplay()
glutInit(sys.argv); glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(480, 360); glutCreateWindow(b"scene")
init(); glutDisplayFunc(display); glutReshapeFunc(reshape); glutKeyboardFunc(keyboard); glutMainLoop()
