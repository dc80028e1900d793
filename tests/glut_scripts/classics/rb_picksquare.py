"""The Red Book's picksquare.c: a 3x3 board picked with gluPickMatrix and a two-level name stack (glLoadName / glPushName), hits changing the squares' colours. Unchanged legacy code: compared with PyOpenGL + freeglut on Mesa."""
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *
import sys
board = [[0] * 3 for _ in range(3)]
def draw_squares(mode):
    for i in range(3):
        if mode == GL_SELECT: glLoadName(i)
        for j in range(3):
            if mode == GL_SELECT: glPushName(j)
            glColor3f(i / 3.0, j / 3.0, board[i][j] / 3.0)
            glRecti(i, j, i + 1, j + 1)
            if mode == GL_SELECT: glPopName()
def pick(x, y):
    glSelectBuffer(512); glRenderMode(GL_SELECT)
    glInitNames(); glPushName(0)
    glPushMatrix(); glMatrixMode(GL_PROJECTION); glPushMatrix(); glLoadIdentity()
    vp = glGetIntegerv(GL_VIEWPORT)
    gluPickMatrix(x, vp[3] - y, 5.0, 5.0, vp)
    gluOrtho2D(0.0, 3.0, 0.0, 3.0)
    draw_squares(GL_SELECT)
    glMatrixMode(GL_PROJECTION); glPopMatrix(); glMatrixMode(GL_MODELVIEW); glPopMatrix()
    hits = glRenderMode(GL_RENDER)
    for h in hits:
        ii, jj = h.names
        board[ii][jj] = (board[ii][jj] + 1) % 3
def display():
    glClear(GL_COLOR_BUFFER_BIT)
    draw_squares(GL_RENDER)
    glFlush()
def reshape(w, h):
    glViewport(0, 0, w, h); glMatrixMode(GL_PROJECTION); glLoadIdentity(); gluOrtho2D(0.0, 3.0, 0.0, 3.0); glMatrixMode(GL_MODELVIEW); glLoadIdentity()
glutInit(sys.argv); glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB)
glutInitWindowSize(300, 300); glutCreateWindow(b"picksquare")
glClearColor(0, 0, 0, 0)
reshape(300, 300)
for xy in ((50, 50), (150, 250), (250, 150), (250, 150)):
    pick(*xy)
glutReshapeFunc(reshape); glutDisplayFunc(display); glutMainLoop()
