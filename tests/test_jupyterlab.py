"""The interactive path: each chapter opened in JupyterLab, as a student would (issue 16).

A JupyterLab server (the venv's, with its ``python3`` kernel and the pinned ``jupyterlab_myst``
extension) is started on 127.0.0.1 with a free port, a random token and a temporary copy of
``notebooks/`` (trusted with ``jupyter trust``, as the README tells a student to do), in
temporary Jupyter config, data, runtime, settings and workspace folders. Each chapter is opened
in headless Debian Chromium (Playwright with ``executable_path``) and the test asserts:

* the notebook opens clean: not marked modified once its kernel is up (the kernel's display name
  is the notebooks' ``"Python 3"``), and, trusted, its live widgets render from the stored widget
  state (no ``VBox(children=...`` text repr);
* no raw MyST in the rendered Markdown, before and after Run All: no ``{eq}``, ``{cite``,
  ``{ref}``, ``{term}``, no ``(chN-eq-…)`` label line, no fence like "```{" or ":::{"; and the
  code the book folds (``hide-input``) is folded in JupyterLab too (``tools/fix_myst_for_lab.py``
  sets ``jupyter.source_hidden``);
* equation numbers and citations as in the book: each display shows one number, its ``\\tag``;
  each ``{eq}`` reference reads "(TAG)"; no unresolved reference; each citation (jupyterlab-myst
  resolves none) is listed with its author-year text in the chapter's JupyterLab-only first cell;
* Run All finishes with 0 error outputs and no error or stderr shown inside a widget (the
  guard test below proves that a raising ``interact`` callback is caught);
* **this is the perturbed-numerics pass of the notebooks** (tests/test_notebooks.py): the kernels
  run with round-off perturbed (``tests/perturbed_numerics.py``; the guard test checks that the
  kernel has it), and the notebook JupyterLab holds after Run All is compared with the stored
  one by nbval's comparison (``tests/nbcompare.py``), so a cell that prints round-off fails here;
* every live control (slider, dropdown, text box) changes its figure: each is moved once, and
  the time from the move to the redrawn figure is recorded in
  ``benchmarks/results/jupyterlab_latency.json`` (a benchmark figure, never asserted), with the
  per-cell execution times JupyterLab records.

One test per chapter, so that the two xdist workers share them; waiting is event-driven
(Playwright's ``wait_for_function`` polling the notebook model every 200 ms), with no sleeps.
Set ``ROOTSTAB_LAB_SHOTS=<dir>`` to save a screenshot of each chapter's first screen after
Run All.
"""

from __future__ import annotations

import json
import os
import re
import secrets
import shutil
import socket
import statistics
import subprocess
import sys
import time
import urllib.request
from pathlib import Path

import nbcompare
import pytest
from guard_notebooks import raising_widget_notebook
from perturbed_numerics import perturbed_env

ROOT = Path(__file__).resolve().parents[1]
ALL_CHAPTERS = sorted(p.name for p in (ROOT / "notebooks").glob("0*.ipynb"))
#: which chapters run: all of them (``make test``); a comma-separated list of notebook names in
#: ``ROOTSTAB_LAB_CHAPTERS`` selects some (``all`` is the default)
_SELECTED = os.environ.get("ROOTSTAB_LAB_CHAPTERS", "all")
#: the kernels' numerics: ``perturbed`` (default; this run is the perturbed-numerics pass of
#: tests/test_notebooks.py) or ``native`` (benchmarks/bench_jupyterlab_latency.py measures
#: latency with the numerics a student has)
NUMERICS = os.environ.get("ROOTSTAB_LAB_NUMERICS", "perturbed")
if NUMERICS not in ("perturbed", "native"):
    raise ValueError(f"ROOTSTAB_LAB_NUMERICS must be 'perturbed' or 'native', got {NUMERICS!r}")
CHAPTERS = ALL_CHAPTERS if _SELECTED == "all" else [c.strip() for c in _SELECTED.split(",") if c.strip()]
_UNKNOWN = sorted(set(CHAPTERS) - set(ALL_CHAPTERS))
if _UNKNOWN:
    raise ValueError(f"ROOTSTAB_LAB_CHAPTERS names no chapter: {_UNKNOWN} (known: {ALL_CHAPTERS})")
