"""glemu: the OpenGL 1.x fixed-function pipeline, emulated on GLSL shaders with moderngl."""
__version__ = "0.1.0"
