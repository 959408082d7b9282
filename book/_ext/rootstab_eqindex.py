"""Sphinx extension of the rootstab book: the equation index, generated at every build.

For each of the four papers, every numbered equation of the paper → the book's display of it →
the library functions whose docstrings cite it → the tests that exercise those functions.
Nothing is typed in but the papers' own lists of equation numbers (:data:`PAPERS`, from the
transcriptions in the papers' folder); the rest is read from the tree at build time, so the
index stays current:

* **book displays** — the chapters' labelled displays (``$$ … $$ (label)`` in the notebooks'
  markdown, or ``{math}`` with ``:label:``).  The paper's number is the display's ``\\tag{…}``
  when it has one (the convention of issue 11: ``\\tag{16}``, label ``ch1-eq-16``), else it is
  read from the label (``ch2-eq-1-7`` → (1.7); a suffix marks a variant: ``ch1-eq-9-printed``
  is (9) as printed).  A label whose number the paper does not have (``ch1-eq-31``, the book's
  own ``ch1-eq-A`` / ``\\tag{1.A}``) is the book's own display, not indexed.  The paper is the
  chapter's (``chN``).
* **library** — the docstrings of ``rootstab_lib`` (read with :mod:`ast`, nothing imported),
  citations normalised from the forms in use: ``eq. (3.2) of Borovoy 1990``,
  ``eqs. (7)–(11) of Koryukin & Voevoda 2014``, ``the paper's eq. (16)``, ``eqs. (6), (9)``,
  ``equation (3.2)``, ``(1.7)–(1.8)``, ``criterion (4.6)`` and, in a module about one paper only,
  a bare dotted number ``(1.4)``.  A range ``(a)–(b)`` covers the paper's equations from a to b.
  The paper is the one named after the citation (``of``/``in`` Bendrikov, Borovoy, Golubev,
  Koryukin), else the paper the module is about (:data:`MODULE_PAPER`); a module about no paper
  (``poly``, ``regions``, …) counts only citations that name one.
* **tests** — the test functions of ``tests/`` that call (or name) the function, in a test file
  that imports from the function's package.

The page ``book/equation_index.md`` holds one ``{rootstab-eqindex}`` directive per paper and a
``{rootstab-eqindex-gaps}`` directive: the documentation check (equations with a library
function but no book display, and the reverse).
"""

from __future__ import annotations

import ast
import json
import re
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parents[2]


def _seq(prefix: str, lo: int, hi: int) -> list[str]:
    return [f"{prefix}{i}" for i in range(lo, hi + 1)]


#: The papers: key → (citation, chapter, notebook, numbered equations in the paper's order).
#: The equation lists are the papers' own numbering (the transcriptions in the papers' folder).
PAPERS: dict[str, dict[str, Any]] = {
    "bendrikov1971": {
        "cite": "Bendrikov & Fonseca Araujo 1971", "chapter": 1,
        "notebook": "notebooks/01_root_trajectories",
        "equations": _seq("", 1, 16),
    },
    "borovoy1990": {
        "cite": "Borovoy 1990", "chapter": 2, "notebook": "notebooks/02_manipulator",
        "equations": (_seq("1.", 1, 8) + ["2.1"] + _seq("3.", 1, 5) + _seq("4.", 1, 2)
                      + _seq("5.", 1, 5) + _seq("6.", 1, 8) + _seq("7.", 1, 5) + ["9.1"]),
    },
    "golubev2003": {
        "cite": "Golubev 2003", "chapter": 3, "notebook": "notebooks/03_balancing_robot",
        "equations": (_seq("1.", 1, 10) + _seq("2.", 1, 5) + _seq("3.", 1, 10)
                      + _seq("4.", 1, 8) + _seq("5.", 1, 14) + _seq("6.", 1, 5)),
    },
    "koryukin2014": {
        "cite": "Koryukin & Voevoda 2014", "chapter": 4, "notebook": "notebooks/04_three_mass",
        "equations": _seq("", 1, 17),
    },
}

