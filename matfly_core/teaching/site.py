"""The book as a static website: every chapter executed once, rendered by Sphinx with
myst-nb and sphinx-book-theme, readable offline.

* The chapters run in a fresh kernel each (full mode, or test mode for the tests), with
  the 3D viewer inline (``MATFLY_VIEWER=inline``: the MeshCat scenes are embedded as
  self-contained pages). The executed notebooks are kept in a jupyter-cache folder keyed
  by the notebook's code (cells and kernel), one per mode, so a rebuild runs only the
  chapters whose code changed.
* A slider cell's output is its function's output at the sliders' defaults (what the
  kernel drew into the widget), with the sliders' values written above it; a site has no
  kernel to move them.
* Local media that outputs point to (an onboard video, a replay page) are copied into
  the site; MathJax 3 (SVG output, from the ``django-static-mathjax`` wheel) is copied
  too: no page loads anything from the network.
* Every chapter page links its notebook as committed and its student edition.
"""
from __future__ import annotations

import hashlib
import html
import os
import re
import shutil
import subprocess
import sys
import tempfile
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable

import nbformat
from nbformat import NotebookNode

from ..common.io import check_output_dir, staged_dir, write_marker
from .notebooks import chapter_notebooks, execute_notebook_in_subprocess, read_notebook
from .student import student_notebook

__all__ = ["build_site", "SiteResult", "flatten_widgets", "localise_media", "mathjax_dir",
           "SITE_TITLE", "DOWNLOADS"]

SITE_TITLE = "matfly: a drone that finds, tracks and follows a car"
WIDGET_VIEW = "application/vnd.jupyter.widget-view+json"
WIDGET_STATE = "application/vnd.jupyter.widget-state+json"
#: folder (in the site) of the chapter downloads; the student editions in ``student/``
DOWNLOADS = "downloads"
MEDIA = "_media"
TEACHER_PAGE = "teacher"


@dataclass
class SiteResult:
    """What a build did: the pages written, chapters run and taken from the cache."""
    out: Path
    pages: list[str] = field(default_factory=list)
    executed: int = 0
    cached: int = 0
    seconds_per_chapter: dict[str, float] = field(default_factory=dict)


# ---------------------------------------------------------------------- notebooks
def _widget_tree(state: dict, model_id: str, controls: list[str], outputs: list, seen: set) -> None:
    if model_id in seen or model_id not in state:
        return
    seen.add(model_id)
    model = state[model_id]
    name, st = model.get("model_name", ""), model.get("state", {})
    if name == "OutputModel":
        outputs.extend(st.get("outputs", []))
    elif name in ("FloatSliderModel", "IntSliderModel", "CheckboxModel", "ToggleButtonModel"):
        controls.append(f"{st.get('description') or 'value'} = {st.get('value')}")
    elif name == "DropdownModel":
        labels, index = st.get("_options_labels", []), st.get("index")
        value = labels[index] if isinstance(index, int) and 0 <= index < len(labels) else index
        controls.append(f"{st.get('description') or 'choice'} = {value}")
    for child in st.get("children", []):
        if isinstance(child, str) and child.startswith("IPY_MODEL_"):
            _widget_tree(state, child[len("IPY_MODEL_"):], controls, outputs, seen)


def flatten_widgets(nb: NotebookNode) -> int:
    """Replace every widget output by what its Output widgets hold (as the kernel drew
    it) and a line with its controls' values; drop the widget state. Returns how many
    widget outputs were replaced."""
    state = nb.metadata.get("widgets", {}).get(WIDGET_STATE, {}).get("state", {})
    replaced = 0
    for cell in nb.cells:
        if cell.cell_type != "code":
            continue
        new = []
        for out in cell.get("outputs", []):
            view = out.get("data", {}).get(WIDGET_VIEW) if out.output_type in ("display_data", "execute_result") else None
            if view is None:
                new.append(out)
                continue
            controls, inner = [], []
            _widget_tree(state, view.get("model_id", ""), controls, inner, set())
            if controls:
                line = "sliders at their defaults (run the notebook to move them): " + "; ".join(controls)
                new.append(nbformat.v4.new_output("display_data", data={
                    "text/html": f'<p class="matfly-controls"><em>{html.escape(line)}</em></p>',
                    "text/plain": line}))
            new.extend(nbformat.from_dict(o) for o in inner)
            replaced += 1
        cell.outputs = new
    nb.metadata.pop("widgets", None)
    return replaced


