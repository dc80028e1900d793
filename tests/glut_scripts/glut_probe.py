"""Prints what GLUT tells a program (glutGet, glutDeviceGet, callback order, GL buffer sizes)
for the display mode given as argv[1]: run on glemu and on freeglut, the output must be the
same.  (GLUT_FULL_SCREEN is left out: PyOpenGL defines it as 1, freeglut as 0x1FF.)"""
import sys
from OpenGL.GL import *
from OpenGL.GLUT import *

mode = int(sys.argv[1]) if len(sys.argv) > 1 else GLUT_RGB | GLUT_DOUBLE | GLUT_DEPTH
QUERIES = ["GLUT_WINDOW_WIDTH", "GLUT_WINDOW_HEIGHT", "GLUT_WINDOW_DOUBLEBUFFER",
           "GLUT_WINDOW_DEPTH_SIZE", "GLUT_WINDOW_ALPHA_SIZE", "GLUT_WINDOW_STENCIL_SIZE",
           "GLUT_WINDOW_RED_SIZE", "GLUT_WINDOW_BUFFER_SIZE", "GLUT_WINDOW_NUM_SAMPLES",
           "GLUT_WINDOW_RGBA", "GLUT_WINDOW_PARENT", "GLUT_WINDOW_NUM_CHILDREN",
           "GLUT_WINDOW_CURSOR", "GLUT_INIT_DISPLAY_MODE", "GLUT_INIT_WINDOW_WIDTH",
           "GLUT_INIT_WINDOW_X", "GLUT_SCREEN_WIDTH", "GLUT_SCREEN_HEIGHT", "GLUT_MENU_NUM_ITEMS",
           "GLUT_ACTION_ON_WINDOW_CLOSE", "GLUT_DISPLAY_MODE_POSSIBLE", "GLUT_MULTISAMPLE",
           "GLUT_INIT_STATE", "GLUT_WINDOW_ACCUM_RED_SIZE", "GLUT_WINDOW_ACCUM_ALPHA_SIZE"]
GLQ = ["GL_DEPTH_BITS", "GL_ALPHA_BITS", "GL_STENCIL_BITS", "GL_SAMPLES", "GL_DOUBLEBUFFER",
       "GL_DRAW_BUFFER", "GL_READ_BUFFER", "GL_RED_BITS", "GL_ACCUM_RED_BITS",
       "GL_ACCUM_ALPHA_BITS"]
frames = [0]


def show(tag):
    print(tag, " ".join(f"{q[5:]}={glutGet(globals()[q])}" for q in QUERIES))
    print(tag, " ".join(f"{q[3:]}={int(glGetIntegerv(globals()[q]))}" for q in GLQ))


def display():
    frames[0] += 1
    print("display", frames[0], [int(v) for v in glGetIntegerv(GL_VIEWPORT)])
    if frames[0] == 1:
        show("in display")
    glClear(GL_COLOR_BUFFER_BIT)
    if mode & GLUT_DOUBLE:
        glutSwapBuffers()
    else:
        glFlush()


def reshape(w, h):
    print("reshape", w, h, glutGetWindow())
    glViewport(0, 0, w, h)


glutInit(sys.argv)
glutInitDisplayMode(mode)
glutInitWindowSize(61, 47)
print("before window", glutGetWindow(), glutGet(GLUT_INIT_WINDOW_HEIGHT))
win = glutCreateWindow(b"probe")
print("window", win, glutGetWindow())
menu = glutCreateMenu(lambda v: 0)
glutAddMenuEntry(b"a", 1)
glutAddMenuEntry(b"b", 2)
print("menu", menu, glutGetMenu(), glutGet(GLUT_MENU_NUM_ITEMS))
glutRemoveMenuItem(1)
glutChangeToMenuEntry(1, b"c", 3)
print("menu items", glutGet(GLUT_MENU_NUM_ITEMS))
glutAttachMenu(GLUT_RIGHT_BUTTON)
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutVisibilityFunc(lambda s: print("visibility", s))
glutIdleFunc(lambda: glutPostRedisplay())
print("device", glutDeviceGet(GLUT_HAS_KEYBOARD), glutDeviceGet(GLUT_HAS_MOUSE),
      glutDeviceGet(GLUT_HAS_JOYSTICK), glutDeviceGet(GLUT_DEVICE_KEY_REPEAT),
      glutLayerGet(GLUT_OVERLAY_POSSIBLE), glutLayerGet(GLUT_LAYER_IN_USE))
print("extension", glutExtensionSupported(b"GL_EXT_rescale_normal"),
      glutExtensionSupported(b"GL_nope"))
show("setup")
glutMainLoop()
