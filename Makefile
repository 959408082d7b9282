# rootstab — build the book and run the tests from a clean clone.
#   make book   create .venv, install pinned requirements + vendored browser scripts,
#               execute the notebooks (cached) and build static HTML into book/_build/html,
#               with a wheel of rootstab_lib and a zip of the notebooks in
#               book/_build/html/_static/download/ (written by book/_ext/rootstab_ext.py)
#   make test   the same environment, then every test (fresh execution, book build, browser)
SHELL := /bin/bash
PYTHON ?= python3
VENV := .venv
BIN := $(VENV)/bin
VENDOR := book/vendor
HTML := book/_build/html

.PHONY: book test labtest venv vendor lint bench serve nbcheck clean check-book-tools check-test-tools

# ---------------------------------------------------------------------------- prerequisites
# Checked first, in a second, before anything is installed: a missing program stops make with
# the exact command that installs it (Debian/Ubuntu names; .ci/run installs Chromium itself).
check-book-tools:
	@$(PYTHON) -c 'import sys, venv, ensurepip; sys.exit(sys.version_info < (3, 11))' 2>/dev/null \
	  || { echo "make: Python >= 3.11 with venv is missing ($(PYTHON)). Install it: sudo apt-get install python3 python3-venv" >&2; exit 1; }
	@command -v node >/dev/null 2>&1 \
	  || { echo "make: node (Node.js 20) is missing. Install it: sudo apt-get install nodejs npm" >&2; exit 1; }
	@command -v npm >/dev/null 2>&1 \
	  || { echo "make: npm is missing. Install it: sudo apt-get install npm" >&2; exit 1; }

CHROMIUM ?= $(or $(shell command -v chromium 2>/dev/null),/usr/bin/chromium)
check-test-tools: check-book-tools
	@test -x "$(CHROMIUM)" \
	  || { echo "make: chromium is missing (the browser tests need Debian's chromium). Install it: sudo apt-get install chromium" >&2; exit 1; }

$(BIN)/.installed: requirements.txt pyproject.toml
	test -x $(BIN)/python || $(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip
	$(BIN)/python -m pip install --quiet -r requirements.txt
	$(BIN)/python -m pip install --quiet --no-deps -e .
	$(BIN)/python -m ipykernel install --sys-prefix --name python3 --display-name "Python 3" >/dev/null
	touch $@

venv: $(BIN)/.installed

$(VENDOR)/.installed: package.json package-lock.json
	npm ci --no-audit --no-fund --ignore-scripts
	rm -rf $(VENDOR) && mkdir -p $(VENDOR)/mathjax $(VENDOR)/html-manager
	cp -r node_modules/mathjax/es5/. $(VENDOR)/mathjax/
	cp -r node_modules/@jupyter-widgets/html-manager/dist/. $(VENDOR)/html-manager/
	cp node_modules/requirejs/require.js $(VENDOR)/require.js
	cp node_modules/plotly.js-basic-dist-min/plotly-basic.min.js $(VENDOR)/plotly.min.js
	touch $@

vendor: $(VENDOR)/.installed

# Incremental by default (a rebuild with nothing changed takes seconds). But Sphinx rewrites
# only the pages whose sources changed, and the execution cache is keyed by the notebooks'
# code only: so if anything under rootstab_lib/, book/ or notebooks/ is newer than the last
# build, every page is rewritten (--all; sidebars and cross-page titles stay current), and if
# the library or the environment (rootstab_lib/, requirements.txt, pyproject.toml) changed,
# the execution cache is dropped so that every notebook runs afresh.
# The stamp is taken *before* the build and kept only if the build succeeds, so an edit made
# while a build runs is newer than the stamp and seen by the next build.
STAMP := book/_build/.last-build.stamp
NEWER = find $(1) \( -path book/_build -o -path book/vendor -o -name __pycache__ \
          -o -name .ipynb_checkpoints \) -prune -o -type f -newer $(STAMP) -print
LIB_CHANGED = $(call NEWER,rootstab_lib requirements.txt pyproject.toml)
SRC_CHANGED = $(call NEWER,rootstab_lib book notebooks)

book: check-book-tools venv vendor
	@mkdir -p book/_build && touch $(STAMP).next
	@if [ ! -f $(STAMP) ] || [ -n "$$($(LIB_CHANGED) | head -1)" ]; then \
	  echo "library or environment changed since the last build: executing every notebook afresh"; \
	  rm -rf book/_build/.jupyter_cache; fi
	@ALL=""; if [ ! -f $(STAMP) ] || [ -n "$$($(SRC_CHANGED) | head -1)" ]; then ALL="--all"; fi; \
	  set -x; $(BIN)/jupyter-book build book -W -n --keep-going $$ALL
	mv $(STAMP).next $(STAMP)
	@echo "Book built: open $(HTML)/index.html (or: make serve)"

test: check-test-tools venv vendor
	$(BIN)/ruff check rootstab_lib tests benchmarks
	$(BIN)/python -m pytest -p no:cacheprovider -n 2 --dist loadgroup

# Only the JupyterLab runs (tests/test_jupyterlab.py; part of `make test`): every chapter, or the
# ones named in ROOTSTAB_LAB_CHAPTERS (comma-separated notebook names)
labtest: check-test-tools venv vendor
	$(BIN)/python -m pytest -p no:cacheprovider -n 2 tests/test_jupyterlab.py

lint: venv
	$(BIN)/ruff check rootstab_lib tests benchmarks

bench: venv
	for f in benchmarks/bench_*.py; do echo "== $$f"; $(BIN)/python $$f || exit 1; done

serve:
	$(BIN)/python -m http.server --directory $(HTML) 8000

# Build the book (warnings as errors) into /tmp, executing only notebook NB.
nbcheck: check-book-tools venv vendor
	$(BIN)/python tests/bookbuild.py $(NB)

clean:
	rm -rf book/_build $(VENDOR)
