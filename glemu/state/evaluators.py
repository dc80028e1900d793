"""Evaluator state (GL 2.1 specification, section 5.1; Table 6.41).

``EvalState`` is the GL_EVAL_BIT group: the map enables, GL_AUTO_NORMAL and the grids.  The maps'
control points, orders and domains are not part of any attribute group (Table 6.41 lists them
with attribute "-"): they live in :class:`Maps`, outside glPushAttrib's reach.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

#: Map target -> number of values per control point (k of section 5.1, Table 5.1).
MAP1_TARGETS = {0x0D97: 3, 0x0D98: 4, 0x0D91: 1, 0x0D90: 4, 0x0D92: 3,
                0x0D93: 1, 0x0D94: 2, 0x0D95: 3, 0x0D96: 4}
MAP2_TARGETS = {t + 0x20: k for t, k in MAP1_TARGETS.items()}
MAX_EVAL_ORDER = 30  # Mesa's MAX_EVAL_ORDER

#: Table 5.1's initial single control point of each map kind, by the target's low offset.
_INITIAL = {0x0D97: (0.0, 0.0, 0.0), 0x0D98: (0.0, 0.0, 0.0, 1.0), 0x0D91: (1.0,),
            0x0D90: (1.0, 1.0, 1.0, 1.0), 0x0D92: (0.0, 0.0, 1.0), 0x0D93: (0.0,),
            0x0D94: (0.0, 0.0), 0x0D95: (0.0, 0.0, 0.0), 0x0D96: (0.0, 0.0, 0.0, 1.0)}


@dataclass
class Map:
    """One map: control points as float32 (Mesa stores them as floats), shape (uorder, k) for
    a curve or (uorder, vorder, k) for a surface; the domain as float32 values."""

    points: np.ndarray
    u1: float = 0.0
    u2: float = 1.0
    v1: float = 0.0
    v2: float = 1.0

    @property
    def dims(self) -> int:
        return self.points.ndim - 1


def _initial_maps() -> dict[int, Map]:
    maps = {}
    for t, p in _INITIAL.items():
        maps[t] = Map(np.array([p], dtype=np.float32))
        maps[t + 0x20] = Map(np.array([[p]], dtype=np.float32))
    return maps


@dataclass
class Maps:
    maps: dict[int, Map] = field(default_factory=_initial_maps)


@dataclass
class EvalState:
    """GL_EVAL_BIT: map enables, GL_AUTO_NORMAL, the 1D and 2D grids."""

    enabled: dict[int, bool] = field(
        default_factory=lambda: {t: False for t in (*MAP1_TARGETS, *MAP2_TARGETS)})
    auto_normal: bool = False
    grid1: tuple[int, float, float] = (1, 0.0, 1.0)  # un, u1, u2
    grid2: tuple[int, float, float, int, float, float] = (1, 0.0, 1.0, 1, 0.0, 1.0)
