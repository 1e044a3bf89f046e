import sys

from .common.imports import skip_unused_imports

skip_unused_imports()                   # before anything imports jsonschema (see common.imports)
from .cli import main                   # noqa: E402

# guarded: Dask's worker processes are spawned, and a spawned process imports the parent's
# main module again (here, when the sweep runs from `python -m matfly_core sweep`)
if __name__ == "__main__":
    sys.exit(main())
