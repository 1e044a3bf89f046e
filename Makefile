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

.PHONY: setup demo test book bench clean help

help:
	@echo "make demo   - the main job, headless: the object-tracking run, results in runs/demo/"
	@echo "make test   - every test, the chapter notebooks under nbval included"
	@echo "make book   - JupyterLab on book/"
	@echo "make bench  - speed benchmarks: a table on screen and runs/bench/bench.json"

setup: $(STAMP)

$(STAMP): environment.txt pyproject.toml
ifeq ($(USE_ACTIVE_ENV),1)
	$(PY) -m pip install -r environment.txt
else
	test -x $(PY) || python3 -m venv $(VENV)
	$(PY) -m pip install --upgrade --quiet pip
	$(PY) -m pip install -r environment.txt
endif
	touch $@

demo: $(STAMP)
	$(PY) -m matfly_core demo --out runs/demo

test: $(STAMP)
	MATFLY_TEST_MODE=1 $(PY) -m pytest -n $(JOBS) --dist loadfile --nbval-lax --nbval-current-env --nbval-cell-timeout=900 tests book

book: $(STAMP)
	$(PY) -m jupyter lab book/

bench: $(STAMP)
	$(PY) -m pip install --quiet -r environment-bench.txt
	$(PY) -m matfly_core bench --out runs/bench

clean:
	rm -rf runs .pytest_cache .hypothesis
