"""pyglm's ``glm`` module, imported the way the installed pyglm wants (``from pyglm import glm``
from 2.8 on, where plain ``import glm`` warns that it is going away)."""
try:
    from pyglm import glm
except ImportError:  # pyglm < 2.8
    import glm  # type: ignore[no-redef]

__all__ = ["glm"]
