"""State commands: ``fn(ctx, *args)`` functions that validate their arguments as the GL 2.1
specification requires (raising GLErrorCode) and change the state model.  The GL API layer
(glemu.GL) converts Python arguments and routes every call through ``Context.call``."""
