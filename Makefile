# RotorBlade: build the FMUs, run the demo, run every test.
#
#   make fmu     build dist/*.fmu: the Rust library for every platform whose toolchain is present
#                (linux64, win64, darwin64 + aarch64-darwin; build/fmu.sh says which it skipped),
#                then the packaging tool
#   make platforms  install those toolchains (rustup targets, Debian packages, PyPI wheels)
#   make demo    build, then run the device sweep and the seed's case (hingeless and articulated) through
#                fmpy (CSV and PNG under results/)
#   make test    build, then rustfmt check, clippy, cargo tests, the Windows unit tests under Wine
#                and the Python tests (fmpy, libcosim, binary hygiene, the FMUs under Wine)
#   make bench   cargo benchmarks
#   make compatibility  rewrite compatibility/<FMU>/ (reference results) from dist/ through fmpy
#   make systems  pack systems/ (SSP archive, OSP-IS files) with the FMUs into dist/systems/
#   make descriptions  regenerate the checked-in modelDescription/*.xml from the variable tables
#   make venv    the Python virtual environment .venv (re-made only when requirements.txt changes)
#   make clean   remove build outputs (make distclean also removes .venv)

PYTHON ?= python3
VENV   := .venv
PY     := $(VENV)/bin/python
# Touched after a successful install: the venv is rebuilt only when requirements.txt is newer.
VENV_STAMP := $(VENV)/.requirements-installed

.PHONY: all venv fmu platforms descriptions demo test bench compatibility systems clean distclean

all: fmu

venv: $(VENV_STAMP)

$(VENV_STAMP): requirements.txt
	$(PYTHON) -m venv $(VENV)
	$(PY) -m pip install --disable-pip-version-check --quiet -r requirements.txt
	touch $@

# cargo decides what is out of date, so these always run (and are quick when nothing changed).
fmu:
	build/fmu.sh dist

platforms:
	build/platforms.sh

# The checked-in copies; a cargo test fails when they are stale (make fmu does not touch them).
descriptions:
	cargo run --release -p fmu-build -- --descriptions modelDescription

demo: venv fmu
	$(PY) examples/impedance_device_demo.py
	$(PY) examples/seed_case.py
	$(PY) examples/articulated_case.py
	mkdir -p results
	cargo run --release -p campbell -- results/campbell.csv
	$(PY) examples/campbell_plot.py results/campbell.csv
	$(PY) examples/device_hover.py

# pytest exits 5 when it collects no test: a failure here, not a pass (and make stops on it).
test: fmu venv
	cargo fmt --all -- --check
	cargo clippy --workspace --all-targets -- -D warnings
	cargo test --workspace
	tests/wine/cargo-test-windows.sh
	$(PY) -m pytest tests/python || { rc=$$?; [ $$rc -ne 5 ] || echo 'pytest collected no tests' >&2; exit $$rc; }

bench:
	cargo bench

# After an intended change of a model's behaviour (the compatibility test reports the change first).
compatibility: venv fmu
	$(PY) compatibility/reference.py

systems: venv fmu
	$(PY) systems/build.py dist/systems

clean:
	cargo clean
	rm -rf dist results .pytest_cache
	find tests examples -name __pycache__ -type d -prune -exec rm -rf {} +

distclean: clean
	rm -rf $(VENV) .venv-platforms
