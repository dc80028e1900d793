"""The Red Book's texgen.c: a 1D stripe texture generated in object and eye coordinates on lit, culled teapots. Unchanged legacy code: compared with PyOpenGL + freeglut on Mesa."""
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *
import sys
W = 32
def make_stripes():
    img = bytearray()
    for j in range(W):
        img += bytes((255 if j <= 4 else 0, 255 if j > 4 else 0, 0, 255))
    return bytes(img)
def init():
    glClearColor(0, 0, 0, 0); glEnable(GL_DEPTH_TEST); glShadeModel(GL_SMOOTH)
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
    tex = glGenTextures(1); glBindTexture(GL_TEXTURE_1D, tex)
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_WRAP_S, GL_REPEAT)
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MAG_FILTER, GL_LINEAR)
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, GL_LINEAR)
    glTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA, W, 0, GL_RGBA, GL_UNSIGNED_BYTE, make_stripes())
    glTexEnvf(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE)
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR)
    glTexGenfv(GL_S, GL_OBJECT_PLANE, [1.0, 1.0, 1.0, 0.0])
    glEnable(GL_TEXTURE_GEN_S); glEnable(GL_TEXTURE_1D)
    glEnable(GL_CULL_FACE); glEnable(GL_LIGHTING); glEnable(GL_LIGHT0)
    glEnable(GL_AUTO_NORMAL); glEnable(GL_NORMALIZE); glFrontFace(GL_CW); glCullFace(GL_BACK)
    glMaterialf(GL_FRONT, GL_SHININESS, 64.0)
def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glPushMatrix(); glRotatef(45.0, 0.0, 0.0, 1.0)
    glutSolidTeapot(2.0)
    glPopMatrix()
    glPushMatrix(); glTranslatef(2.5, -2.5, 0)
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR)
    glTexGenfv(GL_S, GL_EYE_PLANE, [1.0, 1.0, 1.0, 0.0])
    glutSolidTeapot(1.0)
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR)
    glPopMatrix()
    glFlush()
def reshape(w, h):
    glViewport(0, 0, w, h); glMatrixMode(GL_PROJECTION); glLoadIdentity()
    if w <= h: glOrtho(-3.5, 3.5, -3.5 * h / w, 3.5 * h / w, -3.5, 3.5)
    else: glOrtho(-3.5 * w / h, 3.5 * w / h, -3.5, 3.5, -3.5, 3.5)
    glMatrixMode(GL_MODELVIEW); glLoadIdentity()
glutInit(sys.argv); glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(256, 256); glutCreateWindow(b"texgen")
init(); glutReshapeFunc(reshape); glutDisplayFunc(display); glutMainLoop()
