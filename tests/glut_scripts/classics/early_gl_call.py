"""A common slip in course code: GL state set before glutCreateWindow.  With PyOpenGL the call
reaches the driver with no context and has no effect (the clear colour stays black); glemu run
ignores it the same way and says so on stderr.  Compared with PyOpenGL + freeglut on Mesa."""
from OpenGL.GL import *
from OpenGL.GLUT import *
import sys
glClearColor(1.0, 0.0, 0.0, 1.0)   # before any window: no context yet
glEnable(GL_DEPTH_TEST)
glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB)
glutInitWindowSize(120, 100)
glutCreateWindow(b"early")
def display():
    glClear(GL_COLOR_BUFFER_BIT)
    glColor3f(0, 1, 0)
    glRectf(-0.7, -0.6, 0.6, 0.7)
    glFlush()
glutDisplayFunc(display)
glutMainLoop()
