"""The ``OpenGL`` package as glemu's import hook gives it to legacy programs.

PyOpenGL's process-wide flags live here as they do on PyOpenGL's top-level module, and are
forwarded to :mod:`glemu.config`: ``OpenGL.ERROR_CHECKING = False`` (before or after importing
``OpenGL.GL``) switches glemu's error raising off, as it does PyOpenGL's.  The other flags tune
PyOpenGL's ctypes wrappers (logging, array copying, size checks), which glemu does not have;
they are accepted and readable, and change nothing.  ``PYOPENGL_<FLAG>`` environment variables
set the initial values, as with PyOpenGL.
"""
from __future__ import annotations

import os
import sys
import types

from glemu import __version__ as _glemu_version
from glemu import config as _config

#: PyOpenGL's flags and defaults (PyOpenGL 3.1, OpenGL/__init__.py).
FLAGS = {
    "ERROR_CHECKING": True, "ERROR_LOGGING": False, "ERROR_ON_COPY": False,
    "ARRAY_SIZE_CHECKING": True, "STORE_POINTERS": True, "WARN_ON_FORMAT_UNAVAILABLE": False,
    "FORWARD_COMPATIBLE_ONLY": False, "SIZE_1_ARRAY_UNPACK": True, "USE_ACCELERATE": True,
    "CONTEXT_CHECKING": False, "FULL_LOGGING": False, "ALLOW_NUMPY_SCALARS": False,
    "UNSIGNED_BYTE_IMAGES_AS_STRING": True, "MODULE_ANNOTATIONS": False,
    "TYPE_ANNOTATIONS": False,
}
#: The flags glemu acts on; the rest are kept for programs that read them back.
EFFECTIVE = ("ERROR_CHECKING",)

__version__ = f"3.1.10+glemu{_glemu_version}"


def _environ_flag(name: str, default):
    value = os.environ.get(f"PYOPENGL_{name}")
    if value is None:
        return default
    return value.lower() in ("1", "true")


for _name, _default in FLAGS.items():
    if f"PYOPENGL_{_name}" in os.environ:
        setattr(_config, _name, _environ_flag(_name, _default))


def setPlatform(key: str) -> None:
    """PyOpenGL picks its GL platform with this; glemu has one (its own), so the choice is
    only recorded in ``PYOPENGL_PLATFORM`` as PyOpenGL records it."""
    os.environ["PYOPENGL_PLATFORM"] = key


#: ``from OpenGL import GL`` finds these as attributes (imported on first use).
SUBMODULES = ("GL", "GLU", "GLUT", "error", "arrays", "version", "constants", "constant",
              "extensions")


class _OpenGLModule(types.ModuleType):
    def __getattr__(self, name: str):
        if name in FLAGS:
            return getattr(_config, name, _environ_flag(name, FLAGS[name]))
        if name in SUBMODULES:
            import importlib

            return importlib.import_module(f"OpenGL.{name}")
        raise AttributeError(f"module 'OpenGL' (glemu) has no attribute {name!r}")

    def __setattr__(self, name: str, value) -> None:
        if name in FLAGS:
            setattr(_config, name, value)
        else:
            super().__setattr__(name, value)


sys.modules[__name__].__class__ = _OpenGLModule
