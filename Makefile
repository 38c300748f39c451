# The two quick-start commands: `make chat` and `make test`. Both set up .venv first.
PY ?= python3
VENV := .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed

.PHONY: setup chat test lint bench clean

$(STAMP): pyproject.toml
	$(PY) -m venv $(VENV)
	$(BIN)/pip install --quiet --upgrade pip
	$(BIN)/pip install --quiet -e ".[dev]"
	touch $(STAMP)

setup: $(STAMP)

chat: $(STAMP)
	$(BIN)/apprentice chat $(ARGS)

lint: $(STAMP)
	$(BIN)/ruff check .
	$(BIN)/mypy

test: lint
	MUJOCO_GL=egl $(BIN)/pytest

bench: $(STAMP)
	$(BIN)/python bench/bench_dialogue.py

clean:
	rm -rf $(VENV) build *.egg-info
