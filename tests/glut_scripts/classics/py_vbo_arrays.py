"""PyOpenGL idioms: glVertexPointerf / glColorPointerf, glDrawElementsui, OpenGL.arrays.vbo.VBO with offsets. Unchanged legacy code: compared with PyOpenGL + freeglut on Mesa."""
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *
from OpenGL.arrays import vbo
import numpy as np
import sys
verts = np.array([[-1, -1, 0], [1, -1, 0], [1, 1, 0], [-1, 1, 0], [0, 0, 1.2]], dtype=np.float32)
cols = np.array([[1, 0, 0], [0, 1, 0], [0, 0, 1], [1, 1, 0], [1, 1, 1]], dtype=np.float32)
idx = np.array([0, 1, 4, 1, 2, 4, 2, 3, 4, 3, 0, 4], dtype=np.uint32)
buf = None
ring = None
def init():
    global buf, ring
    glEnable(GL_DEPTH_TEST)
    buf = vbo.VBO(np.hstack([verts, cols]).astype(np.float32))
    t = np.linspace(0, 2 * np.pi, 40, endpoint=False)
    ring = np.stack([np.cos(t) * 1.6, np.sin(t) * 1.6, np.zeros_like(t)], axis=1).astype(np.float32)
def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glLoadIdentity(); gluLookAt(2.5, -3.0, 2.5, 0, 0, 0.3, 0, 0, 1)
    glEnableClientState(GL_VERTEX_ARRAY); glEnableClientState(GL_COLOR_ARRAY)
    glVertexPointerf(verts); glColorPointerf(cols)
    glDrawElementsui(GL_TRIANGLES, idx)
    glPushMatrix(); glTranslatef(0, 0, -0.5)
    buf.bind()
    try:
        glVertexPointer(3, GL_FLOAT, 24, buf)
        glColorPointer(3, GL_FLOAT, 24, buf + 12)
        glDrawArrays(GL_QUADS, 0, 4)
    finally:
        buf.unbind()
    glPopMatrix()
    glDisableClientState(GL_COLOR_ARRAY)
    glColor3f(1, 0.5, 0)
    glLineWidth(2.0)
    glVertexPointerf(ring)
    glDrawArrays(GL_LINE_LOOP, 0, len(ring))
    glDisableClientState(GL_VERTEX_ARRAY)
    glutSwapBuffers()
def reshape(w, h):
    glViewport(0, 0, w, h); glMatrixMode(GL_PROJECTION); glLoadIdentity()
    gluPerspective(45, w / h, 0.5, 20); glMatrixMode(GL_MODELVIEW)
glutInit(sys.argv); glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(320, 240); glutCreateWindow(b"vbo")
init(); glutDisplayFunc(display); glutReshapeFunc(reshape); glutMainLoop()
