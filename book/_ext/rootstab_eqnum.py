"""Sphinx extension of the rootstab book: equations carry the papers' own numbers.

A labelled MyST display whose LaTeX holds ``\\tag{X}``::

    $$
    T(x) = \\dots \\tag{16}
    $$ (ch1-eq-16)

is numbered "(16)" — the paper's own number — instead of Sphinx's running "(1.13)", and
``{eq}`ch1-eq-16``` renders the link text "(16)". The book's own equations use the same syntax
with a letter tag, ``\\tag{1.A}`` (label ``ch1-eq-A``).

How: when a document has been read (``doctree-read``), the ``\\tag{X}`` is cut out of the
display's LaTeX and remembered for its node id (``equation-<label>``); after Sphinx has numbered
the figures and equations of all documents (``env-get-updated``, run after the toctree
collector's numbering), the remembered tags replace Sphinx's numbers in
``env.toc_fignumbers``. Both places that print an equation number read them there: the HTML
writer's ``<span class="eqno">`` beside the display and the math domain's ``{eq}`` resolution.
So a display shows one number, Sphinx's, and that number is the tag, with Sphinx's permalink;
MathJax never sees the ``\\tag`` (it could not anyway: Sphinx wraps a multi-line display in
``\\begin{split}``, where ``\\tag`` is an error).

Checks (Sphinx warnings, hence errors under ``-W``):

* more than one ``\\tag`` in a display; ``\\tag*``;
* ``\\tag`` in an unlabelled display or in an amsmath environment (it could not be referenced,
  and would be numbered twice): use ``$$ … \\tag{X} $$ (label)``;
* two displays of one document with the same tag;
* in a document listed in the config value ``rootstab_tagged_chapters`` (docnames, e.g.
  ``notebooks/01_root_trajectories``): a labelled display without ``\\tag``, and a label that
  does not match its tag (:func:`label_for_tag`).

Untagged displays elsewhere keep Sphinx's numbering (chapters not yet converted, the notation
page).
"""

from __future__ import annotations

import re
from typing import Any

from docutils import nodes
from sphinx.application import Sphinx
from sphinx.environment import BuildEnvironment
from sphinx.util import logging

logger = logging.getLogger(__name__)

TAG_RE = re.compile(r"\\tag(\*?)\s*\{([^{}]*)\}")
LABEL_RE = re.compile(r"ch(\d+)-eq-(.+)")


def find_tags(latex: str) -> list[tuple[str, str]]:
    """All ``\\tag{X}`` / ``\\tag*{X}`` of a display's LaTeX, as ``(star, X)`` pairs."""
    return [(m.group(1), m.group(2).strip()) for m in TAG_RE.finditer(latex)]


def strip_tag(latex: str) -> str:
    """The LaTeX with its ``\\tag{…}`` removed (and the whitespace it leaves at line ends)."""
    out = TAG_RE.sub("", latex)
    return "\n".join(line.rstrip() for line in out.splitlines()).strip("\n")


def label_for_tag(chapter: int, tag: str) -> str:
    """The label a display of chapter ``chapter`` tagged ``tag`` must carry.

    The book's own equations are tagged ``<chapter>.<capital letters>`` and labelled by the
    letters: ``1.A`` -> ``ch1-eq-A``. A paper's number becomes the label's tail with every run
    of other characters than letters and digits turned into one ``-`` and a prime into ``p``:
    ``16`` -> ``ch1-eq-16``, ``5.14`` -> ``ch3-eq-5-14``, ``9'`` -> ``ch1-eq-9p``.
    """
    own = re.fullmatch(rf"{chapter}\.([A-Z]+)", tag)
    if own:
        return f"ch{chapter}-eq-{own.group(1)}"
    tail = re.sub(r"[^0-9A-Za-z]+", "-", tag.replace("'", "p")).strip("-")
    return f"ch{chapter}-eq-{tail}"


def label_matches_tag(label: str, tag: str) -> bool:
    """Whether ``label`` (``ch<N>-eq-…``) is the label :func:`label_for_tag` gives ``tag``."""
    m = LABEL_RE.fullmatch(label)
    return bool(m) and label_for_tag(int(m.group(1)), tag) == label


