"""A Rerun recording shown in a Jupyter notebook, offline.

``rerun-notebook`` fetches its viewer (JavaScript and WebAssembly) from the network unless
``RERUN_NOTEBOOK_ASSET`` says otherwise; :func:`rerun_viewer` sets it to ``inline`` first
(the viewer that the installed ``rerun-notebook`` wheel ships, sent to the browser through
the kernel: it works on a laptop, JupyterHub or Binder alike; building it takes a few
seconds once a kernel). ``RERUN_NOTEBOOK_ASSET=serve-local`` set before starting Jupyter
serves the same files from a local port instead (quicker, for a browser on the same machine).
"""
from __future__ import annotations

import os
import sys
from pathlib import Path
from typing import Any

__all__ = ["rerun_viewer"]


def rerun_viewer(path: str | Path, width: int = 960, height: int = 600) -> Any:
    """A ``rerun_notebook.Viewer`` widget (display it) holding the ``.rrd`` file ``path``;
    ValueError if ``path`` is not a file."""
    p = Path(path)
    if not p.is_file():
        raise ValueError(f"no Rerun recording at {str(p)!r}")
    os.environ.setdefault("RERUN_NOTEBOOK_ASSET", "inline")
    was_imported = "rerun_notebook" in sys.modules
    import rerun_notebook
    if rerun_notebook.ASSET_IS_URL:
        how = "was imported before this call" if was_imported else "has RERUN_NOTEBOOK_ASSET set to a URL"
        print(f"note: rerun_notebook {how}: its viewer comes from {rerun_notebook.ASSET_ENV} (the network)")
    viewer = rerun_notebook.Viewer(width=width, height=height)
    viewer.send_rrd(p.read_bytes())
    return viewer
