"""Attribute stacks (GL 2.1 specification, section 6.1.14)."""
from __future__ import annotations

from glemu.commands import attrib as A
from glemu.GL._immediate import _ctx


def glPushAttrib(mask):
    return _ctx().call("glPushAttrib", A.push_attrib, int(mask))


def glPopAttrib():
    return _ctx().call("glPopAttrib", A.pop_attrib)


def glPushClientAttrib(mask):
    return _ctx().call("glPushClientAttrib", A.push_client_attrib, int(mask), compiled=False)


def glPopClientAttrib():
    return _ctx().call("glPopClientAttrib", A.pop_client_attrib, compiled=False)
