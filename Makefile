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

book: venv vendor
	$(BIN)/jupyter-book build book -W -n --keep-going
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
