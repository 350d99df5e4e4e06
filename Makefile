# tubenet developer targets. `make help` lists them.
PYTHON ?= python3
VENV   ?= .venv
BIN    := $(VENV)/bin

.DEFAULT_GOAL := help
.PHONY: help system-deps install dev test lint format validate bench table contact-table opening-table mutate clean

help: ## list the targets
	@grep -E '^[a-z-]+:.*## ' $(MAKEFILE_LIST) | awk -F':.*## ' '{printf "  make %-12s %s\n", $$1, $$2}'

install: ## create .venv and install tubenet with what a user needs (no root needed)
	@$(PYTHON) -c 'import sys; sys.exit(sys.version_info < (3, 10))' 2>/dev/null || { \
	  echo "tubenet needs Python >= 3.10 (with venv: python3-venv on Debian/Ubuntu); set PYTHON=..." >&2; exit 1; }
	$(PYTHON) -m venv $(VENV)
	rm -f $(VENV)/.dev-installed
	$(BIN)/pip install --quiet --upgrade pip
	$(BIN)/pip install --quiet --no-cache-dir .
	@rm -rf build  # setuptools' wheel staging, not needed once installed

dev: $(VENV)/.dev-installed ## add the development tools to .venv (pytest, ruff, mypy, ...); editable install

$(VENV)/.dev-installed: pyproject.toml
	@test -x $(BIN)/python || $(MAKE) --no-print-directory install
	$(MAKE) --no-print-directory system-deps
	PYTHONWARNINGS=ignore $(BIN)/pip install --quiet -e '.[dev]' >/dev/null  # no editable-install banner
	$(BIN)/python -m compileall -q tubenet_cli  # bytecode, as pip compiles a wheel's (docs/development.md, Start-up)
	@touch $@

system-deps: ## optional Debian package for the SVG scale tests (rsvg-convert); never fails
	@command -v rsvg-convert >/dev/null 2>&1 || { \
	  if command -v apt-get >/dev/null 2>&1 && [ "$$(id -u)" = 0 ]; then \
	    { apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq librsvg2-bin; } \
	      || echo "could not install librsvg2-bin: the SVG scale tests will be skipped (CI requires them)" >&2; \
	  else echo "optional: sudo apt install librsvg2-bin (rsvg-convert) to run the SVG scale tests; skipped without it" >&2; fi; }

test: dev ## run the test suite (installs the dev tools first)
	$(BIN)/pytest

lint: dev ## ruff (lint + format check) and mypy on the package
	$(BIN)/ruff check tubenet_cli tests bench tools
	$(BIN)/ruff format --check tubenet_cli tests bench tools
	$(BIN)/mypy tubenet_cli

format: ## apply ruff formatting and safe fixes
	$(BIN)/ruff check --fix tubenet_cli tests bench tools
	$(BIN)/ruff format tubenet_cli tests bench tools

validate: ## validate every shipped design
	$(BIN)/tubenet validate --targets designs/*.yaml designs/goals/*.yaml

bench: ## run the benchmarks (results go to bench/RESULTS.md by hand)
	$(BIN)/python bench/issue24_bench.py
	$(BIN)/python bench/geometry_stages.py
	$(BIN)/python bench/sweep_stages.py
	$(BIN)/python bench/issue12_bench.py
	$(BIN)/python bench/onset_bench.py
	$(BIN)/python bench/section_bench.py
	$(BIN)/python bench/gcode_bench.py
	$(BIN)/python bench/solve_bvp_check.py
	$(BIN)/python bench/design_bench.py
	$(BIN)/python bench/load_bench.py
	$(BIN)/python bench/contact_bench.py

mutate: dev ## mutation testing with mutmut, module by module, niced, one worker (slow; not in CI). MODULE=a.b SAMPLE=n
	nice -n 15 $(BIN)/python bench/mutate.py $(MODULE) $(if $(SAMPLE),--sample $(SAMPLE))

table: ## regenerate the shipped cross-section and slenderness tables (slow)
	$(BIN)/python tools/build_tables.py section
	$(BIN)/python tools/build_tables.py slenderness

contact-table: ## regenerate the shipped contact-branch table (about 16 min of CPU, 2 processes)
	$(BIN)/python tools/build_tables.py contact --jobs 2

opening-table: ## regenerate the shipped opening-branch table, after contact-table (about 14 min of CPU, 2 processes)
	$(BIN)/python tools/build_tables.py opening --jobs 2

clean: ## remove the virtual environment and caches
	rm -rf $(VENV) .pytest_cache .mypy_cache .ruff_cache build *.egg-info mutants
