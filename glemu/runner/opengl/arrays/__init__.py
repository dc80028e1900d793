"""``OpenGL.arrays``: only the ``vbo`` helper (PyOpenGL's array-format plugins are internal to
its ctypes wrappers; glemu's GL functions take numpy arrays, lists and ctypes arrays)."""