#: Author names in citations → paper key.
AUTHORS: dict[str, str] = {"Bendrikov": "bendrikov1971", "Borovoy": "borovoy1990",
                           "Golubev": "golubev2003", "Koryukin": "koryukin2014"}

#: Module path fragments → the paper a module is about (first match wins).
MODULE_PAPER: tuple[tuple[str, str], ...] = (
    ("bendrikov1971", "bendrikov1971"), ("rootlocus", "bendrikov1971"),
    ("ch1_", "bendrikov1971"),
    ("borovoy1990", "borovoy1990"), ("manipulator", "borovoy1990"), ("ch2_", "borovoy1990"),
    ("golubev2003", "golubev2003"), ("balancing_robot", "golubev2003"),
    ("ch3_", "golubev2003"),
    ("koryukin2014", "koryukin2014"), ("three_mass", "koryukin2014"), ("ch4_", "koryukin2014"),
)

_NUM = r"\((\d+(?:\.\d+)?)\)"
_SEP = r"\s*(?:[–—-]|,\s*(?:and\s+)?|/|\s(?:and|or)\s)\s*"
_KEYWORD = (r"(?:[Ee]qs?\.|[Ee]quations?|[Cc]riteri(?:on|a)|[Cc]onditions?|[Ff]ormulas?|"
            r"[Ii]nequalit(?:y|ies)|[Ss]ystems?)")
#: A citation with a keyword: ``eq. (3.2)``, ``eqs. (6), (9)``, ``equations (1.7)–(1.8)``.
CITATION = re.compile(_KEYWORD + r"\s*(" + _NUM + r"(?:" + _SEP + _NUM + r")*)")
#: A bare citation ``(1.4)`` or ``(3.1)–(4.2)`` (dotted numbers only, in a one-paper module).
BARE = re.compile(r"(?<![\w`:])(" + _NUM + r"(?:" + _SEP + _NUM + r")*)")
#: The paper named after a citation: ``of Bendrikov & Fonseca 1971``, ``in Golubev 2003``.
PAPER_AFTER = re.compile(r"\s*(?:of|in)\s+(?:the\s+paper\s+)?(?:[A-Z][a-z]+\s+)?"
                         r"(Bendrikov|Borovoy|Golubev|Koryukin)")
#: A display with a label: ``$$ … $$ (label)``.
DISPLAY = re.compile(r"\$\$(.+?)\$\$[ \t]*\(([A-Za-z0-9_.:-]+)\)", re.S)
#: A ``{math}`` directive with a label.
MATH_DIRECTIVE = re.compile(r"```\{math\}\s*\n((?::[a-z]+:.*\n)*)(.*?)```", re.S)
TAG = re.compile(r"\\tag\*?\{([^}]*)\}")
LABEL = re.compile(r"^ch(\d+)-eq-(\d+(?:-\d+)*)(?:-([a-z][\w-]*))?$")
HEADING = re.compile(r"^(#{1,6})\s+(.*?)\s*$", re.M)


@dataclass(frozen=True)
class Display:
    """A labelled display of the book that shows a paper's equation."""

    paper: str
    number: str
    label: str
    notebook: str
    section: str
    variant: str = ""


@dataclass(frozen=True)
class Citation:
    """A library object whose docstring cites a paper's equation."""

    paper: str
    number: str
    obj: str  # dotted name of the module, function, class or method
    kind: str  # "module", "function", "class", "method"
    text: str  # the citation as written