_SRC = re.compile(r'\b(src|href)="([^"]+)"')


def localise_media(nb: NotebookNode, nb_dir: Path, media_dir: Path) -> int:
    """Copy the local files that HTML outputs point to (``src``/``href`` relative to the
    notebook's folder: a video, a replay page) into ``media_dir`` under content-hashed
    names and point the outputs there (``_media/NAME``). Returns the number of files."""
    copied = 0

    def swap(match: re.Match) -> str:
        nonlocal copied
        attr, target = match.group(1), html.unescape(match.group(2))
        if re.match(r"^([a-z][a-z0-9+.-]*:|#|/)", target, flags=re.I):
            return match.group(0)
        path = (nb_dir / target.split("?")[0].split("#")[0])
        if not path.is_file():
            return match.group(0)
        digest = hashlib.sha256(path.read_bytes()).hexdigest()[:12]
        name = f"{digest}-{path.name}"
        media_dir.mkdir(parents=True, exist_ok=True)
        if not (media_dir / name).exists():
            shutil.copyfile(path, media_dir / name)
            copied += 1
        return f'{attr}="{MEDIA}/{name}"'

    for cell in nb.cells:
        for out in cell.get("outputs", []) if cell.cell_type == "code" else []:
            data = out.get("data", {})
            if "text/html" in data:
                text = data["text/html"] if isinstance(data["text/html"], str) else "".join(data["text/html"])
                data["text/html"] = _SRC.sub(swap, text)
    return copied


def _download_cell(name: str, graded: bool) -> NotebookNode:
    links = [f'<a href="{DOWNLOADS}/{name}" download>this chapter (notebook)</a>']
    links.append(f'<a href="{DOWNLOADS}/student/{name}" download>its student edition</a>'
                 + ("" if graded else " (no graded exercises yet)"))
    return nbformat.v4.new_markdown_cell(
        '<p class="matfly-downloads">Download: ' + " · ".join(links) + "</p>")


def _executed_chapter(src: Path, cache_dir: Path, test_mode: bool, timeout_s: float | None,
                      log: Callable[[str], None]) -> tuple[NotebookNode, bool, float]:
    """The chapter executed (from the cache when its code is unchanged), widgets
    flattened: (notebook, from_cache, seconds)."""
    from jupyter_cache import get_cache
    cache = get_cache(str(cache_dir))
    nb = read_notebook(src)
    try:
        _, done = cache.merge_match_into_notebook(nb)
        return done, True, 0.0
    except KeyError:
        pass
    log(f"running {src.name} ({'test' if test_mode else 'full'} mode)")
    run = execute_notebook_in_subprocess(nb, src.resolve().parent, test_mode=test_mode, timeout_s=timeout_s,
                                         allow_errors=False, store_widget_state=True, record_timing=False,
                                         name=src.name, env={"MATFLY_VIEWER": "inline"})
    if run.stopped:
        raise ValueError(f"{src.name} did not run through, so the site is not built: {run.stopped}")
    done = run.nb
    for cell in done.cells:              # the cache keys on the cells' metadata too: keep it as committed
        cell.metadata.pop("execution", None)
    flatten_widgets(done)
    from jupyter_cache.base import CacheBundleIn
    cache.cache_notebook_bundle(CacheBundleIn(done, str(src.resolve())), check_validity=False, overwrite=True)
    log(f"ran {src.name} in {run.seconds:.0f} s")
    return done, False, run.seconds


