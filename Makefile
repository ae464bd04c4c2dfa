# The two commands of the README:
#   make book   build the book into _build/html (warnings are errors)
#   make test   run the whole test suite: lint, unit tests, notebooks (nbval), the notebooks
#               again as on another machine, the unit tests without numba and under every
#               other Python of the machine, the book build and the browser check
# Both create the environment .venv from the pinned requirements.txt first if needed.
# The edit-test loop: make quick (lint and the unit tests without the slow ones).

PYTHON ?= $(shell command -v python3.11 || command -v python3)
VENV   ?= .venv
BIN    := $(VENV)/bin
STAMP  := $(VENV)/.installed
# sophuspy 1.2.0 and numpy 1.26.4 have no wheels for Python 3.13: the side interpreter is 3.11.
SOPHUS_PYTHON ?= $(shell command -v python3.11 || echo $(PYTHON))
PIP_PIN := pip==26.3

.PHONY: all venv book test quick unit notebooks lint export clean browser-check chromium bench \
        bench-cpp portability unit-without-numba unit-other-pythons cpp-deps

all: book

venv: $(STAMP)

$(STAMP): requirements.txt requirements-sophus.txt requirements-jaxlie.txt pyproject.toml
	$(PYTHON) -c 'import sys; assert sys.version_info[:2] >= (3, 11), "Python 3.11 or newer is required, found " + sys.version'
	# A new environment each time the pins change: a package dropped from requirements.txt
	# must not linger in a developer's environment and pass where a fresh clone fails.
	rm -rf $(VENV) $(VENV)-sophus $(VENV)-jaxlie
	$(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade "$(PIP_PIN)"
	$(BIN)/python -m pip install --quiet -r requirements.txt
	$(BIN)/python -m pip install --quiet --no-deps --no-build-isolation -e .
	# Sophus's Python bindings need numpy 1: a side interpreter for the conventions atlas.
	$(SOPHUS_PYTHON) -m venv $(VENV)-sophus
	$(VENV)-sophus/bin/python -m pip install --quiet -r requirements-sophus.txt
	# jaxlie needs jax and jaxlib (about 600 MB): one side interpreter for the atlas's jaxlie
	# checks, rather than a copy in the environment of every Python the unit tests run under.
	$(PYTHON) -m venv $(VENV)-jaxlie
	$(VENV)-jaxlie/bin/python -m pip install --quiet --upgrade "$(PIP_PIN)"
	$(VENV)-jaxlie/bin/python -m pip install --quiet -r requirements-jaxlie.txt
	touch $@

book: $(STAMP)
	rm -rf _build/html
	$(BIN)/jupyter-book build . --warningiserror --nitpick --keep-going

lint: $(STAMP)
	$(BIN)/ruff check .
	$(BIN)/ruff format --check src/rigidmotion/_generated

unit: $(STAMP) cpp-deps
	$(BIN)/pytest tests

notebooks: $(STAMP)
	$(BIN)/pytest book

# The edit-test loop, about 1.5 minutes: lint and the unit tests that are not marked slow.
quick: $(STAMP)
	$(MAKE) lint
	$(BIN)/pytest tests -m "not slow" -q

test: $(STAMP) cpp-deps
	$(MAKE) lint
	$(BIN)/pytest
	$(MAKE) portability
	$(MAKE) unit-without-numba
	$(MAKE) unit-other-pythons
	$(MAKE) book
	$(MAKE) browser-check

# Every notebook once more, as another machine would run it: numpy's SIMD dispatch limited to
# its baseline features, another OpenBLAS kernel, one BLAS thread, the numpy path of the
# package. A stored output that depends on any of these fails here.
# The OpenBLAS kernel: one that every CPU of the architecture runs (SSE only on x86-64).
OPENBLAS_OTHER_x86_64  := Nehalem
OPENBLAS_OTHER_aarch64 := ARMV8
OPENBLAS_OTHER_arm64   := ARMV8
OPENBLAS_OTHER := $(OPENBLAS_OTHER_$(shell uname -m))
portability: $(STAMP)
	NPY_DISABLE_CPU_FEATURES="$$($(BIN)/python -c 'from numpy._core._multiarray_umath import __cpu_dispatch__ as d; print(*d)')" \
	$(if $(OPENBLAS_OTHER),OPENBLAS_CORETYPE=$(OPENBLAS_OTHER)) OPENBLAS_NUM_THREADS=1 \
	RIGIDMOTION_BACKEND=numpy $(BIN)/pytest book -q

# The pinned requirements without numba: what `pip install rigidmotion` gives. quaternionic,
# a benchmark peer, needs numba itself and is left out too.
WITHOUT_NUMBA := grep -v -E '^(numba|llvmlite|quaternionic)==' requirements.txt

# The unit tests in an environment without numba.
NONUMBA := $(VENV)-nonumba
$(NONUMBA)/.installed: requirements.txt pyproject.toml
	rm -rf $(NONUMBA)
	$(PYTHON) -m venv $(NONUMBA)
	$(NONUMBA)/bin/python -m pip install --quiet --upgrade "$(PIP_PIN)"
	$(WITHOUT_NUMBA) > $(NONUMBA)/requirements.txt
	$(NONUMBA)/bin/python -m pip install --quiet -r $(NONUMBA)/requirements.txt
	$(NONUMBA)/bin/python -m pip install --quiet --no-deps --no-build-isolation -e .
	touch $@

unit-without-numba: $(NONUMBA)/.installed
	$(NONUMBA)/bin/python -c 'import importlib.util as u; assert u.find_spec("numba") is None'
	$(NONUMBA)/bin/pytest tests -q

# The unit tests under every other Python 3.11+ of the machine (tools/other_pythons.py finds
# them), each in its own environment from the same pins, without numba: what the runtime
# reads of its kernels, and the numpy path, are what differ between Pythons; the compiled
# path is tested on the main Python, and on another with `make test PYTHON=...`.
unit-other-pythons: $(STAMP)
	@set -e; for py in $$($(BIN)/python tools/other_pythons.py); do \
	  v=$$($$py -c 'import sys; print("%d.%d" % sys.version_info[:2])'); env=$(VENV)-py$$v; \
	  if [ ! -f $$env/.installed ] || [ requirements.txt -nt $$env/.installed ] \
	     || [ pyproject.toml -nt $$env/.installed ] || [ Makefile -nt $$env/.installed ]; then \
	    echo "creating $$env with $$py"; rm -rf $$env; $$py -m venv $$env; \
	    $$env/bin/python -m pip install --quiet --upgrade "$(PIP_PIN)"; \
	    $(WITHOUT_NUMBA) > $$env/requirements.txt; \
	    $$env/bin/python -m pip install --quiet -r $$env/requirements.txt; \
	    $$env/bin/python -m pip install --quiet --no-deps --no-build-isolation -e .; \
	    touch $$env/.installed; \
	  fi; \
	  echo "unit tests under Python $$v ($$py)"; $$env/bin/pytest tests -q; \
	done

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

# The C++ headers' tests (tests/test_cpp.py) build cpp/ with CMake, a C++17 compiler and Eigen:
# Debian's g++, cmake and libeigen3-dev are installed if missing (as root, with apt-get).
CPP_DEPS_PRESENT := command -v g++ >/dev/null && command -v cmake >/dev/null \
	&& test -f /usr/share/eigen3/cmake/Eigen3Config.cmake
cpp-deps:
	@$(CPP_DEPS_PRESENT) || { \
	  if [ "$$(id -u)" = 0 ] && command -v apt-get >/dev/null; then \
	    apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq g++ cmake libeigen3-dev >/dev/null; \
	  else echo "The C++ tests need g++, cmake and Eigen: sudo apt-get install g++ cmake libeigen3-dev"; exit 1; fi; }

# The whole book as one PDF: a single-page build, printed by headless Chromium once MathJax has
# typeset it (tools/print_pdf.py).
.PHONY: pdf
pdf: $(STAMP) chromium
	rm -rf _build/singlehtml
	$(BIN)/jupyter-book build . --builder singlehtml --warningiserror --nitpick --keep-going
	$(BIN)/python tools/print_pdf.py _build/singlehtml _build/pdf/rigidmotion.pdf

# Re-run every notebook top to bottom, once: each chapter writes its generated modules, loads
# what it wrote, and only then tests it, so its stored outputs are those of the new code.
# tools/execute_notebooks.py stores no timings, so an unchanged chapter comes back unchanged.
# One notebook: NB=book/x.ipynb
NB ?= book/*.ipynb
export: $(STAMP)
	RIGIDMOTION_EXPORT=1 $(BIN)/python tools/execute_notebooks.py $(NB)

# The benchmark against the peers (run by hand; timings are never asserted in the tests),
# three runs with the peers measured in each: the numpy path (with the first-call part), the
# compiled path on one thread, and on all cores (about 12 minutes on two cores), then the C++
# benchmark against Eigen (bench-cpp). It rewrites benchmarks/results.json,
# results-numba-1thread.json, results-numba.json and results-cpp.json, prints the targets of
# all four (report.py) and re-executes the performance appendix, which reads them.
bench: $(STAMP) cpp-deps
	RIGIDMOTION_BACKEND=numpy $(BIN)/python benchmarks/run.py --output benchmarks/results.json
	RIGIDMOTION_BACKEND=numba NUMBA_NUM_THREADS=1 $(BIN)/python benchmarks/run.py \
	    --output benchmarks/results-numba-1thread.json
	RIGIDMOTION_BACKEND=numba $(BIN)/python benchmarks/run.py --output benchmarks/results-numba.json
	$(MAKE) bench-cpp
	$(BIN)/python benchmarks/report.py
	$(BIN)/python tools/execute_notebooks.py book/performance.ipynb

# The C++ benchmark (benchmarks/cpp): the generated kernels of cpp/include against Eigen's
# geometry module, built with -O2 and no -march into _build/bench-cpp; about ten seconds after
# the build. hard_cases.py first rewrites the hard cases it reads from the Python benchmark's
# (the file changes only when those do); the program writes benchmarks/results-cpp.json.
bench-cpp: $(STAMP) cpp-deps
	$(BIN)/python benchmarks/cpp/hard_cases.py
	cmake -S benchmarks/cpp -B _build/bench-cpp -DCMAKE_BUILD_TYPE=Release
	cmake --build _build/bench-cpp
	_build/bench-cpp/bench --cases benchmarks/cpp/hard_cases.tsv \
	    --output benchmarks/results-cpp.json

clean:
	rm -rf _build
