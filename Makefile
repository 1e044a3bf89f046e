# matfly: the plain runner. Every target sets itself up on a fresh clone:
# a virtual environment in .venv built from environment.txt (set VENV=... to use another,
# or USE_ACTIVE_ENV=1 to use the Python already on PATH as it is).
SHELL := /bin/bash
VENV ?= .venv
ifeq ($(USE_ACTIVE_ENV),1)
PY := python
STAMP := .active-env-stamp
else
PY := $(VENV)/bin/python
STAMP := $(VENV)/.matfly-installed
endif
# pytest workers for make test (2 cores here)
JOBS ?= 2

.PHONY: setup train-setup bytecode demo test book bench clean help student grade site

help:
	@echo "make demo   - the main job, headless: the object-tracking run, results in runs/demo/"
	@echo "make test   - every test, the chapter notebooks under nbval included"
	@echo "make book   - JupyterLab on book/"
	@echo "make bench  - speed benchmarks: a table on screen and runs/bench/bench.json"
	@echo "make student          - the student edition in dist/student/ (solutions, hidden tests, outputs removed)"
	@echo "make grade NB=path    - run a notebook, print its exercises' scores, write <name>.grade.json beside it"
	@echo "make site             - the executed book as a website in dist/site/ (index.html), offline"
	@echo "make train-setup      - PyTorch beside it (environment-train.txt): to train the CNN family"

setup: $(STAMP)

$(STAMP): environment.txt pyproject.toml
ifeq ($(USE_ACTIVE_ENV),1)
	$(PY) -m pip install -r environment.txt
else
	test -x $(PY) || python3 -m venv $(VENV)
	$(PY) -m pip install --upgrade --quiet pip
	$(PY) -m pip install -r environment.txt
endif
	$(PY) -m compileall -q matfly_core
	$(PY) -m matfly_core.rendering.raster_kernels
	$(PY) -m matfly_core.vehicle.rk4_kernels
	-$(PY) -m matfly_core.common.ahead_of_time
	touch $@

# PyTorch and the ONNX exporter in the same environment, for training the convolutional family
# (assets/build_cnn.py, train --recipe cnn); detection needs only OpenCV
train-setup: $(STAMP) environment-train.txt
	$(PY) -m pip install -r environment-train.txt

# the library's bytecode, as pip writes it for an installed package (an editable install has
# none, and with PYTHONDONTWRITEBYTECODE set Python would compile every module at each start:
# 0.25 s of the command line's start here); only changed modules are compiled again; and the
# compiled loops (the rasteriser's, the drone's RK4 step) in numba's cache (a few seconds once, then loaded)
# and built ahead of time into one extension module that loads without numba (about 10 s, again only
# when their sources change: matfly_core.common.ahead_of_time; it needs a C compiler, and without one
# the flights load the loops with numba's JIT, so a failed build does not stop the set-up)
bytecode: $(STAMP)
	$(PY) -m compileall -q matfly_core
	$(PY) -m matfly_core.rendering.raster_kernels
	$(PY) -m matfly_core.vehicle.rk4_kernels
	-$(PY) -m matfly_core.common.ahead_of_time

demo: bytecode
	$(PY) -m matfly_core demo --out runs/demo

test: $(STAMP)
	MATFLY_TEST_MODE=1 $(PY) -m pytest -n $(JOBS) --dist loadfile --nbval-lax --nbval-current-env --nbval-cell-timeout=900 tests book

book: $(STAMP)
	$(PY) -m jupyter lab book/

bench: bytecode
	$(PY) -m pip install --quiet -r environment-bench.txt
	$(PY) -m pip install --quiet --no-deps -r environment-bench-nodeps.txt
	$(PY) -m matfly_core bench --out runs/bench

student: $(STAMP)
	$(PY) -m matfly_core student --book book --out dist/student

# NB=path of the notebook to grade; GRADE_ARGS=--full runs the full-length experiments
grade: $(STAMP)
	@test -n "$(NB)" || { echo "error: give the notebook to grade: make grade NB=book/07_integral_backstepping.ipynb"; exit 2; }
	$(PY) -m matfly_core grade "$(NB)" $(GRADE_ARGS)

# the chapters run once in full mode; the cache in dist/.site-cache skips unchanged ones
site: $(STAMP)
	$(PY) -m matfly_core site --book book --out dist/site --cache dist/.site-cache $(SITE_ARGS)

clean:
	rm -rf runs .pytest_cache .hypothesis dist
