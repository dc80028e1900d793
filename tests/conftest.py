"""Shared fixtures: one Mesa reference + glemu context pair for the session (the differential
harness), so programs compile once."""
from __future__ import annotations

import os
import sys

import pytest

sys.path.insert(0, os.path.dirname(__file__))
import mesa_reference  # noqa: E402,F401  (PyOpenGL must pick its EGL platform first)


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
