"""Baseline images kept beside the tests: check against them, or (re)write the failing ones.

:class:`BaselineChecker` is what the ``image_baseline`` pytest fixture hands out; it is plain
Python so it can be used outside pytest too.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path, PurePosixPath
from typing import Callable

from glemu.testing.compare import (
    ComparisonResult,
    ImageLike,
    ImageMismatch,
    SizeMismatchError,
    Tolerance,
    assert_image_matches,
    compare_images,
    load_image,
    safe_name,
    save_png,
)

__all__ = ["UPDATE_OPTION", "BaselineChecker", "MissingBaseline"]

#: The command-line flag that rewrites failing baselines (named in failure messages).
UPDATE_OPTION = "--glemu-update-baselines"


class MissingBaseline(ImageMismatch):
    """The baseline file does not exist (and baselines are not being updated)."""


@dataclass
class BaselineChecker:
    """Compares images with ``<directory>/<name>.png``.

    ``artifacts_dir`` receives expected/actual/diff images of failures. With ``update``,
    missing or failing baselines are (re)written from the actual image instead of failing;
    passing baselines are never touched. ``on_write(action, path)`` is called for each
    write (``action`` is ``"created"`` or ``"updated"``), and ``written`` lists them.
    """

    directory: Path
    artifacts_dir: Path
    update: bool = False
    on_write: Callable[[str, Path], None] | None = None
    written: list[tuple[str, Path]] = field(default_factory=list)

    def __repr__(self) -> str:
        return f"<BaselineChecker {self.directory} update={self.update}>"

    def path(self, name: str) -> Path:
        """Where baseline ``name`` lives (``name`` may contain ``/`` for sub-folders)."""
        if not name or not isinstance(name, str):
            raise ValueError(f"baseline name must be a non-empty string, got {name!r}")
        rel = PurePosixPath(name[:-4] if name.lower().endswith(".png") else name)
        if rel.is_absolute() or ".." in rel.parts or "\\" in name:
            raise ValueError(f"baseline name must be a relative path inside baselines/: {name!r}")
        return self.directory.joinpath(*rel.parts).with_suffix(".png")

    def _record(self, action: str, path: Path) -> None:
        self.written.append((action, path))
        if self.on_write is not None:
            self.on_write(action, path)

    def check(
        self,
        image: ImageLike,
        name: str,
        *,
        max_diff: int = 1,
        max_fraction: float = 0.0,
        min_psnr: float | None = None,
    ) -> ComparisonResult | None:
        """Assert ``image`` matches baseline ``name`` (tolerances as in :class:`Tolerance`).

        Returns the figures when it matches, ``None`` when the baseline was (re)written.
        Raises :class:`MissingBaseline` or :class:`ImageMismatch` otherwise.
        """
        __tracebackhide__ = True
        tol = Tolerance(max_diff, max_fraction, min_psnr)
        path = self.path(name)
        actual = load_image(image)
        stem = safe_name(name)
        if not path.exists():
            if self.update:
                save_png(actual, path)
                self._record("created", path)
                return None
            saved = save_png(actual, self.artifacts_dir / f"{stem}-actual.png")
            raise MissingBaseline(
                f"baseline {name!r} does not exist: {path}\n"
                f"  actual:    {saved}\n"
                f"  rerun with {UPDATE_OPTION} to write it",
                artifacts={"actual": saved},
            )
        if self.update:
            try:
                result = compare_images(actual, path, threshold=tol.max_diff)
            except SizeMismatchError:
                result = None
            if result is not None and not tol.failures(result):
                return result
            save_png(actual, path)
            self._record("updated", path)
            return None
        try:
            return assert_image_matches(
                actual, path, max_diff=max_diff, max_fraction=max_fraction, min_psnr=min_psnr,
                artifacts_dir=self.artifacts_dir, name=stem,
            )
        except ImageMismatch as exc:
            raise ImageMismatch(
                f"{exc}\n  rerun with {UPDATE_OPTION} to accept the new image",
                result=exc.result,
                artifacts=exc.artifacts,
            ) from None

    __call__ = check
