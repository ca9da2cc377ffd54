# One-command entry points (see README).  Each target does all set-up first.
PYTHON ?= python3
PIP    ?= $(PYTHON) -m pip
PYTEST_ARGS ?=

.PHONY: setup solver valgrind demo test verify bench clean-build

# Python package and its dependencies (editable: the solver sources live beside it)
setup:
	$(PIP) install --quiet --disable-pip-version-check -e '.[test]'

# Debian's OpenFOAM, its headers, wmake, and the compiled colloidalFoam
solver: setup
	pycolloid build

# The main job: set-up, then run the default scene and draw its pictures
demo: solver
	pycolloid new cases/default/scene.toml runs/default --force
	pycolloid run runs/default
	pycolloid plot runs/default

# valgrind (callgrind): `pycolloid bench --instructions` and its test.  Installed with apt-get as root.
valgrind:
	@command -v valgrind >/dev/null || { [ "$$(id -u)" = 0 ] && export DEBIAN_FRONTEND=noninteractive && \
	  { apt-get install -y -q valgrind >/dev/null 2>&1 || \
	    { apt-get update -q >/dev/null 2>&1 && apt-get install -y -q valgrind >/dev/null 2>&1; }; }; } || \
	  { echo "valgrind is needed (make test, pycolloid bench --instructions): sudo apt-get install valgrind" >&2; exit 1; }

# Set-up, then the whole test suite
test: solver valgrind
	$(PYTHON) -m pytest -q $(PYTEST_ARGS)

verify: solver
	pycolloid verify

bench: solver
	pycolloid bench

clean-build:
	rm -rf "$${PYCOLLOID_CACHE:-$${XDG_CACHE_HOME:-$$HOME/.cache}/pycolloid}/build"
