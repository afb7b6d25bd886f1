# IceDEM: the README's commands. Each target bootstraps what it needs.
#   make demo    run the main job (a real deck, with its plot)
#   make test    build everything and run the whole test suite
#   make bench   throughput against the engine's own styles (docs/performance.md)
SHELL := /bin/bash
PYTHON ?= python3
VENV ?= $(CURDIR)/.venv
BUILD ?= $(CURDIR)/build
JOBS ?= 2
PYTEST_ARGS ?=
BENCH_ARGS ?=

VENV_STAMP := $(VENV)/.icedem-requirements
PLUGIN := $(BUILD)/icedemplugin.so
ICE_PY := $(CURDIR)/scripts/python-ice

.PHONY: all venv system-deps build test test-core test-py demo bench accuracy docs-rst clean

all: build

# Debian packages the build and the C++ tests need (CI and fresh machines run as root).
system-deps:
	@missing=""; \
	for f in /usr/include/gtest/gtest.h; do [ -e $$f ] || missing="$$missing libgtest-dev"; done; \
	command -v cmake >/dev/null || missing="$$missing cmake"; \
	command -v g++ >/dev/null || missing="$$missing g++"; \
	if [ -n "$$missing" ]; then \
	  echo "IceDEM: installing Debian packages:$$missing"; \
	  apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq $$missing; \
	fi

# The wheel's liblammps.so needs libmpi.so.12 from the mpich wheel in the venv's lib/, which the
# loader does not search: a .pth file loads it at interpreter start, so 'import lammps' works in
# any python of the venv (Jupyter included), first or after anything else.
MPI_PRELOAD_PTH = import ctypes, os, sys; _p = os.path.join(sys.prefix, "lib", "libmpi.so.12"); os.path.exists(_p) and ctypes.CDLL(_p, mode=ctypes.RTLD_GLOBAL)

$(VENV_STAMP): requirements.txt pyproject.toml
	@test -x $(VENV)/bin/python || $(PYTHON) -m venv $(VENV)
	$(VENV)/bin/pip install -q --disable-pip-version-check -r requirements.txt
	$(VENV)/bin/pip install -q --disable-pip-version-check --no-deps -e .
	@echo '$(MPI_PRELOAD_PTH)' > "$$($(VENV)/bin/python -c 'import sysconfig; print(sysconfig.get_paths()["purelib"])')/icedem-mpi-preload.pth"
	@cp requirements.txt $@

venv: $(VENV_STAMP)

LAMMPS_PKG = $(firstword $(wildcard $(VENV)/lib/python3*/site-packages/lammps))

$(BUILD)/CMakeCache.txt: CMakeLists.txt $(VENV_STAMP) | system-deps
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release \
	  -DLAMMPS_ROOT=$(LAMMPS_PKG) -DLAMMPS_EXECUTABLE=$(LAMMPS_PKG)/lmp \
	  -DMPI_INCLUDE_DIR=$(VENV)/include -DICEDEM_RUNTIME_LIBRARY_PATH=$(VENV)/lib

build: $(BUILD)/CMakeCache.txt
	cmake --build $(BUILD) -j$(JOBS)

test-core: build
	cd $(BUILD) && ctest --output-on-failure

test-py: build
	$(ICE_PY) -m pytest -q -n $(JOBS) tests $(PYTEST_ARGS)

test: test-core test-py

demo: build
	$(ICE_PY) -m icedem.sweep

bench: build
	$(ICE_PY) -m icedem.bench $(BENCH_ARGS)

# error against run time of the closed-form cases -> docs/accuracy.md (ACCURACY_ARGS=--size smoke
# for the few-minute version, written to build/accuracy-smoke)
ACCURACY_ARGS ?=
accuracy: build
	$(ICE_PY) -m icedem.accuracy $(ACCURACY_ARGS)

# the style pages as RST for a LAMMPS documentation build (one source: docs/*.md) -> build/docs-rst
docs-rst: venv
	$(ICE_PY) -m icedem.docs_rst

clean:
	rm -rf $(BUILD)