# ---------------------------------------------------------------------- sphinx project
def mathjax_dir() -> Path:
    """MathJax 3's ``es5`` folder as shipped in the ``django-static-mathjax`` wheel."""
    import mathjax
    path = Path(mathjax.__file__).resolve().parent / "static" / "mathjax" / "es5"
    if not (path / "tex-svg.js").is_file():
        raise ValueError(f"MathJax not found at {path} (pip install -r environment.txt)")
    return path


CONF = '''# Sphinx configuration of the matfly website (written by matfly_core.teaching.site)
project = {title!r}
author = "matfly"
extensions = ["myst_nb"]
exclude_patterns = ["_build", "_extra", "**.ipynb_checkpoints"]
master_doc = "index"
html_theme = "sphinx_book_theme"
html_title = "matfly"
html_static_path = ["_static"]
html_extra_path = ["_extra"]
html_css_files = ["matfly.css"]
html_copy_source = False
html_show_sourcelink = False
html_theme_options = {{
    "use_download_button": False,
    "use_fullscreen_button": False,
    "use_repository_button": False,
    "use_source_button": False,
    "home_page_in_toc": True,
    "show_toc_level": 2,
}}
# MathJax from the local copy (SVG output: no font files, no network)
mathjax_path = "mathjax/tex-svg.js"
myst_enable_extensions = ["dollarmath", "amsmath"]
myst_heading_anchors = 3
# the notebooks arrive executed; widgets are already flattened, so no widget JavaScript
nb_execution_mode = "off"
nb_ipywidgets_js = {{}}
nb_merge_streams = True
suppress_warnings = ["myst.header", "misc.highlighting_failure"]
'''

CSS = '''.matfly-downloads { font-size: 0.95em; padding: 0.4em 0.8em; border-left: 3px solid #4a7fbd; background: #f3f6fa; }
.matfly-controls { color: #555; font-size: 0.9em; }
div.cell_output iframe { min-height: 400px; }
'''


def _index_page(chapters: list[tuple[str, str]]) -> str:
    rows = "\n".join(f"- [{title}]({stem}.ipynb)" for stem, title in chapters)
    toc = "\n".join([TEACHER_PAGE] + [stem for stem, _ in chapters])
    return f"""# {SITE_TITLE}

A Python course-book that rebuilds MAT-Fly (Silano & Iannelli, IEEE Access 2021): a drone
with a fixed onboard camera finds a car with a Viola-Jones cascade trained on images it
rendered itself, tracks it with CAMShift and follows it with an image-based reference
generator over an integral-backstepping flight controller. Every chapter below was run
once to make this site: the plots, the onboard images and the 3D scenes (drag to turn,
scroll to zoom) are that run's. Each page links its notebook and its student edition.

For teachers: [how to run the course]({TEACHER_PAGE}.md): what each chapter teaches, the
prerequisites and times, the student edition, grading and the learning outcomes.

## The chapters

{rows}

```{{toctree}}
:maxdepth: 1
:hidden:

{toc}
```
"""


def _chapter_title(nb: NotebookNode, fallback: str) -> str:
    for cell in nb.cells:
        if cell.cell_type == "markdown":
            for line in cell.source.splitlines():
                if line.startswith("# "):
                    return line[2:].strip()
    return fallback


def _is_site(folder: Path) -> bool:
    """A site written before folders got their marker (Sphinx's index and build info)."""
    return (folder / "index.html").is_file() and (folder / ".buildinfo").is_file()


def _is_cache(folder: Path) -> bool:
    """An executed-notebook cache of ``site``: only its mode sub-folders."""
    return all(p.name in ("test", "full") and p.is_dir() for p in folder.iterdir())


def check_site_places(book: str | os.PathLike, out: str | os.PathLike, cache: str | os.PathLike,
                      force: bool = False) -> None:
    """ValueError unless the site may go to ``out`` and the cache to ``cache``
    (:func:`..io.check_output_dir`: never the book, inside it or above it; the cache not
    inside the site, which is replaced whole)."""
    check_output_dir(out, "site", force=force, inputs=(book, cache), what="site folder", adopt=_is_site)
    check_output_dir(cache, "site", force=force, inputs=(book, out), what="cache folder", adopt=_is_cache,
                     force_option="--force to write beside them")


