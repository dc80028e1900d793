"""The Red Book's lines.c and polys.c: stippled lines of widths 1 and 5, strips, repeat factors, stippled rectangles. Unchanged legacy code: compared with PyOpenGL + freeglut on Mesa."""
from OpenGL.GL import *
from OpenGL.GLUT import *
import sys
def drawOneLine(x1, y1, x2, y2):
    glBegin(GL_LINES); glVertex2f(x1, y1); glVertex2f(x2, y2); glEnd()
fly = bytes([0x00]*12 + [0x03, 0x80, 0x01, 0xC0, 0x06, 0xC0, 0x03, 0x60, 0x04, 0x60, 0x06, 0x20, 0x04, 0x30, 0x0C, 0x20] * 6 + [0x44, 0x01, 0x80, 0x22]*4)[:128]
fly = fly + bytes(128 - len(fly))
half = bytes([0xAA, 0xAA, 0xAA, 0xAA, 0x55, 0x55, 0x55, 0x55] * 16)
def display():
    glClear(GL_COLOR_BUFFER_BIT)
    glColor3f(1.0, 1.0, 1.0)
    glEnable(GL_LINE_STIPPLE)
    glLineStipple(1, 0x0101); drawOneLine(50.0, 125.0, 150.0, 125.0)
    glLineStipple(1, 0x00FF); drawOneLine(150.0, 125.0, 250.0, 125.0)
    glLineStipple(1, 0x1C47); drawOneLine(250.0, 125.0, 350.0, 125.0)
    glLineWidth(5.0)
    glLineStipple(1, 0x0101); drawOneLine(50.0, 100.0, 150.0, 100.0)
    glLineStipple(1, 0x00FF); drawOneLine(150.0, 100.0, 250.0, 100.0)
    glLineStipple(1, 0x1C47); drawOneLine(250.0, 100.0, 350.0, 100.0)
    glLineWidth(1.0)
    glLineStipple(1, 0x1C47)
    glBegin(GL_LINE_STRIP)
    for i in range(7): glVertex2f(50.0 + i * 50.0, 75.0)
    glEnd()
    for i in range(6): drawOneLine(50.0 + i * 50.0, 50.0, 50.0 + (i + 1) * 50.0, 50.0)
    glLineStipple(5, 0x1C47); drawOneLine(50.0, 25.0, 350.0, 25.0)
    glDisable(GL_LINE_STIPPLE)
    glRectf(25.0, 150.0, 125.0, 230.0)
    glEnable(GL_POLYGON_STIPPLE)
    glPolygonStipple(fly); glRectf(150.0, 150.0, 250.0, 230.0)
    glPolygonStipple(half); glRectf(275.0, 150.0, 375.0, 230.0)
    glDisable(GL_POLYGON_STIPPLE)
    glFlush()
def reshape(w, h):
    glViewport(0, 0, w, h); glMatrixMode(GL_PROJECTION); glLoadIdentity()
    glOrtho(0.0, w, 0.0, h, -1.0, 1.0)
glutInit(sys.argv); glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB)
glutInitWindowSize(400, 250); glutCreateWindow(b"lines")
glClearColor(0, 0, 0, 0); glShadeModel(GL_FLAT)
glutDisplayFunc(display); glutReshapeFunc(reshape); glutMainLoop()