@dataclass
class Index:
    """The equation index of a tree: displays, citations and tests per paper equation."""

    displays: list[Display] = field(default_factory=list)
    citations: list[Citation] = field(default_factory=list)
    tests: dict[str, list[str]] = field(default_factory=dict)  # obj → test ids
    own_displays: list[tuple[str, str]] = field(default_factory=list)  # (label, notebook)
    unrendered: list[tuple[str, str]] = field(default_factory=list)  # (label, notebook)

    def rows(self, paper: str) -> list[dict[str, Any]]:
        """One row per equation of ``paper`` that the book shows or the library cites."""
        out = []
        for num in PAPERS[paper]["equations"]:
            disp = [d for d in self.displays if d.paper == paper and d.number == num]
            cites = [c for c in self.citations if c.paper == paper and c.number == num]
            kinds = {c.obj: c.kind for c in self.citations}
            # functions, classes and methods; a module only if no function of it cites the
            # equation (its docstring is then the library's only word on it)
            objs = sorted({c.obj for c in cites if c.kind != "module"})
            objs += sorted({c.obj for c in cites if c.kind == "module"
                            and not any(o.startswith(c.obj + ".") for o in objs)})
            if not disp and not objs:
                continue
            tests = sorted({t for o in objs for t in self.tests.get(o, [])})
            out.append({"number": num, "displays": disp, "objects": objs,
                        "kinds": {o: kinds[o] for o in objs}, "tests": tests})
        return out

    def gaps(self, paper: str) -> dict[str, list[str]]:
        """Equations with a function but no display, a display but no function, or neither."""
        shown = {d.number for d in self.displays if d.paper == paper}
        cited = {c.number for c in self.citations if c.paper == paper}
        eqs = PAPERS[paper]["equations"]
        return {"function_no_display": [n for n in eqs if n in cited and n not in shown],
                "display_no_function": [n for n in eqs if n in shown and n not in cited],
                "neither": [n for n in eqs if n not in shown and n not in cited]}


# ------------------------------------------------------------------------------ book displays
def paper_number(label: str, tag: str | None) -> tuple[str, str, str] | None:
    """(paper, paper's equation number, variant) of a chapter display, or None (book's own)."""
    m = LABEL.match(label)
    chap = re.match(r"^ch(\d+)-", label)
    if chap is None:
        return None
    paper = next((k for k, v in PAPERS.items() if v["chapter"] == int(chap.group(1))), None)
    if paper is None:
        return None
    eqs = PAPERS[paper]["equations"]
    if tag is not None:
        tag = tag.strip()
        return (paper, tag, m.group(3) or "" if m else "") if tag in eqs else None
    if m is None:
        return None
    num = m.group(2).replace("-", ".")
    return (paper, num, m.group(3) or "") if num in eqs else None


def _markdown_cells(path: Path) -> list[str]:
    if path.suffix == ".ipynb":
        nb = json.loads(path.read_text(encoding="utf-8"))
        return ["".join(c["source"]) if isinstance(c["source"], list) else c["source"]
                for c in nb.get("cells", []) if c.get("cell_type") == "markdown"]
    return [path.read_text(encoding="utf-8")]


def _starts_block(text: str, pos: int) -> bool:
    """True if the ``$$`` at ``pos`` opens a block: the line before it is blank (or a fence
    or heading line, or there is none).  A ``$$ … $$ (label)`` continuing a paragraph is
    parsed by MyST as inline math: no display, no label (its ``(label)`` shows as text)."""
    line_start = text.rfind("\n", 0, pos)
    if line_start < 0:
        return True
    prev = text[text.rfind("\n", 0, line_start) + 1:line_start].strip()
    return not prev or prev.startswith(("```", ":::", "#"))


def book_displays(root: Path, unrendered: list[tuple[str, str]] | None = None,
                  ) -> tuple[list[Display], list[tuple[str, str]]]:
    """The labelled displays of the chapters (``notebooks/*.ipynb``, ``*.md``).

    Returns the displays of paper equations and the book's own labelled displays
    ``(label, notebook)``; a labelled ``$$`` that does not open a block (see
    :func:`_starts_block`) is appended to ``unrendered`` instead.
    """
    found: list[Display] = []
    own: list[tuple[str, str]] = []
    for path in sorted((root / "notebooks").glob("*.ipynb")) + sorted(
            (root / "notebooks").glob("*.md")):
        notebook = f"notebooks/{path.stem}"
        section = ""
        for text in _markdown_cells(path):
            events = [(m.start(), "h", m) for m in HEADING.finditer(text)]
            events += [(m.start(), "d", m) for m in DISPLAY.finditer(text)]
            events += [(m.start(), "m", m) for m in MATH_DIRECTIVE.finditer(text)]
            for _, what, m in sorted(events, key=lambda e: e[0]):
                if what == "h":
                    section = re.sub(r"\s+", " ", m.group(2))
                    continue
                if what == "d":
                    body, label = m.group(1), m.group(2)
                    if not _starts_block(text, m.start()):
                        if unrendered is not None:
                            unrendered.append((label, notebook))
                        continue
                else:
                    opts = dict(re.findall(r":([a-z]+):\s*(.*)", m.group(1)))
                    body, label = m.group(2), opts.get("label", "").strip()
                    if not label:
                        continue
                tags = TAG.findall(body)
                pn = paper_number(label, tags[0] if tags else None)
                if pn is None:
                    own.append((label, notebook))
                    continue
                found.append(Display(pn[0], pn[1], label, notebook, section, pn[2]))
    return found, own


