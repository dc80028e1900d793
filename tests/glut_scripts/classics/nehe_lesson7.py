"""NeHe lesson 7 as PyOpenGL ports write it: lit textured cubes with nearest, linear and gluBuild2DMipmaps filtering, one blended. Unchanged legacy code: compared with PyOpenGL + freeglut on Mesa."""
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *
import sys
xrot, yrot, z = 30.0, 40.0, -5.0
LightAmbient = (0.5, 0.5, 0.5, 1.0)
LightDiffuse = (1.0, 1.0, 1.0, 1.0)
LightPosition = (0.0, 0.0, 2.0, 1.0)
texture = []
def make_image(n=32):
    data = bytearray()
    for i in range(n):
        for j in range(n):
            data += bytes(((i * 8) % 256, (j * 8) % 256, ((i ^ j) * 8) % 256))
    return bytes(data)
def LoadTextures():
    global texture
    img = make_image()
    texture = glGenTextures(3)
    glBindTexture(GL_TEXTURE_2D, texture[0])
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST)
    glTexImage2D(GL_TEXTURE_2D, 0, 3, 32, 32, 0, GL_RGB, GL_UNSIGNED_BYTE, img)
    glBindTexture(GL_TEXTURE_2D, texture[1])
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR)
    glTexImage2D(GL_TEXTURE_2D, 0, 3, 32, 32, 0, GL_RGB, GL_UNSIGNED_BYTE, img)
    glBindTexture(GL_TEXTURE_2D, texture[2])
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_NEAREST)
    gluBuild2DMipmaps(GL_TEXTURE_2D, 3, 32, 32, GL_RGB, GL_UNSIGNED_BYTE, img)
def InitGL(Width, Height):
    LoadTextures()
    glEnable(GL_TEXTURE_2D)
    glClearColor(0.0, 0.0, 0.0, 0.0); glClearDepth(1.0)
    glDepthFunc(GL_LESS); glEnable(GL_DEPTH_TEST); glShadeModel(GL_SMOOTH)
    glMatrixMode(GL_PROJECTION); glLoadIdentity()
    gluPerspective(45.0, float(Width) / float(Height), 0.1, 100.0)
    glMatrixMode(GL_MODELVIEW)
    glLightfv(GL_LIGHT1, GL_AMBIENT, LightAmbient)
    glLightfv(GL_LIGHT1, GL_DIFFUSE, LightDiffuse)
    glLightfv(GL_LIGHT1, GL_POSITION, LightPosition)
    glEnable(GL_LIGHT1); glEnable(GL_LIGHTING)
    glColor4f(1.0, 1.0, 1.0, 0.5)
    glBlendFunc(GL_SRC_ALPHA, GL_ONE)
def face(n, verts):
    glNormal3f(*n)
    for (s, t), v in zip(((0, 0), (1, 0), (1, 1), (0, 1)), verts):
        glTexCoord2f(s, t); glVertex3f(*v)
def DrawGLScene():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    for i, (x, blend) in enumerate(((-2.2, False), (0.0, False), (2.2, True))):
        glLoadIdentity()
        glTranslatef(x, 0.0, z - 3)
        glRotatef(xrot + 20 * i, 1.0, 0.0, 0.0); glRotatef(yrot, 0.0, 1.0, 0.0)
        glBindTexture(GL_TEXTURE_2D, texture[i])
        if blend:
            glEnable(GL_BLEND); glDisable(GL_DEPTH_TEST)
        glBegin(GL_QUADS)
        face((0, 0, 1), ((-1, -1, 1), (1, -1, 1), (1, 1, 1), (-1, 1, 1)))
        face((0, 0, -1), ((-1, -1, -1), (-1, 1, -1), (1, 1, -1), (1, -1, -1)))
        face((0, 1, 0), ((-1, 1, -1), (-1, 1, 1), (1, 1, 1), (1, 1, -1)))
        face((0, -1, 0), ((-1, -1, -1), (1, -1, -1), (1, -1, 1), (-1, -1, 1)))
        face((1, 0, 0), ((1, -1, -1), (1, 1, -1), (1, 1, 1), (1, -1, 1)))
        face((-1, 0, 0), ((-1, -1, -1), (-1, -1, 1), (-1, 1, 1), (-1, 1, -1)))
        glEnd()
        if blend:
            glDisable(GL_BLEND); glEnable(GL_DEPTH_TEST)
    glutSwapBuffers()
glutInit(sys.argv)
glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE | GLUT_DEPTH)
glutInitWindowSize(640, 480); glutInitWindowPosition(0, 0)
window = glutCreateWindow(b"NeHe lesson 7")
glutDisplayFunc(DrawGLScene); glutIdleFunc(DrawGLScene)
InitGL(640, 480)
glutMainLoop()
