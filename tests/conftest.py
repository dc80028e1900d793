"""Shared fixtures: one Mesa reference + glemu context pair for the session (the differential
harness), so programs compile once."""
from __future__ import annotations

import os
import sys

import pytest

sys.path.insert(0, os.path.dirname(__file__))
import mesa_reference  # noqa: E402,F401  (PyOpenGL must pick its EGL platform first)

# Load glemu's modules before any in-process pytester run takes its sys.modules snapshot:
# modules first imported inside such a run are dropped after it, and a second copy of
# glemu.context (with its own immediate-mode recorder) would then coexist with the first.
import glemu.context  # noqa: E402,F401
import glemu.GL  # noqa: E402,F401
import glemu.GLU  # noqa: E402,F401
import glemu.GLUT  # noqa: E402,F401


@pytest.fixture(scope="session")
def diff():
    from differential import Differential

    d = Differential(64, 64)
    yield d
    d.close()


@pytest.fixture(scope="session")
def diff96():
    from differential import Differential

    d = Differential(96, 96)
    yield d
    d.close()