# ----------------------------------------------------------------------------------- library
def module_paper(modname: str) -> str | None:
    """The paper a module is about, from its dotted name (None for a generic module)."""
    return next((p for frag, p in MODULE_PAPER if frag in modname), None)


def expand(paper: str, numbers: list[str], seps: list[str]) -> list[str]:
    """The equation numbers of a citation: ``(a)–(b)`` covers the paper's a … b."""
    eqs = PAPERS[paper]["equations"]
    out: list[str] = []
    for i, num in enumerate(numbers):
        if i > 0 and re.fullmatch(r"\s*[–—-]\s*", seps[i - 1]) and out and out[-1] in eqs \
                and num in eqs:
            lo, hi = eqs.index(out[-1]), eqs.index(num)
            out += eqs[lo + 1:hi + 1]
        else:
            out.append(num)
    return [n for n in dict.fromkeys(out) if n in eqs]


def citations_in(doc: str, default_paper: str | None) -> list[tuple[str, str, str]]:
    """(paper, number, text) of every equation a docstring cites."""
    text = re.sub(r"\s+", " ", doc)
    out: list[tuple[str, str, str]] = []
    taken: list[tuple[int, int]] = []
    for pattern, bare in ((CITATION, False), (BARE, True)):
        for m in pattern.finditer(text):
            span = m.span(1)
            if any(a <= span[0] < b for a, b in taken):
                continue
            after = PAPER_AFTER.match(text, m.end())
            paper = AUTHORS[after.group(1)] if after else default_paper
            if paper is None:
                continue
            group = m.group(1)
            numbers = re.findall(_NUM, group)
            if bare and not all("." in n for n in numbers):
                continue  # a bare (3) is too ambiguous; dotted numbers only
            seps = re.split(_NUM, group)[2:-1:2]
            nums = expand(paper, numbers, seps)
            if nums:
                taken.append(span)
                cited = text[m.start():after.end() if after else m.end()]
                out += [(paper, n, cited) for n in nums]
    return out


def _docstrings(path: Path, modname: str) -> list[tuple[str, str, str]]:
    """(dotted name, kind, docstring) of a module and its public functions, classes, methods."""
    tree = ast.parse(path.read_text(encoding="utf-8"))
    out = []
    doc = ast.get_docstring(tree)
    if doc:
        out.append((modname, "module", doc))

    def visit(body: list[ast.stmt], prefix: str, in_class: bool) -> None:
        for node in body:
            if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef, ast.ClassDef)):
                if node.name.startswith("_"):
                    continue
                name = f"{prefix}.{node.name}"
                d = ast.get_docstring(node)
                if isinstance(node, ast.ClassDef):
                    if d:
                        out.append((name, "class", d))
                    visit(node.body, name, True)
                elif d:
                    out.append((name, "method" if in_class else "function", d))

    visit(tree.body, modname, False)
    return out


def library_citations(root: Path, package: str = "rootstab_lib") -> list[Citation]:
    """Every equation citation in the docstrings of the public modules of ``package``."""
    out: list[Citation] = []
    base = root / package
    for path in sorted(base.rglob("*.py")):
        rel = path.relative_to(root).with_suffix("")
        parts = list(rel.parts)
        if parts[-1] == "__init__":
            parts = parts[:-1]
        if any(p.startswith("_") for p in parts):
            continue  # private modules are not documented
        modname = ".".join(parts)
        default = module_paper(modname)
        for name, kind, doc in _docstrings(path, modname):
            for paper, num, text in citations_in(doc, default):
                out.append(Citation(paper, num, name, kind, text))
    return list(dict.fromkeys(out))


