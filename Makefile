# One-command entry points (see README).  Each target does all set-up first.
#
# Everything runs in the virtual environment .venv (Debian's python3 is
# EXTERNALLY-MANAGED, PEP 668: pip may not install into it).  The venv is made
# from Debian's /usr/bin/python3 when there is one; python3-venv (which brings
# ensurepip, hence pip) is installed with apt when missing.
PYTHON ?= $(shell [ -x /usr/bin/python3 ] && echo /usr/bin/python3 || command -v python3 || echo /usr/bin/python3)
VENV   ?= .venv
VPY    := $(VENV)/bin/python
PYCOLLOID := $(VENV)/bin/pycolloid
PYTEST_ARGS ?=
# The venv's commands first on PATH for every recipe (tests that start `pycolloid` find this one)
export PATH := $(abspath $(VENV))/bin:$(PATH)

.PHONY: setup venv solver valgrind lint demo test verify bench bench-long clean-build

APT_INSTALL = DEBIAN_FRONTEND=noninteractive apt-get install -y -q

# Debian's python3 and its venv module (ensurepip); as root with apt, else say what to run
venv: $(VPY)
$(VPY):
	@[ -x "$(PYTHON)" ] || command -v "$(PYTHON)" >/dev/null || { [ "$$(id -u)" = 0 ] && \
	  { $(APT_INSTALL) python3 >/dev/null 2>&1 || { apt-get update -q >/dev/null && $(APT_INSTALL) python3 >/dev/null; }; }; } || \
	  { echo "python3 is needed: sudo apt-get install python3 python3-venv" >&2; exit 1; }
	@$(PYTHON) -c 'import ensurepip, venv' 2>/dev/null || { \
	  pkg=python$$($(PYTHON) -c 'import sys; print("%d.%d" % sys.version_info[:2])')-venv; \
	  [ "$$(id -u)" = 0 ] || { echo "$(PYTHON) has no venv/ensurepip: sudo apt-get install $$pkg" >&2; exit 1; }; \
	  echo "Installing $$pkg (apt-get) ..."; \
	  $(APT_INSTALL) $$pkg >/dev/null 2>&1 || { apt-get update -q >/dev/null && $(APT_INSTALL) $$pkg >/dev/null; }; }
	rm -rf $(VENV)
	$(PYTHON) -m venv $(VENV)

# pycolloid (editable: the solver sources live beside it) and its dependencies, into .venv;
# again only when the packaging files change
setup: $(VENV)/.installed
$(VENV)/.installed: $(VPY) pyproject.toml setup.py
	$(VPY) -m pip install --quiet --disable-pip-version-check -e '.[test]'
	touch $@

# Debian's OpenFOAM, its headers, wmake, and the compiled colloidalFoam
solver: setup
	$(PYCOLLOID) build

# The main job: set-up, then run the default scene, draw its pictures and sum it up
demo: solver
	$(PYCOLLOID) new --example default runs/default --force
	$(PYCOLLOID) run runs/default
	$(PYCOLLOID) plot runs/default
	$(PYCOLLOID) summary runs/default

# valgrind (callgrind): `pycolloid bench --instructions` and its test.  Installed with apt-get as root.
valgrind:
	@command -v valgrind >/dev/null || { [ "$$(id -u)" = 0 ] && export DEBIAN_FRONTEND=noninteractive && \
	  { apt-get install -y -q valgrind >/dev/null 2>&1 || \
	    { apt-get update -q >/dev/null 2>&1 && apt-get install -y -q valgrind >/dev/null 2>&1; }; }; } || \
	  { echo "valgrind is needed (make test, pycolloid bench --instructions): sudo apt-get install valgrind" >&2; exit 1; }

# Lint and types: they need no solver, so they run first
lint: setup
	$(VENV)/bin/ruff check pycolloid tests cases/generate.py docs
	$(VPY) -m mypy pycolloid

# Set-up, then lint, types and the whole test suite
test: lint solver valgrind
	$(VPY) -m pytest -q $(PYTEST_ARGS)

verify: solver
	$(PYCOLLOID) verify

bench: solver
	$(PYCOLLOID) bench

# The wall time of the long deposition scene's 50 minutes (budget: 30 minutes), serial
bench-long: solver
	$(PYCOLLOID) bench --deposition-long

clean-build:
	rm -rf "$${PYCOLLOID_CACHE:-$${XDG_CACHE_HOME:-$$HOME/.cache}/pycolloid}/build"
