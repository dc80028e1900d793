"""``import OpenGL...`` resolved to glemu: the import hook behind ``glemu run`` and
``glemu.install()``.

A finder first on ``sys.meta_path`` answers every ``OpenGL`` and ``OpenGL.*`` import:

=============================  ====================================================
``OpenGL``                     :mod:`glemu.runner.opengl` (PyOpenGL's flags, forwarded to
                               :mod:`glemu.config`)
``OpenGL.GL``                  :mod:`glemu.GL`
``OpenGL.GLU``                 :mod:`glemu.GLU`
``OpenGL.GLUT``                :mod:`glemu.GLUT`
``OpenGL.GLUT.freeglut`` ...   glemu.GLUT's names (``special``, ``fonts``, ``osx`` too)
``OpenGL.GLU.quadrics`` ...    glemu.GLU's names (``projection``, ``tess``, ``glunurbs`` too)
``OpenGL.error``               :mod:`glemu.error`
``OpenGL.GL.shaders``          shader helpers that raise NotEmulatedError
``OpenGL.arrays`` (``vbo``)    :mod:`glemu.runner.opengl.arrays`
``OpenGL.version``,            PyOpenGL's small helper modules
``OpenGL.constants``, ...
``OpenGL.GL.ARB.<ext>``,       made from the Khronos registry by
``OpenGL.GL.<VENDOR>.<ext>``,  :mod:`glemu.runner.extension_modules`: PyOpenGL's names,
``OpenGL.GL.VERSION.GL_x_y``,  glemu's functions (or NotEmulatedError-raising ones), and
``OpenGL.raw.GL.*`` likewise   ``glInit<Ext>()`` answering from glemu's GL_EXTENSIONS
=============================  ====================================================

An extension or version the registry does not know, and any other ``OpenGL.*`` module, raises
ModuleNotFoundError saying so (an ImportError, so ``try: import OpenGL.X`` / ``except
ImportError`` works as with PyOpenGL missing a module).  PyOpenGL itself is never imported.
"""
from __future__ import annotations

import importlib
import importlib.abc
import importlib.machinery
import sys
import warnings
from types import ModuleType

#: ``OpenGL`` module name -> the glemu module that is imported for it.
ALIASES: dict[str, str] = {
    "OpenGL": "glemu.runner.opengl",
    "OpenGL.GL": "glemu.GL",
    "OpenGL.GLU": "glemu.GLU",
    "OpenGL.GLUT": "glemu.GLUT",
    "OpenGL.GLUT.freeglut": "glemu.runner.opengl.glut_parts",
    "OpenGL.GLUT.special": "glemu.runner.opengl.glut_parts",
    "OpenGL.GLUT.fonts": "glemu.runner.opengl.glut_parts",
    "OpenGL.GLUT.osx": "glemu.runner.opengl.glut_parts",
    "OpenGL.GLU.projection": "glemu.runner.opengl.glu_parts",
    "OpenGL.GLU.quadrics": "glemu.runner.opengl.glu_parts",
    "OpenGL.GLU.tess": "glemu.runner.opengl.glu_parts",
    "OpenGL.GLU.glunurbs": "glemu.runner.opengl.glu_parts",
    "OpenGL.error": "glemu.error",
    "OpenGL.GL.shaders": "glemu.runner.opengl.shaders",
    "OpenGL.arrays": "glemu.runner.opengl.arrays",
    "OpenGL.arrays.vbo": "glemu.runner.opengl.arrays.vbo",
    "OpenGL.version": "glemu.runner.opengl.version",
    "OpenGL.constants": "glemu.runner.opengl.constants",
    "OpenGL.constant": "glemu.runner.opengl.constant",
    "OpenGL.extensions": "glemu.runner.opengl.extensions",
}


def _is_opengl(name: str) -> bool:
    return name == "OpenGL" or name.startswith("OpenGL.")


class _AliasLoader(importlib.abc.Loader):
    """Hands back an already-imported glemu module under its ``OpenGL`` name."""

    def __init__(self, alias: str, target: str) -> None:
        self.alias = alias
        self.target = target
        self._module: ModuleType | None = None
        self._spec = None

    def create_module(self, spec):
        module = importlib.import_module(self.target)
        self._module, self._spec = module, module.__spec__
        return module

    def exec_module(self, module) -> None:
        # module_from_spec set __spec__ to the OpenGL alias's spec: give the glemu module its
        # own back (its name, loader and file are untouched).
        module.__spec__ = self._spec
        # ``from OpenGL.GL import shaders`` looks the submodule up as an attribute, or imports
        # it under the module's real name (glemu.GL.shaders, which does not exist): so the
        # alias children of a glemu package are imported with it and set as attributes.
        alias = self.alias
        for child in ALIASES:
            head, _, tail = child.rpartition(".")
            if head == alias and not hasattr(module, tail) and \
                    not ALIASES[alias].startswith("glemu.runner.opengl"):
                setattr(module, tail, importlib.import_module(child))