# ------------------------------------------------------------------------------------- tests
def test_references(root: Path, objects: list[str]) -> dict[str, list[str]]:
    """Object → the test functions (``tests/test_x.py::test_y``) that name it.

    A test names an object if its body uses the object's last name component (a call, an
    attribute or a bare name) and its file imports from the object's package (a module name
    of the object's dotted path, after ``rootstab_lib``).
    """
    wanted: dict[str, list[str]] = {}
    for obj in objects:
        wanted.setdefault(obj.rsplit(".", 1)[-1], []).append(obj)
    out: dict[str, list[str]] = {o: [] for o in objects}
    for path in sorted((root / "tests").glob("test_*.py")):
        src = path.read_text(encoding="utf-8")
        tree = ast.parse(src)
        imported = " ".join(ast.unparse(n) for n in ast.walk(tree)
                            if isinstance(n, (ast.Import, ast.ImportFrom)))
        for node in ast.walk(tree):
            if not (isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef))
                    and node.name.startswith("test")):
                continue
            used = {n.id for n in ast.walk(node) if isinstance(n, ast.Name)}
            used |= {n.attr for n in ast.walk(node) if isinstance(n, ast.Attribute)}
            for short in used & wanted.keys():
                for obj in wanted[short]:
                    if all(p in imported for p in _package_keys(obj)):
                        out[obj].append(f"{path.relative_to(root).as_posix()}::{node.name}")
    return {k: sorted(set(v)) for k, v in out.items()}


#: First-level subpackages that group modules about different papers.
GROUPS = ("models", "chapters", "checks", "papers")


def _package_keys(obj: str) -> list[str]:
    """The names a test file must import for its tests to count for ``obj``: the package
    (``rootlocus``), or a group and its member (``models`` and ``three_mass``)."""
    parts = obj.split(".")[1:]
    if not parts:
        return [obj]
    if parts[0] in GROUPS and len(parts) > 1:
        return ["rootstab_lib", parts[0], parts[1]]
    return ["rootstab_lib", parts[0]]


def collect(root: Path = ROOT) -> Index:
    """The equation index of the tree at ``root``."""
    unrendered: list[tuple[str, str]] = []
    displays, own = book_displays(root, unrendered)
    cites = library_citations(root)
    objs = sorted({c.obj for c in cites})
    return Index(displays, cites, test_references(root, objs), own, unrendered)


# ------------------------------------------------------------------------------------ render
def _display_name(obj: str, kind: str) -> str:
    """The short name a table shows: the function, ``Class.method`` or the module's last name."""
    parts = obj.split(".")
    if kind == "method" and len(parts) > 2:
        return ".".join(parts[-2:])
    return parts[-1]


def markdown_table(index: Index, paper: str,
                   link: Callable[[str, str], str] | None = None, max_objects: int = 6,
                   max_tests: int = 3) -> str:
    """The MyST table of one paper's rows; ``link(obj, kind)`` renders a library object."""
    if link is None:
        def link(obj: str, kind: str) -> str:
            role = "py:mod" if kind == "module" else "py:obj"
            return f"{{{role}}}`{_display_name(obj, kind)} <{obj}>`"
    lines = ["| eq. | book | library | tests |", "|---|---|---|---|"]
    for row in index.rows(paper):
        book = "; ".join(
            f"{{eq}}`{d.label}`" + (f" ({d.variant})" if d.variant else "")
            + (f", *{_escape(d.section)}*" if d.section else "")
            for d in row["displays"]) or "—"
        objs = row["objects"]
        lib = ", ".join(link(o, row["kinds"][o]) for o in objs[:max_objects]) or "—"
        if len(objs) > max_objects:
            lib += f" (+{len(objs) - max_objects} more)"
        tests = row["tests"]
        shown = ", ".join(f"`{t.split('::')[1]}`" for t in tests[:max_tests])
        if len(tests) > max_tests:
            shown += f" (+{len(tests) - max_tests} more)"
        lines.append(f"| ({row['number']}) | {book} | {lib} | {shown or '—'} |")
    return "\n".join(lines) + "\n"


