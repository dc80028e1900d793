"""A legacy program that reaches blending through PyOpenGL's extension modules, as programs
written for OpenGL 1.1 headers did: EXT_blend_color, EXT_blend_minmax, EXT_blend_subtract,
EXT_blend_func_separate and ARB_window_pos, each checked with its glInit...() function and
its entry point's truth value first.  Written for PyOpenGL + freeglut; the tests run it
unchanged on glemu (glemu run) and on Mesa."""
import sys

from OpenGL.GL import *
from OpenGL.GL.ARB.window_pos import *
from OpenGL.GL.EXT.blend_color import *
from OpenGL.GL.EXT.blend_func_separate import *
from OpenGL.GL.EXT.blend_minmax import *
from OpenGL.GL.EXT.blend_subtract import *
from OpenGL.GLUT import *


def check():
    for name, init in (("GL_EXT_blend_color", glInitBlendColorEXT),
                       ("GL_EXT_blend_minmax", glInitBlendMinmaxEXT),
                       ("GL_EXT_blend_subtract", glInitBlendSubtractEXT),
                       ("GL_EXT_blend_func_separate", glInitBlendFuncSeparateEXT),
                       ("GL_ARB_window_pos", glInitWindowPosARB)):
        if not init():
            print(f"{name} is not available")
            sys.exit(1)
    if not (glBlendColorEXT and glBlendEquationEXT and glWindowPos2iARB):
        print("an entry point is missing")
        sys.exit(1)


def quad(x0, y0, x1, y1, colour):
    glColor4f(*colour)
    glBegin(GL_QUADS)
    glVertex2f(x0, y0)
    glVertex2f(x1, y0)
    glVertex2f(x1, y1)
    glVertex2f(x0, y1)
    glEnd()


def display():
    glClearColor(0.2, 0.4, 0.6, 1.0)
    glClear(GL_COLOR_BUFFER_BIT)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glOrtho(0, 4, 0, 2, -1, 1)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glEnable(GL_BLEND)
    # constant colour blending
    glBlendColorEXT(0.25, 0.5, 0.75, 0.5)
    glBlendEquationEXT(GL_FUNC_ADD_EXT)
    glBlendFunc(GL_CONSTANT_COLOR_EXT, GL_ONE_MINUS_CONSTANT_ALPHA_EXT)
    quad(0.1, 0.1, 0.9, 0.9, (1.0, 0.8, 0.4, 1.0))
    # min and max
    glBlendEquationEXT(GL_MIN_EXT)
    quad(1.1, 0.1, 1.9, 0.9, (0.9, 0.1, 0.9, 1.0))
    glBlendEquationEXT(GL_MAX_EXT)
    quad(2.1, 0.1, 2.9, 0.9, (0.9, 0.1, 0.3, 1.0))
    # subtraction
    glBlendEquationEXT(GL_FUNC_REVERSE_SUBTRACT_EXT)
    glBlendFunc(GL_ONE, GL_ONE)
    quad(3.1, 0.1, 3.9, 0.9, (0.1, 0.3, 0.2, 1.0))
    glBlendEquationEXT(GL_FUNC_SUBTRACT_EXT)
    glBlendFunc(GL_SRC_ALPHA, GL_ONE)
    quad(0.1, 1.1, 0.9, 1.9, (0.5, 0.5, 0.5, 0.5))
    # separate colour and alpha factors
    glBlendEquationEXT(GL_FUNC_ADD_EXT)
    glBlendFuncSeparateEXT(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ZERO)
    quad(1.1, 1.1, 1.9, 1.9, (0.9, 0.9, 0.1, 0.25))
    glDisable(GL_BLEND)
    # a bitmap placed in window coordinates
    glColor3f(1.0, 1.0, 1.0)
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
    glWindowPos2iARB(110, 50)
    glBitmap(8, 8, 0, 0, 0, 0, bytes([0xFF, 0x81, 0x81, 0x99, 0x99, 0x81, 0x81, 0xFF]))
    glWindowPos2fARB(140.0, 60.0)
    glBitmap(8, 8, 0, 0, 0, 0, bytes([0x18] * 8))
    glutSwapBuffers()


def main():
    glutInit(sys.argv)
    glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE)
    glutInitWindowSize(160, 80)
    glutCreateWindow(b"extension blending")
    check()
    glutDisplayFunc(display)
    glutMainLoop()


if __name__ == "__main__":
    main()
