"""glemu.GLU: the OpenGL Utility library (being built)."""
