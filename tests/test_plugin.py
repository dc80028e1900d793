"""The glemu pytest plugin, exercised through pytest's own ``pytester``.

The inner runs load the plugin with ``-p glemu.testing.plugin`` (it is auto-loaded through the
``pytest11`` entry point only when glemu is pip-installed; the plugin guards against both).
Baseline and comparison tests need no GL; the ones that need a real ``glemu.Context`` skip
when it is not available.
"""
from __future__ import annotations

import os
import sys
import textwrap
import types
from pathlib import Path
from typing import Any, ClassVar

import numpy as np
import pytest

import glemu
from glemu.testing.compare import load_image, save_png

pytest_plugins = ["pytester"]

REPO_ROOT = Path(__file__).resolve().parents[1]
PLUGIN = ("-p", "glemu.testing.plugin")
# Unrelated plugins that may be installed; hypothesis alone adds ~0.7 s to every inner run.
QUIET = ("-p", "no:cacheprovider", "-p", "no:hypothesispytest", "-p", "no:benchmark")

INNER_HELPERS = """
import numpy as np
import pytest

def img(v, off=0, size=(8, 8)):
    a = np.full((size[1], size[0], 4), v, np.uint8)
    a[..., 3] = 255
    if off:
        a[2, 3, 0] = v + off
    return a
"""


def image(v: int, off: int = 0, size: tuple = (8, 8)) -> np.ndarray:
    """Same as the inner ``img`` helper."""
    a = np.full((size[1], size[0], 4), v, np.uint8)
    a[..., 3] = 255
    if off:
        a[2, 3, 0] = v + off
    return a


@pytest.fixture
def inner(pytester: pytest.Pytester, monkeypatch: pytest.MonkeyPatch) -> pytest.Pytester:
    """A pytester whose runs (and xdist workers) can import this checkout's glemu."""
    monkeypatch.setenv("PYTHONPATH", os.pathsep.join(
        [str(REPO_ROOT), *filter(None, [os.environ.get("PYTHONPATH")])]))
    monkeypatch.delenv("GLEMU_ARTIFACTS", raising=False)
    return pytester


def bare_run(pytester: pytest.Pytester, *args: str) -> pytest.RunResult:
    """An inner run that does not name the plugin itself."""
    return pytester.runpytest(*QUIET, *args)


def run(pytester: pytest.Pytester, *args: str) -> pytest.RunResult:
    """An inner run with the plugin and a known artifacts folder."""
    return bare_run(pytester, *PLUGIN, "--glemu-artifacts", str(pytester.path / "artifacts"),
                    *args)


def write_tests(pytester: pytest.Pytester, body: str, name: str = "test_render") -> Path:
    return pytester.makepyfile(**{name: INNER_HELPERS + textwrap.dedent(body)})


def baseline(pytester: pytest.Pytester, name: str, arr: np.ndarray) -> Path:
    return save_png(arr, pytester.path / "baselines" / f"{name}.png")


def good_and_bad_baselines(pytester: pytest.Pytester) -> list[Path]:
    """Baselines for GOOD_AND_BAD: all three hold ``image(100)``."""
    return [baseline(pytester, name, image(100)) for name in ("good", "bad", "tolerated")]


GOOD_AND_BAD = """
def test_good(assert_matches_baseline):
    assert_matches_baseline(img(100), "good")

def test_bad(assert_matches_baseline):
    assert_matches_baseline(img(100, off=50), "bad")

def test_bad_but_tolerated(image_baseline):
    result = image_baseline.check(img(100, off=50), "tolerated", max_diff=50)
    assert result.max_diff == 50
"""


# --------------------------------------------------------------------------- comparisons

def test_passing_and_failing_comparisons(inner: pytest.Pytester) -> None:
    good_and_bad_baselines(inner)
    write_tests(inner, GOOD_AND_BAD)
    result = run(inner)
    result.assert_outcomes(passed=2, failed=1)
    art = inner.path / "artifacts" / "test_render.py_test_bad"
    result.stdout.fnmatch_lines([
        "*ImageMismatch: image 'bad' does not match baseline *baselines*bad.png*",
        "*max channel diff:  50*",
        "*pixels > 1: * 1 of 64 *",
        f"*expected: {art / 'bad-expected.png'}",
        f"*actual: * {art / 'bad-actual.png'}",
        f"*diff: * {art / 'bad-diff.png'}",
        "*rerun with --glemu-update-baselines to accept the new image*",
    ])
    assert sorted(p.name for p in art.iterdir()) == [
        "bad-actual.png", "bad-diff.png", "bad-expected.png"]
    assert np.array_equal(load_image(art / "bad-actual.png"), image(100, off=50))
    assert sorted(p.name for p in (inner.path / "artifacts").iterdir()) == ["test_render.py_test_bad"]


