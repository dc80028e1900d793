"""A legacy program that draws attenuated points from a vertex buffer object through PyOpenGL's
extension and version modules: ARB_point_parameters (checked with glInitPointParametersARB()),
ARB_vertex_buffer_object entry points (checked with bool(glGenBuffersARB), PyOpenGL's "is this
entry point there" idiom), EXT_stencil_wrap, the GL 1.4 version module and a raw GL 1.1 module.
Written for PyOpenGL + freeglut; the tests run it unchanged on glemu (glemu run) and on Mesa."""
import sys

import numpy

from OpenGL.GL import *
from OpenGL.GL.ARB.point_parameters import *
from OpenGL.GL.ARB.vertex_buffer_object import *
from OpenGL.GL.EXT.stencil_wrap import GL_DECR_WRAP_EXT, GL_INCR_WRAP_EXT, glInitStencilWrapEXT
from OpenGL.GL.VERSION.GL_1_4 import glInitGl14VERSION, glWindowPos2i
from OpenGL.GLUT import *
from OpenGL.raw.GL.VERSION.GL_1_1 import GL_POINTS as RAW_POINTS, glVertex3f as raw_vertex3f

buffer = None


def init():
    global buffer
    if not glInitPointParametersARB() or not glInitStencilWrapEXT() or not glInitGl14VERSION():
        print("point parameters, stencil wrap or GL 1.4 not available")
        sys.exit(1)
    if not glGenBuffersARB:
        print("no vertex buffer objects")
        sys.exit(1)
    buffer = glGenBuffersARB(1)
    glBindBufferARB(GL_ARRAY_BUFFER_ARB, buffer)
    points = numpy.array([(x * 0.6 - 1.5, 0.0, -2.0 - 1.5 * x) for x in range(6)], "f")
    glBufferDataARB(GL_ARRAY_BUFFER_ARB, points, GL_STATIC_DRAW_ARB)
    glBindBufferARB(GL_ARRAY_BUFFER_ARB, 0)


def display():
    glClearColor(0.0, 0.0, 0.0, 1.0)
    glClearStencil(0)
    glClear(GL_COLOR_BUFFER_BIT | GL_STENCIL_BUFFER_BIT)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glFrustum(-0.5, 0.5, -0.3, 0.3, 1.0, 20.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    # stencil: a decrement that wraps from 0 to 255 marks the left half
    glEnable(GL_STENCIL_TEST)
    glStencilFunc(GL_ALWAYS, 0, 0xFF)
    glStencilOp(GL_KEEP, GL_KEEP, GL_DECR_WRAP_EXT)
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE)
    glPushMatrix()
    glTranslatef(0.0, 0.0, -2.0)
    glRectf(-1.0, -1.0, 0.3, 1.0)
    glPopMatrix()
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE)
    glStencilOp(GL_KEEP, GL_KEEP, GL_INCR_WRAP_EXT)
    glStencilFunc(GL_EQUAL, 255, 0xFF)
    # attenuated points from the buffer object
    glPointSize(24.0)
    glPointParameterfARB(GL_POINT_SIZE_MIN_ARB, 3.0)
    glPointParameterfARB(GL_POINT_SIZE_MAX_ARB, 20.0)
    # (constant attenuation only: size / sqrt(a), the same for any eye distance - Mesa takes
    # the distance as |z_eye|, a documented difference that this program stays clear of)
    glBindBufferARB(GL_ARRAY_BUFFER_ARB, buffer)
    glEnableClientState(GL_VERTEX_ARRAY)
    glVertexPointer(3, GL_FLOAT, 0, None)
    glColor3f(1.0, 0.7, 0.2)
    glPointParameterfvARB(GL_POINT_DISTANCE_ATTENUATION_ARB, (4.0, 0.0, 0.0))   # 12 pixels
    glDrawArrays(GL_POINTS, 0, 3)
    glColor3f(0.4, 0.6, 1.0)
    glPointParameterfvARB(GL_POINT_DISTANCE_ATTENUATION_ARB, (0.25, 0.0, 0.0))  # 48, to 20
    glDrawArrays(GL_POINTS, 3, 3)
    glDisableClientState(GL_VERTEX_ARRAY)
    glBindBufferARB(GL_ARRAY_BUFFER_ARB, 0)
    glDisable(GL_STENCIL_TEST)
    # a point through the raw module's entry point, and the window position of GL 1.4
    glColor3f(0.3, 0.9, 0.4)
    glBegin(RAW_POINTS)
    raw_vertex3f(0.0, 0.4, -3.0)
    glEnd()
    glWindowPos2i(5, 5)
    glBitmap(0, 0, 0, 0, 0, 0, None)
    glutSwapBuffers()


def main():
    glutInit(sys.argv)
    glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE | GLUT_STENCIL)
    glutInitWindowSize(160, 96)
    glutCreateWindow(b"extension points")
    init()
    glutDisplayFunc(display)
    glutMainLoop()


if __name__ == "__main__":
    main()
