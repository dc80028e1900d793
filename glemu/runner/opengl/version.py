"""``OpenGL.version``."""
from glemu.runner.opengl import __version__  # noqa: F401
