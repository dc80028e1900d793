"""Process-wide switches, as PyOpenGL has them on its top-level ``OpenGL`` module."""

#: Raise GLError from the call that set the GL error flag (PyOpenGL's default).  When False the
#: error is only recorded, for glGetError to return.
ERROR_CHECKING = True

#: What a GL call made with no current context does.  "raise": NoContext (glemu's own API).
#: "ignore": the call has no effect, as it has with PyOpenGL (whose calls then reach a driver
#: dispatch with no context); ``glemu run`` sets this for legacy programs, which sometimes set
#: state before glutCreateWindow, and says so once on stderr.
CALLS_WITHOUT_CONTEXT = "raise"
