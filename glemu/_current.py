"""The current glemu context (one per process: GL calls go to whichever was made current)."""
from __future__ import annotations

from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from glemu.context import Context

ctx: "Context | None" = None
