# Quick start: `make demo` and `make test` (each creates .venv and installs first).
# Another interpreter: `make test PYTHON=python3.12` (its own .venv-python3.12).
PYTHON ?= python3
VENV ?= $(if $(filter python3,$(PYTHON)),.venv,.venv-$(notdir $(PYTHON)))
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed

.PHONY: install demo test lint docs diagrams mutants clean

install: $(STAMP)

$(STAMP): pyproject.toml
	$(PYTHON) -m venv $(VENV)
	$(BIN)/pip install --quiet --upgrade pip
	$(BIN)/pip install --quiet -e '.[sim,test,cluster,docs]'
	touch $(STAMP)

demo: $(STAMP)
	$(BIN)/drake-curio demo --out out/demo

test: $(STAMP)
	$(BIN)/python -m pytest

lint: $(STAMP)
	$(BIN)/ruff check .

# The documentation site (docs/_build/html/index.html): the API from the docstrings, the tutorials
# executed with their outputs, the Markdown pages; warnings and broken references are errors.
docs: $(STAMP)
	$(BIN)/sphinx-build -b html -n -W --keep-going -q docs docs/_build/html
	@echo "docs: docs/_build/html/index.html"

# Mutation testing of drake_curio/learning against tests/learning (mutmut; minutes, not in CI).
mutants: $(STAMP)
	$(BIN)/pip install --quiet mutmut
	$(BIN)/mutmut run --max-children 2 || true
	$(BIN)/mutmut export-cicd-stats && cat mutants/mutmut-cicd-stats.json

diagrams: $(STAMP)
	for script in diagrams/*.py; do $(BIN)/python $$script --out out/diagrams || exit 1; done

clean:
	rm -rf out .pytest_cache mutants docs/_build docs/_generated
