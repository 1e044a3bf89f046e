import sys

from .cli import main

# guarded: Dask's worker processes are spawned, and a spawned process imports the parent's
# main module again (here, when the sweep runs from `python -m matfly_core sweep`)
if __name__ == "__main__":
    sys.exit(main())
