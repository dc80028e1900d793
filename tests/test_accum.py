"""The accumulation buffer (GL 2.1 section 4.2.4), differential against Mesa.

Mesa's EGL configs and FBOs have no accumulation buffer, so the reference is OSMesa (llvmpipe,
a 16-bit signed accumulation buffer, as Mesa's GLX visuals with GLUT_ACCUM), run in a
subprocess (tests/osmesa_reference.py) on the scenes of tests/accum_scenes.py.  glemu's
accumulation buffer rounds as Mesa's does, so frames are compared exactly: every channel of
every pixel equal.
"""
from __future__ import annotations

import os
import subprocess
import sys

import accum_scenes as S
import numpy as np
import pytest
from glut_harness import clean_env

import glemu
import glemu.GL as G

HERE = os.path.dirname(os.path.abspath(__file__))


@pytest.fixture(scope="module")
def mesa(tmp_path_factory):
    out = tmp_path_factory.mktemp("accum") / "ref.npz"
    subprocess.run([sys.executable, os.path.join(HERE, "osmesa_reference.py"), "accum_scenes",
                    str(out)], env=clean_env(), check=True, cwd=HERE, timeout=120)
    with np.load(out) as data:
        return {k: data[k] for k in data.files}


@pytest.fixture(scope="module")
def contexts():
    made = {True: glemu.Context(64, 64, accum=True, double_buffered=False),
            False: glemu.Context(64, 64, accum=False, double_buffered=False)}
    yield made
    for ctx in made.values():
        ctx.release()


def run_glemu(contexts, name):
    ctx = contexts[not name.endswith("_noaccum")]
    ctx.make_current()
    ctx.reset()
    extra = S.SCENES[name](G) or {}
    return ctx.read_pixels(), {k: np.asarray(v) for k, v in extra.items()}


@pytest.mark.parametrize("name", list(S.SCENES))
def test_scene_matches_mesa(mesa, contexts, name):
    frame, extra = run_glemu(contexts, name)
    expected = mesa[name]
    if name not in ("errors_noaccum", "attrib_and_errors"):  # these draw nothing
        assert int(np.count_nonzero(expected[..., :3])) > 0
    diff = np.abs(frame.astype(np.int16) - expected.astype(np.int16))
    assert int(diff.max()) == 0, (
        f"{int(np.count_nonzero(diff.max(axis=2)))} pixels differ, by up to {int(diff.max())}")
    keys = {k.split(".", 1)[1] for k in mesa if k.startswith(name + ".")}
    assert keys == set(extra)
    for key in keys:
        np.testing.assert_allclose(extra[key], mesa[f"{name}.{key}"], rtol=0, atol=1e-6,
                                   err_msg=f"{name}: {key}")


def test_multisampled_framebuffer_accumulates_the_resolved_colours(mesa):
    """With GLUT_MULTISAMPLE the accumulation buffer reads the resolved colour buffer and
    RETURN writes every sample: a scene without edges gives Mesa's single-sampled frame."""
    ctx = glemu.Context(64, 64, accum=True, double_buffered=False, samples=4)
    try:
        S.load_mult_add(G)
        frame = ctx.read_pixels()
    finally:
        ctx.release()
    assert np.array_equal(frame, mesa["load_mult_add"])


def test_no_accumulation_buffer_by_default():
    ctx = glemu.Context(8, 8)
    try:
        assert ctx.framebuffer.accum is None
        assert int(G.glGetIntegerv(G.GL_ACCUM_GREEN_BITS)) == 0
    finally:
        ctx.release()


def test_multisampled_read_with_the_scissor_test_on_resolves_everything():
    """Blits are scissored: the resolve before a read must not be (a shared-code fix)."""
    ctx = glemu.Context(16, 16, samples=4)
    try:
        G.glClearColor(1.0, 0.0, 0.0, 1.0)
        G.glClear(G.GL_COLOR_BUFFER_BIT)
        G.glEnable(G.GL_SCISSOR_TEST)
        G.glScissor(0, 0, 4, 4)
        G.glClearColor(0.0, 1.0, 0.0, 1.0)
        G.glClear(G.GL_COLOR_BUFFER_BIT)
        frame = ctx.read_pixels()
        assert tuple(frame[0, 15]) == (255, 0, 0, 255)
        assert tuple(frame[15, 0]) == (0, 255, 0, 255)
        G.glClearColor(0.0, 0.0, 1.0, 1.0)
        G.glClear(G.GL_COLOR_BUFFER_BIT)  # the scissor test still on after the read
        assert tuple(ctx.read_pixels()[0, 15]) == (255, 0, 0, 255)
    finally:
        ctx.release()
