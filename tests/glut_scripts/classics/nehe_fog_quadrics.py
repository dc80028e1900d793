"""NeHe lessons 16 and 18: linear fog over GLU quadrics with texture coordinates and GL_COLOR_MATERIAL. Unchanged legacy code: compared with PyOpenGL + freeglut on Mesa."""
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *
import sys
quadratic = None
def InitGL(w, h):
    global quadratic
    glClearColor(0.5, 0.5, 0.5, 1.0); glClearDepth(1.0); glDepthFunc(GL_LEQUAL)
    glEnable(GL_DEPTH_TEST); glShadeModel(GL_SMOOTH)
    glHint(GL_PERSPECTIVE_CORRECTION_HINT, GL_NICEST)
    glFogi(GL_FOG_MODE, GL_LINEAR); glFogfv(GL_FOG_COLOR, (0.5, 0.5, 0.5, 1.0))
    glFogf(GL_FOG_DENSITY, 0.35); glHint(GL_FOG_HINT, GL_DONT_CARE)
    glFogf(GL_FOG_START, 1.0); glFogf(GL_FOG_END, 12.0); glEnable(GL_FOG)
    glLightfv(GL_LIGHT1, GL_AMBIENT, (0.5, 0.5, 0.5, 1.0)); glLightfv(GL_LIGHT1, GL_DIFFUSE, (1.0, 1.0, 1.0, 1.0))
    glLightfv(GL_LIGHT1, GL_POSITION, (0.0, 0.0, 2.0, 1.0)); glEnable(GL_LIGHT1); glEnable(GL_LIGHTING)
    glEnable(GL_COLOR_MATERIAL)
    quadratic = gluNewQuadric(); gluQuadricNormals(quadratic, GLU_SMOOTH); gluQuadricTexture(quadratic, GL_TRUE)
    glMatrixMode(GL_PROJECTION); glLoadIdentity(); gluPerspective(45.0, w / h, 0.1, 100.0); glMatrixMode(GL_MODELVIEW)
def DrawGLScene():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    objs = [lambda: gluCylinder(quadratic, 1.0, 1.0, 3.0, 32, 32),
            lambda: gluDisk(quadratic, 0.5, 1.5, 32, 32),
            lambda: gluSphere(quadratic, 1.3, 32, 32),
            lambda: gluCylinder(quadratic, 1.0, 0.0, 3.0, 32, 32),
            lambda: gluPartialDisk(quadratic, 0.5, 1.5, 32, 32, 10, 300)]
    for i, draw in enumerate(objs):
        glLoadIdentity()
        glTranslatef(-4.0 + 2.0 * i, (i % 2) * 1.0 - 0.5, -8.0 - 2 * i)
        glRotatef(25.0 * i + 10, 1.0, 0.0, 0.0); glRotatef(40.0, 0.0, 1.0, 0.0)
        glColor3f(0.2 + 0.15 * i, 0.8 - 0.1 * i, 0.5)
        draw()
    glutSwapBuffers()
glutInit(sys.argv); glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE | GLUT_DEPTH)
glutInitWindowSize(480, 360); glutCreateWindow(b"fog quadrics")
glutDisplayFunc(DrawGLScene); InitGL(480, 360); glutMainLoop()
