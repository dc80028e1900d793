"""Compare rendered images against references, and leave evidence behind when they differ.

Images can be given as numpy arrays (``(H, W, 3)`` or ``(H, W, 4)`` ``uint8``, top row first,
as :meth:`glemu.Context.read_pixels` returns them), PIL images, or paths to image files.

Channels: when both images carry alpha, all four channels are compared; when either is RGB,
only RGB is compared (a missing alpha is taken as 255 wherever an RGBA value is needed, e.g.
in the artifact PNGs).

Figures (see :class:`ComparisonResult`): the largest channel difference, how many pixels have a
channel difference above a threshold (and what fraction of the image that is), PSNR in dB over
the compared channels (``inf`` for identical images) and the mean absolute channel difference.
"""
from __future__ import annotations

import hashlib
import math
import os
import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Union

import numpy as np
from PIL import Image

__all__ = [
    "ARTIFACTS_ENV",
    "DEFAULT_ARTIFACTS_DIR",
    "ComparisonResult",
    "ImageError",
    "ImageLike",
    "ImageLoadError",
    "ImageMismatch",
    "SizeMismatchError",
    "Tolerance",
    "assert_image_matches",
    "compare_images",
    "diff_heatmap",
    "load_image",
    "resolve_artifacts_dir",
    "safe_name",
    "save_png",
    "to_rgba",
]

ImageLike = Union[np.ndarray, Image.Image, str, "os.PathLike[str]"]

#: Environment variable naming the folder failing comparisons write their images to.
ARTIFACTS_ENV = "GLEMU_ARTIFACTS"
#: Folder (relative to the working directory) used when neither an argument nor the env is set.
DEFAULT_ARTIFACTS_DIR = "glemu-artifacts"


class ImageError(ValueError):
    """An image could not be used: bad array shape/dtype, unreadable file, ..."""


class ImageLoadError(ImageError):
    """An image file is missing or cannot be decoded."""


class SizeMismatchError(ImageError):
    """The two images do not have the same width and height."""

    def __init__(self, actual_size: tuple[int, int], expected_size: tuple[int, int]) -> None:
        self.actual_size = actual_size
        self.expected_size = expected_size
        super().__init__(
            f"images differ in size: actual is {_wxh(actual_size)}, "
            f"expected is {_wxh(expected_size)}"
        )


class ImageMismatch(AssertionError):
    """An image is not within tolerance of its reference.

    ``result`` holds the figures (``None`` when the sizes differ) and ``artifacts`` maps
    ``"expected"``, ``"actual"`` and ``"diff"`` to the files written for inspection.
    """

    def __init__(
        self,
        message: str,
        *,
        result: ComparisonResult | None = None,
        artifacts: dict[str, Path] | None = None,
    ) -> None:
        super().__init__(message)
        self.result = result
        self.artifacts: dict[str, Path] = dict(artifacts or {})


def _wxh(size: tuple[int, int]) -> str:
    return f"{size[0]}x{size[1]}"


# --------------------------------------------------------------------------- loading / saving

def _from_pil(img: Image.Image) -> np.ndarray:
    if img.mode not in ("RGB", "RGBA"):
        has_alpha = "A" in img.getbands() or "transparency" in img.info
        img = img.convert("RGBA" if has_alpha else "RGB")
    return np.asarray(img, dtype=np.uint8)