def test_artifacts_dir_from_environment(inner: pytest.Pytester,
                                        monkeypatch: pytest.MonkeyPatch) -> None:
    baseline(inner, "bad", image(100))
    write_tests(inner, "def test_bad(assert_matches_baseline):\n"
                       "    assert_matches_baseline(img(100, off=50), 'bad')\n")
    monkeypatch.setenv("GLEMU_ARTIFACTS", str(inner.path / "from-env"))
    bare_run(inner, *PLUGIN).assert_outcomes(failed=1)
    assert (inner.path / "from-env" / "test_render.py_test_bad" / "bad-diff.png").is_file()


# --------------------------------------------------------------------------- baselines

def test_missing_baseline_fails_with_its_path(inner: pytest.Pytester) -> None:
    write_tests(inner, "def test_new(assert_matches_baseline):\n"
                       "    assert_matches_baseline(img(30), 'scenes/new')\n")
    target = inner.path / "baselines" / "scenes" / "new.png"
    result = run(inner)
    result.assert_outcomes(failed=1)
    result.stdout.fnmatch_lines([
        f"*MissingBaseline: baseline 'scenes/new' does not exist: {target}",
        "*actual: * *test_render.py_test_new*scenes_new-actual.png",
        "*rerun with --glemu-update-baselines to write it*",
    ])
    assert not target.exists()

    result = run(inner, "--glemu-update-baselines")
    result.assert_outcomes(passed=1)
    result.stdout.fnmatch_lines(["*glemu baselines written*", f"created {target}"])
    assert np.array_equal(load_image(target), image(30))
    run(inner).assert_outcomes(passed=1)


def test_update_rewrites_only_failing_baselines(inner: pytest.Pytester) -> None:
    good, bad, tolerated = good_and_bad_baselines(inner)
    for path in (good, bad, tolerated):
        os.utime(path, ns=(1_000_000_000, 1_000_000_000))
    good_bytes, tolerated_bytes = good.read_bytes(), tolerated.read_bytes()
    write_tests(inner, GOOD_AND_BAD)

    result = run(inner, "--glemu-update-baselines")
    result.assert_outcomes(passed=3)
    result.stdout.fnmatch_lines(["*glemu baselines written*", f"updated {bad}"])
    for untouched, original in ((good, good_bytes), (tolerated, tolerated_bytes)):
        result.stdout.no_fnmatch_line(f"*{untouched}*")
        assert untouched.read_bytes() == original
        assert untouched.stat().st_mtime_ns == 1_000_000_000
    assert np.array_equal(load_image(bad), image(100, off=50))
    assert not (inner.path / "artifacts").exists()  # no failure evidence in update mode
    run(inner).assert_outcomes(passed=3)


def test_update_rewrites_size_mismatch(inner: pytest.Pytester) -> None:
    path = baseline(inner, "sized", image(10, size=(4, 4)))
    write_tests(inner, "def test_sized(assert_matches_baseline):\n"
                       "    assert_matches_baseline(img(10), 'sized')\n")
    run(inner).stdout.fnmatch_lines(["*differ in size: actual is 8x8, expected is 4x4*"])
    run(inner, "--glemu-update-baselines").assert_outcomes(passed=1)
    assert load_image(path).shape == (8, 8, 4)


def test_bad_baseline_names_rejected(inner: pytest.Pytester) -> None:
    write_tests(inner, """
        @pytest.mark.parametrize("name", ["../escape", "/abs", ""])
        def test_name(assert_matches_baseline, name):
            with pytest.raises(ValueError, match="baseline name"):
                assert_matches_baseline(img(1), name)
        """)
    run(inner).assert_outcomes(passed=3)


# --------------------------------------------------------------------------- xdist

def test_xdist_two_workers(inner: pytest.Pytester) -> None:
    pytest.importorskip("xdist")
    good_and_bad_baselines(inner)
    body = GOOD_AND_BAD + """
@pytest.mark.parametrize("i", range(6))
def test_many(assert_matches_baseline, i):
    assert_matches_baseline(img(100, off=40 + i), "bad")

def test_worker_is_set():
    import os
    assert os.environ["PYTEST_XDIST_WORKER"].startswith("gw")
"""
    write_tests(inner, body, name="test_one")
    write_tests(inner, body, name="test_two")
    result = run(inner, "-p", "xdist", "-n", "2")
    result.assert_outcomes(passed=6, failed=14)
    art = inner.path / "artifacts"
    folders = sorted(p.name for p in art.iterdir())
    expected = sorted(
        f"{mod}.py_{test}" for mod in ("test_one", "test_two")
        for test in ["test_bad", *(f"test_many_{i}" for i in range(6))]
    )
    assert folders == expected  # one folder per failing test, none shared between workers
    for mod in ("test_one", "test_two"):
        for i in range(6):
            actual = load_image(art / f"{mod}.py_test_many_{i}" / "bad-actual.png")
            assert actual[2, 3, 0] == 140 + i


