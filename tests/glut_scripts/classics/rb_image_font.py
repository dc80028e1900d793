"""The Red Book's image.c and font.c: glDrawPixels with glPixelZoom, glCopyPixels, a glBitmap font through glCallLists, GLUT bitmap and stroke text. Unchanged legacy code: compared with PyOpenGL + freeglut on Mesa."""
from OpenGL.GL import *
from OpenGL.GLUT import *
import sys
letters = {ord('A'): [0x00, 0x00, 0xc3, 0xc3, 0xc3, 0xc3, 0xff, 0xc3, 0xc3, 0xc3, 0x66, 0x3c, 0x18],
           ord('B'): [0x00, 0x00, 0xfe, 0xc7, 0xc3, 0xc3, 0xc7, 0xfe, 0xc7, 0xc3, 0xc3, 0xc7, 0xfe],
           ord(' '): [0] * 13}
base = 0
def make_font():
    global base
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
    base = glGenLists(128)
    for c, bits in letters.items():
        glNewList(base + c, GL_COMPILE)
        glBitmap(8, 13, 0.0, 2.0, 10.0, 0.0, bytes(bits))
        glEndList()
def check_image():
    img = bytearray()
    for i in range(64):
        for j in range(64):
            c = 255 if ((i & 0x8) == 0) ^ ((j & 0x8) == 0) else 0
            img += bytes((c, 0 if c else 128, c))
    return bytes(img)
image = None
def display():
    glClear(GL_COLOR_BUFFER_BIT)
    glRasterPos2i(0, 0)
    glDrawPixels(64, 64, GL_RGB, GL_UNSIGNED_BYTE, image)
    glPixelZoom(1.5, -0.75)
    glRasterPos2i(120, 140)
    glDrawPixels(64, 64, GL_RGB, GL_UNSIGNED_BYTE, image)
    glPixelZoom(1.0, 1.0)
    glRasterPos2i(200, 10)
    glCopyPixels(10, 10, 40, 30, GL_COLOR)
    glColor3f(1.0, 1.0, 0.0)
    glRasterPos2i(20, 180)
    glListBase(base)
    glCallLists(b"AB BA AAB")
    glColor3f(0.0, 1.0, 1.0)
    glRasterPos2i(20, 160)
    for ch in "Hello GLUT":
        glutBitmapCharacter(GLUT_BITMAP_HELVETICA_18, ord(ch))
    glPushMatrix(); glTranslatef(100, 70, 0); glScalef(0.2, 0.2, 0.2)
    for ch in b"Stroke":
        glutStrokeCharacter(GLUT_STROKE_ROMAN, ch)
    glPopMatrix()
    glFlush()
def reshape(w, h):
    glViewport(0, 0, w, h); glMatrixMode(GL_PROJECTION); glLoadIdentity()
    glOrtho(0, w, 0, h, -1.0, 1.0); glMatrixMode(GL_MODELVIEW); glLoadIdentity()
glutInit(sys.argv); glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB)
glutInitWindowSize(300, 220); glutCreateWindow(b"image")
glClearColor(0.1, 0.1, 0.2, 0); image = check_image(); make_font()
glutDisplayFunc(display); glutReshapeFunc(reshape); glutMainLoop()
