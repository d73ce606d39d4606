# One command layer for people and CI (.ci/run calls `make test`).
VENV ?= .venv
PY := $(VENV)/bin/python
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed

FRONTEND := frontend/dist/index.html
NODE_MODULES := frontend/node_modules/.installed
CHROMIUM := /usr/bin/chromium

.PHONY: install frontend browser run test lint regen client bench

$(STAMP): pyproject.toml
	test -x $(PY) || python3 -m venv $(VENV)
	$(PY) -m pip install -q --upgrade pip
	$(PY) -m pip install -q -e '.[test]'
	touch $(STAMP)

install: $(STAMP)

# The browser IDE's packages (npm ci: the lock file's versions).
$(NODE_MODULES): frontend/package.json frontend/package-lock.json
	@command -v npm >/dev/null || { echo "make: the browser IDE needs Node.js 20.19+ and npm (https://nodejs.org)"; exit 1; }
	cd frontend && npm ci --no-audit --no-fund --loglevel=error
	touch $(NODE_MODULES)

# The browser IDE, built into frontend/dist (served at / by the service).
$(FRONTEND): $(NODE_MODULES) frontend/index.html frontend/vite.config.ts frontend/tsconfig.json $(shell find frontend/src -type f)
	cd frontend && npm run build --silent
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
	$(BIN)/mypy
	cd frontend && npm run --silent typecheck && npm run --silent lint && npm test --silent
	$(BIN)/pytest

lint: install
	$(BIN)/ruff check --fix .
	$(BIN)/ruff format .

# Regenerate the committed generated files: the golden outputs and the browser's client.
regen: install client
	$(PY) -m tests.golden.regen

# The browser's client from the service's OpenAPI schema (frontend/src/client/*.gen.ts).
client: install $(NODE_MODULES)
	$(PY) -m backend.openapi

bench: install
	$(BIN)/dd-designer bench check