def load_image(src: ImageLike) -> np.ndarray:
    """Return ``src`` as an ``(H, W, 3|4)`` ``uint8`` array (RGB or RGBA), top row first.

    Arrays are validated and returned without copying; PIL images in other modes are
    converted to RGB, or RGBA when they carry transparency. Raises :class:`ImageError`
    (:class:`ImageLoadError` for files) with a message naming the problem.
    """
    if isinstance(src, np.ndarray):
        arr = src
    elif isinstance(src, Image.Image):
        arr = _from_pil(src)
    elif isinstance(src, (str, os.PathLike)):
        path = Path(src)
        if not path.exists():
            raise ImageLoadError(f"cannot read {path}: no such file")
        if path.is_dir():
            raise ImageLoadError(f"cannot read {path}: it is a directory")
        try:
            with Image.open(path) as img:
                img.load()
                arr = _from_pil(img)
        except (OSError, SyntaxError, ValueError) as exc:  # PIL's UnidentifiedImageError is OSError
            raise ImageLoadError(f"cannot read {path}: not a readable image ({exc})") from exc
    else:
        raise TypeError(
            f"expected a numpy array, a PIL image or a path, got {type(src).__name__}"
        )
    if arr.dtype != np.uint8:
        raise ImageError(f"image array must be uint8, got {arr.dtype}")
    if arr.ndim != 3 or arr.shape[2] not in (3, 4):
        raise ImageError(f"image array must have shape (H, W, 3) or (H, W, 4), got {arr.shape}")
    if arr.shape[0] == 0 or arr.shape[1] == 0:
        raise ImageError(f"image is empty: shape {arr.shape}")
    return arr


def to_rgba(img: np.ndarray) -> np.ndarray:
    """Return an RGBA copy of an RGB array (alpha 255); RGBA arrays are returned as they are."""
    if img.shape[2] == 4:
        return img
    alpha = np.full(img.shape[:2] + (1,), 255, dtype=np.uint8)
    return np.concatenate([img, alpha], axis=2)


def save_png(img: ImageLike, path: str | os.PathLike[str]) -> Path:
    """Write ``img`` as a PNG (RGB or RGBA as given), creating folders; returns the path.

    The file is written under a temporary name and renamed into place, so concurrent
    readers (e.g. other pytest-xdist workers) never see a half-written file.
    """
    arr = load_image(img)
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(f".{path.name}.{os.getpid()}.tmp")
    Image.fromarray(np.ascontiguousarray(arr), "RGBA" if arr.shape[2] == 4 else "RGB").save(
        tmp, format="PNG"
    )
    os.replace(tmp, path)
    return path


# --------------------------------------------------------------------------- comparing

@dataclass(frozen=True)
class ComparisonResult:
    """Figures from :func:`compare_images`. ``diff_map`` is the per-pixel max channel diff."""

    width: int
    height: int
    channels: int  #: 3 (RGB) or 4 (RGBA) channels were compared
    threshold: int  #: a pixel "differs" when its max channel diff is above this
    max_diff: int  #: largest channel difference anywhere
    diff_pixels: int  #: pixels whose max channel difference is above ``threshold``
    psnr: float  #: peak signal-to-noise ratio in dB over the compared channels; inf if identical
    mean_abs_diff: float  #: mean absolute difference over all compared channel values
    diff_map: np.ndarray = field(repr=False, compare=False)

    @property
    def pixel_count(self) -> int:
        """Number of pixels compared (width * height)."""
        return self.width * self.height

    @property
    def diff_fraction(self) -> float:
        """``diff_pixels`` as a fraction of all pixels (0.0 .. 1.0)."""
        return self.diff_pixels / self.pixel_count

    @property
    def identical(self) -> bool:
        """True when every compared channel value is equal."""
        return self.max_diff == 0

    def pixels_over(self, threshold: int) -> int:
        """Number of pixels whose max channel difference is above ``threshold``."""
        if threshold == self.threshold:
            return self.diff_pixels
        return int(np.count_nonzero(self.diff_map > threshold))

    def summary(self) -> str:
        """The figures as aligned ``label: value`` lines."""
        psnr = "inf (identical)" if math.isinf(self.psnr) else f"{self.psnr:.2f} dB"
        chans = "RGBA" if self.channels == 4 else "RGB"
        rows = [
            ("size", f"{self.width}x{self.height} ({chans} compared)"),
            ("max channel diff", str(self.max_diff)),
            (f"pixels > {self.threshold}",
             f"{self.diff_pixels} of {self.pixel_count} ({self.diff_fraction:.4%})"),
            ("PSNR", psnr),
            ("mean abs diff", f"{self.mean_abs_diff:.4f}"),
        ]
        return "\n".join(f"{label + ':':18} {value}" for label, value in rows)


