"""Sphinx extension of the rootstab book: every page works with no network.

Light pages. A live ipywidget cannot respond in a static page (no kernel), so the book shows
no frozen widget: the output of a live-widget cell (``application/vnd.jupyter.widget-view+json``)
is replaced, in the HTML only, by a one-line note (:data:`LIVE_NOTE`) — the notebook is not
touched, so nbval still runs the live cell — and the notebook's widget state is not written
into the page, so the widget manager (require.js + the ipywidgets html-manager, 3.6 MB) is
loaded on no page that shows no widget.

The book's own static files (``book/_ext/static``, added to ``html_static_path``):
``rootstab.css`` (every page: figures, tables, code and display math scroll inside their own
box on narrow screens, never the page; the figure captions) and ``rootstab.js`` (every page):
it stands in for ``window.Plotly`` until the page needs it, loads the vendored plotly.js
(``_static/plotly.min.js``, npm ``plotly.js-basic-dist-min``: every trace of the book is a
``scatter``) only when a figure comes near the viewport, and fits each figure to its column:
the title (the verdict) moves to a caption under the figure that wraps and follows the slider,
the legend goes above the plot area (never over the slider or the plot), slider tick labels
are hidden when they would overlap; and output images keep a readable minimum width (their
box scrolls instead). On the search page it takes result snippets from the page's text, not
from its table of contents.

On each HTML page (``html-page-context``, run after myst-nb and sphinx-thebe have added their
scripts):

* on a page that still shows an ipywidget (a widget manager script is present), adds the
  vendored plotly.js eagerly, *before* require.js — loaded after it, plotly's UMD wrapper
  registers an AMD module instead of ``window.Plotly``;
* on pages with ipywidgets, configures require.js (a global ``require`` object read by
  require.js when it loads) so the vendored html-manager's module path points into
  ``_static/html-manager/``: webpack derives its public path (fonts) from that module URL, which
  would otherwise resolve to ``<page>/@jupyter-widgets/html-manager/dist/`` and 404;
* on pages with ipywidgets, installs a MathJax 2 → 3 shim: the html-manager typesets widget
  labels with ``MathJax.Hub.Queue(["Typeset", MathJax.Hub, el])`` (the MathJax 2 API), which
  throws under the MathJax 3 the book serves. The shim gives every object assigned to
  ``window.MathJax`` (Sphinx's config, then MathJax 3 itself) a ``Hub.Queue`` that calls
  ``MathJax.typesetPromise``;
* drops sphinx-thebe's scripts: the book does not use thebe (``launch_buttons.thebe: false``),
  yet they are added twice (a JS error on every page) and name a CDN.

The theme's ``_static/scripts/fontawesome.js`` (1.4 MB, every page) only redraws the icons as
SVG: its stylesheet already draws them from Font Awesome's webfont, so the build replaces the
script by a one-line stub (:func:`_no_icon_script`).

Take the course home: every HTML build also writes, into ``_static/download/``, a wheel of
``rootstab_lib`` (built from the checkout by pip, no network) and a zip of the chapter notebooks
(:func:`_downloads`); the substitutions ``{{ wheel_link }}``, ``{{ notebooks_link }}``,
``{{ wheel }}`` and ``{{ pip_install }}`` name them in the pages, and ``rootstab.js`` adds the
same three lines ("run this chapter locally") to every page's download menu.

And one fix in myst-nb itself: its ``nb_merge_streams`` merges a cell's stream outputs *in
place* (``myst_nb.core.render`` calls ``coalesce_streams`` on the notebook's own output nodes:
the first stream gets every stream's text while the others stay), so the executed copy that
myst-nb writes to ``_build/jupyter_execute`` held duplicated text. The merge is made on copies:
the page renders as before, and the executed copy is what the kernel printed (the tests compare
it with the stored notebook, ``tests/nbcompare.py``). And the texts are joined exactly
(:func:`coalesce_streams_exactly`), not with a newline after every piece as myst-nb joins them.
"""

from __future__ import annotations

import copy
import json
import shutil
import subprocess
import sys
import tempfile
import tomllib
import zipfile
from pathlib import Path
from typing import Any

from sphinx.application import Sphinx

