"""The Red Book's clip.c and picking: a wire sphere cut by two clip planes, selection with gluPickMatrix marking the rectangle hit. Unchanged legacy code: compared with PyOpenGL + freeglut on Mesa."""
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *
import sys
hits_seen = []
def draw_rects(mode):
    for i, (x, c) in enumerate(((-1.2, (1, 0, 0)), (0.0, (0, 1, 0)), (1.2, (0, 0, 1)))):
        if mode == GL_SELECT: glLoadName(i + 1)
        glColor3f(*c)
        glBegin(GL_QUADS); glVertex3f(x - 0.5, -0.5, -1); glVertex3f(x + 0.5, -0.5, -1); glVertex3f(x + 0.5, 0.5, -1); glVertex3f(x - 0.5, 0.5, -1); glEnd()
def pick(px, py):
    glSelectBuffer(64)
    glRenderMode(GL_SELECT)
    glInitNames(); glPushName(0)
    glMatrixMode(GL_PROJECTION); glPushMatrix(); glLoadIdentity()
    vp = glGetIntegerv(GL_VIEWPORT)
    gluPickMatrix(px, vp[3] - py, 5.0, 5.0, vp)
    glOrtho(-2, 2, -2, 2, -5, 5)
    glMatrixMode(GL_MODELVIEW)
    draw_rects(GL_SELECT)
    glMatrixMode(GL_PROJECTION); glPopMatrix(); glMatrixMode(GL_MODELVIEW)
    return glRenderMode(GL_RENDER)
def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    hits = pick(200, 150)
    names = [h.names[0] for h in hits] if hits else []
    glMatrixMode(GL_PROJECTION); glLoadIdentity(); glOrtho(-2, 2, -2, 2, -5, 5); glMatrixMode(GL_MODELVIEW)
    draw_rects(GL_RENDER)
    # mark the picked one
    for n in names:
        glColor3f(1, 1, 1); glRectf(-1.7 + 1.2 * (n - 1), 0.7, -0.7 + 1.2 * (n - 1), 0.9)
    glPushMatrix(); glTranslatef(0.0, -1.1, 0.0)
    glClipPlane(GL_CLIP_PLANE0, [0.0, 1.0, 0.0, 0.0]); glEnable(GL_CLIP_PLANE0)
    glClipPlane(GL_CLIP_PLANE1, [1.0, 0.0, 0.0, 0.0]); glEnable(GL_CLIP_PLANE1)
    glRotatef(90.0, 1.0, 0.0, 0.0); glColor3f(1, 1, 0)
    glutWireSphere(0.8, 20, 16)
    glDisable(GL_CLIP_PLANE0); glDisable(GL_CLIP_PLANE1)
    glPopMatrix()
    glFlush()
glutInit(sys.argv); glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(400, 300); glutCreateWindow(b"pick")
glClearColor(0, 0, 0, 0)
glutDisplayFunc(display); glutMainLoop()