def test_xdist_update_baselines(inner: pytest.Pytester) -> None:
    pytest.importorskip("xdist")
    good, bad, _tolerated = good_and_bad_baselines(inner)
    good_bytes = good.read_bytes()
    write_tests(inner, GOOD_AND_BAD + """
@pytest.mark.parametrize("i", range(4))
def test_new(assert_matches_baseline, i):
    assert_matches_baseline(img(10 * i), f"new{i}")
""")
    result = run(inner, "-p", "xdist", "-n", "2", "--glemu-update-baselines")
    result.assert_outcomes(passed=7)
    result.stdout.fnmatch_lines(["*glemu baselines written*"])
    for i in range(4):
        assert f"created {inner.path / 'baselines' / f'new{i}.png'}" in result.stdout.str()
    assert f"updated {bad}" in result.stdout.str()
    assert good.read_bytes() == good_bytes


# --------------------------------------------------------------------------- registration

def _fake_entry_point(pytester: pytest.Pytester) -> None:
    """Pretend glemu is pip-installed: a dist-info advertising the pytest11 entry point."""
    dist = pytester.mkpydir("site") / "glemu_fake-0.0.dist-info"
    dist.mkdir()
    (dist / "METADATA").write_text("Metadata-Version: 2.1\nName: glemu-fake\nVersion: 0.0\n")
    (dist / "entry_points.txt").write_text("[pytest11]\nglemu = glemu.testing.plugin\n")
    pytester.syspathinsert(pytester.path / "site")


def test_double_registration_is_harmless(inner: pytest.Pytester) -> None:
    _fake_entry_point(inner)
    write_tests(inner, "def test_fixture(image_baseline):\n    assert image_baseline.update\n")
    # auto-loaded (entry point) only; plus -p; plus pytest_plugins in a conftest
    bare_run(inner, "--glemu-update-baselines").assert_outcomes(passed=1)
    run(inner, "--glemu-update-baselines").assert_outcomes(passed=1)
    run(inner, "-p", "glemu.testing.plugin", "--glemu-update-baselines").assert_outcomes(passed=1)
    inner.makeconftest("pytest_plugins = ['glemu.testing.plugin']\n")
    bare_run(inner, "--glemu-update-baselines").assert_outcomes(passed=1)
    run(inner, "--glemu-update-baselines").assert_outcomes(passed=1)


def test_conftest_pytest_plugins_without_entry_point(inner: pytest.Pytester) -> None:
    inner.makeconftest("pytest_plugins = ['glemu.testing.plugin']\n")
    write_tests(inner, "def test_fixture(image_baseline):\n    assert not image_baseline.update\n")
    bare_run(inner).assert_outcomes(passed=1)


# --------------------------------------------------------------------------- glemu_context

class FakeContext:
    """Stands in for ``glemu.Context`` to test the fixture's bookkeeping without GL."""

    log: ClassVar[list[Any]] = []
    pending: ClassVar[list[int]] = []

    def __init__(self, width: int, height: int, backend: Any = None) -> None:
        self.width, self.height = width, height
        FakeContext.log.append(("init", width, height, backend))

    def make_current(self) -> None:
        FakeContext.log.append("make_current")

    def release(self) -> None:
        FakeContext.log.append("release")

    def gl_error(self) -> int:
        return FakeContext.pending.pop(0) if FakeContext.pending else 0

    def read_pixels(self) -> np.ndarray:
        return np.zeros((self.height, self.width, 4), np.uint8)


@pytest.fixture
def fake_context(monkeypatch: pytest.MonkeyPatch) -> type:
    FakeContext.log = []
    FakeContext.pending = []
    monkeypatch.setattr(glemu, "Context", FakeContext, raising=False)
    return FakeContext


def test_context_fixture_size_current_release(inner: pytest.Pytester, fake_context: type) -> None:
    write_tests(inner, """
        def test_default(glemu_context):
            assert glemu_context.read_pixels().shape == (256, 256, 4)

        @pytest.mark.glemu_size(64, 32)
        def test_marked(glemu_context):
            assert glemu_context.read_pixels().shape == (32, 64, 4)
        """)
    run(inner, "--glemu-backend", "fake").assert_outcomes(passed=2)
    assert fake_context.log == [
        ("init", 256, 256, "fake"), "make_current", "make_current", "release",
        ("init", 64, 32, "fake"), "make_current", "make_current", "release",
    ]