MARKER = 'class="rootstab-plotly"'
STATIC = Path(__file__).resolve().parent / "static"
ROOT = Path(__file__).resolve().parents[2]
DOWNLOAD = "_static/download"
_VERSION = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]["version"]
WHEEL = f"rootstab_lib-{_VERSION}-py3-none-any.whl"
NOTEBOOKS_ZIP = "rootstab-notebooks.zip"
#: The three lines of "run a chapter locally" (also in the zip, as README.txt).
RUN_LOCALLY = (
    f'1. Download the library, {WHEEL}, and the notebooks, {NOTEBOOKS_ZIP} (unzip it).',
    f'2. In a fresh virtual environment: pip install "{WHEEL}[book,control]" jupyterlab',
    "3. jupyter lab 01_root_trajectories.ipynb (or any chapter), then Run → Run All Cells.",
)
WIDGET_VIEW = "application/vnd.jupyter.widget-view+json"

#: Shown in the static page in place of a live widget's output.
LIVE_NOTE = "Runs with a kernel; the figure below responds here."

MATHJAX2_SHIM = """(function () {
  var store;
  function queue() {
    var els = [].slice.call(arguments).filter(function (a) {
      return Array.isArray(a) && a[0] === "Typeset" && a[2];
    }).map(function (a) { return a[2]; });
    (function go() {
      var M = store;
      if (M && M.typesetPromise) { M.typesetPromise(els).catch(function () {}); }
      else { setTimeout(go, 100); }
    })();
  }
  Object.defineProperty(window, "MathJax", {
    configurable: true, enumerable: true,
    get: function () { return store; },
    set: function (v) {
      if (v && typeof v === "object" && !v.Hub) { v.Hub = {Queue: queue}; }
      store = v;
    }
  });
})();"""


def _is_thebe(js: Any) -> bool:
    return "sphinx-thebe" in str(js.filename or "") or "THEBE_JS_URL" in js.attributes.get(
        "body", "")


def _page_scripts(app: Sphinx, pagename: str, templatename: str, context: dict[str, Any],
                  doctree: Any) -> None:
    scripts = context.get("script_files")
    if scripts is None:
        return
    scripts[:] = [js for js in scripts if not _is_thebe(js)]
    if any(str(js.filename or "").endswith("embed-amd.js") for js in scripts):
        if MARKER in context.get("body", ""):
            app.add_js_file("plotly.min.js", priority=100)
        base = context["pathto"]("_static/html-manager", 1)
        config = {"paths": {"@jupyter-widgets/html-manager/dist": base}}
        app.add_js_file(None, body=f"var require = {json.dumps(config)};", priority=499)
        app.add_js_file(None, body=MATHJAX2_SHIM, priority=1)


def coalesce_streams_exactly(outputs: list[Any]) -> list[Any]:
    """A cell's stream outputs merged per stream name at the first one's place, their texts
    joined as a Jupyter front end joins them (exactly: myst-nb's own merge ends every piece
    with a newline, so a progress bar printed a block at a time stood one block per line); only
    the merged text's trailing whitespace is normalised to one newline. Works on copies."""
    merged: list[Any] = []
    streams: dict[str, Any] = {}
    for out in outputs:
        if out.get("output_type") != "stream":
            merged.append(out)
        elif out["name"] in streams:
            streams[out["name"]]["text"] += out["text"]
        else:
            out = copy.deepcopy(out)
            streams[out["name"]] = out
            merged.append(out)
    for out in streams.values():
        out["text"] = out["text"].rstrip() + "\n"
    return merged


def _merge_streams_on_copies() -> None:
    from myst_nb.core import render

    if getattr(render.coalesce_streams, "_rootstab_copies", False):
        return

    def coalesce_copies(outputs: list[Any]) -> list[Any]:
        return coalesce_streams_exactly(outputs)

    coalesce_copies._rootstab_copies = True  # type: ignore[attr-defined]
    render.coalesce_streams = coalesce_copies


def _no_frozen_widgets() -> None:
    """Render a widget view as :data:`LIVE_NOTE`; write no widget state into the page."""
    from docutils import nodes
    from myst_nb.core.render import NbElementRenderer

    if getattr(NbElementRenderer.render_widget_view, "_rootstab_note", False):
        return

    def render_widget_view(self: Any, data: Any) -> list[Any]:
        note = nodes.paragraph(text=LIVE_NOTE)
        note["classes"] += ["rootstab-live-note"]
        return [note]

    finalise = NbElementRenderer.render_nb_finalise

    def render_nb_finalise(self: Any, metadata: dict[str, Any]) -> None:
        metadata = {k: v for k, v in metadata.items() if k != "widgets"}
        finalise(self, metadata)

    render_widget_view._rootstab_note = True  # type: ignore[attr-defined]
    NbElementRenderer.render_widget_view = render_widget_view  # type: ignore[method-assign]
    NbElementRenderer.render_widget_view_inline = render_widget_view  # type: ignore[method-assign]
    NbElementRenderer.render_nb_finalise = render_nb_finalise  # type: ignore[method-assign]


