"""pytest plugin for testing rendering code on glemu.

Registered through the ``pytest11`` entry point ``glemu`` when glemu is installed; without an
install, enable it with ``-p glemu.testing.plugin`` (doing both is harmless).

Fixtures
    ``glemu_context``            a current headless :class:`glemu.Context` (size from
                                 ``@pytest.mark.glemu_size(w, h)``, default 256x256), GL error
                                 state checked clean before and after the test, released after.
    ``glemu_run_script``         ``run(path, *, frames=1, size=None, argv=(), seed=0)`` runs a
                                 legacy PyOpenGL/GLUT script headless and returns its frame.
    ``image_baseline``           a :class:`~glemu.testing.baselines.BaselineChecker` for
                                 ``<test dir>/baselines/<name>.png``.
    ``assert_matches_baseline``  ``assert_matches_baseline(image, name, **tolerances)``.

Options
    ``--glemu-artifacts DIR``      where failing comparisons write expected/actual/diff PNGs
                                   (default ``$GLEMU_ARTIFACTS`` or ``./glemu-artifacts``).
    ``--glemu-update-baselines``   (re)write missing and failing baselines, leave passing ones.
    ``--glemu-backend NAME``       backend passed to ``glemu.Context`` (default: glemu's choice).
"""
from __future__ import annotations

import os
import sys
from collections.abc import Iterator, Sequence
from pathlib import Path
from typing import Any, Callable

import numpy as np
import pytest

from glemu.testing.baselines import BaselineChecker
from glemu.testing.compare import resolve_artifacts_dir, safe_name

DEFAULT_SIZE: tuple[int, int] = (256, 256)
_PLUGIN_NAMES = ("glemu", "glemu.testing.plugin")  # entry-point name, module name
_USER_PROPERTY = "glemu_baseline_written"
_GL_ERRORS = {
    0x0500: "GL_INVALID_ENUM",
    0x0501: "GL_INVALID_VALUE",
    0x0502: "GL_INVALID_OPERATION",
    0x0503: "GL_STACK_OVERFLOW",
    0x0504: "GL_STACK_UNDERFLOW",
    0x0505: "GL_OUT_OF_MEMORY",
    0x0506: "GL_INVALID_FRAMEBUFFER_OPERATION",
}


def _guard_double_registration(pluginmanager: pytest.PytestPluginManager) -> None:
    """Block this module's other name, so entry point + ``-p``/``pytest_plugins`` coexist.

    pluggy refuses to register one module under two names; whichever name registers us
    first wins, and the other becomes a no-op.
    """
    mine = pluginmanager.get_name(sys.modules[__name__])
    for alias in _PLUGIN_NAMES:
        taken = pluginmanager.get_plugin(alias) is not None or pluginmanager.is_blocked(alias)
        if alias != mine and not taken:
            pluginmanager.set_blocked(alias)


def pytest_addoption(parser: pytest.Parser, pluginmanager: pytest.PytestPluginManager) -> None:
    _guard_double_registration(pluginmanager)
    group = parser.getgroup("glemu", "glemu rendering tests")
    group.addoption(
        "--glemu-artifacts", dest="glemu_artifacts", metavar="DIR", default=None,
        help="folder for expected/actual/diff images of failing comparisons "
             "(default: $GLEMU_ARTIFACTS or ./glemu-artifacts)",
    )
    group.addoption(
        "--glemu-update-baselines", dest="glemu_update_baselines", action="store_true",
        default=False, help="write missing baselines and rewrite failing ones (only those)",
    )
    group.addoption(
        "--glemu-backend", dest="glemu_backend", metavar="NAME", default=None,
        help="backend for the glemu_context fixture (default: glemu's own choice)",
    )


def pytest_configure(config: pytest.Config) -> None:
    config.addinivalue_line(
        "markers",
        "glemu_size(width, height): framebuffer size for glemu_context / glemu_run_script "
        f"(glemu_context defaults to {DEFAULT_SIZE[0]}x{DEFAULT_SIZE[1]})",
    )
    config.pluginmanager.register(_BaselineReport(config), "glemu-baseline-report")


class _BaselineReport:
    """Collects baselines written during the run (also from xdist workers) for the summary."""

    def __init__(self, config: pytest.Config) -> None:
        self.config = config
        self.written: set[str] = set()

    def pytest_runtest_logreport(self, report: pytest.TestReport) -> None:
        for key, value in report.user_properties:
            if key == _USER_PROPERTY:
                self.written.add(str(value))

    def pytest_terminal_summary(self, terminalreporter: Any) -> None:
        if self.written:
            terminalreporter.section("glemu baselines written")
            for line in sorted(self.written):
                terminalreporter.write_line(line)


# --------------------------------------------------------------------------- helpers