def _escape(text: str) -> str:
    return text.replace("|", "\\|").replace("*", "\\*")


def gaps_markdown(index: Index) -> str:
    """The documentation check, as MyST markdown (a bullet list per paper)."""
    out = []
    for paper, meta in PAPERS.items():
        g = index.gaps(paper)

        def fmt(nums: list[str]) -> str:
            return ", ".join(f"({n})" for n in nums) or "none"

        out.append(f"- **{meta['cite']}** (chapter {meta['chapter']}): "
                   f"a library function but no book display: {fmt(g['function_no_display'])}; "
                   f"a book display but no library function: {fmt(g['display_no_function'])}; "
                   f"neither: {fmt(g['neither'])}.")
    if index.unrendered:
        out.append("")
        out.append("Labelled displays that do not render as displays (the `$$` continues a "
                   "paragraph, so MyST reads inline math and the label is lost): "
                   + ", ".join(f"`{label}` ({nb})" for label, nb in index.unrendered) + ".")
    return "\n".join(out) + "\n"


# ------------------------------------------------------------------------------------ sphinx
def setup(app: Any) -> dict[str, Any]:
    from docutils import nodes
    from docutils.statemachine import StringList
    from sphinx.util.docutils import SphinxDirective

    cache: dict[str, Index] = {}

    def index_for(env: Any) -> Index:
        if "index" not in cache:
            cache["index"] = collect(ROOT)
        return cache["index"]

    def link_for(obj: str, kind: str) -> str:
        # the API reference documents each object once, at its import home
        # (rootstab_api.homes); link that entry, shown without the "rootstab_lib." prefix
        name = _display_name(obj, kind)
        if kind == "module":
            return f"{{py:mod}}`{name} <{obj}>`"
        home = api_home(obj)
        if home is None:
            return f"`{name}`"
        return f"{{py:obj}}`{name} <{home}>`"

    def api_home(obj: str) -> str | None:
        import rootstab_api as api

        parts = obj.split(".")
        for i in range(len(parts) - 1, 0, -1):  # the class or function, then its attributes
            found, value = api._resolve(".".join(parts[:i + 1]))
            if found and not isinstance(value, type(api)):
                home = api.homes().get(api._key(parts[i], value))
                if home is not None:
                    return ".".join([home, *parts[i + 1:]])
        return None

    class EqIndex(SphinxDirective):
        required_arguments = 1

        def run(self) -> list[Any]:
            paper = self.arguments[0]
            if paper not in PAPERS:
                raise self.error(f"unknown paper {paper!r}; one of {sorted(PAPERS)}")
            idx = index_for(self.env)
            for p in (ROOT / "notebooks").glob("*.ipynb"):
                self.env.note_dependency(str(p))
            for p in (ROOT / "rootstab_lib").rglob("*.py"):
                self.env.note_dependency(str(p))
            for p in (ROOT / "tests").glob("test_*.py"):
                self.env.note_dependency(str(p))
            text = markdown_table(idx, paper, link_for)
            node = nodes.container(classes=["rootstab-eqindex"])
            self.state.nested_parse(StringList(text.splitlines(), source="<eqindex>"),
                                    self.content_offset, node)
            return [node]

    class EqIndexGaps(SphinxDirective):
        def run(self) -> list[Any]:
            text = gaps_markdown(index_for(self.env))
            node = nodes.container()
            self.state.nested_parse(StringList(text.splitlines(), source="<eqindex>"),
                                    self.content_offset, node)
            return node.children

    app.add_directive("rootstab-eqindex", EqIndex)
    app.add_directive("rootstab-eqindex-gaps", EqIndexGaps)
    app.connect("env-purge-doc", lambda app, env, doc: cache.clear())
    return {"parallel_read_safe": True, "parallel_write_safe": True, "version": "0.1"}