SANITIZE = ROOT / "tests" / "nbval_sanitize.cfg"
#: JupyterLab's notebook windowing: its default, "contentVisibility" (every cell in the DOM, the
#: browser skips rendering the cells out of view), which a student has; "none" (every cell
#: rendered: what the test used before) made each redraw lay out the whole notebook
WINDOWING = os.environ.get("ROOTSTAB_LAB_WINDOWING", "contentVisibility")
#: where the latency figures go (benchmarks/bench_jupyterlab_latency.py names another file)
BENCH = Path(os.environ.get("ROOTSTAB_LAB_RESULTS",
                            ROOT / "benchmarks" / "results" / "jupyterlab_latency.json"))
#: the text of the note under every live widget (rootstab_lib.viz.frontends.HTML_NOTE_LIVE)
LIVE_NOTE_START = "Live widget (needs a running Jupyter kernel"
RUN_ALL_TIMEOUT_MS = 300_000
#: the chapter opened with its stored outputs (the others are opened with their outputs
#: stripped, to save CPU): its stored live widgets must render, and opening it may change
#: nothing but the PNG snapshots jupyterlab-plotly stores of the figures it draws
STORED_CHAPTER = "05_your_own_system.ipynb"
#: each control is moved this often (a median per chapter, not one sample): 2 in `make test`,
#: 3 in benchmarks/bench_jupyterlab_latency.py (``ROOTSTAB_LAB_MOVES``)
MOVES_PER_CONTROL = int(os.environ.get("ROOTSTAB_LAB_MOVES", "2"))
if MOVES_PER_CONTROL < 1:
    raise ValueError(f"ROOTSTAB_LAB_MOVES must be >= 1, got {MOVES_PER_CONTROL}")
PLOTLY_SNAPSHOT = re.compile(r"/cells/\d+/outputs/\d+/data/image/png: undefined -> ")

pytestmark = pytest.mark.slow


def _strip_outputs(path: Path) -> None:
    """Drop a copy's stored outputs and widget state: JupyterLab then opens it without drawing
    ~20 stored figures that Run All draws again (half the CPU of opening a chapter)."""
    import nbformat

    nb = nbformat.read(path, as_version=nbformat.NO_CONVERT)
    for c in nb.cells:
        if c.cell_type == "code":
            c.outputs, c.execution_count = [], None
    nb.metadata.pop("widgets", None)
    nbformat.write(nb, path)


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@pytest.fixture(scope="module")
def lab(tmp_path_factory: pytest.TempPathFactory):
    """A JupyterLab server on a temporary, trusted copy of the notebooks: (base url, token)."""
    tmp = tmp_path_factory.mktemp("jupyterlab")
    nbdir = tmp / "notebooks"
    shutil.copytree(ROOT / "notebooks", nbdir, ignore=shutil.ignore_patterns(".ipynb_checkpoints"))
    for nb in nbdir.glob("*.ipynb"):
        if nb.name != STORED_CHAPTER:
            _strip_outputs(nb)
    settings = tmp / "settings"
    tracker = settings / "@jupyterlab" / "notebook-extension" / "tracker.jupyterlab-settings"
    tracker.parent.mkdir(parents=True)
    # JupyterLab's windowing (WINDOWING), and it records each cell's execution times
    tracker.write_text(json.dumps({"windowingMode": WINDOWING, "recordTiming": True}))
    news = settings / "@jupyterlab" / "apputils-extension" / "notification.jupyterlab-settings"
    news.parent.mkdir(parents=True)
    news.write_text(json.dumps({"fetchNews": "false"}))  # no "official Jupyter news?" toast
    for name in ("config", "data", "runtime", "workspaces"):
        (tmp / name).mkdir()
    # the kernel imports this checkout's library (ROOTSTAB_LAB_LIBRARY: another one, to
    # measure a change against it)
    env = dict(perturbed_env() if NUMERICS == "perturbed" else os.environ, PYTHONPATH=os.environ.get("ROOTSTAB_LAB_LIBRARY", str(ROOT)), JUPYTER_CONFIG_DIR=str(tmp / "config"),
               JUPYTER_DATA_DIR=str(tmp / "data"), JUPYTER_RUNTIME_DIR=str(tmp / "runtime"),
               JUPYTERLAB_SETTINGS_DIR=str(settings),
               JUPYTERLAB_WORKSPACES_DIR=str(tmp / "workspaces"), JUPYTER_PLATFORM_DIRS="1")
    jupyter = [sys.executable, "-m", "jupyter"]
    subprocess.run([*jupyter, "trust", *map(str, sorted(nbdir.glob("*.ipynb")))], env=env,
                   check=True, capture_output=True)
    port, token = _free_port(), secrets.token_hex(16)
    log = open(tmp / "lab.log", "w")  # noqa: SIM115 (closed below)
    proc = subprocess.Popen(
        [*jupyter, "lab", "--no-browser", "--ServerApp.ip=127.0.0.1", f"--ServerApp.port={port}",
         f"--IdentityProvider.token={token}", f"--ServerApp.root_dir={nbdir}",
         "--LabApp.expose_app_in_browser=True", "--ServerApp.port_retries=0",
         "--allow-root", "--LabApp.extension_manager=readonly", "--LabApp.news_url=None", "--LabApp.check_for_updates_class="
         "jupyterlab.NeverCheckForUpdate"],
        env=env, stdout=log, stderr=subprocess.STDOUT, cwd=nbdir)
    base = f"http://127.0.0.1:{port}"
    try:
        for _ in range(600):
            if proc.poll() is not None:
                break
            try:
                urllib.request.urlopen(f"{base}/api/status?token={token}", timeout=2)
                break
            except OSError:
                time.sleep(0.1)
        if proc.poll() is not None:
            pytest.fail(f"jupyter lab exited:\n{(tmp / 'lab.log').read_text()[-4000:]}")
        yield base, token, tmp
    finally:
        proc.terminate()
        try:
            proc.wait(timeout=20)
        except subprocess.TimeoutExpired:
            proc.kill()
        log.close()