def _link(name: str) -> str:
    return f'<a class="reference download" href="{DOWNLOAD}/{name}" download>{name}</a>'


def _static_path(app: Sphinx, config: Any) -> None:
    config.html_static_path.append(str(STATIC))
    subs = dict(config.myst_substitutions or {})
    subs.update(wheel=WHEEL, wheel_link=_link(WHEEL), notebooks_link=_link(NOTEBOOKS_ZIP),
                pip_install=f'`pip install "{WHEEL}[book,control]" jupyterlab`')
    config.myst_substitutions = subs
    if not config.html_favicon:  # else the browser asks for /favicon.ico: a 404 on every page
        config.html_favicon = str(STATIC / "favicon.svg")


def _downloads(app: Sphinx, exception: BaseException | None) -> None:
    """Write the wheel of ``rootstab_lib`` and the zip of the notebooks into the HTML output."""
    if exception is not None or app.builder.format != "html":
        return
    dest = Path(app.outdir) / DOWNLOAD
    dest.mkdir(parents=True, exist_ok=True)
    with tempfile.TemporaryDirectory() as tmp:  # a clean copy: no build/ in the checkout
        src = Path(tmp) / "src"
        src.mkdir()
        for f in ("pyproject.toml", "README.md"):
            shutil.copy2(ROOT / f, src / f)
        shutil.copytree(ROOT / "rootstab_lib", src / "rootstab_lib",
                        ignore=shutil.ignore_patterns("__pycache__", "*.pyc"))
        subprocess.run([sys.executable, "-m", "pip", "wheel", "--quiet", "--no-deps",
                        "--no-build-isolation", "--no-index", "-w", str(Path(tmp) / "w"),
                        str(src)], check=True, capture_output=True)
        shutil.copy2(Path(tmp) / "w" / WHEEL, dest / WHEEL)
    with zipfile.ZipFile(dest / NOTEBOOKS_ZIP, "w", zipfile.ZIP_DEFLATED) as z:
        for nb in sorted((ROOT / "notebooks").glob("*.ipynb")):
            z.write(nb, f"rootstab-notebooks/{nb.name}")
        z.writestr("rootstab-notebooks/README.txt", "\n".join(RUN_LOCALLY) + "\n")


def _no_icon_script(app: Sphinx, exception: BaseException | None) -> None:
    """Replace the theme's 1.4 MB SVG icon script: its CSS draws the same icons (webfont)."""
    if exception is not None or app.builder.format != "html":
        return
    script = Path(app.outdir) / "_static" / "scripts" / "fontawesome.js"
    if script.is_file():
        script.write_text("/* rootstab: the icons are drawn by the theme's stylesheet (Font "
                          "Awesome webfont); the SVG icon script is not needed. */\n")
        script.with_name("fontawesome.js.map").unlink(missing_ok=True)


def _downloads_script(app: Sphinx, pagename: str, templatename: str, context: dict[str, Any],
                      doctree: Any) -> None:
    info = {"base": context["pathto"](DOWNLOAD, 1), "wheel": WHEEL, "zip": NOTEBOOKS_ZIP,
            "lines": list(RUN_LOCALLY)}
    app.add_js_file(None, body=f"window.rootstabDownloads = {json.dumps(info)};", priority=199)


def setup(app: Sphinx) -> dict[str, Any]:
    _merge_streams_on_copies()
    _no_frozen_widgets()
    app.connect("config-inited", _static_path)
    app.add_css_file("rootstab.css")
    app.add_js_file("rootstab.js", priority=200)
    app.connect("html-page-context", _page_scripts, priority=900)
    app.connect("html-page-context", _downloads_script)
    app.connect("build-finished", _downloads)
    app.connect("build-finished", _no_icon_script)
    return {"parallel_read_safe": True, "parallel_write_safe": True, "version": "0.1"}
