"""Headless and windowed GL backends: each gives glemu a moderngl context and a proc-address loader.

Selection (``open_headless``): ``GLEMU_BACKEND`` = ``egl`` | ``osmesa`` picks one; unset, EGL is
tried first and OSMesa is used, with a warning, when EGL cannot start.
"""
from __future__ import annotations

import os
import warnings
from typing import Callable

from glemu.backends.base import Backend
from glemu.error import BackendUnavailable

_tried: list[tuple[str, str | None]] = []
_last_backend: Backend | None = None
#: One headless GL context per backend kind, shared by every glemu.Context of the process.
#: (EGL displays are per-process singletons: terminating one context's display on release
#: would take the others with it, and sharing also lets all contexts share compiled programs.)
_shared: dict[str, Backend] = {}


def _factories() -> dict[str, Callable[[], Backend]]:
    from glemu.backends.egl import EGLBackend
    from glemu.backends.osmesa import OSMesaBackend

    return {"egl": EGLBackend, "osmesa": OSMesaBackend}


def open_headless(name: str | None = None) -> Backend:
    """Start a headless backend: ``name``, else ``$GLEMU_BACKEND``, else EGL then OSMesa."""
    global _last_backend
    factories = _factories()
    choice = (name or os.environ.get("GLEMU_BACKEND", "")).strip().lower()
    if choice and choice not in factories:
        raise BackendUnavailable(
            f"unknown backend {choice!r} (GLEMU_BACKEND); choose one of {', '.join(factories)}"
        )
    order = [choice] if choice else ["egl", "osmesa"]
    errors = []
    for key in order:
        backend = _shared.get(key)
        if backend is None:
            try:
                backend = factories[key]()
            except Exception as exc:  # noqa: BLE001 - each failure is reported below
                _tried.append((key, f"{type(exc).__name__}: {exc}"))
                errors.append(f"  {key}: {type(exc).__name__}: {exc}")
                continue
            _tried.append((key, None))
        if errors and not choice:
            warnings.warn(
                f"glemu: EGL could not start, using {key} instead:\n" + "\n".join(errors),
                RuntimeWarning,
                stacklevel=3,
            )
        _last_backend = backend
        backend.shared = True
        _shared[key] = backend
        return backend
    raise BackendUnavailable(
        "no headless OpenGL backend could start. Tried:\n"
        + "\n".join(errors)
        + "\nInstall Mesa's EGL (Debian/Ubuntu: apt-get install libegl1 libegl-mesa0 "
        "libgl1-mesa-dri) or OSMesa (apt-get install libosmesa6)."
    )


def describe() -> dict:
    """The backend in use, the GL renderer and version behind it, and what was tried."""
    backend = _last_backend
    if backend is None:
        try:
            backend = open_headless()
        except BackendUnavailable as exc:
            return {"backend": None, "renderer": None, "version": None,
                    "tried": list(_tried), "error": str(exc)}
    info = backend.ctx.info
    return {
        "backend": backend.name,
        "renderer": info.get("GL_RENDERER"),
        "version": info.get("GL_VERSION"),
        "vendor": info.get("GL_VENDOR"),
        "tried": list(_tried),
    }


__all__ = ["Backend", "open_headless", "describe"]
