"""glemu's benchmarks: every workload on glemu, on PyOpenGL + Mesa's fixed-function pipeline and,
where meaningful, on plain moderngl, in one run.  ``python -m benchmarks.run --help``."""