def compare_images(actual: ImageLike, expected: ImageLike, *, threshold: int = 0) -> ComparisonResult:
    """Compare two images of the same size; see :class:`ComparisonResult` for the figures.

    ``threshold`` decides which pixels count in ``diff_pixels`` (max channel diff above it).
    Raises :class:`SizeMismatchError` when width or height differ.
    """
    a = load_image(actual)
    e = load_image(expected)
    if a.shape[:2] != e.shape[:2]:
        raise SizeMismatchError((a.shape[1], a.shape[0]), (e.shape[1], e.shape[0]))
    channels = 4 if a.shape[2] == 4 and e.shape[2] == 4 else 3
    d = np.abs(a[..., :channels].astype(np.int16) - e[..., :channels].astype(np.int16))
    diff_map = d.max(axis=2).astype(np.uint8)
    mse = float(np.mean(np.square(d, dtype=np.int32), dtype=np.float64))
    psnr = math.inf if mse == 0.0 else 10.0 * math.log10(255.0**2 / mse)
    return ComparisonResult(
        width=a.shape[1],
        height=a.shape[0],
        channels=channels,
        threshold=int(threshold),
        max_diff=int(diff_map.max()),
        diff_pixels=int(np.count_nonzero(diff_map > threshold)),
        psnr=psnr,
        mean_abs_diff=float(np.mean(d, dtype=np.float64)),
        diff_map=diff_map,
    )


@dataclass(frozen=True)
class Tolerance:
    """How different an image may be and still pass.

    A pixel *differs* when one of its channels is off by more than ``max_diff``; the image
    passes when at most ``max_fraction`` of its pixels differ and, if ``min_psnr`` is set,
    its PSNR is at least that many dB.
    """

    max_diff: int = 1
    max_fraction: float = 0.0
    min_psnr: float | None = None

    def __post_init__(self) -> None:
        if not 0 <= self.max_diff <= 255:
            raise ValueError(f"max_diff must be within 0..255, got {self.max_diff}")
        if not 0.0 <= self.max_fraction <= 1.0:
            raise ValueError(f"max_fraction must be within 0..1, got {self.max_fraction}")

    def failures(self, result: ComparisonResult) -> list[str]:
        """Why ``result`` is out of tolerance (an empty list when it passes)."""
        problems = []
        over = result.pixels_over(self.max_diff)
        if over / result.pixel_count > self.max_fraction:
            problems.append(
                f"{over} pixel(s) ({over / result.pixel_count:.4%}) differ by more than "
                f"{self.max_diff} (max_fraction={self.max_fraction:g})"
            )
        if self.min_psnr is not None and result.psnr < self.min_psnr:
            problems.append(f"PSNR {result.psnr:.2f} dB is below min_psnr={self.min_psnr:g}")
        return problems

    def describe(self) -> str:
        """The tolerance in one line, for messages."""
        psnr = "-" if self.min_psnr is None else f"{self.min_psnr:g} dB"
        return f"max_diff={self.max_diff}, max_fraction={self.max_fraction:g}, min_psnr={psnr}"


# --------------------------------------------------------------------------- heat map

def diff_heatmap(result: ComparisonResult, background: ImageLike | None = None) -> np.ndarray:
    """An ``(H, W, 3)`` heat map of where and how much two images differ.

    Unchanged pixels show ``background`` (normally the expected image) as dim grey, for
    orientation; differing pixels run from red (smallest difference present) through yellow
    to white (largest), so even a 1-level difference stands out.
    """
    h, w = result.height, result.width
    if background is not None:
        bg = load_image(background)[..., :3].astype(np.float32)
        grey = (bg @ np.array([0.299, 0.587, 0.114], dtype=np.float32)) * 0.25
    else:
        grey = np.zeros((h, w), dtype=np.float32)
    out = np.repeat(grey[..., None], 3, axis=2)
    dm = result.diff_map
    mask = dm > 0
    if mask.any():
        t = 1.0 / 3.0 + (2.0 / 3.0) * (dm[mask].astype(np.float32) / float(max(int(dm.max()), 1)))
        out[mask] = np.stack(
            [np.clip(3 * t, 0, 1), np.clip(3 * t - 1, 0, 1), np.clip(3 * t - 2, 0, 1)], axis=1
        ) * 255.0
    return np.clip(np.rint(out), 0, 255).astype(np.uint8)


