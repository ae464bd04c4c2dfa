# The two commands of the README:
#   make book   build the book into _build/html (warnings are errors)
#   make test   run the whole test suite: lint, unit tests, notebooks (nbval), the book build
# Both create the environment .venv from the pinned requirements.txt first if needed.

PYTHON ?= $(shell command -v python3.11 || command -v python3)
VENV   ?= .venv
BIN    := $(VENV)/bin
STAMP  := $(VENV)/.installed

.PHONY: all venv book test unit notebooks lint export clean browser-check chromium bench

all: book

venv: $(STAMP)

$(STAMP): requirements.txt requirements-sophus.txt pyproject.toml
	$(PYTHON) -c 'import sys; assert sys.version_info[:2] == (3, 11), "Python 3.11 is required, found " + sys.version'
	$(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade "pip==26.3"
	$(BIN)/python -m pip install --quiet -r requirements.txt
	$(BIN)/python -m pip install --quiet --no-deps --no-build-isolation -e .
	# Sophus's Python bindings need numpy 1: a side interpreter for the conventions atlas.
	$(PYTHON) -m venv $(VENV)-sophus
	$(VENV)-sophus/bin/python -m pip install --quiet -r requirements-sophus.txt
	touch $@

book: $(STAMP)
	rm -rf _build/html
	$(BIN)/jupyter-book build . --warningiserror --nitpick --keep-going

lint: $(STAMP)
	$(BIN)/ruff check .

unit: $(STAMP)
	$(BIN)/pytest tests

notebooks: $(STAMP)
	$(BIN)/pytest book

test: $(STAMP)
	$(BIN)/ruff check .
	$(BIN)/pytest
	$(MAKE) book
	$(MAKE) browser-check

# The rendered book as a reader's browser shows it: math typeset, images and links present.
# Debian's chromium is installed if missing (as root, with apt-get).
browser-check: chromium
	$(BIN)/python tools/check_rendered_book.py --self-test _build/html
	$(BIN)/python tools/check_rendered_book.py _build/html

chromium:
	@command -v chromium >/dev/null || { \
	  if [ "$$(id -u)" = 0 ] && command -v apt-get >/dev/null; then \
	    apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq chromium >/dev/null; \
	  else echo "The browser check needs Debian's chromium: sudo apt-get install chromium"; exit 1; fi; }

# Re-run every notebook top to bottom and let each one write its generated module, then run
# it again so that the stored output of its export cell is the drift check passing.
# Also refreshes the stored outputs that nbval compares against. One notebook: NB=book/x.ipynb
NB ?= book/*.ipynb
export: $(STAMP)
	RIGIDMOTION_EXPORT=1 $(BIN)/jupyter execute --inplace $(NB)
	$(BIN)/jupyter execute --inplace $(NB)

# The benchmark against the peers (run by hand; timings are never asserted in the tests),
# once for the default numpy path and once for the compiled (numba) path. It rewrites
# benchmarks/results.json and results-numba.json, which the performance appendix plots.
bench: $(STAMP)
	RIGIDMOTION_BACKEND=numpy $(BIN)/python benchmarks/run.py --output benchmarks/results.json
	RIGIDMOTION_BACKEND=numba $(BIN)/python benchmarks/run.py --output benchmarks/results-numba.json
	$(BIN)/jupyter execute --inplace book/performance.ipynb

clean:
	rm -rf _build
