# The quick-start commands: `make chat` and `make test`. Both set up .venv first.
# `make chat` installs only what the console needs; `make test` adds the dev tools (.[dev]).
PY ?= python3
VENV := .venv
BIN := $(VENV)/bin
RUN_STAMP := $(VENV)/.installed-run
DEV_STAMP := $(VENV)/.installed-dev

.PHONY: setup chat test lint wheel-check bench clean

$(BIN)/python:
	$(PY) -m venv $(VENV)
	$(BIN)/pip install --quiet --upgrade pip

# Each stamp is newer than pyproject.toml once its install ran; the dev install is a superset,
# so it renews the run stamp too.
$(RUN_STAMP): pyproject.toml | $(BIN)/python
	$(BIN)/pip install --quiet -e .
	touch $@

$(DEV_STAMP): pyproject.toml | $(BIN)/python
	$(BIN)/pip install --quiet -e ".[dev]"
	touch $@ $(RUN_STAMP)

setup: $(DEV_STAMP)

chat: $(RUN_STAMP)
	$(BIN)/apprentice chat $(ARGS)

lint: $(DEV_STAMP)
	$(BIN)/ruff check .
	$(BIN)/mypy

test: lint
	MUJOCO_GL=egl $(BIN)/pytest

# The shipped install: build the wheel, check its contents, install it into a fresh venv and run
# the seed conversation and a scenario from outside the repository (.ci/wheel_check.py).
wheel-check: $(RUN_STAMP)
	$(BIN)/python .ci/wheel_check.py

bench: $(RUN_STAMP)
	$(BIN)/python bench/bench_dialogue.py

clean:
	rm -rf $(VENV) build dist *.egg-info
