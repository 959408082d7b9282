# rootstab — build the book and run the tests from a clean clone.
#   make book   create .venv, install pinned requirements + vendored browser scripts,
#               execute the notebooks (cached) and build static HTML into book/_build/html
#   make test   the same environment, then every test (fresh execution, book build, browser)
SHELL := /bin/bash
PYTHON ?= python3
VENV := .venv
BIN := $(VENV)/bin
VENDOR := book/vendor
HTML := book/_build/html

.PHONY: book test venv vendor lint bench serve nbcheck clean

$(BIN)/.installed: requirements.txt pyproject.toml
	test -x $(BIN)/python || $(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip
	$(BIN)/python -m pip install --quiet -r requirements.txt
	$(BIN)/python -m pip install --quiet --no-deps -e .
	$(BIN)/python -m ipykernel install --sys-prefix --name python3 --display-name "Python 3 (rootstab)" >/dev/null
	touch $@

venv: $(BIN)/.installed

$(VENDOR)/.installed: package.json package-lock.json
	npm ci --no-audit --no-fund --ignore-scripts
	rm -rf $(VENDOR) && mkdir -p $(VENDOR)/mathjax $(VENDOR)/html-manager
	cp -r node_modules/mathjax/es5/. $(VENDOR)/mathjax/
	cp -r node_modules/@jupyter-widgets/html-manager/dist/. $(VENDOR)/html-manager/
	cp node_modules/requirejs/require.js $(VENDOR)/require.js
	cp node_modules/plotly.js-dist-min/plotly.min.js $(VENDOR)/plotly.min.js
	touch $@

vendor: $(VENDOR)/.installed

# Incremental by default (a rebuild with nothing changed takes seconds). But Sphinx rewrites
# only the pages whose sources changed, and the execution cache is keyed by the notebooks'
# code only: so if anything under rootstab_lib/, book/ or notebooks/ is newer than the last
# build, every page is rewritten (--all; sidebars and cross-page titles stay current), and if
# rootstab_lib changed, the execution cache is dropped so that every notebook runs afresh.
STAMP := book/_build/.last-build.stamp
CHANGED = find rootstab_lib book notebooks \( -path book/_build -o -path book/vendor \) -prune \
          -o -type f -newer $(STAMP) -print

book: venv vendor
	@if [ ! -f $(STAMP) ] || [ -n "$$(find rootstab_lib -name '*.py' -newer $(STAMP))" ]; then \
	  echo "rootstab_lib changed since the last build: executing every notebook afresh"; \
	  rm -rf book/_build/.jupyter_cache; fi
	@ALL=""; if [ ! -f $(STAMP) ] || [ -n "$$($(CHANGED) | head -1)" ]; then ALL="--all"; fi; \
	  set -x; $(BIN)/jupyter-book build book -W -n --keep-going $$ALL
	touch $(STAMP)
	@echo "Book built: open $(HTML)/index.html (or: make serve)"

test: venv vendor
	$(BIN)/python -m pytest -p no:cacheprovider -n 2 --dist loadgroup

lint: venv
	$(BIN)/ruff check rootstab_lib tests benchmarks

bench: venv
	for f in benchmarks/bench_*.py; do echo "== $$f"; $(BIN)/python $$f || exit 1; done

serve:
	$(BIN)/python -m http.server --directory $(HTML) 8000

# Build the book (warnings as errors) into /tmp, executing only notebook NB.
nbcheck: venv vendor
	$(BIN)/python tests/bookbuild.py $(NB)

clean:
	rm -rf book/_build $(VENDOR)