# ----------------------------------------------------------------------------- in the page
_NB = "window.jupyterapp && jupyterapp.shell.currentWidget"

_KERNEL_READY = f"""() => {{
  const w = {_NB};
  if (!w || !w.context || !w.context.isReady || !w.content || !w.sessionContext) return false;
  const k = w.sessionContext.session && w.sessionContext.session.kernel;
  return !!k && k.status === 'idle' && w.content.widgets.length > 0;
}}"""

_STATE = f"""() => {{
  const w = {_NB};
  const cells = w.content.widgets.map(c => c.model);
  let code = 0, done = 0; const errors = [], times = [];
  for (const m of cells) {{
    if (m.type !== 'code') continue;
    code++;
    if (m.executionCount !== null) done++;
    for (let i = 0; i < m.outputs.length; i++) {{
      const o = m.outputs.get(i).toJSON();
      if (o.output_type === 'error') errors.push(o.ename + ': ' + o.evalue);
    }}
    const ex = m.getMetadata('execution');
    if (ex && ex['iopub.status.busy'] && ex['iopub.status.idle'])
      times.push((Date.parse(ex['iopub.status.idle']) - Date.parse(ex['iopub.status.busy'])) / 1000);
  }}
  // cells the book folds (tags) that JupyterLab shows unfolded (no jupyter.source_hidden)
  const unfolded = w.content.widgets.filter(c => {{
    const tags = c.model.getMetadata('tags') || [];
    return (tags.includes('hide-input') || tags.includes('hide-cell')) && !c.inputHidden;
  }}).length;
  const k = w.sessionContext.session.kernel;
  return {{code, done, errors, times, unfolded, status: k.status, dirty: w.context.model.dirty}};
}}"""

# What differs between the notebook model and the file (the message of a "modified" failure).
_DIRTY_DIFF = f"""async ([base, token, name]) => {{
  const file = (await (await fetch(`${{base}}/api/contents/${{name}}?token=${{token}}`)).json()).content;
  const model = {_NB}.context.model.toJSON();
  const diff = [];
  const cmp = (a, b, path) => {{
    if (diff.length > 200) return;
    if (JSON.stringify(a) === JSON.stringify(b)) return;
    if (a && b && typeof a === 'object' && typeof b === 'object') {{
      for (const k of new Set([...Object.keys(a), ...Object.keys(b)])) cmp(a[k], b[k], path + '/' + k);
    }} else diff.push(path + ': ' + String(JSON.stringify(a)).slice(0, 80) + ' -> ' + String(JSON.stringify(b)).slice(0, 80));
  }};
  cmp(file, model, '');
  return diff;
}}"""

_MYST_RENDERED = """() => {
  const w = jupyterapp.shell.currentWidget;
  const n = w.content.widgets.filter(c => c.model.type === 'markdown').length;
  const md = [...w.node.querySelectorAll('.jp-MarkdownCell')];  // attached one after another
  return n > 0 && md.length === n &&
         md.every(c => c.querySelector('.jp-InputArea > .myst, .jp-MarkdownOutput'));
}"""