# --- The cluster path (docs/install.md): LAMMPS from source with Open MPI, the plugin built
# against its install through find_package(LAMMPS), and the MPI tests run on it.
#   make cluster-lammps   download, build and install LAMMPS into $(CLUSTER)/lammps, and its
#                         Python module with mpi4py on the same Open MPI into the venv
#                         $(CLUSTER)/lammps-python (both reused)
#   make test-cluster     the plugin against that install, then tests/cluster and every
#                         mpirun-only test of tests/lammps and tests/decks on it
# CLUSTER_KSPACE=1 adds KSPACE with FFTW3.
.PHONY: cluster-lammps test-cluster
CLUSTER ?= $(CURDIR)/build-cluster
CLUSTER_KSPACE ?= 0
CLUSTER_PREFIX ?= $(CLUSTER)/lammps$(if $(filter 1,$(CLUSTER_KSPACE)),-kspace)
CLUSTER_PYTHON_VENV ?= $(CLUSTER_PREFIX)-python
CLUSTER_MPIRUN ?= mpirun.openmpi
CLUSTER_PYTEST_ARGS ?=

cluster-lammps:
	ICEDEM_CLUSTER_DIR=$(CLUSTER) ICEDEM_CLUSTER_PREFIX=$(CLUSTER_PREFIX) \
	  ICEDEM_CLUSTER_KSPACE=$(CLUSTER_KSPACE) JOBS=$(JOBS) scripts/cluster/build-lammps.sh
	ICEDEM_CLUSTER_DIR=$(CLUSTER) PYTHON=$(PYTHON) \
	  scripts/cluster/build-python.sh $(CLUSTER_PREFIX) $(CLUSTER_PYTHON_VENV)

test-cluster: build cluster-lammps
	JOBS=$(JOBS) scripts/cluster/build-plugin.sh $(CLUSTER_PREFIX) $(CLUSTER_PREFIX)-plugin
	PYTHONPATH=$(CURDIR)/tests/cluster ICEDEM_CLUSTER=1 ICEDEM_LMP=$(CLUSTER_PREFIX)/bin/lmp ICEDEM_MPIRUN=$(CLUSTER_MPIRUN) \
	  ICEDEM_BUILD=$(CLUSTER_PREFIX)-plugin ICEDEM_WHEEL_BUILD=$(BUILD) \
	  ICEDEM_CLUSTER_PYTHON=$(CLUSTER_PYTHON_VENV)/bin/python \
	  $(ICE_PY) -m pytest -q -rs -n $(JOBS) -p cluster_plugin tests/cluster $(wildcard tests/lammps tests/decks) $(CLUSTER_PYTEST_ARGS)

# --- The LIGGGHTS path (docs/liggghts.md): IceDEM's styles inside Debian's LIGGGHTS 3.8, through
# the launcher ice-liggghts (LIGGGHTS has no plugin command).
#   make liggghts        install the Debian packages below if any is missing, then build
#                        $(LIGGGHTS_BUILD)/ice-liggghts (needs neither the venv nor LAMMPS)
#   make test-liggghts   tests/liggghts: the launcher on 1 and 2 ranks of Debian's Open MPI, and
#                        the same scenes through LAMMPS for comparison (so the plugin is built too)
.PHONY: liggghts liggghts-deps test-liggghts
LIGGGHTS_BUILD ?= $(CURDIR)/build-liggghts
LIGGGHTS_PACKAGES = liggghts libliggghts-dev libopenmpi-dev openmpi-bin cmake g++

liggghts-deps:
	@missing=""; \
	for p in $(LIGGGHTS_PACKAGES); do dpkg -s $$p 2>/dev/null | grep -q '^Status: install ok installed' || missing="$$missing $$p"; done; \
	if [ -n "$$missing" ]; then \
	  sudo=""; [ "$$(id -u)" = 0 ] || sudo=sudo; \
	  echo "IceDEM: installing Debian packages:$$missing"; \
	  { $$sudo apt-get update -qq && DEBIAN_FRONTEND=noninteractive $$sudo apt-get install -y -qq --no-install-recommends $$missing; } \
	    || { echo "IceDEM: could not install$$missing (Debian 12 or newer with apt-get; docs/install.md)" >&2; exit 1; }; \
	fi

$(LIGGGHTS_BUILD)/CMakeCache.txt: src_ice/liggghts/CMakeLists.txt | liggghts-deps
	cmake -S src_ice/liggghts -B $(LIGGGHTS_BUILD) -DCMAKE_BUILD_TYPE=Release

liggghts: liggghts-deps $(LIGGGHTS_BUILD)/CMakeCache.txt
	cmake --build $(LIGGGHTS_BUILD) -j$(JOBS)

test-liggghts: liggghts build
	ICEDEM_LIGGGHTS=$(LIGGGHTS_BUILD)/ice-liggghts $(ICE_PY) -m pytest -q -n $(JOBS) tests/liggghts $(PYTEST_ARGS)
