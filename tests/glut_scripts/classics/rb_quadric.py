"""The Red Book's quadric.c: gluSphere / gluCylinder / gluDisk / gluPartialDisk in fill, line and silhouette styles, smooth and flat normals, in display lists. Unchanged legacy code: compared with PyOpenGL + freeglut on Mesa."""
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *
import sys
start = 0
def init():
    global start
    mat_ambient = [0.5, 0.5, 0.5, 1.0]; mat_specular = [1.0, 1.0, 1.0, 1.0]
    glClearColor(0, 0, 0, 0)
    glMaterialfv(GL_FRONT, GL_AMBIENT, mat_ambient)
    glMaterialfv(GL_FRONT, GL_SPECULAR, mat_specular)
    glMaterialfv(GL_FRONT, GL_SHININESS, [50.0])
    glLightfv(GL_LIGHT0, GL_POSITION, [1.0, 1.0, 1.0, 0.0])
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, [0.5, 0.5, 0.5, 1.0])
    glEnable(GL_LIGHTING); glEnable(GL_LIGHT0); glEnable(GL_DEPTH_TEST)
    start = glGenLists(4)
    q = gluNewQuadric()
    gluQuadricDrawStyle(q, GLU_FILL); gluQuadricNormals(q, GLU_SMOOTH)
    glNewList(start, GL_COMPILE); gluSphere(q, 0.75, 15, 10); glEndList()
    gluQuadricDrawStyle(q, GLU_FILL); gluQuadricNormals(q, GLU_FLAT)
    glNewList(start + 1, GL_COMPILE); gluCylinder(q, 0.5, 0.3, 1.0, 15, 5); glEndList()
    gluQuadricDrawStyle(q, GLU_LINE); gluQuadricNormals(q, GLU_NONE)
    glNewList(start + 2, GL_COMPILE); gluDisk(q, 0.25, 1.0, 20, 4); glEndList()
    gluQuadricDrawStyle(q, GLU_SILHOUETTE); gluQuadricNormals(q, GLU_NONE)
    glNewList(start + 3, GL_COMPILE); gluPartialDisk(q, 0.0, 1.0, 20, 4, 0.0, 225.0); glEndList()
def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glPushMatrix()
    glEnable(GL_LIGHTING); glShadeModel(GL_SMOOTH)
    glTranslatef(-1.0, -1.0, 0.0); glCallList(start)
    glShadeModel(GL_FLAT)
    glTranslatef(0.0, 2.0, 0.0)
    glPushMatrix(); glRotatef(300.0, 1.0, 0.0, 0.0); glCallList(start + 1); glPopMatrix()
    glDisable(GL_LIGHTING)
    glColor3f(0.0, 1.0, 1.0)
    glTranslatef(2.0, -2.0, 0.0); glCallList(start + 2)
    glColor3f(1.0, 1.0, 0.0)
    glTranslatef(0.0, 2.0, 0.0); glCallList(start + 3)
    glPopMatrix()
    glFlush()
def reshape(w, h):
    glViewport(0, 0, w, h); glMatrixMode(GL_PROJECTION); glLoadIdentity()
    if w <= h: glOrtho(-2.5, 2.5, -2.5 * h / w, 2.5 * h / w, -10.0, 10.0)
    else: glOrtho(-2.5 * w / h, 2.5 * w / h, -2.5, 2.5, -10.0, 10.0)
    glMatrixMode(GL_MODELVIEW); glLoadIdentity()
glutInit(sys.argv); glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(500, 500); glutCreateWindow(b"quadric")
init(); glutDisplayFunc(display); glutReshapeFunc(reshape); glutMainLoop()
