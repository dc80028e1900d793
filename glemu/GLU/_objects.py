"""GLU's object arguments (quadrics, tessellators, NURBS objects): where libGLU would follow a
bad pointer, glemu refuses an argument that is not such an object, or one already deleted."""
from __future__ import annotations

from glemu.error import GLUError


def live(obj, cls: type, noun: str, made_by: str, deleted_by: str):
    """``obj`` itself when it is a ``cls`` that ``made_by`` returned and ``deleted_by`` has not
    deleted: TypeError for anything else, GLUError for a deleted one."""
    if not isinstance(obj, cls):
        raise TypeError(f"expected a {noun} from {made_by}, got {type(obj).__name__}")
    if obj.deleted:
        raise GLUError(f"the {noun} was deleted ({deleted_by})")
    return obj
