# One command layer for people and CI (.ci/run calls `make test`).
VENV ?= .venv
PY := $(VENV)/bin/python
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed

.PHONY: install run test lint regen bench

$(STAMP): pyproject.toml
	test -x $(PY) || python3 -m venv $(VENV)
	$(PY) -m pip install -q --upgrade pip
	$(PY) -m pip install -q -e '.[test]'
	touch $(STAMP)

install: $(STAMP)

# The main job: the service on the embedded SQLite default (data in ./data).
run: install
	$(BIN)/dd-designer serve

test: install
	$(BIN)/ruff check .
	$(BIN)/ruff format --check .
	$(BIN)/pytest

lint: install
	$(BIN)/ruff check --fix .
	$(BIN)/ruff format .

# Regenerate the committed golden outputs.
regen: install
	$(PY) -m tests.golden.regen

bench: install
	$(BIN)/dd-designer bench check