_RUN_ALL_DONE = f"""() => {{
  const s = ({_STATE})();
  return (s.errors.length > 0 || (s.done === s.code && s.status === 'idle')) ? s : false;
}}"""

# The rendered Markdown's text, and what is left of the MyST source in it.
# (read with every cell rendered: _rendered_evaluate)
_MYST = """() => {
  const PANEL = () => jupyterapp.shell.currentWidget.node;
  const cells = [...PANEL().querySelectorAll('.jp-MarkdownCell')];
  const raw = [];
  const pats = [/\\{eq\\}/, /\\{cite/, /\\{ref\\}/, /\\{term\\}/, /\\{numref\\}/, /```\\{/, /:::\\{/,
                /\\{solution/, /\\{exercise/, /\\{dropdown/, /\\{admonition/];
  let unrendered = 0; const missing = [];
  for (const c of cells) {
    const out = c.querySelector('.jp-InputArea > .myst, .jp-MarkdownOutput');
    if (!out || out.offsetParent === null) {
      unrendered++;
      missing.push((out ? 'hidden: ' : 'not rendered: ') + c.textContent.slice(0, 80));
      continue;
    }
    const text = out.innerText;
    for (const line of text.split('\\n')) {
      const s = line.trim();
      if (/^\\(ch\\d+-eq-[^)]*\\)$/.test(s) || pats.some(p => p.test(s))) raw.push(s.slice(0, 100));
    }
  }
  return {cells: cells.length, unrendered, missing, raw};
}"""

# Equation numbers and citations as the book has them: every display shows exactly one number,
# its \tag (jupyterlab-myst's running number is off: the frontmatter of the chapter's first,
# JupyterLab-only cell), every {eq} reference reads "(TAG)" (its explicit title, written by
# tools/fix_myst_for_lab.py), no reference is unresolved, and every citation (jupyterlab-myst
# resolves none: it shows the key, "Citation Not Found") is listed with the book's author-year
# text in the first cell. Called with {label: tag} of every chapter.
_MYST_NUMBERS = """(tags) => {
  const panel = jupyterapp.shell.currentWidget.node;
  const outs = [...panel.querySelectorAll('.jp-MarkdownCell')].map(c =>
    c.querySelector('.jp-InputArea > .myst, .jp-MarkdownOutput')).filter(o => o);
  const r = {displays: 0, refs: 0, cites: 0, bad: [], keys: []};
  tags = Object.fromEntries(Object.entries(tags).map(([k, v]) => [k.toLowerCase(), v]));  // ids are lower case
  const known = new Set(Object.values(tags).map(t => `(${t})`));
  for (const out of outs) {
    for (const d of out.querySelectorAll('.katex-display')) {
      const tex = (d.querySelector('annotation[encoding="application/x-tex"]') || {}).textContent || '';
      const m = /\\\\tag\\{([^{}]*)\\}/.exec(tex);
      const box = d.closest('div[id]');
      const label = box && out.contains(box) ? box.id.toLowerCase() : null;
      // the numbers a reader sees: KaTeX's \\tag and jupyterlab-myst's own number beside it
      const shown = [...d.querySelectorAll('.katex-html .tag')].map(t => t.textContent.trim());
      if (box && out.contains(box))
        shown.push(...[...box.querySelectorAll(':scope > div:not(.flex-grow)')].map(e => e.textContent.trim()).filter(t => t));
      const want = label && tags[label] !== undefined ? [`(${tags[label]})`] : (m ? [`(${m[1]})`] : []);
      if (label) r.displays++;
      if (JSON.stringify(shown) !== JSON.stringify(want))
        r.bad.push(`display ${label || tex.slice(0, 40)}: shows ${JSON.stringify(shown)}, want ${JSON.stringify(want)}`);
    }
    for (const a of out.querySelectorAll('span[data-state] > a.hover-link, a.hover-link')) {
      const href = a.getAttribute('href') || '';
      const t = a.textContent.trim();
      const lab = href.startsWith('#') ? href.slice(1).toLowerCase() : '';
      if (/^ch\\d+-eq-/.test(lab)) {
        r.refs++;
        if (t !== `(${tags[lab]})`) r.bad.push(`{eq} ${lab}: reads ${JSON.stringify(t)}, want "(${tags[lab]})"`);
      } else if (href === '#' && /^\\(.*\\)$/.test(t)) {
        r.refs++;  // a display of another chapter: no target here, the text is its tag
        if (!known.has(t)) r.bad.push(`{eq} to another chapter reads ${JSON.stringify(t)}: no such tag`);
      }
    }
    for (const s of out.querySelectorAll('span[title="Cross Reference Not Found"]')) r.bad.push(`unresolved reference ${s.textContent.trim()}`);
    for (const s of out.querySelectorAll('span[title="Citation Not Found"]')) { r.cites++; r.keys.push(s.textContent.trim()); }
  }
  const first = outs.length ? outs[0].innerText : '';
  for (const k of new Set(r.keys))
    if (!new RegExp(`(^|\\\\n)\\\\s*${k}: \\\\([^)]*\\\\d{4}\\\\)`).test(first)) r.bad.push(`citation ${k}: not listed with its author-year in the first cell`);
  return r;
}"""