# --------------------------------------------------------------------------- artifacts

def resolve_artifacts_dir(artifacts_dir: str | os.PathLike[str] | None = None) -> Path:
    """The artifacts folder: ``artifacts_dir`` if given, else ``$GLEMU_ARTIFACTS``, else
    ``./glemu-artifacts`` (made absolute against the working directory)."""
    chosen = artifacts_dir if artifacts_dir is not None else os.environ.get(ARTIFACTS_ENV)
    return Path(chosen or DEFAULT_ARTIFACTS_DIR).absolute()


def safe_name(name: str, max_len: int = 120) -> str:
    """``name`` reduced to a file-name-safe stem (long names keep a hash for uniqueness)."""
    stem = re.sub(r"[^A-Za-z0-9._-]+", "_", name).strip("._") or "image"
    if len(stem) > max_len:
        digest = hashlib.sha1(name.encode("utf-8")).hexdigest()[:10]
        stem = f"{stem[: max_len - 11]}-{digest}"
    return stem


def _write_artifacts(
    folder: Path,
    name: str,
    actual: np.ndarray,
    expected: np.ndarray | None,
    result: ComparisonResult | None,
) -> dict[str, Path]:
    stem = safe_name(name)
    paths: dict[str, Path] = {}
    if expected is not None:
        paths["expected"] = save_png(expected, folder / f"{stem}-expected.png")
    paths["actual"] = save_png(actual, folder / f"{stem}-actual.png")
    if result is not None:
        paths["diff"] = save_png(diff_heatmap(result, expected), folder / f"{stem}-diff.png")
    return paths


def _format_artifacts(paths: dict[str, Path]) -> str:
    return "\n".join(f"  {kind + ':':9} {path}" for kind, path in paths.items())


def assert_image_matches(
    image: ImageLike,
    baseline: ImageLike,
    *,
    max_diff: int = 1,
    max_fraction: float = 0.0,
    min_psnr: float | None = None,
    artifacts_dir: str | os.PathLike[str] | None = None,
    name: str | None = None,
) -> ComparisonResult:
    """Assert ``image`` matches ``baseline`` within tolerance (see :class:`Tolerance`).

    On failure, writes ``<name>-expected.png``, ``<name>-actual.png`` and ``<name>-diff.png``
    (a heat map) to the artifacts folder (:func:`resolve_artifacts_dir`) and raises
    :class:`ImageMismatch` with the figures and those paths. A size mismatch is also an
    :class:`ImageMismatch` (expected and actual are still written). ``name`` defaults to the
    baseline file's stem, or ``"image"``. Returns the figures when the image passes.
    """
    __tracebackhide__ = True
    tol = Tolerance(max_diff, max_fraction, min_psnr)
    actual = load_image(image)
    expected = load_image(baseline)
    is_path = isinstance(baseline, (str, os.PathLike))
    label = name or (Path(baseline).stem if is_path else "image")
    what = f"baseline {baseline}" if is_path else "the expected image"
    try:
        result = compare_images(actual, expected, threshold=tol.max_diff)
    except SizeMismatchError as exc:
        paths = _write_artifacts(resolve_artifacts_dir(artifacts_dir), label, actual, expected, None)
        raise ImageMismatch(
            f"image {label!r} does not match {what}: {exc}\n{_format_artifacts(paths)}",
            artifacts=paths,
        ) from None
    problems = tol.failures(result)
    if not problems:
        return result
    paths = _write_artifacts(resolve_artifacts_dir(artifacts_dir), label, actual, expected, result)
    message = "\n".join(
        [
            f"image {label!r} does not match {what}: " + "; ".join(problems),
            "  " + result.summary().replace("\n", "\n  "),
            f"  {'tolerance:':18} {tol.describe()}",
            _format_artifacts(paths),
        ]
    )
    raise ImageMismatch(message, result=result, artifacts=paths)
