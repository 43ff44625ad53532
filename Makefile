# The two commands of the README's Quick start, and what they need.
#   make demo   runs the whole workflow on the embedded default subject
#   make test   runs the test suite
# Both create .venv (Python >= 3.11) and install the project into it first, with
# the versions pinned in constraints.txt (the reference environment).
#   make test-latest   the same suite in .venv-latest, on the newest versions the
#                      bounds in pyproject.toml allow (catches an upstream change early)
#   make check-results the committed benchmark results regenerate byte for byte

PYTHON ?= python3
VENV   := .venv
BIN    := $(VENV)/bin
STAMP  := $(VENV)/.installed-$(shell cat pyproject.toml constraints.txt | cksum | cut -d' ' -f1)
LATEST := .venv-latest
# two pytest workers: the suite's workflow runs leave one pytest process's second core idle
# (tests/conftest.py keeps each costly fixture on one worker); PYTEST_WORKERS=0 runs in one process
PYTEST_WORKERS ?= 2
PYTEST := -m pytest -n $(PYTEST_WORKERS)

.PHONY: demo test test-latest install clean-processed lint check-results

$(STAMP): pyproject.toml constraints.txt
	@$(PYTHON) -c 'import sys; assert sys.version_info >= (3, 11), "Python 3.11 or newer is needed"'
	@test -x $(BIN)/python || $(PYTHON) -m venv $(VENV) || \
	  { $(PYTHON) -m pip install --user virtualenv && $(PYTHON) -m virtualenv $(VENV); }
	$(BIN)/python -m pip install --quiet --upgrade pip
	$(BIN)/python -m pip install --quiet -c constraints.txt -e '.[test]'
	@rm -f $(VENV)/.installed-* && touch $@

install: $(STAMP)

demo: $(STAMP)
	$(BIN)/snakemake --cores 2
	@echo "Outputs are under processed/, reports under reports/ (see docs/data.md for what each file holds)."

test: $(STAMP)
	$(BIN)/python $(PYTEST)

# A fresh venv each time, so "latest" means the newest release today, not the day it was made.
test-latest:
	@$(PYTHON) -c 'import sys; assert sys.version_info >= (3, 11), "Python 3.11 or newer is needed"'
	rm -rf $(LATEST)
	$(PYTHON) -m venv $(LATEST)
	$(LATEST)/bin/python -m pip install --quiet --upgrade pip
	$(LATEST)/bin/python -m pip install --quiet --upgrade --upgrade-strategy eager -e '.[test]'
	$(LATEST)/bin/python -m pip freeze --exclude-editable
	$(LATEST)/bin/python $(PYTEST)

# The committed benchmark results regenerate identically (in the reference environment, constraints.txt):
# a benchmark writes into benchmarks/out/ (ignored), the committed file only with --write.
check-results: $(STAMP)
	$(BIN)/python benchmarks/paper_reproduction.py --out benchmarks/out/paper_reproduction.md > /dev/null
	@cmp benchmarks/out/paper_reproduction.md benchmarks/results/paper_reproduction.md || \
	  { echo "benchmarks/results/paper_reproduction.md is stale: benchmarks/paper_reproduction.py --write regenerates it"; exit 1; }

lint: $(STAMP)
	$(BIN)/snakemake --lint

clean-processed:
	rm -rf processed/ .snakemake/