# Render every cell (on) or let the browser skip the cells out of view again (off), as JupyterLab's
# default windowing does (content-visibility), so that innerText reads cells out of view.
_RENDER_ALL = """(on) => {
  const old = document.getElementById('rootstab-render-all');
  if (old) old.remove();
  if (!on) return;
  const all = document.createElement('style');
  all.id = 'rootstab-render-all';
  all.textContent = '.jp-Notebook .jp-Cell { content-visibility: visible !important; }';
  document.head.appendChild(all);
}"""


def _rendered_evaluate(page, script: str, arg: object = None) -> object:
    """``page.evaluate(script, arg)`` with every cell rendered, so that ``innerText`` reads the
    cells out of view too (JupyterLab's default windowing lets the browser skip them)."""
    page.evaluate(_RENDER_ALL, True)
    try:
        return page.evaluate(script, arg)
    finally:
        page.evaluate(_RENDER_ALL, False)


def _open(page, base: str, token: str, name: str) -> None:
    """Open notebook ``name`` in a fresh JupyterLab workspace; return when its kernel is idle."""
    # ?reset: a fresh workspace, so the notebooks opened before are not reopened
    page.goto(f"{base}/lab/tree/{name}?reset&token={token}", wait_until="load")
    page.wait_for_function(_KERNEL_READY, polling=200)


def _run_all(page) -> dict:
    """Run All; return the notebook's state once every cell ran (or one failed)."""
    page.evaluate("() => { jupyterapp.commands.execute('notebook:run-all-cells'); }")
    return page.wait_for_function(_RUN_ALL_DONE, polling=200,
                                  timeout=RUN_ALL_TIMEOUT_MS).json_value()


def _close(page) -> None:
    """Shut the kernel down (its CPU and memory go to the next notebook), close the page."""
    try:
        page.evaluate(f"() => {_NB}.sessionContext.shutdown()")
    finally:
        page.close()