def test_context_fixture_reports_gl_errors(inner: pytest.Pytester, fake_context: type) -> None:
    write_tests(inner, """
        import glemu

        def test_leaves_error(glemu_context):
            glemu.Context.pending[:] = [0x0502, 0x0500]

        def test_clean(glemu_context):
            pass
        """)
    result = run(inner)
    result.assert_outcomes(passed=2, errors=1)
    result.stdout.fnmatch_lines([
        ("*glemu_context: GL error pending after the test: "
        "GL_INVALID_OPERATION (0x0502), GL_INVALID_ENUM (0x0500)*"),
    ])
    assert fake_context.log.count("release") == 2

    fake_context.pending[:] = [0x0501]  # pending before the first test starts
    result = run(inner, "-k", "clean")
    result.assert_outcomes(errors=1)
    result.stdout.fnmatch_lines(["*GL error pending before the test: GL_INVALID_VALUE*"])


def test_context_fixture_bad_marker(inner: pytest.Pytester, fake_context: type) -> None:
    write_tests(inner, """
        @pytest.mark.glemu_size(64)
        def test_bad(glemu_context):
            pass
        """)
    result = run(inner)
    result.assert_outcomes(errors=1)
    result.stdout.fnmatch_lines(["*glemu_size needs two positive ints*"])


def test_run_script_fixture(inner: pytest.Pytester, monkeypatch: pytest.MonkeyPatch) -> None:
    calls: list[Any] = []

    def run_script(path, *, frames=1, size=None, argv=(), seed=0):  # type: ignore[no-untyped-def]
        calls.append((path, frames, size, argv, seed))
        w, h = size or (10, 10)
        return np.full((h, w, 4), 7, np.uint8)

    fake = types.ModuleType("glemu.runner")
    fake.run_script = run_script  # type: ignore[attr-defined]
    monkeypatch.setitem(sys.modules, "glemu.runner", fake)
    baseline(inner, "script", np.full((20, 40, 4), 7, np.uint8))
    write_tests(inner, """
        @pytest.mark.glemu_size(40, 20)
        def test_script(glemu_run_script, assert_matches_baseline):
            frame = glemu_run_script("demos/cube.py", frames=3, argv=["-x"])
            assert_matches_baseline(frame, "script")

        def test_script_default_size(glemu_run_script):
            assert glemu_run_script("/abs/s.py", seed=5).shape == (10, 10, 4)
        """)
    run(inner).assert_outcomes(passed=2)
    assert calls == [
        (str(inner.path / "demos" / "cube.py"), 3, (40, 20), ("-x",), 0),
        ("/abs/s.py", 1, None, (), 5),
    ]


def test_run_script_fixture_skips_without_runner(inner: pytest.Pytester,
                                                 monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setitem(sys.modules, "glemu.runner", None)
    write_tests(inner, "def test_s(glemu_run_script):\n    pass\n")
    result = run(inner, "-rs")
    result.assert_outcomes(skipped=1)
    result.stdout.fnmatch_lines(["*glemu.runner.run_script is not available*"])


# --------------------------------------------------------------------------- real GL

def _require_real_context() -> None:
    try:
        from glemu import Context  # type: ignore[attr-defined]
    except ImportError as exc:
        pytest.skip(f"glemu.Context is not available yet: {exc}")
    try:
        ctx = Context(4, 4)
    except Exception as exc:  # noqa: BLE001 - no usable GL backend on this machine
        pytest.skip(f"cannot create a glemu.Context here: {type(exc).__name__}: {exc}")
    ctx.release()


def test_real_context_fixture(inner: pytest.Pytester) -> None:
    _require_real_context()
    write_tests(inner, """
        @pytest.mark.glemu_size(48, 24)
        def test_ctx(glemu_context):
            px = glemu_context.read_pixels()
            assert px.shape == (24, 48, 4) and px.dtype == np.uint8
            assert glemu_context.gl_error() == 0
        """)
    run(inner).assert_outcomes(passed=1)


def test_real_context_under_xdist(inner: pytest.Pytester) -> None:
    _require_real_context()
    pytest.importorskip("xdist")
    write_tests(inner, """
        @pytest.mark.parametrize("i", range(4))
        def test_ctx(glemu_context, i):
            assert glemu_context.read_pixels().shape == (256, 256, 4)
        """)
    run(inner, "-p", "xdist", "-n", "2").assert_outcomes(passed=4)