class _MadeLoader(importlib.abc.Loader):
    """Hands back a module made for the ``OpenGL`` name (an extension or version module)."""

    def __init__(self, make) -> None:
        self._make = make

    def create_module(self, spec):
        return self._make()

    def exec_module(self, module) -> None:
        pass


def _registry_spec(fullname: str):
    """The spec of ``OpenGL.GL.<VENDOR>[.<name>]`` / ``OpenGL.raw[.GL[.<VENDOR>[.<name>]]]``,
    None when ``fullname`` is not of that form; ModuleNotFoundError for a module of that form
    the Khronos registry does not know."""
    from glemu.runner import extension_modules as XM

    parts = fullname.split(".")
    raw = parts[1:2] == ["raw"]
    if raw:
        del parts[1]
        if len(parts) < 3:                  # OpenGL.raw, OpenGL.raw.GL
            if parts[1:] not in ([], ["GL"]):
                return None
            return importlib.machinery.ModuleSpec(
                fullname, _MadeLoader(lambda: XM.make_package(fullname)), is_package=True)
    if len(parts) not in (3, 4) or parts[1] != "GL" or parts[2] not in XM.vendors():
        return None
    if len(parts) == 3:
        return importlib.machinery.ModuleSpec(
            fullname, _MadeLoader(lambda: XM.make_package(fullname)), is_package=True)
    vendor, name = parts[2], parts[3]
    if not XM.known(vendor, name):
        raise ModuleNotFoundError(
            f"No module named {fullname!r}: the Khronos registry has no desktop GL "
            f"{'version' if vendor == 'VERSION' else 'extension'} "
            f"{XM.registry_key(vendor, name) or name!r}", name=fullname)
    return importlib.machinery.ModuleSpec(
        fullname, _MadeLoader(lambda: XM.make_module(fullname, vendor, name, raw)))


class OpenGLFinder(importlib.abc.MetaPathFinder):
    """The meta path finder that maps the ``OpenGL`` package onto glemu."""

    def find_spec(self, fullname, path=None, target=None):
        if not _is_opengl(fullname):
            return None
        target_name = ALIASES.get(fullname)
        if target_name is None:
            spec = _registry_spec(fullname)
            if spec is not None:
                return spec
            raise ModuleNotFoundError(
                f"No module named {fullname!r}: glemu does not emulate it (glemu provides "
                f"{', '.join(sorted(ALIASES))})", name=fullname)
        is_package = any(other.startswith(fullname + ".") for other in ALIASES)
        return importlib.machinery.ModuleSpec(fullname, _AliasLoader(fullname, target_name),
                                              is_package=is_package)


_FINDER = OpenGLFinder()


def installed() -> bool:
    return _FINDER in sys.meta_path


def _evict_pyopengl() -> list[str]:
    names = [n for n in sys.modules if _is_opengl(n)]
    for n in names:
        del sys.modules[n]
    return names


def install() -> None:
    """Make ``import OpenGL`` (and its submodules) give glemu's modules from now on.

    Modules that imported the real PyOpenGL before this keep it; a warning says so when
    PyOpenGL was already imported.
    """
    if installed():
        return
    if _evict_pyopengl():
        warnings.warn("glemu.install(): PyOpenGL was imported already; code that imported it "
                      "before keeps using it", RuntimeWarning, stacklevel=2)
    sys.meta_path.insert(0, _FINDER)


def uninstall() -> None:
    """Undo :func:`install`: ``OpenGL`` imports find PyOpenGL (if installed) again."""
    while _FINDER in sys.meta_path:
        sys.meta_path.remove(_FINDER)
    for n in [n for n in sys.modules if _is_opengl(n)]:
        del sys.modules[n]


class installed_for_run:
    """Context manager for one script run: the hook installed and every ``OpenGL`` module
    entry (the real PyOpenGL's too, e.g. in a test process) set aside, then put back."""

    def __enter__(self) -> installed_for_run:
        self._saved = {n: m for n, m in sys.modules.items() if _is_opengl(n)}
        for n in self._saved:
            del sys.modules[n]
        self._was_installed = installed()
        if not self._was_installed:
            sys.meta_path.insert(0, _FINDER)
        return self

    def __exit__(self, *exc: object) -> None:
        if not self._was_installed:
            while _FINDER in sys.meta_path:
                sys.meta_path.remove(_FINDER)
        for n in [n for n in sys.modules if _is_opengl(n)]:
            del sys.modules[n]
        sys.modules.update(self._saved)


__all__ = ["ALIASES", "OpenGLFinder", "install", "installed", "installed_for_run", "uninstall"]
