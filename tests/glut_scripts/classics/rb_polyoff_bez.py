"""The Red Book's bezmesh.c with polyoff.c's idea: a lit evaluator mesh with polygon offset and its wire grid on top. Unchanged legacy code: compared with PyOpenGL + freeglut on Mesa."""
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *
import sys
ctrl = [[[ -1.5 + u, -1.5 + v, [[-1.0, -1.0, 1.0, -1.0], [-1.0, 4.0, -2.0, 1.0], [-1.0, 4.0, -2.0, 1.0], [-1.0, -1.0, 1.0, -1.0]][v][u] * 0.5] for u in range(4)] for v in range(4)]
def init():
    glClearColor(0.0, 0.0, 0.0, 0.0); glEnable(GL_DEPTH_TEST)
    import numpy
    glMap2f(GL_MAP2_VERTEX_3, 0, 1, 0, 1, numpy.array(ctrl, 'f'))
    glEnable(GL_MAP2_VERTEX_3); glEnable(GL_AUTO_NORMAL)
    glMapGrid2f(20, 0.0, 1.0, 20, 0.0, 1.0)
    glEnable(GL_LIGHTING); glEnable(GL_LIGHT0)
    glLightfv(GL_LIGHT0, GL_AMBIENT, [0.2, 0.2, 0.2, 1.0]); glLightfv(GL_LIGHT0, GL_POSITION, [0.0, 0.0, 2.0, 1.0])
    glMaterialfv(GL_FRONT, GL_DIFFUSE, [0.6, 0.6, 0.6, 1.0]); glMaterialfv(GL_FRONT, GL_SPECULAR, [1.0, 1.0, 1.0, 1.0])
    glMaterialf(GL_FRONT, GL_SHININESS, 50.0)
def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glPushMatrix(); glRotatef(85.0, 1.0, 1.0, 1.0)
    glEnable(GL_POLYGON_OFFSET_FILL); glPolygonOffset(1.0, 1.0)
    glEvalMesh2(GL_FILL, 0, 20, 0, 20)
    glDisable(GL_POLYGON_OFFSET_FILL)
    glDisable(GL_LIGHTING); glColor3f(1.0, 1.0, 1.0)
    glEvalMesh2(GL_LINE, 0, 20, 0, 20)
    glEnable(GL_LIGHTING)
    glPopMatrix(); glFlush()
def reshape(w, h):
    glViewport(0, 0, w, h); glMatrixMode(GL_PROJECTION); glLoadIdentity()
    if w <= h: glOrtho(-4.0, 4.0, -4.0 * h / w, 4.0 * h / w, -4.0, 4.0)
    else: glOrtho(-4.0 * w / h, 4.0 * w / h, -4.0, 4.0, -4.0, 4.0)
    glMatrixMode(GL_MODELVIEW); glLoadIdentity()
glutInit(sys.argv); glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(500, 500); glutCreateWindow(b"bezmesh")
init(); glutReshapeFunc(reshape); glutDisplayFunc(display); glutMainLoop()