def _equation_tags() -> dict[str, str]:
    import importlib.util

    spec = importlib.util.spec_from_file_location("fix_myst_for_lab", ROOT / "tools/fix_myst_for_lab.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod.equation_tags()

# The live widgets: each a box whose note starts with LIVE_NOTE_START; their controls.
_LIVE = f"""() => {{
  const PANEL = () => jupyterapp.shell.currentWidget.node;
  const boxes = [...PANEL().querySelectorAll('.widget-vbox')]
    .filter(b => [...b.children].some(c => c.textContent &&
                                    c.textContent.startsWith({json.dumps(LIVE_NOTE_START)})));
  const reprs = [...PANEL().querySelectorAll('.jp-OutputArea-output')]
    .filter(o => o.textContent.startsWith('VBox(children=')).length;
  return {{boxes: boxes.length, reprs,
          controls: boxes.map(b => [...b.children].map(c =>
            c.classList.contains('widget-slider') ? 'slider'
            : c.classList.contains('widget-dropdown') ? 'dropdown'
            : c.classList.contains('widget-text') ? 'text' : null).filter(x => x))}};
}}"""

# Move control j of live box i, return the time until its figure is redrawn with new data.
_MOVE = f"""async ([i, j]) => {{
  const PANEL = () => jupyterapp.shell.currentWidget.node;
  const boxes = [...PANEL().querySelectorAll('.widget-vbox')]
    .filter(b => [...b.children].some(c => c.textContent &&
                                    c.textContent.startsWith({json.dumps(LIVE_NOTE_START)})));
  const box = boxes[i];
  // the reader has the widget in view before moving it: scroll, and let the page lay out and
  // draw what came into view before the clock starts (the first move of each widget measured
  // the scroll's layout too: 200-300 ms against 100-150 ms for the next moves)
  box.scrollIntoView({{block: 'center'}});
  const ctl = [...box.children].filter(c => c.matches('.widget-slider, .widget-dropdown, .widget-text'))[j];
  // and has put the focus on the control (clicked it: JupyterLab makes its cell the active one)
  const focusable = ctl.querySelector('.noUi-handle, select, input');
  focusable.focus();
  await new Promise(r => requestAnimationFrame(() => requestAnimationFrame(r)));
  // (at most 300 ms: on a loaded machine the page may never be idle)
  await new Promise(r => requestIdleCallback(r, {{timeout: 300}}));
  const plot = () => [...box.querySelectorAll('.js-plotly-plot')].filter(g => g.offsetParent !== null).pop();
  const sig = g => g ? JSON.stringify([g.data, g.layout && g.layout.title]) : '';
  for (let k = 0; k < 400 && !(plot() && plot()._fullLayout); k++)
    await new Promise(r => setTimeout(r, 50));
  const g0 = plot(), s0 = sig(g0);
  if (!g0) return {{error: 'no figure'}};
  let draws = 0, seen = 0; g0.on && g0.on('plotly_afterplot', () => draws++);
  performance.clearMarks('rootstab-figure-received');
  performance.clearMarks('rootstab-figure-drawn');
  let what;
  const t0 = performance.now();
  if (ctl.classList.contains('widget-slider')) {{
    const h = ctl.querySelector('.noUi-handle');
    const atMax = h.getAttribute('aria-valuenow') === h.getAttribute('aria-valuemax');
    what = atMax ? 'ArrowLeft' : 'ArrowRight';
    h.dispatchEvent(new KeyboardEvent('keydown', {{key: what, bubbles: true}}));
  }} else if (ctl.classList.contains('widget-dropdown')) {{
    const s = ctl.querySelector('select');
    s.selectedIndex = (s.selectedIndex + 1) % s.options.length;
    what = s.value;
    s.dispatchEvent(new Event('change', {{bubbles: true}}));
  }} else {{
    // a text box: alternately a bad entry (the frame then shows a message) and the original
    const inp = ctl.querySelector('input');
    if (inp.dataset.rsOriginal === undefined) {{
      inp.dataset.rsOriginal = inp.value;
      inp.value = inp.value + ' x';
    }} else {{
      inp.value = inp.dataset.rsOriginal;
      delete inp.dataset.rsOriginal;
    }}
    what = inp.value;
    inp.dispatchEvent(new Event('input', {{bubbles: true}}));
    inp.dispatchEvent(new KeyboardEvent('keydown', {{key: 'Enter', bubbles: true}}));
    inp.dispatchEvent(new Event('change', {{bubbles: true}}));
  }}
  for (;;) {{
    await new Promise(r => requestAnimationFrame(r));
    const g = plot();
    const t = performance.now() - t0;
    // the figure's data are compared only after a draw (a new plot, or a plotly_afterplot
    // event): stringifying them on every animation frame slowed the page it measures
    if (g && g._fullLayout && (g !== g0 || draws > seen)) {{
      seen = draws;
      if (sig(g) !== s0) {{
        await new Promise(r => requestAnimationFrame(r));
        const ms = performance.now() - t0;
        const at = (name) => {{
          const e = performance.getEntriesByName(name).filter(m => m.startTime >= t0);
          return e.length ? e[e.length - 1].startTime - t0 : null;
        }};
        return {{ms, what, received: at('rootstab-figure-received'), drawn: at('rootstab-figure-drawn')}};
      }}
    }}
    if (t > 30000) return {{error: 'figure unchanged after 30 s', what}};
  }}
}}"""


# Errors shown inside widgets: `interact` catches a callback's exception and shows its
# traceback in its Output widget (JupyterLab renders it as stderr), so the cell itself succeeds
# (nbval fails on it; the cell's outputs do not hold it; in JupyterLab an Output widget's
# outputs live in the page, not in the kernel). Any error or stderr output inside a widget is
# reported: a widget shows a message, never a traceback or a warning.
_WIDGET_ERRORS = """() => [...jupyterapp.shell.currentWidget.node.querySelectorAll(
  '.widget-output [data-mime-type="application/vnd.jupyter.error"],' +
  '.widget-output [data-mime-type="application/vnd.jupyter.stderr"]')]
  .map(e => e.textContent.trim().slice(-300))"""

# live widgets whose in-place plot view took over from the Output (the Output copy is hidden)
_PLOT_VIEWS = """() => [...jupyterapp.shell.currentWidget.node.querySelectorAll(
  '.rootstab-live-initial')].filter(e => e.style.display === 'none').length"""
ANYWIDGET_TIMEOUT = "[anywidget] Failed to initialize model."


def _record(chapter: str, result: dict) -> None:
    """Merge this chapter's figures into the benchmark file (xdist workers write in turn)."""
    import fcntl

    BENCH.parent.mkdir(parents=True, exist_ok=True)
    with open(BENCH.with_suffix(".lock"), "w") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)
        data = json.loads(BENCH.read_text()) if BENCH.exists() else {}
        data[chapter] = result
        BENCH.write_text(json.dumps(data, indent=1, sort_keys=True) + "\n")