def _tags(env: BuildEnvironment) -> dict[str, dict[str, str]]:
    if not hasattr(env, "rootstab_eqtags"):
        env.rootstab_eqtags = {}  # type: ignore[attr-defined]
    return env.rootstab_eqtags  # type: ignore[attr-defined]


def _doctree_read(app: Sphinx, doctree: nodes.document) -> None:
    env = app.env
    docname = env.docname
    strict = docname in set(app.config.rootstab_tagged_chapters)
    found: dict[str, str] = {}
    seen: dict[str, str] = {}
    for node in doctree.findall(nodes.math_block):
        latex = node.astext()
        tags = find_tags(latex)
        label = node.get("label")
        amsmath = node.get("nowrap") or "amsmath" in node.get("classes", [])
        if amsmath or not label:
            if tags:
                logger.warning(r"\tag in %s: write a tagged display as "
                               r"'$$ … \tag{X} $$ (label)'",
                               "an amsmath environment" if amsmath else "an unlabelled display",
                               location=node)
            continue
        if not tags:
            if strict:
                logger.warning(r"labelled display %r has no \tag{}: in this chapter every "
                               r"labelled display carries the paper's number (\tag{16}) or "
                               r"the book's (\tag{1.A})", label, location=node)
            continue
        if len(tags) > 1 or tags[0][0]:
            logger.warning(r"display %r: exactly one \tag{X} (not \tag*, not several)",
                           label, location=node)
            continue
        tag = tags[0][1]
        if not tag:
            logger.warning(r"display %r: empty \tag{}", label, location=node)
            continue
        if tag in seen:
            logger.warning(r"display %r: \tag{%s} is already used by %r in this document",
                           label, tag, seen[tag], location=node)
            continue
        seen[tag] = label
        if strict and not label_matches_tag(label, tag):
            logger.warning(r"display %r: label does not match \tag{%s} (expected %r)",
                           label, tag, _expected_label(label, tag), location=node)
        text = strip_tag(latex)
        node.children = []
        node += nodes.Text(text)
        node.rawsource = text
        node["number"] = tag
        node["rootstab_tag"] = tag
        node_id = nodes.make_id(f"equation-{label}")
        found[node_id] = tag
        domain = env.get_domain("math")
        if label in domain.equations:  # type: ignore[attr-defined]
            domain.equations[label] = (docname, tag)  # type: ignore[attr-defined]
    if found:
        _tags(env)[docname] = found
    else:
        _tags(env).pop(docname, None)


def _expected_label(label: str, tag: str) -> str:
    m = LABEL_RE.fullmatch(label)
    return label_for_tag(int(m.group(1)), tag) if m else f"ch<N>-eq-… made from {tag!r}"


def _purge(app: Sphinx, env: BuildEnvironment, docname: str) -> None:
    _tags(env).pop(docname, None)


def _merge(app: Sphinx, env: BuildEnvironment, docnames: set[str],
           other: BuildEnvironment) -> None:
    for docname, found in _tags(other).items():
        if docname in docnames:
            _tags(env)[docname] = found


def _apply_numbers(app: Sphinx, env: BuildEnvironment) -> list[str]:
    """Replace Sphinx's equation numbers of the tagged displays by their tags."""
    changed = []
    for docname, found in _tags(env).items():
        numbers = env.toc_fignumbers.setdefault(docname, {}).setdefault("displaymath", {})
        for node_id, tag in found.items():
            if numbers.get(node_id) != (tag,):
                numbers[node_id] = (tag,)
                changed.append(docname)
    return sorted(set(changed))


def setup(app: Sphinx) -> dict[str, Any]:
    app.add_config_value("rootstab_tagged_chapters", [], "env", [list, tuple])
    app.connect("doctree-read", _doctree_read)
    app.connect("env-purge-doc", _purge)
    app.connect("env-merge-info", _merge)
    # after sphinx.environment.collectors.toctree (priority 500) has numbered everything
    app.connect("env-get-updated", _apply_numbers, priority=900)
    return {"parallel_read_safe": True, "parallel_write_safe": True, "version": "0.1"}
