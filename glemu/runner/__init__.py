"""Running legacy PyOpenGL + GLUT programs unchanged on glemu.

``glemu run script.py`` (:mod:`glemu.runner.cli_run`) and :func:`run_script` run a script as
``__main__`` with ``import OpenGL...`` resolved to glemu (:mod:`glemu.runner.importhook`), in
a glfw window or headless, with a virtual clock and seeded randomness for deterministic frames
(:mod:`glemu.runner.session`).  Importing this package is cheap (the CLI imports it to build
its parser); the session machinery loads on first use.
"""
from __future__ import annotations

_LAZY = ("FrameNotReached", "Outcome", "RunOptions", "ScheduledEvent", "Session", "run_script")


def __getattr__(name: str):
    if name in _LAZY:
        from glemu.runner import session

        return getattr(session, name)
    raise AttributeError(f"module 'glemu.runner' has no attribute {name!r}")


__all__ = list(_LAZY)
