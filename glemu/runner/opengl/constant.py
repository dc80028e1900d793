"""``OpenGL.constant``: named integer constants."""
from glemu._constant import Constant

IntConstant = Constant
