# The two commands of the README:
#   make book   build the book into _build/html (warnings are errors)
#   make test   run the whole test suite: lint, unit tests, notebooks (nbval), the book build
# Both create the environment .venv from the pinned requirements.txt first if needed.

PYTHON ?= $(shell command -v python3.11 || command -v python3)
VENV   ?= .venv
BIN    := $(VENV)/bin
STAMP  := $(VENV)/.installed

.PHONY: all venv book test unit notebooks lint export clean

all: book

venv: $(STAMP)

$(STAMP): requirements.txt pyproject.toml
	$(PYTHON) -c 'import sys; assert sys.version_info[:2] == (3, 11), "Python 3.11 is required, found " + sys.version'
	$(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade "pip==25.3"
	$(BIN)/python -m pip install --quiet -r requirements.txt
	$(BIN)/python -m pip install --quiet --no-deps --no-build-isolation -e .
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

# Re-run every notebook top to bottom and let each one write its generated module.
# Also refreshes the stored outputs that nbval compares against. One notebook: NB=book/x.ipynb
NB ?= book/*.ipynb
export: $(STAMP)
	RIGIDMOTION_EXPORT=1 $(BIN)/jupyter nbconvert --to notebook --execute --inplace $(NB)

clean:
	rm -rf _build
