# make demo: .venv, install, mesh models/tire.py -> tire.inp + tire.png
# make test: .venv, install with the test extras, check the style (ruff), run the whole suite (on up to 4 cores)
PYTHON ?= $(shell command -v python3.11 || command -v python3)
VENV := .venv
BIN := $(VENV)/bin

.PHONY: demo test bench docs clean

$(BIN)/python:
	$(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip

$(VENV)/.demo: pyproject.toml | $(BIN)/python
	$(BIN)/pip install --quiet -e ".[cad,io,plot]"
	touch $@

$(VENV)/.test: pyproject.toml | $(BIN)/python
	$(BIN)/pip install --quiet -e ".[test]"
	touch $@ $(VENV)/.demo

demo: $(VENV)/.demo
	$(BIN)/quadlayer mesh models/tire.py --size 6 -o tire.inp --plot tire.png

test: $(VENV)/.test
	$(BIN)/ruff check .
	$(BIN)/python -m pytest -q -n auto --maxprocesses 4

bench: $(VENV)/.test
	$(BIN)/python benchmarks/make_report.py

docs: $(VENV)/.test
	$(BIN)/python docs/make_figures.py

clean:
	rm -rf $(VENV) tire.inp tire.png