def _marker_size(node: pytest.Item) -> tuple[int, int] | None:
    marker = node.get_closest_marker("glemu_size")
    if marker is None:
        return None
    args = list(marker.args)
    if not args:
        args = [marker.kwargs.get("width"), marker.kwargs.get("height")]
    if len(args) == 1 and isinstance(args[0], (tuple, list)):
        args = list(args[0])
    ok = len(args) == 2 and all(isinstance(v, int) and not isinstance(v, bool) and v > 0
                                for v in args)
    if not ok:
        pytest.fail(f"@pytest.mark.glemu_size needs two positive ints (width, height), "
                    f"got {marker.args!r} {marker.kwargs!r}", pytrace=False)
    return int(args[0]), int(args[1])


def _artifacts_root(config: pytest.Config) -> Path:
    option = config.getoption("glemu_artifacts")
    if option is not None and not os.path.isabs(option):
        option = os.path.join(str(config.invocation_params.dir), option)
    return resolve_artifacts_dir(option)


def _artifacts_for(request: pytest.FixtureRequest) -> Path:
    """Per-test artifacts folder; node ids are unique across xdist workers."""
    folder = safe_name(request.node.nodeid, max_len=150)
    worker = os.environ.get("PYTEST_XDIST_WORKER")
    if worker and getattr(request.config.option, "dist", None) == "each":
        folder += f"@{worker}"  # --dist each runs every test in every worker
    return _artifacts_root(request.config) / folder


def _drain_gl_errors(ctx: Any, limit: int = 16) -> list[int]:
    errors = []
    for _ in range(limit):
        code = int(ctx.gl_error())
        if code == 0:
            break
        errors.append(code)
    return errors


def _check_gl_errors(ctx: Any, when: str) -> None:
    errors = _drain_gl_errors(ctx)
    if errors:
        names = ", ".join(f"{_GL_ERRORS.get(c, 'unknown')} (0x{c:04X})" for c in errors)
        pytest.fail(f"glemu_context: GL error pending {when}: {names}", pytrace=False)


# --------------------------------------------------------------------------- fixtures

@pytest.fixture
def glemu_context(request: pytest.FixtureRequest) -> Iterator[Any]:
    """A headless ``glemu.Context``, current for the test and released after it.

    Size: ``@pytest.mark.glemu_size(w, h)`` or 256x256. The GL error state must be clean
    when the test starts and when it ends (pending errors fail the test, named). Skips
    when ``glemu.Context`` cannot be imported.
    """
    try:
        from glemu import Context  # type: ignore[attr-defined]
    except ImportError as exc:
        pytest.skip(f"glemu.Context is not available: {exc}")
    width, height = _marker_size(request.node) or DEFAULT_SIZE
    ctx = Context(width, height, backend=request.config.getoption("glemu_backend"))
    try:
        ctx.make_current()
        _check_gl_errors(ctx, "before the test")
        yield ctx
        ctx.make_current()
        _check_gl_errors(ctx, "after the test")
    finally:
        ctx.release()


@pytest.fixture
def glemu_run_script(request: pytest.FixtureRequest) -> Callable[..., np.ndarray]:
    """``run(path, *, frames=1, size=None, argv=(), seed=0) -> (H, W, 4) uint8`` frame.

    Runs a legacy PyOpenGL/GLUT script headless through ``glemu.runner.run_script``.
    Relative paths are taken from the test file's folder; ``size`` defaults to the
    ``glemu_size`` marker when there is one (else the script's own window size).
    Skips when ``glemu.runner`` cannot be imported.
    """
    try:
        from glemu.runner import run_script
    except ImportError as exc:
        pytest.skip(f"glemu.runner.run_script is not available: {exc}")
    base = Path(request.path).parent
    default_size = _marker_size(request.node)

    def run(
        path: str | os.PathLike[str],
        *,
        frames: int = 1,
        size: tuple[int, int] | None = None,
        argv: Sequence[str] = (),
        seed: int = 0,
    ) -> np.ndarray:
        script = Path(path)
        if not script.is_absolute():
            script = base / script
        return run_script(
            str(script), frames=frames, size=size if size is not None else default_size,
            argv=tuple(argv), seed=seed,
        )

    return run


@pytest.fixture
def image_baseline(request: pytest.FixtureRequest) -> BaselineChecker:
    """Checks images against ``<test dir>/baselines/<name>.png`` (see BaselineChecker.check).

    Failures write expected/actual/diff PNGs to the artifacts folder (one sub-folder per
    test). ``--glemu-update-baselines`` writes missing baselines and rewrites failing ones.
    """
    node = request.node

    def on_write(action: str, path: Path) -> None:
        node.user_properties.append((_USER_PROPERTY, f"{action} {path}"))

    return BaselineChecker(
        directory=Path(request.path).parent / "baselines",
        artifacts_dir=_artifacts_for(request),
        update=bool(request.config.getoption("glemu_update_baselines")),
        on_write=on_write,
    )


@pytest.fixture
def assert_matches_baseline(image_baseline: BaselineChecker) -> Callable[..., Any]:
    """``assert_matches_baseline(image, name, *, max_diff=1, max_fraction=0.0, min_psnr=None)``."""
    return image_baseline.check
