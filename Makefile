# Two commands do all the set-up on a fresh machine:
#   make demo   install into .venv and run the main job on the small scale (a short, end-to-end look)
#   make test   install into .venv (with the dev tools) and run ruff, mypy and the tests
# Every install takes its exact versions from the lock, constraints.txt (the releases the tests passed
# with); pyproject.toml keeps the ranges for people who install the package into their own environment.
#   make lock      rebuild constraints.txt from the newest releases, in a fresh venv of its own
#   make upgrade   make lock, then reinstall .venv from the new lock and run the tests: commit both or neither
PYTHON ?= python3
VENV ?= .venv
BIN := $(VENV)/bin
LOCK := constraints.txt
EXTRAS := learn,rl,ortools
EXTRAS_DEV := dev,$(EXTRAS),ray
# the lock constrains the build of the package itself (setuptools) too, not only what it installs
PIP_LOCKED = $(BIN)/pip install --quiet --constraint $(LOCK) --build-constraint $(LOCK)

.PHONY: demo demo-full test lint install install-dev lock upgrade clean

$(BIN)/python:
	$(PYTHON) -m venv $(VENV)
	$(BIN)/pip install --quiet --constraint $(LOCK) pip

$(VENV)/.installed: pyproject.toml $(LOCK) | $(BIN)/python
	$(PIP_LOCKED) -e ".[$(EXTRAS)]"
	touch $@

$(VENV)/.installed-dev: pyproject.toml $(LOCK) | $(BIN)/python
	$(PIP_LOCKED) -e ".[$(EXTRAS_DEV)]"
	touch $@ $(VENV)/.installed

install: $(VENV)/.installed
install-dev: $(VENV)/.installed-dev

# A first look in minutes: every stage end to end on the committed small days (see README, "Set-up").
demo: install
	$(BIN)/ueta run --scale small --demo --out runs/demo

# The full main job on the small scale: ten evaluated days, every experiment group.
demo-full: install
	$(BIN)/ueta run --scale small --seeds 0-9 --out runs/small

lint: install-dev
	$(BIN)/ruff check ueta_sumo tests scripts
	$(BIN)/ruff format --check ueta_sumo tests scripts
	$(BIN)/mypy

test: lint
	$(BIN)/pytest -q

# The lock is written from a venv that nothing constrains but the machine (newest releases that fit
# pyproject.toml's ranges); torch's local build label (+cpu) is dropped, so the pin also reads on PyPI.
lock:
	@tmp=$$(mktemp -d) && trap 'rm -rf "$$tmp"' EXIT && \
	$(PYTHON) -m venv "$$tmp/venv" && \
	"$$tmp/venv/bin/pip" install --quiet --upgrade pip && \
	"$$tmp/venv/bin/pip" install --quiet ".[$(EXTRAS_DEV)]" && \
	{ echo "# The lock: exact releases for every install of the Makefile (make lock rewrites it; make upgrade tests it)."; \
	  "$$tmp/venv/bin/pip" freeze --all --exclude ueta_sumo | sed -E 's/^(torch==[^+]*)\+.*/\1/'; } > "$$tmp/lock" && \
	mv "$$tmp/lock" $(LOCK) && echo "wrote $(LOCK): $$(grep -vc '^#' $(LOCK)) releases"

upgrade: lock
	rm -rf $(VENV)
	$(MAKE) test

clean:
	rm -rf $(VENV) runs .pytest_cache .mypy_cache .ruff_cache
