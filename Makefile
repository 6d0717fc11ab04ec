# Two commands on a fresh machine: `make demo` and `make test`.
# Both build .venv, install the project with its test extras and the Debian
# packages the suite needs (tools/install_debs.sh: espeak-ng, sox and the MBROLA
# voices for the speech tests), then run.

PYTHON ?= python3
VENV   := .venv
BIN    := $(VENV)/bin
STAMP  := $(VENV)/.installed

.PHONY: test demo debs venv clean

# The type check first: it takes seconds (its cache is .mypy_cache/), the suite minutes.
# One pytest process: on these 2-vCPU machines two pytest-xdist workers were no faster
# (20:52 against 17:56), so xdist is only there to ask for (`-n auto --dist loadfile`).
test: $(STAMP) debs
	$(BIN)/mypy
	$(BIN)/python -m pytest -q

demo: $(STAMP)
	$(BIN)/eli chat --scene fig14 --script data/transcripts/fig14.txt

venv: $(STAMP)

$(STAMP): pyproject.toml
	$(PYTHON) -m venv $(VENV)
	$(BIN)/pip install -q --upgrade pip
	$(BIN)/pip install -q -e '.[test]'
	touch $(STAMP)

# Debian packages: installed only when missing; needs root (CI and dev machines are).
debs:
	tools/install_debs.sh

clean:
	rm -rf $(VENV) build *.egg-info .mypy_cache
