# Two commands on a fresh machine: `make demo` and `make test`.
# Both build .venv, install the project with its test extras and the Debian
# packages the suite needs (espeak-ng and sox for the speech tests), then run.

PYTHON ?= python3
VENV   := .venv
BIN    := $(VENV)/bin
STAMP  := $(VENV)/.installed
DEBS   := espeak-ng sox libsox-fmt-all

.PHONY: test demo debs venv clean

test: $(STAMP) debs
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
	@missing=""; for d in espeak-ng sox; do command -v $$d >/dev/null || missing=1; done; \
	if [ -n "$$missing" ]; then \
	  if [ "$$(id -u)" = 0 ]; then \
	    apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq $(DEBS); \
	  else echo "make: need root to install $(DEBS)" >&2; exit 1; fi; \
	fi

clean:
	rm -rf $(VENV) build *.egg-info