@pytest.mark.parametrize("chapter", CHAPTERS)
def test_chapter_runs_in_jupyterlab_like_the_book(lab, browser, chapter: str) -> None:
    base, token, lab_tmp = lab
    page = browser.new_page(viewport={"width": 1366, "height": 900})
    errors: list[str] = []
    page.on("pageerror", lambda e: errors.append(str(e)))
    if os.environ.get("ROOTSTAB_LAB_DEBUG"):
        page.on("console", lambda m: print("console:", m.type, m.text[:300]))
        page.on("pageerror", lambda e: print("pageerror:", e.stack[:1500] if e.stack else e))
    page.set_default_timeout(120_000)
    try:
        t_open = time.monotonic()
        _open(page, base, token, chapter)
        page.wait_for_function(_MYST_RENDERED, polling=200)
        opened = page.evaluate(_STATE)
        if opened["dirty"]:
            # jupyterlab-plotly writes a PNG snapshot of each plotly figure it draws into the
            # output (by design, for export); anything else is a spurious modification
            diff = page.evaluate(_DIRTY_DIFF, [base, token, chapter])
            spurious = [d for d in diff if not PLOTLY_SNAPSHOT.match(d)]
            assert diff and not spurious, f"{chapter} is modified when it opens: {spurious}"
        problems = []  # checked at the end, so that the figures are recorded in any case
        if opened["unfolded"]:
            problems.append(f"{opened['unfolded']} cells tagged hide-input show their code in "
                            "JupyterLab: run tools/fix_myst_for_lab.py")
        before = _rendered_evaluate(page, _MYST)
        assert before["cells"] > 0 and before["unrendered"] == 0, f"MyST not rendered: {before}"
        if before["raw"]:
            problems.append(f"raw MyST on open: {before['raw']}")
        numbers = _rendered_evaluate(page, _MYST_NUMBERS, _equation_tags())
        assert numbers["displays"] > 0 and numbers["refs"] > 0, f"no equations found: {numbers}"
        if numbers["bad"]:
            problems.append(f"equation numbers / citations unlike the book: {numbers['bad'][:10]}")
        stored = page.evaluate(_LIVE)
        if chapter == STORED_CHAPTER:  # trusted: the stored widget state is drawn
            assert stored["reprs"] == 0 and stored["boxes"] > 0, f"stored widgets: {stored}"
        t_run = time.monotonic()
        state = _run_all(page)
        run_all = time.monotonic() - t_run
        assert not state["errors"], f"error outputs: {state['errors']}"
        assert not page.evaluate(_WIDGET_ERRORS), \
            f"an error inside a widget callback: {page.evaluate(_WIDGET_ERRORS)}"
        executed = Path(lab_tmp) / f"executed-{chapter}"
        model = page.evaluate(f"() => {_NB}.context.model.toJSON()")
        for cell in model["cells"]:  # JupyterLab's model says null where nbformat omits a key
            if cell.get("attachments", {}) is None:
                del cell["attachments"]
        executed.write_text(json.dumps(model))
        compared = nbcompare.compare(ROOT / "notebooks" / chapter, executed, SANITIZE)
        if compared:
            problems.append("outputs differ from the stored ones:\n"
                            + "\n\n".join(map(str, compared))[-6000:])
        after = _rendered_evaluate(page, _MYST)
        if after["raw"] or after["unrendered"]:
            problems.append(f"raw MyST after Run All: {after}")
        shots = os.environ.get("ROOTSTAB_LAB_SHOTS")
        if shots:
            page.evaluate(f"() => {{ const nb = {_NB}.content; nb.activeCellIndex = 0;"
                          " return nb.scrollToItem(0, 'start'); }")
            page.wait_for_timeout(300)  # let the scroll settle before the picture
            Path(shots).mkdir(parents=True, exist_ok=True)
            page.screenshot(path=str(Path(shots) / f"{Path(chapter).stem}.png"))
            # and the first screen with a labelled equation and a reference to one
            page.evaluate(f"""() => {{ const p = {_NB}.node;
              const eq = [...p.querySelectorAll('.jp-MarkdownCell')].find(c =>
                c.querySelector('.katex-display') && c.querySelector('a[href^="#"]'));
              if (eq) eq.scrollIntoView({{block: 'start'}}); }}""")
            page.wait_for_timeout(300)
            page.screenshot(path=str(Path(shots) / f"{Path(chapter).stem}-equations.png"))
        live = page.evaluate(_LIVE)
        moves = []
        for i, ctls in enumerate(live["controls"]):
            for j, kind in enumerate(ctls):
                # a text box's moves come in pairs (bad entry, original), so that it is left as
                # it was and the next control's change is not masked by its error message
                for _ in range(MOVES_PER_CONTROL + (kind == "text") * (MOVES_PER_CONTROL % 2)):
                    r = page.evaluate(_MOVE, [i, j])
                    assert "error" not in r, f"live widget {i}, control {j} ({kind}): {r}"
                    moves.append({"widget": i, "control": kind, "to": r["what"],
                                  "ms": round(r["ms"], 1),
                                  # when the new figure reached the page, and was drawn (the
                                  # plot view's marks; None for the Output fallback)
                                  "received_ms": r["received"] and round(r["received"], 1),
                                  "drawn_ms": r["drawn"] and round(r["drawn"], 1)})
        assert live["boxes"] > 0 and moves, "no live widget found"
        # anywidget gives a model 2 s to load its view code: on a loaded machine, during Run All,
        # a live plot view may miss that and the widget keeps its Output figure (slower
        # updates, still live): counted in the benchmark file, not an error of the book
        timeouts = errors.count(ANYWIDGET_TIMEOUT)
        errors = [e for e in errors if e != ANYWIDGET_TIMEOUT]
        assert not errors, f"page errors: {errors[:5]}"
        views = page.evaluate(_PLOT_VIEWS)
        lat = [m["ms"] for m in moves]
        _record(chapter, {
            "median_latency_ms": round(statistics.median(lat), 1),
            "max_latency_ms": round(max(lat), 1), "moves": moves,
            "live_widgets": live["boxes"], "plot_views_drawn": views,
            "anywidget_init_timeouts": timeouts,
            "run_all_s": round(run_all, 1), "open_s": round(t_run - t_open, 1),
            "slowest_cells_s": sorted((round(t, 2) for t in state["times"]), reverse=True)[:5],
        })
        assert not problems, "\n".join(problems)
    finally:
        _close(page)


