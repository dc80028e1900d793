"""Testing helpers for glemu users: image comparison and a pytest plugin.

The comparison API lives in :mod:`glemu.testing.compare` and is re-exported here; the pytest
plugin (:mod:`glemu.testing.plugin`) is registered through the ``pytest11`` entry point.
"""
from glemu.testing.compare import (
    ComparisonResult,
    ImageError,
    ImageLoadError,
    ImageMismatch,
    SizeMismatchError,
    Tolerance,
    assert_image_matches,
    compare_images,
    diff_heatmap,
    load_image,
    save_png,
)

__all__ = [
    "ComparisonResult",
    "ImageError",
    "ImageLoadError",
    "ImageMismatch",
    "SizeMismatchError",
    "Tolerance",
    "assert_image_matches",
    "compare_images",
    "diff_heatmap",
    "load_image",
    "save_png",
]
