"""PyOpenGL's version and extension modules, made from the Khronos registry for glemu's import
hook: ``OpenGL.GL.ARB.vertex_buffer_object``, ``OpenGL.GL.EXT.blend_color``,
``OpenGL.GL.VERSION.GL_1_3``, ``OpenGL.raw.GL.VERSION.GL_1_1`` ...

A module exports PyOpenGL's names for it (what the registry's <feature> or <extension> requires,
PyOpenGL's type constants, and its few hand-written additions, glemu/runner/pyopengl_layout.py):

- each token, with the registry's value;
- each command: glemu's own function where glemu emulates it or the core command the registry
  names as its alias (``glActiveTextureARB`` is glemu's ``glActiveTexture``); otherwise a
  function that raises NotEmulatedError naming the command, and whose truth value is False (so
  ``bool(glGenBuffersARB)``, PyOpenGL's "is this entry point available", is answered honestly);
- ``glInit<Name><VENDOR>()`` (not in ``OpenGL.raw`` modules): whether the current context's
  GL_EXTENSIONS lists the extension (for a version module: whether GL_VERSION is that version or
  later), as PyOpenGL's does.

``OpenGL.raw`` modules give the same functions (glemu's, with PyOpenGL's wrapped argument
conventions), and no glInit function.
"""
from __future__ import annotations

from types import ModuleType

from glemu import _registry as REG
from glemu._constant import Constant
from glemu.runner import pyopengl_layout as LAYOUT

_VERSION = "VERSION"


def vendors() -> frozenset[str]:
    """The vendor packages: ``ARB``, ``EXT``, ``NV`` ... and ``VERSION``."""
    return frozenset(k.split("_", 2)[1] for k in REG.EXTENSIONS) | {_VERSION}


def registry_key(vendor: str, name: str) -> str:
    """``("ARB", "multitexture")`` -> ``GL_ARB_multitexture``; ``("VERSION", "GL_1_3")`` ->
    ``GL_VERSION_1_3``."""
    if vendor == _VERSION:
        return "GL_VERSION_" + name[3:] if name.startswith("GL_") else ""
    return f"GL_{vendor}_{name}"


def init_name(vendor: str, name: str) -> str:
    """PyOpenGL's availability function: ``glInit`` + each ``_``-separated part of the module
    name title-cased + the vendor (``glInitVertexBufferObjectARB``, ``glInitGl13VERSION``)."""
    return "glInit" + "".join(part.title() for part in name.split("_")) + vendor


def known(vendor: str, name: str) -> bool:
    key = registry_key(vendor, name)
    return key in REG.FEATURES or key in REG.EXTENSIONS


def _requires(key: str) -> tuple[list[str], list[str]]:
    enums, commands = REG.FEATURES.get(key) or REG.EXTENSIONS[key]
    return enums.split(), commands.split()


def _extension_string_name(key: str) -> str:
    """The name ``OpenGL.extensions.hasGLExtension`` is asked about (PyOpenGL's spelling)."""
    return "GL_VERSION_GL_" + key[len("GL_VERSION_"):] if key.startswith("GL_VERSION_") else key


def _token(name: str, registry_name: str, gl: ModuleType) -> Constant:
    mine = getattr(gl, name, None)
    if isinstance(mine, Constant):
        return mine
    return Constant(name, REG.VALUES[registry_name])


def entry_point(name: str, key: str, gl: ModuleType):
    """glemu's function for command ``name`` (its own, or the core command the registry makes it
    an alias of), or a NotEmulatedFunction named ``name``."""
    from glemu.GL._not_emulated import NotEmulatedFunction, emulated

    own = getattr(gl, name, None)
    if emulated(own):
        return own
    core = REG.ALIASES.get(name)
    if core is not None and emulated(getattr(gl, core, None)):
        return getattr(gl, core)
    if own is not None:
        return own
    detail = f"{key}; alias of {core}" if core else key
    return NotEmulatedFunction(name, detail)


def _init_function(name: str, key: str):
    spelled = _extension_string_name(key)

    def init() -> bool:
        # (the submodule itself: ``from glemu.runner.opengl import extensions`` would go through
        # the OpenGL package's attribute lookup, which imports whatever ``OpenGL.extensions`` is)
        from glemu.runner.opengl.extensions import hasGLExtension

        return hasGLExtension(spelled)

    init.__name__ = init.__qualname__ = name
    init.__doc__ = f"Whether the current context offers {spelled} (as PyOpenGL's {name})."
    return init


def names(vendor: str, name: str, raw: bool = False) -> dict[str, object]:
    """The names module ``OpenGL[.raw].GL.<vendor>.<name>`` exports, built on glemu.GL."""
    import glemu.GL as gl

    key = registry_key(vendor, name)
    out: dict[str, object] = {}
    for included in LAYOUT.INCLUDES.get(key, ()):
        inc_vendor, inc_name = _split(included)
        out.update(names(inc_vendor, inc_name, raw))
    for pyname, regname in REG.TYPE_CONSTANTS.items():
        out[pyname] = _token(pyname, regname, gl)
    enums, commands = _requires(key)
    for e in enums:
        out[e] = _token(e, e, gl)
    for pyname, regname in LAYOUT.EXTRA_TOKENS.get(key, {}).items():
        out[pyname] = _token(pyname, regname, gl)
    for c in commands + list(LAYOUT.EXTRA_COMMANDS.get(key, ())):
        out[c] = entry_point(c, key, gl)
    if not raw:
        out[init_name(vendor, name)] = _init_function(init_name(vendor, name), key)
    return out


def _split(key: str) -> tuple[str, str]:
    if key.startswith("GL_VERSION_"):
        return _VERSION, "GL_" + key[len("GL_VERSION_"):]
    _, vendor, name = key.split("_", 2)
    return vendor, name


def make_module(fullname: str, vendor: str, name: str, raw: bool) -> ModuleType:
    key = registry_key(vendor, name)
    module = ModuleType(fullname, f"OpenGL {'version' if vendor == _VERSION else 'extension'} "
                                  f"{vendor}.{name} ({key}), as glemu gives it: "
                                  "see glemu.runner.extension_modules.")
    exported = names(vendor, name, raw)
    module.__dict__.update(exported)
    module._EXTENSION_NAME = _extension_string_name(key)  # type: ignore[attr-defined]
    module.__all__ = sorted(exported)  # type: ignore[attr-defined]
    return module


def make_package(fullname: str) -> ModuleType:
    module = ModuleType(fullname, "A package of PyOpenGL's version / extension modules, as glemu "
                                  "gives them (see glemu.runner.extension_modules).")
    module.__path__ = []  # type: ignore[attr-defined]
    return module


__all__ = ["entry_point", "init_name", "known", "make_module", "make_package", "names",
           "registry_key", "vendors"]
