"""The Red Book's mipmap.c: six explicitly specified mipmap levels of different colours on a quad receding to the horizon (GL_NEAREST_MIPMAP_NEAREST). Unchanged legacy code: compared with PyOpenGL + freeglut on Mesa."""
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *
import sys
def level(n, rgb):
    return bytes(list(rgb) + [255]) * (n * n)
def init():
    glEnable(GL_DEPTH_TEST); glShadeModel(GL_FLAT)
    glTranslatef(0.0, 0.0, -3.6)
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
    tex = glGenTextures(1); glBindTexture(GL_TEXTURE_2D, tex)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT); glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST_MIPMAP_NEAREST)
    for i, (n, rgb) in enumerate([(32, (255, 255, 0)), (16, (255, 0, 255)), (8, (255, 0, 0)), (4, (0, 255, 0)), (2, (0, 0, 255)), (1, (255, 255, 255))]):
        glTexImage2D(GL_TEXTURE_2D, i, GL_RGBA, n, n, 0, GL_RGBA, GL_UNSIGNED_BYTE, level(n, rgb))
    glTexEnvf(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_DECAL); glEnable(GL_TEXTURE_2D)
def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glBegin(GL_QUADS)
    glTexCoord2f(0.0, 0.0); glVertex3f(-2.0, -1.0, 0.0)
    glTexCoord2f(0.0, 8.0); glVertex3f(-2.0, 1.0, 0.0)
    glTexCoord2f(8.0, 8.0); glVertex3f(2000.0, 1.0, -6000.0)
    glTexCoord2f(8.0, 0.0); glVertex3f(2000.0, -1.0, -6000.0)
    glEnd(); glFlush()
def reshape(w, h):
    glViewport(0, 0, w, h); glMatrixMode(GL_PROJECTION); glLoadIdentity()
    gluPerspective(60.0, w / h, 1.0, 30000.0); glMatrixMode(GL_MODELVIEW); glLoadIdentity()
glutInit(sys.argv); glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(500, 500); glutCreateWindow(b"mipmap")
init(); glutDisplayFunc(display); glutReshapeFunc(reshape); glutMainLoop()
