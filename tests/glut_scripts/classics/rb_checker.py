"""The Red Book's checker.c: a procedural checkerboard texture (GL_DECAL, GL_NEAREST) on a flat and an angled quad. Unchanged legacy code: compared with PyOpenGL + freeglut on Mesa."""
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *
import sys
W = H = 64
def make_image():
    img = bytearray()
    for i in range(H):
        for j in range(W):
            c = 255 if ((i & 0x8) == 0) ^ ((j & 0x8) == 0) else 0
            img += bytes((c, c, c, 255))
    return bytes(img)
tex = None
def init():
    global tex
    glClearColor(0, 0, 0, 0); glShadeModel(GL_FLAT); glEnable(GL_DEPTH_TEST)
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
    tex = glGenTextures(1)
    glBindTexture(GL_TEXTURE_2D, tex)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST)
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, W, H, 0, GL_RGBA, GL_UNSIGNED_BYTE, make_image())
def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glEnable(GL_TEXTURE_2D)
    glTexEnvf(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_DECAL)
    glBindTexture(GL_TEXTURE_2D, tex)
    glBegin(GL_QUADS)
    glTexCoord2f(0.0, 0.0); glVertex3f(-2.0, -1.0, 0.0)
    glTexCoord2f(0.0, 1.0); glVertex3f(-2.0, 1.0, 0.0)
    glTexCoord2f(1.0, 1.0); glVertex3f(0.0, 1.0, 0.0)
    glTexCoord2f(1.0, 0.0); glVertex3f(0.0, -1.0, 0.0)
    glTexCoord2f(0.0, 0.0); glVertex3f(1.0, -1.0, 0.0)
    glTexCoord2f(0.0, 1.0); glVertex3f(1.0, 1.0, 0.0)
    glTexCoord2f(1.0, 1.0); glVertex3f(2.41421, 1.0, -1.41421)
    glTexCoord2f(1.0, 0.0); glVertex3f(2.41421, -1.0, -1.41421)
    glEnd()
    glFlush()
    glDisable(GL_TEXTURE_2D)
def reshape(w, h):
    glViewport(0, 0, w, h); glMatrixMode(GL_PROJECTION); glLoadIdentity()
    gluPerspective(60.0, w / h, 1.0, 30.0)
    glMatrixMode(GL_MODELVIEW); glLoadIdentity(); glTranslatef(0.0, 0.0, -3.6)
glutInit(sys.argv); glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(250, 250); glutCreateWindow(b"checker")
init(); glutDisplayFunc(display); glutReshapeFunc(reshape); glutMainLoop()
