"""``OpenGL.constants``: the GL scalar types as ctypes types (PyOpenGL's
OpenGL/raw/GL/_types.py), and the GL type tokens."""
import ctypes

from glemu._enums import (  # noqa: F401
    GL_BYTE,
    GL_DOUBLE,
    GL_FALSE,
    GL_FLOAT,
    GL_INT,
    GL_SHORT,
    GL_TRUE,
    GL_UNSIGNED_BYTE,
    GL_UNSIGNED_INT,
    GL_UNSIGNED_SHORT,
)

GLenum = ctypes.c_uint
GLboolean = ctypes.c_ubyte
GLbitfield = ctypes.c_uint
GLbyte = ctypes.c_byte
GLshort = ctypes.c_short
GLint = ctypes.c_int
GLsizei = ctypes.c_int
GLubyte = ctypes.c_ubyte
GLushort = ctypes.c_ushort
GLuint = ctypes.c_uint
GLfloat = ctypes.c_float
GLclampf = ctypes.c_float
GLdouble = ctypes.c_double
GLclampd = ctypes.c_double
GLchar = ctypes.c_char
GLvoid = None
GLintptr = ctypes.c_ssize_t
GLsizeiptr = ctypes.c_ssize_t
GLfloat_2, GLfloat_3, GLfloat_4 = GLfloat * 2, GLfloat * 3, GLfloat * 4
GLdouble_2, GLdouble_3, GLdouble_4 = GLdouble * 2, GLdouble * 3, GLdouble * 4
GLubyte_3 = GLubyte * 3