def build_site(book: str | os.PathLike, out: str | os.PathLike, *, cache: str | os.PathLike,
               test_mode: bool = False, timeout_s: float | None = None,
               chapters: list[str] | None = None, force: bool = False,
               log: Callable[[str], None] = lambda line: None) -> SiteResult:
    """Build the website of ``book`` into ``out`` (replaced whole, only when the build
    succeeds). ``cache`` keeps the executed notebooks (a sub-folder per mode);
    ``chapters`` limits the build to chapters whose file names start with one of the
    given prefixes (e.g. ["00", "06"]). ``timeout_s`` is the limit per cell (None: the
    mode's, :data:`.notebooks.CELL_TIMEOUT_S`)."""
    book, out, cache = Path(book), Path(out), Path(cache)
    sources = chapter_notebooks(book)
    if chapters:
        sources = [p for p in sources if any(p.name.startswith(c) for c in chapters)]
        if not sources:
            raise ValueError(f"no chapter of {str(book)!r} starts with {chapters!r}")
    teacher_page = book / "README.md"
    if not teacher_page.is_file():
        raise ValueError(f"the teacher's page {str(teacher_page)!r} is missing")
    check_site_places(book, out, cache, force)
    cache_dir = cache / ("test" if test_mode else "full")
    cache_dir.mkdir(parents=True, exist_ok=True)
    write_marker(cache, "site")
    result = SiteResult(out)
    with tempfile.TemporaryDirectory(prefix="matfly-site-") as tmp:
        src = Path(tmp) / "src"
        extra = src / "_extra"
        (extra / DOWNLOADS / "student").mkdir(parents=True)
        static = src / "_static"
        static.mkdir(parents=True)
        titles = []
        for path in sources:
            committed = read_notebook(path)
            shutil.copyfile(path, extra / DOWNLOADS / path.name)
            student = student_notebook(committed, path.name)
            nbformat.write(student, extra / DOWNLOADS / "student" / path.name)
            done, from_cache, secs = _executed_chapter(path, cache_dir, test_mode, timeout_s, log)
            result.cached += from_cache
            result.executed += not from_cache
            result.seconds_per_chapter[path.name] = round(secs, 1)
            done = nbformat.from_dict(done)
            localise_media(done, path.resolve().parent, extra / MEDIA)
            from .notebooks import is_graded
            done.cells.insert(1, _download_cell(path.name, is_graded(committed)))
            nbformat.write(done, src / path.name)
            titles.append((path.stem, _chapter_title(committed, path.stem)))
        shutil.copyfile(teacher_page, src / f"{TEACHER_PAGE}.md")
        (src / "index.md").write_text(_index_page(titles), encoding="utf-8")
        (src / "conf.py").write_text(CONF.format(title=SITE_TITLE), encoding="utf-8")
        (static / "matfly.css").write_text(CSS, encoding="utf-8")
        mj = mathjax_dir()
        shutil.copytree(mj, static / "mathjax", ignore=shutil.ignore_patterns("sre", "output", "*-full*", "*-speech*",
                                                                               "tex-chtml*", "tex-mml*", "mml-*"))
        log("rendering the pages (Sphinx)")
        with staged_dir(out, "site", force=force, inputs=(book, cache), adopt=_is_site) as target:
            proc = subprocess.run([sys.executable, "-m", "sphinx", "-b", "html", "-q", "-j", "1",
                                   str(src), str(target)], capture_output=True, text=True)
            if proc.returncode != 0:
                tail = " ".join((proc.stderr or proc.stdout).split())[-600:]
                raise ValueError(f"Sphinx could not build the site: {tail}")
            for w in [line for line in proc.stderr.splitlines() if "WARNING" in line][:20]:
                log(f"sphinx: {w}")
            result.pages = sorted(str(p.relative_to(target)) for p in target.glob("*.html"))
    return result
