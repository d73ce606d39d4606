# One command layer for people and CI (.ci/run calls `make test`).
VENV ?= .venv
PY := $(VENV)/bin/python
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed

FRONTEND := frontend/dist/index.html
CHROMIUM := /usr/bin/chromium

.PHONY: install frontend browser run test lint regen bench

$(STAMP): pyproject.toml
	test -x $(PY) || python3 -m venv $(VENV)
	$(PY) -m pip install -q --upgrade pip
	$(PY) -m pip install -q -e '.[test]'
	touch $(STAMP)

install: $(STAMP)

# The browser IDE, built into frontend/dist (served at / by the service); npm ci: the lock file's versions.
$(FRONTEND): frontend/package.json frontend/package-lock.json frontend/index.html frontend/vite.config.ts $(shell find frontend/src -type f)
	@command -v npm >/dev/null || { echo "make: the browser IDE needs Node.js 20.19+ and npm (https://nodejs.org)"; exit 1; }
	cd frontend && npm ci --no-audit --no-fund --loglevel=error && npm run build --silent
	touch $(FRONTEND)

frontend: $(FRONTEND)

# The browser the browser tests drive (Debian's package; Playwright does not download one).
browser:
	test -x $(CHROMIUM) || (apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq chromium >/dev/null)

# The main job: the service on the embedded SQLite default (data in ./data).
run: install frontend
	$(BIN)/dd-designer serve

test: install frontend browser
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