def test_an_error_inside_a_widget_callback_fails_the_jupyterlab_run(lab, browser) -> None:
    """The guard of the check above: a notebook whose ``interact`` callback raises (the cell
    succeeds, the traceback sits in the widget) is caught by ``_WIDGET_ERRORS``."""
    import nbformat

    base, token, lab_tmp = lab
    nb = raising_widget_notebook()
    # and which numerics the kernel has (the perturbed pass must really be perturbed)
    nb.cells.append(nbformat.v4.new_code_cell(
        "import json, os\n"
        "from numpy._core import _multiarray_umath as m\n"
        "print(json.dumps({'on': [f for f, v in m.__cpu_features__.items() if v],\n"
        "                  'core': os.environ.get('OPENBLAS_CORETYPE')}))"))
    name = "guard_raising_widget.ipynb"
    nbformat.write(nb, Path(lab_tmp) / "notebooks" / name)
    page = browser.new_page(viewport={"width": 1366, "height": 900})
    page.set_default_timeout(120_000)
    try:
        _open(page, base, token, name)
        state = _run_all(page)
        assert not state["errors"], state  # the cell itself succeeds
        found = page.wait_for_function(f"() => {{ const e = ({_WIDGET_ERRORS})();"
                                       " return e.length ? e : false; }", polling=200,
                                       timeout=30_000).json_value()
        assert any("boom in callback" in e for e in found), found
        if NUMERICS == "perturbed":
            probe = json.loads(page.evaluate(
                f"() => {_NB}.content.widgets[1].model.outputs.get(0).toJSON().text"))
            expected = perturbed_env()
            assert probe["core"] == expected.get("OPENBLAS_CORETYPE"), probe
            assert not set(expected.get("NPY_DISABLE_CPU_FEATURES", "").split()) \
                & set(probe["on"]), probe
    finally:
        _close(page)
