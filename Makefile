# fibrerun: every target bootstraps its own virtual environment in .venv.
PYTHON ?= $(shell command -v python3.11 || command -v python3)
VENV   := .venv
BIN    := $(VENV)/bin
STAMP  := $(VENV)/.installed-stamp

.PHONY: setup run reproduce test test-slow bench report clean

THESIS_CAMPAIGNS := $(addprefix campaigns/,series1.yaml series2.yaml series3.yaml series4.yaml bending.yaml)

$(STAMP): pyproject.toml
	$(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip
	$(BIN)/python -m pip install --quiet -e '.[test]'
	$(BIN)/fibrerun warm
	touch $@

setup: $(STAMP)

## The main job: thesis Series 3 as a campaign on a local dask cluster (about 2 minutes on 2 cores).
run: $(STAMP)
	$(BIN)/fibrerun campaign campaigns/series3.yaml

## Series 1-4 and the Appendix E bending series on one cluster, thesis scheme (about 2.5 minutes on 2 cores).
reproduce: $(STAMP)
	$(BIN)/fibrerun campaign $(THESIS_CAMPAIGNS)

## The test suite (the long thesis runs, marked slow, are left to test-slow).
test: $(STAMP)
	$(BIN)/python -m pytest

test-slow: $(STAMP)
	$(BIN)/python -m pytest -m slow

## The thesis reproduced: runs what is not yet computed, then writes reports/thesis.{md,html} and figures.
report: $(STAMP)
	$(BIN)/fibrerun report

bench: $(STAMP)
	$(BIN)/python benchmarks/bench_kernels.py
	$(BIN)/python benchmarks/bench_campaign.py
	$(BIN)/python benchmarks/bench_stiff.py
	$(BIN)/python benchmarks/bench_effects.py
	$(BIN)/python benchmarks/bench_reproduction.py

clean:
	rm -rf $(VENV) build *.egg-info .pytest_cache .hypothesis
