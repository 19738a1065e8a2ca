# RiverCover: `make demo` and `make test` set up everything they need on a fresh Debian 12 machine.
SHELL := /bin/bash
VENV ?= .venv
PY := $(VENV)/bin/python
SYS_PYTHON ?= /usr/bin/python3
SUDO := $(shell [ "$$(id -u)" = 0 ] || echo sudo)
APT := DEBIAN_FRONTEND=noninteractive $(SUDO) apt-get
export QT_QPA_PLATFORM ?= offscreen
export MPLBACKEND ?= Agg
# Two BLAS threads on two shared cores fight each other (the GP fit slowed 4-12x under load).
export OPENBLAS_NUM_THREADS ?= 1
DEMO_DIR ?= out/demo

.PHONY: all venv qgis demo test fuzz bench package install-plugin clean

all: test

# Debian's python3 without venv/pip support gets python3-venv first.
$(VENV)/.installed: requirements.txt requirements-dev.txt pyproject.toml
	@$(SYS_PYTHON) -c "import ensurepip, venv" 2>/dev/null || { $(APT) update -qq && $(APT) install -y -qq python3-venv python3-pip; }
	$(SYS_PYTHON) -m venv --system-site-packages $(VENV)
	$(PY) -m pip install -q --upgrade "pip>=23"
	$(PY) -m pip install -q -r requirements-dev.txt
	$(PY) -m pip install -q --no-deps --no-build-isolation -e .
	touch $@

venv: $(VENV)/.installed

# QGIS 3.22 LTR from Debian, for the plugin tests; Xvfb for the desktop test.
qgis:
	@$(SYS_PYTHON) -c "import qgis.core" 2>/dev/null && command -v Xvfb >/dev/null && command -v qgis_process.bin >/dev/null || { \
	  $(APT) update -qq && $(APT) install -y -qq --no-install-recommends qgis python3-qgis qgis-providers xvfb xauth; }

demo: venv
	$(VENV)/bin/rivercover synth -o $(DEMO_DIR) --seed 7
	$(VENV)/bin/rivercover plan $(DEMO_DIR)/river_mask.tif \
	  --upstream "$$(cat $(DEMO_DIR)/upstream.txt)" --downstream "$$(cat $(DEMO_DIR)/downstream.txt)" \
	  --spacing 25 --method mcover -o $(DEMO_DIR)/mission.waypoints --png $(DEMO_DIR)/plan.png
	@echo "demo: mission $$(ls $(DEMO_DIR)/mission*.waypoints | tr "\n" " "), picture $(DEMO_DIR)/plan.png"

test: venv qgis
	$(PY) -m pytest -q -p no:cacheprovider tests

# make fuzz [FUZZ_SEED=N]: 400 random rivers per run; a seed repeats a run
fuzz: venv
	RIVERCOVER_FUZZ=1 $(PY) -m pytest -q -p no:cacheprovider tests/test_properties.py $(if $(FUZZ_SEED),--hypothesis-seed=$(FUZZ_SEED))

bench: venv
	$(PY) bench/run_all.py

# Standard library only: no venv needed.
package:
	$(SYS_PYTHON) tools/package_plugin.py dist/rivercover.zip

# Into the QGIS profile (QGIS_PROFILE_DIR, default ~/.local/share/QGIS/QGIS3/profiles/default), enabled,
# with the packages QGIS's Python lacks in the plugin's own vendor/ folder (qgis_plugin/installer.py).
install-plugin: package
	$(SYS_PYTHON) qgis_plugin/installer.py dist/rivercover.zip

clean:
	rm -rf $(VENV) dist out .pytest_cache
