"""``python -m glemu ...``: the glemu command line (see :mod:`glemu.cli`)."""
import sys

from glemu.cli import main

if __name__ == "__main__":
    sys.exit(main())
